// nb::Session against a real ZeroMQ ROUTER peer (TestPeer) over ipc endpoints.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <cmath>

#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <thread>
#include <vector>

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
    o.clientName = "session-test";
    o.connectTimeout = 10s;
    o.requestTimeout = 10s;
    return o;
}

const TestPeer::ClientWorld* worldOf(const TestPeer::State& s, ClientInstance instance) {
    auto it = s.clients.find(instance);
    return it == s.clients.end() ? nullptr : &it->second;
}

TEST(Session, HandshakeAndSessionNumber) {
    test::TempDir dir;
    TestPeer peer({dir.endpoint(), 1, true, 41});
    auto session = Session::tryConnect(optionsFor(dir.endpoint()));
    ASSERT_TRUE(session.ok()) << session.error().describe();
    EXPECT_TRUE(session->isConnected());
    EXPECT_EQ(session->sessionNumber(), 41u);
    EXPECT_NE(session->clientInstance(), 0u);
    auto state = peer.state();
    ASSERT_EQ(state.hellos.size(), 1u);
    EXPECT_EQ(state.hellos[0].protocol_major(), 1u);
    EXPECT_EQ(state.hellos[0].client_name(), "session-test");
    EXPECT_EQ(state.hellos[0].client_instance(), session->clientInstance());
    EXPECT_FALSE(state.hellos[0].resync());
}

TEST(Session, RefusedVersionIsReported) {
    test::TempDir dir;
    TestPeer peer({dir.endpoint(), 2, true, 1});
    auto session = Session::tryConnect(optionsFor(dir.endpoint()));
    ASSERT_FALSE(session.ok());
    EXPECT_EQ(session.error().code, ErrorCode::Refused);
    EXPECT_NE(session.error().message.find("client protocol 1.1"), std::string::npos)
        << session.error().message;
    EXPECT_NE(session.error().message.find("viewer protocol 2"), std::string::npos)
        << session.error().message;
    // A refused client sends nothing more.
    std::this_thread::sleep_for(200ms);
    EXPECT_EQ(peer.state().frames, 1u);
}

TEST(Session, ConnectTimeoutWithoutViewer) {
    test::TempDir dir;
    ConnectOptions o = optionsFor(dir.endpoint());
    o.connectTimeout = 300ms;
    auto start = Clock::now();
    auto session = Session::tryConnect(o);
    ASSERT_FALSE(session.ok());
    EXPECT_EQ(session.error().code, ErrorCode::Timeout);
    EXPECT_NE(session.error().message.find(dir.endpoint()), std::string::npos);
    EXPECT_LT(Clock::now() - start, 3s);
}

TEST(Session, CallsAfterAFailedConnectFailAtOnceWithItsError) {
    test::TempDir dir;
    ConnectOptions o = optionsFor(dir.endpoint());
    o.connectTimeout = 300ms;  // the requests' own timeout stays 10 s
    std::optional<Error> reported;
    o.errorHandler = [&](const Error& e) { reported = e; };
    Session session = Session::connect(o);
    ASSERT_TRUE(reported);
    EXPECT_EQ(reported->code, ErrorCode::Timeout);
    const auto start = Clock::now();
    Result<void> synced = session.trySync();
    ASSERT_FALSE(synced.ok());
    EXPECT_LT(Clock::now() - start, 1s) << "waited out the request timeout";
    EXPECT_EQ(synced.error().code, ErrorCode::Timeout);
    EXPECT_NE(synced.error().message.find("not connected"), std::string::npos);
    EXPECT_NE(synced.error().message.find(dir.endpoint()), std::string::npos)
        << synced.error().message;
    EXPECT_FALSE(session.tryWorldHash().ok());
    EXPECT_LT(Clock::now() - start, 1s);

    // A viewer that comes up later is used: the calls wait for replies again.
    TestPeer peer(TestPeer::Options{dir.endpoint()});
    const auto deadline = Clock::now() + 10s;
    while (!session.isConnected() && Clock::now() < deadline)
        std::this_thread::sleep_for(20ms);
    ASSERT_TRUE(session.isConnected());
    EXPECT_TRUE(session.trySync().ok());
}

