// Files opened and saved the desktop way, end to end: the real main window and viewer core
// with the real operator host process (nubuck-operators), real files in a temporary folder.
// File > Open loads a mesh through the host's Load Mesh; the Load Mesh panel's file-path
// widget ("..." button) does the same, and Save Mesh's asks where to save; Save As writes
// the selected mesh; Recent Files keeps what was opened, in the settings too, and drops a
// missing file with a message; files dropped onto the view and the window's files to open
// (`nubuck FILE...`) load; a broken file shows its error in the log and in a message box
// that does not block. The file dialogs are replaced by choosers that answer at once (a
// modal dialog would wait).
#include "window_rig.h"

#include "viewer/ui/file_menu.h"
#include "viewer/ui/operator_panel.h"
#include "viewer/ui/render_view.h"

#include "nb/ops/operator_ids.h"
#include "viewer/app/operator_host_process.h"
#include "viewer/core/viewer_core.h"

#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QLineEdit>
#include <QMessageBox>
#include <QMimeData>
#include <QRegularExpression>
#include <QSettings>
#include <QTemporaryDir>
#include <QTextStream>
#include <QToolButton>
#include <QUrl>

using nb::viewer::LogLevel;
using nb::viewer::MeshKey;
using nb::viewer::OperatorMenu;
using nb::viewer::ViewerCore;
using nb::viewer::testing::findAction;
using nb::viewer::ui::FileDialogs;
using nb::viewer::ui::MainWindow;

namespace {

void writeText(const QString& path, const char* text) {
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
    file.write(text);
}

// A unit cube: 8 vertices, 6 quads.
constexpr const char* kCubeOff =
    "OFF\n8 6 0\n"
    "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
    "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";
// A tetrahedron: 4 vertices, 4 triangles.
constexpr const char* kTetraObj =
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 3 1 4\n";
// Line 5 is not a number.
constexpr const char* kBrokenOff = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 one 0\n3 0 1 2\n";

}  // namespace

class FilesGuiTest : public QObject {
    Q_OBJECT

private slots:
    void init() {
        QVERIFY(_files.isValid());
        _cube = _files.filePath("cube.off");
        writeText(_cube, kCubeOff);
        _tetra = _files.filePath("tetra.obj");
        writeText(_tetra, kTetraObj);
    }

    void cleanup() {
        _host.reset();
        _rig.stop();
    }

    void fileOpenLoadsAMeshThroughTheOperatorHost() {
        start();
        _chosen = _cube;
        QAction* open = _window->findChild<QAction*>(QStringLiteral("actionOpen"));
        QVERIFY(open != nullptr);
        QCOMPARE(open->shortcut(), QKeySequence(QKeySequence::Open));
        open->trigger();
        QCOMPARE(_asked, QStringLiteral("open"));
        QVERIFY2(_filter.contains(QStringLiteral("*.ply")) &&
                     _filter.contains(QStringLiteral("*.nbrec")),
                 qPrintable(_filter));
        const MeshKey cube = waitForMesh(8);
        QVERIFY(_core->world().mesh(cube) != nullptr);
        QCOMPARE(_core->world().mesh(cube)->graph().faceCount(), std::size_t(6));
        QCOMPARE(_window->fileMenu()->recentFiles().paths(), QStringList{_cube});
        // The Load Mesh panel shows the file it loaded.
        QTRY_VERIFY_WITH_TIMEOUT(pathEdit(nb::ops::widgets::kLoadPath) != nullptr &&
                                     pathEdit(nb::ops::widgets::kLoadPath)->text() == _cube,
                                 5000);
        // A second file opens beside the first.
        _window->fileMenu()->openFile(_tetra);
        QTRY_COMPARE_WITH_TIMEOUT(_core->world().meshes().size(), std::size_t(2), 10000);
        QCOMPARE(_window->fileMenu()->recentFiles().paths(), (QStringList{_tetra, _cube}));
    }

