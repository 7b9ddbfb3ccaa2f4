#include "viewer/ui/main_window.h"

#include "viewer/render/frame_look.h"
#include "viewer/render/rgba_image.h"
#include "viewer/scene/camera_state.h"
#include "viewer/scene/screenshot_delivery.h"
#include "viewer/tools/operator_input.h"
#include "viewer/tools/selection_tool.h"
#include "viewer/ui/console_widget.h"
#include "viewer/ui/file_menu.h"
#include "viewer/ui/inspector.h"
#include "viewer/ui/log_widget.h"
#include "viewer/ui/operator_panel.h"
#include "viewer/ui/outliner.h"
#include "viewer/ui/placement_fields.h"
#include "viewer/ui/render_view.h"
#include "viewer/ui/status_progress.h"
#include "viewer/ui/step_controls.h"
#include "viewer/ui/timeline_bar.h"
#include "viewer/ui/video_export.h"
#include "viewer/world/exact_offset.h"

#include "viewer/core/recording_player.h"
#include "viewer/core/viewer_core.h"
#include "viewer/headless/history_video.h"

#include <QAction>
#include <QClipboard>
#include <QCursor>
#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QGuiApplication>
#include <QInputDialog>
#include <QKeySequence>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QOpenGLContext>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QSignalBlocker>
#include <QStatusBar>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>
#include <cstdio>

#include <algorithm>
#include <cmath>