TEST(Session, AMalformedViewerKeyIsAClearErrorNotASilentHang) {
    test::TempDir dir;
    ConnectOptions o = optionsFor(dir.endpoint());
    ::setenv("NUBUCK_VIEWER_KEY", "not-a-key", 1);
    const auto start = Clock::now();
    auto session = Session::tryConnect(o);
    ::unsetenv("NUBUCK_VIEWER_KEY");
    ASSERT_FALSE(session.ok());
    EXPECT_EQ(session.error().code, ErrorCode::InvalidArgument);
    EXPECT_NE(session.error().message.find("NUBUCK_VIEWER_KEY is not a viewer key"),
              std::string::npos)
        << session.error().message;
    EXPECT_LT(Clock::now() - start, 2s);
    o.viewerKey = std::string(64, 'g');
    auto explicitKey = Session::tryConnect(o);
    ASSERT_FALSE(explicitKey.ok());
    EXPECT_NE(explicitKey.error().message.find("ConnectOptions::viewerKey"), std::string::npos);
}

TEST(Session, EndpointFromEnvironmentAndDefault) {
    ConnectOptions o;
    ::unsetenv("NUBUCK_VIEWER");
    EXPECT_EQ(resolveEndpoint(o), "tcp://127.0.0.1:47800");
    ::setenv("NUBUCK_VIEWER", "ipc:///tmp/elsewhere", 1);
    EXPECT_EQ(resolveEndpoint(o), "ipc:///tmp/elsewhere");
    o.endpoint = "tcp://127.0.0.1:1";
    EXPECT_EQ(resolveEndpoint(o), "tcp://127.0.0.1:1");
    ::unsetenv("NUBUCK_VIEWER");
}

TEST(Session, EntitiesGraphsAndLogsArrive) {
    test::TempDir dir;
    TestPeer peer({dir.endpoint(), 1, true, 1});
    auto connected = Session::tryConnect(optionsFor(dir.endpoint()));
    ASSERT_TRUE(connected.ok());
    Session session = std::move(connected).value();
    Graph g = test::makeTorus(10, 12);
    MeshProperties props;
    props.name = "torus";
    MeshId mesh = session.createMesh(g, props);
    session.setRenderMode(mesh, RenderMode::Edges | RenderMode::Faces);
    session.setElementStyle(mesh, ElementStyle::Impostors);
    session.setHiddenLines(mesh, true);
    TextId text = session.createText({"hello", Vec3{0, 0, 1}, std::nullopt, 0.5f, true});
    session.log("50% of %s done");
    session.logf("%d%% of %s", 75, "work");
    session.logStream() << "n = " << 3 << " (100%)";
    ASSERT_TRUE(session.trySync().ok());
    auto s = peer.state();
    const auto* world = worldOf(s, session.clientInstance());
    ASSERT_NE(world, nullptr);
    ASSERT_EQ(world->meshes.count(mesh.value()), 1u);
    EXPECT_TRUE(world->meshes.at(mesh.value()).graph.sameContentAs(g));
    EXPECT_EQ(world->meshes.at(mesh.value()).properties.name, "torus");
    EXPECT_EQ(world->meshes.at(mesh.value()).properties.renderMode,
              RenderMode::Edges | RenderMode::Faces);
    EXPECT_EQ(world->meshes.at(mesh.value()).properties.elementStyle, ElementStyle::Impostors);
    EXPECT_EQ(world->meshes.at(mesh.value()).properties.hiddenLines, std::optional<bool>(true));
    EXPECT_EQ(world->texts.at(text.value()).text, "hello");
    ASSERT_EQ(s.logs.size(), 3u);
    EXPECT_EQ(s.logs[0], "50% of %s done");
    EXPECT_EQ(s.logs[1], "75% of work");
    EXPECT_EQ(s.logs[2], "n = 3 (100%)");
    EXPECT_TRUE(s.errors.empty()) << s.errors.front();

    // Diffs keep the peer's copy equal.
    std::size_t graphFrames = s.graphFrames;
    g.setPosition(VertexId{5}, Vec3{1, 2, 3});
    auto stats = session.tryUpdateMesh(mesh, g);
    ASSERT_TRUE(stats.ok());
    EXPECT_EQ(stats->frames, 1u);
    EXPECT_LE(stats->bytes, 64u);
    auto unchanged = session.tryUpdateMesh(mesh, g);
    EXPECT_EQ(unchanged->frames, 0u);
    ASSERT_TRUE(session.trySync().ok());
    s = peer.state();
    EXPECT_EQ(s.graphFrames, graphFrames + 1);
    EXPECT_TRUE(
        worldOf(s, session.clientInstance())->meshes.at(mesh.value()).graph.sameContentAs(g));

    session.destroy(text);
    ASSERT_TRUE(session.trySync().ok());
    EXPECT_EQ(worldOf(peer.state(), session.clientInstance())->texts.size(), 0u);
}

