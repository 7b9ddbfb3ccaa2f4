#include "nb/ops/mesh_io.h"

#include <gtest/gtest.h>

#include <stdlib.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "nb/ops/platonic_solids.h"
#include "nb/ops/random_points.h"

namespace nb::ops {
namespace {

PolyMesh roundTrip(const PolyMesh& mesh, MeshFormat format) {
    std::stringstream s;
    writeMesh(mesh, s, format);
    return readMesh(s, format, "memory");
}

PolyMesh coloredSolid() {
    auto mesh = *platonicSolid(PlatonicSolid::Dodecahedron, "2/3");
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
        mesh.faceColors.push_back(0x10203000u + static_cast<Rgba>(f));
    }
    for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
        mesh.vertexColors.push_back(0xff0000ffu | (static_cast<Rgba>(v) << 8));
    }
    mesh.edges.push_back({0, 7});  // a free edge (not implied by the faces)
    return mesh;
}

TEST(GeomFormat, RoundTripKeepsExactCoordinatesColoursEdgesAndFaces) {
    const auto mesh = coloredSolid();
    const auto back = roundTrip(mesh, MeshFormat::Geom);
    EXPECT_EQ(back.positions, mesh.positions);
    EXPECT_EQ(back.exact, mesh.exact);
    EXPECT_EQ(back.faces, mesh.faces);
    EXPECT_EQ(back.edges, mesh.edges);
    EXPECT_EQ(back.faceColors, mesh.faceColors);
    EXPECT_EQ(back.vertexColors, mesh.vertexColors);
}

TEST(GeomFormat, RoundTripOfRandomPointsIsBitExact) {
    const auto mesh = randomPoints({PointDomain::Paraboloid, 200, 3.0, 17}).mesh;  // exact heights
    const auto back = roundTrip(mesh, MeshFormat::Geom);
    EXPECT_EQ(back.positions, mesh.positions);
    EXPECT_EQ(back.exact, mesh.exact);
}

TEST(GeomFormat, MeshWithoutExactOrColours) {
    PolyMesh mesh;
    mesh.addVertex({0.1, 0.2, 0.3});
    mesh.addVertex({1, 0, 0});
    mesh.edges.push_back({0, 1});
    const auto back = roundTrip(mesh, MeshFormat::Geom);
    EXPECT_FALSE(back.hasExact());
    EXPECT_EQ(back.positions, mesh.positions);
    EXPECT_EQ(back.edges, mesh.edges);
}

TEST(ObjOffFormats, RoundTripKeepsDoublesAndFacesAndSaysWhatIsLost) {
    const auto mesh = coloredSolid();
    for (auto format : {MeshFormat::Obj, MeshFormat::Off}) {
        std::stringstream s;
        const auto lost = writeMesh(mesh, s, format);
        EXPECT_NE(lost.find("exact coordinates are not kept"), std::string::npos);
        const auto back = readMesh(s, format, "memory");
        EXPECT_EQ(back.positions, mesh.positions);
        EXPECT_EQ(back.faces, mesh.faces);
        EXPECT_FALSE(back.hasExact());
        EXPECT_EQ(back.vertexColors.size(), mesh.vertexCount());
    }
}

TEST(Files, SaveAndLoadThroughTheFileSystem) {
    // A private directory per run, so parallel test processes never collide.
    std::string pattern = (std::filesystem::temp_directory_path() / "nb_ops_io_XXXXXX").string();
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    const std::filesystem::path dir = pattern;
    std::filesystem::create_directories(dir);
    const auto mesh = *platonicSolid(PlatonicSolid::Cube, "1/7");
    for (const char* name : {"cube.geom", "cube.OBJ", "cube.off"}) {
        writeMesh(mesh, dir / name);
        const auto back = readMesh(dir / name);
        EXPECT_EQ(back.faces, mesh.faces) << name;
    }
    EXPECT_EQ(readMesh(dir / "cube.geom").exact, mesh.exact);
    EXPECT_THROW(writeMesh(mesh, dir / "cube.ply"), MeshFileError);
    EXPECT_THROW(writeMesh(mesh, dir / "cube.txt"), MeshFileError);
    EXPECT_THROW(readMesh(dir / "missing.obj"), MeshFileError);
    EXPECT_THROW(writeMesh(mesh, dir / "no_such_dir" / "x.obj"), MeshFileError);
    std::filesystem::remove_all(dir);
}

