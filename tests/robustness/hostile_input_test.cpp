// Hostile input against a real viewer process: random bytes, truncated and wrong-version
// messages, NaN/inf, unknown and duplicate ids, declared counts beyond the payload, a frame
// over the size limit. After each attack the viewer must still run, its world hash must be
// unchanged, and a well-behaved client connected beside the attacker must keep working.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>
#include <zmq.hpp>

#include "frame_builder.h"
#include "viewer_fixture.h"

namespace nb::harness {
namespace {

using namespace std::chrono_literals;

constexpr std::uint32_t kErrorNoHandshake = 2;
constexpr std::uint32_t kErrorUnknownId = 4;
constexpr std::uint32_t kErrorDuplicateId = 5;
constexpr std::uint32_t kErrorOutOfRange = 6;
constexpr std::uint32_t kErrorNotFinite = 7;
constexpr std::uint32_t kErrorCountMismatch = 8;
constexpr std::uint32_t kErrorFrameTooLarge = 9;

// A raw DEALER socket speaking (or not) the protocol, as an attacker would.
class RawPeer {
public:
    RawPeer(zmq::context_t& context, const std::string& endpoint)
        : _socket(context, zmq::socket_type::dealer) {
        _socket.set(zmq::sockopt::linger, 0);
        _socket.set(zmq::sockopt::sndtimeo, 30000);
        _socket.set(zmq::sockopt::rcvhwm, 100000);
        _socket.connect(endpoint);
    }

    bool handshake(std::uint64_t instance, const std::string& name) {
        send(helloFrame(nextSeq(), instance, name));
        const std::optional<Reply> r = receive(30s);
        if (!r || r->kind != Reply::Kind::Welcome)
            return false;
        _session = r->session;
        return true;
    }

    void send(const std::string& frame) {
        ASSERT_TRUE(_socket.send(zmq::buffer(frame), zmq::send_flags::none).has_value())
            << "the viewer stopped reading";
        drain();
    }

    std::optional<Reply> receive(std::chrono::milliseconds timeout) {
        if (!_pending.empty()) {
            Reply r = _pending.front();
            _pending.erase(_pending.begin());
            return r;
        }
        zmq::pollitem_t item{_socket.handle(), 0, ZMQ_POLLIN, 0};
        if (zmq::poll(&item, 1, timeout) <= 0)
            return std::nullopt;
        zmq::message_t m;
        if (!_socket.recv(m, zmq::recv_flags::none))
            return std::nullopt;
        Reply r = parseReply(m.to_string());
        _errors += r.kind == Reply::Kind::Error;
        return r;
    }

    // Sends a SyncQuery and collects every reply up to its answer: the errors the viewer
    // sent for the frames before it.
    std::vector<Reply> syncAndCollect() {
        const std::uint32_t query = ++_queries;
        send(queryFrame(_session, nextSeq(), query, QueryKind::Sync));
        std::vector<Reply> replies;
        const auto deadline = std::chrono::steady_clock::now() + 60s;
        while (std::chrono::steady_clock::now() < deadline) {
            const std::optional<Reply> r = receive(1000ms);
            if (!r)
                continue;
            if (r->kind == Reply::Kind::QueryReply && r->query == query) {
                _synced = true;
                return replies;
            }
            replies.push_back(*r);
        }
        _synced = false;
        return replies;
    }
    bool lastSyncAnswered() const { return _synced; }

    // Sends one frame and returns the errors the viewer answered it with.
    std::vector<Reply> errorsFor(const std::string& frame) {
        send(frame);
        std::vector<Reply> errors;
        for (const Reply& r : syncAndCollect()) {
            if (r.kind == Reply::Kind::Error)
                errors.push_back(r);
        }
        return errors;
    }