    void thePanelsFilePathWidgetOpensTheDialog() {
        start();
        QAction* load = findAction(_window->operatorMenu(OperatorMenu::Scene), "Load Mesh");
        QVERIFY(load != nullptr);
        load->trigger();
        QTRY_VERIFY_WITH_TIMEOUT(pathEdit(nb::ops::widgets::kLoadPath) != nullptr, 10000);
        auto* browse = _window->operatorPanel()->findChild<QToolButton*>(
            QStringLiteral("widget%1Browse").arg(nb::ops::widgets::kLoadPath));
        QVERIFY(browse != nullptr);
        _chosen = _tetra;
        browse->click();
        QCOMPARE(_asked, QStringLiteral("open"));
        QVERIFY2(_filter.contains(QStringLiteral("*.obj")), qPrintable(_filter));
        waitForMesh(4);
        // A typed path replaces the loaded mesh live (Load Mesh's result mesh).
        QLineEdit* edit = pathEdit(nb::ops::widgets::kLoadPath);
        edit->setFocus();
        edit->selectAll();
        QTest::keyClicks(edit, _cube);
        QTest::keyClick(edit, Qt::Key_Return);
        QTRY_COMPARE_WITH_TIMEOUT(_core->world().meshes().begin()->second->graph().vertexCount(),
                                  std::size_t(8), 10000);
        QCOMPARE(_core->world().meshes().size(), std::size_t(1));
    }

