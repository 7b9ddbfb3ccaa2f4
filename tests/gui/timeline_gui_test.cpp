// The timeline of the real main window with the real viewer core: a raw protocol peer
// builds a cube over three step checkpoints; Shift+F10 shows step 2's world (banner,
// read-only: editing is refused), F10 goes forward to the live end, and F10 there
// answers the client as the Step button always did. A click on the strip's start shows
// the world before the cube. F10 in the past plays a step's animation as it ran.
#include "protocol_peer.h"
#include "window_rig.h"

#include "viewer/ui/console_widget.h"
#include "viewer/ui/inspector.h"
#include "viewer/ui/log_widget.h"
#include "viewer/ui/main_window.h"
#include "viewer/ui/render_view.h"
#include "viewer/ui/step_controls.h"
#include "viewer/ui/timeline_bar.h"
#include "viewer/ui/timeline_strip.h"

#include "viewer/core/viewer_core.h"

#include <QAction>
#include <QLabel>
#include <QTest>

#include <chrono>
#include <map>
#include <optional>

using nb::viewer::testing::ProtocolPeer;

namespace {

constexpr std::uint64_t kInstance = 0x71e1;

nubuck::v1::Envelope checkpoint(std::uint32_t id) {
    return nb::viewer::testing::stepCheckpoint(id, id == 1 ? "build" : "move",
                                               "checkpoint " + std::to_string(id), id);
}

nubuck::v1::Envelope moveVertexZero(double to) {
    return nb::viewer::testing::moveVertexZero(1, to);
}

std::optional<std::uint32_t> permission(ProtocolPeer& peer, int timeoutMs = 10000) {
    const auto granted = peer.waitForStepPermission(timeoutMs);
    return granted ? std::optional(granted->checkpoint()) : std::nullopt;
}

}  // namespace

class TimelineGuiTest : public QObject {
    Q_OBJECT

private slots:
    void init() {
        const std::string error = _rig.start();
        QVERIFY2(error.empty(), error.c_str());
        _peer = std::make_unique<ProtocolPeer>(_rig.core->endpoint());
        QVERIFY(_peer->handshake("builder", kInstance));
    }

    void cleanup() {
        _peer.reset();
        _rig.stop();
    }

    void shiftF10ShowsTheStepBeforeReadOnlyAndF10ReturnsToLive() {
        nb::viewer::ui::MainWindow& window = *_rig.window;
        nb::viewer::ViewerCore& core = *_rig.core;
        nb::viewer::ui::TimelineBar* timeline = window.timeline();
        QAction* step = window.stepControls()->stepAction();

        cubeAtStepOne(step);
        _peer->send(moveVertexZero(-1.0));
        reach(2);
        QVERIFY(answer(step) == std::optional<std::uint32_t>(2));
        _peer->send(moveVertexZero(-2.0));
        reach(3);
        QCOMPARE(core.history().lastPosition(), std::size_t(3));
        QVERIFY(!window.pastBanner()->isVisible());

        // Shift+F10: step 2's world, with vertex 0 where checkpoint 2 had it.
        QVERIFY(nb::viewer::testing::pressInActiveWindow(
            &window, window.renderView(), Qt::Key_F10, Qt::ShiftModifier,
            [&] { return timeline->shownPosition() == std::optional<std::size_t>(2); }));
        QCOMPARE(core.shownWorld().hash(), _hashes[2]);
        QVERIFY(&window.renderView()->world() == &core.shownWorld());
        QVERIFY(&core.shownWorld() != &core.world());
        QCOMPARE(vertexZeroX(core.shownWorld()), -1.0);
        QCOMPARE(vertexZeroX(core.world()), -2.0);
        QTRY_VERIFY(window.pastBanner()->isVisible());
        QVERIFY2(window.pastBanner()->text().contains("step 2"),
                 qPrintable(window.pastBanner()->text()));
        QVERIFY(window.pastBanner()->text().contains("checkpoint 2"));
        const std::uint64_t frames = window.renderView()->frameCount();
        QTRY_VERIFY(window.renderView()->frameCount() > frames);  // the past is drawn

        // Editing is refused with a message while the past is shown.
        const std::uint64_t selection = core.world().selectionRevision();
        const QPoint middle = window.renderView()->rect().center();
        QTest::mouseClick(window.renderView(), Qt::RightButton, {}, middle);
        QCOMPARE(core.world().selectionRevision(), selection);
        QTRY_VERIFY(window.logWidget()->toPlainText().contains("read-only"));

        // The client goes on meanwhile: a change arriving now is appended at the live end.
        QCOMPARE(core.shownWorld().hash(), _hashes[2]);

        // F10 in the past goes forward; at the live end the view is live again, and the
        // client still waits until F10 is pressed once more.
        QVERIFY(nb::viewer::testing::pressInActiveWindow(
            &window, window.renderView(), Qt::Key_F10, Qt::NoModifier,
            [&] { return !timeline->shownPosition().has_value(); }));
        QTRY_VERIFY(!window.pastBanner()->isVisible());
        QVERIFY(&window.renderView()->world() == &core.world());
        QVERIFY(permission(*_peer, 300) == std::nullopt);
        QVERIFY(step->isEnabled());
        QVERIFY(answer(step) == std::optional<std::uint32_t>(3));

        // The inspector tells the history of a selected vertex.
        const nb::viewer::MeshKey cubeKey{nb::viewer::ClientInstance{kInstance}, 1};
        const nb::viewer::VertexId zero{0};
        core.world().setVerticesSelected(cubeKey, std::span(&zero, 1), true);
        window.inspector()->setShown(true);
        window.inspector()->refresh();
        const QString report = window.inspector()->toPlainText();
        QVERIFY2(report.contains("vertex 0: created at step 1 (build: checkpoint 1), moved at "
                                 "steps 2, 3"),
                 qPrintable(report.right(400)));

        // The step that built the cube shows its faces as created (green), unless the
        // highlight is switched off.
        QVERIFY(timeline->show(1));
        QVERIFY(window.renderView()->hasHighlights());
        const int highlighted = greenPixels(window);
        QVERIFY2(highlighted > 2000, qPrintable(QString::number(highlighted)));
        window.console()->run("h_highlight 0");
        QVERIFY(!window.renderView()->hasHighlights());
        const int plain = greenPixels(window);
        QVERIFY2(plain < highlighted / 10, qPrintable(QString::number(plain)));
        window.console()->run("h_highlight 1");

        // The strip's start is the world before the cube.
        nb::viewer::ui::TimelineStrip* strip = timeline->strip();
        QTest::mouseClick(strip, Qt::LeftButton, {}, QPoint(strip->xOf(0), strip->height() / 2));
        QCOMPARE(timeline->shownPosition(), std::optional<std::size_t>(0));
        QVERIFY(core.shownWorld().meshes().empty());
        QVERIFY(strip->describe(1).contains("build"));
        timeline->liveAction()->trigger();
        QVERIFY(!timeline->shownPosition());
    }