namespace nb::viewer::ui {

MainWindow::MainWindow(ViewerCore& core, MainWindowOptions options, QWidget* parent)
    : QMainWindow(parent), _core(core), _options(std::move(options)) {
    setWindowTitle(tr("Nubuck"));
    _renderView = new RenderView(_core.world(), this);
    _renderView->setObjectName(QStringLiteral("renderView"));
    // The banner over the view says when it shows a step of the past.
    _pastBanner = new QLabel(this);
    _pastBanner->setObjectName(QStringLiteral("pastBanner"));
    _pastBanner->setTextFormat(Qt::PlainText);
    _pastBanner->setWordWrap(true);
    _pastBanner->setStyleSheet(
        QStringLiteral("QLabel { background: #ffb347; color: black; padding: 4px; }"));
    _pastBanner->hide();
    auto* central = new QWidget(this);
    auto* centralLayout = new QVBoxLayout(central);
    centralLayout->setContentsMargins(0, 0, 0, 0);
    centralLayout->setSpacing(0);
    centralLayout->addWidget(_pastBanner);
    centralLayout->addWidget(_renderView, 1);
    setCentralWidget(central);
    connect(_renderView, &RenderView::renderError, this, [this](const QString& message) {
        _core.logMessage(LogLevel::Error, message.toStdString());
    });

    // Docks named after their widget ("outliner" lives in "outlinerDock").
    auto dock = [this](QWidget* widget, const QString& name, const QString& title,
                       Qt::DockWidgetArea area) {
        widget->setObjectName(name);
        auto* d = new QDockWidget(title, this);
        d->setObjectName(name + QStringLiteral("Dock"));
        d->setWidget(widget);
        addDockWidget(area, d);
        return d;
    };
    _outliner = new Outliner(this);
    QDockWidget* outlinerDock =
        dock(_outliner, QStringLiteral("outliner"), tr("Outliner"), Qt::RightDockWidgetArea);
    connect(_outliner, &Outliner::propertiesEdited, this, &MainWindow::applyEdit);
    // The inspector shares the outliner's place, as a tab behind it.
    // Under the report, the numeric entry of the selection's centre.
    auto* inspectorPanel = new QWidget(this);
    auto* inspectorLayout = new QVBoxLayout(inspectorPanel);
    inspectorLayout->setContentsMargins(0, 0, 0, 0);
    _inspector = new Inspector(_core.world(), inspectorPanel);
    _inspector->setHistory(&_core.history());
    _placement = new PlacementFields(inspectorPanel);
    _placement->setObjectName(QStringLiteral("placement"));
    inspectorLayout->addWidget(_inspector, 1);
    inspectorLayout->addWidget(_placement);
    QDockWidget* inspectorDock =
        dock(inspectorPanel, QStringLiteral("inspector"), tr("Inspector"), Qt::RightDockWidgetArea);
    inspectorPanel->setObjectName(QStringLiteral("inspectorPanel"));
    _inspector->setObjectName(QStringLiteral("inspector"));
    connect(_placement, &PlacementFields::placeRequested, this, &MainWindow::placeSelection);
    tabifyDockWidget(outlinerDock, inspectorDock);
    outlinerDock->raise();
    connect(inspectorDock, &QDockWidget::visibilityChanged, _inspector, &Inspector::setShown);

    _selection = std::make_unique<tools::SelectionTool>(_core, _picker);
    connect(_renderView, &RenderView::rightPressed, this, [this](QPointF at, bool shift) {
        if (refuseEdit()) {
            return;
        }
        if (_selection->press(_renderView->pickView(), {float(at.x()), float(at.y())}, shift)) {
            worldChanged();
        }
    });
    // A drag with the right button held and a grab's cursor moves do the same.
    auto dragTo = [this](QPointF at, bool snap) {
        if (_selection->drag(_renderView->pickView(), {float(at.x()), float(at.y())}, snap)) {
            worldChanged();
        }
        showGrabStatus();
    };
    connect(_renderView, &RenderView::rightDragged, this, dragTo);
    connect(_renderView, &RenderView::rightReleased, this, [this] {
        _selection->release();
        showGrabStatus();
    });
    connect(_renderView, &RenderView::grabKey, this, [this](QPointF at) {
        if (refuseEdit()) {
            return;
        }
        _renderView->setGrabbing(
            _selection->grab(_renderView->pickView(), {float(at.x()), float(at.y())}));
    });
    connect(_renderView, &RenderView::grabMoved, this, dragTo);
    // A handle of the gizmo: a grab constrained to its axis, held while the button is.
    connect(_renderView, &RenderView::gizmoPressed, this, [this](QPointF at, int axis) {
        if (refuseEdit()) {
            return;
        }
        const tools::PickView view = _renderView->pickView();
        if (_selection->grab(view, {float(at.x()), float(at.y())})) {
            _selection->constrainToAxis(view, axis);
            _renderView->setGrabbing(true);
        }
        showGrabStatus();
        worldChanged();
    });
    connect(_renderView, &RenderView::gizmoModeKey, this, [this](int mode) {
        using Kind = tools::SelectionTool::MoveKind;
        _selection->setMoveKind(mode == 3   ? Kind::Rotate
                                : mode == 2 ? Kind::Scale
                                            : Kind::Translate);
        statusBar()->showMessage(mode == 3   ? tr("Gizmo: rotate (1: translate, 2: scale)")
                                 : mode == 2 ? tr("Gizmo: scale (1: translate, 3: rotate)")
                                             : tr("Gizmo: translate (2: scale, 3: rotate)"),
                                 3000);
        worldChanged();
    });
    connect(_renderView, &RenderView::grabAxis, this, [this](int axis) {
        if (_selection->constrainToAxis(_renderView->pickView(), axis)) {
            worldChanged();
        }
        showGrabStatus();
    });
    connect(_renderView, &RenderView::grabTyped, this, [this](char character) {
        if (_selection->typeCharacter(character)) {
            worldChanged();
        }
        showGrabStatus();
    });
    connect(_renderView, &RenderView::grabEnded, this, [this](bool keep) {
        _renderView->setGrabbing(false);
        if (keep) {
            _selection->release();
        } else if (_selection->cancel()) {
            worldChanged();
        }
        showGrabStatus();
    });
    _operatorInput = std::make_unique<tools::OperatorInput>(_core, _picker);
    _moveFlush = new QTimer(this);
    _moveFlush->setSingleShot(true);
    _moveFlush->setInterval(16);
    connect(_moveFlush, &QTimer::timeout, this, [this] { _operatorInput->flushMove(); });
    connect(_renderView, &RenderView::operatorMouse, this, [this](const MouseEventData& event) {
        if (_operatorInput->mouse(_renderView->pickView(), event)) {
            _moveFlush->start();
        }
    });
    connect(_renderView, &RenderView::operatorKey, this,
            [this](const KeyEventData& event) { _operatorInput->key(event); });
    connect(_outliner, &Outliner::meshClicked, this, [this](MeshKey mesh, bool shift) {
        _selection->selectMesh(mesh, shift);
        worldChanged();
    });

    _timeline = new TimelineBar(_core, this);
    QDockWidget* timelineDock =
        dock(_timeline, QStringLiteral("timeline"), tr("Timeline"), Qt::BottomDockWidgetArea);
    connect(_timeline, &TimelineBar::shownChanged, this, &MainWindow::shownWorldChanged);

    _log = new LogWidget(this);
    QDockWidget* logDock = dock(_log, QStringLiteral("log"), tr("Log"), Qt::BottomDockWidgetArea);
    splitDockWidget(timelineDock, logDock, Qt::Vertical);
    // The console is a tab behind the log.
    addConfigVariables();
    _console = new ConsoleWidget(_variables, this);
    QDockWidget* consoleDock =
        dock(_console, QStringLiteral("console"), tr("Console"), Qt::BottomDockWidgetArea);
    tabifyDockWidget(logDock, consoleDock);
    logDock->raise();

    _files = new FileMenu(_core, this,
                          {[this](OperatorKey key) { return invokeOperator(key); },
                           [this](const QString& path) { return openRecording(path); }});
    connect(_renderView, &RenderView::filesDropped, _files, &FileMenu::openFiles);
    _operatorPanel = new OperatorPanel(_core, _files->dialogs(), this);
    _operatorPanel->setObjectName(QStringLiteral("operatorPanel"));
    _operatorDock = new QDockWidget(tr("Operator"), this);
    _operatorDock->setObjectName(QStringLiteral("operatorDock"));
    // Long panels scroll instead of stretching the dock past the window.
    auto* operatorScroll = new QScrollArea(this);
    operatorScroll->setWidgetResizable(true);
    operatorScroll->setFrameShape(QFrame::NoFrame);
    operatorScroll->setWidget(_operatorPanel);
    // While an algorithm runs, every other operator is blocked until it is popped.
    _popButton = new QPushButton(tr("Pop operator"), this);
    _popButton->setObjectName(QStringLiteral("popOperator"));
    _popButton->setVisible(false);
    connect(_popButton, &QPushButton::clicked, this, &MainWindow::popRunningOperator);
    auto* operatorArea = new QWidget(this);
    auto* operatorLayout = new QVBoxLayout(operatorArea);
    operatorLayout->setContentsMargins(0, 0, 0, 0);
    operatorLayout->addWidget(_popButton);
    operatorLayout->addWidget(operatorScroll, 1);
    _operatorDock->setWidget(operatorArea);
    addDockWidget(Qt::RightDockWidgetArea, _operatorDock);

    _stepControls = new StepControls(_core, this);
    addToolBar(Qt::TopToolBarArea, _stepControls);
    // F10 while the past is shown steps through the history towards the live end.
    _stepControls->setPastStep([this] { return _timeline->stepForward(); });
    // Shown from the first checkpoint a client waits at on (the Step menu is always
    // there): measured with a million-triangle mesh on a software renderer, the window
    // was about 20 MB larger in memory while the toolbar showed.
    _stepControls->hide();

    _connections = new QLabel(this);
    _connections->setObjectName(QStringLiteral("connections"));
    _frameStats = new QLabel(this);
    _frameStats->setObjectName(QStringLiteral("frameStats"));
    _frameStats->hide();
    statusBar()->addPermanentWidget(_frameStats);
    _progress = new StatusProgress(this);
    _progress->setObjectName(QStringLiteral("statusProgress"));
    statusBar()->addPermanentWidget(_progress);
    _console->addCommand("r_stats", [this](std::string_view arguments) -> std::string {
        if (arguments == "1" || arguments == "0") {
            _frameStats->setVisible(arguments == "1");
            refreshFrameStats();
            return arguments == "1" ? "r_stats shown in the status bar" : "r_stats hidden";
        }
        if (!arguments.empty())
            return "r_stats: frame time, triangles and uploads; r_stats 1 shows them in the "
                   "status bar, r_stats 0 hides them";
        return frameStatsText();
    });
    buildModeSwitch();
    statusBar()->addPermanentWidget(_connections, 1);

    buildMenus();
    buildLectureControls();
    resize(1100, 760);
    // The endpoint is known only once the core is started, which may be after the window
    // exists; sessions also time out without an event to the host. Refresh the status.
    auto* statusTimer = new QTimer(this);
    connect(statusTimer, &QTimer::timeout, this, &MainWindow::connectionsChanged);
    connect(statusTimer, &QTimer::timeout, this, &MainWindow::refreshLecture);
    connect(statusTimer, &QTimer::timeout, this, &MainWindow::refreshFrameStats);
    statusTimer->start(1000);
    // Whatever happened before the window existed.
    _log->appendNew(_core.log());
    operatorsChanged();
    connectionsChanged();
    worldChanged();
    restoreSettings();
    if (!_options.recordingToOpen.isEmpty()) {
        // Once the event loop runs (the core is started and the window is its host).
        QTimer::singleShot(0, this, [this] { openRecording(_options.recordingToOpen); });
    }
    if (!_options.filesToOpen.isEmpty()) {
        QTimer::singleShot(0, this, [this] { _files->openFiles(_options.filesToOpen); });
    }
}

MainWindow::~MainWindow() {
    saveSettings();
    _core.setHost(nullptr);
}

namespace {

std::string countText(std::uint64_t n) {
    char text[32];
    if (n >= 1000000)
        std::snprintf(text, sizeof text, "%.1f M", double(n) / 1e6);
    else if (n >= 10000)
        std::snprintf(text, sizeof text, "%.0f k", double(n) / 1e3);
    else
        std::snprintf(text, sizeof text, "%llu", static_cast<unsigned long long>(n));
    return text;
}

std::string bytesText(std::uint64_t n) {
    char text[32];
    if (n >= (1u << 20))
        std::snprintf(text, sizeof text, "%.1f MiB", double(n) / double(1u << 20));
    else if (n >= 1024)
        std::snprintf(text, sizeof text, "%.0f KiB", double(n) / 1024.0);
    else
        std::snprintf(text, sizeof text, "%llu B", static_cast<unsigned long long>(n));
    return text;
}

}  // namespace

std::string MainWindow::frameStatsText() const {
    const render::FrameStats& f = _renderView->lastFrame();
    char ms[32];
    std::snprintf(ms, sizeof ms, "%.1f ms", _renderView->frameMilliseconds());
    return std::string("frame ") + ms + ", " + countText(f.triangles) + " triangles, " +
           countText(f.edges) + " edges, " + countText(f.points) + " points, " +
           bytesText(f.uploadedBytes) + " uploaded, " + bytesText(f.gpuBytes) + " on the GPU";
}

void MainWindow::refreshFrameStats() {
    if (_frameStats->isVisible())
        _frameStats->setText(QString::fromStdString(frameStatsText()));
}

QString defaultSettingsPath() {
    return QSettings(QSettings::IniFormat, QSettings::UserScope, QStringLiteral("nubuck"),
                     QStringLiteral("nubuck"))
        .fileName();
}

void MainWindow::restoreSettings() {
    if (_options.settingsPath.isEmpty())
        return;
    QSettings settings(_options.settingsPath, QSettings::IniFormat);
    if (settings.status() != QSettings::NoError) {
        _core.logMessage(LogLevel::Warning, "cannot read the settings " +
                                                _options.settingsPath.toStdString() +
                                                "; starting from the defaults");
        return;
    }
    if (const QByteArray geometry = settings.value("window/geometry").toByteArray();
        !geometry.isEmpty())
        _restoredGeometry = restoreGeometry(geometry);
    if (const QByteArray state = settings.value("window/state").toByteArray(); !state.isEmpty())
        restoreState(state);
    settings.beginGroup("console");
    for (const QString& name : settings.childKeys()) {
        const std::string error =
            _variables.set(name.toStdString(), settings.value(name).toString().toStdString());
        if (!error.empty()) {
            _core.logMessage(LogLevel::Warning,
                             "settings: " + name.toStdString() + " not restored: " + error);
        }
    }
    settings.endGroup();
    _files->readSettings(settings);
}

void MainWindow::saveSettings() {
    if (_options.settingsPath.isEmpty())
        return;
    QSettings settings(_options.settingsPath, QSettings::IniFormat);
    settings.setValue("window/geometry", saveGeometry());
    settings.setValue("window/state", saveState());
    settings.remove("console");
    settings.beginGroup("console");
    for (const ConfigVariable* v : _variables.matching("")) {
        if (v->value != v->defaultValue)
            settings.setValue(QString::fromStdString(v->name), QString::fromStdString(v->value));
    }
    settings.endGroup();
    _files->writeSettings(settings);
    settings.sync();
    if (settings.status() != QSettings::NoError) {
        _core.logMessage(LogLevel::Warning,
                         "cannot write the settings " + _options.settingsPath.toStdString());
    }
}

void MainWindow::buildMenus() {
    const std::pair<OperatorMenu, QString> menus[] = {{OperatorMenu::Scene, tr("&Scene")},
                                                      {OperatorMenu::Object, tr("&Object")},
                                                      {OperatorMenu::Vertex, tr("&Vertex")},
                                                      {OperatorMenu::Algorithm, tr("&Algorithms")}};
    for (const auto& [kind, title] : menus) {
        QMenu* menu = menuBar()->addMenu(title);
        menu->setObjectName(QStringLiteral("menu%1").arg(int(kind)));
        _menus[kind] = menu;
    }
    QMenu* file = menuBar()->addMenu(tr("&File"));
    file->setObjectName(QStringLiteral("menuFile"));
    _files->addTo(file);
    file->addSeparator();
    _exportVideo = file->addAction(tr("Export &Video..."), this, [this] { exportVideo(); });
    _exportVideo->setObjectName(QStringLiteral("actionExportVideo"));
    _exportVideo->setStatusTip(
        tr("Render steps of the timeline, or a recording, into an MP4 or "
           "WebM file"));
    file->addSeparator();
    file->addAction(tr("&Quit"), this, &QWidget::close, QKeySequence::Quit);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    view->setObjectName(QStringLiteral("menuView"));
    QAction* frame =
        view->addAction(tr("&Frame Scene"), this, [this] { _renderView->frameScene(); });
    frame->setShortcut(QKeySequence(Qt::Key_Home));
    frame->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    view->addAction(tr("&Reset Camera"), this, [this] {
        _renderView->camera().reset();
        _renderView->update();
    });
    _grid = view->addAction(tr("&Grid and Axes"));
    _grid->setObjectName(QStringLiteral("actionGrid"));
    _grid->setCheckable(true);
    _grid->setChecked(_renderView->gridVisible());
    _grid->setToolTip(tr("The ground grid and the x, y, z axes (console: r_grid)"));
    connect(_grid, &QAction::toggled, this,
            [this](bool on) { _variables.set("r_grid", on ? "1" : "0"); });
    view->addSeparator();
    view->addAction(_editMode);
    // A and Alt+A belong to the render view (elsewhere they are typed text).
    auto selectAction = [this, view](const QString& text, const QString& name,
                                     const QKeySequence& keys, bool all) {
        QAction* action = view->addAction(text, this, [this, all] {
            if (!refuseEdit() && (all ? _selection->selectAll() : _selection->selectNone())) {
                worldChanged();
            }
        });
        action->setObjectName(name);
        action->setShortcut(keys);
        action->setShortcutContext(Qt::WidgetShortcut);
        action->setToolTip(
            tr("Object mode: all meshes; edit mode: the vertices of the "
               "selected meshes"));
        _renderView->addAction(action);
    };
    selectAction(tr("Select &All"), QStringLiteral("actionSelectAll"), QKeySequence(Qt::Key_A),
                 true);
    selectAction(tr("Select &None"), QStringLiteral("actionSelectNone"),
                 QKeySequence(Qt::ALT | Qt::Key_A), false);
    view->addSeparator();
    QAction* screenshot =
        view->addAction(tr("Save &Screenshot"), this, [this] { saveScreenshot(); });
    screenshot->setObjectName(QStringLiteral("actionScreenshot"));
    screenshot->setShortcut(QKeySequence(Qt::Key_F12));
    screenshot->setShortcutContext(Qt::ApplicationShortcut);
    QAction* svg =
        view->addAction(tr("Export S&VG"), this, [this] { saveScreenshot(ImageFormat::Svg); });
    svg->setObjectName(QStringLiteral("actionExportSvg"));
    svg->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_F12));
    svg->setShortcutContext(Qt::ApplicationShortcut);
    svg->setToolTip(tr("Save the view as an SVG drawing, hidden lines removed"));
    QMenu* step = menuBar()->addMenu(tr("S&tep"));
    step->setObjectName(QStringLiteral("menuStep"));
    step->addActions({_stepControls->stepAction(), _stepControls->nextPhaseAction(),
                      _stepControls->runAction()});
    step->addSeparator();
    step->addAction(_stepControls->abortAction());
}