TEST(Session, BadArgumentsFailBeforeSending) {
    test::TempDir dir;
    TestPeer peer({dir.endpoint(), 1, true, 1});
    auto session = Session::tryConnect(optionsFor(dir.endpoint())).value();
    ASSERT_TRUE(session.trySync().ok());
    std::size_t frames = peer.state().frames;

    Graph g = test::makeTorus(4, 4);
    EXPECT_EQ(session.tryUpdateMesh(MeshId{99}, g).error().code, ErrorCode::UnknownId);
    MeshProperties bad;
    bad.worldPosition = Vec3{0, std::nan(""), 0};
    EXPECT_EQ(session.tryCreateMesh(bad).error().code, ErrorCode::NotFinite);
    bad = {};
    bad.worldScale = Vec3{1, 0, 1};
    EXPECT_EQ(session.tryCreateMesh(bad).error().code, ErrorCode::InvalidArgument);
    EXPECT_EQ(session.tryDestroy(TextId{5}).error().code, ErrorCode::UnknownId);
    EXPECT_EQ(session.tryDefinePanel(OperatorId{1}, Panel()).error().code, ErrorCode::UnknownId);
    OperatorId op =
        session.registerOperator({Menu::Scene, "Op", "", OperatorKind::Generator, "", ""});
    Panel dup;
    dup.button(WidgetId{1}, "a").button(WidgetId{1}, "b");
    EXPECT_EQ(session.tryDefinePanel(op, dup).error().code, ErrorCode::InvalidArgument);
    EXPECT_EQ(session.tryUpdateWidget(op, WidgetId{3}, {}).error().code, ErrorCode::UnknownId);
    EXPECT_EQ(session.tryRegisterOperator({}).error().code, ErrorCode::InvalidArgument);
    std::vector<VertexId> vs{VertexId{0}};
    std::vector<Vec3> targets{{1, 1, 1}};
    EXPECT_EQ(session.tryAnimate(Animation().moveVertices(MeshId{42}, vs, targets)).error().code,
              ErrorCode::UnknownId);

    // Oversized messages are refused locally, through try and through the handler.
    std::string huge((64u << 20) + 1, 'x');
    auto tooBig = session.tryLog(huge);
    ASSERT_FALSE(tooBig.ok());
    EXPECT_EQ(tooBig.error().code, ErrorCode::FrameTooLarge);
    std::vector<Error> reported;
    session.setErrorHandler([&](const Error& e) { reported.push_back(e); });
    session.log(huge);
    ASSERT_EQ(reported.size(), 1u);
    EXPECT_EQ(reported[0].code, ErrorCode::FrameTooLarge);
    Graph bigLabel;
    VertexId v = bigLabel.addVertex(Vec3{});
    bigLabel.setLabel(v, std::move(huge));
    MeshId mesh = session.createMesh();
    EXPECT_EQ(session.tryUpdateMesh(mesh, bigLabel).error().code, ErrorCode::FrameTooLarge);

    ASSERT_TRUE(session.trySync().ok());
    auto s = peer.state();
    // Only the operator, the mesh and the second sync arrived (plus heartbeats).
    EXPECT_EQ(s.frames - s.heartbeats, frames + 3);
    EXPECT_TRUE(s.logs.empty());
    EXPECT_EQ(s.graphFrames, 0u);
}