    std::uint32_t session() const { return _session; }
    // Error replies received so far.
    std::size_t errorCount() const { return _errors; }
    std::uint64_t nextSeq() { return ++_seq; }

private:
    // Keeps replies flowing so neither side's queue fills while we flood.
    void drain() {
        for (;;) {
            zmq::message_t m;
            if (!_socket.recv(m, zmq::recv_flags::dontwait))
                return;
            _pending.push_back(parseReply(m.to_string()));
            _errors += _pending.back().kind == Reply::Kind::Error;
            if (_pending.size() > 2000)
                _pending.erase(_pending.begin(), _pending.begin() + 1000);
        }
    }

    zmq::socket_t _socket;
    std::uint32_t _session = 0;
    std::uint64_t _seq = 0;
    std::uint32_t _queries = 0;
    bool _synced = false;
    std::size_t _errors = 0;
    std::vector<Reply> _pending;
};

class HostileInputTest : public ::testing::Test {
protected:
    void SetUp() override {
        _viewer.emplace(_dir.endpoint("v"));
        ASSERT_TRUE(_viewer->start());
        nb::Result<nb::Session> good = connectClient(_viewer->endpoint(), "well-behaved");
        ASSERT_TRUE(good.ok()) << good.error().describe();
        _good = std::move(good).value();
        _graph = octahedron();
        _mesh = _good.createMesh(_graph);
        ASSERT_TRUE(_good.trySync().ok());
        _attacker.emplace(_context, _viewer->endpoint());
        ASSERT_TRUE(_attacker->handshake(0xBADBADBADull, "attacker"));
        // The attacker owns a mesh too, so its attacks meet existing ids.
        createBait();
        _hashBefore = worldHash();
    }

    void TearDown() override {
        _attacker.reset();
        _good.close();
        if (_viewer) {
            EXPECT_TRUE(_viewer->stop()) << "on SIGTERM the viewer " << _viewer->ended();
        }
    }

    void createBait() {
        _attacker->send(createMeshFrame(_attacker->session(), _attacker->nextSeq(), 1, "bait"));
        GraphDiffSpec d;
        d.mesh = 1;
        d.reset = true;
        d.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
        d.uniformSize = 3;
        d.faceVertexIds = {0, 1, 2};
        _attacker->send(graphDiffFrame(_attacker->session(), _attacker->nextSeq(), d));
        for (const Reply& r : _attacker->syncAndCollect())
            ASSERT_NE(r.kind, Reply::Kind::Error) << "setting up the bait failed: " << r.text;
    }

    std::uint64_t worldHash() {
        const nb::Result<nb::WorldHash> h = _good.tryWorldHash();
        EXPECT_TRUE(h.ok()) << h.error().describe();
        return h.ok() ? h.value().hash : 0;
    }

    // The three promises after every attack.
    void expectViewerUnharmed() {
        ASSERT_TRUE(_viewer->running()) << "the viewer died";
        EXPECT_EQ(worldHash(), _hashBefore) << "the attack changed the world";
        // The well-behaved client still works: a move arrives and shows in a snapshot.
        _graph.setPosition(nb::VertexId{0}, nb::Vec3{3.0, 0.0, 0.0});
        _good.updateMesh(_mesh, _graph);
        ASSERT_TRUE(_good.trySync().ok());
        const nb::Result<nb::Snapshot> s = _good.trySnapshot();
        ASSERT_TRUE(s.ok()) << s.error().describe();
        bool found = false;
        for (const nb::MeshSnapshot& m : s.value().meshes) {
            if (m.owner == _good.clientInstance() && m.mesh == _mesh) {
                found = true;
                EXPECT_EQ(m.graph.position(nb::VertexId{0}).x, 3.0);
                EXPECT_EQ(m.graph.vertexCount(), 6u);
            }
        }
        EXPECT_TRUE(found) << "the well-behaved client's mesh is gone";
        EXPECT_NE(worldHash(), _hashBefore);
    }

    std::uint32_t s() const { return _attacker->session(); }
    std::uint64_t seq() { return _attacker->nextSeq(); }