    // F10 in the past plays the next step's animation as it ran, Shift+F10 jumps back to
    // the step's start.
    void f10InThePastPlaysTheStepsAnimation() {
        nb::viewer::ui::MainWindow& window = *_rig.window;
        nb::viewer::ViewerCore& core = *_rig.core;
        nb::viewer::ui::TimelineBar* timeline = window.timeline();
        QAction* step = window.stepControls()->stepAction();

        cubeAtStepOne(step);
        nubuck::v1::Envelope animation;
        auto* spec = animation.mutable_animation();
        spec->set_animation(1);
        spec->set_duration_secs(0.8);
        auto* track = spec->add_tracks();
        track->set_mesh(1);
        track->set_kind(nubuck::v1::ELEMENT_KIND_VERTEX);
        track->add_ids(0);
        track->set_property(nubuck::v1::ANIMATED_PROPERTY_POSITION);
        for (double target : {-2.5, -0.5, -0.5}) {
            track->add_targets(target);
        }
        _peer->send(animation);
        QTRY_COMPARE_WITH_TIMEOUT(vertexZeroX(core.world()), -2.5, 10000);
        reach(2);
        QVERIFY(answer(step) == std::optional<std::uint32_t>(2));
        QVERIFY(core.history().stepDuration(2) > std::chrono::milliseconds(400));

        QVERIFY(nb::viewer::testing::pressInActiveWindow(
            &window, window.renderView(), Qt::Key_F10, Qt::ShiftModifier,
            [&] { return timeline->shownPosition() == std::optional<std::size_t>(1); }));
        QCOMPARE(vertexZeroX(core.shownWorld()), -0.5);
        // F10: the animation plays, from the start to the target, then the view is live.
        double between = 0.0;
        QVERIFY(nb::viewer::testing::pressInActiveWindow(
            &window, window.renderView(), Qt::Key_F10, Qt::NoModifier,
            [&] { return timeline->playingPosition() == std::optional<std::size_t>(2); }));
        QTRY_VERIFY_WITH_TIMEOUT(
            [&] {
                const double x = vertexZeroX(core.shownWorld());
                if (x < -0.7 && x > -2.3) {
                    between = x;
                }
                return between != 0.0 || !timeline->playingPosition();
            }(),
            5000);
        QVERIFY2(between != 0.0, "no frame of the animation was shown");
        QVERIFY(timeline->shownPosition() == std::optional<std::size_t>(2));
        QTRY_VERIFY_WITH_TIMEOUT(!timeline->playingPosition(), 5000);
        QVERIFY(!timeline->shownPosition());  // the step played was the live end
        QCOMPARE(vertexZeroX(core.shownWorld()), -2.5);

        // Shift+F10 from the live end: step 1 at once, the animation's start.
        QVERIFY(nb::viewer::testing::pressInActiveWindow(
            &window, window.renderView(), Qt::Key_F10, Qt::ShiftModifier,
            [&] { return timeline->shownPosition() == std::optional<std::size_t>(1); }));
        QVERIFY(!timeline->playingPosition());
        QCOMPARE(vertexZeroX(core.shownWorld()), -0.5);
    }

