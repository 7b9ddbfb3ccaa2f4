// Picking and the selection tool against the real ViewerCore, with a real DEALER peer as
// the client that owns the meshes: right click selects one mesh, Shift adds and toggles,
// a click on empty space clears, every change reaches the client as SelectionChanged;
// with the client's vertex editor, a click selects a vertex and a drag moves it (world
// and VertexEdited Select / BeginDrag / Drag / EndDrag), restricted to the editor's axes.

#include <gtest/gtest.h>
#include <glm/trigonometric.hpp>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include <thread>

#include "test_peer.h"
#include "viewer/core/viewer_core.h"
#include "viewer/tools/selection_tool.h"
#include "viewer/tools/world_picking.h"
#include "viewer/world/exact_offset.h"

namespace nb::viewer {
namespace {

using namespace std::chrono_literals;
using test::TestPeer;
using test::pb::Envelope;
using tools::PickView;
using tools::SelectionTool;

// Looking down -z at the xy-plane, orthographic, 4 x 4 world units on 400 x 400 pixels:
// the world point (x, y) is drawn at pixel ((x + 2) * 100, (2 - y) * 100).
PickView topView() {
    PickView view;
    view.clipFromWorld = glm::ortho(-2.0f, 2.0f, -2.0f, 2.0f, 0.1f, 20.0f) *
                         glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0), glm::vec3(0, 1, 0));
    view.viewportPx = {400, 400};
    return view;
}

glm::vec2 pixelOf(double x, double y) {
    return {float((x + 2.0) * 100.0), float((2.0 - y) * 100.0)};
}

// Two points (ids 0, 1) at (-1, -1, 0) and (-1.5, -1, 0), no faces.
Envelope points(std::uint32_t mesh) {
    Envelope e;
    auto* d = e.mutable_graph_diff();
    d->set_mesh(mesh);
    d->set_reset(true);
    for (double c : {-1.0, -1.0, 0.0, -1.5, -1.0, 0.0})
        d->mutable_added_vertices()->add_positions(c);
    return e;
}

class SelectionToolTest : public ::testing::Test {
protected:
    void SetUp() override {
        ViewerCoreOptions options;
        options.endpoint = dir.endpoint();
        core = std::make_unique<ViewerCore>(options);
        std::string error;
        ASSERT_TRUE(core->start(&error)) << error;
        peer = std::make_unique<TestPeer>(context, core->endpoint(),
                                          [this] { core->processIncoming(); });
        ASSERT_TRUE(peer->hello("picker", 1));
        peer->send(test::createMesh(1, "tetrahedron"));  // (0,0,0) (1,0,0) (0,1,0) (0,0,1)
        peer->send(test::tetrahedron(1));
        peer->send(test::createMesh(2, "points"));
        peer->send(points(2));
        ASSERT_TRUE(peer->sync());
        tool = std::make_unique<SelectionTool>(*core, picker);
    }

    MeshKey mesh(std::uint32_t id) const { return {ClientInstance{1}, id}; }
    bool selected(std::uint32_t id) const {
        return core->world().isSelected(EntityKey::mesh(mesh(id)));
    }
    // The next SelectionChanged event's mesh ids.
    std::vector<std::uint32_t> nextSelection() {
        std::vector<std::uint32_t> ids;
        for (;;) {
            auto event = peer->receiveBody(Envelope::kEvent, 2000ms);
            if (!event)
                return {99999};
            if (event->event().has_selection_changed()) {
                for (const auto& e : event->event().selection_changed().selection().entities())
                    ids.push_back(e.id());
                return ids;
            }
        }
    }
    std::optional<test::pb::VertexEdited> nextVertexEdit() {
        for (;;) {
            auto event = peer->receiveBody(Envelope::kEvent, 2000ms);
            if (!event)
                return std::nullopt;
            if (event->event().has_vertex_edited())
                return event->event().vertex_edited();
        }
    }
    test::pb::EditReason nextReason() {
        return nextVertexEdit().value_or(test::pb::VertexEdited{}).reason();
    }
    void enableEditor(std::uint32_t axisFlags, std::uint32_t mesh = 1, bool editModeOnly = false) {
        Envelope editor;
        editor.mutable_enable_vertex_editor()->set_mesh(mesh);
        editor.mutable_enable_vertex_editor()->set_enabled(true);
        editor.mutable_enable_vertex_editor()->set_axis_flags(axisFlags);
        editor.mutable_enable_vertex_editor()->set_edit_mode_only(editModeOnly);
        peer->send(editor);
        ASSERT_TRUE(peer->sync());
    }
    glm::dvec3 position(std::uint32_t vertex) const {
        const MeshGraph& g = core->world().mesh(mesh(1))->graph();
        const Slot s = g.vertexSlot(VertexId{vertex});
        return g.position(s);
    }
    std::string exact(std::uint32_t vertex) const {
        const MeshGraph& g = core->world().mesh(mesh(1))->graph();
        return std::string(g.exact(g.vertexSlot(VertexId{vertex})));
    }
    // Selects vertex 1, (1, 0, 0), with the editor and grabs it.
    void grabVertexOne() {
        ASSERT_TRUE(tool->press(topView(), pixelOf(1.0, 0.0), false));
        tool->release();
        ASSERT_TRUE(nextVertexEdit());  // Select
        ASSERT_TRUE(tool->grab(topView(), pixelOf(0.0, 0.0)));
    }

