// Lectures between real viewers: a presenter publishes (`--lecture`), students join
// (`--join`) over CURVE and hold exact copies (the same world hash), late joiners and
// frozen students catch up, and strangers are refused with the reason in the log.
#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <string>
#include <thread>

#include <zmq.hpp>

#include "child_process.h"
#include "client_session.h"
#include "lecture_ports.h"
#include "nb/nb.h"
#include "triangle_fan.h"

namespace nb {
namespace {

using testsupport::ChildProcess;
using testsupport::connectTo;
using testsupport::eventually;
using testsupport::freePortPair;
using testsupport::hexOfKey;
using testsupport::requiredEnv;
using testsupport::TempDir;
using testsupport::triangleFan;
using namespace std::chrono_literals;

std::string nubuck() {
    return requiredEnv("NUBUCK_VIEWER_BINARY");
}

// `nubuck --gen-key file`: the public key it prints.
std::string generateKey(const TempDir& dir, const std::string& name) {
    const std::string path = dir.path() + "/" + name + ".key";
    ChildProcess gen(nubuck(), {"--gen-key", path}, dir.path() + "/" + name + ".out");
    EXPECT_EQ(gen.wait(10s), 0);
    std::string key = gen.output();
    while (!key.empty() && (key.back() == '\n' || key.back() == '\r'))
        key.pop_back();
    EXPECT_EQ(key.size(), 40u) << key;
    return key;
}

std::uint64_t hashOf(Session& session) {
    Result<WorldHash> hash = session.tryWorldHash();
    return hash ? hash->hash : 0;
}

struct Classroom {
    TempDir dir;
    int port = freePortPair();
    std::string presenterKey = generateKey(dir, "presenter");
    std::string studentKey = generateKey(dir, "student");
    std::string allow = dir.path() + "/allow.txt";
    ChildProcess presenter;

