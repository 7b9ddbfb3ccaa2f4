// Round trips of every message family: nb values -> wire -> protobuf (as a viewer reads
// them) -> nb values again where the client has the reverse conversion.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "graph_encoder.h"
#include "message_codec.h"
#include "nubuck/v1/envelope.pb.h"
#include "proto_convert.h"

namespace nb {
namespace {

namespace pb = nubuck::v1;
using namespace std::string_literals;
using namespace detail;

pb::Envelope parse(const std::string& frame) {
    pb::Envelope e;
    EXPECT_TRUE(e.ParseFromString(frame));
    return e;
}

TEST(RoundTrip, StampedHeaderIsSessionAndSeq) {
    pb::Envelope e = parse(stampFrame(300, 1ull << 40, encodeHeartbeat()));
    EXPECT_EQ(e.session(), 300u);
    EXPECT_EQ(e.seq(), 1ull << 40);
    EXPECT_TRUE(e.has_heartbeat());
    pb::Envelope hello = parse(stampFrame(0, 1, encodeHello("n", 5, ClientRole::Client, true)));
    EXPECT_EQ(hello.session(), 0u);
    EXPECT_EQ(hello.hello().protocol_major(), 1u);
    EXPECT_EQ(hello.hello().client_instance(), 5u);
    EXPECT_TRUE(hello.hello().resync());
    EXPECT_EQ(hello.hello().role(), pb::PEER_ROLE_CLIENT);
}

TEST(RoundTrip, MeshAndTextProperties) {
    MeshProperties p;
    p.name = "n";
    p.renderMode = RenderMode::Edges;
    p.shading = ShadingMode::CookTorrance;
    p.transparencyMode = TransparencyMode::Sorted;
    p.opacity = 0.25f;
    p.visible = false;
    p.worldPosition = Vec3{1, 2, 3};
    p.worldScale = Vec3{4, 5, 6};
    p.defaultVertexColor = Color{0.25f, 0.5f, 0.75f, 1};
    p.defaultEdgeWidth = 3;
    p.elementStyle = ElementStyle::Impostors;
    p.hiddenLines = true;
    pb::Envelope e = parse(encodeCreateMesh(9, p));
    EXPECT_EQ(e.create_mesh().mesh(), 9u);
    EXPECT_EQ(e.create_mesh().properties().element_style(), pb::ELEMENT_STYLE_IMPOSTORS);
    EXPECT_TRUE(e.create_mesh().properties().hidden_lines());
    EXPECT_EQ(fromProto(e.create_mesh().properties()), p);
    for (ElementStyle style : {ElementStyle::ViewerDefault, ElementStyle::Lines,
                               ElementStyle::Billboards, ElementStyle::Impostors}) {
        MeshProperties only;
        only.elementStyle = style;
        only.hiddenLines = false;
        EXPECT_EQ(
            fromProto(parse(encodeSetMeshProperties(9, only)).set_mesh_properties().properties()),
            only);
    }
    // Merging keeps what the other does not set and takes what it sets.
    MeshProperties merged = p;
    MeshProperties lines;
    lines.elementStyle = ElementStyle::Lines;
    merged.merge(lines);
    EXPECT_EQ(merged.elementStyle, ElementStyle::Lines);
    EXPECT_EQ(merged.hiddenLines, std::optional<bool>(true));
    MeshProperties empty;
    EXPECT_EQ(
        fromProto(parse(encodeSetMeshProperties(9, empty)).set_mesh_properties().properties()),
        empty);
    TextProperties t{"x", Vec3{1, 1, 1}, Color{}, 2.0f, false};
    EXPECT_EQ(fromProto(parse(encodeCreateText(2, t)).create_text().properties()), t);
}

TEST(RoundTrip, LogTextIsVerbatim) {
    const std::string text = "%s %d %% %n \0 binary"s;
    pb::Envelope e = parse(encodeLog(LogLevel::Warning, text));
    EXPECT_EQ(e.log().text(), text);
    EXPECT_EQ(e.log().level(), pb::LOG_LEVEL_WARNING);
}

TEST(RoundTrip, OperatorAndPanel) {
    OperatorSpec spec{Menu::Vertex, "Merge", "M", OperatorKind::Vertex, "a/b", "merges"};
    pb::Envelope e = parse(encodeRegisterOperator(4, spec));
    EXPECT_EQ(e.register_operator().label(), "Merge");
    EXPECT_EQ(e.register_operator().menu(), pb::MENU_VERTEX);
    EXPECT_EQ(e.register_operator().kind(), pb::OPERATOR_KIND_VERTEX);
    EXPECT_EQ(e.register_operator().submenu(), "a/b");

    Panel panel;
    panel.intSpinBox(WidgetId{1}, "n", 5, 0, 10, 1, true)
        .beginBox(Orientation::Horizontal)
        .comboBox(WidgetId{2}, "c", {"x", "y"}, 1)
        .endBox();
    pb::Envelope d = parse(encodeDefinePanel(4, panel.root()));
    const pb::Widget& root = d.define_panel().root();
    ASSERT_EQ(root.box().children_size(), 2);
    EXPECT_TRUE(root.box().children(0).spin_box().progress_bar());
    EXPECT_FALSE(root.box().children(0).spin_box().decimal());
    EXPECT_EQ(root.box().children(1).box().orientation(), pb::ORIENTATION_HORIZONTAL);
    EXPECT_EQ(root.box().children(1).box().children(0).combo_box().current(), 1u);
    EXPECT_GE(root.box().children(1).id(), 0x80000000u);

    Panel files;
    files.filePath(WidgetId{3}, "File", FileDialogMode::Save, {".obj", ".geom"}, "a.obj");
    ASSERT_TRUE(files.validate().ok());
    const pb::Envelope withPath = parse(encodeDefinePanel(4, files.root()));
    const pb::Widget& path = withPath.define_panel().root().box().children(0);
    ASSERT_TRUE(path.has_file_path());
    EXPECT_EQ(path.text(), "File");
    EXPECT_EQ(path.file_path().path(), "a.obj");
    EXPECT_EQ(path.file_path().mode(), pb::FILE_DIALOG_MODE_SAVE);
    ASSERT_EQ(path.file_path().extensions_size(), 2);
    EXPECT_EQ(path.file_path().extensions(1), ".geom");
}

TEST(RoundTrip, PanelValidation) {
    EXPECT_FALSE(Panel().button(WidgetId{1}, "a").button(WidgetId{1}, "b").validate().ok());
    EXPECT_FALSE(Panel().intSpinBox(WidgetId{1}, "a", 11, 0, 10).validate().ok());
    EXPECT_FALSE(Panel().slider(WidgetId{1}, "a", 0, 1, 0).validate().ok());
    EXPECT_FALSE(Panel().filePath(WidgetId{1}, "f", FileDialogMode::Open, {"obj"}).validate().ok());
    EXPECT_FALSE(
        Panel().filePath(WidgetId{1}, "f", FileDialogMode::Open, {"*.obj"}).validate().ok());
    EXPECT_FALSE(Panel().comboBox(WidgetId{1}, "a", {}, 0).validate().ok());
    EXPECT_FALSE(Panel().comboBox(WidgetId{1}, "a", {"x"}, 1).validate().ok());
    EXPECT_FALSE(Panel().beginBox(Orientation::Vertical).validate().ok());
    EXPECT_THROW(Panel().endBox(), Exception);
    EXPECT_TRUE(Panel().decimalSpinBox(WidgetId{1}, "a", 0.5, 0, 1).validate().ok());
}

TEST(RoundTrip, Animation) {
    std::vector<VertexId> vs{VertexId{1}};
    std::vector<Vec3> targets{{1, 2, 3}};
    pb::Envelope e = parse(encodeAnimation(
        5, Animation().moveVertices(MeshId{2}, vs, targets).velocity(3).untilEvent()));
    const pb::Animation& a = e.animation();
    EXPECT_EQ(a.animation(), 5u);
    ASSERT_EQ(a.tracks_size(), 1);
    EXPECT_EQ(a.tracks(0).property(), pb::ANIMATED_PROPERTY_POSITION);
    EXPECT_EQ(a.tracks(0).targets_size(), 3);
    EXPECT_EQ(a.timing(), pb::TIMING_VELOCITY);
    EXPECT_EQ(a.play_mode(), pb::PLAY_MODE_UNTIL_EVENT);
    std::vector<Vec3> tooMany{{1, 2, 3}, {4, 5, 6}};
    EXPECT_THROW(Animation().moveVertices(MeshId{2}, vs, tooMany), Exception);
}

TEST(RoundTrip, QueriesAndCamera) {
    EXPECT_TRUE(parse(encodeQuery(1, QueryKind::Sync)).query().has_sync());
    EXPECT_TRUE(parse(encodeQuery(2, QueryKind::Snapshot)).query().has_snapshot());
    const EntityRef some[] = {{EntityKind::Mesh, 4, 0}, {EntityKind::Text, 9, 0x77}};
    pb::SnapshotQuery part =
        parse(encodeQuery(2, QueryKind::Snapshot, {}, some)).query().snapshot();
    ASSERT_EQ(part.entities_size(), 2);
    ASSERT_EQ(part.owners_size(), 2);
    EXPECT_EQ(part.entities(0).kind(), pb::ENTITY_KIND_MESH);
    EXPECT_EQ(part.entities(0).id(), 4u);
    EXPECT_EQ(part.owners(0), 0u);
    EXPECT_EQ(part.entities(1).kind(), pb::ENTITY_KIND_TEXT);
    EXPECT_EQ(part.entities(1).id(), 9u);
    EXPECT_EQ(part.owners(1), 0x77u);
    pb::Envelope shot = parse(encodeQuery(3, QueryKind::Screenshot, {640, 480, "/x.png", false}));
    EXPECT_EQ(shot.query().screenshot().width(), 640u);
    EXPECT_EQ(shot.query().screenshot().format(), pb::IMAGE_FORMAT_PNG);
    ScreenshotRequest svg{640, 480, "/x.svg", true, ImageFormat::Svg};
    EXPECT_EQ(parse(encodeQuery(4, QueryKind::Screenshot, svg)).query().screenshot().format(),
              pb::IMAGE_FORMAT_SVG);
    Camera c{{1, 2, 3}, {4, 5, 6}, {0, 1, 0}, 33, true};
    EXPECT_EQ(fromProto(parse(encodeSetCamera(c, false)).set_camera().camera()), c);
    EXPECT_TRUE(parse(encodeSetCamera(c, true)).set_camera().frame_scene());
}

TEST(RoundTrip, EmptyExactTextMeansNoExactValue) {
    pb::GraphDiff diff;
    diff.set_mesh(1);
    auto* block = diff.mutable_added_vertices();
    for (double v : {1.0, 2.0, 3.0, 4.0, 5.0, 6.0})
        block->add_positions(v);
    for (const char* t : {"1/3", "2", "3", "", "", ""})
        block->add_exact()->set_value(t);
    Graph g;
    ASSERT_TRUE(applyGraphDiff(g, diff).ok());
    EXPECT_TRUE(g.hasExactPosition(VertexId{0}));
    EXPECT_FALSE(g.hasExactPosition(VertexId{1}));
    EXPECT_EQ(g.position(VertexId{1}), (Vec3{4, 5, 6}));
    block->mutable_exact(4)->set_value("x");
    Graph h;
    auto bad = applyGraphDiff(h, diff);
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error().field, "graph_diff.added_vertices.exact[3]");
    EXPECT_EQ(h.vertexCount(), 0u);  // all or nothing
}

TEST(RoundTrip, DenseVertexBlocksDecodeLikeListedIds) {
    // A block numbered from first_id above every id takes the one-pass path; the same
    // vertices with their ids listed go one by one. Both must give the same graph, the
    // same pending changes, and the same errors.
    auto blocks = [](std::uint32_t first, std::size_t count) {
        pb::GraphDiff dense, listed;
        dense.mutable_added_vertices()->set_first_id(first);
        for (std::size_t i = 0; i < count; ++i) {
            listed.mutable_added_vertices()->add_ids(first + std::uint32_t(i));
            for (double v : {double(i), 0.5 * double(i), -1.0}) {
                dense.mutable_added_vertices()->add_positions(v);
                listed.mutable_added_vertices()->add_positions(v);
            }
        }
        return std::pair{dense, listed};
    };
    auto [dense, listed] = blocks(5, 100);
    Graph a, b;
    ASSERT_TRUE(applyGraphDiff(a, dense).ok());
    ASSERT_TRUE(applyGraphDiff(b, listed).ok());
    EXPECT_TRUE(a.sameContentAs(b));
    EXPECT_EQ(a.vertexCount(), 100u);
    EXPECT_EQ(a.vertexIdBound(), 105u);
    EXPECT_FALSE(a.contains(VertexId{4}));
    EXPECT_EQ(a.position(VertexId{104}), (Vec3{99, 49.5, -1}));
    EXPECT_EQ(a.pendingChangeCount(), b.pendingChangeCount());
    // A second dense block above the first, and edges and faces on the new vertices.
    auto [more, moreListed] = blocks(105, 3);
    for (pb::GraphDiff* d : {&more, &moreListed}) {
        d->mutable_added_faces()->set_uniform_size(3);
        for (std::uint32_t v : {105u, 106u, 107u})
            d->mutable_added_faces()->add_vertex_ids(v);
    }
    ASSERT_TRUE(applyGraphDiff(a, more).ok());
    ASSERT_TRUE(applyGraphDiff(b, moreListed).ok());
    EXPECT_TRUE(a.sameContentAs(b));
    EXPECT_EQ(a.faceCount(), 1u);
    // Below existing ids a dense block goes one by one, and finds the duplicate.
    auto [clash, clashListed] = blocks(100, 2);
    auto refused = applyGraphDiff(a, clash);
    ASSERT_FALSE(refused.ok());
    EXPECT_EQ(refused.error().code, ErrorCode::DuplicateId);
    EXPECT_EQ(a.vertexCount(), 103u);
    // A NaN is named by its vertex on both paths, and nothing is added.
    auto [bad, badListed] = blocks(0, 4);
    bad.mutable_added_vertices()->set_positions(7, std::nan(""));
    badListed.mutable_added_vertices()->set_positions(7, std::nan(""));
    Graph c, d;
    auto badDense = applyGraphDiff(c, bad);
    auto badOne = applyGraphDiff(d, badListed);
    ASSERT_FALSE(badDense.ok());
    ASSERT_FALSE(badOne.ok());
    EXPECT_EQ(badDense.error().field, badOne.error().field);
    EXPECT_EQ(badDense.error().field, "graph_diff.added_vertices.positions[6]");
    EXPECT_EQ(c.vertexCount(), 0u);
}

TEST(RoundTrip, SvgScreenshotReplyCarriesTheDocument) {
    pb::Envelope e;
    e.set_session(1);
    e.set_seq(1);
    e.mutable_query_reply()->set_query(7);
    e.mutable_query_reply()->mutable_screenshot()->set_width(10);
    e.mutable_query_reply()->mutable_screenshot()->set_svg("<svg/>");
    auto decoded = decodeIncoming(e.SerializeAsString());
    ASSERT_TRUE(decoded.ok()) << decoded.error().message;
    const auto& reply = std::get<QueryReplyMessage>(decoded.value());
    const auto& shot = std::get<Screenshot>(reply.result);
    EXPECT_EQ(shot.svg, "<svg/>");
    EXPECT_TRUE(shot.png.empty());
}

TEST(RoundTrip, EditModeVertexEditorAndTypedMoveOffset) {
    EXPECT_FALSE(
        parse(encodeEnableVertexEditor(3, 0, true, 0)).enable_vertex_editor().edit_mode_only());
    EXPECT_TRUE(parse(encodeEnableVertexEditor(3, 0, true, 0, true))
                    .enable_vertex_editor()
                    .edit_mode_only());

    pb::Envelope e;
    e.set_session(1);
    e.set_seq(1);
    auto* edit = e.mutable_event()->mutable_vertex_edited();
    edit->set_mesh(2);
    edit->set_reason(pb::EDIT_REASON_END_DRAG);
    edit->add_vertex_ids(5);
    for (double v : {1.0, 1.1, 0.0})
        edit->add_positions(v);
    auto decode = [&] { return decodeIncoming(e.SerializeAsString()); };
    // A mouse move: no offset.
    auto mouse = decode();
    ASSERT_TRUE(mouse.ok()) << mouse.error().message;
    EXPECT_FALSE(std::get<VertexEditedEvent>(std::get<EventMessage>(mouse.value())).exactOffset);
    // A typed move: the offset, exactly.
    for (const char* c : {"0", "1/10", "0"})
        edit->add_exact_offset(c);
    auto typed = decode();
    ASSERT_TRUE(typed.ok()) << typed.error().message;
    const auto offset =
        std::get<VertexEditedEvent>(std::get<EventMessage>(typed.value())).exactOffset;
    ASSERT_TRUE(offset);
    EXPECT_EQ(offset->y, Rational(1, 10));
    EXPECT_TRUE(offset->x.isZero());
    // Not three rationals: a protocol error.
    edit->set_exact_offset(1, "a tenth");
    EXPECT_FALSE(decode().ok());
    edit->clear_exact_offset();
    edit->add_exact_offset("1");
    EXPECT_FALSE(decode().ok());
}

TEST(RoundTrip, DecoderRejectsGarbage) {
    auto r = decodeIncoming("\xff\xff\xff garbage");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().code, ErrorCode::Protocol);
    // A client->viewer message coming back is not something a viewer sends.
    EXPECT_FALSE(decodeIncoming(stampFrame(1, 1, encodeLog(LogLevel::Info, "x"))).ok());
}

}  // namespace
}  // namespace nb
