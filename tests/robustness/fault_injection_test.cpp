// Fault injection with real processes: kill -9 of a client in the middle of its stream,
// kill -9 of the viewer and a restart at the same endpoint, and the exit of a client whose
// viewer is dead.

#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "viewer_fixture.h"

namespace nb::harness {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

std::string robustnessClient() {
    return binDir() + "/nubuck-robustness-client";
}

// The meshes of a snapshot that `owner` does not own.
std::vector<nb::MeshSnapshot> othersMeshes(const nb::Snapshot& s, nb::ClientInstance owner) {
    std::vector<nb::MeshSnapshot> out;
    for (const nb::MeshSnapshot& m : s.meshes) {
        if (m.owner != owner)
            out.push_back(m);
    }
    return out;
}

TEST(FaultInjectionTest, KilledClientLeavesItsWorldAndOthersCanConnect) {
    TempDir dir;
    ViewerProcess viewer(dir.endpoint("v"));
    ASSERT_TRUE(viewer.start());
    nb::Result<nb::Session> observer = connectClient(viewer.endpoint(), "observer");
    ASSERT_TRUE(observer.ok()) << observer.error().describe();
    nb::Session& watch = observer.value();

    std::optional<ChildProcess> client = ChildProcess::spawn(
        {robustnessClient(), "--endpoint", viewer.endpoint(), "--name", "victim", "--side", "30"});
    ASSERT_TRUE(client.has_value());
    // Wait until the victim's mesh is complete and it is streaming moves.
    nb::Snapshot seen;
    ASSERT_TRUE(waitUntil(
        watch,
        [&] {
            nb::Result<nb::Snapshot> s = watch.trySnapshot();
            if (!s)
                return false;
            const auto others = othersMeshes(s.value(), watch.clientInstance());
            if (others.size() != 1 || others[0].graph.vertexCount() != 900)
                return false;
            seen = s.value();
            return true;
        },
        30s));
    std::this_thread::sleep_for(200ms);  // let it stream: the kill lands mid-stream
    client->kill9();

    // The viewer notices (socket disconnect or heartbeat timeout) and keeps the mesh.
    nb::MeshSnapshot after;
    ASSERT_TRUE(waitUntil(
        watch,
        [&] {
            nb::Result<nb::Snapshot> s = watch.trySnapshot();
            if (!s)
                return false;
            const auto others = othersMeshes(s.value(), watch.clientInstance());
            if (others.size() != 1 || others[0].ownerConnected)
                return false;
            after = others[0];
            return true;
        },
        20s))
        << "the killed client is still shown as connected";
    EXPECT_EQ(after.graph.vertexCount(), 900u);
    EXPECT_EQ(after.graph.faceCount(), 29u * 29u);
    EXPECT_EQ(after.properties.name.value_or(""), "victim");
    ASSERT_TRUE(viewer.running());

    // A new client connects and works.
    nb::Result<nb::Session> newcomer = connectClient(viewer.endpoint(), "newcomer");
    ASSERT_TRUE(newcomer.ok()) << newcomer.error().describe();
    newcomer.value().createMesh(octahedron());
    ASSERT_TRUE(newcomer.value().trySync().ok());
    nb::Result<nb::Snapshot> s = watch.trySnapshot();
    ASSERT_TRUE(s.ok());
    EXPECT_EQ(s.value().meshes.size(), 2u);
    EXPECT_TRUE(viewer.stop()) << "the viewer " << viewer.ended();
}

// The client's whole run, in steps; the same steps give the same world.
void runStep(nb::Session& session, nb::Graph& graph, nb::MeshId& mesh, int step) {
    if (step == 0) {
        nb::MeshProperties p;
        p.name = "restartable";
        mesh = session.createMesh(graph, p);
        return;
    }
    const nb::VertexId v{std::uint32_t(step % 6)};
    const nb::Vec3 q = graph.position(v);
    graph.setPosition(v, nb::Vec3{q.x * 1.01, q.y + 0.001 * step, q.z});
    if (step % 10 == 0)
        graph.setColor(v, nb::Color{0.1f * float(step % 7), 0.5f, 0.5f, 1.0f});
    session.updateMesh(mesh, graph);
}

constexpr int kSteps = 60;

std::uint64_t referenceHash(const std::string& endpoint) {
    ViewerProcess viewer(endpoint);
    EXPECT_TRUE(viewer.start());
    nb::Result<nb::Session> c = connectClient(endpoint, "restart-client");
    EXPECT_TRUE(c.ok());
    if (!c)
        return 0;
    nb::Graph graph = octahedron(2.0);
    nb::MeshId mesh;
    for (int step = 0; step < kSteps; ++step)
        runStep(c.value(), graph, mesh, step);
    EXPECT_TRUE(c.value().trySync().ok());
    const nb::Result<nb::WorldHash> h = c.value().tryWorldHash();
    EXPECT_TRUE(h.ok());
    c.value().close();
    EXPECT_TRUE(viewer.stop()) << "the reference viewer " << viewer.ended();
    return h.ok() ? h.value().hash : 0;
}

TEST(FaultInjectionTest, KilledViewerRestartedAtTheSameEndpointGetsTheSameWorld) {
    TempDir dir;
    const std::uint64_t expected = referenceHash(dir.endpoint("reference"));
    ASSERT_NE(expected, 0u);

    const std::string endpoint = dir.endpoint("v");
    ViewerProcess first(endpoint);
    ASSERT_TRUE(first.start());
    nb::Result<nb::Session> c = connectClient(endpoint, "restart-client");
    ASSERT_TRUE(c.ok()) << c.error().describe();
    nb::Session& session = c.value();
    nb::Graph graph = octahedron(2.0);
    nb::MeshId mesh;
    for (int step = 0; step < kSteps / 2; ++step)
        runStep(session, graph, mesh, step);
    // Mid-stream: some of these may not have reached the viewer yet.
    first.kill9();
    // The client keeps working while the viewer is away; its state is kept and re-sent.
    for (int step = kSteps / 2; step < kSteps; ++step)
        runStep(session, graph, mesh, step);
    ViewerProcess second(endpoint);
    ASSERT_TRUE(second.start());
    const std::uint64_t connectsBefore = 1;
    ASSERT_TRUE(waitUntil(
        session, [&] { return session.isConnected() && session.stats().connects > connectsBefore; },
        30s))
        << "the client did not reconnect by itself";
    ASSERT_TRUE(session.trySync().ok());
    const nb::Result<nb::WorldHash> h = session.tryWorldHash();
    ASSERT_TRUE(h.ok()) << h.error().describe();
    EXPECT_EQ(h.value().hash, expected) << "the restarted viewer's world differs";
    EXPECT_EQ(h.value().entityCount, 1u);
    session.close();
    EXPECT_TRUE(second.stop()) << "the restarted viewer " << second.ended();
}

TEST(FaultInjectionTest, ClientOfADeadViewerExitsWithinTwoSeconds) {
    TempDir dir;
    ViewerProcess viewer(dir.endpoint("v"));
    ASSERT_TRUE(viewer.start());
    std::optional<ChildProcess> client = ChildProcess::spawn(
        {robustnessClient(), "--endpoint", viewer.endpoint(), "--name", "orphan"});
    ASSERT_TRUE(client.has_value());
    {
        nb::Result<nb::Session> watch = connectClient(viewer.endpoint(), "observer", false);
        ASSERT_TRUE(watch.ok());
        ASSERT_TRUE(waitUntil(
            watch.value(),
            [&] {
                nb::Result<nb::Snapshot> s = watch.value().trySnapshot();
                return s && othersMeshes(s.value(), watch.value().clientInstance()).size() == 1;
            },
            30s));

        viewer.kill9();
        // This in-process session, too, must let go at once.
        const auto start = Clock::now();
        watch.value().close();
        EXPECT_LT(Clock::now() - start, 2s) << "close() hung with a dead viewer";
    }
    // The orphan keeps streaming into the void for a moment, then is asked to quit.
    std::this_thread::sleep_for(500ms);
    ASSERT_TRUE(client->running()) << "the client died with its viewer";
    const auto start = Clock::now();
    client->signal(SIGTERM);
    const std::optional<int> status = client->wait(2000ms);
    ASSERT_TRUE(status.has_value()) << "the client did not exit within 2 s of its viewer's death";
    EXPECT_TRUE(*status == 0);
    EXPECT_LT(Clock::now() - start, 2s);
}

}  // namespace
}  // namespace nb::harness