    Classroom() {
        if (port == 0)
            throw std::runtime_error("no free pair of loopback ports");
        std::ofstream(allow) << "# students\n" << studentKey << "\n";
        presenter = testsupport::startViewer(
            dir, dir.endpoint("presenter"), false,
            {"--lecture", lecture(), "--lecture-key", dir.path() + "/presenter.key", "--allow",
             allow, "--no-secret", "--lecture-trace", trace("presenter")});
    }
    // The --lecture-trace file of the presenter or of the student called `name`.
    std::string trace(const std::string& name) const { return dir.path() + "/" + name + ".trace"; }
    std::string lecture() const { return "tcp://127.0.0.1:" + std::to_string(port); }
    // The join line with `key` (Z85) as the presenter's key, in hex as the line has it.
    std::string joinLine(const std::string& key) const {
        return lecture() + "?key=" + hexOfKey(key);
    }
    ChildProcess student(const std::string& name, const std::string& serverKey,
                         const std::string& keyName = "student") {
        return testsupport::startViewer(
            dir, dir.endpoint(name), false,
            {"--join", joinLine(serverKey), "--key", dir.path() + "/" + keyName + ".key",
             "--lecture-trace", trace(name)});
    }
};

TEST(LectureTest, LateJoinerHoldsThePresentersWorldAndFollowsMovesAndTheCamera) {
    Classroom room;
    Session teacher = connectTo(room.dir.endpoint("presenter"), "teacher");
    Graph graph = triangleFan(64);
    MeshProperties properties;
    properties.name = "fan";
    const MeshId mesh = teacher.createMesh(graph, properties);
    TextProperties label;
    label.text = "step 1";
    teacher.createText(label);
    ASSERT_TRUE(teacher.trySync());
    const std::uint64_t presented = hashOf(teacher);
    ASSERT_NE(presented, 0u);

    // Joins after the world was built: the snapshot, then the updates after it.
    ChildProcess student = room.student("student", room.presenterKey);
    Session watcher = connectTo(room.dir.endpoint("student"), "watcher");
    ASSERT_TRUE(eventually([&] { return hashOf(watcher) == presented; }))
        << student.output() << room.presenter.output();

    // One moved vertex follows, and the hashes agree again.
    graph.setPosition(VertexId{3}, Vec3{0.5, 2.0, 0.25});
    teacher.updateMesh(mesh, graph);
    ASSERT_TRUE(teacher.trySync());
    const std::uint64_t moved = hashOf(teacher);
    ASSERT_NE(moved, presented);
    ASSERT_TRUE(eventually([&] { return hashOf(watcher) == moved; })) << student.output();

    // Both traces have the move's update: published by the presenter, then applied by the
    // student (the snapshot's updates before it are in neither's student lines).
    const auto published = testsupport::readLectureTrace(room.trace("presenter"));
    const auto applied = testsupport::readLectureTrace(room.trace("student"));
    ASSERT_FALSE(published.empty());
    const auto [update, publishedAt] = *published.rbegin();
    ASSERT_TRUE(applied.count(update)) << "update " << update << " not in the student's trace";
    EXPECT_GE(applied.at(update), publishedAt);
    EXPECT_LT(applied.size(), published.size()) << "the late joiner applied the older updates";

    // The student's world is read-only for its own clients.
    (void)watcher.tryCreateMesh(properties);
    (void)watcher.trySync();
    EXPECT_EQ(hashOf(watcher), moved);
    EXPECT_NE(student.output().find("read-only copy"), std::string::npos) << student.output();
}

TEST(LectureTest, AFrozenStudentCatchesUpAndThePresenterIsUnaffected) {
    Classroom room;
    Session teacher = connectTo(room.dir.endpoint("presenter"), "teacher");
    Graph graph = triangleFan(32);
    const MeshId mesh = teacher.createMesh(graph, {});
    ASSERT_TRUE(teacher.trySync());
    ChildProcess student = room.student("student", room.presenterKey);
    Session watcher = connectTo(room.dir.endpoint("student"), "watcher");
    ASSERT_TRUE(eventually([&] { return hashOf(watcher) == hashOf(teacher); })) << student.output();

    ASSERT_EQ(::kill(student.pid(), SIGSTOP), 0);
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < 1000; ++i) {
        graph.setPosition(VertexId{std::uint32_t(1 + i % 32)}, Vec3{1.0 + i * 1e-3, 0, 0});
        teacher.updateMesh(mesh, graph);
    }
    ASSERT_TRUE(teacher.trySync());
    // A thousand changes with a frozen student go at the presenter's own pace.
    EXPECT_LT(std::chrono::steady_clock::now() - start, 10s);
    std::this_thread::sleep_for(10s);
    ASSERT_EQ(::kill(student.pid(), SIGCONT), 0);
    const std::uint64_t now = hashOf(teacher);
    ASSERT_TRUE(eventually([&] { return hashOf(watcher) == now; }, 30s)) << student.output();
}

TEST(LectureTest, StrangersAreRefusedWithTheReasonInTheLog) {
    Classroom room;
    Session teacher = connectTo(room.dir.endpoint("presenter"), "teacher");
    teacher.createMesh(triangleFan(8), {});
    ASSERT_TRUE(teacher.trySync());

    // A student key that is not in the allowlist.
    generateKey(room.dir, "stranger");
    ChildProcess stranger = room.student("stranger", room.presenterKey, "stranger");
    EXPECT_TRUE(eventually([&] {
        return room.presenter.output().find("not in the allowlist") != std::string::npos;
    })) << room.presenter.output();

    // A student who has the wrong presenter key.
    const std::string wrongKey = generateKey(room.dir, "wrong");
    ChildProcess misled = room.student("misled", wrongKey);
    EXPECT_TRUE(eventually([&] {
        return room.presenter.output().find("does not decrypt") != std::string::npos;
    })) << room.presenter.output();

    // A plaintext peer on the update socket.
    zmq::context_t context;
    zmq::socket_t plain(context, zmq::socket_type::sub);
    plain.set(zmq::sockopt::linger, 0);
    plain.set(zmq::sockopt::subscribe, "");
    plain.connect(room.lecture());
    EXPECT_TRUE(eventually([&] {
        return room.presenter.output().find("plaintext") != std::string::npos;
    })) << room.presenter.output();
    zmq::message_t nothing;
    plain.set(zmq::sockopt::rcvtimeo, 300);
    EXPECT_FALSE(plain.recv(nothing));

    // None of them got the world.
    Session strangerWatcher = connectTo(room.dir.endpoint("stranger"), "watcher");
    EXPECT_NE(hashOf(strangerWatcher), hashOf(teacher));
}

TEST(LectureTest, TheAllowlistIsReadAgainWhileTheLectureRuns) {
    Classroom room;
    Session teacher = connectTo(room.dir.endpoint("presenter"), "teacher");
    teacher.createMesh(triangleFan(8), {});
    ASSERT_TRUE(teacher.trySync());
    const std::string newcomerKey = generateKey(room.dir, "newcomer");
    ChildProcess newcomer = room.student("newcomer", room.presenterKey, "newcomer");
    Session watcher = connectTo(room.dir.endpoint("newcomer"), "watcher");
    ASSERT_TRUE(eventually(
        [&] { return room.presenter.output().find("not in the allowlist") != std::string::npos; }));
    std::this_thread::sleep_for(1100ms);  // a new modification time
    std::ofstream(room.allow, std::ios::app) << newcomerKey << "\n";
    ASSERT_TRUE(eventually([&] { return hashOf(watcher) == hashOf(teacher); }, 30s))
        << newcomer.output() << room.presenter.output();
}

TEST(LectureTest, RelaysChainIntoATreeAndTheirStudentsReconnectAfterARelayDies) {
    Classroom room;
    Session teacher = connectTo(room.dir.endpoint("presenter"), "teacher");
    Graph graph = triangleFan(16);
    const MeshId mesh = teacher.createMesh(graph, {});
    ASSERT_TRUE(teacher.trySync());
    const std::string relayKey = generateKey(room.dir, "relay");
    const int relayPort = freePortPair();
    ASSERT_NE(relayPort, 0);
    const std::string relayEndpoint = "tcp://127.0.0.1:" + std::to_string(relayPort);
    auto startRelay = [&](const std::string& log) {
        return ChildProcess(
            requiredEnv("NUBUCK_BIN_DIR") + "/nubuck-relay",
            {"--from", room.joinLine(room.presenterKey), "--key", room.dir.path() + "/student.key",
             "--listen", relayEndpoint, "--relay-key", room.dir.path() + "/relay.key", "--allow",
             room.allow, "--no-secret"},
            room.dir.path() + "/" + log);
    };
    ChildProcess relay = startRelay("relay.log");
    const std::string viaRelay = relayEndpoint + "?key=" + hexOfKey(relayKey);
    auto studentOfRelay = [&](const std::string& name) {
        return testsupport::startViewer(
            room.dir, room.dir.endpoint(name), false,
            {"--join", viaRelay, "--key", room.dir.path() + "/student.key"});
    };
    ChildProcess first = studentOfRelay("first");
    ChildProcess second = studentOfRelay("second");
    Session a = connectTo(room.dir.endpoint("first"), "a");
    Session b = connectTo(room.dir.endpoint("second"), "b");
    std::uint64_t want = hashOf(teacher);
    ASSERT_TRUE(eventually([&] { return hashOf(a) == want && hashOf(b) == want; }))
        << relay.output() << first.output();

    // A move reaches the relay's students with the presenter's numbers.
    graph.setPosition(VertexId{5}, Vec3{3, 3, 3});
    teacher.updateMesh(mesh, graph);
    ASSERT_TRUE(teacher.trySync());
    want = hashOf(teacher);
    ASSERT_TRUE(eventually([&] { return hashOf(a) == want && hashOf(b) == want; }))
        << relay.output();

    // The relay dies: its students say they are reconnecting, then catch up once it is back.
    relay.kill9();
    ASSERT_TRUE(eventually([&] {
        return first.output().find("reconnecting") != std::string::npos &&
               second.output().find("reconnecting") != std::string::npos;
    })) << first.output();
    graph.setPosition(VertexId{6}, Vec3{-3, 3, 3});
    teacher.updateMesh(mesh, graph);
    ASSERT_TRUE(teacher.trySync());
    want = hashOf(teacher);
    ChildProcess again = startRelay("relay-again.log");
    ASSERT_TRUE(eventually([&] { return hashOf(a) == want && hashOf(b) == want; }, 30s))
        << again.output() << first.output();
    EXPECT_EQ(again.stop(), 0) << again.output();
}

}  // namespace
}  // namespace nb
