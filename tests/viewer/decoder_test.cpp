// The decoder through the fuzz entry: field paths of session bodies and enums, and
// seeds for the fuzzer (mutated valid frames never crash and never half-apply).

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "test_peer.h"
#include "viewer/net/fuzz_entry.h"

namespace nb::viewer {
namespace {

using test::pb::Envelope;

std::vector<std::uint8_t> bytesOf(const Envelope& e) {
    const std::string s = e.SerializeAsString();
    return {s.begin(), s.end()};
}

CommandResult process(World& world, const Envelope& e) {
    const auto bytes = bytesOf(e);
    return net::processFrame(bytes, world);
}

struct FieldCase {
    const char* name;
    Envelope (*make)();
    ErrorCode code;
    const char* field;
};

void PrintTo(const FieldCase& c, std::ostream* os) {
    *os << c.name;
}

// Moves of the vertices first_id, first_id + 1, ...: a dense block without ids.
Envelope denseMoves(std::uint32_t firstId, std::size_t coordinates) {
    Envelope e;
    test::pb::GraphDiff* d = e.mutable_graph_diff();
    d->set_mesh(1);
    d->mutable_moved_vertices()->set_first_id(firstId);
    for (std::size_t i = 0; i < coordinates; ++i)
        d->mutable_moved_vertices()->add_positions(0.25 * double(i));
    return e;
}

const FieldCase kFieldCases[] = {
    {"dense moves not triples", [] { return denseMoves(0, 4); }, ErrorCode::CountMismatch,
     "graph_diff.moved_vertices.positions"},
    {"dense moves overflow", [] { return denseMoves(0xFFFFFFFFu, 6); }, ErrorCode::OutOfRange,
     "graph_diff.moved_vertices.first_id"},
    {"dense moves with ids",
     [] {
         Envelope e = denseMoves(3, 3);
         e.mutable_graph_diff()->mutable_moved_vertices()->add_ids(1);
         return e;
     },
     ErrorCode::Malformed, "graph_diff.moved_vertices.first_id"},
    {"colour kind",
     [] {
         Envelope e = test::tetrahedron(1);
         e.mutable_graph_diff()->add_colors()->set_kind(test::pb::ElementKind(9));
         return e;
     },
     ErrorCode::OutOfRange, "graph_diff.colors[0].kind"},
    {"destroy kind",
     [] {
         Envelope e;
         e.mutable_destroy_entity()->mutable_entity()->set_id(1);
         return e;
     },
     ErrorCode::OutOfRange, "destroy_entity.entity.kind"},
    {"widget without kind",
     [] {
         Envelope e;
         e.mutable_define_panel()->mutable_root()->set_id(1);
         return e;
     },
     ErrorCode::Malformed, "define_panel.root"},
    {"slider range",
     [] {
         Envelope e;
         test::pb::Widget* w = e.mutable_define_panel()->mutable_root();
         w->mutable_slider()->set_minimum(5);
         w->mutable_slider()->set_maximum(1);
         return e;
     },
     ErrorCode::OutOfRange, "define_panel.root.slider.minimum"},
    {"file dialog mode",
     [] {
         Envelope e;
         test::pb::Widget* w = e.mutable_define_panel()->mutable_root();
         w->mutable_file_path()->set_mode(test::pb::FileDialogMode(7));
         return e;
     },
     ErrorCode::OutOfRange, "define_panel.root.file_path.mode"},
    {"screenshot nowhere",
     [] {
         Envelope e;
         e.mutable_query()->mutable_screenshot()->set_width(10);
         return e;
     },
     ErrorCode::OutOfRange, "query.screenshot.path"},
    {"screenshot format",
     [] {
         Envelope e;
         e.mutable_query()->mutable_screenshot()->set_return_png(true);
         e.mutable_query()->mutable_screenshot()->set_format(test::pb::ImageFormat(9));
         return e;
     },
     ErrorCode::OutOfRange, "query.screenshot.format"},
    {"snapshot owners",
     [] {
         Envelope e;
         e.mutable_query()->mutable_snapshot()->add_entities()->set_kind(
             test::pb::ENTITY_KIND_MESH);
         e.mutable_query()->mutable_snapshot()->add_owners(1);
         e.mutable_query()->mutable_snapshot()->add_owners(2);
         return e;
     },
     ErrorCode::CountMismatch, "query.snapshot.owners"},
    {"animation timing",
     [] {
         Envelope e;
         e.mutable_animation()->set_timing(test::pb::TIMING_VELOCITY);
         return e;
     },
     ErrorCode::OutOfRange, "animation.velocity"},
    {"animation target",
     [] {
         Envelope e;
         test::pb::AnimationTrack* t = e.mutable_animation()->add_tracks();
         t->set_kind(test::pb::ELEMENT_KIND_VERTEX);
         t->set_property(test::pb::ANIMATED_PROPERTY_COLOR);
         t->add_ids(1);
         for (double c : {0.0, 0.5, 2.0, 1.0})
             t->add_targets(c);
         return e;
     },
     ErrorCode::OutOfRange, "animation.tracks[0].targets[2]"},
    {"log level",
     [] {
         Envelope e;
         e.mutable_log()->set_level(test::pb::LogLevel(12));
         return e;
     },
     ErrorCode::OutOfRange, "log.level"},
    {"operator label",
     [] {
         Envelope e;
         e.mutable_register_operator()->set_op(1);
         return e;
     },
     ErrorCode::OutOfRange, "register_operator.label"},
    {"camera",
     [] {
         Envelope e;
         e.mutable_set_camera()->mutable_camera()->mutable_up();
         e.mutable_set_camera()->mutable_camera()->mutable_eye()->set_z(1);
         return e;
     },
     ErrorCode::OutOfRange, "set_camera.camera.up"},
    {"editor axes",
     [] {
         Envelope e;
         e.mutable_enable_vertex_editor()->set_axis_flags(8);
         return e;
     },
     ErrorCode::OutOfRange, "enable_vertex_editor.axis_flags"},
    {"shading",
     [] {
         Envelope e = test::createMesh(1);
         e.mutable_create_mesh()->mutable_properties()->set_shading(test::pb::ShadingMode(40));
         return e;
     },
     ErrorCode::OutOfRange, "create_mesh.properties.shading"},
    {"element style",
     [] {
         Envelope e = test::createMesh(1);
         e.mutable_create_mesh()->mutable_properties()->set_element_style(
             test::pb::ElementStyle(4));
         return e;
     },
     ErrorCode::OutOfRange, "create_mesh.properties.element_style"},
    {"negative element style",
     [] {
         Envelope e = test::createMesh(1);
         e.mutable_create_mesh()->mutable_properties()->set_element_style(
             test::pb::ElementStyle(-1));
         return e;
     },
     ErrorCode::OutOfRange, "create_mesh.properties.element_style"},
    {"default edge width",
     [] {
         Envelope e = test::createMesh(1);
         e.mutable_create_mesh()->mutable_properties()->set_default_edge_width(-2.0f);
         return e;
     },
     ErrorCode::OutOfRange, "create_mesh.properties.default_edge_width"},
    {"default vertex size",
     [] {
         Envelope e = test::createMesh(1);
         e.mutable_create_mesh()->mutable_properties()->set_default_vertex_size(
             std::numeric_limits<float>::infinity());
         return e;
     },
     ErrorCode::NotFinite, "create_mesh.properties.default_vertex_size"},
};

class DecoderFieldTest : public ::testing::TestWithParam<FieldCase> {};

TEST_P(DecoderFieldTest, NamesTheField) {
    World world;
    const CommandResult result = process(world, GetParam().make());
    ASSERT_TRUE(result);
    EXPECT_EQ(result->code, GetParam().code) << result->message;
    EXPECT_EQ(result->field, GetParam().field) << result->message;
    EXPECT_EQ(world.entityCount(), 0u);
}

INSTANTIATE_TEST_SUITE_P(Cases, DecoderFieldTest, ::testing::ValuesIn(kFieldCases),
                         [](const auto& testInfo) {
                             std::string name = testInfo.param.name;
                             std::replace(name.begin(), name.end(), ' ', '_');
                             return name;
                         });

TEST(DecoderTest, ElementStyleAndHiddenLinesReachTheMeshOrNothingChanges) {
    World world;
    ASSERT_FALSE(process(world, test::createMesh(1)));
    const Mesh* mesh = world.mesh({ClientInstance{1}, 1});
    ASSERT_NE(mesh, nullptr);
    EXPECT_EQ(mesh->properties().elementStyle, ElementStyle::Default);
    EXPECT_FALSE(mesh->properties().hiddenLines);

    Envelope set;
    set.mutable_set_mesh_properties()->set_mesh(1);
    test::pb::MeshProperties* p = set.mutable_set_mesh_properties()->mutable_properties();
    p->set_element_style(test::pb::ELEMENT_STYLE_IMPOSTORS);
    p->set_hidden_lines(true);
    ASSERT_FALSE(process(world, set));
    EXPECT_EQ(mesh->properties().elementStyle, ElementStyle::Impostors);
    EXPECT_TRUE(mesh->properties().hiddenLines);

    // A bad style in the same message as a good flag: neither applies.
    p->set_element_style(test::pb::ElementStyle(17));
    p->set_hidden_lines(false);
    const CommandResult bad = process(world, set);
    ASSERT_TRUE(bad);
    EXPECT_EQ(bad->code, ErrorCode::OutOfRange);
    EXPECT_EQ(bad->field, "set_mesh_properties.properties.element_style") << bad->message;
    EXPECT_NE(bad->message.find("17"), std::string::npos) << bad->message;
    EXPECT_EQ(mesh->properties().elementStyle, ElementStyle::Impostors);
    EXPECT_TRUE(mesh->properties().hiddenLines);
}

TEST(DecoderTest, BadEdgeWidthsLeaveTheGraphAsItWas) {
    World world;
    ASSERT_FALSE(process(world, test::createMesh(1)));
    for (float width : {-1.0f, std::numeric_limits<float>::quiet_NaN()}) {
        Envelope e = test::tetrahedron(1);
        test::pb::SizeAttribute* s = e.mutable_graph_diff()->add_sizes();
        s->set_kind(test::pb::ELEMENT_KIND_EDGE);
        s->add_ids(0);
        s->add_values(width);
        const CommandResult result = process(world, e);
        ASSERT_TRUE(result);
        EXPECT_EQ(result->code, std::isnan(width) ? ErrorCode::NotFinite : ErrorCode::OutOfRange);
        EXPECT_EQ(result->field, "graph_diff.sizes[0].values[0]") << result->message;
        const Mesh* mesh = world.mesh({ClientInstance{1}, 1});
        ASSERT_NE(mesh, nullptr);
        EXPECT_EQ(mesh->graph().vertexCount(), 0u);
        EXPECT_EQ(mesh->graph().edgeCount(), 0u);
    }
    Envelope good = test::tetrahedron(1);
    test::pb::SizeAttribute* s = good.mutable_graph_diff()->add_sizes();
    s->set_kind(test::pb::ELEMENT_KIND_EDGE);
    s->add_ids(0);
    s->add_values(6.0f);
    ASSERT_FALSE(process(world, good));
    const MeshGraph& graph = world.mesh({ClientInstance{1}, 1})->graph();
    EXPECT_EQ(graph.edgeSizes()[graph.edgeSlot(EdgeId{0})], 6.0f);
}

TEST(DecoderTest, AppliesValidFrames) {
    World world;
    EXPECT_FALSE(process(world, test::createMesh(1)));
    EXPECT_FALSE(process(world, test::tetrahedron(1)));
    EXPECT_FALSE(process(world, test::moveVertex(1, 2, 0, 5, 0)));
    const Mesh* mesh = world.mesh({ClientInstance{1}, 1});
    ASSERT_NE(mesh, nullptr);
    EXPECT_EQ(mesh->graph().faceCount(), 4u);
    EXPECT_EQ(mesh->graph().positions()[3 * mesh->graph().vertexSlot(VertexId{2}) + 1], 5.0);
}

TEST(DecoderTest, DenseMovesMoveTheirRunOrNothing) {
    World world;
    ASSERT_FALSE(process(world, test::createMesh(1)));
    ASSERT_FALSE(process(world, test::tetrahedron(1)));
    const MeshGraph& graph = world.mesh({ClientInstance{1}, 1})->graph();
    ASSERT_FALSE(process(world, denseMoves(1, 6)));  // vertices 1 and 2
    EXPECT_EQ(graph.position(graph.vertexSlot(VertexId{1})), glm::dvec3(0.0, 0.25, 0.5));
    EXPECT_EQ(graph.position(graph.vertexSlot(VertexId{2})), glm::dvec3(0.75, 1.0, 1.25));
    EXPECT_EQ(graph.position(graph.vertexSlot(VertexId{0})), glm::dvec3(0.0, 0.0, 0.0));

    // Vertices 3 and 4: the tetrahedron has no vertex 4, so neither moves.
    const CommandResult unknown = process(world, denseMoves(3, 6));
    ASSERT_TRUE(unknown);
    EXPECT_EQ(unknown->code, ErrorCode::UnknownId);
    EXPECT_EQ(unknown->field, "graph_diff.moved_vertices.ids[1]") << unknown->message;
    EXPECT_EQ(graph.position(graph.vertexSlot(VertexId{3})), glm::dvec3(0.0, 0.0, 1.0));
}

// Seeds for the fuzzer: valid frames with random byte flips, truncations and insertions.
// Each must be rejected or applied, never crash, and a rejected one must not change the
// world (processFrameForFuzzing aborts otherwise).
TEST(DecoderTest, MutatedFramesNeverCrash) {
    std::vector<std::vector<std::uint8_t>> seeds;
    seeds.push_back(bytesOf(test::createMesh(1, "seed")));
    seeds.push_back(bytesOf(test::tetrahedron(1)));
    seeds.push_back(bytesOf(test::moveVertex(1, 0, 1, 2, 3)));
    seeds.push_back(bytesOf(denseMoves(1, 9)));
    Envelope attrs = test::tetrahedron(1, 0, 0, 10);
    attrs.mutable_graph_diff()->set_reset(false);
    attrs.mutable_graph_diff()->add_removed_vertices(3);
    test::pb::ColorAttribute* c = attrs.mutable_graph_diff()->add_colors();
    c->set_kind(test::pb::ELEMENT_KIND_FACE);
    c->add_ids(0);
    c->add_rgba(0xFF00FFFF);
    seeds.push_back(bytesOf(attrs));
    Envelope panel;
    test::pb::Widget* root = panel.mutable_define_panel()->mutable_root();
    root->mutable_box()->add_children()->mutable_combo_box()->add_items("a");
    seeds.push_back(bytesOf(panel));
    std::mt19937 random(1234);
    for (const auto& seed : seeds)
        net::processFrameForFuzzing(seed);
    for (int i = 0; i < 3000; ++i) {
        std::vector<std::uint8_t> frame = seeds[random() % seeds.size()];
        const int edits = 1 + int(random() % 4);
        for (int k = 0; k < edits && !frame.empty(); ++k) {
            const std::size_t at = random() % frame.size();
            switch (random() % 4) {
                case 0:
                    frame[at] = std::uint8_t(random());
                    break;
                case 1:
                    frame[at] ^= std::uint8_t(1u << (random() % 8));
                    break;
                case 2:
                    frame.resize(at);
                    break;
                case 3:
                    frame.insert(frame.begin() + std::ptrdiff_t(at), std::uint8_t(random()));
                    break;
            }
        }
        net::processFrameForFuzzing(frame);
    }
    SUCCEED();
}

}  // namespace
}  // namespace nb::viewer
