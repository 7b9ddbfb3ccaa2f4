// Golden wire files: one per message family, so any change of the encoding fails here.
// After reviewing an intended change, regenerate with
//     NUBUCK_UPDATE_GOLDEN=1 ./build/dev/bin/nbclient_unit_tests --gtest_filter='Golden*'
// (see tests/client/golden/README.md).
#include <google/protobuf/text_format.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "message_codec.h"
#include "nb/testing.h"
#include "nubuck/v1/envelope.pb.h"
#include "test_meshes.h"

namespace nb {
namespace {

namespace pb = nubuck::v1;
using namespace detail;

constexpr std::uint32_t kSession = 7;

std::string goldenPath(const std::string& family, const char* ext) {
    return std::string(NB_GOLDEN_DIR) + "/" + family + ext;
}

// .frames: each frame as a 4-byte little-endian length and its bytes.
std::string packFrames(const std::vector<std::string>& frames) {
    std::string out;
    for (const auto& f : frames) {
        auto n = static_cast<std::uint32_t>(f.size());
        for (int i = 0; i < 4; ++i)
            out.push_back(static_cast<char>((n >> (8 * i)) & 0xff));
        out += f;
    }
    return out;
}

std::vector<std::string> unpackFrames(const std::string& data) {
    std::vector<std::string> frames;
    std::size_t at = 0;
    while (at + 4 <= data.size()) {
        std::uint32_t n = 0;
        for (int i = 0; i < 4; ++i)
            n |= static_cast<std::uint32_t>(static_cast<unsigned char>(data[at + i])) << (8 * i);
        at += 4;
        frames.push_back(data.substr(at, n));
        at += n;
    }
    return frames;
}

// .txt: the frames in protobuf text format, for reviewing a change.
std::string describeFrames(const std::vector<std::string>& frames) {
    std::string out;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        pb::Envelope e;
        EXPECT_TRUE(e.ParseFromString(frames[i]));
        std::string text;
        google::protobuf::TextFormat::PrintToString(e, &text);
        out += "# frame " + std::to_string(i) + ", " + std::to_string(frames[i].size()) +
               " bytes\n" + text;
    }
    return out;
}

std::string readFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// Compares `frames` with the golden files of `family` (or writes them when updating).
void checkGolden(const std::string& family, const std::vector<std::string>& frames) {
    std::string packed = packFrames(frames);
    std::string text = describeFrames(frames);
    if (const char* update = std::getenv("NUBUCK_UPDATE_GOLDEN"); update && *update == '1') {
        std::ofstream(goldenPath(family, ".frames"), std::ios::binary) << packed;
        std::ofstream(goldenPath(family, ".txt"), std::ios::binary) << text;
        return;
    }
    std::string golden = readFile(goldenPath(family, ".frames"));
    ASSERT_FALSE(golden.empty()) << "missing golden file " << goldenPath(family, ".frames");
    auto goldenFrames = unpackFrames(golden);
    ASSERT_EQ(goldenFrames.size(), frames.size()) << family;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        EXPECT_EQ(goldenFrames[i], frames[i])
            << family << " frame " << i << " differs from the golden file";
    }
    EXPECT_EQ(readFile(goldenPath(family, ".txt")), text) << family;
}

std::vector<std::string> stamp(const std::vector<std::string>& bodies) {
    std::vector<std::string> frames;
    std::uint64_t seq = 0;
    for (const auto& b : bodies)
        frames.push_back(stampFrame(kSession, ++seq, b));
    return frames;
}

// --- client -> viewer -----------------------------------------------------------------

TEST(Golden, Handshake) {
    std::vector<std::string> frames = {
        stampFrame(0, 1,
                   encodeHello("golden-client", 0x0123456789abcdefull, ClientRole::Client, false)),
        stampFrame(0, 1, encodeHello("golden-host", 42, ClientRole::OperatorHost, true)),
        stampFrame(kSession, 2, encodeHeartbeat()),
        stampFrame(kSession, 3, encodeGoodbye("done")),
    };
    checkGolden("handshake", frames);
}

