// Bad input on the lecture stream. A real presenter and a real student with a tampering
// link between them (the test's own ZeroMQ peer: CURVE on both sides, forwarding the
// presenter's frames and snapshots, and in between sending garbage, cut, repeated and
// swapped updates): the student's world ends equal to the presenter's after a resync,
// and its log says what it dropped. Garbage and oversized frames at the lecture's own
// ports leave presenter and relay serving their students.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <deque>
#include <fstream>
#include <functional>
#include <mutex>
#include <random>
#include <string>
#include <thread>

#include <zmq.hpp>

#include "child_process.h"
#include "client_session.h"
#include "lecture_ports.h"
#include "nb/nb.h"

namespace nb {
namespace {

using testsupport::ChildProcess;
using testsupport::connectTo;
using testsupport::eventually;
using testsupport::freePortPair;
using testsupport::hexOfKey;
using testsupport::requiredEnv;
using testsupport::TempDir;
using namespace std::chrono_literals;

std::string generateKey(const TempDir& dir, const std::string& name, std::string* secret) {
    const std::string path = dir.path() + "/" + name + ".key";
    ChildProcess gen(requiredEnv("NUBUCK_VIEWER_BINARY"), {"--gen-key", path},
                     dir.path() + "/" + name + ".out");
    EXPECT_EQ(gen.wait(10s), 0);
    std::ifstream in(path);
    std::string word, pub;
    while (in >> word) {
        if (word == "public")
            in >> pub;
        else if (word == "secret" && secret)
            in >> *secret;
    }
    return pub;
}

std::uint64_t hashOf(Session& session) {
    Result<WorldHash> hash = session.tryWorldHash();
    return hash ? hash->hash : 0;
}

// Forwards a presenter's lecture and lets the test tamper with the update stream.
class TamperingLink {
public:
    enum class Mode { Forward, Garbage, Truncate, Replay, Swap };

    TamperingLink(const std::string& presenter, int presenterPort, const std::string& studentKey,
                  const std::string& studentSecret, int port)
        : _worker([=, this] { run(presenter, presenterPort, studentKey, studentSecret, port); }) {}
    ~TamperingLink() {
        _stop = true;
        _worker.join();
    }
    void tamper(Mode mode) { _mode = mode; }
    std::string publicKey() {
        std::lock_guard lock(_mutex);
        return _public;
    }
    bool ready() const { return _ready; }
    int tampered() const { return _tampered; }

private:
    void run(const std::string& presenterKey, int presenterPort, const std::string& studentKey,
             const std::string& studentSecret, int port) {
        zmq::context_t context;
        char pub[41], sec[41];
        zmq_curve_keypair(pub, sec);
        {
            std::lock_guard lock(_mutex);
            _public = pub;
        }
        auto client = [&](zmq::socket_t& s) {
            s.set(zmq::sockopt::linger, 0);
            s.set(zmq::sockopt::curve_serverkey, presenterKey);
            s.set(zmq::sockopt::curve_publickey, studentKey);
            s.set(zmq::sockopt::curve_secretkey, studentSecret);
        };
        auto server = [&](zmq::socket_t& s) {
            s.set(zmq::sockopt::linger, 0);
            s.set(zmq::sockopt::curve_server, true);
            s.set(zmq::sockopt::curve_secretkey, std::string(sec));
        };
        const std::string up = "tcp://127.0.0.1:";
        zmq::socket_t in(context, zmq::socket_type::sub);
        client(in);
        in.set(zmq::sockopt::subscribe, "");
        in.connect(up + std::to_string(presenterPort));
        zmq::socket_t out(context, zmq::socket_type::pub);
        server(out);
        out.bind(up + std::to_string(port));
        zmq::socket_t askIn(context, zmq::socket_type::router);
        server(askIn);
        askIn.bind(up + std::to_string(port + 1));
        zmq::socket_t askUp(context, zmq::socket_type::dealer);
        client(askUp);
        askUp.connect(up + std::to_string(presenterPort + 1));
        _ready = true;
        std::string held;
        std::mt19937 random(7);
        std::string lastAsker;
        while (!_stop) {
            zmq::pollitem_t items[] = {{in.handle(), 0, ZMQ_POLLIN, 0},
                                       {askIn.handle(), 0, ZMQ_POLLIN, 0},
                                       {askUp.handle(), 0, ZMQ_POLLIN, 0}};
            zmq::poll(items, 3, 20ms);
            zmq::message_t m;
            if ((items[1].revents & ZMQ_POLLIN) && askIn.recv(m)) {
                lastAsker = m.to_string();
                zmq::message_t request;
                (void)askIn.recv(request);
                askUp.send(request, zmq::send_flags::none);
            }
            if ((items[2].revents & ZMQ_POLLIN) && askUp.recv(m)) {
                askIn.send(zmq::buffer(lastAsker), zmq::send_flags::sndmore);
                askIn.send(m, zmq::send_flags::none);
            }
            if (!(items[0].revents & ZMQ_POLLIN) || !in.recv(m))
                continue;
            std::string frame = m.to_string();
            // Heartbeats (13 bytes) pass untouched: the attack waits for the next change.
            const Mode mode = frame.size() > 24 ? _mode.exchange(Mode::Forward) : Mode::Forward;
            switch (mode) {
                case Mode::Forward:
                    break;
                case Mode::Garbage: {
                    std::string junk(64 + random() % 512, '\0');
                    for (char& c : junk)
                        c = char(random());
                    out.send(zmq::buffer(junk));
                    ++_tampered;
                    break;
                }
                case Mode::Truncate:
                    out.send(zmq::buffer(frame.substr(0, frame.size() / 2)));
                    ++_tampered;
                    break;
                case Mode::Replay:
                    // Sent twice: the copy after it is a replay of an applied update (a
                    // replay of one older than the student's snapshot is dropped silently).
                    out.send(zmq::buffer(frame));
                    ++_tampered;
                    break;
                case Mode::Swap:
                    held = frame;  // sent after the next one
                    ++_tampered;
                    break;
            }
            if (mode == Mode::Swap)
                continue;
            out.send(zmq::buffer(frame));
            if (!held.empty()) {
                out.send(zmq::buffer(held));
                held.clear();
            }
        }
    }

