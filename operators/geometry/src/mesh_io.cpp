#include "nb/ops/mesh_io.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <fstream>
#include <sstream>

#include "line_reader.h"
#include "nb/ops/rational_text.h"

namespace nb::ops {

MeshFileError::MeshFileError(std::string source, std::size_t line, const std::string& message)
    : std::runtime_error(line > 0 ? source + ":" + std::to_string(line) + ": " + message
                                  : source + ": " + message),
      _line(line),
      _message(message) {}

namespace {

using io::LineReader;
using Tokens = std::vector<std::string_view>;

// Shortest text that reads back as the same double.
std::string formatDouble(double value) {
    std::array<char, 32> buffer{};
    const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    return std::string(buffer.data(), end);
}

std::string formatColor(Rgba c) {
    std::array<char, 16> buffer{};
    std::snprintf(buffer.data(), buffer.size(), "0x%08x", static_cast<unsigned>(c));
    return buffer.data();
}

Rgba packColor(double r, double g, double b, double a) {
    auto byte = [](double u) { return static_cast<Rgba>(std::clamp(u, 0.0, 1.0) * 255.0 + 0.5); };
    return (byte(r) << 24) | (byte(g) << 16) | (byte(b) << 8) | byte(a);
}

// Colour components given as 0..255 integers or as 0..1 fractions (OFF allows both).
Rgba colorFromComponents(const LineReader& reader, const Tokens& t, std::size_t first) {
    const std::size_t n = t.size() - first;
    if (n != 3 && n != 4) {
        reader.fail("expected 3 or 4 colour components, found " + std::to_string(n));
    }
    bool integral = true;
    std::array<double, 4> c = {0, 0, 0, 1};
    for (std::size_t k = 0; k < n; ++k) {
        integral = integral && t[first + k].find_first_of(".eE") == std::string_view::npos;
        c[k] = reader.number(t[first + k], "colour component");
    }
    if (integral) {
        for (std::size_t k = 0; k < n; ++k) {
            c[k] /= 255.0;
        }
    }
    return packColor(c[0], c[1], c[2], c[3]);
}

// ---- OBJ ------------------------------------------------------------------------------

std::uint32_t objIndex(const LineReader& reader, std::string_view token, std::size_t vertexCount) {
    const auto slash = token.find('/');
    const auto index = reader.integer(token.substr(0, slash), "vertex index");
    std::int64_t zeroBased = index > 0 ? index - 1 : static_cast<std::int64_t>(vertexCount) + index;
    if (index == 0 || zeroBased < 0 || zeroBased >= static_cast<std::int64_t>(vertexCount)) {
        reader.fail("vertex index " + std::to_string(index) + " is out of range (" +
                    std::to_string(vertexCount) + " vertices so far)");
    }
    return static_cast<std::uint32_t>(zeroBased);
}

PolyMesh readObj(std::istream& in, const std::string& source) {
    LineReader reader(in, source);
    PolyMesh mesh;
    std::vector<std::optional<Rgba>> colors;
    bool anyColor = false;
    Tokens t;
    static constexpr std::array<std::string_view, 16> kIgnored = {
        "vt", "vn",     "vp",  "g",    "o",    "s",    "usemtl", "mtllib",
        "p",  "cstype", "deg", "curv", "surf", "parm", "end",    "mg"};
    while (reader.next(t)) {
        const auto kw = t[0];
        if (kw == "v") {
            if (t.size() != 4 && t.size() != 5 && t.size() != 7) {
                reader.fail("a vertex needs x y z [w] or x y z r g b, found " +
                            std::to_string(t.size() - 1) + " values");
            }
            Vec3 p{reader.number(t[1], "x"), reader.number(t[2], "y"), reader.number(t[3], "z")};
            if (t.size() == 5) {
                const double w = reader.number(t[4], "w");
                if (w == 0.0) {
                    reader.fail("vertex weight w is zero");
                }
                p = {p.x / w, p.y / w, p.z / w};
            }
            if (mesh.positions.size() >= kMaxFileVertices) {
                reader.fail("more than " + std::to_string(kMaxFileVertices) + " vertices");
            }
            mesh.positions.push_back(p);
            if (t.size() == 7) {
                colors.emplace_back(packColor(reader.number(t[4], "red"),
                                              reader.number(t[5], "green"),
                                              reader.number(t[6], "blue"), 1.0));
                anyColor = true;
            } else {
                colors.emplace_back();
            }
        } else if (kw == "f") {
            std::vector<std::uint32_t> face;
            for (std::size_t k = 1; k < t.size(); ++k) {
                face.push_back(objIndex(reader, t[k], mesh.positions.size()));
            }
            io::checkFace(reader, face, mesh.positions.size());
            if (mesh.faces.size() >= kMaxFileFaces) {
                reader.fail("more than " + std::to_string(kMaxFileFaces) + " faces");
            }
            mesh.faces.push_back(std::move(face));
        } else if (kw == "l") {
            if (t.size() < 3) {
                reader.fail("a line needs at least 2 vertices");
            }
            for (std::size_t k = 1; k + 1 < t.size(); ++k) {
                const auto a = objIndex(reader, t[k], mesh.positions.size());
                const auto b = objIndex(reader, t[k + 1], mesh.positions.size());
                if (a == b) {
                    reader.fail("a line repeats vertex " + std::to_string(a + 1));
                }
                mesh.edges.push_back({a, b});
            }
        } else if (std::find(kIgnored.begin(), kIgnored.end(), kw) == kIgnored.end()) {
            reader.fail("unknown statement '" + std::string(kw.substr(0, 40)) + "'");
        }
    }
    if (anyColor) {
        for (const auto& c : colors) {
            mesh.vertexColors.push_back(c.value_or(0xffffffffu));
        }
    }
    return mesh;
}

void writeObj(const PolyMesh& mesh, std::ostream& out) {
    out << "# Wavefront OBJ written by Nubuck\n";
    const bool colors = !mesh.vertexColors.empty();
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const auto& p = mesh.positions[i];
        out << "v " << formatDouble(p.x) << ' ' << formatDouble(p.y) << ' ' << formatDouble(p.z);
        if (colors) {
            const Rgba c = mesh.vertexColors[i];
            out << ' ' << formatDouble(((c >> 24) & 0xff) / 255.0) << ' '
                << formatDouble(((c >> 16) & 0xff) / 255.0) << ' '
                << formatDouble(((c >> 8) & 0xff) / 255.0);
        }
        out << '\n';
    }
    for (const auto& f : mesh.faces) {
        out << 'f';
        for (auto v : f) {
            out << ' ' << v + 1;
        }
        out << '\n';
    }
    for (const auto& e : mesh.edges) {
        out << "l " << e[0] + 1 << ' ' << e[1] + 1 << '\n';
    }
}

// ---- OFF ------------------------------------------------------------------------------

PolyMesh readOff(std::istream& in, const std::string& source) {
    LineReader reader(in, source);
    Tokens t;
    if (!reader.next(t)) {
        reader.fail("empty file, expected an OFF header");
    }
    const auto header = t[0];
    if (header != "OFF" && header != "COFF") {
        reader.fail("expected 'OFF' or 'COFF', found '" + std::string(header.substr(0, 40)) + "'");
    }
    Tokens counts(t.begin() + 1, t.end());
    if (counts.empty()) {
        if (!reader.next(t)) {
            reader.fail("missing vertex and face counts");
        }
        counts = t;
    }
    if (counts.size() != 3 && counts.size() != 2) {
        reader.fail("expected 'vertices faces edges' counts");
    }
    const auto nv = reader.count(counts[0], "vertex count", kMaxFileVertices);
    const auto nf = reader.count(counts[1], "face count", kMaxFileFaces);
    PolyMesh mesh;
    mesh.positions.reserve(nv);
    for (std::size_t i = 0; i < nv; ++i) {
        if (!reader.next(t)) {
            reader.fail("file ends after " + std::to_string(i) + " of " + std::to_string(nv) +
                        " vertices");
        }
        if (t.size() != 3 && t.size() != 6 && t.size() != 7) {
            reader.fail("a vertex needs x y z [r g b [a]], found " + std::to_string(t.size()) +
                        " values");
        }
        mesh.positions.push_back(
            {reader.number(t[0], "x"), reader.number(t[1], "y"), reader.number(t[2], "z")});
        if (t.size() > 3) {
            mesh.vertexColors.resize(i, 0xffffffffu);
            mesh.vertexColors.push_back(colorFromComponents(reader, t, 3));
        } else if (!mesh.vertexColors.empty()) {
            mesh.vertexColors.push_back(0xffffffffu);
        }
    }
    if (!mesh.vertexColors.empty()) {
        mesh.vertexColors.resize(nv, 0xffffffffu);
    }
    for (std::size_t f = 0; f < nf; ++f) {
        if (!reader.next(t)) {
            reader.fail("file ends after " + std::to_string(f) + " of " + std::to_string(nf) +
                        " faces");
        }
        const auto n = reader.count(t[0], "face size", 1'000'000);
        if (t.size() < 1 + n) {
            reader.fail("face declares " + std::to_string(n) + " vertices but lists " +
                        std::to_string(t.size() - 1));
        }
        std::vector<std::uint32_t> face;
        for (std::size_t k = 0; k < n; ++k) {
            face.push_back(static_cast<std::uint32_t>(
                reader.count(t[1 + k], "vertex index", kMaxFileVertices)));
        }
        io::checkFace(reader, face, nv);
        if (t.size() > 1 + n) {
            mesh.faceColors.resize(f, 0xffffffffu);
            mesh.faceColors.push_back(colorFromComponents(reader, t, 1 + n));
        } else if (!mesh.faceColors.empty()) {
            mesh.faceColors.push_back(0xffffffffu);
        }
        mesh.faces.push_back(std::move(face));
    }
    if (!mesh.faceColors.empty()) {
        mesh.faceColors.resize(nf, 0xffffffffu);
    }
    if (reader.next(t)) {
        reader.fail("unexpected data after the last face");
    }
    return mesh;
}

void writeOff(const PolyMesh& mesh, std::ostream& out) {
    const bool colors = !mesh.vertexColors.empty();
    out << (colors ? "COFF\n" : "OFF\n");
    out << mesh.positions.size() << ' ' << mesh.faces.size() << ' ' << mesh.edgeCount() << '\n';
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const auto& p = mesh.positions[i];
        out << formatDouble(p.x) << ' ' << formatDouble(p.y) << ' ' << formatDouble(p.z);
        if (colors) {
            const Rgba c = mesh.vertexColors[i];
            out << ' ' << ((c >> 24) & 0xff) << ' ' << ((c >> 16) & 0xff) << ' '
                << ((c >> 8) & 0xff) << ' ' << (c & 0xff);
        }
        out << '\n';
    }
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
        out << mesh.faces[f].size();
        for (auto v : mesh.faces[f]) {
            out << ' ' << v;
        }
        if (!mesh.faceColors.empty()) {
            const Rgba c = mesh.faceColors[f];
            out << ' ' << ((c >> 24) & 0xff) << ' ' << ((c >> 16) & 0xff) << ' '
                << ((c >> 8) & 0xff) << ' ' << (c & 0xff);
        }
        out << '\n';
    }
}