TEST(Session, EventsReachHandlersOnProcessEvents) {
    test::TempDir dir;
    TestPeer peer({dir.endpoint(), 1, true, 1});
    auto session = Session::tryConnect(optionsFor(dir.endpoint())).value();
    OperatorId op = session.registerOperator(
        {Menu::Algorithm, "Hull", "Ctrl+H", OperatorKind::Algorithm, "", ""});
    Panel panel;
    panel.button(WidgetId{1}, "Run").slider(WidgetId{2}, "Speed", 1, 0, 10);
    session.definePanel(op, panel);
    ASSERT_TRUE(session.trySync().ok());

    std::vector<OperatorId> invoked;
    std::vector<double> speeds;
    int anyWidget = 0;
    session.onOperatorInvoked([&](const OperatorInvokedEvent& e) { invoked.push_back(e.op); });
    session.onWidget(op, WidgetId{2},
                     [&](const WidgetEvent& e) { speeds.push_back(std::get<double>(e.value)); });
    HandlerId any = session.onWidget([&](const WidgetEvent&) { ++anyWidget; });

    pb::Event invoke;
    invoke.mutable_operator_invoked()->set_op(op.value());
    peer.sendEvent(invoke);
    pb::Event click;
    click.mutable_widget()->set_op(op.value());
    click.mutable_widget()->set_widget(1);
    peer.sendEvent(click);
    pb::Event slide;
    slide.mutable_widget()->set_op(op.value());
    slide.mutable_widget()->set_widget(2);
    slide.mutable_widget()->mutable_value()->set_number(7.5);
    peer.sendEvent(slide);

    // Nothing runs until the user asks.
    std::this_thread::sleep_for(100ms);
    EXPECT_TRUE(invoked.empty());
    auto deadline = Clock::now() + 10s;
    while (anyWidget < 2 && Clock::now() < deadline)
        session.processEvents(100ms);
    ASSERT_EQ(invoked.size(), 1u);
    EXPECT_EQ(invoked[0], op);
    ASSERT_EQ(speeds.size(), 1u);
    EXPECT_EQ(speeds[0], 7.5);
    EXPECT_EQ(anyWidget, 2);

    session.removeHandler(any);
    peer.sendEvent(slide);
    deadline = Clock::now() + 10s;
    while (speeds.size() < 2 && Clock::now() < deadline)
        session.processEvents(100ms);
    EXPECT_EQ(anyWidget, 2);

    // A destroyed mesh is unknown locally; nothing is sent for it.
    Graph g = test::makeTorus(3, 3);
    MeshId mesh = session.createMesh();
    session.destroy(mesh);
    EXPECT_EQ(session.tryUpdateMesh(mesh, g).error().code, ErrorCode::UnknownId);
}

TEST(Session, QueriesAreAnswered) {
    test::TempDir dir;
    TestPeer peer({dir.endpoint(), 1, true, 1});
    auto session = Session::tryConnect(optionsFor(dir.endpoint())).value();
    Graph g;
    g.addVertex(ExactPoint3{Rational(1, 3), Rational(2), Rational(-7, 11)});
    g.addVertex(Vec3{1, 0, 0});
    g.addVertex(Vec3{0, 1, 0});
    g.addFace({VertexId{0}, VertexId{1}, VertexId{2}});
    MeshId mesh = session.createMesh(g);
    auto hash = session.tryWorldHash();
    ASSERT_TRUE(hash.ok()) << hash.error().describe();
    EXPECT_EQ(hash->entityCount, 1u);
    auto snapshot = session.trySnapshot();
    ASSERT_TRUE(snapshot.ok()) << snapshot.error().describe();
    ASSERT_EQ(snapshot->meshes.size(), 1u);
    EXPECT_EQ(snapshot->meshes[0].mesh, mesh);
    EXPECT_TRUE(snapshot->meshes[0].graph.sameContentAs(g));
    EXPECT_EQ(snapshot->meshes[0].graph.exactPosition(VertexId{0})->z.text(), "-7/11");
    auto camera = session.tryCamera();  // the peer does not implement it: a clear error
    ASSERT_FALSE(camera.ok());
    EXPECT_EQ(camera.error().code, ErrorCode::ViewerError);
}