void MainWindow::showGrabStatus() {
    if (!_selection->hasDrag()) {
        if (_grabStatusShown) {  // other messages (e.g. why editing is off) stay
            statusBar()->clearMessage();
            _grabStatusShown = false;
        }
        return;
    }
    _grabStatusShown = true;
    static const char* const kAxes[] = {"x", "y", "z"};
    const int axis = _selection->constrainedAxis();
    const std::string typed = _selection->typedText();
    using Kind = tools::SelectionTool::MoveKind;
    const Kind kind = _selection->moveKind();
    QString text = kind == Kind::Scale    ? tr("Scale")
                   : kind == Kind::Rotate ? tr("Rotate")
                                          : tr("Move");
    if (axis >= 0 || !typed.empty()) {
        // The axis a typed number applies to when none is chosen.
        const char* free = kind == Kind::Scale ? "xyz" : kind == Kind::Rotate ? "z" : "x";
        text += QStringLiteral(" %1: %2").arg(
            QString::fromLatin1(axis >= 0 ? kAxes[axis] : free),
            typed.empty() ? (kind == Kind::Rotate ? tr("(type degrees)") : tr("(type a number)"))
                          : QString::fromStdString(typed));
    }
    statusBar()->showMessage(
        text + tr("  —  X/Y/Z axis, Ctrl snaps, Enter or left click keeps, Esc cancels"));
}