// ---- GEOM (operators/GEOM_FORMAT.md) --------------------------------------------------

Rgba geomColor(const LineReader& reader, std::string_view token) {
    if (token.size() != 10 || token.substr(0, 2) != "0x") {
        reader.fail("expected a colour 0xRRGGBBAA, found '" + std::string(token.substr(0, 40)) +
                    "'");
    }
    Rgba value = 0;
    const auto [ptr, ec] = std::from_chars(token.data() + 2, token.data() + 10, value, 16);
    if (ec != std::errc() || ptr != token.data() + 10) {
        reader.fail("expected a colour 0xRRGGBBAA, found '" + std::string(token) + "'");
    }
    return value;
}

// Section header "<name> <count> [flags...]"; returns the count and the flags.
std::size_t geomSection(LineReader& reader, Tokens& t, std::string_view name, std::size_t limit,
                        std::vector<std::string_view>& flags,
                        std::initializer_list<std::string_view> allowed) {
    if (!reader.next(t)) {
        reader.fail("file ends before the '" + std::string(name) + "' section");
    }
    if (t[0] != name || t.size() < 2) {
        reader.fail("expected '" + std::string(name) + " <count>', found '" +
                    std::string(t[0].substr(0, 40)) + "'");
    }
    flags.assign(t.begin() + 2, t.end());
    for (auto f : flags) {
        if (std::find(allowed.begin(), allowed.end(), f) == allowed.end()) {
            reader.fail("unknown flag '" + std::string(f.substr(0, 40)) + "' for section '" +
                        std::string(name) + "'");
        }
    }
    return reader.count(t[1], "count", limit);
}

