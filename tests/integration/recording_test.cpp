// Recordings end to end: a client records what it sends to a real viewer; replaying the
// file into another real viewer (through Session::tryReplay and the nubuck-replay
// program) builds the same world, hash for hash; bad files are refused by name.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <tuple>

#include "child_process.h"
#include "client_session.h"
#include "nb/nb.h"

namespace nb {
namespace {

using testsupport::ChildProcess;
using testsupport::connectTo;
using testsupport::requiredEnv;
using testsupport::TempDir;
using namespace std::chrono_literals;

// A small algorithm's run: a mesh built and changed in steps, a label, a checkpoint.
WorldHash recordRun(const std::string& endpoint, const std::string& file) {
    Session session = connectTo(endpoint, "recorded-algorithm", file);
    Graph graph;
    const VertexId a = graph.addVertex(Vec3{0, 0, 0});
    const VertexId b = graph.addVertex(Vec3{1, 0, 0});
    const VertexId c = graph.addVertex(Vec3{0, 1, 0});
    const VertexId d = graph.addVertex(Vec3{0, 0, 1});
    graph.addFace({a, c, b});
    MeshProperties properties;
    properties.name = "growing";
    const MeshId mesh = session.createMesh(graph, properties);
    EXPECT_TRUE(session.tryStep({"build", "one triangle", 1}));
    graph.addFace({a, b, d});
    graph.addFace({a, d, c});
    graph.addFace({b, c, d});
    graph.setColor(graph.faces().front(), Color{1, 0, 0, 1});
    session.updateMesh(mesh, graph);
    // An early sync, then many small updates: a replay must not take the recorded sync's
    // answer for its own and stop before the rest is in.
    EXPECT_TRUE(session.trySync());
    for (int k = 1; k <= 40; ++k) {
        graph.setPosition(d, Vec3{0.2, 0.2, 1.0 + 0.0125 * k});
        session.updateMesh(mesh, graph);
    }
    TextProperties label;
    label.text = "a tetrahedron";
    label.worldPosition = Vec3{0, 0, 2};
    session.createText(label);
    session.log("recorded run done");
    EXPECT_TRUE(session.trySync());
    Result<WorldHash> hash = session.tryWorldHash();
    EXPECT_TRUE(hash) << hash.error().message;
    return hash ? hash.value() : WorldHash{};
}

// The plain calls against the real viewer, with nb::throwError as the handler so any
// failure fails the test: sync waits, step is answered (a headless viewer answers Run),
// the queries return the world; a plain call the viewer rejects throws.
TEST(PlainCallsTest, SyncStepAndQueriesWorkAgainstTheRealViewer) {
    TempDir dir;
    ChildProcess viewer = testsupport::startViewer(dir, dir.endpoint());
    Session session = connectTo(dir.endpoint(), "plain-calls");
    session.setErrorHandler(throwError);
    Graph graph;
    const VertexId a = graph.addVertex(Vec3{0, 0, 0});
    const VertexId b = graph.addVertex(Vec3{1, 0, 0});
    const VertexId c = graph.addVertex(Vec3{0, 1, 0});
    graph.addFace({a, b, c});
    const MeshId mesh = session.createMesh(graph, {.name = "plain"});
    EXPECT_NO_THROW(session.sync());
    const StepMode mode = session.step({"build", "one triangle", 1}, 20s);
    EXPECT_TRUE(mode == StepMode::Run || mode == StepMode::Step);
    graph.setPosition(c, Vec3{0, 2, 0});
    session.updateMesh(mesh, graph);
    session.setName(mesh, "renamed");
    EXPECT_NO_THROW(session.sync());
    EXPECT_EQ(session.worldHash().entityCount, 1u);
    const Snapshot snapshot = session.snapshot();
    ASSERT_EQ(snapshot.meshes.size(), 1u);
    EXPECT_EQ(snapshot.meshes[0].properties.name.value_or(""), "renamed");
    EXPECT_EQ(snapshot.meshes[0].graph.position(c).y, 2.0);
    EXPECT_THROW(session.setName(MeshId{99}, "missing"), Exception);
    EXPECT_THROW(session.saveVideo({}), Exception);
}

TEST(RecordingTest, AReplayedRecordingBuildsTheSameWorld) {
    TempDir dir;
    const std::string file = dir.path() + "/run.nbrec";
    WorldHash original;
    {
        ChildProcess viewer = testsupport::startViewer(dir, dir.endpoint("first"));
        original = recordRun(dir.endpoint("first"), file);
    }
    ASSERT_GE(original.entityCount, 2u);
    ASSERT_EQ(recordingClientName(file), "recorded-algorithm");

    ChildProcess viewer = testsupport::startViewer(dir, dir.endpoint("second"));
    Session replayer = connectTo(dir.endpoint("second"), recordingClientName(file));
    // A viewer without step buttons answers the checkpoint at once.
    ReplayOptions instant;
    instant.speed = 0.0;
    Result<ReplayStats> stats = replayer.tryReplay(file, instant);
    ASSERT_TRUE(stats) << stats.error().message;
    EXPECT_GE(stats->messages, 6u);
    EXPECT_EQ(stats->checkpoints, 1u);
    EXPECT_FALSE(stats->aborted);
    Result<WorldHash> replayed = replayer.tryWorldHash();
    ASSERT_TRUE(replayed);
    EXPECT_EQ(replayed->hash, original.hash);
    EXPECT_EQ(replayed->entityCount, original.entityCount);
}

TEST(RecordingTest, TheReplayProgramPlaysAtPaceAndRefusesBadFiles) {
    TempDir dir;
    const std::string file = dir.path() + "/run.nbrec";
    ChildProcess viewer = testsupport::startViewer(dir, dir.endpoint());
    {
        // Recorded through the environment, as any client can be.
        ::setenv("NUBUCK_RECORD", file.c_str(), 1);
        Session session = connectTo(dir.endpoint(), "paced");
        // The session took the file without changing the environment; a second session
        // of the process does not record (it would write over the first one's file).
        EXPECT_STREQ(std::getenv("NUBUCK_RECORD"), file.c_str());
        {
            Session second = connectTo(dir.endpoint(), "second");
            ASSERT_TRUE(second.trySync());
        }
        ::unsetenv("NUBUCK_RECORD");
        Graph graph;
        graph.addVertex(Vec3{0, 0, 0});
        MeshProperties properties;
        properties.name = "paced";
        const MeshId mesh = session.createMesh(graph, properties);
        std::this_thread::sleep_for(400ms);
        graph.addVertex(Vec3{1, 0, 0});
        session.updateMesh(mesh, graph);
        ASSERT_TRUE(session.trySync());
    }
    const std::string replay = requiredEnv("NUBUCK_BIN_DIR") + "/nubuck-replay";
    auto run = [&](const std::vector<std::string>& args, const std::string& log) {
        ChildProcess p(replay, args, dir.path() + "/" + log);
        const std::optional<int> code = p.wait(60s);
        EXPECT_TRUE(code.has_value()) << p.output();
        return std::make_pair(code.value_or(-1), p.output());
    };
    const auto start = std::chrono::steady_clock::now();
    auto [code, output] = run({file, "--viewer", dir.endpoint()}, "paced.log");
    EXPECT_EQ(code, 0) << output;
    // The second message came ~0.4 s after the first, and so it goes again.
    EXPECT_GE(std::chrono::steady_clock::now() - start, 350ms);
    EXPECT_NE(output.find("messages of 0.4 s"), std::string::npos) << output;

    const std::string garbage = dir.path() + "/garbage.nbrec";
    std::ofstream(garbage) << "hello\n";
    std::tie(code, output) = run({garbage, "--viewer", dir.endpoint()}, "garbage.log");
    EXPECT_EQ(code, 1);
    EXPECT_NE(output.find("not a Nubuck recording"), std::string::npos) << output;

    // A recording cut off in its last message: the rest is sent, the break is named.
    const std::string cut = dir.path() + "/cut.nbrec";
    std::filesystem::copy_file(file, cut);
    std::filesystem::resize_file(cut, std::filesystem::file_size(cut) - 3);
    std::tie(code, output) = run({cut, "--instant", "--viewer", dir.endpoint()}, "cut.log");
    EXPECT_EQ(code, 1);
    EXPECT_NE(output.find("is cut off"), std::string::npos) << output;
    std::tie(code, output) = run({"--speed", "0", file}, "speed.log");
    EXPECT_EQ(code, 2) << output;
}

}  // namespace
}  // namespace nb