void MainWindow::placeSelection(int axis, const QString& text) {
    if (refuseEdit()) {
        return;
    }
    const std::string typed = text.trimmed().toStdString();
    // A decimal ("-0.25") or a rational ("1/3").
    auto value = ExactOffset::fromDecimal(typed);
    if (!value && typed.find('/') != std::string::npos) {
        value = ExactOffset::ofCoordinate(typed, 0.0);
    }
    std::string why;
    if (!value) {
        why = "'" + typed + "' is not a number (2, -0.25 or 1/3)";
    } else if (_selection->placeCenter(axis, *value, &why)) {
        statusBar()->showMessage(tr("Moved the selection's centre to %1 = %2")
                                     .arg(QLatin1Char("xyz"[axis]))
                                     .arg(QString::fromStdString(value->text())),
                                 3000);
        worldChanged();
        return;
    }
    statusBar()->showMessage(tr("Cannot place the selection: %1").arg(QString::fromStdString(why)),
                             5000);
    worldChanged();  // the fields show the centre again
}

void MainWindow::buildModeSwitch() {
    _editMode = new QAction(tr("Edit Mode"), this);
    _editMode->setObjectName(QStringLiteral("actionEditMode"));
    _editMode->setCheckable(true);
    _editMode->setToolTip(tr("Object mode / edit mode (Tab)"));
    // Tab belongs to the render view (elsewhere it still moves the focus).
    _editMode->setShortcut(QKeySequence(Qt::Key_Tab));
    _editMode->setShortcutContext(Qt::WidgetShortcut);
    _renderView->addAction(_editMode);
    auto* button = new QToolButton(this);
    button->setObjectName(QStringLiteral("editModeButton"));
    button->setDefaultAction(_editMode);
    _modeLabel = new QLabel(this);
    _modeLabel->setObjectName(QStringLiteral("modeLabel"));
    statusBar()->addWidget(button);
    statusBar()->addWidget(_modeLabel);
    auto show = [this](bool edit) {
        _modeLabel->setText(edit ? tr("Edit mode: right click selects vertices of the selected "
                                      "meshes, Shift adds")
                                 : tr("Object mode: right click selects meshes, Shift adds"));
    };
    show(false);
    connect(_editMode, &QAction::toggled, this, [this, show](bool edit) {
        if (_selection->setMode(edit ? tools::SelectionTool::Mode::Edit
                                     : tools::SelectionTool::Mode::Object)) {
            worldChanged();
        }
        show(edit);
    });
}

QMenu* MainWindow::operatorMenu(OperatorMenu menu) const {
    auto found = _menus.find(menu == OperatorMenu::Unspecified ? OperatorMenu::Algorithm : menu);
    return found == _menus.end() ? nullptr : found->second;
}

void MainWindow::rebuildOperatorMenus() {
    for (auto& [kind, menu] : _menus) {
        menu->clear();
    }
    for (const auto& [key, spec] : _core.operators().operators()) {
        QMenu* menu = operatorMenu(spec.menu);
        // "Generators/Random" nests two submenus below the operator's menu.
        for (const QString& part :
             QString::fromStdString(spec.submenu).split(u'/', Qt::SkipEmptyParts)) {
            QMenu* child = nullptr;
            for (QAction* action : menu->actions()) {
                if (action->menu() != nullptr && action->text() == part) {
                    child = action->menu();
                    break;
                }
            }
            menu = child != nullptr ? child : menu->addMenu(part);
        }
        QAction* action = menu->addAction(QString::fromStdString(spec.label));
        action->setData(QVariant::fromValue(qulonglong(key.session.value) << 32 | key.op));
        if (!spec.shortcut.empty()) {
            // "X; Delete": alternative sequences, the first shown in the menu.
            QList<QKeySequence> sequences =
                QKeySequence::listFromString(QString::fromStdString(spec.shortcut));
            sequences.removeIf([](const QKeySequence& s) { return s.isEmpty(); });
            if (!sequences.isEmpty()) {
                action->setShortcuts(sequences);
                action->setShortcutContext(Qt::ApplicationShortcut);
            }
        }
        action->setToolTip(QString::fromStdString(spec.description));
        action->setStatusTip(QString::fromStdString(spec.description));
        const std::optional<OperatorKey> active = _core.operators().active();
        action->setCheckable(true);
        action->setChecked(active && *active == key);
        action->setEnabled(_core.operators().canInvoke(key));  // a running algorithm blocks
        const OperatorKey invoked = key;
        connect(action, &QAction::triggered, this, [this, invoked] { invokeOperator(invoked); });
    }
}