bool hasFlag(const std::vector<std::string_view>& flags, std::string_view f) {
    return std::find(flags.begin(), flags.end(), f) != flags.end();
}

PolyMesh readGeom(std::istream& in, const std::string& source) {
    LineReader reader(in, source);
    Tokens t;
    if (!reader.next(t) || t[0] != "nubuck-geom") {
        reader.fail("not a .geom file: the first line must be 'nubuck-geom 1'");
    }
    if (t.size() != 2 || t[1] != "1") {
        reader.fail("unsupported .geom version '" +
                    (t.size() > 1 ? std::string(t[1].substr(0, 20)) : std::string()) +
                    "' (this reader knows version 1)");
    }
    PolyMesh mesh;
    std::vector<std::string_view> flags;
    const auto nv =
        geomSection(reader, t, "vertices", kMaxFileVertices, flags, {"exact", "colors"});
    const bool exact = hasFlag(flags, "exact");
    const bool vertexColors = hasFlag(flags, "colors");
    const std::size_t expected = 3 + (exact ? 3 : 0) + (vertexColors ? 1 : 0);
    for (std::size_t i = 0; i < nv; ++i) {
        if (!reader.next(t)) {
            reader.fail("file ends after " + std::to_string(i) + " of " + std::to_string(nv) +
                        " vertices");
        }
        if (t.size() != expected) {
            reader.fail("a vertex line needs " + std::to_string(expected) + " fields, found " +
                        std::to_string(t.size()));
        }
        const Vec3 p{reader.number(t[0], "x"), reader.number(t[1], "y"), reader.number(t[2], "z")};
        std::optional<ExactPoint3> e;
        if (exact) {
            std::array<std::string, 3> c;
            for (int k = 0; k < 3; ++k) {
                const auto canonical = rational::canonical(t[3 + k]);
                if (!canonical) {
                    reader.fail("expected an exact rational p or p/q, found '" +
                                std::string(t[3 + k].substr(0, 40)) + "'");
                }
                c[k] = *canonical;
                const double drawn = k == 0 ? p.x : k == 1 ? p.y : p.z;
                const double value = rational::toDouble(c[k]);
                if (std::fabs(drawn - value) > 1e-9 * std::max(1.0, std::fabs(value))) {
                    reader.fail("drawing coordinate " + std::string(t[k]) +
                                " disagrees with the exact value " + c[k]);
                }
            }
            e = ExactPoint3{c[0], c[1], c[2]};
        }
        mesh.addVertex(p, e);
        if (vertexColors) {
            mesh.vertexColors.push_back(geomColor(reader, t.back()));
        }
    }
    const auto ne = geomSection(reader, t, "edges", kMaxFileFaces, flags, {});
    for (std::size_t i = 0; i < ne; ++i) {
        if (!reader.next(t)) {
            reader.fail("file ends after " + std::to_string(i) + " of " + std::to_string(ne) +
                        " edges");
        }
        if (t.size() != 2) {
            reader.fail("an edge line needs 2 vertex indices, found " + std::to_string(t.size()));
        }
        const auto a = reader.count(t[0], "vertex index", kMaxFileVertices);
        const auto b = reader.count(t[1], "vertex index", kMaxFileVertices);
        if (a >= nv || b >= nv || a == b) {
            reader.fail("edge " + std::to_string(a) + " " + std::to_string(b) +
                        " needs two different vertices below " + std::to_string(nv));
        }
        mesh.edges.push_back({static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(b)});
    }
    const auto nf = geomSection(reader, t, "faces", kMaxFileFaces, flags, {"colors"});
    const bool faceColors = hasFlag(flags, "colors");
    for (std::size_t f = 0; f < nf; ++f) {
        if (!reader.next(t)) {
            reader.fail("file ends after " + std::to_string(f) + " of " + std::to_string(nf) +
                        " faces");
        }
        const auto n = reader.count(t[0], "face size", 1'000'000);
        if (t.size() != 1 + n + (faceColors ? 1 : 0)) {
            reader.fail("face declares " + std::to_string(n) + " vertices" +
                        (faceColors ? " and a colour" : "") + " but the line has " +
                        std::to_string(t.size() - 1) + " fields after the size");
        }
        std::vector<std::uint32_t> face;
        for (std::size_t k = 0; k < n; ++k) {
            face.push_back(static_cast<std::uint32_t>(
                reader.count(t[1 + k], "vertex index", kMaxFileVertices)));
        }
        io::checkFace(reader, face, nv);
        mesh.faces.push_back(std::move(face));
        if (faceColors) {
            mesh.faceColors.push_back(geomColor(reader, t.back()));
        }
    }
    if (!reader.next(t) || t.size() != 1 || t[0] != "end") {
        reader.fail("expected 'end' after the faces");
    }
    if (reader.next(t)) {
        reader.fail("unexpected data after 'end'");
    }
    return mesh;
}

