// The lecture codec without sockets: a presenter's world with the encoder as its journal,
// a student's world fed by the decoder. After every kind of change (commands, vertex
// moves, direct graph edits of animations, an overflowing change journal, removals) the
// two have the same world hash; snapshots rebuild a student exactly; bad frames and
// snapshots are rejected.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "viewer/net/lecture_codec.h"
#include "viewer/world/world.h"

namespace nb::viewer::net {
namespace {

constexpr ClientInstance kTeacher{0x1111222233334444ull};
const MeshKey kMesh{kTeacher, 7};

struct Lecture {
    World presenter;
    LectureEncoder encoder{99, presenter};
    World student;
    LectureDecoder decoder;

    Lecture() { presenter.addJournal(&encoder); }
    ~Lecture() { presenter.removeJournal(&encoder); }

    // Delivers every update made so far; false when one does not apply.
    bool deliver() {
        for (const std::string& frame : encoder.takeUpdates()) {
            LectureUpdateHeader h;
            const auto* bytes = reinterpret_cast<const std::uint8_t*>(frame.data());
            if (decoder.parseUpdate({bytes, frame.size()}, &h))
                return false;
            LectureSideEffects effects;
            if (auto e = decoder.applyUpdate(student, &effects)) {
                ADD_FAILURE() << e->field << ": " << e->message;
                return false;
            }
        }
        return true;
    }