TEST(PlyFormat, AsciiWithColoursAndExtraElements) {
    std::stringstream s(
        "ply\nformat ascii 1.0\ncomment made by hand\nelement vertex 4\nproperty float x\n"
        "property float y\nproperty float z\nproperty uchar red\nproperty uchar green\n"
        "property uchar blue\nelement face 2\nproperty list uchar int vertex_indices\n"
        "property uchar flags\nelement material 1\nproperty float shine\nend_header\n"
        "0 0 0 255 0 0\n1 0 0 0 255 0\n1 1 0 0 0 255\n0 1 0 9 9 9\n3 0 1 2 7\n3 0 2 3 7\n0.5\n");
    const auto mesh = readMesh(s, MeshFormat::Ply, "hand.ply");
    ASSERT_EQ(mesh.vertexCount(), 4u);
    EXPECT_EQ(mesh.faces.size(), 2u);
    EXPECT_EQ(mesh.vertexColors[0], 0xff0000ffu);
    EXPECT_EQ(mesh.positions[2], (Vec3{1, 1, 0}));
}

template <class T>
void put(std::string& out, T value, bool bigEndian) {
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    if (bigEndian) {
        std::reverse(bytes, bytes + sizeof(T));
    }
    out.append(bytes, sizeof(T));
}

TEST(PlyFormat, BinaryBothEndiannesses) {
    for (bool big : {false, true}) {
        std::string data = std::string("ply\nformat ") +
                           (big ? "binary_big_endian" : "binary_little_endian") +
                           " 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
                           "property double z\nelement face 1\n"
                           "property list uchar uint vertex_indices\nend_header\n";
        for (double v : {0.0, 0.0, 0.0, 1.5, 0.0, 0.0, 0.0, 2.25, -1.0}) {
            put(data, v, big);
        }
        put<std::uint8_t>(data, 3, big);
        for (std::uint32_t i : {0u, 1u, 2u}) {
            put(data, i, big);
        }
        std::stringstream s(data);
        const auto mesh = readMesh(s, MeshFormat::Ply, "bin.ply");
        ASSERT_EQ(mesh.vertexCount(), 3u);
        EXPECT_EQ(mesh.positions[2], (Vec3{0, 2.25, -1}));
        EXPECT_EQ(mesh.faces, (std::vector<std::vector<std::uint32_t>>{{0, 1, 2}}));
    }
}

TEST(PlyFormat, TruncatedBinaryNamesTheByte) {
    std::string data =
        "ply\nformat binary_little_endian 1.0\nelement vertex 2\nproperty float x\n"
        "property float y\nproperty float z\nend_header\n";
    put(data, 1.0f, false);
    std::stringstream s(data);
    try {
        readMesh(s, MeshFormat::Ply, "short.ply");
        FAIL() << "no error";
    } catch (const MeshFileError& e) {
        EXPECT_NE(std::string(e.what()).find("at byte 4"), std::string::npos) << e.what();
    }
}

struct MalformedCase {
    const char* name;
    MeshFormat format;
    const char* text;
    std::size_t line;
    const char* mentions;
};

class MalformedFile : public ::testing::TestWithParam<MalformedCase> {};

TEST_P(MalformedFile, GivesALineNumberedError) {
    const auto c = GetParam();
    std::stringstream s(c.text);
    try {
        readMesh(s, c.format, "bad");
        FAIL() << "no error for " << c.name;
    } catch (const MeshFileError& e) {
        EXPECT_EQ(e.line(), c.line) << e.what();
        EXPECT_NE(std::string(e.what()).find(c.mentions), std::string::npos) << e.what();
        EXPECT_EQ(std::string(e.what()).rfind("bad:" + std::to_string(c.line) + ": ", 0), 0u)
            << e.what();
    }
}