    test::TempDir dir;
    zmq::context_t context;
    std::unique_ptr<ViewerCore> core;
    std::unique_ptr<TestPeer> peer;
    tools::WorldPicker picker;
    std::unique_ptr<SelectionTool> tool;
};

TEST_F(SelectionToolTest, PickFindsFacesPointsAndNothing) {
    const World& world = core->world();
    const auto face = tools::pickWorld(world, topView(), pixelOf(0.3, 0.3));
    ASSERT_TRUE(face);
    EXPECT_EQ(face->mesh, mesh(1));
    EXPECT_FALSE(face->vertex);
    // A corner of the tetrahedron is a drawn vertex: the vertex wins against its faces.
    const auto corner = tools::pickWorld(world, topView(), pixelOf(1.0, 0.0) + glm::vec2(3, -2));
    ASSERT_TRUE(corner);
    EXPECT_EQ(corner->mesh, mesh(1));
    ASSERT_TRUE(corner->vertex);
    EXPECT_EQ(corner->vertex->value, 1u);
    // (0,0,0) and (0,0,1) fall on the same pixel: the one nearer the eye.
    const auto stacked = tools::pickWorld(world, topView(), pixelOf(0.0, 0.0));
    ASSERT_TRUE(stacked && stacked->vertex);
    EXPECT_EQ(stacked->vertex->value, 3u);
    const auto point = tools::pickWorld(world, topView(), pixelOf(-1.5, -1.0));
    ASSERT_TRUE(point && point->vertex);
    EXPECT_EQ(point->mesh, mesh(2));
    EXPECT_EQ(point->vertex->value, 1u);
    EXPECT_FALSE(tools::pickWorld(world, topView(), pixelOf(-1.5, 1.5)));
    EXPECT_FALSE(tools::pickWorld(world, topView(), pixelOf(-1.25, -1.0)));  // 25 px off both
}

TEST_F(SelectionToolTest, HiddenMeshesAreNotPicked) {
    Envelope hide;
    hide.mutable_set_mesh_properties()->set_mesh(1);
    hide.mutable_set_mesh_properties()->mutable_properties()->set_visible(false);
    peer->send(hide);
    ASSERT_TRUE(peer->sync());
    EXPECT_FALSE(tools::pickWorld(core->world(), topView(), pixelOf(0.3, 0.3)));
}

TEST_F(SelectionToolTest, PickerAnswersTheSameQuestionFromMemory) {
    const World& world = core->world();
    tools::WorldPicker shared;
    const auto first = shared.pick(world, topView(), pixelOf(0.3, 0.3));
    ASSERT_TRUE(first);
    EXPECT_EQ(first->mesh, mesh(1));
    EXPECT_EQ(shared.pick(world, topView(), pixelOf(0.3, 0.3))->mesh, mesh(1));
    EXPECT_EQ(shared.passes(), 1u);
    EXPECT_EQ(shared.pick(world, topView(), pixelOf(-1.5, -1.0))->mesh, mesh(2));  // elsewhere
    EXPECT_EQ(shared.passes(), 2u);
    // A change of the world asks again: hidden, the tetrahedron is not picked any more.
    Envelope hide;
    hide.mutable_set_mesh_properties()->set_mesh(1);
    hide.mutable_set_mesh_properties()->mutable_properties()->set_visible(false);
    peer->send(hide);
    ASSERT_TRUE(peer->sync());
    EXPECT_FALSE(shared.pick(world, topView(), pixelOf(0.3, 0.3)));
    EXPECT_EQ(shared.passes(), 3u);
    // The selection tool and the operator input share one picker in the window: a
    // right click that both look at costs one pass.
    const std::uint64_t before = picker.passes();
    EXPECT_TRUE(tool->press(topView(), pixelOf(-1.5, -1.0), false));
    tool->release();
    EXPECT_EQ(picker.passes(), before + 1);
}