TEST(Session, ReconnectsAndResendsAfterViewerRestart) {
    test::TempDir dir;
    auto peer = std::make_unique<TestPeer>(TestPeer::Options{dir.endpoint(), 1, true, 1});
    auto session = Session::tryConnect(optionsFor(dir.endpoint())).value();
    Graph g = test::makeTorus(12, 10);
    g.setColor(VertexId{3}, Color{1, 0, 0, 1});
    g.setPosition(VertexId{4}, ExactPoint3{Rational(1, 3), Rational(1, 7), Rational(-2)});
    MeshProperties props;
    props.name = "kept";
    MeshId mesh = session.createMesh(g, props);
    session.setWorldPosition(mesh, Vec3{1, 2, 3});
    TextId text = session.createText({"label", Vec3{}, std::nullopt, std::nullopt, std::nullopt});
    OperatorId op =
        session.registerOperator({Menu::Scene, "Gen", "G", OperatorKind::Generator, "", ""});
    Panel panel;
    panel.intSpinBox(WidgetId{1}, "n", 5, 0, 10);
    session.definePanel(op, panel);
    session.updateWidget(op, WidgetId{1}, WidgetUpdate{8.0, {}, {}, {}, {}});
    ASSERT_TRUE(session.trySync().ok());

    peer.reset();  // the viewer dies; a new one binds the same endpoint
    peer = std::make_unique<TestPeer>(TestPeer::Options{dir.endpoint(), 1, true, 100});
    ClientInstance instance = session.clientInstance();
    bool resent = peer->waitUntil(
        [&](const TestPeer::State& s) {
            const auto* w = worldOf(s, instance);
            return w && w->meshes.count(mesh.value()) &&
                   w->meshes.at(mesh.value()).graph.sameContentAs(g) &&
                   w->texts.count(text.value()) && w->panels.count(op.value());
        },
        15s);
    ASSERT_TRUE(resent);
    auto s = peer->state();
    ASSERT_FALSE(s.hellos.empty());
    EXPECT_TRUE(s.hellos.back().resync());
    const auto& world = *worldOf(s, instance);
    EXPECT_EQ(world.meshes.at(mesh.value()).properties.name, "kept");
    EXPECT_EQ(world.meshes.at(mesh.value()).properties.worldPosition, (Vec3{1, 2, 3}));
    EXPECT_EQ(world.operators.at(op.value()), "Gen");
    EXPECT_EQ(world.panels.at(op.value()).root().box().children(0).spin_box().value(), 8.0);
    EXPECT_EQ(world.meshes.at(mesh.value()).graph.exactPosition(VertexId{4})->x.text(), "1/3");
    EXPECT_TRUE(s.errors.empty()) << s.errors.front();
    // Wait until the session itself knows it is connected again, then keep working.
    auto deadline = Clock::now() + 10s;
    while (session.sessionNumber() != 100 && Clock::now() < deadline)
        std::this_thread::sleep_for(10ms);
    EXPECT_EQ(session.sessionNumber(), 100u);
    EXPECT_EQ(session.stats().connects, 2u);
    g.setPosition(VertexId{0}, Vec3{5, 5, 5});
    session.updateMesh(mesh, g);
    ASSERT_TRUE(session.trySync().ok());
    s = peer->state();
    EXPECT_TRUE(worldOf(s, instance)->meshes.at(mesh.value()).graph.sameContentAs(g));
    EXPECT_TRUE(s.errors.empty()) << s.errors.front();
}

TEST(Session, NoHandshakeErrorTriggersResync) {
    test::TempDir dir;
    TestPeer peer({dir.endpoint(), 1, true, 1});
    auto session = Session::tryConnect(optionsFor(dir.endpoint())).value();
    Graph g = test::makeTorus(5, 5);
    MeshId mesh = session.createMesh(g);
    ASSERT_TRUE(session.trySync().ok());
    peer.forgetClients();
    session.log("after the restart");  // answered with NO_HANDSHAKE
    ClientInstance instance = session.clientInstance();
    ASSERT_TRUE(peer.waitUntil(
        [&](const TestPeer::State& s) {
            const auto* w = worldOf(s, instance);
            return s.hellos.size() >= 2 && w && w->meshes.count(mesh.value()) &&
                   w->meshes.at(mesh.value()).graph.sameContentAs(g);
        },
        15s));
    EXPECT_TRUE(peer.state().hellos.back().resync());
}

TEST(Session, HeartbeatTimeoutDetectsSilentViewer) {
    test::TempDir dir;
    TestPeer peer({dir.endpoint(), 1, /*sendHeartbeats=*/false, 1});
    ConnectOptions o = optionsFor(dir.endpoint());
    o.heartbeatInterval = 100ms;
    o.heartbeatTimeout = 500ms;
    auto session = Session::tryConnect(o).value();
    // The silent peer never answers heartbeats: the session gives up on it and handshakes again.
    ASSERT_TRUE(peer.waitUntil([](const TestPeer::State& s) { return s.hellos.size() >= 2; }, 10s));
    EXPECT_GE(peer.state().heartbeats, 1u);
}

