// The real ViewerCore on a real socket, driven by in-test DEALER peers that send real
// protobuf frames: handshake, validation errors with field paths, queries, disconnect and
// reconnect, operators, panels, events, animations, stepping.

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "test_peer.h"
#include "viewer/core/viewer_core.h"

namespace nb::viewer {
namespace {

using namespace std::chrono_literals;
using test::TestPeer;
using test::pb::Envelope;

class RecordingHost : public ViewerHost {
public:
    void worldChanged() override { ++worldChanges; }
    void logAppended(const LogEntry& entry) override { log.push_back(entry.text); }
    void operatorsChanged() override { ++operatorChanges; }
    void panelChanged(OperatorKey op) override { panels.push_back(op); }
    void widgetUpdated(const WidgetUpdate& update) override { widgets.push_back(update.widget); }
    void connectionsChanged() override { ++connectionChanges; }
    void clientSynced(SessionId session) override { synced.push_back(session); }
    void clientDisconnected(SessionId session) override { disconnected.push_back(session); }
    bool stepCheckpointReached(const StepCheckpointInfo& checkpoint) override {
        reachedCheckpoints.push_back(checkpoint.checkpoint);
        return answersSteps;
    }
    bool answersSteps = false;  // like a window with step buttons
    std::vector<std::uint32_t> reachedCheckpoints;
    int worldChanges = 0, operatorChanges = 0, connectionChanges = 0;
    std::vector<std::string> log;
    std::vector<OperatorKey> panels;
    std::vector<std::uint32_t> widgets;
    std::vector<SessionId> synced, disconnected;
};

class ViewerCoreTest : public ::testing::Test {
protected:
    void SetUp() override {
        ViewerCoreOptions options;
        options.endpoint = dir.endpoint();
        options.maxFrameBytes = 1 << 20;
        core = std::make_unique<ViewerCore>(options);
        core->setHost(&host);
        std::string error;
        ASSERT_TRUE(core->start(&error)) << error;
    }
    void TearDown() override { core->setHost(nullptr); }

    std::unique_ptr<TestPeer> connect(const std::string& name, std::uint64_t instance,
                                      bool resync = false) {
        auto peer = std::make_unique<TestPeer>(context, core->endpoint(),
                                               [this] { core->processIncoming(); });
        auto welcome = peer->hello(name, instance, resync);
        EXPECT_TRUE(welcome) << "no Welcome for " << name;
        return peer;
    }
    // Runs the core until `done` holds (messages cross the socket asynchronously).
    template <class Predicate>
    bool waitFor(Predicate done) {
        const auto deadline = std::chrono::steady_clock::now() + 5s;
        while (!done()) {
            if (std::chrono::steady_clock::now() > deadline)
                return false;
            core->processIncoming();
            std::this_thread::sleep_for(1ms);
        }
        return true;
    }
    bool logContains(const std::string& text) const {
        return std::any_of(host.log.begin(), host.log.end(), [&](const std::string& line) {
            return line.find(text) != std::string::npos;
        });
    }

    test::TempDir dir;
    zmq::context_t context;
    RecordingHost host;
    std::unique_ptr<ViewerCore> core;
};

TEST_F(ViewerCoreTest, HandshakeAssignsSessionsAndLimits) {
    TestPeer a(context, core->endpoint(), [this] { core->processIncoming(); });
    auto welcome = a.hello("alpha", 11);
    ASSERT_TRUE(welcome);
    EXPECT_NE(welcome->session(), 0u);
    EXPECT_EQ(welcome->protocol_major(), 1u);
    EXPECT_EQ(welcome->limits().max_frame_bytes(), 1u << 20);
    EXPECT_EQ(welcome->limits().heartbeat_interval_ms(), 1000u);
    EXPECT_EQ(welcome->limits().heartbeat_timeout_ms(), 3000u);
    auto b = connect("beta", 12);
    EXPECT_NE(b->session(), a.session());
    EXPECT_EQ(core->sessions().size(), 2u);
    EXPECT_TRUE(core->world().isClientConnected(ClientInstance{11}));
    EXPECT_TRUE(logContains("client 'alpha' connected"));
}

TEST_F(ViewerCoreTest, OtherProtocolMajorIsRefusedAndLogged) {
    TestPeer peer(context, core->endpoint(), [this] { core->processIncoming(); });
    EXPECT_FALSE(peer.hello("future", 5, false, 2));
    ASSERT_TRUE(peer.lastHelloReply());
    ASSERT_EQ(peer.lastHelloReply()->body_case(), Envelope::kRefused);
    const std::string reason = peer.lastHelloReply()->refused().reason();
    EXPECT_NE(reason.find("nubuck.v2"), std::string::npos) << reason;
    EXPECT_NE(reason.find("nubuck.v1"), std::string::npos) << reason;
    EXPECT_TRUE(logContains("refused client 'future'"));
}

TEST_F(ViewerCoreTest, AViewerWithAnAccessTokenWelcomesOnlyClientsThatSendIt) {
    ViewerCoreOptions options;
    options.endpoint = dir.endpoint("classroom");
    options.accessToken = "s3cret";
    ViewerCore classroom(options);
    RecordingHost classroomHost;
    classroom.setHost(&classroomHost);
    std::string error;
    ASSERT_TRUE(classroom.start(&error)) << error;
    auto pump = [&classroom] { classroom.processIncoming(); };
    TestPeer none(context, classroom.endpoint(), pump);
    EXPECT_FALSE(none.hello("no token", 21));
    ASSERT_TRUE(none.lastHelloReply());
    ASSERT_EQ(none.lastHelloReply()->body_case(), Envelope::kRefused);
    EXPECT_NE(none.lastHelloReply()->refused().reason().find("NUBUCK_TOKEN"), std::string::npos);
    TestPeer wrong(context, classroom.endpoint(), pump);
    EXPECT_FALSE(wrong.hello("wrong token", 22, false, 1, "s3cre"));
    ASSERT_TRUE(wrong.lastHelloReply());
    EXPECT_EQ(wrong.lastHelloReply()->refused().reason(), "wrong access token");
    TestPeer right(context, classroom.endpoint(), pump);
    EXPECT_TRUE(right.hello("right token", 23, false, 1, "s3cret"));
    EXPECT_EQ(classroom.sessions().size(), 1u);
    // Without a token of its own a viewer welcomes anyone, token or not.
    TestPeer extra(context, core->endpoint(), [this] { core->processIncoming(); });
    EXPECT_TRUE(extra.hello("any", 24, false, 1, "whatever"));
    classroom.setHost(nullptr);
}

TEST_F(ViewerCoreTest, MessagesBeforeHelloGetNoHandshake) {
    TestPeer peer(context, core->endpoint(), [this] { core->processIncoming(); });
    auto error = peer.expectError(test::createMesh(1));
    ASSERT_TRUE(error);
    EXPECT_EQ(error->code(), test::pb::ERROR_CODE_NO_HANDSHAKE);
    EXPECT_EQ(core->world().entityCount(), 0u);
}

TEST_F(ViewerCoreTest, MalformedAndOversizedFramesAreRejected) {
    auto peer = connect("c", 1);
    peer->sendRaw(std::string("\xff\xff\xff\xff garbage", 13));
    auto reply = peer->receiveBody(Envelope::kError);
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply->error().code(), test::pb::ERROR_CODE_MALFORMED);
    EXPECT_EQ(reply->error().offending_seq(), 0u);