TEST_F(SelectionToolTest, RightClickSelectsShiftTogglesEmptyClears) {
    EXPECT_TRUE(tool->press(topView(), pixelOf(0.3, 0.3), false));
    tool->release();
    EXPECT_TRUE(selected(1));
    EXPECT_EQ(nextSelection(), std::vector<std::uint32_t>{1});

    EXPECT_TRUE(tool->press(topView(), pixelOf(-1.0, -1.0), true));
    EXPECT_TRUE(selected(1) && selected(2));
    EXPECT_EQ(nextSelection(), (std::vector<std::uint32_t>{1, 2}));

    EXPECT_TRUE(tool->press(topView(), pixelOf(0.3, 0.3), true));  // Shift again: removes
    EXPECT_FALSE(selected(1));
    EXPECT_TRUE(selected(2));
    EXPECT_EQ(nextSelection(), std::vector<std::uint32_t>{2});

    EXPECT_TRUE(tool->press(topView(), pixelOf(0.3, 0.3), false));  // alone
    EXPECT_TRUE(selected(1));
    EXPECT_FALSE(selected(2));
    EXPECT_EQ(nextSelection(), std::vector<std::uint32_t>{1});
    EXPECT_FALSE(tool->press(topView(), pixelOf(0.3, 0.3), false));  // no change, no event

    EXPECT_TRUE(tool->press(topView(), pixelOf(-1.5, 1.5), false));  // empty space
    EXPECT_TRUE(core->world().selectedEntities().empty());
    EXPECT_EQ(nextSelection(), std::vector<std::uint32_t>{});

    tool->selectMesh(mesh(2), false);  // the outliner
    tool->selectMesh(mesh(1), true);
    EXPECT_TRUE(selected(1) && selected(2));
    EXPECT_EQ(nextSelection(), std::vector<std::uint32_t>{2});
    EXPECT_EQ(nextSelection(), (std::vector<std::uint32_t>{1, 2}));
}

TEST_F(SelectionToolTest, VertexEditorSelectsAndDragsInItsPlane) {
    enableEditor(0b011);  // x and y only
    EXPECT_TRUE(tool->press(topView(), pixelOf(1.0, 0.0), false));
    auto select = nextVertexEdit();
    ASSERT_TRUE(select);
    EXPECT_EQ(select->reason(), test::pb::EDIT_REASON_SELECT);
    ASSERT_EQ(select->vertex_ids_size(), 1);
    EXPECT_EQ(select->vertex_ids(0), 1u);
    EXPECT_FALSE(selected(1));  // a vertex editor's click is not a mesh selection

    EXPECT_TRUE(tool->drag(topView(), pixelOf(1.5, 0.5)));
    EXPECT_TRUE(tool->dragging());
    EXPECT_NEAR(position(1).x, 1.5, 1e-4);
    EXPECT_NEAR(position(1).y, 0.5, 1e-4);
    EXPECT_EQ(position(1).z, 0.0);
    auto begin = nextVertexEdit();
    ASSERT_TRUE(begin);
    EXPECT_EQ(begin->reason(), test::pb::EDIT_REASON_BEGIN_DRAG);
    EXPECT_EQ(begin->positions(0), 1.0);
    auto drag = nextVertexEdit();
    ASSERT_TRUE(drag);
    EXPECT_EQ(drag->reason(), test::pb::EDIT_REASON_DRAG);
    ASSERT_EQ(drag->positions_size(), 3);
    EXPECT_NEAR(drag->positions(0), 1.5, 1e-4);
    EXPECT_NEAR(drag->positions(1), 0.5, 1e-4);
    EXPECT_EQ(drag->positions(2), 0.0);
    tool->release();
    auto end = nextVertexEdit();
    ASSERT_TRUE(end);
    EXPECT_EQ(end->reason(), test::pb::EDIT_REASON_END_DRAG);
    EXPECT_FALSE(tool->dragging());

    // Shift adds a second vertex; dragging then moves both by the same amount.
    EXPECT_TRUE(tool->press(topView(), pixelOf(0.0, 1.0), true));
    select = nextVertexEdit();
    ASSERT_TRUE(select);
    EXPECT_EQ(select->vertex_ids_size(), 2);
    EXPECT_TRUE(tool->drag(topView(), pixelOf(0.0, 0.5)));
    tool->release();
    EXPECT_NEAR(position(1).y, 0.0, 1e-4);
    EXPECT_NEAR(position(2).y, 0.5, 1e-4);
    EXPECT_NEAR(position(1).x, 1.5, 1e-4);
}

