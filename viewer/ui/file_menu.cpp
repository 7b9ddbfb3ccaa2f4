#include "viewer/ui/file_menu.h"

#include "viewer/core/viewer_core.h"
#include "viewer/world/log_model.h"
#include "viewer/world/panel_spec.h"

#include <QAction>
#include <QFileInfo>
#include <QKeySequence>
#include <QMenu>
#include <QSettings>
#include <QTimer>
#include <QWidget>

#include <algorithm>

namespace nb::viewer::ui {

namespace {

// The operators of the operator host that read and write mesh files.
constexpr const char* kLoadOperator = "Load Mesh";
constexpr const char* kSaveOperator = "Save Mesh";
constexpr const char* kRecordingExtension = ".nbrec";
// What Open... offers before Load Mesh registered with its own list.
const std::vector<std::string> kDefaultMeshExtensions = {".obj", ".off", ".ply", ".geom"};
const std::vector<std::string> kSaveExtensions = {".obj", ".off", ".geom"};
// Enough to match the answers to the requests of one burst (a drop, a command line).
constexpr std::size_t kAskedKept = 64;

QString extensionOf(const QString& path) {
    const QString suffix = QFileInfo(path).suffix().toLower();
    return suffix.isEmpty() ? QString() : QStringLiteral(".") + suffix;
}

bool listed(const std::vector<std::string>& extensions, const QString& extension) {
    return std::find(extensions.begin(), extensions.end(), extension.toStdString()) !=
           extensions.end();
}

}  // namespace

FileMenu::FileMenu(ViewerCore& core, QWidget* window, Window actions)
    : QObject(window), _core(core), _window(window), _actions(std::move(actions)) {}

void FileMenu::addTo(QMenu* file) {
    QAction* open = file->addAction(tr("&Open..."), this, &FileMenu::open);
    open->setObjectName(QStringLiteral("actionOpen"));
    open->setShortcut(QKeySequence::Open);
    open->setStatusTip(tr("Open a mesh file (.obj .off .ply .geom) or a recording (.nbrec)"));
    QAction* recording = file->addAction(tr("Open &Recording..."), this, [this] {
        const QString path =
            _dialogs.open(_window, tr("Open a recording"), _recent.lastFolder(),
                          nameFilter(tr("Nubuck recordings"), {kRecordingExtension}));
        if (!path.isEmpty()) {
            openFile(path);
        }
    });
    recording->setObjectName(QStringLiteral("actionOpenRecording"));
    recording->setStatusTip(
        tr("Play a client's recording (NUBUCK_RECORD) into the timeline, to go through its steps"));
    _recentMenu = file->addMenu(tr("Recent &Files"));
    _recentMenu->setObjectName(QStringLiteral("menuRecentFiles"));
    rebuildRecentMenu();
    file->addSeparator();
    QAction* save = file->addAction(tr("Save &As..."), this, &FileMenu::saveAs);
    save->setObjectName(QStringLiteral("actionSaveAs"));
    // Spelled out: QKeySequence::SaveAs is empty on platforms without a desktop theme.
    save->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
    save->setStatusTip(tr("Save the selected meshes to a .obj, .off or .geom file"));
}

std::vector<std::string> FileMenu::meshExtensions() const {
    if (const auto op = findOperator(kLoadOperator)) {
        if (const auto widget = filePathWidget(*op)) {
            const auto& spec =
                std::get<FilePathSpec>(findWidget(_core.panels().find(*op)->root, *widget)->kind);
            if (!spec.extensions.empty()) {
                return spec.extensions;
            }
        }
    }
    return kDefaultMeshExtensions;
}

void FileMenu::open() {
    std::vector<std::string> all = meshExtensions();
    all.push_back(kRecordingExtension);
    // "Meshes and recordings (...);;Meshes (...);;All files (*)"
    const QString filter = nameFilter(tr("Meshes and recordings"), all).section(u';', 0, 0) +
                           QStringLiteral(";;") + nameFilter(tr("Meshes"), meshExtensions());
    const QString path = _dialogs.open(_window, tr("Open"), _recent.lastFolder(), filter);
    if (!path.isEmpty()) {
        openFile(path);
    }
}

void FileMenu::saveAs() {
    if (_core.world().selectedEntities().empty()) {
        fail(tr("Save As: select the meshes to save first (right click in the view)."));
        return;
    }
    QString path = _dialogs.save(_window, tr("Save the selected meshes"), _recent.lastFolder(),
                                 nameFilter(tr("Meshes"), kSaveExtensions));
    if (path.isEmpty()) {
        return;
    }
    if (extensionOf(path).isEmpty()) {
        path += QStringLiteral(".obj");
    }
    saveTo(path);
}

bool FileMenu::openFiles(const QStringList& paths) {
    bool all = true;
    for (const QString& path : paths) {
        all = openFile(path) && all;
    }
    return all;
}

bool FileMenu::openFile(const QString& given) {
    const QFileInfo info(given);
    const QString path = info.absoluteFilePath();
    const QString extension = extensionOf(path);
    if (!info.isFile()) {
        fail(tr("Cannot open %1: no such file.").arg(path));
        return false;
    }
    if (extension == QLatin1String(kRecordingExtension)) {
        const bool opened = _actions.openRecording(path);
        if (opened) {
            _recent.add(path);
            rebuildRecentMenu();
        } else {
            fail(tr("Cannot open the recording %1 (the log says why).").arg(path));
        }
        return opened;
    }
    if (!listed(meshExtensions(), extension)) {
        fail(tr("Cannot open %1: not a mesh file (.obj .off .ply .geom) or a recording (.nbrec).")
                 .arg(path));
        return false;
    }
    _recent.add(path);
    rebuildRecentMenu();
    if (!findOperator(kLoadOperator)) {
        // The operator host starts with the window; it registers Load Mesh soon.
        _waiting.append(path);
        _core.logMessage(LogLevel::Info,
                         "opening " + path.toStdString() + " once the operator host has started");
        return true;
    }
    return request(kLoadOperator, path);
}

bool FileMenu::saveTo(const QString& given) {
    const QString path = QFileInfo(given).absoluteFilePath();
    if (!listed(kSaveExtensions, extensionOf(path))) {
        fail(tr("Cannot save %1: meshes are saved as .obj, .off or .geom.").arg(path));
        return false;
    }
    if (!request(kSaveOperator, path)) {
        return false;
    }
    _recent.add(path);
    rebuildRecentMenu();
    return true;
}

void FileMenu::operatorsChanged() {
    if (_waiting.isEmpty() || !findOperator(kLoadOperator)) {
        return;
    }
    const QStringList waiting = std::exchange(_waiting, {});
    for (const QString& path : waiting) {
        request(kLoadOperator, path);
    }
}

void FileMenu::logAppended(const LogEntry& entry) {
    if (entry.session.value == 0 || entry.level < LogLevel::Warning) {
        return;
    }
    const auto asked = std::find_if(_asked.begin(), _asked.end(), [&](const std::string& path) {
        return entry.text.find(path) != std::string::npos;
    });
    if (asked != _asked.end()) {
        _asked.erase(asked);
        _dialogs.error(_window, tr("Nubuck"), QString::fromStdString(entry.text));
    }
}

std::optional<OperatorKey> FileMenu::findOperator(const std::string& label) const {
    for (const auto& [key, spec] : _core.operators().operators()) {
        if (spec.label == label && filePathWidget(key)) {
            return key;
        }
    }
    return std::nullopt;
}

std::optional<std::uint32_t> FileMenu::filePathWidget(OperatorKey op) const {
    const PanelSpec* panel = _core.panels().find(op);
    if (panel == nullptr) {
        return std::nullopt;
    }
    // Depth first: the panel's first file-path widget.
    std::vector<const WidgetSpec*> open{&panel->root};
    while (!open.empty()) {
        const WidgetSpec* w = open.back();
        open.pop_back();
        if (std::holds_alternative<FilePathSpec>(w->kind)) {
            return w->id;
        }
        if (const auto* box = std::get_if<BoxLayoutSpec>(&w->kind)) {
            for (auto child = box->children.rbegin(); child != box->children.rend(); ++child) {
                open.push_back(&*child);
            }
        }
    }
    return std::nullopt;
}

bool FileMenu::request(const std::string& label, const QString& path) {
    const auto op = findOperator(label);
    if (!op) {
        fail(tr("Cannot open or save %1: no client offers \"%2\" (is the operator host running?).")
                 .arg(path, QString::fromStdString(label)));
        return false;
    }
    if (!_actions.invokeOperator(*op)) {
        fail(tr("Cannot run \"%1\" for %2 (the log says why).")
                 .arg(QString::fromStdString(label), path));
        return false;
    }
    std::string error;
    if (!_core.sendEvent(WidgetEventData{*op, *filePathWidget(*op), path.toStdString()}, &error)) {
        fail(tr("Cannot send %1 to \"%2\": %3")
                 .arg(path, QString::fromStdString(label), QString::fromStdString(error)));
        return false;
    }
    _asked.push_back(path.toStdString());
    if (_asked.size() > kAskedKept) {
        _asked.erase(_asked.begin());
    }
    return true;
}

void FileMenu::fail(const QString& text) {
    _core.logMessage(LogLevel::Error, text.toStdString());
    _dialogs.error(_window, tr("Nubuck"), text);
}

void FileMenu::rebuildRecentMenu() {
    if (_recentMenu == nullptr) {
        return;
    }
    _recentMenu->clear();
    int number = 1;
    for (const QString& path : _recent.paths()) {
        const QString text = number <= 9 ? QStringLiteral("&%1 %2").arg(number).arg(path)
                                         : QStringLiteral("%1 %2").arg(number).arg(path);
        // Later: opening rebuilds this menu, which deletes the action being triggered.
        QAction* action = _recentMenu->addAction(text, this, [this, path] {
            QTimer::singleShot(0, this, [this, path] { openRecent(path); });
        });
        action->setData(path);
        ++number;
    }
    _recentMenu->setEnabled(!_recent.paths().isEmpty());
}

void FileMenu::openRecent(const QString& path) {
    if (!QFileInfo(path).isFile()) {
        _recent.remove(path);
        rebuildRecentMenu();
        fail(tr("%1 no longer exists; it was removed from Recent Files.").arg(path));
        return;
    }
    openFile(path);
}

void FileMenu::readSettings(const QSettings& settings) {
    _recent.read(settings);
    rebuildRecentMenu();
}

void FileMenu::writeSettings(QSettings& settings) const {
    _recent.write(settings);
}

}  // namespace nb::viewer::ui