    Envelope big;  // over the 1 MiB limit, under the 2 MiB hard cap that drops connections
    big.mutable_log()->set_text(std::string(1536 << 10, 'x'));
    reply = std::nullopt;
    peer->send(big);
    reply = peer->receiveBody(Envelope::kError);
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply->error().code(), test::pb::ERROR_CODE_FRAME_TOO_LARGE);
    // The connection still works afterwards.
    ASSERT_TRUE(peer->sync());
}

TEST_F(ViewerCoreTest, BadGraphDiffNamesSeqAndFieldAndChangesNothing) {
    auto peer = connect("c", 1);
    peer->send(test::createMesh(3));
    peer->send(test::tetrahedron(3));
    const auto hash = peer->worldHash();
    ASSERT_TRUE(hash);
    Envelope bad;
    test::pb::GraphDiff* d = bad.mutable_graph_diff();
    d->set_mesh(3);
    d->mutable_moved_vertices()->add_ids(0);
    for (double c : {5.0, 5.0, 5.0})
        d->mutable_moved_vertices()->add_positions(c);
    test::pb::FaceBlock* f = d->mutable_added_faces();
    f->set_first_id(10);
    f->set_uniform_size(4);
    for (std::uint32_t v : {0u, 1u, 2u, 3u, 0u, 1u, 3u, 12u})
        f->add_vertex_ids(v);
    const std::uint64_t seq = peer->send(bad);
    auto reply = peer->receiveBody(Envelope::kError);
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply->error().offending_seq(), seq);
    EXPECT_EQ(reply->error().code(), test::pb::ERROR_CODE_UNKNOWN_ID);
    EXPECT_EQ(reply->error().field(), "graph_diff.added_faces.vertex_ids[7]");
    EXPECT_NE(reply->error().message().find("vertex 12"), std::string::npos);
    EXPECT_EQ(peer->worldHash(), hash);
    EXPECT_TRUE(logContains("graph_diff.added_faces.vertex_ids[7]"));
    EXPECT_EQ(core->framesRejected(), 1u);
}

TEST_F(ViewerCoreTest, ValidationErrorsOfOtherBodies) {
    auto peer = connect("c", 1);
    peer->send(test::createMesh(1));
    auto error = peer->expectError(test::createMesh(1));
    ASSERT_TRUE(error);
    EXPECT_EQ(error->code(), test::pb::ERROR_CODE_DUPLICATE_ID);
    EXPECT_EQ(error->field(), "create_mesh.mesh");

    error = peer->expectError(test::tetrahedron(99));
    ASSERT_TRUE(error);
    EXPECT_EQ(error->field(), "graph_diff.mesh");

    Envelope props;
    props.mutable_set_mesh_properties()->set_mesh(1);
    props.mutable_set_mesh_properties()->mutable_properties()->set_opacity(-1);
    error = peer->expectError(props);
    ASSERT_TRUE(error);
    EXPECT_EQ(error->field(), "set_mesh_properties.properties.opacity");

    Envelope notFinite;
    notFinite.mutable_graph_diff()->set_mesh(1);
    for (double c : {0.0, std::nan(""), 0.0})
        notFinite.mutable_graph_diff()->mutable_added_vertices()->add_positions(c);
    error = peer->expectError(notFinite);
    ASSERT_TRUE(error);
    EXPECT_EQ(error->code(), test::pb::ERROR_CODE_NOT_FINITE);
    EXPECT_EQ(error->field(), "graph_diff.added_vertices.positions[1]");

    Envelope welcome;
    welcome.mutable_welcome();
    error = peer->expectError(welcome);
    ASSERT_TRUE(error);
    EXPECT_EQ(error->code(), test::pb::ERROR_CODE_NOT_ALLOWED);

    Envelope empty;
    error = peer->expectError(empty);
    ASSERT_TRUE(error);
    EXPECT_EQ(error->code(), test::pb::ERROR_CODE_MALFORMED);
    EXPECT_EQ(error->field(), "body");
}