    void saveAsWritesTheSelectedMesh() {
        start();
        _window->fileMenu()->openFile(_cube);
        const MeshKey cube = waitForMesh(8);
        // Nothing selected: said at once, no dialog.
        _window->fileMenu()->saveAs();
        QVERIFY(_asked.isEmpty());
        QVERIFY2(_errors.size() == 1 && _errors[0].contains(QStringLiteral("select")),
                 qPrintable(_errors.join(u'|')));
        _core->world().setEntitySelected(nb::viewer::EntityKey::mesh(cube), true);
        _window->worldChanged();
        const QString target = _files.filePath("saved");  // no extension: .obj
        _chosen = target;
        QAction* save = _window->findChild<QAction*>(QStringLiteral("actionSaveAs"));
        QVERIFY(save != nullptr);
        save->trigger();
        QCOMPARE(_asked, QStringLiteral("save"));
        QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(target + ".obj"), 10000);
        QTRY_VERIFY_WITH_TIMEOUT(logged(LogLevel::Info, "Saved 'cube' to " + target + ".obj"),
                                 10000);
        QFile saved(target + ".obj");
        QVERIFY(saved.open(QIODevice::ReadOnly));
        const QString text = QTextStream(&saved).readAll();
        QCOMPARE(int(text.count(QRegularExpression(QStringLiteral("^v "),
                                                   QRegularExpression::MultilineOption))),
                 8);
        QCOMPARE(_window->fileMenu()->recentFiles().paths().front(), target + ".obj");
        // The saved file opens again.
        _window->fileMenu()->openFile(target + ".obj");
        QTRY_COMPARE_WITH_TIMEOUT(_core->world().meshes().size(), std::size_t(2), 10000);
    }

    void theSavePanelsButtonAsksWhereToSave() {
        start();
        _window->fileMenu()->openFile(_tetra);
        const MeshKey tetra = waitForMesh(4);
        _core->world().setEntitySelected(nb::viewer::EntityKey::mesh(tetra), true);
        _window->worldChanged();
        QAction* save = findAction(_window->operatorMenu(OperatorMenu::Scene), "Save Mesh");
        QVERIFY(save != nullptr);
        save->trigger();
        QTRY_VERIFY_WITH_TIMEOUT(
            _window->operatorPanel()->findChild<QToolButton*>(
                QStringLiteral("widget%1Browse").arg(nb::ops::widgets::kSavePath)) != nullptr,
            10000);
        const QString target = _files.filePath("tetra-copy.geom");
        _chosen = target;
        _window->operatorPanel()
            ->findChild<QToolButton*>(
                QStringLiteral("widget%1Browse").arg(nb::ops::widgets::kSavePath))
            ->click();
        QCOMPARE(_asked, QStringLiteral("save"));
        QVERIFY2(_filter.contains(QStringLiteral("*.geom")) &&
                     !_filter.contains(QStringLiteral("*.ply")),
                 qPrintable(_filter));
        QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(target), 10000);
        QCOMPARE(pathEdit(nb::ops::widgets::kSavePath)->text(), target);
    }

    void aBrokenFileShowsItsErrorInTheLogAndAMessageBox() {
        start(/*realErrorBox=*/true);
        const QString broken = _files.filePath("broken.off");
        writeText(broken, kBrokenOff);
        QVERIFY(_window->fileMenu()->openFile(broken));
        // The default box does not wait: the event loop runs on while it shows.
        QTRY_VERIFY_WITH_TIMEOUT(errorBox(broken + ":5:") != nullptr, 10000);
        QVERIFY(!errorBox(broken + ":5:")->isModal());
        QVERIFY(logged(LogLevel::Error, broken + ":5:"));
        QVERIFY(_core->world().meshes().empty());
        errorBox(broken + ":5:")->close();
        // Not a mesh file: refused by the viewer itself.
        const QString text = _files.filePath("notes.txt");
        writeText(text, "hello");
        QVERIFY(!_window->fileMenu()->openFile(text));
        QTRY_VERIFY_WITH_TIMEOUT(errorBox(QStringLiteral("not a mesh file")) != nullptr, 5000);
        QVERIFY(logged(LogLevel::Error, text + ": not a mesh file"));
    }

    void recentFilesAreKeptAndAMissingOneIsRemoved() {
        const QString settings = _files.filePath("nubuck.ini");
        {
            nb::viewer::ui::MainWindowOptions options;
            options.settingsPath = settings;
            start(false, options);
            _window->fileMenu()->openFile(_tetra);
            _window->fileMenu()->openFile(_cube);
            waitForMeshes(2);
            cleanup();
        }
        QCOMPARE(QSettings(settings, QSettings::IniFormat).value("files/recent").toStringList(),
                 (QStringList{_cube, _tetra}));
        nb::viewer::ui::MainWindowOptions options;
        options.settingsPath = settings;
        start(false, options);
        QMenu* recent = _window->fileMenu()->recentMenu();
        QCOMPARE(recent->actions().size(), qsizetype(2));
        QVERIFY(QFile::remove(_tetra));
        QAction* missing = recent->actions().at(1);
        QCOMPARE(missing->data().toString(), _tetra);
        missing->trigger();
        QTRY_COMPARE(_window->fileMenu()->recentFiles().paths(), QStringList{_cube});
        QTRY_COMPARE(recent->actions().size(), qsizetype(1));
        QVERIFY2(_errors.size() == 1 && _errors[0].contains(QStringLiteral("no longer exists")),
                 qPrintable(_errors.join(u'|')));
        recent->actions().at(0)->trigger();
        waitForMesh(8);
    }

    void filesDroppedOntoTheViewOpen() {
        start();
        auto* data = new QMimeData;
        data->setUrls({QUrl::fromLocalFile(_cube), QUrl::fromLocalFile(_tetra)});
        QWidget* view = _window->renderView();
        const QPointF at(view->width() / 2.0, view->height() / 2.0);
        QDragEnterEvent enter(at.toPoint(), Qt::CopyAction, data, Qt::LeftButton, {});
        QApplication::sendEvent(view, &enter);
        QVERIFY(enter.isAccepted());
        QDropEvent drop(at, Qt::CopyAction, data, Qt::LeftButton, {});
        QApplication::sendEvent(view, &drop);
        QVERIFY(drop.isAccepted());
        waitForMeshes(2);
        delete data;
    }

    void filesGivenToTheWindowWaitForTheOperatorHost() {
        nb::viewer::ui::MainWindowOptions options;
        options.filesToOpen = QStringList{_cube, _tetra};
        const std::string error = _rig.start(options);
        QVERIFY2(error.empty(), error.c_str());
        _core = _rig.core.get();
        _window = _rig.window.get();
        useTestDialogs(false);
        QTRY_COMPARE_WITH_TIMEOUT(_window->fileMenu()->waitingFiles().size(), qsizetype(2), 5000);
        startHost();
        waitForMeshes(2);
        QVERIFY(_window->fileMenu()->waitingFiles().isEmpty());
    }