TEST_F(SelectionToolTest, GrabMovesTheSelectionAndCancelPutsItBack) {
    EXPECT_FALSE(tool->grab(topView(), pixelOf(0.0, 0.0)));  // no editor: nothing to grab
    enableEditor(0b111);
    EXPECT_FALSE(tool->grab(topView(), pixelOf(0.0, 0.0)));  // nothing selected
    EXPECT_TRUE(tool->press(topView(), pixelOf(1.0, 0.0), false));
    tool->release();
    ASSERT_TRUE(nextVertexEdit());  // Select

    // Grabbed anywhere: the vertex follows the cursor's movement, not its position.
    EXPECT_TRUE(tool->grab(topView(), pixelOf(-1.0, 1.0)));
    EXPECT_TRUE(tool->drag(topView(), pixelOf(-0.5, 0.75)));
    EXPECT_NEAR(position(1).x, 1.5, 1e-4);
    EXPECT_NEAR(position(1).y, -0.25, 1e-4);
    EXPECT_EQ(nextReason(), test::pb::EDIT_REASON_BEGIN_DRAG);
    EXPECT_EQ(nextReason(), test::pb::EDIT_REASON_DRAG);
    tool->release();  // kept
    EXPECT_EQ(nextReason(), test::pb::EDIT_REASON_END_DRAG);
    EXPECT_NEAR(position(1).x, 1.5, 1e-4);

    // Cancelled: back at the start, and the client hears it.
    EXPECT_TRUE(tool->grab(topView(), pixelOf(0.0, 0.0)));
    EXPECT_TRUE(tool->drag(topView(), pixelOf(0.5, 0.5)));
    EXPECT_NEAR(position(1).x, 2.0, 1e-4);
    EXPECT_TRUE(tool->cancel());
    EXPECT_NEAR(position(1).x, 1.5, 1e-4);
    EXPECT_NEAR(position(1).y, -0.25, 1e-4);
    EXPECT_EQ(nextReason(), test::pb::EDIT_REASON_BEGIN_DRAG);
    EXPECT_EQ(nextReason(), test::pb::EDIT_REASON_DRAG);
    const auto back = nextVertexEdit();
    ASSERT_TRUE(back);
    EXPECT_EQ(back->reason(), test::pb::EDIT_REASON_DRAG);
    EXPECT_NEAR(back->positions(0), 1.5, 1e-4);
    const auto end = nextVertexEdit();
    ASSERT_TRUE(end);
    EXPECT_EQ(end->reason(), test::pb::EDIT_REASON_END_DRAG);
    EXPECT_NEAR(end->positions(0), 1.5, 1e-4);
    EXPECT_FALSE(tool->cancel());  // nothing left to cancel
}

TEST_F(SelectionToolTest, DragWithoutEditorOrOffVertexMovesNothing) {
    EXPECT_TRUE(tool->press(topView(), pixelOf(1.0, 0.0), false));  // selects the mesh
    EXPECT_TRUE(selected(1));
    EXPECT_FALSE(tool->drag(topView(), pixelOf(1.5, 0.5)));
    EXPECT_EQ(position(1), glm::dvec3(1, 0, 0));
    tool->release();
    enableEditor(0);
    tool->press(topView(), pixelOf(0.3, 0.3), false);  // a face, not a vertex
    EXPECT_FALSE(tool->drag(topView(), pixelOf(1.5, 0.5)));
    EXPECT_EQ(position(1), glm::dvec3(1, 0, 0));
}

TEST_F(SelectionToolTest, EditorVerticesAreFoundBehindOtherMeshes) {
    // A triangle at z = 1 in front of the points at z = 0.
    Envelope cover;
    auto* d = cover.mutable_graph_diff();
    d->set_mesh(3);
    d->set_reset(true);
    for (double c : {-2.0, -2.0, 1.0, 0.0, -2.0, 1.0, -2.0, 0.0, 1.0})
        d->mutable_added_vertices()->add_positions(c);
    d->mutable_added_faces()->set_uniform_size(3);
    for (std::uint32_t v : {0u, 1u, 2u})
        d->mutable_added_faces()->add_vertex_ids(v);
    peer->send(test::createMesh(3, "cover"));
    peer->send(cover);
    ASSERT_TRUE(peer->sync());
    const auto front = tools::pickWorld(core->world(), topView(), pixelOf(-1.0, -1.0));
    ASSERT_TRUE(front);
    EXPECT_EQ(front->mesh, mesh(3));

    enableEditor(0, 2);
    EXPECT_TRUE(tool->press(topView(), pixelOf(-1.0, -1.0), false));
    const auto select = nextVertexEdit();
    ASSERT_TRUE(select);
    EXPECT_EQ(select->mesh(), 2u);
    ASSERT_EQ(select->vertex_ids_size(), 1);
    EXPECT_EQ(select->vertex_ids(0), 0u);
    EXPECT_FALSE(selected(3));
}