TEST_F(ViewerCoreTest, UnknownBodyOfANewerMinorIsUnsupported) {
    auto peer = connect("c", 1);
    Envelope env;
    env.set_session(peer->session());
    env.set_seq(peer->lastSeq() + 1);
    std::string bytes = env.SerializeAsString();
    bytes += std::string("\xba\x06\x00", 3);  // field 103, length-delimited, empty
    peer->sendRaw(bytes);
    auto reply = peer->receiveBody(Envelope::kError);
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply->error().code(), test::pb::ERROR_CODE_UNSUPPORTED);
}

TEST_F(ViewerCoreTest, WrongSessionAndReplayedSeqAreRejected) {
    auto peer = connect("c", 1);
    Envelope env = test::createMesh(1);
    env.set_session(peer->session() + 7);
    env.set_seq(peer->lastSeq() + 1);
    peer->sendRaw(env.SerializeAsString());
    auto reply = peer->receiveBody(Envelope::kError);
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply->error().field(), "session");
    env.set_session(peer->session());
    env.set_seq(1);  // Hello had 1
    peer->sendRaw(env.SerializeAsString());
    reply = peer->receiveBody(Envelope::kError);
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply->error().field(), "seq");
    EXPECT_EQ(core->world().entityCount(), 0u);
}

TEST_F(ViewerCoreTest, QueriesAnswerHashSyncSnapshotSelection) {
    auto peer = connect("c", 1);
    peer->send(test::createMesh(3, "tet"));
    peer->send(test::tetrahedron(3));
    Envelope exact;  // one exact vertex beside the double-only ones
    exact.mutable_graph_diff()->set_mesh(3);
    test::pb::VertexBlock* vb = exact.mutable_graph_diff()->mutable_added_vertices();
    vb->set_first_id(10);
    for (double c : {1.0 / 3, 0.0, 0.0})
        vb->add_positions(c);
    for (const char* t : {"1/3", "0", "0"})
        vb->add_exact()->set_value(t);
    peer->send(exact);
    ASSERT_TRUE(peer->sync());
    EXPECT_EQ(host.synced.size(), 1u);
    EXPECT_GT(host.worldChanges, 0);
    EXPECT_EQ(peer->worldHash(), core->world().hash());
    auto snapshot = peer->snapshot();
    ASSERT_TRUE(snapshot);
    ASSERT_EQ(snapshot->meshes_size(), 1);
    const auto& mesh = snapshot->meshes(0);
    EXPECT_EQ(mesh.mesh(), 3u);
    EXPECT_EQ(mesh.owner(), 1u);
    EXPECT_TRUE(mesh.owner_connected());
    EXPECT_EQ(mesh.properties().name(), "tet");
    ASSERT_EQ(mesh.graph().added_vertices().ids_size(), 5);
    ASSERT_EQ(mesh.graph().added_vertices().exact_size(), 15);
    EXPECT_EQ(mesh.graph().added_vertices().exact(0).value(), "");  // vertex 0: none
    EXPECT_EQ(mesh.graph().added_vertices().exact(12).value(), "1/3");
    EXPECT_EQ(mesh.graph().added_edges().ids_size(), 6);
    EXPECT_EQ(mesh.graph().added_faces().uniform_size(), 3u);
    EXPECT_EQ(snapshot->world_hash(), core->world().hash());

    // The snapshot's graph, replayed by another client, rebuilds the same mesh.
    auto other = connect("c", 2);  // same client name: the same canonical world
    ViewerCoreOptions options;
    test::TempDir dir2;
    options.endpoint = dir2.endpoint();
    ViewerCore second(options);
    std::string error;
    ASSERT_TRUE(second.start(&error));
    TestPeer replay(context, second.endpoint(), [&] { second.processIncoming(); });
    ASSERT_TRUE(replay.hello("c", 77));
    Envelope create = test::createMesh(3);
    *create.mutable_create_mesh()->mutable_properties() = mesh.properties();
    replay.send(create);
    Envelope graph;
    *graph.mutable_graph_diff() = mesh.graph();
    graph.mutable_graph_diff()->set_owner(0);
    replay.send(graph);
    ASSERT_TRUE(replay.sync());
    EXPECT_EQ(replay.worldHash(), peer->worldHash());

    test::pb::Query selection;
    selection.mutable_selection();
    const VertexId v{2};
    core->world().setVerticesSelected(MeshKey{ClientInstance{1}, 3}, std::span(&v, 1), true);
    auto reply = peer->query(selection);
    ASSERT_TRUE(reply);
    ASSERT_EQ(reply->selection().vertices_size(), 1);
    EXPECT_EQ(reply->selection().vertices(0).vertex_ids(0), 2u);
}

TEST_F(ViewerCoreTest, ScreenshotAndCameraWithoutRendererReplyWithErrors) {
    auto peer = connect("c", 1);
    test::pb::Query shot;
    shot.mutable_screenshot()->set_return_png(true);
    auto reply = peer->query(shot);
    ASSERT_TRUE(reply);
    EXPECT_NE(reply->error().find("renderer"), std::string::npos);
    test::pb::Query camera;
    camera.mutable_camera();
    reply = peer->query(camera);
    ASSERT_TRUE(reply);
    EXPECT_FALSE(reply->error().empty());
    Envelope set;
    set.mutable_set_camera()->set_frame_scene(true);
    auto error = peer->expectError(set);
    ASSERT_TRUE(error);
    EXPECT_EQ(error->code(), test::pb::ERROR_CODE_UNSUPPORTED);
}