INSTANTIATE_TEST_SUITE_P(
    Table, MalformedFile,
    ::testing::Values(
        MalformedCase{"ObjBadNumber", MeshFormat::Obj, "v 0 0 0\nv 1 x 0\n", 2, "'x'"},
        MalformedCase{"ObjIndexOutOfRange", MeshFormat::Obj, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n",
                      4, "out of range"},
        MalformedCase{"ObjZeroIndex", MeshFormat::Obj, "v 0 0 0\nf 0 1 1\n", 2, "out of range"},
        MalformedCase{"ObjShortFace", MeshFormat::Obj, "v 0 0 0\nv 1 0 0\n# c\n\nf 1 2\n", 5,
                      "at least 3"},
        MalformedCase{"ObjUnknown", MeshFormat::Obj, "v 0 0 0\nbogus 1\n", 2, "unknown statement"},
        MalformedCase{"ObjNotFinite", MeshFormat::Obj, "v 0 0 inf\n", 1, "not finite"},
        MalformedCase{"OffHeader", MeshFormat::Off, "OFX\n3 1 0\n", 1, "expected 'OFF'"},
        MalformedCase{"OffHugeCount", MeshFormat::Off, "OFF\n999999999999 1 0\n", 2,
                      "exceeds the limit"},
        MalformedCase{"OffTruncated", MeshFormat::Off, "OFF\n3 1 0\n0 0 0\n1 0 0\n", 4,
                      "ends after 2 of 3 vertices"},
        MalformedCase{"OffFaceCount", MeshFormat::Off, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n",
                      6, "declares 4"},
        MalformedCase{"OffRepeat", MeshFormat::Off, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 0 2\n", 6,
                      "repeats vertex"},
        MalformedCase{"PlyNoEnd", MeshFormat::Ply, "ply\nformat ascii 1.0\nelement vertex 1\n", 3,
                      "end_header"},
        MalformedCase{
            "PlyBadIndex", MeshFormat::Ply,
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
            "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
            "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n",
            13, "vertex 5"},
        MalformedCase{
            "PlyNoZ", MeshFormat::Ply,
            "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
            "end_header\n0 0\n",
            6, "'z'"},
        MalformedCase{"GeomVersion", MeshFormat::Geom, "nubuck-geom 2\n", 1, "version"},
        MalformedCase{"GeomBadRational", MeshFormat::Geom,
                      "nubuck-geom 1\nvertices 1 exact\n0.5 0 0 1/2 0 0/0\n", 3, "'0/0'"},
        MalformedCase{"GeomDisagree", MeshFormat::Geom,
                      "nubuck-geom 1\nvertices 1 exact\n0.25 0 0 1/2 0 0\n", 3, "disagrees"},
        MalformedCase{"GeomFieldCount", MeshFormat::Geom,
                      "nubuck-geom 1\nvertices 1 colors\n0 0 0\n", 3, "needs 4 fields"},
        MalformedCase{"GeomBadColour", MeshFormat::Geom,
                      "nubuck-geom 1\nvertices 1 colors\n0 0 0 red\n", 3, "0xRRGGBBAA"},
        MalformedCase{"GeomEdge", MeshFormat::Geom,
                      "nubuck-geom 1\nvertices 1\n0 0 0\nedges 1\n0 3\n", 5, "two different"},
        MalformedCase{"GeomNoEnd", MeshFormat::Geom,
                      "nubuck-geom 1\nvertices 0\nedges 0\nfaces 0\n", 4, "'end'"},
        MalformedCase{"GeomFlag", MeshFormat::Geom, "nubuck-geom 1\nvertices 0 shiny\n", 2,
                      "unknown flag"}),
    [](const auto& testInfo) { return std::string(testInfo.param.name); });

}  // namespace
}  // namespace nb::ops
