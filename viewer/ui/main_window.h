#pragma once

#include "viewer/core/config_variables.h"
#include "viewer/core/viewer_host.h"
#include "viewer/tools/operator_input.h"
#include "viewer/tools/selection_tool.h"
#include "viewer/tools/world_picking.h"
#include "viewer/ui/video_export_dialog.h"
#include "viewer/world/entity_properties.h"
#include "viewer/world/operator_registry.h"

#include <QMainWindow>
#include <QString>
#include <QStringList>

#include <map>
#include <memory>
#include <optional>

class QAction;
class QDockWidget;
class QLabel;
class QTimer;
class QMenu;
class QPushButton;

namespace nb::viewer {
class ViewerCore;
}

namespace nb::viewer::ui {

class ConsoleWidget;
class FileMenu;
class LogWidget;
class OperatorPanel;
class Inspector;
class Outliner;
class PlacementFields;
class StatusProgress;
class RenderView;
class StepControls;
class TimelineBar;

/// Defaults of the console's screenshot_dir and screenshot_scale variables.
struct MainWindowOptions {
    /// Where F12 saves screenshots; empty = the current directory.
    QString screenshotDir;
    /// F12 screenshots are this many times the render view's size.
    int screenshotScale = 1;
    /// Where the window keeps its settings between runs (an INI file: window geometry,
    /// dock layout, console variables that differ from their defaults); empty = none are
    /// read or written. `nubuck` passes defaultSettingsPath().
    QString settingsPath;
    /// A recording to open in the timeline once the window runs (`nubuck run.nbrec`).
    QString recordingToOpen;
    /// Mesh files to open once the operator host has registered Load Mesh
    /// (`nubuck a.obj b.off`).
    QStringList filesToOpen;
};

/// The settings file of `nubuck` ($XDG_CONFIG_HOME/nubuck/nubuck.ini, as QSettings puts it).
QString defaultSettingsPath();

/// The viewer's main window and its ViewerHost: the render view in the middle, the
/// outliner and the log docked beside it, the connections in the status bar, and the
/// Scene, Object, Vertex and Algorithms menus filled with the operators that clients
/// registered. Choosing one sends Event.operator_invoked to its client through
/// ViewerCore::sendEvent. The right mouse button in the render view and clicks in the
/// outliner select meshes, and drag vertices of meshes with a vertex editor (see
/// SelectionTool); mouse and keys in the render view also reach the active operator's
/// client (OperatorInput). The "Operator" dock shows the panel of the active operator (or,
/// when none is active, of the most recently invoked one that is still registered). An
/// invoked algorithm blocks the other operators' menu entries until it finishes or the
/// "Pop operator" button above its panel ends it. A View menu
/// holds the camera actions and the screenshot (F12); the File menu opens and saves files
/// (FileMenu), and files dropped onto the view open as File > Open does. The Stepping toolbar (and
/// the Step menu) answers the step checkpoints clients wait at (StepControls).
///
/// The core calls the ViewerHost methods on the GUI thread; the window reads the core's
/// models there. `core` must outlive the window. The owner installs the window as the
/// core's host (ViewerCore::setHost, directly or behind a forwarding host) and removes
/// it before destroying the window.
class MainWindow : public QMainWindow, public ViewerHost {
    Q_OBJECT

public:
    explicit MainWindow(ViewerCore& core, MainWindowOptions options = {},
                        QWidget* parent = nullptr);
    /// Writes the settings (see MainWindowOptions::settingsPath).
    ~MainWindow() override;
    void saveSettings();
    /// Whether the settings gave the window its size and place.
    bool restoredGeometry() const { return _restoredGeometry; }