// The next SelectionChanged event's vertices: (mesh, ids in selection order) per mesh.
std::vector<std::pair<std::uint32_t, std::vector<std::uint32_t>>> selectedVertices(
    const test::pb::Selection& selection) {
    std::vector<std::pair<std::uint32_t, std::vector<std::uint32_t>>> out;
    for (const auto& v : selection.vertices())
        out.push_back({v.mesh(), {v.vertex_ids().begin(), v.vertex_ids().end()}});
    return out;
}

TEST_F(SelectionToolTest, EditModeSelectsVerticesOfTheSelectedMeshesInOrder) {
    using Vertices = std::vector<std::pair<std::uint32_t, std::vector<std::uint32_t>>>;
    auto nextVertices = [this]() -> Vertices {
        for (;;) {
            auto event = peer->receiveBody(Envelope::kEvent, 2000ms);
            if (!event)
                return {{99999, {}}};
            if (event->event().has_selection_changed())
                return selectedVertices(event->event().selection_changed().selection());
        }
    };
    // Object mode: the click on a corner selects the mesh, no vertex.
    EXPECT_TRUE(tool->press(topView(), pixelOf(1.0, 0.0), false));
    EXPECT_EQ(nextSelection(), std::vector<std::uint32_t>{1});
    EXPECT_TRUE(core->world().selection().vertices.empty());

    EXPECT_FALSE(tool->setMode(SelectionTool::Mode::Edit));
    // No vertex editor on this mesh: the vertex is selected all the same, the mesh stays.
    EXPECT_TRUE(tool->press(topView(), pixelOf(1.0, 0.0), false));
    EXPECT_EQ(nextVertices(), (Vertices{{1, {1}}}));
    EXPECT_TRUE(selected(1));
    // Shift adds (0, 1, 0), listed after the first; the points mesh is not selected, so
    // its vertices are not picked.
    EXPECT_TRUE(tool->press(topView(), pixelOf(0.0, 1.0), true));
    EXPECT_EQ(nextVertices(), (Vertices{{1, {1, 2}}}));
    EXPECT_FALSE(tool->press(topView(), pixelOf(-1.0, -1.0), true));
    // Shift again on the first removes it; the Selection query agrees with the event.
    EXPECT_TRUE(tool->press(topView(), pixelOf(1.0, 0.0), true));
    EXPECT_EQ(nextVertices(), (Vertices{{1, {2}}}));
    EXPECT_TRUE(tool->press(topView(), pixelOf(1.0, 0.0), true));
    EXPECT_EQ(nextVertices(), (Vertices{{1, {2, 1}}}));
    ASSERT_EQ(core->world().selection().vertices.size(), 1u);
    EXPECT_EQ(core->world().selection().vertices[0].vertices, (std::vector<VertexId>{{2}, {1}}));
    // Nothing under the cursor: the vertices go, the mesh stays selected.
    EXPECT_TRUE(tool->press(topView(), pixelOf(1.8, -1.8), false));
    EXPECT_EQ(nextVertices(), Vertices{});
    EXPECT_TRUE(selected(1));
    // Leaving edit mode clears vertices of meshes without an editor.
    EXPECT_TRUE(tool->press(topView(), pixelOf(0.0, 1.0), false));
    EXPECT_EQ(nextVertices(), (Vertices{{1, {2}}}));
    EXPECT_TRUE(tool->setMode(SelectionTool::Mode::Object));
    EXPECT_EQ(nextVertices(), Vertices{});
    EXPECT_TRUE(core->world().selection().vertices.empty());
    // Back in object mode a click selects meshes again.
    EXPECT_TRUE(tool->press(topView(), pixelOf(-1.0, -1.0), false));
    EXPECT_EQ(nextSelection(), std::vector<std::uint32_t>{2});
}

TEST_F(SelectionToolTest, SelectAllAndNoneInObjectAndEditMode) {
    // Object mode: every mesh, then none.
    EXPECT_TRUE(tool->selectAll());
    EXPECT_EQ(nextSelection(), (std::vector<std::uint32_t>{1, 2}));
    EXPECT_TRUE(selected(1) && selected(2));
    EXPECT_TRUE(tool->selectNone());
    EXPECT_EQ(nextSelection(), std::vector<std::uint32_t>{});
    EXPECT_FALSE(tool->selectNone());  // nothing left to clear
    // Edit mode: every vertex of the selected meshes only; None keeps the meshes.
    tool->selectMesh(mesh(1), false);
    EXPECT_EQ(nextSelection(), std::vector<std::uint32_t>{1});
    tool->setMode(SelectionTool::Mode::Edit);
    EXPECT_TRUE(tool->selectAll());
    const Selection all = core->world().selection();
    ASSERT_EQ(all.vertices.size(), 1u);
    EXPECT_EQ(all.vertices[0].mesh, mesh(1));
    EXPECT_EQ(all.vertices[0].vertices.size(), core->world().mesh(mesh(1))->graph().vertexCount());
    EXPECT_TRUE(tool->selectNone());
    EXPECT_TRUE(core->world().selection().vertices.empty());
    EXPECT_TRUE(selected(1));
    EXPECT_FALSE(selected(2));
}