bool MainWindow::invokeOperator(OperatorKey key) {
    if (refuseEdit()) {
        return false;
    }
    std::string error;
    const bool sent = _core.sendEvent(OperatorInvokedEvent{key}, &error);
    if (!sent) {
        _core.logMessage(LogLevel::Error, "cannot invoke operator: " + error);
    }
    _lastInvoked = key;
    rebuildOperatorMenus();  // the invoked operator is now the active one
    showOperatorPanel();
    return sent;
}

void MainWindow::showOperatorPanel() {
    const OperatorRegistry& registry = _core.operators();
    std::optional<OperatorKey> shown = registry.active();
    if (!shown && _lastInvoked && registry.operators().contains(*_lastInvoked)) {
        shown = _lastInvoked;
    }
    if (shown != _operatorPanel->shownOperator()) {
        _operatorPanel->showOperator(shown);
    }
    const auto spec = shown ? registry.operators().find(*shown) : registry.operators().end();
    _operatorDock->setWindowTitle(spec == registry.operators().end()
                                      ? tr("Operator")
                                      : QString::fromStdString(spec->second.label));
}

void MainWindow::panelChanged(OperatorKey op) {
    _operatorPanel->panelChanged(op);
    _files->operatorsChanged();  // Load Mesh is usable once its panel is there
}

void MainWindow::widgetUpdated(const WidgetUpdate& update) {
    _operatorPanel->widgetUpdated(update);
}

void MainWindow::applyEdit(MeshKey mesh, const MeshPropertiesUpdate& update) {
    if (refuseEdit()) {
        worldChanged();  // the outliner shows the presenter's values again
        return;
    }
    if (const CommandResult error = _core.world().setMeshProperties(mesh, update)) {
        _core.logMessage(LogLevel::Error, "cannot change mesh: " + error->message);
    }
    worldChanged();
}

void MainWindow::worldChanged() {
    _timeline->refresh();
    _outliner->refresh(_core.shownWorld());
    _inspector->refresh();
    // The gizmo shows where a grab would move something, in the live world only.
    const bool editable =
        _editMode && _selection && _editMode->isEnabled() && !_core.history().shownPosition();
    _placement->setCenter(editable ? _selection->grabCenterText() : std::nullopt);
    _renderView->setGizmo(editable ? _selection->grabCenterWorld() : std::nullopt,
                          editable ? _selection->constrainedAxis() : -1,
                          !editable ? render::GizmoTips::Squares
                          : _selection->moveKind() == tools::SelectionTool::MoveKind::Scale
                              ? render::GizmoTips::Discs
                          : _selection->moveKind() == tools::SelectionTool::MoveKind::Rotate
                              ? render::GizmoTips::Rings
                              : render::GizmoTips::Squares);
    _renderView->worldChanged();
}

void MainWindow::logAppended(const LogEntry& entry) {
    _log->append(entry);
    _files->logAppended(entry);
}

void MainWindow::operatorsChanged() {
    rebuildOperatorMenus();
    _files->operatorsChanged();
    showOperatorPanel();
    const std::optional<OperatorKey> running = _core.operators().running();
    const OperatorSpec* spec = running ? _core.operators().find(*running) : nullptr;
    _popButton->setVisible(spec != nullptr);
    if (spec != nullptr) {
        _popButton->setToolTip(tr("Stop the algorithm \u201c%1\u201d; until then no other "
                                  "operator can be invoked")
                                   .arg(QString::fromStdString(spec->label)));
    }
}

void MainWindow::popRunningOperator() {
    const std::optional<OperatorKey> running = _core.operators().running();
    if (!running) {
        return;
    }
    std::string error;
    if (!_core.sendEvent(OperatorFinishRequestEvent{*running}, &error)) {
        _core.logMessage(LogLevel::Error, "cannot pop the operator: " + error);
    }
    operatorsChanged();
}

void MainWindow::connectionsChanged() {
    _stepControls->refresh();  // client names, and sessions that timed out
    QStringList clients;
    for (const SessionInfo& session : _core.sessions()) {
        if (session.connected) {
            clients << QString::fromStdString(session.clientName);
        }
    }
    const QString endpoint = QString::fromStdString(_core.endpoint());
    _connections->setText(clients.isEmpty()
                              ? tr("%1 — no clients").arg(endpoint)
                              : tr("%1 — %n client(s): %2", nullptr, int(clients.size()))
                                    .arg(endpoint, clients.join(QStringLiteral(", "))));
}

bool MainWindow::stepCheckpointReached(const StepCheckpointInfo& checkpoint) {
    if (checkpoint.wait) {
        _stepControls->refresh();
    }
    _timeline->refresh();
    return true;
}

void MainWindow::clientDisconnected(SessionId /*session*/) {
    _stepControls->refresh();  // its checkpoint no longer waits
}