    RenderView* renderView() const { return _renderView; }
    Outliner* outliner() const { return _outliner; }
    Inspector* inspector() const { return _inspector; }
    PlacementFields* placementFields() const { return _placement; }
    StatusProgress* statusProgress() const { return _progress; }
    LogWidget* logWidget() const { return _log; }
    QLabel* connectionsLabel() const { return _connections; }
    OperatorPanel* operatorPanel() const { return _operatorPanel; }
    QDockWidget* operatorDock() const { return _operatorDock; }
    /// "Pop operator" above the panel: visible while an algorithm runs; ends it.
    QPushButton* popButton() const { return _popButton; }
    /// Step, Next Phase, Run, Abort for the oldest waiting step checkpoint.
    StepControls* stepControls() const { return _stepControls; }
    /// The timeline under the view (TimelineBar) and the banner over the view while it
    /// shows a step of the past.
    TimelineBar* timeline() const { return _timeline; }
    QLabel* pastBanner() const { return _pastBanner; }
    /// Edit Mode (Tab in the render view, or the button in the status bar): checked in edit
    /// mode, where a right click selects vertices of the selected meshes (SelectionTool).
    QAction* editModeAction() const { return _editMode; }
    /// The status bar's text that names the mode.
    QLabel* modeLabel() const { return _modeLabel; }
    /// The menu that shows operators of `menu` (Unspecified ones go to Algorithms).
    QMenu* operatorMenu(OperatorMenu menu) const;
    /// The console (a tab beside the log) and the configuration variables it sets:
    /// r_lightingModel, r_ambient, r_bgTop, r_bgBottom, r_grid, cam_fovY, screenshot_width,
    /// screenshot_height, screenshot_keepAspect, screenshot_scale, screenshot_dir.
    ConsoleWidget* console() const { return _console; }
    ConfigVariables& configVariables() { return _variables; }
    /// Lectures: the status bar's lecture state (a student's presenter, state, position,
    /// how far behind; a presenter's join line), and the student's "Follow presenter"
    /// toggle (checked: the camera follows the presenter's; unchecked: free to orbit).
    QLabel* lectureLabel() const { return _lectureLabel; }
    QAction* followPresenterAction() const { return _followPresenter; }
    /// A student's marker of the presenter's cursor, over the render view.
    QLabel* presenterPointerMarker() const { return _pointerMarker; }
    /// Starts presenting a lecture on `endpoint` (the Lecture menu, the console's
    /// `lecture` variable); logs the join line, or the reason it failed.
    bool startLecture(const QString& endpoint);

    /// Saves a screenshot of the render view (F12; Shift+F12 as SVG) into the screenshot
    /// folder, named by the time, and logs where. Returns the path, or empty on failure
    /// (logged).
    QString saveScreenshot(ImageFormat format = ImageFormat::Png);

    /// Plays a client's recording (NUBUCK_RECORD) into the timeline at once (File > Open
    /// Recording, `nubuck run.nbrec`): its steps can then be gone through. Logs how many
    /// steps it added, or why the file could not be read; returns whether it was read.
    bool openRecording(const QString& path);
    /// File > Open..., Save As..., Recent Files and the files dropped onto the view; its
    /// FileDialogs also serve the operator panel's file-path widgets.
    FileMenu* fileMenu() const { return _files; }

    /// File > Export Video...: asks what to render (VideoExportDialog), then renders it
    /// offline with a progress dialog and Cancel (exportVideo(settings)).
    void exportVideo();
    /// Renders steps of the timeline or a recording into a video file with a progress
    /// dialog (video_export.h); logs where it went, or why not (a cancel removes the
    /// file). Timeline frames use the view's camera. Returns whether it was written.
    bool exportVideo(const VideoExportSettings& settings);
    QAction* exportVideoAction() const { return _exportVideo; }