void writeGeom(const PolyMesh& mesh, std::ostream& out) {
    out << "nubuck-geom 1\n";
    out << "vertices " << mesh.positions.size() << (mesh.hasExact() ? " exact" : "")
        << (mesh.vertexColors.empty() ? "" : " colors") << '\n';
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        const auto& p = mesh.positions[i];
        out << formatDouble(p.x) << ' ' << formatDouble(p.y) << ' ' << formatDouble(p.z);
        if (mesh.hasExact()) {
            out << ' ' << mesh.exact[i].x << ' ' << mesh.exact[i].y << ' ' << mesh.exact[i].z;
        }
        if (!mesh.vertexColors.empty()) {
            out << ' ' << formatColor(mesh.vertexColors[i]);
        }
        out << '\n';
    }
    out << "edges " << mesh.edges.size() << '\n';
    for (const auto& e : mesh.edges) {
        out << e[0] << ' ' << e[1] << '\n';
    }
    out << "faces " << mesh.faces.size() << (mesh.faceColors.empty() ? "" : " colors") << '\n';
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
        out << mesh.faces[f].size();
        for (auto v : mesh.faces[f]) {
            out << ' ' << v;
        }
        if (!mesh.faceColors.empty()) {
            out << ' ' << formatColor(mesh.faceColors[f]);
        }
        out << '\n';
    }
    out << "end\n";
}

}  // namespace