TEST_F(SelectionToolTest, TypedMoveAlongAnAxisIsExactAndTheClientHearsTheOffset) {
    enableEditor(0b111);
    grabVertexOne();
    EXPECT_FALSE(tool->typeCharacter('x'));  // not part of a number
    tool->constrainToAxis(topView(), 1);
    EXPECT_EQ(tool->constrainedAxis(), 1);
    EXPECT_FALSE(tool->typeCharacter('-'));  // "-" is no number yet: nothing moves
    EXPECT_TRUE(tool->typeCharacter('0'));
    EXPECT_TRUE(tool->typeCharacter('.'));
    EXPECT_TRUE(tool->typeCharacter('1'));
    EXPECT_EQ(tool->typedText(), "-0.1");
    // Mouse moves do not undo a typed move.
    EXPECT_FALSE(tool->drag(topView(), pixelOf(1.5, 1.5)));
    EXPECT_EQ(position(1), glm::dvec3(1.0, -0.1, 0.0));
    EXPECT_EQ(exact(1), "1\n-1/10\n0");
    tool->release();
    std::optional<test::pb::VertexEdited> end;
    while ((end = nextVertexEdit()) && end->reason() != test::pb::EDIT_REASON_END_DRAG) {
    }
    ASSERT_TRUE(end);
    ASSERT_EQ(end->exact_offset_size(), 3);
    EXPECT_EQ(end->exact_offset(0), "0");
    EXPECT_EQ(end->exact_offset(1), "-1/10");
    EXPECT_EQ(end->exact_offset(2), "0");
    EXPECT_DOUBLE_EQ(end->positions(1), -0.1);
}

TEST_F(SelectionToolTest, ErasedTypedMoveGoesBackAndCancelRestoresTheExactStart) {
    enableEditor(0b111);
    grabVertexOne();
    EXPECT_TRUE(tool->typeCharacter('2'));  // no axis chosen: along x
    EXPECT_EQ(position(1), glm::dvec3(3.0, 0.0, 0.0));
    EXPECT_EQ(exact(1), "3\n0\n0");
    EXPECT_TRUE(tool->typeCharacter('\b'));
    EXPECT_EQ(position(1), glm::dvec3(1.0, 0.0, 0.0));
    EXPECT_TRUE(tool->typeCharacter('5'));
    EXPECT_TRUE(tool->cancel());
    EXPECT_EQ(position(1), glm::dvec3(1.0, 0.0, 0.0));
}

TEST_F(SelectionToolTest, AxisConstraintAndSnapping) {
    enableEditor(0b111);
    grabVertexOne();
    // Constrained to x: the cursor's y movement is dropped.
    tool->constrainToAxis(topView(), 0);
    EXPECT_TRUE(tool->drag(topView(), pixelOf(0.53, 0.4)));
    EXPECT_NEAR(position(1).x, 1.53, 1e-4);
    EXPECT_DOUBLE_EQ(position(1).y, 0.0);
    // Ctrl: steps of 0.1 world units.
    EXPECT_TRUE(tool->drag(topView(), pixelOf(0.53, 0.4), true));
    EXPECT_DOUBLE_EQ(position(1).x, 1.0 + 5 * SelectionTool::kSnapStep);
    // X again frees the axis.
    tool->constrainToAxis(topView(), 0);
    EXPECT_EQ(tool->constrainedAxis(), -1);
    EXPECT_TRUE(tool->drag(topView(), pixelOf(0.5, 0.5), true));
    EXPECT_NEAR(position(1).y, 0.5, 1e-9);
}

