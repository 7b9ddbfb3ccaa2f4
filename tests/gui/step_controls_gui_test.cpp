// The Stepping toolbar of the real main window with the real viewer core: a raw protocol
// peer (and a real nb::Session in a thread) waits at step checkpoints; the toolbar shows
// the checkpoint, and Step, Next Phase, Run and Abort send Event.step_permission back.
#include "protocol_peer.h"
#include "window_rig.h"

#include "viewer/ui/main_window.h"
#include "viewer/ui/render_view.h"
#include "viewer/ui/step_controls.h"

#include "viewer/core/viewer_core.h"

#include "nb/nb.h"

#include <QAction>
#include <QLabel>
#include <QTest>

#include <future>
#include <optional>
#include <thread>
#include <utility>

using nb::viewer::testing::ProtocolPeer;
using nb::viewer::ui::StepControls;

namespace {

using Answer = std::pair<std::uint32_t, nubuck::v1::StepMode>;

using nb::viewer::testing::stepCheckpoint;

// The next StepPermission the peer receives, or nothing within `timeoutMs`.
std::optional<Answer> permission(ProtocolPeer& peer, int timeoutMs = 10000) {
    const auto granted = peer.waitForStepPermission(timeoutMs);
    if (!granted) {
        return std::nullopt;
    }
    return Answer{granted->checkpoint(), granted->mode()};
}

}  // namespace

class StepControlsGuiTest : public QObject {
    Q_OBJECT

private slots:
    void init() {
        const std::string error = _rig.start();
        QVERIFY2(error.empty(), error.c_str());
        _steps = _rig.window->stepControls();
        _peer = std::make_unique<ProtocolPeer>(_rig.core->endpoint());
        QVERIFY(_peer->handshake("stepper", 0x57e9));
    }

    void cleanup() {
        _peer.reset();
        _rig.stop();
    }

    void disabledWhileNothingWaits() {
        for (QAction* action : actions()) {
            QVERIFY(!action->isEnabled());
        }
        QVERIFY(_steps->statusLabel()->text().isEmpty());
        QVERIFY(!_steps->isVisible());  // the toolbar comes with the first checkpoint
    }

    void stepShowsTheCheckpointAndAnswersIt() {
        _peer->send(stepCheckpoint(11, "sweep", "edge 4-7", 3));
        QTRY_VERIFY_WITH_TIMEOUT(_steps->stepAction()->isEnabled(), 10000);
        QVERIFY(_steps->isVisible());
        for (QAction* action : actions()) {
            QVERIFY(action->isEnabled());
        }
        const QString shown = _steps->statusLabel()->text();
        QVERIFY2(shown.contains("stepper") && shown.contains("sweep") && shown.contains("3") &&
                     shown.contains("edge 4-7"),
                 qPrintable(shown));

        _steps->stepAction()->trigger();
        for (QAction* action : actions()) {
            QVERIFY(!action->isEnabled());
        }
        QCOMPARE(permission(*_peer), std::optional(Answer{11, nubuck::v1::STEP_MODE_STEP}));
        QVERIFY(_steps->statusLabel()->text().isEmpty());
        QVERIFY(_steps->isVisible());

        // The key does the same, from the render view.
        _peer->send(stepCheckpoint(12, "sweep", "edge 7-2", 4));
        QTRY_VERIFY_WITH_TIMEOUT(_steps->stepAction()->isEnabled(), 10000);
        QVERIFY(nb::viewer::testing::pressInActiveWindow(
            _rig.window.get(), _rig.window->renderView(), Qt::Key_F10, Qt::NoModifier,
            [&] { return !_steps->stepAction()->isEnabled(); }));
        QCOMPARE(permission(*_peer), std::optional(Answer{12, nubuck::v1::STEP_MODE_STEP}));
        QVERIFY(!_steps->stepAction()->isEnabled());
    }