MeshProperties fullProperties() {
    MeshProperties p;
    p.name = "hull";
    p.renderMode = RenderMode::Vertices | RenderMode::Faces;
    p.shading = ShadingMode::BlinnPhong;
    p.transparencyMode = TransparencyMode::DepthPeeling;
    p.opacity = 0.5f;
    p.visible = true;
    p.worldPosition = Vec3{1, -2, 3.25};
    p.worldScale = Vec3{2, 2, 0.5};
    p.defaultVertexColor = Color{1, 0, 0, 1};
    p.defaultEdgeColor = Color{0, 1, 0, 1};
    p.defaultFaceColor = Color{0, 0, 1, 0.25f};
    p.defaultVertexSize = 4;
    p.defaultEdgeWidth = 1.5f;
    return p;
}

TEST(Golden, Entities) {
    MeshProperties partial;
    partial.visible = false;
    partial.renderMode = RenderMode::None;
    TextProperties text{"label \xe2\x9c\x93", Vec3{0, 1, 0}, Color{0.5f, 0.5f, 0.5f, 1}, 0.25f,
                        true};
    TextProperties move;
    move.worldPosition = Vec3{4, 5, 6};
    checkGolden("entities",
                stamp({encodeCreateMesh(1, fullProperties()), encodeCreateMesh(2, {}),
                       encodeSetMeshProperties(1, partial), encodeCreateText(1, text),
                       encodeSetTextProperties(1, move), encodeApplyTransformation(1),
                       encodeDestroy(EntityKind::Mesh, 2), encodeDestroy(EntityKind::Text, 1)}));
}

TEST(Golden, Graph) {
    Graph g;
    g.addVertex(ExactPoint3{Rational(1, 3), Rational(0), Rational(-5, 2)});
    g.addVertex(ExactPoint3{Rational(1), Rational(2), Rational(3)});
    g.addVertex(ExactPoint3{Rational(0), Rational(1, 7), Rational(0)});
    g.addVertex(Vec3{0.5, 0.5, 2});
    g.addFace({VertexId{0}, VertexId{1}, VertexId{2}});
    g.addFace({VertexId{0}, VertexId{2}, VertexId{3}});
    g.addFace({VertexId{0}, VertexId{3}, VertexId{1}});
    g.addVertex(Vec3{2, 2, 2});
    g.addEdge(VertexId{4}, VertexId{3});
    g.setColor(VertexId{1}, Color{1, 0.5f, 0, 1});
    g.setSize(EdgeId{0}, 2);
    g.setLabel(FaceId{1}, "f1");
    g.setMasked(EdgeId{2}, true);
    testing::MeshUpdateEncoder encoder(MeshId{4}, kSession);
    std::vector<std::string> frames = encoder.update(g).value();
    g.setPosition(VertexId{3}, Vec3{0, 0, 9});
    g.setColor(FaceId{0}, Color{0, 0, 0, 1});
    g.setVisible(VertexId{2}, false);
    g.removeFace(FaceId{2});
    for (auto& f : encoder.update(g).value())
        frames.push_back(f);
    g.setPosition(VertexId{0}, ExactPoint3{Rational(2, 3), Rational(1), Rational(1)});
    for (auto& f : encoder.update(g).value())
        frames.push_back(f);
    checkGolden("graph", frames);
}

TEST(Golden, Log) {
    checkGolden("log", stamp({encodeLog(LogLevel::Info, "100% done, %s %d %n stays verbatim"),
                              encodeLog(LogLevel::Debug, "d"), encodeLog(LogLevel::Warning, "w"),
                              encodeLog(LogLevel::Error, "multi\nline")}));
}