TEST_F(SelectionToolTest, ScaleAboutTheCentreFollowsTheCursorAndATypedFactorIsExact) {
    enableEditor(0b111);
    // Vertices 1 (1, 0, 0) and 2 (0, 1, 0): their centre is (1/2, 1/2, 0).
    ASSERT_TRUE(tool->press(topView(), pixelOf(1.0, 0.0), false));
    tool->release();
    ASSERT_TRUE(tool->press(topView(), pixelOf(0.0, 1.0), true));
    tool->release();
    tool->setMoveKind(SelectionTool::MoveKind::Scale);
    // Grabbed 0.5 from the centre, pulled to 1.0 from it: twice as far apart.
    ASSERT_TRUE(tool->grab(topView(), pixelOf(1.0, 0.5)));
    EXPECT_TRUE(tool->drag(topView(), pixelOf(1.5, 0.5)));
    // (Rays pass through pixel centres: the factor is 2 within a pixel's worth.)
    EXPECT_NEAR(position(1).x, 1.5, 0.02);
    EXPECT_NEAR(position(1).y, -0.5, 0.02);
    EXPECT_NEAR(position(2).x, -0.5, 0.02);
    // Typed: a factor of 0.5 along x only, exactly about the exact centre.
    tool->constrainToAxis(topView(), 0);
    EXPECT_FALSE(tool->typeCharacter('.'));  // no number yet
    EXPECT_TRUE(tool->typeCharacter('5'));
    EXPECT_EQ(exact(1), "3/4\n0\n0");
    EXPECT_EQ(exact(2), "1/4\n1\n0");
    tool->release();
    std::optional<test::pb::VertexEdited> end;
    while ((end = nextVertexEdit()) && end->reason() != test::pb::EDIT_REASON_END_DRAG) {
    }
    ASSERT_TRUE(end);
    EXPECT_EQ(end->exact_offset_size(), 0);  // a scale is no offset
    EXPECT_DOUBLE_EQ(end->positions(0), 0.75);
}

TEST_F(SelectionToolTest, RotateAboutTheCentreFollowsTheCursorsAngleAndQuarterTurnsAreExact) {
    enableEditor(0b111);
    // Vertices 1 (1, 0, 0) and 2 (0, 1, 0): their centre is (1/2, 1/2, 0).
    ASSERT_TRUE(tool->press(topView(), pixelOf(1.0, 0.0), false));
    tool->release();
    ASSERT_TRUE(tool->press(topView(), pixelOf(0.0, 1.0), true));
    tool->release();
    tool->setMoveKind(SelectionTool::MoveKind::Rotate);
    // Grabbed right of the centre, the cursor goes round to above it: a quarter turn
    // counter-clockwise on screen, about +z (toward the viewer of the top view).
    ASSERT_TRUE(tool->grab(topView(), pixelOf(1.0, 0.5)));
    EXPECT_TRUE(tool->drag(topView(), pixelOf(0.5, 1.0)));
    EXPECT_NEAR(position(1).x, 1.0, 1e-4);
    EXPECT_NEAR(position(1).y, 1.0, 1e-4);
    EXPECT_NEAR(position(2).x, 0.0, 1e-4);
    EXPECT_NEAR(position(2).y, 0.0, 1e-4);
    EXPECT_DOUBLE_EQ(position(1).z, 0.0);
    // Ctrl: steps of 15 degrees; 80 degrees round to 75.
    const double a = glm::radians(80.0);
    EXPECT_TRUE(
        tool->drag(topView(), pixelOf(0.5 + 0.5 * std::cos(a), 0.5 + 0.5 * std::sin(a)), true));
    const double snapped = glm::radians(75.0);
    EXPECT_NEAR(position(1).x, 0.5 + 0.5 * std::cos(snapped) + 0.5 * std::sin(snapped), 1e-6);
    EXPECT_NEAR(position(1).y, 0.5 + 0.5 * std::sin(snapped) - 0.5 * std::cos(snapped), 1e-6);
    // Typed: 90 degrees about z (no axis chosen), exactly about the exact centre.
    EXPECT_TRUE(tool->typeCharacter('9'));
    EXPECT_TRUE(tool->typeCharacter('0'));
    EXPECT_EQ(exact(1), "1\n1\n0");
    EXPECT_EQ(exact(2), "0\n0\n0");
    // About x instead: (y, z) turns to (-z, y) about the centre.
    EXPECT_TRUE(tool->constrainToAxis(topView(), 0));
    EXPECT_EQ(exact(1), "1\n1/2\n-1/2");
    EXPECT_EQ(exact(2), "0\n1/2\n1/2");
    // 45 degrees is no quarter turn: turned in floating point.
    EXPECT_TRUE(tool->typeCharacter('\b'));
    EXPECT_TRUE(tool->typeCharacter('\b'));
    EXPECT_TRUE(tool->typeCharacter('4'));
    EXPECT_TRUE(tool->typeCharacter('5'));
    EXPECT_NEAR(position(1).y, 0.5 - 0.5 * std::sqrt(0.5), 1e-12);
    EXPECT_NEAR(position(1).z, -0.5 * std::sqrt(0.5), 1e-12);
    EXPECT_NEAR(position(1).x, 1.0, 1e-12);
    tool->release();
    std::optional<test::pb::VertexEdited> end;
    while ((end = nextVertexEdit()) && end->reason() != test::pb::EDIT_REASON_END_DRAG) {
    }
    ASSERT_TRUE(end);
    EXPECT_EQ(end->exact_offset_size(), 0);  // a rotation is no offset
}