TEST(Session, AScreenshotMayKeepTheViewerSilentLongerThanTheHeartbeatTimeout) {
    test::TempDir dir;
    // Silent and never answering: like a viewer rendering a large screenshot in software.
    TestPeer peer({dir.endpoint(), 1, /*sendHeartbeats=*/false, 1, /*answerQueries=*/false});
    ConnectOptions o = optionsFor(dir.endpoint());
    o.heartbeatInterval = 100ms;
    o.heartbeatTimeout = 500ms;
    o.requestTimeout = 1500ms;
    auto session = Session::tryConnect(o).value();
    const auto start = Clock::now();
    auto shot = session.tryScreenshot({});
    ASSERT_FALSE(shot.ok());
    // The wait ran out as a request, not as a lost viewer after 500 ms of silence.
    EXPECT_EQ(shot.error().code, ErrorCode::Timeout) << shot.error().describe();
    EXPECT_EQ(shot.error().message.find("heartbeat"), std::string::npos) << shot.error().describe();
    EXPECT_GE(Clock::now() - start, 1400ms);
    EXPECT_EQ(peer.state().hellos.size(), 1u);
    // Afterwards the heartbeat timeout holds again: the silent peer is given up on.
    ASSERT_TRUE(peer.waitUntil([](const TestPeer::State& s) { return s.hellos.size() >= 2; }, 10s));
}

TEST(Session, StartsViewerWhenNoneAnswers) {
    test::TempDir dir;
    ConnectOptions o = optionsFor(dir.endpoint());
    o.connectTimeout = 300ms;
    o.spawnViewer = true;
    o.viewerBinary = NB_FAKE_VIEWER;
    o.viewerArguments = {"--exit-on-goodbye"};
    auto session = Session::tryConnect(o);
    ASSERT_TRUE(session.ok()) << session.error().describe();
    EXPECT_TRUE(session->isConnected());
    session->close();

    // Another endpoint: the first fake viewer may still be listening while it exits.
    o.endpoint = dir.endpoint("nobody");
    o.viewerBinary = dir.path() + "/no-such-binary";
    auto missing = Session::tryConnect(o);
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(missing.error().code, ErrorCode::SpawnFailed);
    EXPECT_NE(missing.error().message.find("no-such-binary"), std::string::npos);
}

// Runs the child client; returns seconds from its "exiting" line to its exit.
double childExitSeconds(const std::string& endpoint, const char* mode, TestPeer* peerToKill) {
    int toChild[2], fromChild[2];
    EXPECT_EQ(::pipe(toChild), 0);
    EXPECT_EQ(::pipe(fromChild), 0);
    pid_t pid = ::fork();
    if (pid == 0) {
        ::dup2(toChild[0], STDIN_FILENO);
        ::dup2(fromChild[1], STDOUT_FILENO);
        ::close(toChild[1]);
        ::close(fromChild[0]);
        ::execl(NB_DEAD_PEER_CHILD, NB_DEAD_PEER_CHILD, endpoint.c_str(), mode, nullptr);
        ::_exit(127);
    }
    ::close(toChild[0]);
    ::close(fromChild[1]);
    FILE* out = ::fdopen(fromChild[0], "r");
    char line[256] = {};
    EXPECT_NE(std::fgets(line, sizeof line, out), nullptr);
    EXPECT_STREQ(line, "connected\n");
    if (peerToKill)
        peerToKill->stop();
    EXPECT_EQ(::write(toChild[1], "go\n", 3), 3);
    ::close(toChild[1]);
    EXPECT_NE(std::fgets(line, sizeof line, out), nullptr);
    EXPECT_STREQ(line, "exiting\n");
    auto start = Clock::now();
    int status = 0;
    // Poll so a hanging child fails the test instead of hanging it.
    while (::waitpid(pid, &status, WNOHANG) == 0) {
        if (Clock::now() - start > 10s) {
            ::kill(pid, SIGKILL);
            ::waitpid(pid, &status, 0);
            break;
        }
        std::this_thread::sleep_for(5ms);
    }
    std::fclose(out);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    return std::chrono::duration<double>(Clock::now() - start).count();
}

TEST(Session, ProcessExitsQuicklyWhenViewerDied) {
    test::TempDir dir;
    TestPeer peer({dir.endpoint(), 1, true, 1});
    double secs = childExitSeconds(dir.endpoint(), "wait", &peer);
    RecordProperty("exit_seconds", std::to_string(secs));
    EXPECT_LT(secs, 2.0);
}