    void nextPhaseStepsThroughThePhaseAndStopsAtTheNext() {
        _peer->send(stepCheckpoint(1, "sweep", "a", 1));
        QTRY_VERIFY_WITH_TIMEOUT(_steps->nextPhaseAction()->isEnabled(), 10000);
        _steps->nextPhaseAction()->trigger();
        QCOMPARE(permission(*_peer), std::optional(Answer{1, nubuck::v1::STEP_MODE_NEXT_PHASE}));
        for (std::uint32_t id : {2u, 3u, 4u}) {
            _peer->send(stepCheckpoint(id, "sweep", "b", id));
            QCOMPARE(permission(*_peer), std::optional(Answer{id, nubuck::v1::STEP_MODE_STEP}));
            QVERIFY(!_steps->stepAction()->isEnabled());
        }
        _peer->send(stepCheckpoint(5, "merge", "first bridge", 1));
        QTRY_VERIFY_WITH_TIMEOUT(_steps->stepAction()->isEnabled(), 10000);
        QVERIFY(_steps->statusLabel()->text().contains("merge"));
        QVERIFY(!permission(*_peer, 300).has_value());  // it waits for the user
        _steps->stepAction()->trigger();
        QCOMPARE(permission(*_peer), std::optional(Answer{5, nubuck::v1::STEP_MODE_STEP}));
    }

    void runAnswersLaterCheckpointsAtOnce() {
        _peer->send(stepCheckpoint(1, "sweep", "a", 1));
        QTRY_VERIFY_WITH_TIMEOUT(_steps->runAction()->isEnabled(), 10000);
        _steps->runAction()->trigger();
        QCOMPARE(permission(*_peer), std::optional(Answer{1, nubuck::v1::STEP_MODE_RUN}));
        for (std::uint32_t id : {2u, 3u}) {
            _peer->send(stepCheckpoint(id, id == 2 ? "sweep" : "merge", "b", id));
            QCOMPARE(permission(*_peer), std::optional(Answer{id, nubuck::v1::STEP_MODE_RUN}));
        }
        QVERIFY(!_steps->stepAction()->isEnabled());
    }

    void abortSendsAbort() {
        _peer->send(stepCheckpoint(9, "sweep", "a", 1));
        QTRY_VERIFY_WITH_TIMEOUT(_steps->abortAction()->isEnabled(), 10000);
        _steps->abortAction()->trigger();
        QCOMPARE(permission(*_peer), std::optional(Answer{9, nubuck::v1::STEP_MODE_ABORT}));
        QVERIFY(!_steps->abortAction()->isEnabled());
    }

    void theOldestOfSeveralWaitingClientsIsAnswered() {
        _peer->send(stepCheckpoint(1, "sweep", "first", 1));
        QTRY_VERIFY_WITH_TIMEOUT(_steps->stepAction()->isEnabled(), 10000);
        ProtocolPeer second(_rig.core->endpoint());
        QVERIFY(second.handshake("second", 0x5ec0));
        second.send(stepCheckpoint(1, "hull", "second", 1));
        QTRY_VERIFY_WITH_TIMEOUT(_steps->statusLabel()->text().contains("1 more waiting"), 10000);
        QVERIFY(_steps->statusLabel()->text().contains("stepper"));
        _steps->stepAction()->trigger();
        QCOMPARE(permission(*_peer), std::optional(Answer{1, nubuck::v1::STEP_MODE_STEP}));
        QVERIFY(_steps->statusLabel()->text().contains("second"));
        QVERIFY(!_steps->statusLabel()->text().contains("more waiting"));
        _steps->stepAction()->trigger();
        QCOMPARE(permission(second), std::optional(Answer{1, nubuck::v1::STEP_MODE_STEP}));
    }

    void aClientThatLeavesWhileWaitingDisablesTheControls() {
        _peer->send(stepCheckpoint(1, "sweep", "a", 1));
        QTRY_VERIFY_WITH_TIMEOUT(_steps->stepAction()->isEnabled(), 10000);
        nubuck::v1::Envelope bye;
        bye.mutable_goodbye();
        _peer->send(bye);
        QTRY_VERIFY_WITH_TIMEOUT(!_steps->stepAction()->isEnabled(), 10000);
        QVERIFY(_steps->statusLabel()->text().isEmpty());
        QVERIFY(_rig.core->pendingCheckpoints().empty());
    }

