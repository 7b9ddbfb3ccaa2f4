// The real nubuck process: command line, serving meshes and diffs, the world hash it
// reports against a local world fed the same frames, peers killed with SIGKILL, clean
// shutdown on SIGTERM.

#include <fcntl.h>

#include <gtest/gtest.h>
#include <array>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <thread>

#include "scene_pixels.h"
#include "test_peer.h"
#include "viewer/net/fuzz_entry.h"
#include "viewer/render/egl_headless_context.h"
#include "viewer/render/rgba_image.h"
#include "viewer_process.h"

namespace nb::test {
namespace {

using namespace std::chrono_literals;

class ViewerProcessTest : public ::testing::Test {
protected:
    std::unique_ptr<ViewerProcess> startViewer(std::vector<std::string> extra = {}) {
        std::vector<std::string> args{"--listen", dir.endpoint(), "--no-operators"};
        args.insert(args.end(), extra.begin(), extra.end());
        auto viewer = std::make_unique<ViewerProcess>(args, dir.path() / "viewer.log");
        EXPECT_TRUE(waitForFile(dir.path() / "v", 15s))
            << "exit: " << viewer->waitExit(0ms).value_or(-1) << " log: " << viewer->log();
        return viewer;
    }
    TempDir dir;
    zmq::context_t context;
};

TEST_F(ViewerProcessTest, CommandLine) {
    ViewerProcess help({"--help"}, dir.path() / "help.log");
    EXPECT_EQ(help.waitExit(10s), 0);
    EXPECT_NE(help.log().find("--listen"), std::string::npos);
    EXPECT_NE(help.log().find("Exit status"), std::string::npos);
    ViewerProcess version({"--version"}, dir.path() / "version.log");
    EXPECT_EQ(version.waitExit(10s), 0);
    EXPECT_NE(version.log().find("nubuck.v1"), std::string::npos);
    ViewerProcess bad({"--frobnicate"}, dir.path() / "bad.log");
    EXPECT_EQ(bad.waitExit(10s), 2);
    ViewerProcess badSize({"--size", "12"}, dir.path() / "size.log");
    EXPECT_EQ(badSize.waitExit(10s), 2);
}

TEST_F(ViewerProcessTest, EndpointInUseExitsWithFailure) {
    zmq::socket_t holder(context, zmq::socket_type::router);
    holder.set(zmq::sockopt::linger, 0);
    holder.bind("tcp://127.0.0.1:*");
    const std::string endpoint = holder.get(zmq::sockopt::last_endpoint);
    ViewerProcess viewer({"--listen", endpoint, "--no-operators"}, dir.path() / "busy.log");
    EXPECT_EQ(viewer.waitExit(15s), 1) << viewer.log();
    EXPECT_NE(viewer.log().find("cannot listen"), std::string::npos) << viewer.log();
}

std::string environmentOf(pid_t pid) {
    std::ifstream in("/proc/" + std::to_string(pid) + "/environ", std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST_F(ViewerProcessTest, HugePagesOnRequestRestartTheViewerWithTheTunable) {
    std::ifstream modeFile("/sys/kernel/mm/transparent_hugepage/enabled");
    const std::string mode(std::istreambuf_iterator<char>(modeFile), {});
    if (mode.find("[madvise]") == std::string::npos) {
        GTEST_SKIP() << "this kernel's transparent huge page mode is not madvise: " << mode;
    }
    ::unsetenv("GLIBC_TUNABLES");
    {
        auto viewer = startViewer({"--headless"});
        EXPECT_EQ(environmentOf(viewer->pid()).find("glibc.malloc.hugetlb"), std::string::npos);
    }
    std::filesystem::remove(dir.path() / "v");  // wait for the next viewer's own socket
    ::setenv("NUBUCK_HUGE_PAGES", "1", 1);
    auto viewer = startViewer({"--headless"});
    ::unsetenv("NUBUCK_HUGE_PAGES");
    // The same process (exec keeps the pid), now with the tunable, serving as before.
    EXPECT_NE(environmentOf(viewer->pid()).find("GLIBC_TUNABLES=glibc.malloc.hugetlb=1"),
              std::string::npos);
    TestPeer peer(context, dir.endpoint());
    ASSERT_TRUE(peer.hello("huge pages", 0x1234)) << viewer->log();
}

TEST_F(ViewerProcessTest, ServesMeshesAndReportsTheCanonicalHash) {
    auto viewer = startViewer();
    TestPeer peer(context, dir.endpoint());
    ASSERT_TRUE(peer.hello("integration", 0xABCDEF)) << viewer->log();

    // The same frames go to a local world, which must reach the same hash.
    viewer::World local;
    local.clientConnected(viewer::ClientInstance{0xABCDEF}, "integration");
    std::vector<pb::Envelope> frames;
    frames.push_back(createMesh(1, "tetrahedron"));
    frames.push_back(tetrahedron(1));
    frames.push_back(createMesh(2, "second"));
    frames.push_back(tetrahedron(2, 10, 20, 30));
    for (std::uint32_t i = 0; i < 50; ++i)
        frames.push_back(moveVertex(1, i % 4, i, 0.5 * i, -1.0 * i));
    pb::Envelope colors;
    colors.mutable_graph_diff()->set_mesh(2);
    pb::ColorAttribute* c = colors.mutable_graph_diff()->add_colors();
    c->set_kind(pb::ELEMENT_KIND_FACE);
    c->add_ids(21);
    c->add_rgba(0xFF0000FF);
    frames.push_back(colors);
    pb::Envelope text;
    text.mutable_create_text()->set_text(1);
    text.mutable_create_text()->mutable_properties()->set_text("Step 1: hull");
    frames.push_back(text);
    for (const pb::Envelope& frame : frames) {
        peer.send(frame);
        const std::string bytes = frame.SerializeAsString();
        ASSERT_FALSE(viewer::net::processFrame(
            std::span(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), local,
            viewer::ClientInstance{0xABCDEF}));
    }
    ASSERT_TRUE(peer.sync());
    const auto hash = peer.worldHash();
    ASSERT_TRUE(hash);
    EXPECT_EQ(*hash, local.hash());
    EXPECT_TRUE(peer.skipped().empty())
        << "unexpected frame, e.g. an Error: "
        << (peer.skipped().empty() ? "" : peer.skipped()[0].DebugString());

    // A bad diff is answered with an Error and leaves the hash alone.
    pb::Envelope bad = moveVertex(1, 99, 0, 0, 0);
    auto error = peer.expectError(bad);
    ASSERT_TRUE(error);
    EXPECT_EQ(error->field(), "graph_diff.moved_vertices.ids[0]");
    EXPECT_EQ(peer.worldHash(), hash);
    EXPECT_NE(viewer->log().find("moved_vertices.ids[0]"), std::string::npos);
}

TEST_F(ViewerProcessTest, KilledPeerLeavesEntitiesMarkedDisconnected) {
    auto viewer = startViewer();
    int ready[2];
    ASSERT_EQ(::pipe(ready), 0);
    const pid_t child = ::fork();
    if (child == 0) {
        // A separate process with its own context, killed without a Goodbye.
        zmq::context_t own;
        TestPeer peer(own, dir.endpoint());
        bool ok = peer.hello("doomed", 777).has_value();
        peer.send(createMesh(5, "left behind"));
        peer.send(tetrahedron(5));
        ok = ok && peer.sync();
        const char byte = ok ? 1 : 0;
        [[maybe_unused]] auto n = ::write(ready[1], &byte, 1);
        for (;;)
            ::pause();
    }
    // Whatever happens below, the child does not outlive the test.
    struct ChildGuard {
        pid_t pid;
        ~ChildGuard() {
            if (pid > 0 && ::kill(pid, SIGKILL) == 0)
                ::waitpid(pid, nullptr, 0);
        }
    } guard{child};
    char byte = 0;
    ASSERT_EQ(::read(ready[0], &byte, 1), 1);
    ASSERT_EQ(byte, 1);
    ::kill(child, SIGKILL);
    ::waitpid(child, nullptr, 0);
    guard.pid = -1;

    TestPeer watcher(context, dir.endpoint());
    ASSERT_TRUE(watcher.hello("watcher", 778));
    // The viewer notices after the heartbeat timeout (3 s) or the socket disconnect.
    bool disconnected = false;
    std::optional<pb::Snapshot> snapshot;
    const auto deadline = std::chrono::steady_clock::now() + 15s;
    while (!disconnected && std::chrono::steady_clock::now() < deadline) {
        snapshot = watcher.snapshot();
        ASSERT_TRUE(snapshot);
        ASSERT_EQ(snapshot->meshes_size(), 1);
        disconnected = !snapshot->meshes(0).owner_connected();
        if (!disconnected)
            std::this_thread::sleep_for(200ms);
    }
    ASSERT_TRUE(disconnected) << viewer->log();
    EXPECT_EQ(snapshot->meshes(0).mesh(), 5u);
    EXPECT_EQ(snapshot->meshes(0).owner(), 777u);
    EXPECT_EQ(snapshot->meshes(0).properties().name(), "left behind");
    EXPECT_EQ(snapshot->meshes(0).graph().added_faces().ids_size(), 4);

    // The client comes back with resync: its entities are replaced, not duplicated.
    TestPeer back(context, dir.endpoint());
    ASSERT_TRUE(back.hello("doomed", 777, true));
    back.send(createMesh(5, "left behind"));
    back.send(tetrahedron(5));
    ASSERT_TRUE(back.sync());
    snapshot = watcher.snapshot();
    ASSERT_TRUE(snapshot);
    ASSERT_EQ(snapshot->meshes_size(), 1);
    EXPECT_TRUE(snapshot->meshes(0).owner_connected());
}

TEST_F(ViewerProcessTest, SigtermAndSigintEndCleanly) {
    for (int sig : {SIGTERM, SIGINT}) {
        auto viewer = startViewer();
        TestPeer peer(context, dir.endpoint());
        ASSERT_TRUE(peer.hello("c", 1));
        peer.send(createMesh(1));
        ASSERT_TRUE(peer.sync());
        viewer->signal(sig);
        EXPECT_EQ(viewer->waitExit(10s), 0) << viewer->log();
        std::filesystem::remove(dir.path() / "v");
    }
}

// Whether this machine renders headless as the viewer does (EGL surfaceless): decided here,
// not by the viewer under test, so a viewer that loses its renderer cannot pass as one
// that never had it.
bool headlessRenderingWorks(std::string& why) {
    return viewer::render::EglHeadlessContext::create(why) != nullptr;
}

TEST_F(ViewerProcessTest, ScreenshotOptionAfterSync) {
    const auto png = dir.path() / "shot.png";
    auto viewer = startViewer({"--headless", "--screenshot", png.string(), "--size", "64x48"});
    TestPeer peer(context, dir.endpoint());
    ASSERT_TRUE(peer.hello("c", 1));
    peer.send(createMesh(1));
    peer.send(tetrahedron(1));
    ASSERT_TRUE(peer.sync());
    const auto code = viewer->waitExit(60s);
    ASSERT_TRUE(code) << viewer->log();
    std::string why;
    if (!headlessRenderingWorks(why)) {
        // Without a renderer the viewer says so and fails.
        EXPECT_EQ(*code, 1) << why;
        EXPECT_NE(viewer->log().find("screenshot failed"), std::string::npos) << viewer->log();
        EXPECT_NE(viewer->log().find("renderer"), std::string::npos) << viewer->log();
        return;
    }
    ASSERT_EQ(*code, 0) << viewer->log();
    std::string error;
    const std::optional<viewer::render::RgbaImage> image =
        viewer::render::readPng(png.string(), error);
    ASSERT_TRUE(image.has_value()) << error << "\n" << viewer->log();
    EXPECT_EQ(image->width, 64);
    EXPECT_EQ(image->height, 48);
    // The camera frames the tetrahedron: seen from the default direction it covers about
    // 0.3 of the middle of the picture and none of the corners.
    const double scene = testsupport::sceneFraction(image->width, image->height,
                                                    {0.3f, 0.3f, 0.7f, 0.7f}, [&](int x, int y) {
                                                        const std::uint8_t* p = image->pixel(x, y);
                                                        return std::array<int, 3>{p[0], p[1], p[2]};
                                                    });
    EXPECT_GT(scene, 0.15) << "the screenshot shows little but the background";
}

TEST_F(ViewerProcessTest, MsaaOptionDecidesTheHeadlessScreenshotsMultisampling) {
    std::string why;
    if (!headlessRenderingWorks(why))
        GTEST_SKIP() << "no headless rendering here: " << why;
    auto shoot = [&](const std::string& name, std::vector<std::string> extra) {
        const auto png = dir.path() / (name + ".png");
        std::vector<std::string> args = {"--headless", "--screenshot", png.string(), "--size",
                                         "160x120"};
        args.insert(args.end(), extra.begin(), extra.end());
        auto viewer = startViewer(args);
        TestPeer peer(context, dir.endpoint());
        EXPECT_TRUE(peer.hello("c", 1));
        peer.send(createMesh(1));
        peer.send(tetrahedron(1));
        EXPECT_TRUE(peer.sync());
        const auto code = viewer->waitExit(60s);
        EXPECT_EQ(code, 0) << viewer->log();
        std::string error;
        auto image = viewer::render::readPng(png.string(), error);
        EXPECT_TRUE(image.has_value()) << error << "\n" << viewer->log();
        return image;
    };
    const auto aliased = shoot("aliased", {"--msaa", "0"});
    const auto smooth = shoot("smooth", {});  // 4 samples by default
    ASSERT_TRUE(aliased && smooth);
    ASSERT_EQ(aliased->pixels.size(), smooth->pixels.size());
    // Only the pixels along the tetrahedron's edges change.
    std::size_t differing = 0;
    for (std::size_t i = 0; i < aliased->pixels.size(); i += 4) {
        for (std::size_t c = 0; c < 3; ++c) {
            if (std::abs(int(aliased->pixels[i + c]) - int(smooth->pixels[i + c])) > 6) {
                ++differing;
                break;
            }
        }
    }
    EXPECT_GT(differing, 40u);
    EXPECT_LT(differing, 160u * 120u / 10u);

    auto bad = startViewer({"--headless", "--msaa", "3"});
    const auto badCode = bad->waitExit(30s);
    ASSERT_TRUE(badCode);
    EXPECT_EQ(*badCode, 2) << bad->log();
    EXPECT_NE(bad->log().find("--msaa wants the samples per pixel"), std::string::npos)
        << bad->log();
}

TEST_F(ViewerProcessTest, ScreenshotOptionGivesUpAfterItsTimeoutWhenNoClientComes) {
    const auto png = dir.path() / "never.png";
    const auto start = std::chrono::steady_clock::now();
    auto viewer = startViewer({"--headless", "--screenshot", png.string(), "--timeout", "1.5"});
    const auto code = viewer->waitExit(30s);
    ASSERT_TRUE(code) << "still waiting for a client: " << viewer->log();
    EXPECT_EQ(*code, 1) << viewer->log();
    EXPECT_GE(std::chrono::steady_clock::now() - start, 1500ms);
    EXPECT_NE(viewer->log().find("no client synced within --timeout 1.5 s"), std::string::npos)
        << viewer->log();
    EXPECT_FALSE(std::filesystem::exists(png));

    auto bad = startViewer({"--headless", "--timeout", "soon"});
    const auto badCode = bad->waitExit(30s);
    ASSERT_TRUE(badCode);
    EXPECT_EQ(*badCode, 2) << bad->log();
    EXPECT_NE(bad->log().find("--timeout wants a number of seconds"), std::string::npos);
}

TEST_F(ViewerProcessTest, ResetSettingsForgetsTheSavedWindow) {
    const auto config = dir.path() / "config";
    std::filesystem::create_directories(config / "nubuck");
    const auto settings = config / "nubuck" / "nubuck.ini";
    std::ofstream(settings) << "[console]\ncam_fovY=60\n";
    const char* old = std::getenv("XDG_CONFIG_HOME");
    const std::string saved = old ? old : "";
    ::setenv("XDG_CONFIG_HOME", config.c_str(), 1);
    auto viewer = startViewer({"--headless", "--reset-settings", "--timeout", "0.5"});
    if (old)
        ::setenv("XDG_CONFIG_HOME", saved.c_str(), 1);
    else
        ::unsetenv("XDG_CONFIG_HOME");
    const auto code = viewer->waitExit(30s);
    ASSERT_TRUE(code) << viewer->log();
    EXPECT_EQ(*code, 0) << viewer->log();
    EXPECT_FALSE(std::filesystem::exists(settings)) << viewer->log();
    EXPECT_NE(viewer->log().find("settings reset"), std::string::npos) << viewer->log();
}

TEST_F(ViewerProcessTest, MeshFilesOnTheCommandLineOpenInTheWindow) {
    if (std::getenv("DISPLAY") == nullptr) {
        GTEST_SKIP() << "no display for the window";
    }
    const auto cube = dir.path() / "cube.off";
    std::ofstream(cube) << "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n"
                           "0 1 1\n4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n"
                           "4 3 0 4 7\n";
    // The window keeps its settings: in this test's folder, not the user's.
    const char* old = std::getenv("XDG_CONFIG_HOME");
    const std::string saved = old ? old : "";
    ::setenv("XDG_CONFIG_HOME", (dir.path() / "config").c_str(), 1);
    ViewerProcess viewer({"--listen", dir.endpoint(), cube.string()}, dir.path() / "viewer.log");
    if (old)
        ::setenv("XDG_CONFIG_HOME", saved.c_str(), 1);
    else
        ::unsetenv("XDG_CONFIG_HOME");
    ASSERT_TRUE(waitForFile(dir.path() / "v", 15s)) << viewer.log();
    TestPeer peer(context, dir.endpoint());
    ASSERT_TRUE(peer.hello("integration", 0xF11E)) << viewer.log();
    // The operator host starts, registers Load Mesh, and loads the cube.
    int vertices = 0;
    for (int attempt = 0; attempt < 100 && vertices == 0; ++attempt) {
        if (const auto snapshot = peer.snapshot()) {
            for (const auto& mesh : snapshot->meshes()) {
                if (mesh.properties().name() == "cube")
                    vertices = mesh.graph().added_vertices().positions_size() / 3;
            }
        }
        if (vertices == 0)
            std::this_thread::sleep_for(200ms);
    }
    EXPECT_EQ(vertices, 8) << viewer.log();

    // Headless, mesh files have nobody to load them: refused at once.
    ViewerProcess refused({"--headless", cube.string()}, dir.path() / "refused.log");
    const auto code = refused.waitExit(30s);
    ASSERT_TRUE(code);
    EXPECT_EQ(*code, 2) << refused.log();
    EXPECT_NE(refused.log().find("open in the window"), std::string::npos) << refused.log();
}

}  // namespace
}  // namespace nb::test
