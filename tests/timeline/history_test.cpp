// The history (viewer/core/history.h): every step of a live world can be shown again,
// exactly. A world driven directly (commands, moves, removals, a memory cap), and the
// real delaunay3_demo stepped by a real viewer core: the world hash at every checkpoint,
// shown again backwards and forwards, equals the live one at that checkpoint.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "child_process.h"
#include "viewer/core/history.h"
#include "viewer/core/recording_player.h"
#include "viewer/core/viewer_core.h"

namespace nb::viewer {
namespace {

using namespace std::chrono_literals;
using nb::testsupport::ChildProcess;
using nb::testsupport::requiredEnv;
using nb::testsupport::TempDir;

constexpr ClientInstance kClient{0x5151};
const MeshKey kMesh{kClient, 1};

// A fan of `n` triangles around vertex 0 (vertices 0..n+1, faces 0..n-1).
void addFan(World& world, MeshKey mesh, std::uint32_t n) {
    std::vector<double> xyz{0, 0, 0};
    std::vector<std::uint32_t> cycles;
    for (std::uint32_t i = 0; i <= n; ++i) {
        xyz.insert(xyz.end(), {std::cos(i * 0.01), std::sin(i * 0.01), 0.0});
        if (i < n)
            cycles.insert(cycles.end(), {0, i + 1, i + 2});
    }
    GraphDiffView diff;
    diff.addedVertices.positions = xyz;
    diff.addedFaces.uniformSize = 3;
    diff.addedFaces.vertexIds = cycles;
    diff.addedFaces.firstImplicitEdgeId = 100000;
    ASSERT_FALSE(world.applyGraphDiff(mesh, diff));
}

void move(World& world, std::uint32_t vertex, double x) {
    const double to[] = {x, x * 0.5, 1.0};
    ASSERT_FALSE(world.moveVertices(kMesh, std::span(&vertex, 1), to));
}

StepCheckpointInfo checkpoint(std::uint32_t id, std::string phase = "move") {
    StepCheckpointInfo c;
    c.session = SessionId{1};
    c.checkpoint = id;
    c.phase = std::move(phase);
    c.description = "step " + std::to_string(id);
    c.stepIndex = id;
    return c;
}

TEST(HistoryTest, EveryStepShowsTheWorldItHadAndTheLiveWorldGoesOn) {
    World world;
    History history(world);
    std::map<std::size_t, std::uint64_t> hashes{{0, world.hash()}};
    world.clientConnected(kClient, "mover");
    ASSERT_FALSE(world.createMesh(kMesh, {}));
    addFan(world, kMesh, 50);
    history.checkpoint(checkpoint(1, "build"), "mover");
    hashes[1] = world.hash();
    for (std::uint32_t s = 2; s <= 40; ++s) {
        move(world, s % 50, s * 0.1);
        if (s % 10 == 0) {
            MeshPropertiesUpdate props;
            props.name = "fan " + std::to_string(s);
            ASSERT_FALSE(world.setMeshProperties(kMesh, props));
        }
        history.checkpoint(checkpoint(s), "mover");
        hashes[s] = world.hash();
    }
    ASSERT_EQ(history.lastPosition(), 40u);
    EXPECT_EQ(history.step(1).phase, "build");
    EXPECT_EQ(history.step(7).description, "step 7");

    // Backwards one step at a time, then jumps, then forwards.
    for (std::size_t p = 40; p-- > 0;) {
        ASSERT_TRUE(history.show(p));
        ASSERT_EQ(history.shownWorld().hash(), hashes[p]) << "position " << p;
    }
    for (std::size_t p : {33u, 2u, 40u, 0u, 17u, 18u, 39u}) {
        ASSERT_TRUE(history.show(p));
        ASSERT_EQ(history.shownWorld().hash(), hashes[p]) << "position " << p;
    }
    ASSERT_EQ(history.shownPosition(), std::optional<std::size_t>(39));
    EXPECT_GT(history.stats().stepsUndone, 30u);  // stepping back used the steps' inverses
    EXPECT_NE(&history.shownWorld(), &world);

    // The clients go on while the past is shown; their changes are appended.
    move(world, 3, 9.0);
    EXPECT_TRUE(history.hasOpenChanges());
    history.checkpoint(checkpoint(41), "mover");
    hashes[41] = world.hash();
    EXPECT_EQ(history.shownWorld().hash(), hashes[39]);
    ASSERT_TRUE(history.show(41));
    EXPECT_EQ(history.shownWorld().hash(), hashes[41]);
    history.showLive();
    EXPECT_EQ(&history.shownWorld(), &world);
    EXPECT_FALSE(history.shownPosition());
}

TEST(HistoryTest, RemovalsAndANewClientRunAreUndoneExactly) {
    World world;
    History history(world);
    world.clientConnected(kClient, "c");
    ASSERT_FALSE(world.createMesh(kMesh, {}));
    addFan(world, kMesh, 20);
    history.checkpoint(checkpoint(1), "c");
    const std::uint64_t full = world.hash();
    const std::uint32_t faces[] = {3, 4, 5};
    GraphDiffView removal;
    removal.removedFaces = faces;
    ASSERT_FALSE(world.applyGraphDiff(kMesh, removal));
    history.checkpoint(checkpoint(2), "c");
    const std::uint64_t removed = world.hash();
    world.removeClientEntities(kClient);
    history.checkpoint(checkpoint(3), "c");
    EXPECT_EQ(world.entityCount(), 0u);

    ASSERT_TRUE(history.show(1));
    EXPECT_EQ(history.shownWorld().hash(), full);
    ASSERT_TRUE(history.show(2));
    EXPECT_EQ(history.shownWorld().hash(), removed);
    ASSERT_TRUE(history.show(3));
    EXPECT_EQ(history.shownWorld().entityCount(), 0u);
    ASSERT_TRUE(history.show(1));
    EXPECT_EQ(history.shownWorld().mesh(kMesh)->graph().faceCount(), 20u);
}

TEST(HistoryTest, ClientsThatDoNotStepGetAStepPerTimeStep) {
    World world;
    History history(world);
    history.setTimeStep(100ms);
    const auto t0 = std::chrono::steady_clock::now();
    world.clientConnected(kClient, "streamer");
    ASSERT_FALSE(world.createMesh(kMesh, {}));
    history.tick(t0);  // changes younger than a time step stay open
    EXPECT_EQ(history.lastPosition(), 0u);
    EXPECT_TRUE(history.hasOpenChanges());
    history.tick(t0 + 150ms);
    ASSERT_EQ(history.lastPosition(), 1u);
    EXPECT_EQ(history.step(1).kind, HistoryStep::Kind::Time);
    history.tick(t0 + 400ms);  // nothing changed since
    EXPECT_EQ(history.lastPosition(), 1u);

    // A stepping client's steps are its checkpoints, however long they take.
    history.checkpoint(checkpoint(1), "streamer");
    addFan(world, kMesh, 4);
    history.tick(std::chrono::steady_clock::now() + 10s);
    EXPECT_EQ(history.lastPosition(), 2u);
    history.checkpoint(checkpoint(2), "streamer");
    EXPECT_EQ(history.lastPosition(), 3u);
    EXPECT_EQ(history.step(3).kind, HistoryStep::Kind::Checkpoint);
    history.sessionEnded(SessionId{1});
    move(world, 1, 2.0);
    history.tick(std::chrono::steady_clock::now() + 1s);
    EXPECT_EQ(history.lastPosition(), 4u);
}

TEST(HistoryTest, TheMemoryCapDropsTheOldestStepsAndSaysSo) {
    World world;
    History history(world);
    std::vector<std::string> log;
    history.setLog([&](const std::string& line) { log.push_back(line); });
    history.setMemoryCap(2u << 20);
    world.clientConnected(kClient, "big");
    ASSERT_FALSE(world.createMesh(kMesh, {}));
    addFan(world, kMesh, 2000);
    history.checkpoint(checkpoint(1), "big");
    std::map<std::size_t, std::uint64_t> hashes;
    for (std::uint32_t s = 2; s <= 400; ++s) {
        // Every vertex moves: about 48 KiB of changes per step.
        std::vector<std::uint32_t> ids(2002);
        std::vector<double> xyz;
        for (std::uint32_t v = 0; v < ids.size(); ++v) {
            ids[v] = v;
            xyz.insert(xyz.end(), {double(v), double(s), 0.0});
        }
        ASSERT_FALSE(world.moveVertices(kMesh, ids, xyz));
        history.checkpoint(checkpoint(s), "big");
        hashes[s] = world.hash();
        ASSERT_LE(history.stats().memoryBytes(), history.memoryCap() + (256u << 10));
    }
    EXPECT_GT(history.firstPosition(), 1u);
    EXPECT_EQ(history.lastPosition(), 400u);
    EXPECT_GT(history.stats().droppedSteps, 0u);
    ASSERT_FALSE(log.empty());
    EXPECT_NE(log.front().find("dropped the oldest steps 1 to"), std::string::npos) << log.front();
    EXPECT_NE(log.front().find("h_memory_mib"), std::string::npos);
    // What is kept still shows exactly; what was dropped is clamped to the oldest kept.
    for (std::size_t p : {history.firstPosition() + 1, std::size_t(400), std::size_t(399)}) {
        ASSERT_TRUE(history.show(p));
        EXPECT_EQ(history.shownWorld().hash(), hashes[p]) << p;
    }
    ASSERT_TRUE(history.show(0));
    EXPECT_EQ(history.shownPosition(), std::optional(history.firstPosition()));
    EXPECT_LE(history.stats().memoryBytes(), 2 * history.stats().receivedBytes);
}

// Steps back through the history one at a time from the newest, checking each hash.
void expectStepsBack(History& history, const std::map<std::size_t, std::uint64_t>& hashes) {
    ASSERT_TRUE(history.show(history.lastPosition()));
    for (std::size_t p = history.lastPosition(); p-- > history.firstPosition();) {
        ASSERT_TRUE(history.show(p));
        ASSERT_EQ(history.shownWorld().hash(), hashes.at(p)) << "position " << p;
    }
}

TEST(HistoryTest, StepsBackThroughTheInversesOfEveryKindOfGraphChange) {
    World world;
    History history(world);
    std::map<std::size_t, std::uint64_t> hashes{{0, world.hash()}};
    auto step = [&](std::uint32_t id) {
        history.checkpoint(checkpoint(id), "c");
        hashes[history.lastPosition()] = world.hash();
    };
    world.clientConnected(kClient, "c");
    ASSERT_FALSE(world.createMesh(kMesh, {}));
    // A square of two triangles (vertices 0-3 with exact text, faces 0-1), a dangling
    // edge 50 to vertex 4 (without exact text), own colours and sizes, a label.
    {
        const double xyz[] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
        const std::vector<std::string_view> exact = {"0", "0", "0", "1", "0", "0",
                                                     "1", "1", "0", "0", "1", "0"};
        const std::uint32_t cycles[] = {0, 1, 2, 0, 2, 3};
        GraphDiffView d;
        d.addedVertices.positions = xyz;
        d.addedVertices.exact = exact;
        d.addedFaces.uniformSize = 3;
        d.addedFaces.vertexIds = cycles;
        d.addedFaces.firstImplicitEdgeId = 10;
        const std::uint32_t faces[] = {0, 1};
        const std::uint32_t rgba[] = {0xff0000ffu, 0x00ff00ffu};
        d.colors.push_back({ElementKind::Face, faces, rgba});
        const std::uint32_t vertices[] = {0, 1};
        const float sizes[] = {3.0f, 4.0f};
        d.sizes.push_back({ElementKind::Vertex, vertices, sizes});
        ASSERT_FALSE(world.applyGraphDiff(kMesh, d));
        GraphDiffView e;
        const double far[] = {5, 5, 5};
        e.addedVertices.firstId = 4;
        e.addedVertices.positions = far;
        const std::uint32_t ends[] = {0, 4};
        e.addedEdges.firstId = 50;
        e.addedEdges.endpoints = ends;
        const std::uint32_t labelled[] = {4};
        e.labels.push_back({ElementKind::Vertex, labelled, {"far"}});
        ASSERT_FALSE(world.applyGraphDiff(kMesh, e));
    }
    step(1);
    const std::size_t built = history.stats().stepsUndone;
    {  // colours, sizes, flags and labels of existing elements change
        GraphDiffView d;
        const std::uint32_t faces[] = {0, 1};
        const std::uint32_t rgba[] = {0x0000ffffu, 0xffff00ffu};
        d.colors.push_back({ElementKind::Face, faces, rgba});
        const std::uint32_t vertices[] = {1};
        const float sizes[] = {9.0f};
        d.sizes.push_back({ElementKind::Vertex, vertices, sizes});
        const std::uint32_t hidden[] = {1};
        d.flags.push_back({ElementKind::Face, ElementFlag::Visible, {}, hidden});
        d.flags.push_back({ElementKind::Face, ElementFlag::Masked, hidden, {}});
        const std::uint32_t labelled[] = {4, 2};
        d.labels.push_back({ElementKind::Vertex, labelled, {"", "two"}});
        ASSERT_FALSE(world.applyGraphDiff(kMesh, d));
    }
    step(2);
    {  // moves: with exact text, and of a vertex without it
        GraphDiffView d;
        const std::uint32_t ids[] = {2, 3};
        const double to[] = {2, 2, 0, -1, 1, 0};
        const std::vector<std::string_view> exact = {"2", "2", "0", "-1", "1", "0"};
        d.movedVertices.ids = ids;
        d.movedVertices.positions = to;
        d.movedVertices.exact = exact;
        ASSERT_FALSE(world.applyGraphDiff(kMesh, d));
        move(world, 4, 7.0);
    }
    step(3);
    {  // removals that name everything they take: a face, then a vertex with its edges
        GraphDiffView d;
        const std::uint32_t faces[] = {1};
        d.removedFaces = faces;
        ASSERT_FALSE(world.applyGraphDiff(kMesh, d));
        GraphDiffView e;
        const std::uint32_t edges[] = {50};
        const std::uint32_t vertices[] = {4};
        e.removedEdges = edges;
        e.removedVertices = vertices;
        ASSERT_FALSE(world.applyGraphDiff(kMesh, e));
    }
    step(4);
    {  // additions: a vertex and a face with new implicit edges
        GraphDiffView d;
        const double xyz[] = {2, 0, 0};
        d.addedVertices.firstId = 9;
        d.addedVertices.positions = xyz;
        const std::uint32_t cycle[] = {1, 9, 2};
        d.addedFaces.firstId = 7;
        d.addedFaces.uniformSize = 3;
        d.addedFaces.vertexIds = cycle;
        d.addedFaces.firstImplicitEdgeId = 70;
        ASSERT_FALSE(world.applyGraphDiff(kMesh, d));
        ASSERT_FALSE(world.createMesh(MeshKey{kClient, 2}, {}));
    }
    step(5);
    const std::size_t invertible = 4;  // steps 2 to 5
    {  // a removal that takes more than it names: vertex 9 goes with its face and edges
        GraphDiffView d;
        const std::uint32_t vertices[] = {9};
        d.removedVertices = vertices;
        ASSERT_FALSE(world.applyGraphDiff(kMesh, d));
    }
    step(6);
    expectStepsBack(history, hashes);
    EXPECT_EQ(history.stats().stepsUndone - built, invertible);
    // And forwards again, then back once more (the inverses are reusable).
    for (std::size_t p = 0; p <= history.lastPosition(); ++p) {
        ASSERT_TRUE(history.show(p));
        ASSERT_EQ(history.shownWorld().hash(), hashes.at(p)) << "position " << p;
    }
    expectStepsBack(history, hashes);
    EXPECT_EQ(history.stats().stepsUndone - built, 2 * invertible);

    // What each step did, and each element's history.
    const auto five = history.changesOf(5);
    ASSERT_EQ(five.size(), 2u);
    EXPECT_TRUE(five.at(MeshKey{kClient, 2}).created);
    EXPECT_EQ(five.at(kMesh).addedVertices, std::vector<std::uint32_t>{9});
    EXPECT_EQ(five.at(kMesh).addedFaces, std::vector<std::uint32_t>{7});
    using What = ElementEvent::What;
    auto events = [&](std::uint32_t vertex) {
        std::vector<std::pair<std::size_t, What>> out;
        for (const ElementEvent& e : history.elementHistory(kMesh, ElementKind::Vertex, vertex))
            out.emplace_back(e.position, e.what);
        return out;
    };
    using Events = std::vector<std::pair<std::size_t, What>>;
    EXPECT_EQ(
        events(4),
        (Events{{1, What::Created}, {2, What::Changed}, {3, What::Moved}, {4, What::Removed}}));
    EXPECT_EQ(events(2), (Events{{1, What::Created}, {2, What::Changed}, {3, What::Moved}}));
    EXPECT_EQ(events(9), (Events{{5, What::Created}, {6, What::Removed}}));
    EXPECT_TRUE(events(77).empty());
    const auto faceOne = history.elementHistory(kMesh, ElementKind::Face, 1);
    ASSERT_EQ(faceOne.size(), 3u);
    EXPECT_EQ(faceOne[2].what, What::Removed);
    EXPECT_EQ(faceOne[2].position, 4u);
}

// The user of a viewer window: answers each checkpoint with Step and notes the live world
// hash at it.
class SteppingHost : public ViewerHost {
public:
    bool stepCheckpointReached(const StepCheckpointInfo&) override { return true; }
};

TEST(HistoryTest, Delaunay3DemoSteppedBackAndForthAndItsRecordingGiveTheLiveHashAtEveryCheckpoint) {
    TempDir dir;
    ViewerCoreOptions options;
    options.endpoint = dir.endpoint();
    ViewerCore core(options);
    SteppingHost host;
    core.setHost(&host);
    std::string error;
    ASSERT_TRUE(core.start(&error)) << error;
    const std::string recording = dir.path() + "/run.nbrec";
    ChildProcess demo(requiredEnv("NUBUCK_BIN_DIR") + "/delaunay3_demo",
                      {"--points", "14", "--no-wait"}, dir.path() + "/demo.log",
                      {"NUBUCK_VIEWER=" + core.endpoint(), "NUBUCK_RECORD=" + recording});

    std::map<std::size_t, std::uint64_t> live;  // position -> world hash at the checkpoint
    std::map<std::uint32_t, std::uint64_t> byCheckpoint;  // checkpoint id -> the same
    const auto deadline = std::chrono::steady_clock::now() + 90s;
    while (demo.running() && std::chrono::steady_clock::now() < deadline) {
        core.processIncoming();
        core.tick(std::chrono::steady_clock::now());
        if (!core.pendingCheckpoints().empty()) {
            const StepCheckpointInfo waiting = core.pendingCheckpoints().front();
            live[core.history().lastPosition()] = core.world().hash();
            byCheckpoint[waiting.checkpoint] = core.world().hash();
            ASSERT_EQ(core.history().step(core.history().lastPosition()).phase, "insert");
            // While the past is shown, the client's own events are refused.
            if (live.size() == 3) {
                ASSERT_TRUE(core.history().show(1));
                std::string why;
                EXPECT_FALSE(
                    core.sendEvent(VertexEditedEvent{kMesh, EditReason::Drag, {}, {}}, &why));
                EXPECT_NE(why.find("read-only"), std::string::npos) << why;
                core.history().showLive();
            }
            ASSERT_TRUE(core.sendEvent(
                StepPermissionEvent{waiting.session, waiting.checkpoint, StepMode::Step}, &error))
                << error;
        }
        std::this_thread::sleep_for(2ms);
    }
    ASSERT_EQ(demo.wait(10s), std::optional(0)) << demo.output();
    ASSERT_GE(live.size(), 11u);  // 14 points: the first 4 make one tetrahedron

    std::vector<std::size_t> positions;
    for (const auto& [position, hash] : live)
        positions.push_back(position);
    auto check = [&](std::size_t position) {
        ASSERT_TRUE(core.history().show(position, &error)) << error;
        ASSERT_EQ(core.shownWorld().hash(), live[position]) << "step " << position;
    };
    for (std::size_t p : positions)
        check(p);
    for (auto it = positions.rbegin(); it != positions.rend(); ++it)
        check(*it);
    for (std::size_t p : positions)
        check(p);
    core.history().showLive();
    EXPECT_EQ(&core.shownWorld(), &core.world());
    core.setHost(nullptr);

    // The run's recording, opened in another viewer's timeline at once: a step per
    // checkpoint, each with the live run's world hash at that checkpoint.
    ViewerCoreOptions otherOptions;
    otherOptions.endpoint = dir.endpoint("other");
    ViewerCore other(otherOptions);
    ASSERT_TRUE(other.start(&error)) << error;
    const std::optional<std::size_t> steps = playRecordingIntoHistory(recording, other, error);
    ASSERT_TRUE(steps.has_value()) << error;
    std::size_t matched = 0;
    for (std::size_t p = 1; p <= other.history().lastPosition(); ++p) {
        const HistoryStep& step = other.history().step(p);
        if (step.kind != HistoryStep::Kind::Checkpoint)
            continue;
        ASSERT_EQ(step.client, "delaunay3_demo");
        ASSERT_TRUE(other.history().show(p, &error)) << error;
        ASSERT_EQ(other.shownWorld().hash(), byCheckpoint.at(step.checkpoint))
            << "checkpoint " << step.checkpoint;
        ++matched;
    }
    EXPECT_EQ(matched, byCheckpoint.size());
    EXPECT_GE(*steps, matched);
    EXPECT_TRUE(other.pendingCheckpoints().empty());  // nothing of a recording waits

    // A cut recording is refused whole and changes nothing.
    const std::string cut = dir.path() + "/cut.nbrec";
    {
        std::ifstream in(recording, std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(in)), {});
        std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() - 7);
    }
    const std::size_t before = other.history().lastPosition();
    const std::uint64_t hash = other.world().hash();
    EXPECT_FALSE(playRecordingIntoHistory(cut, other, error).has_value());
    EXPECT_NE(error.find("cut.nbrec"), std::string::npos) << error;
    EXPECT_EQ(other.history().lastPosition(), before);
    EXPECT_EQ(other.world().hash(), hash);
}

}  // namespace
}  // namespace nb::viewer