void MainWindow::buildLectureControls() {
    QMenu* lecture = menuBar()->addMenu(tr("&Lecture"));
    lecture->setObjectName(QStringLiteral("menuLecture"));
    QAction* start = lecture->addAction(tr("&Start Lecture..."), this, [this] {
        bool ok = false;
        const QString endpoint = QInputDialog::getText(
            this, tr("Start Lecture"),
            tr("Publish this viewer's world to students on (tcp://HOST:PORT; PORT + 1 serves "
               "snapshots):"),
            QLineEdit::Normal, QStringLiteral("tcp://0.0.0.0:47900"), &ok);
        if (ok && !endpoint.isEmpty()) {
            startLecture(endpoint);
        }
    });
    start->setObjectName(QStringLiteral("actionStartLecture"));
    QAction* copy = lecture->addAction(tr("&Copy Join Line"), this, [this] {
        QGuiApplication::clipboard()->setText(QString::fromStdString(_core.lectureJoinLine()));
    });
    copy->setObjectName(QStringLiteral("actionCopyJoinLine"));

    _lectureLabel = new QLabel(this);
    _lectureLabel->setObjectName(QStringLiteral("lectureStatus"));
    statusBar()->addPermanentWidget(_lectureLabel);
    _followPresenter = new QAction(tr("Follow presenter"), this);
    _followPresenter->setObjectName(QStringLiteral("actionFollowPresenter"));
    _followPresenter->setCheckable(true);
    _followPresenter->setChecked(_core.followPresenter());
    _followPresenter->setToolTip(
        tr("Checked: the camera follows the presenter's. Unchecked: orbit freely; checking "
           "it again snaps back to the presenter's view"));
    connect(_followPresenter, &QAction::toggled, this,
            [this](bool follow) { _core.setFollowPresenter(follow); });
    auto* followButton = new QToolButton(this);
    followButton->setObjectName(QStringLiteral("followPresenterButton"));
    followButton->setDefaultAction(_followPresenter);
    statusBar()->addPermanentWidget(followButton);
    lecture->addAction(_followPresenter);
    const bool joined = _core.joinedLecture().has_value();
    if (joined) {
        // The presenter's cursor: a red dot over the view, where the presenter points.
        _pointerMarker = new QLabel(_renderView);
        _pointerMarker->setObjectName(QStringLiteral("presenterPointer"));
        _pointerMarker->setFixedSize(14, 14);
        _pointerMarker->setStyleSheet(QStringLiteral(
            "background: rgba(220, 30, 30, 200); border: 2px solid white; border-radius: 7px;"));
        _pointerMarker->setAttribute(Qt::WA_TransparentForMouseEvents);
        _pointerMarker->hide();
        auto* pointerTimer = new QTimer(this);
        connect(pointerTimer, &QTimer::timeout, this, [this] {
            const auto p = _core.presenterPointer();
            if (!p || !p->inside) {
                _pointerMarker->hide();
                return;
            }
            _pointerMarker->move(int(p->x * _renderView->width()) - 7,
                                 int(p->y * _renderView->height()) - 7);
            _pointerMarker->show();
            _pointerMarker->raise();
        });
        pointerTimer->start(33);
    }
    followButton->setVisible(joined);
    _followPresenter->setEnabled(joined);
    start->setEnabled(!joined);
    if (joined) {
        _editMode->setEnabled(false);
        _editMode->setToolTip(tr("Editing is off: this viewer shows a lecture"));
    }
    refreshLecture();
}

void MainWindow::refreshLecture() {
    if (const auto status = _core.joinedLecture()) {
        QString text =
            tr("Lecture '%1': %2")
                .arg(QString::fromStdString(status->presenter.empty() ? std::string("presenter")
                                                                      : status->presenter),
                     QString::fromLatin1(lectureStateName(status->state)));
        if (status->state == LectureState::Live) {
            text += tr(" · update %1 · %2 behind").arg(status->sequence).arg(status->behind);
        } else {
            text += tr(" · silent %1 s").arg(status->silentSecs, 0, 'f', 1);
        }
        _lectureLabel->setText(text);
        _lectureLabel->setVisible(true);
        return;
    }
    const std::string line = _core.lectureJoinLine();
    _lectureLabel->setVisible(!line.empty());
    _lectureLabel->setText(
        tr("Presenting: nubuck --join \"%1\"").arg(QString::fromStdString(line)));
}

std::optional<PointerState> MainWindow::pointer() const {
    const QPoint at = _renderView->mapFromGlobal(QCursor::pos());
    PointerState p;
    p.inside = _renderView->rect().contains(at) && isActiveWindow();
    p.x = double(at.x()) / std::max(1, _renderView->width());
    p.y = double(at.y()) / std::max(1, _renderView->height());
    if (!p.inside) {
        p.x = p.y = 0.0;  // one "outside" however the cursor wanders there
    }
    return p;
}

namespace {

// What the step at `position` created (green), moved (blue) and changed (yellow), by slot
// of the world that shows it, and the ghosts of what it removed.
std::map<MeshKey, scene::ElementHighlight> stepHighlights(const History& history,
                                                          std::size_t position,
                                                          const World& shown) {
    constexpr scene::HighlightColor kCreated{60, 200, 90}, kMoved{40, 150, 255},
        kChanged{250, 210, 40};
    std::map<MeshKey, scene::ElementHighlight> out;
    for (const auto& [key, changes] : history.changesOf(position)) {
        const Mesh* mesh = shown.mesh(key);
        if (mesh == nullptr) {
            continue;
        }
        const MeshGraph& graph = mesh->graph();
        scene::ElementHighlight& h = out[key];
        auto mark = [&](auto& target, const std::vector<std::uint32_t>& ids, auto slotOf,
                        scene::HighlightColor color) {
            for (std::uint32_t id : ids) {
                if (const Slot s = slotOf(id); s != kNoSlot) {
                    target[s] = color;
                }
            }
        };
        auto vertex = [&](std::uint32_t id) { return graph.vertexSlot(VertexId{id}); };
        auto edge = [&](std::uint32_t id) { return graph.edgeSlot(EdgeId{id}); };
        auto face = [&](std::uint32_t id) { return graph.faceSlot(FaceId{id}); };
        mark(h.vertices, changes.changedVertices, vertex, kChanged);
        mark(h.edges, changes.changedEdges, edge, kChanged);
        mark(h.faces, changes.changedFaces, face, kChanged);
        mark(h.vertices, changes.movedVertices, vertex, kMoved);
        mark(h.vertices, changes.addedVertices, vertex, kCreated);
        mark(h.edges, changes.addedEdges, edge, kCreated);
        mark(h.faces, changes.addedFaces, face, kCreated);
        if (h.vertices.empty() && h.edges.empty() && h.faces.empty()) {
            out.erase(key);
        }
    }
    auto points = [](const std::vector<double>& xyz) {
        std::vector<glm::vec3> out;
        for (std::size_t i = 0; i + 2 < xyz.size(); i += 3) {
            out.emplace_back(float(xyz[i]), float(xyz[i + 1]), float(xyz[i + 2]));
        }
        return out;
    };
    for (const auto& [key, removed] : history.removedGeometry(position)) {
        scene::Ghosts& g = out[key].ghosts;
        g.points = points(removed.points);
        g.segments = points(removed.segments);
        g.triangles = points(removed.triangles);
        g.worldPosition = removed.worldPosition;
        g.worldScale = removed.worldScale;
    }
    return out;
}

}  // namespace