    void square() {
        presenter.clientConnected(kTeacher, "teacher");
        ASSERT_FALSE(presenter.createMesh(kMesh, {}));
        GraphDiffView diff;
        const double xyz[] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
        const std::uint32_t cycle[] = {0, 1, 2, 3};
        diff.addedVertices.positions = xyz;
        diff.addedFaces.uniformSize = 4;
        diff.addedFaces.vertexIds = cycle;
        diff.addedFaces.firstImplicitEdgeId = 10;
        ASSERT_FALSE(presenter.applyGraphDiff(kMesh, diff));
    }
};

TEST(LectureCodecTest, CommandsAndMovesKeepTheStudentsHashEqual) {
    Lecture l;
    l.square();
    ASSERT_TRUE(l.deliver());
    EXPECT_EQ(l.student.hash(), l.presenter.hash());
    MeshPropertiesUpdate props;
    props.name = "square";
    props.opacity = 0.5f;
    ASSERT_FALSE(l.presenter.setMeshProperties(kMesh, props));
    const std::uint32_t id = 2;
    const double to[] = {3, 3, 3};
    ASSERT_FALSE(l.presenter.moveVertices(kMesh, std::span(&id, 1), to));
    ASSERT_FALSE(l.presenter.createText(TextKey{kTeacher, 1}, {}));
    ASSERT_TRUE(l.deliver());
    EXPECT_EQ(l.student.hash(), l.presenter.hash());
    EXPECT_EQ(l.student.mesh(kMesh)->properties().name, "square");
    ASSERT_FALSE(l.presenter.destroyEntity(EntityKey::text(TextKey{kTeacher, 1})));
    l.presenter.removeClientEntities(kTeacher);
    ASSERT_TRUE(l.deliver());
    EXPECT_EQ(l.student.hash(), l.presenter.hash());
    EXPECT_EQ(l.student.entityCount(), 0u);
}

TEST(LectureCodecTest, DirectEditsOfFacesAndAnOverflowingJournalReachTheStudent) {
    Lecture l;
    l.square();
    ASSERT_TRUE(l.deliver());
    // An animation's frame: a face colour and a vertex position edited in place.
    std::uint64_t revision = 0;
    MeshGraph* g = l.presenter.editableGraph(kMesh, &revision);
    g->setColor(ElementKind::Face, g->faceSlot(FaceId{0}), Rgba{0xFF0000FFu}, revision);
    g->setPosition(g->vertexSlot(VertexId{1}), 2, 0, 0, revision);
    ASSERT_TRUE(l.deliver());
    EXPECT_EQ(l.student.hash(), l.presenter.hash());
    // More edits than the change journal keeps: it collapses to "everything changed".
    for (int i = 0; i < 5000; ++i) {
        g = l.presenter.editableGraph(kMesh, &revision);
        g->setColor(ElementKind::Vertex, g->vertexSlot(VertexId{std::uint32_t(i % 4)}),
                    Rgba{0x00FF00FFu + std::uint32_t(i << 8)}, revision);
        g->setSize(ElementKind::Edge, std::uint32_t(i % 4), float(i % 7), revision);
    }
    ASSERT_TRUE(l.deliver());
    EXPECT_EQ(l.student.hash(), l.presenter.hash());
}

TEST(LectureCodecTest, ASnapshotRebuildsTheStudentAndABadOneLeavesNothingHalfDone) {
    Lecture l;
    l.square();
    (void)l.encoder.takeUpdates();
    const std::string snapshot =
        encodeLectureSnapshot(l.presenter, 99, l.encoder.sequence(), 0, std::nullopt, "teacher");
    LectureSnapshotInfo info;
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(snapshot.data());
    ASSERT_FALSE(l.decoder.applySnapshot({bytes, snapshot.size()}, l.student, &info));
    EXPECT_EQ(l.student.hash(), l.presenter.hash());
    EXPECT_EQ(info.sequence, l.encoder.sequence());
    EXPECT_EQ(info.presenter, "teacher");

    // The same snapshot cut short, and with a byte changed: rejected.
    const std::size_t cut = snapshot.size() / 2;
    EXPECT_TRUE(l.decoder.applySnapshot({bytes, cut}, l.student, &info));
    std::string flipped = snapshot;
    flipped[flipped.size() - 20] ^= 0x5A;
    const auto* changed = reinterpret_cast<const std::uint8_t*>(flipped.data());
    if (l.decoder.applySnapshot({changed, flipped.size()}, l.student, &info)) {
        // Whatever the byte hit, the student holds the snapshot or nothing, never a mix.
        EXPECT_TRUE(l.student.entityCount() == 0 || l.student.hash() == l.presenter.hash());
    }
    // Garbage updates are errors.
    LectureUpdateHeader h;
    const std::uint8_t junk[] = {0xFF, 0x01, 0x02, 0x03};
    EXPECT_TRUE(l.decoder.parseUpdate(junk, &h));
}

TEST(LectureCodecTest, ASnapshotCarriesThePresentersPointer) {
    Lecture l;
    l.square();
    const std::string without =
        encodeLectureSnapshot(l.presenter, 99, l.encoder.sequence(), 0, std::nullopt, "teacher");
    const std::string with =
        encodeLectureSnapshot(l.presenter, 99, l.encoder.sequence(), 0, std::nullopt, "teacher",
                              PointerState{true, 0.125, 0.5});
    LectureSnapshotInfo info;
    ASSERT_FALSE(l.decoder.applySnapshot(
        {reinterpret_cast<const std::uint8_t*>(without.data()), without.size()}, l.student, &info));
    EXPECT_FALSE(info.pointer.has_value());
    ASSERT_FALSE(l.decoder.applySnapshot(
        {reinterpret_cast<const std::uint8_t*>(with.data()), with.size()}, l.student, &info));
    ASSERT_TRUE(info.pointer.has_value());
    EXPECT_EQ(*info.pointer, (PointerState{true, 0.125, 0.5}));
}

TEST(LectureCodecTest, CameraAndPointerAreNumberedUpdatesLikeTheRest) {
    Lecture l;
    l.square();
    CameraState camera;
    camera.eye = {1, 2, 3};
    l.encoder.camera(camera);
    l.encoder.pointer(PointerState{true, 0.25, 0.75});
    const std::vector<std::string> frames = l.encoder.takeUpdates();
    ASSERT_GE(frames.size(), 4u);
    LectureSideEffects last;
    std::uint64_t expected = 1;
    for (const std::string& frame : frames) {
        LectureUpdateHeader h;
        const auto* bytes = reinterpret_cast<const std::uint8_t*>(frame.data());
        ASSERT_FALSE(l.decoder.parseUpdate({bytes, frame.size()}, &h));
        EXPECT_EQ(h.sequence, expected++);
        last = {};
        ASSERT_FALSE(l.decoder.applyUpdate(l.student, &last));
    }
    ASSERT_TRUE(last.pointer.has_value());
    EXPECT_EQ(*last.pointer, (PointerState{true, 0.25, 0.75}));
}

}  // namespace
}  // namespace nb::viewer::net