TEST(Golden, Operators) {
    OperatorSpec spec{Menu::Algorithm,         "Convex Hull", "Ctrl+H",
                      OperatorKind::Algorithm, "Hulls/3D",    "Gift wrapping"};
    OperatorSpec generator{Menu::Scene, "Random Points", "", OperatorKind::Generator, "", ""};
    checkGolden(
        "operators",
        stamp({encodeRegisterOperator(1, spec), encodeRegisterOperator(2, generator),
               encodeOperatorFinished(1, false, ""),
               encodeOperatorFinished(2, true, "no mesh selected"), encodeUnregisterOperator(2)}));
}

Panel fullPanel() {
    Panel panel;
    panel.button(WidgetId{1}, "Run")
        .tooltip("runs it")
        .checkbox(WidgetId{2}, "Show hull", true)
        .beginBox(Orientation::Horizontal)
        .intSpinBox(WidgetId{3}, "Points", 100, 3, 100000, 10, true)
        .decimalSpinBox(WidgetId{4}, "Radius", 1.5, 0.1, 10.0, 0.05, 3)
        .endBox()
        .beginBox(Orientation::Vertical)
        .slider(WidgetId{5}, "Speed", 50, 0, 100, 5, Orientation::Horizontal)
        .comboBox(WidgetId{6}, "Shape", {"box", "sphere", "ball"}, 1)
        .label(WidgetId{7}, "hello")
        .disabled()
        .endBox();
    return panel;
}

TEST(Golden, Panels) {
    WidgetUpdate number{3.0, std::nullopt, 0.0, 10.0, {}};
    WidgetUpdate items{std::uint32_t{0}, true, std::nullopt, std::nullopt, {"a", "b"}};
    WidgetUpdate text{std::string("step 3 of 9"), std::nullopt, std::nullopt, std::nullopt, {}};
    ASSERT_TRUE(fullPanel().validate().ok());
    checkGolden("panels",
                stamp({encodeDefinePanel(1, fullPanel().root()), encodeUpdateWidget(1, 4, number),
                       encodeUpdateWidget(1, 6, items), encodeUpdateWidget(1, 7, text),
                       encodeUpdateWidget(1, 2, WidgetUpdate{false, {}, {}, {}, {}})}));
}

TEST(Golden, Editing) {
    checkGolden("editing", stamp({encodeEnableVertexEditor(3, 0, true, 0),
                                  encodeEnableVertexEditor(3, 0xfeedull, true, 5),
                                  encodeEnableVertexEditor(3, 0, false, 0)}));
}

Animation fullAnimation() {
    std::vector<VertexId> vs{VertexId{0}, VertexId{2}};
    std::vector<Vec3> targets{{1, 2, 3}, {4, 5, 6}};
    std::vector<EdgeId> es{EdgeId{1}};
    std::vector<Color> colors{Color{1, 0, 0, 1}};
    std::vector<FaceId> fs{FaceId{0}};
    std::vector<float> sizes{3.0f};
    Animation a;
    a.moveVertices(MeshId{1}, vs, targets)
        .blendColors(MeshId{1}, es, colors)
        .blendColors(MeshId{1}, fs, colors)
        .blendSizes(MeshId{1}, std::span<const VertexId>(vs.data(), 1), sizes)
        .velocity(2.5)
        .playFor(4);
    return a;
}

TEST(Golden, Animations) {
    std::vector<AnimationId> ids{AnimationId{1}, AnimationId{2}};
    Animation loop;
    loop.acceleration(9.81).untilEvent();
    checkGolden("animations",
                stamp({encodeAnimation(1, fullAnimation()), encodeAnimation(2, loop),
                       encodeAnimation(3, Animation().fixedTime(0.5)), encodeStopAnimation(2),
                       encodeWaitForAnimations(1, ids), encodeWaitForAnimations(2, {})}));
}

TEST(Golden, Stepping) {
    checkGolden("stepping",
                stamp({encodeStepCheckpoint(1, {"merge", "wrap the two hulls", 3}, true),
                       encodeStepCheckpoint(2, {"", "", 0}, false)}));
}