TEST_F(ViewerCoreTest, GoodbyeLeavesEntitiesMarkedDisconnected) {
    auto peer = connect("c", 1);
    peer->send(test::createMesh(1));
    Envelope bye;
    bye.mutable_goodbye()->set_reason("done");
    peer->send(bye);
    ASSERT_TRUE(waitFor([&] { return host.disconnected.size() == 1; }));
    EXPECT_FALSE(core->world().isClientConnected(ClientInstance{1}));
    auto watcher = connect("w", 2);
    auto snapshot = watcher->snapshot();
    ASSERT_TRUE(snapshot);
    ASSERT_EQ(snapshot->meshes_size(), 1);
    EXPECT_FALSE(snapshot->meshes(0).owner_connected());
    EXPECT_TRUE(logContains("said goodbye: done"));
}

TEST_F(ViewerCoreTest, HeartbeatTimeoutDisconnectsAndHeartbeatsAreSent) {
    auto peer = connect("c", 1);
    peer->send(test::createMesh(1));
    ASSERT_TRUE(peer->sync());
    core->tick(std::chrono::steady_clock::now() + 1500ms);
    auto heartbeat = peer->receiveBody(Envelope::kHeartbeat, 2000ms);
    EXPECT_TRUE(heartbeat);
    core->tick(std::chrono::steady_clock::now() + 4000ms);
    EXPECT_FALSE(core->world().isClientConnected(ClientInstance{1}));
    EXPECT_NE(core->world().mesh({ClientInstance{1}, 1}), nullptr);
    EXPECT_TRUE(logContains("no heartbeat"));
    // The timed-out connection must handshake again.
    auto error = peer->expectError(test::createMesh(2));
    ASSERT_TRUE(error);
    EXPECT_EQ(error->code(), test::pb::ERROR_CODE_NO_HANDSHAKE);
}

TEST_F(ViewerCoreTest, ResyncReplacesEntitiesWithoutDuplicates) {
    {
        auto peer = connect("algo", 1234);
        peer->send(test::createMesh(1));
        peer->send(test::tetrahedron(1));
        peer->send(test::createMesh(2));
        ASSERT_TRUE(peer->sync());
    }
    const std::uint64_t before = core->world().hash();
    auto again = connect("algo", 1234, true);
    EXPECT_EQ(core->world().entityCount(), 0u);
    again->send(test::createMesh(1));
    again->send(test::tetrahedron(1));
    again->send(test::createMesh(2));
    ASSERT_TRUE(again->sync());
    EXPECT_EQ(core->world().entityCount(), 2u);
    EXPECT_EQ(core->world().hash(), before);
    EXPECT_TRUE(core->world().isClientConnected(ClientInstance{1234}));
}

TEST_F(ViewerCoreTest, OperatorsPanelsAndEventsReachTheRightSession) {
    auto a = connect("ops", 1);
    auto b = connect("other", 2);
    Envelope reg;
    test::pb::RegisterOperator* r = reg.mutable_register_operator();
    r->set_op(5);
    r->set_label("Convex Hull");
    r->set_shortcut("Ctrl+H");
    r->set_menu(test::pb::MENU_ALGORITHM);
    r->set_kind(test::pb::OPERATOR_KIND_ALGORITHM);
    a->send(reg);
    ASSERT_TRUE(a->sync());
    ASSERT_EQ(core->operators().operators().size(), 1u);
    const OperatorKey key = core->operators().operators().begin()->first;
    EXPECT_EQ(key.session.value, a->session());
    EXPECT_EQ(core->operators().operators().begin()->second.label, "Convex Hull");
    auto error = a->expectError(reg);
    ASSERT_TRUE(error);
    EXPECT_EQ(error->field(), "register_operator.op");

    Envelope panel;
    test::pb::Widget* root = panel.mutable_define_panel()->mutable_root();
    panel.mutable_define_panel()->set_op(5);
    root->set_id(1);
    test::pb::Widget* spin = root->mutable_box()->add_children();
    spin->set_id(2);
    spin->mutable_spin_box()->set_maximum(100);
    spin->mutable_spin_box()->set_value(10);
    test::pb::Widget* dup = root->mutable_box()->add_children();
    dup->set_id(2);
    dup->mutable_button();
    error = a->expectError(panel);
    ASSERT_TRUE(error);
    EXPECT_EQ(error->code(), test::pb::ERROR_CODE_DUPLICATE_ID);
    EXPECT_EQ(error->field(), "define_panel.root.box.children[1].id");
    dup->set_id(3);
    a->send(panel);
    ASSERT_TRUE(a->sync());
    ASSERT_NE(core->panels().find(key), nullptr);
    EXPECT_EQ(host.panels.size(), 1u);

    Envelope update;
    update.mutable_update_widget()->set_op(5);
    update.mutable_update_widget()->set_widget(2);
    update.mutable_update_widget()->mutable_value()->set_number(42);
    a->send(update);
    ASSERT_TRUE(a->sync());
    EXPECT_EQ(std::get<SpinBoxSpec>(findWidget(core->panels().find(key)->root, 2)->kind).value,
              42.0);
    update.mutable_update_widget()->mutable_value()->set_number(500);
    error = a->expectError(update);
    ASSERT_TRUE(error);
    EXPECT_EQ(error->field(), "update_widget.value.number");
    error = b->expectError(update);  // b has no such operator
    ASSERT_TRUE(error);
    EXPECT_EQ(error->field(), "update_widget.op");

    std::string why;
    ASSERT_TRUE(core->sendEvent(OperatorInvokedEvent{key}, &why)) << why;
    auto event = a->receiveBody(Envelope::kEvent);
    ASSERT_TRUE(event);
    EXPECT_EQ(event->event().operator_invoked().op(), 5u);
    EXPECT_EQ(core->operators().active(), key);
    ASSERT_TRUE(core->sendEvent(WidgetEventData{key, 2, 7.5}, &why)) << why;
    event = a->receiveBody(Envelope::kEvent);
    ASSERT_TRUE(event);
    EXPECT_EQ(event->event().widget().value().number(), 7.5);
    ASSERT_TRUE(core->sendEvent(KeyEventData{KeyAction::Press, 65, "a", 0, false}, &why));
    event = a->receiveBody(Envelope::kEvent);
    ASSERT_TRUE(event);
    EXPECT_EQ(event->event().key().text(), "a");
    ASSERT_TRUE(core->sendEvent(SelectionChangedEvent{}, &why));
    EXPECT_TRUE(a->receiveBody(Envelope::kEvent));
    EXPECT_TRUE(b->receiveBody(Envelope::kEvent));
    EXPECT_FALSE(core->sendEvent(OperatorInvokedEvent{OperatorKey{key.session, 99}}, &why));
    EXPECT_FALSE(why.empty());

    // Operators go with their session.
    Envelope bye;
    bye.mutable_goodbye();
    a->send(bye);
    ASSERT_TRUE(waitFor([&] { return core->operators().operators().empty(); }));
    EXPECT_EQ(core->panels().find(key), nullptr);
}

