// A student's main window at a real lecture: a presenter's viewer core publishes (in this
// process, over real CURVE sockets on loopback), the student's core joins, and the window
// shows the lecture in its status bar, follows the presenter's camera until the toggle
// frees it (and snaps back when it is checked again), and refuses every edit with a
// message while joined.

#include "viewer/core/lecture_keys.h"
#include "viewer/core/viewer_core.h"
#include "viewer/tools/world_picking.h"
#include "viewer/ui/core_event_pump.h"
#include "viewer/ui/main_window.h"
#include "viewer/ui/render_view.h"

#include <QLabel>
#include <QStatusBar>
#include <QTcpServer>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <memory>
#include <optional>

namespace nb::viewer {
namespace {

// The presenter's host: a camera the test moves, as a presenter's window would.
class PresenterHost final : public ViewerHost {
public:
    std::optional<CameraState> camera() const override { return _camera; }
    std::string setCamera(const CameraState& camera, bool) override {
        _camera = camera;
        return {};
    }
    std::optional<PointerState> pointer() const override { return _pointer; }
    CameraState _camera;
    PointerState _pointer;
};

int freePort() {
    // Two consecutive free ports: updates and snapshots.
    for (int attempt = 0; attempt < 50; ++attempt) {
        QTcpServer a, b;
        if (!a.listen(QHostAddress::LocalHost, 0))
            continue;
        const int port = a.serverPort();
        if (port < 65535 && b.listen(QHostAddress::LocalHost, quint16(port + 1)))
            return port;
    }
    return 0;
}

}  // namespace

class LectureGuiTest : public QObject {
    Q_OBJECT

private slots:
    void init() {
        QVERIFY(_dir.isValid());
        const int port = freePort();
        QVERIFY(port > 0);
        ViewerCoreOptions presenterOptions;
        presenterOptions.endpoint = "ipc://" + _dir.filePath("presenter").toStdString();
        presenterOptions.viewerName = "teacher's viewer";
        LectureOptions lecture;
        lecture.endpoint = "tcp://127.0.0.1:" + std::to_string(port);
        presenterOptions.lecture = lecture;
        _presenter = std::make_unique<ViewerCore>(presenterOptions);
        _presenter->setHost(&_presenterHost);
        std::string error;
        QVERIFY2(_presenter->start(&error), error.c_str());
        _presenterPump = std::make_unique<ui::CoreEventPump>(*_presenter);

        // A triangle of a client of the presenter.
        World& world = _presenter->world();
        world.clientConnected(ClientInstance{7}, "algorithm");
        QVERIFY(!world.createMesh(MeshKey{ClientInstance{7}, 1}, {}));
        GraphDiffView diff;
        const double positions[] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
        const std::uint32_t cycle[] = {0, 1, 2};
        diff.addedVertices.positions = positions;
        diff.addedFaces.uniformSize = 3;
        diff.addedFaces.vertexIds = cycle;
        diff.addedFaces.firstImplicitEdgeId = 100;
        QVERIFY(!world.applyGraphDiff(MeshKey{ClientInstance{7}, 1}, diff));
        _presenterHost._camera.eye = {0.0, 0.0, 4.0};

        ViewerCoreOptions studentOptions;
        studentOptions.endpoint = "ipc://" + _dir.filePath("student").toStdString();
        JoinOptions join;
        auto address = parseJoinAddress(_presenter->lectureJoinLine(), &error);
        QVERIFY2(address.has_value(), error.c_str());
        join.address = *address;
        studentOptions.join = join;
        _student = std::make_unique<ViewerCore>(studentOptions);
        QVERIFY2(_student->start(&error), error.c_str());
        _window = std::make_unique<ui::MainWindow>(*_student);
        _student->setHost(_window.get());
        _studentPump = std::make_unique<ui::CoreEventPump>(*_student);
        _window->show();
        QVERIFY(QTest::qWaitForWindowExposed(_window.get()));
        QTRY_COMPARE_WITH_TIMEOUT(_student->world().hash(), _presenter->world().hash(), 20000);
    }

    void cleanup() {
        _studentPump.reset();
        if (_student)
            _student->setHost(nullptr);
        _window.reset();
        _student.reset();
        _presenterPump.reset();
        _presenter.reset();
    }

    void statusBarShowsTheLectureAndTheCameraFollowsUntilFreed() {
        QTRY_VERIFY_WITH_TIMEOUT(_window->lectureLabel()->text().contains("live"), 5000);
        QVERIFY(_window->lectureLabel()->text().contains("teacher's viewer"));
        QAction* follow = _window->followPresenterAction();
        QVERIFY(follow->isEnabled());
        QVERIFY(follow->isChecked());
        auto eyeZ = [this] { return _window->camera()->eye.z; };
        QTRY_VERIFY_WITH_TIMEOUT(std::abs(eyeZ() - 4.0) < 1e-6, 5000);

        // Freed: the presenter's camera moves, the student's stays where it is.
        follow->setChecked(false);
        QVERIFY(!_student->followPresenter());
        _presenterHost._camera.eye = {0.0, 0.0, 9.0};
        QTest::qWait(600);
        QCOMPARE(_window->camera()->eye.z, 4.0);
        // Checked again: it snaps back to the presenter's view.
        follow->setChecked(true);
        QTRY_VERIFY_WITH_TIMEOUT(std::abs(eyeZ() - 9.0) < 1e-6, 5000);
    }

    void thePresentersPointerShowsOverTheStudentsView() {
        QLabel* marker = _window->presenterPointerMarker();
        QVERIFY(marker != nullptr);
        QVERIFY(!marker->isVisible());
        _presenterHost._pointer = PointerState{true, 0.25, 0.75};
        ui::RenderView* view = _window->renderView();
        const QPoint want(int(0.25 * view->width()), int(0.75 * view->height()));
        QTRY_VERIFY_WITH_TIMEOUT(marker->isVisible(), 5000);
        QTRY_VERIFY_WITH_TIMEOUT((marker->geometry().center() - want).manhattanLength() <= 2, 5000);
        _presenterHost._pointer = PointerState{};
        QTRY_VERIFY_WITH_TIMEOUT(!marker->isVisible(), 5000);
    }

    void editingIsRefusedWithAMessageWhileJoined() {
        QVERIFY(!_window->editModeAction()->isEnabled());
        const std::uint64_t before = _student->world().hash();
        const std::size_t selected = _student->world().selectedEntities().size();
        ui::RenderView* view = _window->renderView();
        QTest::mouseClick(view, Qt::RightButton, {}, view->rect().center());
        QTRY_VERIFY_WITH_TIMEOUT(_window->statusBar()->currentMessage().contains("editing is off"),
                                 3000);
        QCOMPARE(_student->world().selectedEntities().size(), selected);
        QCOMPARE(_student->world().hash(), before);
        bool logged = false;
        for (const LogEntry& entry : _student->log().entries())
            logged = logged || entry.text.find("editing is off") != std::string::npos;
        QVERIFY(logged);
    }

private:
    QTemporaryDir _dir;
    PresenterHost _presenterHost;
    std::unique_ptr<ViewerCore> _presenter;
    std::unique_ptr<ui::CoreEventPump> _presenterPump;
    std::unique_ptr<ViewerCore> _student;
    std::unique_ptr<ui::MainWindow> _window;
    std::unique_ptr<ui::CoreEventPump> _studentPump;
};

}  // namespace nb::viewer

QTEST_MAIN(nb::viewer::LectureGuiTest)
#include "lecture_gui_test.moc"