void MainWindow::shownWorldChanged() {
    _renderView->setWorld(_core.shownWorld());
    const auto shown = _core.history().shownPosition();
    // The frames of a step being played keep the highlights of its first (they cost
    // O(step) to find); its end finds them again.
    if (!_timeline->playingPosition() || shown != _highlightedPosition) {
        _renderView->setHighlights(shown && _variables.boolean("h_highlight")
                                       ? stepHighlights(_core.history(), *shown, _core.shownWorld())
                                       : std::map<MeshKey, scene::ElementHighlight>{});
        _highlightedPosition = shown;
    }
    const QString banner = _timeline->bannerText();
    _pastBanner->setText(banner);
    _pastBanner->setVisible(!banner.isEmpty());
    if (_renderView->grabbing()) {
        _renderView->setGrabbing(false);
        _selection->cancel();
    }
    _stepControls->refresh();
    worldChanged();
}

bool MainWindow::openRecording(const QString& path) {
    std::string error;
    const std::optional<std::size_t> steps =
        playRecordingIntoHistory(path.toStdString(), _core, error);
    if (!steps) {
        _core.logMessage(LogLevel::Error, "cannot open the recording: " + error);
        return false;
    }
    _core.logMessage(LogLevel::Info, "recording " + path.toStdString() + ": " +
                                         std::to_string(*steps) +
                                         " steps in the timeline (Shift+F10 steps back)");
    _timeline->refresh();
    worldChanged();
    return true;
}

void MainWindow::exportVideo() {
    VideoExportDialog dialog(_core.history(), this);
    if (dialog.exec() == QDialog::Accepted) {
        VideoExportSettings settings = dialog.settings();
        settings.samples = _renderView->samples();
        exportVideo(settings);
    }
}

bool MainWindow::exportVideo(const VideoExportSettings& settings) {
    if (_exportingVideo)
        return false;
    _exportingVideo = true;
    _exportVideo->setEnabled(false);
    std::string error;
    const std::optional<std::int64_t> frames =
        exportVideoWithProgress(this, _core.history(), settings, camera(), error);
    _exportingVideo = false;
    _exportVideo->setEnabled(true);
    worldChanged();
    if (!frames) {
        _core.logMessage(LogLevel::Error, "video export: " + error);
        return false;
    }
    _core.logMessage(LogLevel::Info,
                     "wrote " + settings.video.path + " (" + std::to_string(*frames) + " frames)");
    return true;
}

bool MainWindow::refuseEdit() {
    QString why;
    if (const auto shown = _core.history().shownPosition()) {
        why = QString::fromStdString(pastRefusal(*shown));
    } else if (_core.joinedLecture()) {
        why = tr("This viewer shows a lecture: its world is the presenter's, so editing is off");
    } else {
        return false;
    }
    statusBar()->showMessage(why, 4000);
    _core.logMessage(LogLevel::Info, why.toStdString());
    return true;
}

bool MainWindow::startLecture(const QString& endpoint) {
    LectureOptions options;
    options.endpoint = endpoint.toStdString();
    std::string error;
    if (!_core.startLecture(options, &error)) {
        _core.logMessage(LogLevel::Error, "cannot start the lecture: " + error);
        return false;
    }
    refreshLecture();
    return true;
}

void MainWindow::addConfigVariables() {
    _variables.add(
        {"r_lightingModel", ConfigType::Int, "0",
         "how faces without a shading of their own are lit: 0 Lambert (matte), "
         "1 Blinn-Phong (plastic), 2 Cook-Torrance (metallic)",
         0, 2},
        [this](const ConfigVariable&) {
            static constexpr ShadingMode kModes[] = {ShadingMode::Lambert, ShadingMode::BlinnPhong,
                                                     ShadingMode::CookTorrance};
            _renderView->setDefaultShading(kModes[_variables.integer("r_lightingModel")]);
        });
    const render::Lighting lighting;
    _variables.add({"r_ambient", ConfigType::Double, std::to_string(lighting.ambient.x),
                    "ambient light, added to the three lights", 0.0, 1.0},
                   [this](const ConfigVariable&) {
                       render::Lighting l = _renderView->lighting();
                       l.ambient = glm::vec3(float(_variables.number("r_ambient")));
                       _renderView->setLighting(l);
                   });
    const render::Background background;
    auto colorText = [](const glm::vec3& c) {
        return std::to_string(c.r) + " " + std::to_string(c.g) + " " + std::to_string(c.b);
    };
    // Only the colour that was set changes (the other keeps its exact default).
    auto setBackground = [this](const ConfigVariable& changed) {
        render::Background b = _renderView->background();
        (changed.name == "r_bgTop" ? b.top : b.bottom) = _variables.color(changed.name);
        _renderView->setBackground(b);
    };
    _variables.add({"r_bgTop", ConfigType::Color, colorText(background.top),
                    "background colour at the top of the view"},
                   setBackground);
    _variables.add({"r_bgBottom", ConfigType::Color, colorText(background.bottom),
                    "background colour at the bottom of the view"},
                   setBackground);
    _variables.add({"r_grid", ConfigType::Bool, "0",
                    "draw the ground grid (normal to the up axis) and the x, y, z axes in red, "
                    "green and blue; in screenshots too"},
                   [this](const ConfigVariable&) {
                       const bool on = _variables.boolean("r_grid");
                       _renderView->setGridVisible(on);
                       if (_grid != nullptr) {
                           const QSignalBlocker blocker(_grid);
                           _grid->setChecked(on);
                       }
                   });
    _variables.add({"r_msaa", ConfigType::Int, "4",
                    "multisampling of the view, its screenshots and videos: samples per pixel "
                    "(0 = off; at most what the GL offers)",
                    0.0, 16.0},
                   [this](const ConfigVariable&) {
                       _renderView->setSamples(int(_variables.integer("r_msaa")));
                   });
    _variables.add(
        {"cam_fovY", ConfigType::Double, std::to_string(_renderView->camera().fovYDegrees()),
         "vertical field of view of the perspective camera, in degrees", 5.0, 150.0},
        [this](const ConfigVariable&) {
            _renderView->camera().setFovYDegrees(float(_variables.number("cam_fovY")));
            _renderView->update();
        });
    _variables.add(
        {"h_memory_mib", ConfigType::Int,
         std::to_string(_core.history().recording() ? _core.history().memoryCap() >> 20 : 0),
         "memory the timeline's history may hold, in MiB; the oldest steps are "
         "dropped beyond it; 0 keeps no history",
         0, 1 << 20},
        [this](const ConfigVariable&) {
            _core.history().setMemoryCap(std::size_t(_variables.integer("h_memory_mib")) << 20);
            _timeline->refresh();
        });
    _variables.add({"h_highlight", ConfigType::Bool, "1",
                    "a step of the past shows what it created (green), moved (blue) and "
                    "changed (yellow)"},
                   [this](const ConfigVariable&) { shownWorldChanged(); });
    _variables.add({"cam_up", ConfigType::Int, "0",
                    "the world's up axis, which the camera orbits about: 0 Z (Blender, CGAL), "
                    "1 Y (OpenGL, most mesh files); changing it resets the view",
                    0, 1},
                   [this](const ConfigVariable&) {
                       _renderView->camera().setUpAxis(
                           _variables.integer("cam_up") == 1 ? input::UpAxis::Y : input::UpAxis::Z);
                       _renderView->frameScene();
                   });
    _variables.add({"screenshot_width", ConfigType::Int, "-1",
                    "width of F12 screenshots in pixels; 0 or less: the view's", -1, 32768});
    _variables.add({"screenshot_height", ConfigType::Int, "-1",
                    "height of F12 screenshots in pixels; 0 or less: the view's", -1, 32768});
    _variables.add({"screenshot_keepAspect", ConfigType::Bool, "1",
                    "F12 screenshots take their width from their height and the view's shape "
                    "(screenshot_width is then ignored)"});
    _variables.add({"screenshot_scale", ConfigType::Int,
                    std::to_string(std::max(1, _options.screenshotScale)),
                    "F12 screenshots are this many times the size above", 1, 16});
    _variables.add({"screenshot_tile", ConfigType::Int, "0",
                    "largest tile edge of screenshots in pixels (0: as large as the GL allows); "
                    "a screenshot of more than one tile shows its progress in the status bar, "
                    "with Cancel",
                    0, 16384},
                   [this](const ConfigVariable&) {
                       _renderView->setScreenshotTilePx(int(_variables.integer("screenshot_tile")));
                   });
    _variables.add({"screenshot_dir", ConfigType::Text, _options.screenshotDir.toStdString(),
                    "where F12 saves screenshots (empty: the current directory)"});
    _variables.add({"lecture", ConfigType::Text, "",
                    "set to tcp://HOST:PORT to present this viewer's world as a lecture (the "
                    "log shows the line students join with)"},
                   [this](const ConfigVariable& v) {
                       if (!v.value.empty() && _core.lectureJoinLine().empty()) {
                           startLecture(QString::fromStdString(v.value));
                       }
                   });
}