TEST_F(ViewerCoreTest, AlgorithmBlocksOtherOperatorsUntilFinishedOrPopped) {
    auto a = connect("ops", 1);
    auto registerOp = [&](std::uint32_t op, test::pb::OperatorKind kind) {
        Envelope reg;
        reg.mutable_register_operator()->set_op(op);
        reg.mutable_register_operator()->set_label("op " + std::to_string(op));
        reg.mutable_register_operator()->set_menu(test::pb::MENU_ALGORITHM);
        reg.mutable_register_operator()->set_kind(kind);
        a->send(reg);
    };
    registerOp(5, test::pb::OPERATOR_KIND_ALGORITHM);
    registerOp(6, test::pb::OPERATOR_KIND_GENERATOR);
    ASSERT_TRUE(a->sync());
    const SessionId session{a->session()};
    const OperatorKey algorithm{session, 5}, generator{session, 6};
    // Events arrive in order: each expected one is checked as it comes.
    auto expectInvoked = [&](std::uint32_t op) {
        const auto event = a->nextBody(Envelope::kEvent);
        ASSERT_TRUE(event);
        EXPECT_EQ(event->event().operator_invoked().op(), op) << event->DebugString();
    };
    auto expectFinishRequest = [&](std::uint32_t op) {
        const auto event = a->nextBody(Envelope::kEvent);
        ASSERT_TRUE(event);
        EXPECT_EQ(event->event().operator_finish().op(), op) << event->DebugString();
    };
    auto invoke = [&](OperatorKey key, std::string* why) {
        const bool sent = core->sendEvent(OperatorInvokedEvent{key}, why);
        if (sent) {
            expectInvoked(key.op);
        }
        return sent;
    };
    auto finish = [&](std::uint32_t op, bool declined) {
        Envelope done;
        done.mutable_operator_finished()->set_op(op);
        done.mutable_operator_finished()->set_declined(declined);
        a->send(done);
        ASSERT_TRUE(a->sync());
    };
    std::string why;

    // A generator does not block.
    ASSERT_TRUE(invoke(generator, &why)) << why;
    EXPECT_EQ(core->operators().running(), std::nullopt);
    // The algorithm runs until its client finishes it.
    ASSERT_TRUE(invoke(algorithm, &why)) << why;
    EXPECT_EQ(core->operators().running(), algorithm);
    EXPECT_FALSE(invoke(generator, &why));
    EXPECT_NE(why.find("'op 5' is running"), std::string::npos) << why;
    EXPECT_EQ(core->operators().active(), algorithm);
    finish(5, false);
    EXPECT_EQ(core->operators().running(), std::nullopt);
    expectFinishRequest(6);  // the algorithm took over from the generator
    ASSERT_TRUE(invoke(generator, &why)) << why;
    finish(6, false);  // the algorithm was no longer active: nothing more to finish

    // Popped: the finish request goes out and the viewer is free at once; the generator
    // it had taken over from is asked to finish too.
    ASSERT_TRUE(invoke(algorithm, &why)) << why;
    ASSERT_TRUE(core->sendEvent(OperatorFinishRequestEvent{algorithm}, &why)) << why;
    expectFinishRequest(5);
    expectFinishRequest(6);
    EXPECT_EQ(core->operators().running(), std::nullopt);
    EXPECT_EQ(core->operators().active(), std::nullopt);
    ASSERT_TRUE(invoke(generator, &why)) << why;

    // Declined: the previous operator is active again, not asked to finish, and nothing
    // runs.
    ASSERT_TRUE(invoke(algorithm, &why)) << why;
    finish(5, true);
    EXPECT_EQ(core->operators().running(), std::nullopt);
    EXPECT_EQ(core->operators().active(), generator);
    ASSERT_TRUE(core->sendEvent(KeyEventData{KeyAction::Press, 65, "a", 0, false}, &why));
    const auto next = a->nextBody(Envelope::kEvent);  // the key, no finish request before it
    ASSERT_TRUE(next);
    EXPECT_TRUE(next->event().has_key()) << next->DebugString();

    // A running algorithm ends with its client.
    ASSERT_TRUE(invoke(algorithm, &why)) << why;
    Envelope bye;
    bye.mutable_goodbye();
    a->send(bye);
    ASSERT_TRUE(waitFor([&] { return !core->operators().running(); }));
}