    std::atomic<bool> _stop{false};
    std::atomic<bool> _ready{false};
    std::atomic<Mode> _mode{Mode::Forward};
    std::atomic<int> _tampered{0};
    std::mutex _mutex;
    std::string _public;
    std::thread _worker;
};

TEST(LectureHostileTest, TamperedUpdatesLeaveTheStudentEqualToThePresenterAfterAResync) {
    TempDir dir;
    std::string studentSecret, presenterSecret;
    const std::string presenterKey = generateKey(dir, "presenter", &presenterSecret);
    const std::string studentKey = generateKey(dir, "student", &studentSecret);
    std::ofstream(dir.path() + "/allow.txt") << studentKey << "\n";
    const int port = freePortPair();
    ASSERT_NE(port, 0);
    ChildProcess presenter = testsupport::startViewer(
        dir, dir.endpoint("presenter"), false,
        {"--lecture", "tcp://127.0.0.1:" + std::to_string(port), "--lecture-key",
         dir.path() + "/presenter.key", "--allow", dir.path() + "/allow.txt", "--no-secret"});
    Session teacher = connectTo(dir.endpoint("presenter"), "teacher");
    Graph graph;
    for (int i = 0; i < 10; ++i)
        graph.addVertex(Vec3{double(i), 0, 0});
    const MeshId mesh = teacher.createMesh(graph, {});
    ASSERT_TRUE(teacher.trySync());

    const int linkPort = freePortPair();
    ASSERT_NE(linkPort, 0);
    TamperingLink link(presenterKey, port, studentKey, studentSecret, linkPort);
    ASSERT_TRUE(eventually([&] { return link.ready(); }));
    ChildProcess student = testsupport::startViewer(
        dir, dir.endpoint("student"), false,
        {"--join",
         "tcp://127.0.0.1:" + std::to_string(linkPort) + "?key=" + hexOfKey(link.publicKey()),
         "--key", dir.path() + "/student.key"});
    Session watcher = connectTo(dir.endpoint("student"), "watcher");
    ASSERT_TRUE(eventually([&] { return hashOf(watcher) == hashOf(teacher); })) << student.output();

    const std::pair<TamperingLink::Mode, const char*> attacks[] = {
        {TamperingLink::Mode::Garbage, "dropped a bad update"},
        {TamperingLink::Mode::Truncate, "dropped a bad update"},
        {TamperingLink::Mode::Replay, "came again or out of order"},
        {TamperingLink::Mode::Swap, "were lost"},
    };
    double x = 100;
    for (const auto& [mode, said] : attacks) {
        const int before = link.tampered();
        link.tamper(mode);
        // Two changes: the first is tampered with, the second follows it.
        for (int k = 0; k < 2; ++k) {
            graph.setPosition(VertexId{std::uint32_t(k)}, Vec3{x += 1, 1, 1});
            teacher.updateMesh(mesh, graph);
            ASSERT_TRUE(teacher.trySync());
        }
        ASSERT_TRUE(eventually([&] { return link.tampered() > before; }));
        const std::uint64_t want = hashOf(teacher);
        EXPECT_TRUE(eventually([&] { return hashOf(watcher) == want; })) << said << "\n"
                                                                         << student.output();
        EXPECT_NE(student.output().find(said), std::string::npos) << student.output();
    }
    EXPECT_TRUE(presenter.running());
    EXPECT_TRUE(student.running());
}

TEST(LectureHostileTest, GarbageAtTheLecturePortsLeavesPresenterAndRelayServing) {
    TempDir dir;
    std::string studentSecret, unused;
    const std::string presenterKey = generateKey(dir, "presenter", &unused);
    const std::string relayKey = generateKey(dir, "relay", &unused);
    const std::string studentKey = generateKey(dir, "student", &studentSecret);
    std::ofstream(dir.path() + "/allow.txt") << studentKey << "\n";
    const int port = freePortPair();
    const int relayPort = freePortPair();
    ASSERT_NE(port, 0);
    ASSERT_NE(relayPort, 0);
    ChildProcess presenter = testsupport::startViewer(
        dir, dir.endpoint("presenter"), false,
        {"--lecture", "tcp://127.0.0.1:" + std::to_string(port), "--lecture-key",
         dir.path() + "/presenter.key", "--allow", dir.path() + "/allow.txt", "--no-secret"});
    ChildProcess relay(
        requiredEnv("NUBUCK_BIN_DIR") + "/nubuck-relay",
        {"--from", "tcp://127.0.0.1:" + std::to_string(port) + "?key=" + hexOfKey(presenterKey),
         "--key", dir.path() + "/student.key", "--listen",
         "tcp://127.0.0.1:" + std::to_string(relayPort), "--relay-key", dir.path() + "/relay.key",
         "--allow", dir.path() + "/allow.txt", "--no-secret"},
        dir.path() + "/relay.log");
    Session teacher = connectTo(dir.endpoint("presenter"), "teacher");
    Graph graph;
    graph.addVertex(Vec3{1, 2, 3});
    teacher.createMesh(graph, {});
    ASSERT_TRUE(teacher.trySync());

    // An allowed key sends garbage to both snapshot ports and both update ports.
    zmq::context_t context;
    std::mt19937 random(11);
    for (const auto& [server, p] :
         {std::pair{presenterKey, port}, std::pair{relayKey, relayPort}}) {
        for (int offset : {0, 1}) {
            zmq::socket_t s(context,
                            offset == 0 ? zmq::socket_type::xsub : zmq::socket_type::dealer);
            s.set(zmq::sockopt::linger, 0);
            s.set(zmq::sockopt::curve_serverkey, server);
            s.set(zmq::sockopt::curve_publickey, studentKey);
            s.set(zmq::sockopt::curve_secretkey, studentSecret);
            s.connect("tcp://127.0.0.1:" + std::to_string(p + offset));
            for (int i = 0; i < 200; ++i) {
                std::string junk(i == 0 ? (1 << 20) : 1 + random() % 300, '\0');
                for (char& c : junk)
                    c = char(random());
                const bool multipart = i % 7 == 0;
                s.send(zmq::buffer(junk),
                       multipart ? zmq::send_flags::sndmore : zmq::send_flags::none);
                if (multipart)
                    s.send(zmq::buffer(junk.substr(0, 10)));
            }
            std::this_thread::sleep_for(200ms);
        }
    }
    EXPECT_TRUE(presenter.running()) << presenter.output();
    EXPECT_TRUE(relay.running()) << relay.output();

    // Students of both still join and see the presenter's world.
    auto join = [&](const std::string& name, const std::string& key, int p) {
        return testsupport::startViewer(
            dir, dir.endpoint(name), false,
            {"--join", "tcp://127.0.0.1:" + std::to_string(p) + "?key=" + hexOfKey(key), "--key",
             dir.path() + "/student.key"});
    };
    ChildProcess direct = join("direct", presenterKey, port);
    ChildProcess relayed = join("relayed", relayKey, relayPort);
    Session a = connectTo(dir.endpoint("direct"), "a");
    Session b = connectTo(dir.endpoint("relayed"), "b");
    const std::uint64_t want = hashOf(teacher);
    EXPECT_TRUE(eventually([&] { return hashOf(a) == want && hashOf(b) == want; }, 30s))
        << relay.output() << relayed.output();
    EXPECT_EQ(relay.stop(), 0) << relay.output();
}

}  // namespace
}  // namespace nb