    TempDir _dir;
    zmq::context_t _context{1};
    std::optional<ViewerProcess> _viewer;
    nb::Session _good;
    nb::Graph _graph;
    nb::MeshId _mesh;
    std::optional<RawPeer> _attacker;
    std::uint64_t _hashBefore = 0;
};

TEST_F(HostileInputTest, TenThousandRandomFrames) {
    std::mt19937_64 random(20261214);  // fixed: a failure reproduces
    std::uniform_int_distribution<int> length(0, 300);
    std::uniform_int_distribution<int> byte(0, 255);
    for (int i = 0; i < 10000; ++i) {
        std::string frame(std::size_t(length(random)), '\0');
        for (char& c : frame)
            c = char(byte(random));
        _attacker->send(frame);
    }
    _attacker->syncAndCollect();
    // Nearly every random frame is malformed and must be answered with an error (a few
    // may decode, e.g. as an empty heartbeat).
    EXPECT_GT(_attacker->errorCount(), 9000u);
    // Random bytes may parse as a Goodbye; then the attacker is disconnected, which is
    // fine. A new handshake must work either way.
    RawPeer again(_context, _viewer->endpoint());
    EXPECT_TRUE(again.handshake(0xBADBADBAD2ull, "attacker-2"));
    expectViewerUnharmed();
}

TEST_F(HostileInputTest, TruncatedFramesAndWrongVersions) {
    GraphDiffSpec d;
    d.mesh = 1;
    d.movedIds = {0, 1, 2};
    d.movedPositions = {5, 5, 5, 6, 6, 6, 7, 7, 7};
    d.colorKind = 3;
    d.colorIds = {0};
    d.colorRgba = {0x102030ffu};
    const std::vector<std::string> valid = {
        graphDiffFrame(s(), 0, d), createMeshFrame(s(), 0, 2, "would be new"),
        setMeshPropertiesFrame(s(), 0, 1, 0.25f, 3.0, 1u), logFrame(s(), 0, "cut me")};
    int rejected = 0;
    for (const std::string& frame : valid) {
        // Every proper prefix of a message that would change the world.
        for (std::size_t n = 1; n < frame.size(); ++n) {
            const std::uint64_t before = worldHash();
            const std::vector<Reply> errors = _attacker->errorsFor(frame.substr(0, n));
            ASSERT_TRUE(_attacker->lastSyncAnswered());
            if (!errors.empty()) {
                ++rejected;
                ASSERT_EQ(worldHash(), before)
                    << "a rejected prefix of " << n << " bytes changed the world";
            } else {
                // A prefix can be a complete valid message (protobuf fields are optional);
                // it then applies, and the promise below is about the rejected ones. Undo it
                // by restoring what a prefix may have created.
                _attacker->errorsFor(destroyMeshFrame(s(), seq(), 2));
            }
        }
    }
    EXPECT_GT(rejected, 20);
    // Valid prefixes may have changed the bait (moves, colour, properties): recreate it
    // as SetUp made it, so the world hash can be compared with the one before.
    EXPECT_EQ(_attacker->errorsFor(destroyMeshFrame(s(), seq(), 1)).size(), 0u);
    createBait();
    EXPECT_EQ(worldHash(), _hashBefore);

    // Wrong protocol version: refused with a reason, nothing more.
    RawPeer old(_context, _viewer->endpoint());
    old.send(helloFrame(1, 0xABCDEFull, "from the future", 2));
    const std::optional<Reply> refused = old.receive(30s);
    ASSERT_TRUE(refused.has_value());
    EXPECT_EQ(refused->kind, Reply::Kind::Refused);
    EXPECT_FALSE(refused->text.empty());
    // Messages without a handshake are answered with NO_HANDSHAKE and dropped.
    RawPeer rude(_context, _viewer->endpoint());
    rude.send(createMeshFrame(0, 1, 9, "no hello"));
    const std::optional<Reply> noHandshake = rude.receive(30s);
    ASSERT_TRUE(noHandshake.has_value());
    EXPECT_EQ(noHandshake->kind, Reply::Kind::Error);
    EXPECT_EQ(noHandshake->errorCode, kErrorNoHandshake);
    EXPECT_EQ(worldHash(), _hashBefore);
    expectViewerUnharmed();
}

// Each bad diff must be answered with an error naming its sequence number and the code.
struct BadDiff {
    const char* what;
    GraphDiffSpec diff;
    std::vector<std::uint32_t> codes;  // acceptable codes
};

std::vector<BadDiff> badDiffs(std::uint64_t goodOwner) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<BadDiff> cases;
    auto add = [&](const char* what, std::vector<std::uint32_t> codes, auto edit) {
        BadDiff c{what, {}, std::move(codes)};
        c.diff.mesh = 1;
        edit(c.diff);
        cases.push_back(std::move(c));
    };
    add("NaN position", {kErrorNotFinite}, [&](GraphDiffSpec& d) {
        d.vertexIds = {10};
        d.positions = {nan, 0, 0};
    });
    add("infinite move", {kErrorNotFinite}, [&](GraphDiffSpec& d) {
        d.movedIds = {0};
        d.movedPositions = {0, -inf, 0};
    });
    add("NaN move of another client's vertex", {kErrorNotFinite}, [&](GraphDiffSpec& d) {
        d.owner = goodOwner;
        d.movedIds = {0};
        d.movedPositions = {nan, nan, nan};
    });
    add("NaN size", {kErrorNotFinite, kErrorOutOfRange}, [&](GraphDiffSpec& d) {
        d.sizeKind = 1;
        d.sizeIds = {0};
        d.sizeValues = {std::numeric_limits<float>::quiet_NaN()};
    });
    add("duplicate new vertex ids", {kErrorDuplicateId}, [&](GraphDiffSpec& d) {
        d.vertexIds = {20, 20};
        d.positions = {0, 0, 0, 1, 1, 1};
    });
    add("new vertex with an existing id", {kErrorDuplicateId}, [&](GraphDiffSpec& d) {
        d.vertexIds = {1};
        d.positions = {0, 0, 0};
    });
    add("face naming a missing vertex", {kErrorUnknownId, kErrorOutOfRange}, [&](GraphDiffSpec& d) {
        d.firstFaceId = 50;
        d.uniformSize = 3;
        d.faceVertexIds = {0, 1, 4000000000u};
        d.firstImplicitEdgeId = 100;
    });
    add("move of a missing vertex", {kErrorUnknownId, kErrorOutOfRange}, [&](GraphDiffSpec& d) {
        d.movedIds = {99999};
        d.movedPositions = {1, 2, 3};
    });
    add("removal of a missing face", {kErrorUnknownId, kErrorOutOfRange},
        [&](GraphDiffSpec& d) { d.removedFaces = {77}; });
    add("diff for another client's missing mesh", {kErrorUnknownId}, [&](GraphDiffSpec& d) {
        d.mesh = 4242;
        d.owner = goodOwner;
        d.movedIds = {0};
        d.movedPositions = {1, 1, 1};
    });
    add("face size far beyond the payload", {kErrorCountMismatch, kErrorOutOfRange},
        [&](GraphDiffSpec& d) {
            d.firstFaceId = 60;
            d.faceSizes = {0xFFFFFFF0u};
            d.faceVertexIds = {0, 1, 2};
            d.firstImplicitEdgeId = 200;
        });
    add("two ids declared, one position", {kErrorCountMismatch}, [&](GraphDiffSpec& d) {
        d.vertexIds = {30, 31};
        d.positions = {0, 0, 0};
    });
    add("moves: ids and positions disagree", {kErrorCountMismatch}, [&](GraphDiffSpec& d) {
        d.movedIds = {0, 1, 2};
        d.movedPositions = {1, 1, 1};
    });
    add("uniform faces: vertex ids not a multiple", {kErrorCountMismatch}, [&](GraphDiffSpec& d) {
        d.firstFaceId = 70;
        d.uniformSize = 3;
        d.faceVertexIds = {0, 1, 2, 0};
        d.firstImplicitEdgeId = 300;
    });
    add("colours: ids and values disagree", {kErrorCountMismatch}, [&](GraphDiffSpec& d) {
        d.colorKind = 1;
        d.colorIds = {0, 1, 2};
        d.colorRgba = {0xffffffffu};
    });
    add("exact coordinates without enough values", {kErrorCountMismatch}, [&](GraphDiffSpec& d) {
        d.vertexIds = {40};
        d.positions = {0, 0, 0};
        d.exact = {"1/3"};
    });
    return cases;
}

TEST_F(HostileInputTest, NonFiniteNumbersBadIdsAndCountsAreRejected) {
    for (const BadDiff& c : badDiffs(_good.clientInstance())) {
        SCOPED_TRACE(c.what);
        const std::uint64_t sent = seq();
        const std::vector<Reply> errors = _attacker->errorsFor(graphDiffFrame(s(), sent, c.diff));
        ASSERT_TRUE(_attacker->lastSyncAnswered());
        ASSERT_EQ(errors.size(), 1u) << "expected exactly one error";
        EXPECT_EQ(errors[0].offendingSeq, sent);
        EXPECT_NE(std::find(c.codes.begin(), c.codes.end(), errors[0].errorCode), c.codes.end())
            << "error code " << errors[0].errorCode << ": " << errors[0].text;
        EXPECT_FALSE(errors[0].text.empty());
    }
    // Properties: NaN opacity, a zero and a NaN scale.
    const float nanf = std::numeric_limits<float>::quiet_NaN();
    for (const std::string& frame :
         {setMeshPropertiesFrame(s(), seq(), 1, nanf, std::nullopt, std::nullopt),
          setMeshPropertiesFrame(s(), seq(), 1, std::nullopt, 0.0, std::nullopt),
          setMeshPropertiesFrame(s(), seq(), 1, std::nullopt, std::nan(""), std::nullopt),
          createMeshFrame(s(), seq(), 1, "duplicate mesh id")}) {
        EXPECT_EQ(_attacker->errorsFor(frame).size(), 1u);
    }
    expectViewerUnharmed();
}

TEST_F(HostileInputTest, FrameOverTheSizeLimit) {
    // A syntactically valid diff of about 65 MiB, over the 64 MiB limit.
    GraphDiffSpec d;
    d.mesh = 1;
    d.vertexIds.clear();
    d.firstVertexId = 1000;
    d.positions.assign((65u << 20) / 8, 0.5);
    const std::string frame = graphDiffFrame(1, 2, d);
    ASSERT_GT(frame.size(), 64u << 20);
    // The size is checked before anything else, handshake included. A peer without a
    // handshake is used on purpose: moving 65 MiB on a loaded machine can take longer than
    // the heartbeat timeout, which would drop a handshaken peer before its frame is in.
    RawPeer big(_context, _viewer->endpoint());
    big.send(frame);
    std::optional<Reply> error;
    const auto deadline = std::chrono::steady_clock::now() + 120s;
    while (!error && std::chrono::steady_clock::now() < deadline) {
        const std::optional<Reply> r = big.receive(1000ms);
        if (r && r->kind == Reply::Kind::Error)
            error = r;
    }
    ASSERT_TRUE(error.has_value()) << "no answer to the oversize frame";
    EXPECT_EQ(error->errorCode, kErrorFrameTooLarge) << error->text;
    EXPECT_NE(error->text.find("exceeds"), std::string::npos) << error->text;
    expectViewerUnharmed();
}

}  // namespace
}  // namespace nb::harness