private:
    void start(bool realErrorBox = false, nb::viewer::ui::MainWindowOptions options = {}) {
        const std::string error = _rig.start(options);
        QVERIFY2(error.empty(), error.c_str());
        _core = _rig.core.get();
        _window = _rig.window.get();
        useTestDialogs(realErrorBox);
        startHost();
    }

    void startHost() {
        _host = std::make_unique<nb::viewer::OperatorHostProcess>(
            *_core, _core->endpoint(), QStringLiteral(NUBUCK_OPERATORS_PROGRAM));
        _host->start();
        QTRY_VERIFY_WITH_TIMEOUT(
            findAction(_window->operatorMenu(OperatorMenu::Scene), "Load Mesh") != nullptr, 20000);
    }

    void useTestDialogs(bool realErrorBox) {
        _asked.clear();
        _errors.clear();
        FileDialogs& dialogs = _window->fileMenu()->dialogs();
        dialogs.open = [this](QWidget*, const QString&, const QString&, const QString& filter) {
            _asked = QStringLiteral("open");
            _filter = filter;
            return _chosen;
        };
        dialogs.save = [this](QWidget*, const QString&, const QString&, const QString& filter) {
            _asked = QStringLiteral("save");
            _filter = filter;
            return _chosen;
        };
        if (!realErrorBox) {
            dialogs.error = [this](QWidget*, const QString&, const QString& text) {
                _errors << text;
            };
        }
    }

    QLineEdit* pathEdit(std::uint32_t widget) const {
        return _window->operatorPanel()->findChild<QLineEdit*>(
            QStringLiteral("widget%1").arg(widget));
    }

    MeshKey waitForMesh(std::size_t vertices) {
        MeshKey found{};
        const auto has = [&] {
            for (const auto& [key, mesh] : _core->world().meshes()) {
                if (mesh->graph().vertexCount() == vertices) {
                    found = key;
                    return true;
                }
            }
            return false;
        };
        [&] { QTRY_VERIFY_WITH_TIMEOUT(has(), 10000); }();
        return found;
    }

    void waitForMeshes(std::size_t count) {
        QTRY_COMPARE_WITH_TIMEOUT(_core->world().meshes().size(), count, 10000);
    }

    bool logged(LogLevel level, const QString& text) const {
        for (const auto& entry : _core->log().entries()) {
            if (entry.level == level && QString::fromStdString(entry.text).contains(text)) {
                return true;
            }
        }
        return false;
    }

    QMessageBox* errorBox(const QString& text) const {
        for (auto* box : _window->findChildren<QMessageBox*>(QStringLiteral("fileErrorBox"))) {
            if (box->isVisible() && box->text().contains(text)) {
                return box;
            }
        }
        return nullptr;
    }

    QTemporaryDir _files;
    QString _cube;
    QString _tetra;
    QString _chosen;
    QString _asked;
    QString _filter;
    QStringList _errors;
    nb::viewer::testing::WindowRig _rig;
    ViewerCore* _core = nullptr;
    MainWindow* _window = nullptr;
    std::unique_ptr<nb::viewer::OperatorHostProcess> _host;
};

QTEST_MAIN(FilesGuiTest)
#include "files_gui_test.moc"