std::optional<MeshFormat> formatFromPath(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".obj") {
        return MeshFormat::Obj;
    }
    if (ext == ".off") {
        return MeshFormat::Off;
    }
    if (ext == ".ply") {
        return MeshFormat::Ply;
    }
    if (ext == ".geom") {
        return MeshFormat::Geom;
    }
    return std::nullopt;
}

PolyMesh readMesh(std::istream& in, MeshFormat format, const std::string& source) {
    PolyMesh mesh;
    switch (format) {
        case MeshFormat::Obj:
            mesh = readObj(in, source);
            break;
        case MeshFormat::Off:
            mesh = readOff(in, source);
            break;
        case MeshFormat::Ply:
            mesh = io::readPly(in, source);
            break;
        case MeshFormat::Geom:
            mesh = readGeom(in, source);
            break;
    }
    if (const auto problem = mesh.validate(); !problem.empty()) {
        throw MeshFileError(source, 0, problem);
    }
    return mesh;
}

PolyMesh readMesh(const std::filesystem::path& path) {
    const auto format = formatFromPath(path);
    if (!format) {
        throw MeshFileError(path.string(), 0,
                            "unknown file type '" + path.extension().string() +
                                "' (known: .obj, .off, .ply, .geom)");
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw MeshFileError(path.string(), 0, "cannot open the file for reading");
    }
    return readMesh(in, *format, path.string());
}