TEST(Session, ProcessExitsQuicklyWhenViewerNeverCame) {
    test::TempDir dir;
    double secs = childExitSeconds(dir.endpoint(), "nowait", nullptr);
    EXPECT_LT(secs, 2.0);
}

TEST(Session, BackgroundConnectSendsStateWhenViewerAppears) {
    test::TempDir dir;
    ConnectOptions o = optionsFor(dir.endpoint());
    o.waitForViewer = false;
    auto session = Session::tryConnect(o).value();
    EXPECT_EQ(session.state(), ConnectionState::Connecting);
    Graph g = test::makeTorus(4, 6);
    MeshId mesh = session.createMesh(g);
    session.log("queued before the viewer");
    TestPeer peer({dir.endpoint(), 1, true, 1});
    ClientInstance instance = session.clientInstance();
    ASSERT_TRUE(peer.waitUntil(
        [&](const TestPeer::State& s) {
            const auto* w = worldOf(s, instance);
            return w && w->meshes.count(mesh.value()) &&
                   w->meshes.at(mesh.value()).graph.sameContentAs(g) && !s.logs.empty();
        },
        15s));
    EXPECT_EQ(peer.state().logs[0], "queued before the viewer");
}

// The one error policy (session.h, "Errors"): a plain call is its try call whose failure
// goes to the error handler, after which it returns a value-initialised result.
// A session connected to a peer whose error handler collects what it gets.
struct ReportingSession {
    ReportingSession() {
        ConnectOptions o = optionsFor(dir.endpoint());
        o.errorHandler = [this](const Error& e) { reported.push_back(e); };
        session = Session::tryConnect(o).value();
    }
    test::TempDir dir;
    TestPeer peer{{dir.endpoint(), 1, true, 1}};
    std::vector<Error> reported;
    Session session;
};

TEST(Session, PlainCallsReportToTheHandlerAndReturnEmptyValues) {
    ReportingSession fixture;
    Session& session = fixture.session;
    std::vector<Error>& reported = fixture.reported;
    const test::TempDir& dir = fixture.dir;
    session.sync();
    session.trySync().value();
    EXPECT_TRUE(reported.empty());

    struct Case {
        const char* call;
        std::function<void()> plain;
        ErrorCode code;
    };
    const MeshId missing{77};
    const OperatorId noOperator{9};
    Graph graph = test::makeTorus(3, 3);
    Camera badCamera;
    badCamera.fovYDegrees = std::nanf("");
    const std::vector<Case> cases = {
        {"setName", [&] { session.setName(missing, "x"); }, ErrorCode::UnknownId},
        {"setVisible", [&] { session.setVisible(missing, false); }, ErrorCode::UnknownId},
        {"setWorldScale",
         [&] {
             session.setWorldScale(MeshId{}, Vec3{0, 1, 1});
         },
         ErrorCode::InvalidArgument},
        {"updateMesh", [&] { session.updateMesh(missing, graph); }, ErrorCode::UnknownId},
        {"unregisterOperator", [&] { session.unregisterOperator(noOperator); },
         ErrorCode::UnknownId},
        {"finishOperator", [&] { session.finishOperator(noOperator); }, ErrorCode::UnknownId},
        {"declineOperator", [&] { session.declineOperator(noOperator, "no"); },
         ErrorCode::UnknownId},
        {"enableVertexEditor", [&] { session.enableVertexEditor(missing); }, ErrorCode::UnknownId},
        {"setCamera", [&] { session.setCamera(badCamera); }, ErrorCode::NotFinite},
        {"camera", [&] { EXPECT_EQ(session.camera().fovYDegrees, Camera{}.fovYDegrees); },
         ErrorCode::ViewerError},  // the peer does not answer camera queries
        {"saveVideo", [&] { EXPECT_TRUE(session.saveVideo({}).path.empty()); },
         ErrorCode::InvalidArgument},
        {"replay", [&] { EXPECT_EQ(session.replay(dir.path() + "/none.nbrec").messages, 0u); },
         ErrorCode::InvalidArgument},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.call);
        reported.clear();
        c.plain();
        ASSERT_EQ(reported.size(), 1u);
        EXPECT_EQ(reported[0].code, c.code) << reported[0].describe();
    }
    // The try forms of the same calls report nothing and return the error.
    reported.clear();
    EXPECT_EQ(session.trySetName(missing, "x").error().code, ErrorCode::UnknownId);
    EXPECT_EQ(session.tryFinishOperator(noOperator).error().code, ErrorCode::UnknownId);
    EXPECT_EQ(session.trySetCamera(badCamera).error().code, ErrorCode::NotFinite);
    EXPECT_TRUE(reported.empty());
}

