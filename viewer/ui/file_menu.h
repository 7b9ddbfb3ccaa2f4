#pragma once

#include "viewer/ui/file_dialogs.h"
#include "viewer/ui/recent_files.h"
#include "viewer/world/operator_registry.h"

#include <QObject>
#include <QString>
#include <QStringList>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

class QMenu;
class QSettings;
class QWidget;

namespace nb::viewer {
class ViewerCore;
struct LogEntry;
}  // namespace nb::viewer

namespace nb::viewer::ui {

/// The files of the File menu: Open... (mesh files through the operator host's "Load Mesh",
/// recordings into the timeline), Save As... (the selected meshes through "Save Mesh"),
/// Recent Files, and the same opening for files dropped onto the view or named on the
/// command line. Loading and saving run in the client that registered those operators:
/// the menu invokes the operator and sends the path as a widget event of the file-path
/// widget in its panel, as a user choosing the file in the panel would. Mesh files asked
/// for before that client has registered wait for it.
///
/// A failure is logged and shown through FileDialogs::error: a file the viewer cannot
/// read or name, and an error or warning the client logs that names a file asked for.
/// Lives on the GUI thread; `core` and `window` must outlive it.
class FileMenu : public QObject {
    Q_OBJECT

public:
    /// What the window does for the menu: invoke an operator as its menus do, and play a
    /// recording into the timeline. Both return whether it happened.
    struct Window {
        std::function<bool(OperatorKey)> invokeOperator;
        std::function<bool(const QString&)> openRecording;
    };

    FileMenu(ViewerCore& core, QWidget* window, Window actions);

    /// Adds Open..., Open Recording..., Save As... and Recent Files to `file`.
    void addTo(QMenu* file);

    /// Opens each file: recordings (.nbrec) into the timeline, mesh files into new meshes.
    /// Returns whether every one was opened or is waiting for the operator host.
    bool openFiles(const QStringList& paths);
    bool openFile(const QString& path);
    /// Saves the selected meshes to `path` (its extension names the format). Returns
    /// whether the request went out.
    bool saveTo(const QString& path);
    /// Asks for a file and opens it / asks where to save and saves.
    void open();
    void saveAs();

    /// The window's operators changed: sends the mesh files that waited for Load Mesh.
    void operatorsChanged();
    /// Every log entry: shows an error naming a file asked for.
    void logAppended(const LogEntry& entry);

    /// The dialogs used here and by the operator panel (tests replace them).
    FileDialogs& dialogs() { return _dialogs; }
    const RecentFiles& recentFiles() const { return _recent; }
    QMenu* recentMenu() const { return _recentMenu; }
    /// Mesh files that wait for the operator host.
    const QStringList& waitingFiles() const { return _waiting; }

    void readSettings(const QSettings& settings);
    void writeSettings(QSettings& settings) const;

    /// The mesh files "Open..." lists (Load Mesh's own list once it registered).
    std::vector<std::string> meshExtensions() const;

private:
    std::optional<OperatorKey> findOperator(const std::string& label) const;
    std::optional<std::uint32_t> filePathWidget(OperatorKey op) const;
    // Invokes `label` and sends `path` to its file-path widget; false (and says why) when
    // that fails.
    bool request(const std::string& label, const QString& path);
    void fail(const QString& text);
    void rebuildRecentMenu();
    void openRecent(const QString& path);

    ViewerCore& _core;
    QWidget* _window;
    Window _actions;
    FileDialogs _dialogs = defaultFileDialogs();
    RecentFiles _recent;
    QMenu* _recentMenu = nullptr;
    QStringList _waiting;
    std::vector<std::string> _asked;  // paths sent to the operator host, newest last
};

}  // namespace nb::viewer::ui