    // A real client: nb::Session::tryStep blocks in its thread until Step is pressed.
    void sessionTryStepReturnsStepAfterTheAction() {
        std::promise<nb::Result<nb::StepMode>> result;
        std::future<nb::Result<nb::StepMode>> stepped = result.get_future();
        std::thread client([&, endpoint = _rig.core->endpoint()] {
            nb::ConnectOptions options;
            options.endpoint = endpoint;
            options.clientName = "session-stepper";
            options.connectTimeout = std::chrono::milliseconds(30000);
            options.errorHandler = [](const nb::Error&) {};
            nb::Result<nb::Session> session = nb::Session::tryConnect(options);
            if (!session) {
                result.set_value(session.error());
                return;
            }
            result.set_value(session.value().tryStep({"hull", "add point 5", 5},
                                                     std::chrono::milliseconds(30000)));
        });
        auto ready = [&] {
            return stepped.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
        };
        QTRY_VERIFY_WITH_TIMEOUT(_steps->stepAction()->isEnabled() || ready(), 30000);
        QVERIFY(_steps->statusLabel()->text().contains("session-stepper"));
        QVERIFY(_steps->statusLabel()->text().contains("add point 5"));
        QTest::qWait(200);
        QVERIFY(!ready());  // still blocked: nobody pressed Step
        _steps->stepAction()->trigger();
        QTRY_VERIFY_WITH_TIMEOUT(ready(), 30000);
        client.join();
        const nb::Result<nb::StepMode> mode = stepped.get();
        QVERIFY2(mode.ok(), mode.ok() ? "" : mode.error().message.c_str());
        QCOMPARE(int(mode.value()), int(nb::StepMode::Step));
    }

    // A recorded run waits at its checkpoint again when replayed, until Step is pressed.
    void aReplayWaitsAtTheRecordedCheckpoint() {
        const std::string file = _rig.dir->filePath("run.nbrec").toStdString();
        const std::string endpoint = _rig.core->endpoint();
        auto connect = [endpoint](const std::string& record) {
            nb::ConnectOptions options;
            options.endpoint = endpoint;
            options.clientName = "recorded-stepper";
            options.connectTimeout = std::chrono::milliseconds(30000);
            options.recordPath = record;
            options.errorHandler = [](const nb::Error&) {};
            return nb::Session::tryConnect(options);
        };
        std::promise<std::string> recorded;
        std::future<std::string> recording = recorded.get_future();
        std::thread recorder([&] {
            nb::Result<nb::Session> session = connect(file);
            if (!session) {
                recorded.set_value(session.error().message);
                return;
            }
            nb::Graph graph;
            graph.addVertex(nb::Vec3{0, 0, 0});
            const nb::MeshId mesh = session.value().createMesh(graph);
            const auto step = session.value().tryStep({"build", "first point", 1},
                                                      std::chrono::milliseconds(30000));
            graph.addVertex(nb::Vec3{1, 0, 0});
            session.value().updateMesh(mesh, graph);
            const auto synced = session.value().trySync();
            recorded.set_value(!step ? step.error().message
                                     : (!synced ? synced.error().message : std::string()));
        });
        QTRY_VERIFY_WITH_TIMEOUT(_steps->stepAction()->isEnabled(), 30000);
        _steps->stepAction()->trigger();
        // The viewer core runs on this thread: keep it going until the recorder is done.
        QTRY_VERIFY_WITH_TIMEOUT(
            recording.wait_for(std::chrono::seconds(0)) == std::future_status::ready, 30000);
        recorder.join();
        QCOMPARE(QString::fromStdString(recording.get()), QString());

        std::promise<nb::Result<nb::ReplayStats>> replayed;
        std::future<nb::Result<nb::ReplayStats>> replay = replayed.get_future();
        std::thread replayer([&] {
            nb::Result<nb::Session> session = connect({});
            if (!session) {
                replayed.set_value(session.error());
                return;
            }
            nb::ReplayOptions options;
            options.speed = 0.0;
            replayed.set_value(session.value().tryReplay(file, options));
        });
        auto ready = [&] {
            return replay.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
        };
        QTRY_VERIFY_WITH_TIMEOUT(_steps->stepAction()->isEnabled() || ready(), 30000);
        QVERIFY(_steps->statusLabel()->text().contains("first point"));
        QTest::qWait(200);
        QVERIFY(!ready());  // the replay waits for the user, as the recorded run did
        _steps->stepAction()->trigger();
        QTRY_VERIFY_WITH_TIMEOUT(ready(), 30000);
        replayer.join();
        const nb::Result<nb::ReplayStats> stats = replay.get();
        QVERIFY2(stats.ok(), stats.ok() ? "" : stats.error().message.c_str());
        QCOMPARE(stats.value().checkpoints, std::size_t(1));
        QVERIFY(stats.value().messages >= 3);
    }

private:
    std::vector<QAction*> actions() const {
        return {_steps->stepAction(), _steps->nextPhaseAction(), _steps->runAction(),
                _steps->abortAction()};
    }

    nb::viewer::testing::WindowRig _rig;
    StepControls* _steps = nullptr;
    std::unique_ptr<ProtocolPeer> _peer;
};

QTEST_MAIN(StepControlsGuiTest)
#include "step_controls_gui_test.moc"