TEST_F(ViewerCoreTest, AnOperatorThatTakesOverAsksThePreviousOneToFinish) {
    auto a = connect("first", 1);
    auto b = connect("second", 2);
    for (TestPeer* peer : {a.get(), b.get()}) {
        Envelope reg;
        reg.mutable_register_operator()->set_op(1);
        reg.mutable_register_operator()->set_label("generator");
        reg.mutable_register_operator()->set_menu(test::pb::MENU_SCENE);
        reg.mutable_register_operator()->set_kind(test::pb::OPERATOR_KIND_GENERATOR);
        peer->send(reg);
        ASSERT_TRUE(peer->sync());
    }
    const OperatorKey first{SessionId{a->session()}, 1}, second{SessionId{b->session()}, 1};
    auto answer = [&](TestPeer& peer, bool declined) {
        Envelope done;
        done.mutable_operator_finished()->set_op(1);
        done.mutable_operator_finished()->set_declined(declined);
        peer.send(done);
        ASSERT_TRUE(peer.sync());
    };
    auto nextEvent = [](TestPeer& peer) {
        const auto envelope = peer.nextBody(Envelope::kEvent);
        return envelope ? envelope->event() : test::pb::Event{};
    };
    std::string why;
    ASSERT_TRUE(core->sendEvent(OperatorInvokedEvent{first}, &why)) << why;
    EXPECT_TRUE(nextEvent(*a).has_operator_invoked());
    answer(*a, false);

    // The second client's operator declines: the first stays active and is not asked.
    ASSERT_TRUE(core->sendEvent(OperatorInvokedEvent{second}, &why)) << why;
    EXPECT_TRUE(nextEvent(*b).has_operator_invoked());
    answer(*b, true);
    EXPECT_EQ(core->operators().active(), first);
    ASSERT_TRUE(core->sendEvent(KeyEventData{KeyAction::Press, 65, "a", 0, false}, &why));
    EXPECT_TRUE(nextEvent(*a).has_key());

    // It accepts: the first client's operator hears that it is no longer active.
    ASSERT_TRUE(core->sendEvent(OperatorInvokedEvent{second}, &why)) << why;
    EXPECT_TRUE(nextEvent(*b).has_operator_invoked());
    answer(*b, false);
    EXPECT_EQ(core->operators().active(), second);
    const test::pb::Event finish = nextEvent(*a);
    ASSERT_TRUE(finish.has_operator_finish()) << finish.DebugString();
    EXPECT_EQ(finish.operator_finish().op(), 1u);
}

TEST_F(ViewerCoreTest, ASelectionThatRemovalsDropIsSentToEveryClient) {
    auto a = connect("owner", 1);
    auto b = connect("watcher", 2);
    a->send(test::createMesh(3, "dropped"));
    a->send(test::tetrahedron(3));
    a->send(test::createMesh(4, "kept"));
    a->send(test::tetrahedron(4));
    ASSERT_TRUE(a->sync());
    const MeshKey dropped{ClientInstance{1}, 3}, kept{ClientInstance{1}, 4};
    auto nextSelection = [](TestPeer& peer) -> std::optional<test::pb::Selection> {
        const auto envelope = peer.nextBody(Envelope::kEvent);
        if (!envelope || !envelope->event().has_selection_changed())
            return std::nullopt;
        return envelope->event().selection_changed().selection();
    };
    std::string why;
    core->world().setEntitySelected(EntityKey::mesh(dropped), true);
    ASSERT_TRUE(core->sendEvent(SelectionChangedEvent{}, &why)) << why;
    for (TestPeer* peer : {a.get(), b.get()}) {
        const auto selection = nextSelection(*peer);
        ASSERT_TRUE(selection);
        EXPECT_EQ(selection->entities_size(), 1);
    }

    // Destroying the selected mesh empties the selection, and everybody hears of it.
    Envelope destroy;
    destroy.mutable_destroy_entity()->mutable_entity()->set_kind(test::pb::ENTITY_KIND_MESH);
    destroy.mutable_destroy_entity()->mutable_entity()->set_id(3);
    a->send(destroy);
    ASSERT_TRUE(a->sync());
    for (TestPeer* peer : {a.get(), b.get()}) {
        const auto selection = nextSelection(*peer);
        ASSERT_TRUE(selection);
        EXPECT_EQ(selection->entities_size(), 0);
    }

    // Removing a selected vertex does the same; a move of another one does not.
    const VertexId v{2};
    core->world().setVerticesSelected(kept, std::span(&v, 1), true);
    ASSERT_TRUE(core->sendEvent(SelectionChangedEvent{}, &why)) << why;
    for (TestPeer* peer : {a.get(), b.get()}) {
        const auto selection = nextSelection(*peer);
        ASSERT_TRUE(selection);
        ASSERT_EQ(selection->vertices_size(), 1);
    }
    a->send(test::moveVertex(4, 1, 2, 2, 2));
    Envelope remove;
    remove.mutable_graph_diff()->set_mesh(4);
    remove.mutable_graph_diff()->add_removed_vertices(2);
    a->send(remove);
    ASSERT_TRUE(a->sync());
    for (TestPeer* peer : {a.get(), b.get()}) {
        const auto selection = nextSelection(*peer);
        ASSERT_TRUE(selection);
        EXPECT_EQ(selection->vertices_size(), 0);
    }
    // Nothing else was sent: the next selection event is the one asked for here.
    core->world().setEntitySelected(EntityKey::mesh(kept), true);
    ASSERT_TRUE(core->sendEvent(SelectionChangedEvent{}, &why)) << why;
    const auto last = nextSelection(*b);
    ASSERT_TRUE(last);
    EXPECT_EQ(last->entities_size(), 1);
}