    // --- ViewerHost ------------------------------------------------------------------
    void worldChanged() override;
    void logAppended(const LogEntry& entry) override;
    void operatorsChanged() override;
    void panelChanged(OperatorKey op) override;
    void widgetUpdated(const WidgetUpdate& update) override;
    void connectionsChanged() override;
    bool stepCheckpointReached(const StepCheckpointInfo& checkpoint) override;
    void clientDisconnected(SessionId session) override;
    ScreenshotResult takeScreenshot(const ScreenshotRequest& request) override;
    /// The same; with `showProgress` (F12, Shift+F12) a screenshot of several tiles shows
    /// its progress in the status bar and Cancel stops it (the event loop runs between
    /// tiles, so this is never used for a client's request).
    ScreenshotResult takeScreenshot(const ScreenshotRequest& request, bool showProgress);
    /// A client's VideoQuery, rendered with the view's camera; no progress dialog (its
    /// events would reach the core inside this call), refused while a File > Export
    /// Video... runs.
    VideoResult saveVideo(const VideoRequest& request, History& history) override;
    std::optional<CameraState> camera() const override;
    std::optional<PointerState> pointer() const override;
    std::string setCamera(const CameraState& camera, bool frameScene) override;

private:
    void buildMenus();
    void rebuildOperatorMenus();
    bool invokeOperator(OperatorKey key);
    void popRunningOperator();
    void showOperatorPanel();
    void applyEdit(MeshKey mesh, const MeshPropertiesUpdate& update);
    void buildModeSwitch();
    // The status bar line of a running grab or drag: its axis, its typed number, its keys.
    void showGrabStatus();
    // The Inspector's numeric entry: the selection's centre to `text` on `axis`.
    void placeSelection(int axis, const QString& text);
    void addConfigVariables();
    void restoreSettings();
    // The r_stats readout: "frame 4.2 ms, 1.2 M triangles, 30 k edges, 0 B uploaded, ..."
    std::string frameStatsText() const;
    void refreshFrameStats();
    void buildLectureControls();
    void refreshLecture();
    // True (and says why) when the world shown is read-only: a lecture's copy, or a step
    // of the history.
    bool refuseEdit();
    // The timeline moved: the view shows another world (a step of the past, or live).
    void shownWorldChanged();

    ViewerCore& _core;
    MainWindowOptions _options;
    bool _restoredGeometry = false;
    RenderView* _renderView = nullptr;
    Outliner* _outliner = nullptr;
    Inspector* _inspector = nullptr;
    PlacementFields* _placement = nullptr;  // the Inspector's numeric entry
    StatusProgress* _progress = nullptr;    // long work in the status bar, with Cancel
    LogWidget* _log = nullptr;
    ConfigVariables _variables;
    FileMenu* _files = nullptr;
    ConsoleWidget* _console = nullptr;
    QLabel* _connections = nullptr;
    QLabel* _frameStats = nullptr;  // r_stats 1: frame time, triangles, uploads
    QAction* _editMode = nullptr;
    QAction* _grid = nullptr;       // View > Grid and Axes, the r_grid variable
    bool _grabStatusShown = false;  // the status bar shows a grab's line
    QLabel* _modeLabel = nullptr;
    OperatorPanel* _operatorPanel = nullptr;
    QDockWidget* _operatorDock = nullptr;
    QPushButton* _popButton = nullptr;  // shown while an algorithm runs
    StepControls* _stepControls = nullptr;
    TimelineBar* _timeline = nullptr;
    QLabel* _pastBanner = nullptr;
    std::optional<std::size_t> _highlightedPosition;  // the step the highlights are of
    QAction* _exportVideo = nullptr;
    bool _exportingVideo = false;  // File > Export Video... is rendering
    tools::WorldPicker _picker;    // one pick per click for the selection and the operator's input
    std::unique_ptr<tools::SelectionTool> _selection;
    std::unique_ptr<tools::OperatorInput> _operatorInput;
    QTimer* _moveFlush = nullptr;  // sends the operator's coalesced mouse move
    std::optional<OperatorKey> _lastInvoked;
    std::map<OperatorMenu, QMenu*> _menus;
    QLabel* _lectureLabel = nullptr;
    QAction* _followPresenter = nullptr;
    QLabel* _pointerMarker = nullptr;
};

}  // namespace nb::viewer::ui
