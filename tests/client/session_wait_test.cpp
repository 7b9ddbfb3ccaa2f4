// The waiting calls of nb::Session: step checkpoints, the animation barrier, request
// timeouts; a viewer thread answers (or does not) while the user's thread waits.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "nb/session.h"
#include "temp_dir.h"
#include "test_meshes.h"
#include "test_peer.h"

namespace nb {
namespace {

namespace pb = nubuck::v1;
using namespace std::chrono_literals;
using test::TestPeer;
using Clock = std::chrono::steady_clock;

ConnectOptions optionsFor(const std::string& endpoint) {
    ConnectOptions o;
    o.endpoint = endpoint;
    o.connectTimeout = 10s;
    o.requestTimeout = 10s;
    return o;
}

// Answers the first frame of `body` kind with `reply(envelope)` from another thread.
std::thread answerWhenSeen(TestPeer& peer, pb::Envelope::BodyCase body,
                           std::function<pb::Event(const pb::Envelope&)> reply) {
    return std::thread([&peer, body, reply] {
        pb::Envelope seen;
        bool found = peer.waitUntil(
            [&](const TestPeer::State& s) {
                for (const auto& e : s.other) {
                    if (e.body_case() == body) {
                        seen = e;
                        return true;
                    }
                }
                return false;
            },
            10s);
        if (found)
            peer.sendEvent(reply(seen));
    });
}

TEST(SessionWait, StepBlocksUntilPermission) {
    test::TempDir dir;
    TestPeer peer({dir.endpoint(), 1, true, 1, true});
    auto session = Session::tryConnect(optionsFor(dir.endpoint())).value();
    int mouseEvents = 0;
    session.onMouse([&](const MouseEvent&) { ++mouseEvents; });
    auto viewer = answerWhenSeen(peer, pb::Envelope::kStepCheckpoint, [&](const pb::Envelope& e) {
        // An unrelated event first: it is delivered while the step waits.
        pb::Event mouse;
        mouse.mutable_mouse()->set_action(pb::MOUSE_ACTION_MOVE);
        peer.sendEvent(mouse);
        pb::Event permission;
        permission.mutable_step_permission()->set_checkpoint(e.step_checkpoint().checkpoint());
        permission.mutable_step_permission()->set_mode(pb::STEP_MODE_RUN);
        return permission;
    });
    auto mode = session.tryStep({"merge", "bridge found", 2}, 10s);
    viewer.join();
    ASSERT_TRUE(mode.ok()) << mode.error().describe();
    EXPECT_EQ(mode.value(), StepMode::Run);
    EXPECT_EQ(mouseEvents, 1);
    auto checkpoint = peer.state().other.at(0).step_checkpoint();
    EXPECT_TRUE(checkpoint.wait());
    EXPECT_EQ(checkpoint.phase(), "merge");
    EXPECT_EQ(checkpoint.step_index(), 2u);
}

TEST(SessionWait, AnimationBarrier) {
    test::TempDir dir;
    TestPeer peer({dir.endpoint(), 1, true, 1, true});
    auto session = Session::tryConnect(optionsFor(dir.endpoint())).value();
    Graph g = test::makeTorus(3, 4);
    MeshId mesh = session.createMesh(g);
    std::vector<VertexId> vs{VertexId{0}, VertexId{1}};
    std::vector<Vec3> targets{{1, 1, 1}, {2, 2, 2}};
    AnimationId anim = session.animate(Animation().moveVertices(mesh, vs, targets).fixedTime(0.2));
    ASSERT_TRUE(anim.isValid());
    auto viewer = answerWhenSeen(peer, pb::Envelope::kWaitForAnimations, [](const pb::Envelope& e) {
        pb::Event done;
        done.mutable_animations_done()->set_barrier(e.wait_for_animations().barrier());
        return done;
    });
    std::vector<AnimationId> ids{anim};
    auto waited = session.tryWaitForAnimations(ids, 10s);
    viewer.join();
    ASSERT_TRUE(waited.ok()) << waited.error().describe();
    auto s = peer.state();
    ASSERT_EQ(s.other.at(0).body_case(), pb::Envelope::kAnimation);
    EXPECT_EQ(s.other.at(0).animation().tracks(0).targets_size(), 6);
    EXPECT_EQ(s.other.at(1).wait_for_animations().animations(0), anim.value());
}

TEST(SessionWait, RequestTimeout) {
    test::TempDir dir;
    TestPeer peer({dir.endpoint(), 1, true, 1, /*answerQueries=*/false});
    ConnectOptions o = optionsFor(dir.endpoint());
    o.requestTimeout = 300ms;
    auto session = Session::tryConnect(o).value();
    auto start = Clock::now();
    auto sync = session.trySync();
    ASSERT_FALSE(sync.ok());
    EXPECT_EQ(sync.error().code, ErrorCode::Timeout);
    EXPECT_LT(Clock::now() - start, 3s);
    EXPECT_EQ(session.tryStep({"p", "d", 0}, 200ms).error().code, ErrorCode::Timeout);
    EXPECT_EQ(session.tryWaitForAnimations({}, 200ms).error().code, ErrorCode::Timeout);
}

// A step without a timeout waits as long as the viewer is there, not longer: a viewer
// that stops answering heartbeats ends the wait with NotConnected after the timeout.
TEST(SessionWait, StepEndsWhenViewerGoesSilent) {
    test::TempDir dir;
    TestPeer peer({dir.endpoint(), 1, /*sendHeartbeats=*/false, 1});
    ConnectOptions o = optionsFor(dir.endpoint());
    o.heartbeatInterval = 100ms;
    o.heartbeatTimeout = 500ms;
    auto session = Session::tryConnect(o).value();
    auto start = Clock::now();
    auto mode = session.tryStep({"p", "d", 0});
    ASSERT_FALSE(mode.ok());
    EXPECT_EQ(mode.error().code, ErrorCode::NotConnected) << mode.error().describe();
    EXPECT_NE(mode.error().message.find("step permission"), std::string::npos);
    EXPECT_LT(Clock::now() - start, 5s);
}

// A viewer that goes away while a query waits ends the query at once, well before the
// request timeout.
TEST(SessionWait, QueryEndsWhenViewerCloses) {
    test::TempDir dir;
    auto peer = std::make_unique<TestPeer>(
        TestPeer::Options{dir.endpoint(), 1, true, 1, /*answerQueries=*/false});
    ConnectOptions o = optionsFor(dir.endpoint());
    o.requestTimeout = 30s;
    auto session = Session::tryConnect(o).value();
    std::thread closer([&] {
        peer->waitUntil([](const TestPeer::State& s) { return !s.other.empty(); }, 10s);
        peer->stop();
    });
    auto start = Clock::now();
    auto sync = session.trySync();
    closer.join();
    ASSERT_FALSE(sync.ok());
    EXPECT_EQ(sync.error().code, ErrorCode::NotConnected) << sync.error().describe();
    EXPECT_LT(Clock::now() - start, 10s);
}

}  // namespace
}  // namespace nb