TEST_F(ViewerCoreTest, StepCheckpointsRunOnWithoutAnswerer) {
    auto peer = connect("c", 1);
    Envelope step;
    step.mutable_step_checkpoint()->set_checkpoint(4);
    step.mutable_step_checkpoint()->set_wait(true);
    peer->send(step);
    auto event = peer->receiveBody(Envelope::kEvent);
    ASSERT_TRUE(event);
    EXPECT_EQ(event->event().step_permission().checkpoint(), 4u);
    EXPECT_EQ(event->event().step_permission().mode(), test::pb::STEP_MODE_RUN);
}

Envelope stepCheckpoint(std::uint32_t checkpoint, const std::string& phase) {
    Envelope step;
    test::pb::StepCheckpoint* c = step.mutable_step_checkpoint();
    c->set_checkpoint(checkpoint);
    c->set_phase(phase);
    c->set_description("checkpoint " + std::to_string(checkpoint));
    c->set_step_index(checkpoint);
    c->set_wait(true);
    return step;
}

// The checkpoint and mode of the next StepPermission the peer receives.
std::optional<std::pair<std::uint32_t, test::pb::StepMode>> permission(TestPeer& peer) {
    const auto event = peer.receiveBody(Envelope::kEvent);
    if (!event || !event->event().has_step_permission())
        return std::nullopt;
    return std::pair{event->event().step_permission().checkpoint(),
                     event->event().step_permission().mode()};
}

TEST_F(ViewerCoreTest, StepGrantsAnswerTheCheckpointAndNextPhaseAndRunGoOn) {
    host.answersSteps = true;
    auto peer = connect("c", 1);
    const SessionId session{peer->session()};
    using Answer = std::pair<std::uint32_t, test::pb::StepMode>;

    peer->send(stepCheckpoint(1, "sweep"));
    ASSERT_TRUE(peer->sync());
    ASSERT_EQ(core->pendingCheckpoints().size(), 1u);
    EXPECT_EQ(core->pendingCheckpoints().front().phase, "sweep");
    EXPECT_EQ(core->pendingCheckpoints().front().description, "checkpoint 1");
    EXPECT_EQ(host.reachedCheckpoints, std::vector<std::uint32_t>{1});
    std::string why;
    EXPECT_FALSE(core->sendEvent(StepPermissionEvent{session, 7, StepMode::Step}, &why));
    EXPECT_NE(why.find("does not wait"), std::string::npos) << why;

    // STEP answers this checkpoint only: the next one waits again.
    ASSERT_TRUE(core->sendEvent(StepPermissionEvent{session, 1, StepMode::Step}, &why)) << why;
    EXPECT_EQ(permission(*peer), Answer(1, test::pb::STEP_MODE_STEP));
    EXPECT_TRUE(core->pendingCheckpoints().empty());
    peer->send(stepCheckpoint(2, "sweep"));
    ASSERT_TRUE(peer->sync());
    ASSERT_EQ(core->pendingCheckpoints().size(), 1u);

    // NEXT_PHASE: the core steps through the rest of "sweep" and stops at "merge".
    ASSERT_TRUE(core->sendEvent(StepPermissionEvent{session, 2, StepMode::NextPhase}, &why));
    EXPECT_EQ(permission(*peer), Answer(2, test::pb::STEP_MODE_NEXT_PHASE));
    for (std::uint32_t c : {3u, 4u}) {
        peer->send(stepCheckpoint(c, "sweep"));
        EXPECT_EQ(permission(*peer), Answer(c, test::pb::STEP_MODE_STEP));
    }
    peer->send(stepCheckpoint(5, "merge"));
    ASSERT_TRUE(peer->sync());
    ASSERT_EQ(core->pendingCheckpoints().size(), 1u);
    EXPECT_EQ(core->pendingCheckpoints().front().checkpoint, 5u);
    EXPECT_EQ(host.reachedCheckpoints, (std::vector<std::uint32_t>{1, 2, 5}));
    peer->send(stepCheckpoint(6, "sweep"));  // replaces 5; the phase changed again
    ASSERT_TRUE(peer->sync());
    ASSERT_EQ(core->pendingCheckpoints().size(), 1u);
    EXPECT_EQ(core->pendingCheckpoints().front().checkpoint, 6u);

    // RUN: every later checkpoint of the session is answered at once, whatever its phase.
    ASSERT_TRUE(core->sendEvent(StepPermissionEvent{session, 6, StepMode::Run}, &why));
    EXPECT_EQ(permission(*peer), Answer(6, test::pb::STEP_MODE_RUN));
    peer->send(stepCheckpoint(7, "merge"));
    EXPECT_EQ(permission(*peer), Answer(7, test::pb::STEP_MODE_RUN));
    EXPECT_TRUE(core->pendingCheckpoints().empty());

    // A reconnected client is asked again.
    auto again = connect("c", 1, true);
    again->send(stepCheckpoint(1, "merge"));
    ASSERT_TRUE(again->sync());
    ASSERT_EQ(core->pendingCheckpoints().size(), 1u);
    ASSERT_TRUE(core->sendEvent(
        StepPermissionEvent{SessionId{again->session()}, 1, StepMode::Abort}, &why));
    EXPECT_EQ(permission(*again), Answer(1, test::pb::STEP_MODE_ABORT));
}