QString MainWindow::saveScreenshot(ImageFormat format) {
    const QString dir = QString::fromStdString(_variables.text("screenshot_dir"));
    const QString folder = dir.isEmpty() ? QDir::currentPath() : dir;
    const QString name =
        QStringLiteral("nubuck-%1.%2")
            .arg(QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss-zzz")),
                 format == ImageFormat::Svg ? QStringLiteral("svg") : QStringLiteral("png"));
    ScreenshotRequest request;
    request.format = format;
    const qreal ratio = _renderView->devicePixelRatioF();
    const double viewWidth = std::max(1.0, _renderView->width() * ratio);
    const double viewHeight = std::max(1.0, _renderView->height() * ratio);
    const long long wanted = _variables.integer("screenshot_height");
    const double height = wanted > 0 ? double(wanted) : viewHeight;
    double width = viewWidth;
    if (_variables.boolean("screenshot_keepAspect")) {
        width = std::max(1.0, std::round(height * viewWidth / viewHeight));
    } else if (_variables.integer("screenshot_width") > 0) {
        width = double(_variables.integer("screenshot_width"));
    }
    const auto scale = double(_variables.integer("screenshot_scale"));
    request.width = std::uint32_t(std::min(32768.0, width * scale));
    request.height = std::uint32_t(std::min(32768.0, height * scale));
    request.path = QDir(folder).filePath(name).toStdString();
    const ScreenshotResult result = takeScreenshot(request, true);
    const std::string what = format == ImageFormat::Svg ? "SVG export" : "screenshot";
    if (!result.error.empty()) {
        _core.logMessage(LogLevel::Error, what + " failed: " + result.error);
        return {};
    }
    _core.logMessage(LogLevel::Info, what + " saved to " + result.path + " (" +
                                         std::to_string(result.width) + "x" +
                                         std::to_string(result.height) + ")");
    return QString::fromStdString(result.path);
}

ScreenshotResult MainWindow::takeScreenshot(const ScreenshotRequest& request) {
    return takeScreenshot(request, false);
}

ScreenshotResult MainWindow::takeScreenshot(const ScreenshotRequest& request, bool showProgress) {
    ScreenshotResult result;
    if ((request.width == 0) != (request.height == 0)) {
        result.error = "screenshot width and height must both be 0 or both positive";
        return result;
    }
    if (request.format == ImageFormat::Svg) {
        const glm::ivec2 size(int(std::min<std::uint32_t>(request.width, 1u << 16)),
                              int(std::min<std::uint32_t>(request.height, 1u << 16)));
        return scene::deliverSvg(_core.shownWorld(), _renderView->svgView(size), request);
    }
    if (!_progress->begin(tr("Screenshot"))) {
        result.error = "the window is busy with another screenshot";
        return result;
    }
    // Only the user's own screenshots run the event loop between tiles: a client's
    // request is answered inside the core's call, which must not see other events.
    std::function<bool(int, int)> progress;
    if (showProgress) {
        progress = [this](int done, int total) { return _progress->step(done, total); };
    }
    std::string error;
    const auto image =
        _renderView->renderScreenshot({int(std::min<std::uint32_t>(request.width, 1u << 16)),
                                       int(std::min<std::uint32_t>(request.height, 1u << 16))},
                                      error, progress);
    _progress->end();
    if (!image) {
        result.error = error;
        return result;
    }
    return scene::deliverScreenshot(*image, request);
}

VideoResult MainWindow::saveVideo(const VideoRequest& request, History& history) {
    if (_exportingVideo) {
        VideoResult refused;
        refused.error = "the viewer is exporting another video (File > Export Video...)";
        return refused;
    }
    if (QOpenGLContext* context = QOpenGLContext::currentContext())
        context->doneCurrent();  // EGL refuses a context while Qt's GLX one is current
    VideoResult result = headless::saveHistoryVideo(request, history, camera());
    worldChanged();
    if (result.error.empty()) {
        _core.logMessage(LogLevel::Info, "wrote " + result.path + " (" +
                                             std::to_string(result.frames) +
                                             " frames) for a client");
    }
    return result;
}

std::optional<CameraState> MainWindow::camera() const {
    return scene::cameraStateOf(_renderView->camera());
}

std::string MainWindow::setCamera(const CameraState& camera, bool frameScene) {
    if (frameScene) {
        _renderView->frameScene();
        return {};
    }
    std::string error = scene::applyCameraState(camera, _renderView->camera());
    if (error.empty()) {
        _renderView->keepView();
    }
    _renderView->update();
    return error;
}

}  // namespace nb::viewer::ui