TEST(Golden, Queries) {
    ScreenshotRequest shot{1920, 1080, "/tmp/shot.png", true};
    Camera camera{{1, 2, 3}, {0, 0, 0}, {0, 0, 1}, 60, true};
    checkGolden("queries",
                stamp({encodeQuery(1, QueryKind::Selection), encodeQuery(2, QueryKind::Snapshot),
                       encodeQuery(3, QueryKind::WorldHash), encodeQuery(4, QueryKind::Camera),
                       encodeQuery(5, QueryKind::Sync), encodeQuery(6, QueryKind::Screenshot, shot),
                       encodeSetCamera(camera, false), encodeSetCamera(Camera{}, true)}));
}

// --- viewer -> client: goldens pin the bytes a viewer sends; decoding them must give
// the expected nb values.

std::string envelopeBytes(pb::Envelope e, std::uint64_t seq) {
    e.set_session(kSession);
    e.set_seq(seq);
    return e.SerializeAsString();
}

TEST(Golden, ViewerHandshake) {
    pb::Envelope welcome;
    welcome.mutable_welcome()->set_session(kSession);
    welcome.mutable_welcome()->set_protocol_major(1);
    welcome.mutable_welcome()->set_viewer_name("nubuck");
    welcome.mutable_welcome()->mutable_limits()->set_max_frame_bytes(64u << 20);
    welcome.mutable_welcome()->mutable_limits()->set_heartbeat_interval_ms(1000);
    welcome.mutable_welcome()->mutable_limits()->set_heartbeat_timeout_ms(3000);
    pb::Envelope refused;
    refused.mutable_refused()->set_reason("client speaks 2.0, viewer speaks 1.0");
    refused.mutable_refused()->set_protocol_major(1);
    pb::Envelope error;
    error.mutable_error()->set_offending_seq(12);
    error.mutable_error()->set_code(pb::ERROR_CODE_UNKNOWN_ID);
    error.mutable_error()->set_field("graph_diff.added_faces.vertex_ids[7]");
    error.mutable_error()->set_message("vertex 12 does not exist in mesh 3");
    pb::Envelope noHandshake;
    noHandshake.mutable_error()->set_code(pb::ERROR_CODE_NO_HANDSHAKE);
    pb::Envelope beat;
    beat.mutable_heartbeat();
    std::vector<std::string> frames = {envelopeBytes(welcome, 1), envelopeBytes(refused, 1),
                                       envelopeBytes(error, 2), envelopeBytes(noHandshake, 3),
                                       envelopeBytes(beat, 4)};
    checkGolden("viewer_handshake", frames);
    auto golden = unpackFrames(readFile(goldenPath("viewer_handshake", ".frames")));
    ASSERT_EQ(golden.size(), 5u);
    auto w = decodeIncoming(golden[0]);
    ASSERT_TRUE(w.ok());
    EXPECT_EQ(std::get<WelcomeMessage>(w.value()).session, kSession);
    EXPECT_EQ(std::get<WelcomeMessage>(w.value()).maxFrameBytes, 64u << 20);
    EXPECT_EQ(std::get<RefusedMessage>(decodeIncoming(golden[1]).value()).protocolMajor, 1u);
    auto e = std::get<ViewerErrorMessage>(decodeIncoming(golden[2]).value());
    EXPECT_EQ(e.error.code, ErrorCode::UnknownId);
    EXPECT_EQ(e.error.offendingSeq, 12u);
    EXPECT_EQ(e.error.field, "graph_diff.added_faces.vertex_ids[7]");
    EXPECT_FALSE(e.noHandshake);
    EXPECT_TRUE(std::get<ViewerErrorMessage>(decodeIncoming(golden[3]).value()).noHandshake);
    EXPECT_TRUE(std::holds_alternative<HeartbeatMessage>(decodeIncoming(golden[4]).value()));
}

