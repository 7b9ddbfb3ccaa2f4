// Stepping forward in the past plays a step's animations: the history keeps the frames the
// viewer's animator wrote while a step ran, with their times (History::frame), and
// History::showPlaying shows the step at a time into it. A vertex moved by a 1 s
// animation is part of the way at 0.45 s, at its target at the end, where the world equals
// the step's own; showing the step before again is the step's start.
#include <gtest/gtest.h>

#include <chrono>

#include "viewer/core/animator.h"
#include "viewer/core/graph_diff_inverse.h"
#include "viewer/core/history.h"
#include "viewer/world/world.h"

namespace nb::viewer {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

const MeshKey kMesh{ClientInstance{7}, 1};

double vertexZeroX(const World& world) {
    const Mesh* mesh = world.mesh(kMesh);
    if (mesh == nullptr)
        return -100.0;
    return mesh->graph().position(mesh->graph().vertexSlot(VertexId{0})).x;
}

class HistoryPlaybackTest : public ::testing::Test {
protected:
    // Step 1 makes a mesh of two vertices; step 2 moves vertex 0 from x = 0 to x = 1 in a
    // 1 s animation the animator advances every 100 ms, as the viewer's tick does.
    void SetUp() override {
        ASSERT_FALSE(live.createMesh(kMesh, {}));
        OwnedGraphDiff vertices;
        vertices.vertexIds = {0, 1};
        vertices.positions = {0, 0, 0, 0, 1, 0};
        ASSERT_FALSE(live.applyGraphDiff(kMesh, vertices.view()));
        history.closeStep(t0);

        AnimationSpec move;
        move.animation = 1;
        move.durationSecs = 1.0;
        move.tracks.push_back(
            {kMesh, ElementKind::Vertex, {0}, AnimatedProperty::Position, {1.0, 0.0, 0.0}});
        const Clock::time_point start = t0 + 1s;
        ASSERT_FALSE(animator.start(move, live, start));
        for (int k = 1; k <= 10; ++k) {
            const bool running = animator.running();
            animator.advance(live, start + k * 100ms);
            if (running)
                history.frame(start + k * 100ms);
        }
        EXPECT_FALSE(animator.running());
        EXPECT_DOUBLE_EQ(vertexZeroX(live), 1.0);
        endHash = live.hash();
        history.closeStep(start + 3s);  // the user stepped on later: no part of the play
        ASSERT_EQ(history.lastPosition(), 2u);
    }

    World live;
    History history{live};
    Animator animator;
    const Clock::time_point t0 = Clock::now();
    std::uint64_t endHash = 0;
};

TEST_F(HistoryPlaybackTest, SteppingForwardPlaysTheStepsAnimationAtItsTimes) {
    // Ten frames 100 ms apart: the play lasts from the first to the last.
    EXPECT_EQ(history.stepDuration(2), 900ms);
    EXPECT_EQ(history.stepDuration(1), 0us);  // came at once

    ASSERT_TRUE(history.show(1));
    EXPECT_DOUBLE_EQ(vertexZeroX(history.shownWorld()), 0.0);
    ASSERT_TRUE(history.showPlaying(2, 0us));
    EXPECT_EQ(history.shownPosition(), std::optional<std::size_t>(2));
    EXPECT_NEAR(vertexZeroX(history.shownWorld()), 0.1, 1e-9);  // the first frame
    ASSERT_TRUE(history.showPlaying(2, 450ms));
    const double middle = vertexZeroX(history.shownWorld());
    EXPECT_NEAR(middle, 0.5, 1e-9);  // the frame at 0.5 s, seen 400 ms after the first
    ASSERT_TRUE(history.showPlaying(2, 890ms));
    EXPECT_GT(vertexZeroX(history.shownWorld()), middle);
    EXPECT_LT(vertexZeroX(history.shownWorld()), 1.0);
    ASSERT_TRUE(history.showPlaying(2, 900ms));  // the end: the step itself
    EXPECT_DOUBLE_EQ(vertexZeroX(history.shownWorld()), 1.0);
    EXPECT_EQ(history.shownWorld().hash(), endHash);
}

TEST_F(HistoryPlaybackTest, SteppingBackJumpsToTheStepsStartAndPlaysAgain) {
    ASSERT_TRUE(history.show(1));
    ASSERT_TRUE(history.showPlaying(2, 450ms));
    // Back: the step's start at once, whatever was played of it.
    ASSERT_TRUE(history.show(1));
    EXPECT_DOUBLE_EQ(vertexZeroX(history.shownWorld()), 0.0);
    // A time before the one shown rebuilds the step's start, then plays up to it.
    ASSERT_TRUE(history.showPlaying(2, 650ms));
    ASSERT_TRUE(history.showPlaying(2, 250ms));
    EXPECT_NEAR(vertexZeroX(history.shownWorld()), 0.3, 1e-9);
    // A jump past the step goes on from the frames played.
    ASSERT_TRUE(history.show(2));
    EXPECT_EQ(history.shownWorld().hash(), endHash);
    history.showLive();
    EXPECT_EQ(&history.shownWorld(), &live);
}

}  // namespace
}  // namespace nb::viewer
