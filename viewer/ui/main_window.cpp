#include "ui/main_window.h"

#include "render/rgba_image.h"
#include "ui/camera_state.h"
#include "ui/inspector.h"
#include "ui/log_widget.h"
#include "ui/operator_input.h"
#include "ui/operator_panel.h"
#include "ui/outliner.h"
#include "ui/render_view.h"
#include "ui/screenshot_delivery.h"
#include "ui/selection_tool.h"
#include "ui/step_controls.h"

#include "viewer/app/viewer_core.h"

#include <QAction>
#include <QDateTime>
#include <QDir>
#include <QDockWidget>
#include <QKeySequence>
#include <QLabel>
#include <QMenuBar>
#include <QPushButton>
#include <QScrollArea>
#include <QStatusBar>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

namespace nb::viewer::ui {

MainWindow::MainWindow(ViewerCore& core, MainWindowOptions options, QWidget* parent)
    : QMainWindow(parent), _core(core), _options(std::move(options)) {
    setWindowTitle(tr("Nubuck"));
    _renderView = new RenderView(_core.world(), this);
    _renderView->setObjectName(QStringLiteral("renderView"));
    setCentralWidget(_renderView);
    connect(_renderView, &RenderView::renderError, this, [this](const QString& message) {
        _core.logMessage(LogLevel::Error, message.toStdString());
    });

    _outliner = new Outliner(this);
    _outliner->setObjectName(QStringLiteral("outliner"));
    auto* outlinerDock = new QDockWidget(tr("Outliner"), this);
    outlinerDock->setObjectName(QStringLiteral("outlinerDock"));
    outlinerDock->setWidget(_outliner);
    addDockWidget(Qt::RightDockWidgetArea, outlinerDock);
    connect(_outliner, &Outliner::propertiesEdited, this, &MainWindow::applyEdit);
    // The inspector shares the outliner's place, as a tab behind it.
    _inspector = new Inspector(_core.world(), this);
    _inspector->setObjectName(QStringLiteral("inspector"));
    auto* inspectorDock = new QDockWidget(tr("Inspector"), this);
    inspectorDock->setObjectName(QStringLiteral("inspectorDock"));
    inspectorDock->setWidget(_inspector);
    addDockWidget(Qt::RightDockWidgetArea, inspectorDock);
    tabifyDockWidget(outlinerDock, inspectorDock);
    outlinerDock->raise();
    connect(inspectorDock, &QDockWidget::visibilityChanged, _inspector, &Inspector::setShown);

    _selection = std::make_unique<SelectionTool>(_core, _picker);
    connect(_renderView, &RenderView::rightPressed, this, [this](QPointF at, bool shift) {
        if (_selection->press(_renderView->pickView(), {float(at.x()), float(at.y())}, shift)) {
            worldChanged();
        }
    });
    // A drag with the right button held and a grab's cursor moves do the same.
    auto dragTo = [this](QPointF at) {
        if (_selection->drag(_renderView->pickView(), {float(at.x()), float(at.y())})) {
            worldChanged();
        }
    };
    connect(_renderView, &RenderView::rightDragged, this, dragTo);
    connect(_renderView, &RenderView::rightReleased, this, [this] { _selection->release(); });
    connect(_renderView, &RenderView::grabKey, this, [this](QPointF at) {
        _renderView->setGrabbing(
            _selection->grab(_renderView->pickView(), {float(at.x()), float(at.y())}));
    });
    connect(_renderView, &RenderView::grabMoved, this, dragTo);
    connect(_renderView, &RenderView::grabEnded, this, [this](bool keep) {
        _renderView->setGrabbing(false);
        if (keep) {
            _selection->release();
        } else if (_selection->cancel()) {
            worldChanged();
        }
    });
    _operatorInput = std::make_unique<OperatorInput>(_core, _picker);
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

    _log = new LogWidget(this);
    _log->setObjectName(QStringLiteral("log"));
    auto* logDock = new QDockWidget(tr("Log"), this);
    logDock->setObjectName(QStringLiteral("logDock"));
    logDock->setWidget(_log);
    addDockWidget(Qt::BottomDockWidgetArea, logDock);

    _operatorPanel = new OperatorPanel(_core, this);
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
    // Shown from the first checkpoint a client waits at on (the Step menu is always
    // there): measured with a million-triangle mesh on a software renderer, the window
    // was about 20 MB larger in memory while the toolbar showed.
    _stepControls->hide();

    _connections = new QLabel(this);
    _connections->setObjectName(QStringLiteral("connections"));
    buildModeSwitch();
    statusBar()->addPermanentWidget(_connections, 1);

    buildMenus();
    resize(1100, 760);
    // The endpoint is known only once the core is started, which may be after the window
    // exists; sessions also time out without an event to the host. Refresh the status.
    auto* statusTimer = new QTimer(this);
    connect(statusTimer, &QTimer::timeout, this, &MainWindow::connectionsChanged);
    statusTimer->start(1000);
    // Whatever happened before the window existed.
    _log->appendNew(_core.log());
    operatorsChanged();
    connectionsChanged();
    worldChanged();
}

MainWindow::~MainWindow() {
    _core.setHost(nullptr);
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
    view->addSeparator();
    view->addAction(_editMode);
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
        if (_selection->setMode(edit ? SelectionTool::Mode::Edit : SelectionTool::Mode::Object)) {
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

void MainWindow::invokeOperator(OperatorKey key) {
    std::string error;
    if (!_core.sendEvent(OperatorInvokedEvent{key}, &error)) {
        _core.logMessage(LogLevel::Error, "cannot invoke operator: " + error);
    }
    _lastInvoked = key;
    rebuildOperatorMenus();  // the invoked operator is now the active one
    showOperatorPanel();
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
}

void MainWindow::widgetUpdated(const WidgetUpdate& update) {
    _operatorPanel->widgetUpdated(update);
}

void MainWindow::applyEdit(MeshKey mesh, const MeshPropertiesUpdate& update) {
    if (const CommandResult error = _core.world().setMeshProperties(mesh, update)) {
        _core.logMessage(LogLevel::Error, "cannot change mesh: " + error->message);
    }
    worldChanged();
}

void MainWindow::worldChanged() {
    _outliner->refresh(_core.world());
    _inspector->refresh();
    _renderView->worldChanged();
}

void MainWindow::logAppended(const LogEntry& entry) {
    _log->append(entry);
}

void MainWindow::operatorsChanged() {
    rebuildOperatorMenus();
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
    return true;
}

void MainWindow::clientDisconnected(SessionId /*session*/) {
    _stepControls->refresh();  // its checkpoint no longer waits
}

QString MainWindow::saveScreenshot(ImageFormat format) {
    const QString folder =
        _options.screenshotDir.isEmpty() ? QDir::currentPath() : _options.screenshotDir;
    const QString name =
        QStringLiteral("nubuck-%1.%2")
            .arg(QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss-zzz")),
                 format == ImageFormat::Svg ? QStringLiteral("svg") : QStringLiteral("png"));
    ScreenshotRequest request;
    request.format = format;
    const qreal ratio = _renderView->devicePixelRatioF();
    const int scale = std::max(1, _options.screenshotScale);
    request.width = std::uint32_t(_renderView->width() * ratio * scale);
    request.height = std::uint32_t(_renderView->height() * ratio * scale);
    request.path = QDir(folder).filePath(name).toStdString();
    const ScreenshotResult result = takeScreenshot(request);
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
    ScreenshotResult result;
    if ((request.width == 0) != (request.height == 0)) {
        result.error = "screenshot width and height must both be 0 or both positive";
        return result;
    }
    if (request.format == ImageFormat::Svg) {
        const glm::ivec2 size(int(std::min<std::uint32_t>(request.width, 1u << 16)),
                              int(std::min<std::uint32_t>(request.height, 1u << 16)));
        return deliverSvg(_core.world(), _renderView->svgView(size), request);
    }
    std::string error;
    const auto image =
        _renderView->renderScreenshot({int(std::min<std::uint32_t>(request.width, 1u << 16)),
                                       int(std::min<std::uint32_t>(request.height, 1u << 16))},
                                      error);
    if (!image) {
        result.error = error;
        return result;
    }
    return deliverScreenshot(*image, request);
}

std::optional<CameraState> MainWindow::camera() const {
    return cameraStateOf(_renderView->camera());
}

std::string MainWindow::setCamera(const CameraState& camera, bool frameScene) {
    if (frameScene) {
        _renderView->frameScene();
        return {};
    }
    std::string error = applyCameraState(camera, _renderView->camera());
    if (error.empty()) {
        _renderView->keepView();
    }
    _renderView->update();
    return error;
}

}  // namespace nb::viewer::ui