TEST(Golden, Events) {
    std::vector<pb::Envelope> events(9);
    events[0].mutable_event()->mutable_operator_invoked()->set_op(3);
    events[1].mutable_event()->mutable_operator_finish()->set_op(3);
    auto* w = events[2].mutable_event()->mutable_widget();
    w->set_op(3);
    w->set_widget(4);
    w->mutable_value()->set_number(2.5);
    auto* m = events[3].mutable_event()->mutable_mouse();
    m->set_action(pb::MOUSE_ACTION_PRESS);
    m->set_button(pb::MOUSE_BUTTON_RIGHT);
    m->set_modifiers(pb::MODIFIER_BIT_SHIFT);
    m->set_x(10);
    m->set_y(20);
    m->mutable_ray_direction()->set_z(-1);
    m->mutable_picked()->set_kind(pb::ENTITY_KIND_MESH);
    m->mutable_picked()->set_id(2);
    m->set_picked_vertex(17);
    auto* k = events[4].mutable_event()->mutable_key();
    k->set_action(pb::KEY_ACTION_PRESS);
    k->set_key(0x41);
    k->set_text("a");
    auto* sel = events[5].mutable_event()->mutable_selection_changed()->mutable_selection();
    sel->add_entities()->set_kind(pb::ENTITY_KIND_MESH);
    sel->mutable_entities(0)->set_id(2);
    sel->add_owners(0);
    auto* sv = sel->add_vertices();
    sv->set_mesh(2);
    sv->add_vertex_ids(5);
    sv->add_vertex_ids(6);
    auto* edit = events[6].mutable_event()->mutable_vertex_edited();
    edit->set_mesh(2);
    edit->set_reason(pb::EDIT_REASON_DRAG);
    edit->add_vertex_ids(5);
    for (double v : {1.0, 2.0, 3.0})
        edit->add_positions(v);
    events[7].mutable_event()->mutable_animations_done()->set_barrier(9);
    events[8].mutable_event()->mutable_step_permission()->set_checkpoint(4);
    events[8].mutable_event()->mutable_step_permission()->set_mode(pb::STEP_MODE_NEXT_PHASE);
    std::vector<std::string> frames;
    for (std::size_t i = 0; i < events.size(); ++i)
        frames.push_back(envelopeBytes(events[i], i + 1));
    checkGolden("events", frames);

    auto golden = unpackFrames(readFile(goldenPath("events", ".frames")));
    ASSERT_EQ(golden.size(), 9u);
    auto event = [&](std::size_t i) {
        return std::get<EventMessage>(decodeIncoming(golden[i]).value());
    };
    EXPECT_EQ(std::get<OperatorInvokedEvent>(event(0)).op, OperatorId{3});
    EXPECT_EQ(std::get<OperatorFinishRequestEvent>(event(1)).op, OperatorId{3});
    auto we = std::get<WidgetEvent>(event(2));
    EXPECT_EQ(we.widget, WidgetId{4});
    EXPECT_EQ(std::get<double>(we.value), 2.5);
    auto me = std::get<MouseEvent>(event(3));
    EXPECT_EQ(me.action, MouseAction::Press);
    EXPECT_EQ(me.button, MouseButton::Right);
    EXPECT_EQ(me.modifiers, kShift);
    EXPECT_EQ(me.rayDirection.z, -1);
    ASSERT_TRUE(me.picked.has_value());
    EXPECT_EQ(me.picked->id, 2u);
    EXPECT_EQ(me.pickedVertex, VertexId{17});
    EXPECT_EQ(std::get<KeyEvent>(event(4)).text, "a");
    auto se = std::get<SelectionChangedEvent>(event(5));
    ASSERT_EQ(se.selection.entities.size(), 1u);
    ASSERT_EQ(se.selection.vertices.size(), 1u);
    EXPECT_EQ(se.selection.vertices[0].vertices.size(), 2u);
    auto ve = std::get<VertexEditedEvent>(event(6));
    EXPECT_EQ(ve.reason, EditReason::Drag);
    EXPECT_EQ(ve.positions.at(0), (Vec3{1, 2, 3}));
    EXPECT_EQ(std::get<AnimationsDoneEvent>(event(7)).barrier, BarrierId{9});
    EXPECT_EQ(std::get<StepPermissionEvent>(event(8)).mode, StepMode::NextPhase);
}