namespace nb::harness {
namespace {

// A query the viewer rejects (here a screenshot that names neither a path nor asks for
// the PNG: "the screenshot would go nowhere") is answered with Error{offending_seq}; the
// waiting call returns that error at once instead of waiting for the request timeout.
TEST(FaultInjectionTest, RejectedQueryFailsPromptly) {
    TempDir dir;
    ViewerProcess viewer(dir.endpoint("v"));
    ASSERT_TRUE(viewer.start());
    nb::Result<nb::Session> c = connectClient(viewer.endpoint(), "asker");
    ASSERT_TRUE(c.ok()) << c.error().describe();
    nb::ScreenshotRequest nowhere;
    nowhere.width = 16;
    nowhere.height = 16;
    const auto start = Clock::now();
    const nb::Result<nb::Screenshot> shot = c.value().tryScreenshot(nowhere);
    EXPECT_FALSE(shot.ok());
    EXPECT_LT(Clock::now() - start, 5s) << "waited for the whole request timeout";
    if (!shot.ok()) {
        EXPECT_EQ(shot.error().code, nb::ErrorCode::ViewerError) << shot.error().describe();
    }
    EXPECT_TRUE(viewer.stop()) << "the viewer " << viewer.ended();
}

}  // namespace
}  // namespace nb::harness