TEST(Session, ThrowErrorMakesPlainCallsThrowLikeGraphs) {
    test::TempDir dir;
    TestPeer peer({dir.endpoint(), 1, true, 1});
    ConnectOptions o = optionsFor(dir.endpoint());
    o.errorHandler = throwError;
    auto session = Session::tryConnect(o).value();
    EXPECT_NO_THROW(session.sync());
    try {
        session.setName(MeshId{5}, "x");
        ADD_FAILURE() << "setName of a missing mesh did not throw";
    } catch (const Exception& e) {
        EXPECT_EQ(e.error().code, ErrorCode::UnknownId);
    }
    EXPECT_THROW(session.camera(), Exception);
    EXPECT_NO_THROW(session.sync());
    Graph g;
    EXPECT_THROW(g.addFace({VertexId{0}, VertexId{1}, VertexId{2}}), Exception);
}

TEST(Session, PlainQueriesReturnTheViewersAnswers) {
    test::TempDir dir;
    TestPeer peer({dir.endpoint(), 1, true, 1});
    auto session = Session::tryConnect(optionsFor(dir.endpoint())).value();
    Graph g = test::makeTorus(3, 4);
    const MeshId mesh = session.createMesh(g);
    session.sync();
    EXPECT_EQ(session.worldHash().entityCount, 1u);
    const Snapshot snapshot = session.snapshot();
    ASSERT_EQ(snapshot.meshes.size(), 1u);
    EXPECT_EQ(snapshot.meshes[0].mesh, mesh);
    EXPECT_TRUE(snapshot.meshes[0].graph.sameContentAs(g));
    const std::vector<EntityRef> none;
    EXPECT_TRUE(session.snapshot(none).meshes.empty());
    // The graph's changes were consumed by createMesh: nothing more goes out.
    EXPECT_EQ(g.pendingChangeCount(), 0u);
    EXPECT_EQ(session.tryUpdateMesh(mesh, g).value().frames, 0u);
}

TEST(Session, ClosedSessionReportsClosed) {
    Session session;
    EXPECT_EQ(session.state(), ConnectionState::Closed);
    EXPECT_EQ(session.tryCreateMesh().error().code, ErrorCode::Closed);
    EXPECT_EQ(session.tryLog("x").error().code, ErrorCode::Closed);
    EXPECT_EQ(session.processEvents(), 0u);
    // Every try call fails with Closed, and so every plain call returns an empty value.
    EXPECT_EQ(session.tryCheckpoint({"p", "d", 0}).error().code, ErrorCode::Closed);
    EXPECT_EQ(session.tryStopAnimation(AnimationId{1}).error().code, ErrorCode::Closed);
    EXPECT_EQ(session.tryFrameScene().error().code, ErrorCode::Closed);
    EXPECT_EQ(session.tryStep({"p", "d", 0}).error().code, ErrorCode::Closed);
    EXPECT_EQ(session.trySync().error().code, ErrorCode::Closed);
    EXPECT_FALSE(session.checkpoint({"p", "d", 0}).isValid());
    EXPECT_EQ(session.step({"p", "d", 0}), StepMode::Step);
    EXPECT_TRUE(session.selection().entities.empty());
    EXPECT_EQ(session.worldHash().entityCount, 0u);
}

TEST(Session, APlainCallOnAClosedSessionReportsClosed) {
    ReportingSession fixture;
    Session& session = fixture.session;
    const std::vector<Error>& reported = fixture.reported;
    session.close();
    EXPECT_FALSE(session.checkpoint({"p", "d", 0}).isValid());
    session.frameScene();
    session.stopAnimation(AnimationId{3});
    EXPECT_EQ(session.step({"p", "d", 0}), StepMode::Step);
    session.sync();
    ASSERT_EQ(reported.size(), 5u);
    for (const Error& e : reported)
        EXPECT_EQ(e.code, ErrorCode::Closed) << e.describe();
}

}  // namespace
}  // namespace nb