TEST(Golden, QueryReplies) {
    std::vector<pb::Envelope> replies(6);
    replies[0].mutable_query_reply()->set_query(1);
    replies[0].mutable_query_reply()->mutable_selection()->add_entities()->set_kind(
        pb::ENTITY_KIND_TEXT);
    replies[1].mutable_query_reply()->set_query(2);
    {
        Graph g;
        g.addVertex(ExactPoint3{Rational(1, 3), Rational(2), Rational(0)});
        g.addVertex(ExactPoint3{Rational(1), Rational(0), Rational(0)});
        g.addVertex(ExactPoint3{Rational(0), Rational(1), Rational(0)});
        g.addFace({VertexId{0}, VertexId{1}, VertexId{2}});
        testing::MeshUpdateEncoder encoder(MeshId{2}, kSession);
        pb::Envelope chunk;
        chunk.ParseFromString(encoder.update(g).value().at(0));
        auto* snap = replies[1].mutable_query_reply()->mutable_snapshot();
        auto* mesh = snap->add_meshes();
        mesh->set_mesh(2);
        mesh->set_owner(0x77);
        mesh->mutable_properties()->set_name("tri");
        *mesh->mutable_graph() = chunk.graph_diff();
        mesh->set_owner_connected(false);
        snap->set_world_hash(0xabcdef);
    }
    replies[2].mutable_query_reply()->set_query(3);
    replies[2].mutable_query_reply()->mutable_world_hash()->set_hash(0x1122334455667788ull);
    replies[2].mutable_query_reply()->mutable_world_hash()->set_entity_count(3);
    replies[3].mutable_query_reply()->set_query(4);
    replies[3].mutable_query_reply()->mutable_camera()->set_fov_y_degrees(30);
    replies[4].mutable_query_reply()->set_query(5);
    replies[4].mutable_query_reply()->set_synced_seq(99);
    replies[5].mutable_query_reply()->set_query(6);
    replies[5].mutable_query_reply()->mutable_screenshot()->set_width(2);
    replies[5].mutable_query_reply()->mutable_screenshot()->set_png(std::string("\x89PNG", 4));
    std::vector<std::string> frames;
    for (std::size_t i = 0; i < replies.size(); ++i)
        frames.push_back(envelopeBytes(replies[i], i + 1));
    checkGolden("query_replies", frames);

    auto golden = unpackFrames(readFile(goldenPath("query_replies", ".frames")));
    ASSERT_EQ(golden.size(), 6u);
    auto reply = [&](std::size_t i) {
        return std::get<QueryReplyMessage>(decodeIncoming(golden[i]).value());
    };
    EXPECT_EQ(std::get<Selection>(reply(0).result).entities.at(0).kind, EntityKind::Text);
    auto snapshot = std::get<Snapshot>(reply(1).result);
    ASSERT_EQ(snapshot.meshes.size(), 1u);
    EXPECT_EQ(snapshot.meshes[0].owner, 0x77u);
    EXPECT_FALSE(snapshot.meshes[0].ownerConnected);
    EXPECT_EQ(snapshot.meshes[0].properties.name, "tri");
    EXPECT_EQ(snapshot.meshes[0].graph.faceCount(), 1u);
    EXPECT_EQ(snapshot.meshes[0].graph.exactPosition(VertexId{0})->x.text(), "1/3");
    EXPECT_EQ(std::get<WorldHash>(reply(2).result).entityCount, 3u);
    EXPECT_EQ(std::get<Camera>(reply(3).result).fovYDegrees, 30);
    EXPECT_EQ(std::get<std::uint64_t>(reply(4).result), 99u);
    EXPECT_EQ(std::get<Screenshot>(reply(5).result).png.size(), 4u);
}

}  // namespace
}  // namespace nb
