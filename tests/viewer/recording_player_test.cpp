// RecordingPlayer: a recording file played into a real ViewerCore (not started: no socket)
// by a clock the test moves. Messages arrive at their recorded times, an animation is
// exactly where its start and the asked-for time put it, queries are left out, a bad
// message is rejected and logged like a live client's, a cut file is refused up front.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "test_peer.h"
#include "viewer/core/recording_player.h"
#include "viewer/core/viewer_core.h"

namespace nb::viewer {
namespace {

using namespace std::chrono_literals;
using test::pb::Envelope;

void putLittleEndian(std::string& out, std::uint64_t value, int bytes) {
    for (int i = 0; i < bytes; ++i)
        out.push_back(char((value >> (8 * i)) & 0xFF));
}

// A recording as libnbclient writes it (proto/PROTOCOL.md, "Recordings").
struct RecordingBuilder {
    std::string bytes = "NUBUCK-RECORDING 1\nrecorded\n";
    void add(std::uint64_t atMicros, const std::string& body) {
        putLittleEndian(bytes, atMicros, 8);
        putLittleEndian(bytes, body.size(), 4);
        bytes += body;
    }
    void add(std::uint64_t atMicros, const Envelope& e) { add(atMicros, e.SerializeAsString()); }
    void write(const std::string& path) const { std::ofstream(path, std::ios::binary) << bytes; }
};

Envelope moveAnimation(std::uint32_t mesh, std::uint32_t vertex, double x, double secs) {
    Envelope e;
    test::pb::Animation* a = e.mutable_animation();
    a->set_animation(1);
    a->set_duration_secs(secs);
    test::pb::AnimationTrack* t = a->add_tracks();
    t->set_mesh(mesh);
    t->set_kind(test::pb::ELEMENT_KIND_VERTEX);
    t->set_property(test::pb::ANIMATED_PROPERTY_POSITION);
    t->add_ids(vertex);
    for (double c : {x, 0.0, 0.0})
        t->add_targets(c);
    return e;
}

Envelope syncQuery() {
    Envelope e;
    e.mutable_query()->set_query(1);
    e.mutable_query()->mutable_sync();
    return e;
}

double vertexX(const ViewerCore& core, std::uint32_t vertex) {
    const auto& meshes = core.world().meshes();
    if (meshes.empty())
        return -1;
    const MeshGraph& g = meshes.begin()->second->graph();
    const Slot s = g.vertexSlot(VertexId{vertex});
    return s == kNoSlot ? -1 : g.positions()[3 * s];
}

TEST(RecordingPlayerTest, PlaysMessagesAtTheirTimesAndAnimationsAtTheAskedTime) {
    test::TempDir dir;
    const std::string path = (dir.path() / "run.nbrec").string();
    RecordingBuilder recording;
    recording.add(1000, test::createMesh(1));  // the session's first message, 1 ms in
    recording.add(1000, test::tetrahedron(1));
    recording.add(101000, moveAnimation(1, 1, 3.0, 1.0));  // 0.1 s after the first
    recording.add(150000, syncQuery());                    // left out
    recording.add(160000, "not an envelope");              // rejected, logged
    recording.add(2001000, test::moveVertex(1, 2, 0.0, 5.0, 0.0));
    recording.write(path);

    ViewerCore core;
    const auto start = std::chrono::steady_clock::now();
    std::string error;
    auto player = RecordingPlayer::open(path, core, start, error);
    ASSERT_TRUE(player) << error;
    EXPECT_EQ(player->clientName(), "recorded");
    EXPECT_EQ(player->duration(), 2000000us);

    ASSERT_TRUE(player->advanceTo(50ms, error)) << error;
    EXPECT_EQ(vertexX(core, 1), 1.0);
    EXPECT_TRUE(core.animations().empty());
    // Half of the one-second animation that started at 0.1 s.
    ASSERT_TRUE(player->advanceTo(600ms, error)) << error;
    ASSERT_EQ(core.animations().size(), 1u);
    EXPECT_DOUBLE_EQ(vertexX(core, 1), 2.0);
    ASSERT_TRUE(player->advanceTo(850ms, error)) << error;
    EXPECT_DOUBLE_EQ(vertexX(core, 1), 2.5);
    ASSERT_TRUE(player->advanceTo(1200ms, error)) << error;
    EXPECT_TRUE(core.animations().empty());
    EXPECT_EQ(vertexX(core, 1), 3.0);
    EXPECT_FALSE(player->done());
    ASSERT_TRUE(player->advanceTo(2000ms, error)) << error;
    EXPECT_TRUE(player->done());
    EXPECT_EQ(player->messagesPlayed(), 5u);  // the query left out
    EXPECT_EQ(core.framesRejected(), 1u);
    bool logged = false;
    for (const LogEntry& entry : core.log().entries())
        logged = logged || entry.text.find("rejected message") != std::string::npos;
    EXPECT_TRUE(logged);
}

TEST(RecordingPlayerTest, RefusesACutOrForeignFileBeforePlaying) {
    test::TempDir dir;
    RecordingBuilder recording;
    recording.add(0, test::createMesh(1));
    recording.add(10, test::tetrahedron(1));
    recording.bytes.resize(recording.bytes.size() - 3);
    const std::string cut = (dir.path() / "cut.nbrec").string();
    recording.write(cut);
    ViewerCore core;
    std::string error;
    EXPECT_FALSE(RecordingPlayer::open(cut, core, std::chrono::steady_clock::now(), error));
    EXPECT_NE(error.find("message 2 is cut off"), std::string::npos) << error;
    EXPECT_TRUE(core.world().meshes().empty());  // nothing was played

    const std::string foreign = (dir.path() / "foreign.nbrec").string();
    std::ofstream(foreign) << "hello\n";
    EXPECT_FALSE(RecordingPlayer::open(foreign, core, std::chrono::steady_clock::now(), error));
    EXPECT_NE(error.find("not a Nubuck recording"), std::string::npos) << error;
}

TEST(RecordingPlayerTest, ALocalSessionTakesNoHandshakeAndNoViewerMessages) {
    ViewerCore core;
    const auto now = std::chrono::steady_clock::now();
    const SessionId session = core.openLocalSession("local", now);
    Envelope hello;
    hello.mutable_hello()->set_client_name("again");
    const std::string bytes = hello.SerializeAsString();
    EXPECT_FALSE(core.deliverLocal(
        session, {reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()}, now));
    const std::string mesh = test::createMesh(3).SerializeAsString();
    EXPECT_TRUE(core.deliverLocal(
        session, {reinterpret_cast<const std::uint8_t*>(mesh.data()), mesh.size()}, now));
    EXPECT_FALSE(
        core.deliverLocal(SessionId{session.value + 1},
                          {reinterpret_cast<const std::uint8_t*>(mesh.data()), mesh.size()}, now));
    // Ticks long after: a local session has no heartbeat and never times out.
    core.tick(now + 1h);
    ASSERT_EQ(core.sessions().size(), 1u);
    EXPECT_TRUE(core.sessions()[0].connected);
    EXPECT_EQ(core.world().meshes().size(), 1u);
}

}  // namespace
}  // namespace nb::viewer