TEST_F(SelectionToolTest, RotateWithATwoAxisEditorTurnsInItsPlane) {
    enableEditor(0b011);  // x and y only: a free rotation turns about z whatever the view
    ASSERT_TRUE(tool->press(topView(), pixelOf(1.0, 0.0), false));
    tool->release();
    tool->setMoveKind(SelectionTool::MoveKind::Rotate);
    ASSERT_TRUE(tool->grab(topView(), pixelOf(1.5, 0.0)));
    // One vertex is its own centre: it stays where it is.
    EXPECT_TRUE(tool->drag(topView(), pixelOf(1.0, 0.5)));
    EXPECT_NEAR(position(1).x, 1.0, 1e-9);
    EXPECT_NEAR(position(1).y, 0.0, 1e-9);
    // About x the editor's z would change: refused.
    tool->constrainToAxis(topView(), 0);
    EXPECT_FALSE(tool->typeCharacter('9'));
    tool->cancel();
}

TEST_F(SelectionToolTest, PlaceCenterPutsTheSelectionsCentreExactlyWhereTyped) {
    // Nothing selected: nothing to place, and the reason.
    enableEditor(0b011);
    std::string why;
    EXPECT_FALSE(tool->grabCenterText().has_value());
    EXPECT_FALSE(tool->placeCenter(0, *ExactOffset::fromDecimal("2"), &why));
    EXPECT_NE(why.find("no vertices"), std::string::npos) << why;
    // Vertices 1 (1, 0, 0) and 2 (0, 1, 0): their centre is (1/2, 1/2, 0).
    ASSERT_TRUE(tool->press(topView(), pixelOf(1.0, 0.0), false));
    tool->release();
    ASSERT_TRUE(tool->press(topView(), pixelOf(0.0, 1.0), true));
    tool->release();
    const auto center = tool->grabCenterText();
    ASSERT_TRUE(center.has_value());
    EXPECT_EQ((*center)[0], "1/2");
    EXPECT_EQ((*center)[1], "1/2");
    EXPECT_EQ((*center)[2], "0");
    while (nextVertexEdit()) {
    }
    EXPECT_TRUE(tool->placeCenter(0, *ExactOffset::fromDecimal("2"), &why)) << why;
    EXPECT_EQ(exact(1), "5/2\n0\n0");
    EXPECT_EQ(exact(2), "3/2\n1\n0");
    EXPECT_EQ((*tool->grabCenterText())[0], "2");
    EXPECT_FALSE(tool->hasDrag());  // a whole drag, ended
    // The client heard the drag end with the exact offset along x.
    std::optional<test::pb::VertexEdited> end;
    while ((end = nextVertexEdit()) && end->reason() != test::pb::EDIT_REASON_END_DRAG) {
    }
    ASSERT_TRUE(end);
    ASSERT_EQ(end->exact_offset_size(), 3);
    EXPECT_EQ(end->exact_offset(0), "3/2");
    EXPECT_EQ(end->exact_offset(1), "0");
    // The editor moves x and y only: z is refused with the reason.
    EXPECT_FALSE(tool->placeCenter(2, *ExactOffset::fromDecimal("1"), &why));
    EXPECT_NE(why.find("axis"), std::string::npos) << why;
    EXPECT_EQ(exact(1), "5/2\n0\n0");
}

TEST_F(SelectionToolTest, EditModeOnlyEditorSelectsTheMeshInObjectModeAndDragsInEditMode) {
    enableEditor(0, 1, true);
    // Object mode: a click on a corner selects the mesh; there is nothing to grab.
    EXPECT_TRUE(tool->press(topView(), pixelOf(1.0, 0.0), false));
    EXPECT_EQ(nextSelection(), std::vector<std::uint32_t>{1});
    EXPECT_TRUE(core->world().selection().vertices.empty());
    EXPECT_FALSE(tool->grab(topView(), pixelOf(0.0, 0.0)));

    // Edit mode: the click selects the corner and a drag from it moves it.
    tool->setMode(SelectionTool::Mode::Edit);
    EXPECT_TRUE(tool->press(topView(), pixelOf(1.0, 0.0), false));
    ASSERT_EQ(core->world().selection().vertices.size(), 1u);
    EXPECT_TRUE(tool->drag(topView(), pixelOf(1.0, 0.5)));
    EXPECT_NEAR(position(1).y, 0.5, 1e-4);
    tool->release();
    EXPECT_TRUE(tool->grab(topView(), pixelOf(0.0, 0.0)));
    tool->release();
    // Leaving edit mode clears its vertex selection like any mesh's.
    EXPECT_TRUE(tool->setMode(SelectionTool::Mode::Object));
    EXPECT_TRUE(core->world().selection().vertices.empty());
}

}  // namespace
}  // namespace nb::viewer