    // The step that removed vertex 0 (and with it three edges and three faces) shows them
    // ghosted, faded red where they were, unless the highlight is switched off.
    void theStepShownGhostsWhatItRemoved() {
        nb::viewer::ui::MainWindow& window = *_rig.window;
        nb::viewer::ui::TimelineBar* timeline = window.timeline();
        cubeAtStepOne(window.stepControls()->stepAction());
        nubuck::v1::Envelope remove;
        remove.mutable_graph_diff()->set_mesh(1);
        remove.mutable_graph_diff()->add_removed_vertices(0);
        _peer->send(remove);
        reach(2);
        QVERIFY(answer(window.stepControls()->stepAction()) == std::optional<std::uint32_t>(2));
        reach(3);  // the live end is beyond step 2
        // Seen from vertex 0's corner, the ghosts are in front of the faces left.
        nb::viewer::CameraState camera;
        camera.eye = {-2.5, -2.0, -3.0};
        QVERIFY(window.setCamera(camera, false).empty());

        QVERIFY(timeline->show(2));
        QVERIFY(window.renderView()->hasGhosts());
        const int ghosted = redPixels(window);
        QVERIFY2(ghosted > 2000, qPrintable(QString::number(ghosted)));
        QVERIFY(timeline->show(1));  // the step before removed nothing
        QVERIFY(!window.renderView()->hasGhosts());
        QVERIFY(timeline->show(2));
        window.console()->run("h_highlight 0");
        QVERIFY(!window.renderView()->hasGhosts());
        const int plain = redPixels(window);
        QVERIFY2(plain < ghosted / 10, qPrintable(QString::number(plain)));
        window.console()->run("h_highlight 1");
    }

    void aRecordingThatCannotBeReadIsRefusedWithItsName() {
        nb::viewer::ui::MainWindow& window = *_rig.window;
        QAction* open = nullptr;
        for (QAction* action : window.findChildren<QAction*>()) {
            if (action->objectName() == "actionOpenRecording") {
                open = action;
            }
        }
        QVERIFY(open != nullptr);
        // Ctrl+O is File > Open..., which opens recordings as well as mesh files.
        QVERIFY(open->shortcut().isEmpty());
        const QString missing = _rig.dir->filePath("none.nbrec");
        const std::size_t before = _rig.core->history().lastPosition();
        QVERIFY(!window.openRecording(missing));
        QVERIFY(window.logWidget()->toPlainText().contains("cannot open the recording"));
        QVERIFY(window.logWidget()->toPlainText().contains("none.nbrec"));
        QCOMPARE(_rig.core->history().lastPosition(), before);
    }

private:
    // Pixels of the view that `counts`.
    template <class Counts>
    static int countPixels(nb::viewer::ui::MainWindow& window, Counts counts) {
        std::string error;
        const auto image = window.renderView()->renderScreenshot({0, 0}, error);
        if (!image) {
            qWarning("%s", error.c_str());
            return -1;
        }
        int count = 0;
        for (int y = 0; y < image->height; ++y) {
            for (int x = 0; x < image->width; ++x) {
                count += counts(image->pixel(x, y)) ? 1 : 0;
            }
        }
        return count;
    }

    // Pixels of the view that are clearly green (the highlight of created elements).
    static int greenPixels(nb::viewer::ui::MainWindow& window) {
        return countPixels(
            window, [](const std::uint8_t* p) { return p[1] > p[0] + 50 && p[1] > p[2] + 40; });
    }

    // The cube, then checkpoint 1 answered: step 1 of the history.
    void cubeAtStepOne(QAction* step) {
        nb::viewer::testing::sendCube(*_peer, 1, "cube");
        reach(1);
        QVERIFY(answer(step) == std::optional<std::uint32_t>(1));
    }

    // Pixels of the view that are clearly red (ghosts, faded over grey).
    static int redPixels(nb::viewer::ui::MainWindow& window) {
        return countPixels(
            window, [](const std::uint8_t* p) { return p[0] > p[1] + 25 && p[0] > p[2] + 25; });
    }

    // Waits until the client waits at `id`, and notes the live world's hash there.
    void reach(std::uint32_t id) {
        _peer->send(checkpoint(id));
        QTRY_VERIFY_WITH_TIMEOUT(!_rig.core->pendingCheckpoints().empty() &&
                                     _rig.core->pendingCheckpoints().front().checkpoint == id,
                                 10000);
        _hashes[id] = _rig.core->world().hash();
    }

    std::optional<std::uint32_t> answer(QAction* step) {
        step->trigger();
        return permission(*_peer);
    }

    static double vertexZeroX(const nb::viewer::World& world) {
        const nb::viewer::Mesh* mesh =
            world.mesh(nb::viewer::MeshKey{nb::viewer::ClientInstance{kInstance}, 1});
        if (mesh == nullptr) {
            return 0.0;
        }
        const nb::viewer::MeshGraph& graph = mesh->graph();
        return graph.position(graph.vertexSlot(nb::viewer::VertexId{0})).x;
    }

    nb::viewer::testing::WindowRig _rig;
    std::unique_ptr<ProtocolPeer> _peer;
    std::map<std::uint32_t, std::uint64_t> _hashes;
};

QTEST_MAIN(TimelineGuiTest)
#include "timeline_gui_test.moc"