std::string writeMesh(const PolyMesh& mesh, std::ostream& out, MeshFormat format) {
    if (const auto problem = mesh.validate(); !problem.empty()) {
        throw MeshFileError("mesh", 0, "cannot save an invalid mesh: " + problem);
    }
    std::string lost;
    switch (format) {
        case MeshFormat::Obj:
            writeObj(mesh, out);
            if (mesh.hasExact()) {
                lost = "exact coordinates are not kept by .obj (save .geom to keep them)";
            }
            if (!mesh.faceColors.empty()) {
                lost += std::string(lost.empty() ? "" : "; ") + "face colours are not kept by .obj";
            }
            break;
        case MeshFormat::Off:
            writeOff(mesh, out);
            if (mesh.hasExact()) {
                lost = "exact coordinates are not kept by .off (save .geom to keep them)";
            }
            if (!mesh.edges.empty()) {
                lost += std::string(lost.empty() ? "" : "; ") + std::to_string(mesh.edges.size()) +
                        " edge(s) outside faces are not kept by .off";
            }
            break;
        case MeshFormat::Ply:
            throw MeshFileError("mesh", 0,
                                "saving .ply is not supported (use .obj, .off or .geom)");
        case MeshFormat::Geom:
            writeGeom(mesh, out);
            break;
    }
    return lost;
}

std::string writeMesh(const PolyMesh& mesh, const std::filesystem::path& path) {
    const auto format = formatFromPath(path);
    if (!format) {
        throw MeshFileError(
            path.string(), 0,
            "unknown file type '" + path.extension().string() + "' (save as .obj, .off or .geom)");
    }
    if (*format == MeshFormat::Ply) {
        throw MeshFileError(path.string(), 0,
                            "saving .ply is not supported (use .obj, .off or .geom)");
    }
    std::ostringstream buffer;
    const auto lost = writeMesh(mesh, buffer, *format);
    // Write to a temporary and rename, so a failed save never truncates an existing file.
    const auto temporary = std::filesystem::path(path.string() + ".tmp");
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        if (!out) {
            throw MeshFileError(path.string(), 0, "cannot open the file for writing");
        }
        out << buffer.str();
        out.flush();
        if (!out) {
            std::error_code ignored;
            std::filesystem::remove(temporary, ignored);
            throw MeshFileError(path.string(), 0, "write failed (disk full?)");
        }
    }
    std::error_code ec;
    std::filesystem::rename(temporary, path, ec);
    if (ec) {
        std::filesystem::remove(temporary, ec);
        throw MeshFileError(path.string(), 0, "cannot replace the file: " + ec.message());
    }
    return lost;
}

}  // namespace nb::ops
