// nubuck-fuzz-seeds <dir>: writes the fuzz seed corpus, one client frame per file. Graph
// frames come from the real client encoder (nb::testing::MeshUpdateEncoder, exactly what
// a session sends); the other messages from the test frame builder. Files named v-NNN-*
// are valid and meant to be applied in name order by one sender (client instance 1,
// session 1) to an empty world; x-* files are invalid on purpose and must be rejected;
// h-* are handshakes, which the fuzz entry decodes but does not apply.
// The committed corpus in tests/fuzz/corpus was written by this program.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "frame_builder.h"
#include "nb/graph.h"
#include "nb/testing.h"

namespace {

using nb::harness::GraphDiffSpec;

class SeedWriter {
public:
    explicit SeedWriter(std::filesystem::path dir) : _dir(std::move(dir)) {}

    void valid(const std::string& name, const std::string& frame) {
        char prefix[16];
        std::snprintf(prefix, sizeof prefix, "v-%03d-", _validCount++);
        write(prefix + name, frame);
    }
    void invalid(const std::string& name, const std::string& frame) { write("x-" + name, frame); }
    // Handshakes belong to the viewer core: the fuzz entry decodes them and applies nothing.
    void handshake(const std::string& name, const std::string& frame) { write("h-" + name, frame); }
    bool ok() const { return _ok; }

private:
    void write(const std::string& name, const std::string& frame) {
        std::ofstream out(_dir / (name + ".bin"), std::ios::binary | std::ios::trunc);
        out.write(frame.data(), std::streamsize(frame.size()));
        if (!out) {
            std::fprintf(stderr, "nubuck-fuzz-seeds: cannot write %s\n", name.c_str());
            _ok = false;
        }
    }
    std::filesystem::path _dir;
    int _validCount = 0;
    bool _ok = true;
};

// A cube with a colour, a size and a label on some elements, and exact coordinates.
nb::Graph cube() {
    nb::Graph g;
    std::vector<nb::VertexId> v;
    for (int i = 0; i < 8; ++i) {
        const nb::Rational x(i & 1), y((i >> 1) & 1), z((i >> 2) & 1);
        v.push_back(g.addVertex(nb::ExactPoint3{x, y, z}));
    }
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {1, 3, 7, 5}, {0, 4, 6, 2}};
    for (const auto& q : quads)
        g.addFace({v[q[0]], v[q[1]], v[q[2]], v[q[3]]});
    // One coordinate that no double represents exactly.
    g.setPosition(v[6], nb::ExactPoint3{nb::Rational(1, 3), nb::Rational(1), nb::Rational(1)});
    g.setColor(v[0], nb::Color{1.0f, 0.0f, 0.0f, 1.0f});
    g.setSize(v[1], 4.0f);
    g.setLabel(v[2], "v2");
    g.setColor(nb::FaceId{0}, nb::Color{0.0f, 0.5f, 1.0f, 1.0f});
    return g;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: nubuck-fuzz-seeds <output-dir>\n");
        return 2;
    }
    const std::filesystem::path dir = argv[1];
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    SeedWriter seeds(dir);
    using namespace nb::harness;
    const std::uint32_t s = 1;
    std::uint64_t seq = 1;

    seeds.valid("create-mesh", createMeshFrame(s, seq++, 1, "cube"));
    // Real client frames: the full cube, a moved vertex, attributes, removals.
    nb::testing::MeshUpdateEncoder encoder(nb::MeshId{1}, s);
    nb::Graph g = cube();
    auto emit = [&](const std::string& name) {
        nb::Result<std::vector<std::string>> frames = encoder.update(g);
        if (!frames) {
            std::fprintf(stderr, "nubuck-fuzz-seeds: %s\n", frames.error().describe().c_str());
            std::exit(1);
        }
        for (const std::string& f : frames.value())
            seeds.valid(name, f);
    };
    emit("graph-cube");
    g.setPosition(nb::VertexId{3}, nb::Vec3{1.5, 1.0, 0.0});
    emit("graph-move");
    g.setColor(nb::EdgeId{2}, nb::Color{0.2f, 0.2f, 0.2f, 1.0f});
    g.setVisible(nb::FaceId{1}, false);
    g.setMasked(nb::EdgeId{0}, true);
    g.setLabel(nb::FaceId{2}, "front");
    emit("graph-attributes");
    g.removeFace(nb::FaceId{5});
    emit("graph-remove-face");
    g.removeVertex(nb::VertexId{7});
    emit("graph-remove-vertex");
    // The encoder numbers its own frames; keep the builder's sequence after them.
    seq += 16;

    seeds.valid("mesh-properties", setMeshPropertiesFrame(s, seq++, 1, 0.5f, 2.0, 7u));
    seeds.valid("apply-transformation", applyTransformationFrame(s, seq++, 1));
    seeds.valid("create-text", createTextFrame(s, seq++, 1, "label", 0.25));
    seeds.valid("create-mesh-2", createMeshFrame(s, seq++, 2, "plane graph"));
    {
        GraphDiffSpec d;  // a plane graph: explicit edges, no faces
        d.mesh = 2;
        d.reset = true;
        d.positions = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
        d.edgeEndpoints = {0, 1, 1, 2, 2, 3, 3, 0, 0, 2};
        seeds.valid("graph-plane", graphDiffFrame(s, seq++, d));
    }
    {
        GraphDiffSpec d;  // chosen ids and a face with an explicit size list
        d.mesh = 2;
        d.vertexIds = {10, 11, 12};
        d.positions = {2, 0, 0, 3, 0, 0, 2, 1, 0};
        d.faceIds = {20};
        d.faceSizes = {3};
        d.faceVertexIds = {10, 11, 12};
        d.firstImplicitEdgeId = 100;
        d.sizeKind = 2;
        d.sizeIds = {100};
        d.sizeValues = {3.0f};
        seeds.valid("graph-chosen-ids", graphDiffFrame(s, seq++, d));
    }
    seeds.valid("log", logFrame(s, seq++, "hello from the corpus %s %n"));
    seeds.valid("register-operator", registerOperatorFrame(s, seq++, 1, "Seed operator"));
    seeds.valid("query-sync", queryFrame(s, seq++, 1, QueryKind::Sync));
    seeds.valid("query-hash", queryFrame(s, seq++, 2, QueryKind::WorldHash));
    seeds.valid("query-snapshot", queryFrame(s, seq++, 3, QueryKind::Snapshot));
    seeds.valid("heartbeat", heartbeatFrame(s, seq++));
    seeds.valid("destroy-mesh-2", destroyMeshFrame(s, seq++, 2));

    // Invalid on purpose (each against the world the valid seeds leave behind).
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    {
        GraphDiffSpec d;
        d.mesh = 1;
        d.vertexIds = {50};
        d.positions = {nan, 0, 0};
        seeds.invalid("nan-position", graphDiffFrame(s, seq++, d));
        d.positions = {0, inf, 0};
        seeds.invalid("inf-position", graphDiffFrame(s, seq++, d));
        d.positions = {0, 0};  // declared one vertex, two numbers
        seeds.invalid("short-positions", graphDiffFrame(s, seq++, d));
        d.vertexIds = {60, 60};
        d.positions = {0, 0, 0, 1, 1, 1};
        seeds.invalid("duplicate-vertex-ids", graphDiffFrame(s, seq++, d));
        d.vertexIds = {0};  // vertex 0 exists
        d.positions = {0, 0, 0};
        seeds.invalid("existing-vertex-id", graphDiffFrame(s, seq++, d));
    }
    {
        GraphDiffSpec d;
        d.mesh = 1;
        d.uniformSize = 3;
        d.firstFaceId = 90;
        d.faceVertexIds = {0, 1, 4000000000u};
        d.firstImplicitEdgeId = 500;
        seeds.invalid("face-unknown-vertex", graphDiffFrame(s, seq++, d));
        d.faceVertexIds = {0, 1, 2, 3, 4, 5, 6};  // 7 ids for faces of 3
        seeds.invalid("face-count-mismatch", graphDiffFrame(s, seq++, d));
        d.uniformSize = 0;
        d.faceSizes = {1000000};
        d.faceVertexIds = {0, 1, 2};
        seeds.invalid("face-size-beyond-payload", graphDiffFrame(s, seq++, d));
    }
    {
        GraphDiffSpec d;
        d.mesh = 1;
        d.movedIds = {0, 1};
        d.movedPositions = {0, 0, 0};
        seeds.invalid("moves-count-mismatch", graphDiffFrame(s, seq++, d));
        d.movedIds = {123456};
        seeds.invalid("move-unknown-vertex", graphDiffFrame(s, seq++, d));
        d.movedIds = {};
        d.movedPositions = {};
        d.colorKind = 1;
        d.colorIds = {0, 1, 2};
        d.colorRgba = {0xff0000ffu};
        seeds.invalid("colors-count-mismatch", graphDiffFrame(s, seq++, d));
    }
    {
        GraphDiffSpec d;
        d.mesh = 77;  // no such mesh
        d.positions = {0, 0, 0};
        seeds.invalid("unknown-mesh", graphDiffFrame(s, seq++, d));
    }
    seeds.invalid("duplicate-mesh", createMeshFrame(s, seq++, 1, "again"));
    seeds.invalid("nan-opacity",
                  setMeshPropertiesFrame(s, seq++, 1, float(nan), std::nullopt, std::nullopt));
    seeds.invalid("negative-scale",
                  setMeshPropertiesFrame(s, seq++, 1, std::nullopt, -1.0, std::nullopt));
    seeds.handshake("hello", helloFrame(1, 42, "another client"));
    seeds.handshake("wrong-version-hello", helloFrame(1, 42, "future client", 99));
    seeds.invalid("garbage", std::string("\xff\xff\xff\xff\x0f garbage", 10));
    return seeds.ok() ? 0 : 1;
}