TEST_F(ViewerCoreTest, WaitingCheckpointsAreOldestFirstAndLeaveWithTheirClient) {
    host.answersSteps = true;
    auto a = connect("a", 1);
    auto b = connect("b", 2);
    b->send(stepCheckpoint(1, "b"));
    ASSERT_TRUE(b->sync());
    a->send(stepCheckpoint(1, "a"));
    ASSERT_TRUE(a->sync());
    ASSERT_EQ(core->pendingCheckpoints().size(), 2u);
    EXPECT_EQ(core->pendingCheckpoints()[0].session, SessionId{b->session()});
    EXPECT_EQ(core->pendingCheckpoints()[1].session, SessionId{a->session()});
    Envelope bye;
    bye.mutable_goodbye();
    b->send(bye);
    ASSERT_TRUE(waitFor([&] { return core->pendingCheckpoints().size() == 1; }));
    EXPECT_EQ(core->pendingCheckpoints()[0].session, SessionId{a->session()});
    EXPECT_EQ(host.disconnected, std::vector<SessionId>{SessionId{b->session()}});

    // A checkpoint that does not wait (the client's own wait timed out, it went on) ends
    // the wait at the older one.
    Envelope passing = stepCheckpoint(2, "a");
    passing.mutable_step_checkpoint()->set_wait(false);
    a->send(passing);
    ASSERT_TRUE(a->sync());
    EXPECT_TRUE(core->pendingCheckpoints().empty());
}

TEST_F(ViewerCoreTest, AnimationsBlendAndBarriersAnswer) {
    auto peer = connect("c", 1);
    peer->send(test::createMesh(1));
    peer->send(test::tetrahedron(1));
    Envelope anim;
    test::pb::Animation* a = anim.mutable_animation();
    a->set_animation(9);
    a->set_duration_secs(1.0);
    test::pb::AnimationTrack* t = a->add_tracks();
    t->set_mesh(1);
    t->set_kind(test::pb::ELEMENT_KIND_VERTEX);
    t->set_property(test::pb::ANIMATED_PROPERTY_POSITION);
    t->add_ids(1);
    for (double c : {3.0, 0.0, 0.0})
        t->add_targets(c);
    peer->send(anim);
    Envelope wait;
    wait.mutable_wait_for_animations()->set_barrier(77);
    peer->send(wait);
    ASSERT_TRUE(peer->sync());
    ASSERT_EQ(core->animations().size(), 1u);
    const MeshGraph& g = core->world().mesh({ClientInstance{1}, 1})->graph();
    const Slot s = g.vertexSlot(VertexId{1});
    const auto t0 = std::chrono::steady_clock::now();
    core->tick(t0 + 500ms);
    EXPECT_GT(g.positions()[3 * s], 1.2);
    EXPECT_LT(g.positions()[3 * s], 3.0);
    core->tick(t0 + 1500ms);
    EXPECT_EQ(g.positions()[3 * s], 3.0);
    EXPECT_TRUE(core->animations().empty());
    auto done = peer->receiveBody(Envelope::kEvent);
    ASSERT_TRUE(done);
    EXPECT_EQ(done->event().animations_done().barrier(), 77u);

    t->set_ids(0, 42);  // no such vertex
    auto error = peer->expectError(anim);
    ASSERT_TRUE(error);
    EXPECT_EQ(error->field(), "animation.tracks[0].ids[0]");
    t->set_ids(0, 1);
    t->add_targets(1.0);
    error = peer->expectError(anim);
    ASSERT_TRUE(error);
    EXPECT_EQ(error->code(), test::pb::ERROR_CODE_COUNT_MISMATCH);
    EXPECT_EQ(error->field(), "animation.tracks[0].targets");
}

TEST_F(ViewerCoreTest, LogMessagesAndVertexEditors) {
    auto peer = connect("c", 1);
    Envelope log;
    log.mutable_log()->set_level(test::pb::LOG_LEVEL_WARNING);
    log.mutable_log()->set_text("100% %s %n verbatim");
    peer->send(log);
    peer->send(test::createMesh(1));
    Envelope editor;
    editor.mutable_enable_vertex_editor()->set_mesh(1);
    editor.mutable_enable_vertex_editor()->set_enabled(true);
    peer->send(editor);
    ASSERT_TRUE(peer->sync());
    EXPECT_TRUE(logContains("100% %s %n verbatim"));
    ASSERT_EQ(core->vertexEditors().size(), 1u);
    std::string why;
    VertexEditedEvent edited{{ClientInstance{1}, 1}, EditReason::Drag, {0}, {1, 2, 3}};
    ASSERT_TRUE(core->sendEvent(edited, &why)) << why;
    auto event = peer->receiveBody(Envelope::kEvent);
    ASSERT_TRUE(event);
    EXPECT_EQ(event->event().vertex_edited().reason(), test::pb::EDIT_REASON_DRAG);
    editor.mutable_enable_vertex_editor()->set_mesh(8);
    auto error = peer->expectError(editor);
    ASSERT_TRUE(error);
    EXPECT_EQ(error->field(), "enable_vertex_editor.mesh");
}

}  // namespace
}  // namespace nb::viewer
