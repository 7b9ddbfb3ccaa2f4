// Reads PLY (ascii, binary_little_endian, binary_big_endian): vertex x, y, z and optional
// red, green, blue, alpha; face vertex_indices (or vertex_index) lists. Other elements and
// properties are read and skipped.
#include <algorithm>
#include <array>
#include <bit>
#include <cstring>

#include "line_reader.h"

namespace nb::ops::io {
namespace {

enum class PlyType { Int8, Uint8, Int16, Uint16, Int32, Uint32, Float32, Float64 };

std::optional<PlyType> plyType(std::string_view name) {
    static constexpr std::array<std::pair<std::string_view, PlyType>, 16> kNames = {{
        {"char", PlyType::Int8},
        {"int8", PlyType::Int8},
        {"uchar", PlyType::Uint8},
        {"uint8", PlyType::Uint8},
        {"short", PlyType::Int16},
        {"int16", PlyType::Int16},
        {"ushort", PlyType::Uint16},
        {"uint16", PlyType::Uint16},
        {"int", PlyType::Int32},
        {"int32", PlyType::Int32},
        {"uint", PlyType::Uint32},
        {"uint32", PlyType::Uint32},
        {"float", PlyType::Float32},
        {"float32", PlyType::Float32},
        {"double", PlyType::Float64},
        {"float64", PlyType::Float64},
    }};
    for (const auto& [n, t] : kNames) {
        if (n == name) {
            return t;
        }
    }
    return std::nullopt;
}

std::size_t sizeOf(PlyType t) {
    switch (t) {
        case PlyType::Int8:
        case PlyType::Uint8:
            return 1;
        case PlyType::Int16:
        case PlyType::Uint16:
            return 2;
        case PlyType::Int32:
        case PlyType::Uint32:
        case PlyType::Float32:
            return 4;
        case PlyType::Float64:
            return 8;
    }
    return 0;
}

struct PlyProperty {
    std::string name;
    PlyType type = PlyType::Float32;
    bool list = false;
    PlyType countType = PlyType::Uint8;
};

struct PlyElement {
    std::string name;
    std::size_t count = 0;
    std::vector<PlyProperty> properties;
};

enum class PlyEncoding { Ascii, LittleEndian, BigEndian };

// Pulls values from the body in whichever encoding the header declared.
class PlyValues {
public:
    PlyValues(LineReader& reader, PlyEncoding encoding) : _reader(reader), _encoding(encoding) {}

    // Starts the next element instance (ascii: the next line).
    void beginElement(const std::string& what) {
        if (_encoding == PlyEncoding::Ascii) {
            if (!_reader.next(_tokens, 0)) {
                _reader.fail("file ends before the " + what);
            }
            _next = 0;
        }
    }

    void endElement() {
        if (_encoding == PlyEncoding::Ascii && _next != _tokens.size()) {
            _reader.fail("line has " + std::to_string(_tokens.size() - _next) +
                         " more values than the header declares");
        }
    }

    double read(PlyType type) {
        if (_encoding == PlyEncoding::Ascii) {
            if (_next >= _tokens.size()) {
                _reader.fail("line has fewer values than the header declares");
            }
            return _reader.number(_tokens[_next++], "a property");
        }
        std::array<unsigned char, 8> raw{};
        const auto n = sizeOf(type);
        _reader.stream().read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(n));
        if (_reader.stream().gcount() != static_cast<std::streamsize>(n)) {
            throw MeshFileError(_reader.source(), 0,
                                "binary data ends early at byte " + std::to_string(_offset));
        }
        _offset += n;
        const bool swap = (_encoding == PlyEncoding::LittleEndian) !=
                          (std::endian::native == std::endian::little);
        if (swap) {
            std::reverse(raw.begin(), raw.begin() + static_cast<std::ptrdiff_t>(n));
        }
        switch (type) {
            case PlyType::Int8:
                return static_cast<std::int8_t>(raw[0]);
            case PlyType::Uint8:
                return raw[0];
            case PlyType::Int16:
                return bits<std::int16_t>(raw);
            case PlyType::Uint16:
                return bits<std::uint16_t>(raw);
            case PlyType::Int32:
                return bits<std::int32_t>(raw);
            case PlyType::Uint32:
                return bits<std::uint32_t>(raw);
            case PlyType::Float32:
                return checkFinite(bits<float>(raw));
            case PlyType::Float64:
                return checkFinite(bits<double>(raw));
        }
        return 0.0;
    }

    std::string where() const {
        return _encoding == PlyEncoding::Ascii ? "" : " at byte " + std::to_string(_offset);
    }

    [[noreturn]] void fail(const std::string& message) const {
        if (_encoding == PlyEncoding::Ascii) {
            _reader.fail(message);
        }
        throw MeshFileError(_reader.source(), 0, message + where());
    }

private:
    template <class T>
    static double bits(const std::array<unsigned char, 8>& raw) {
        T value;
        std::memcpy(&value, raw.data(), sizeof(T));
        return static_cast<double>(value);
    }

    double checkFinite(double v) const {
        if (!std::isfinite(v)) {
            throw MeshFileError(_reader.source(), 0, "non-finite value" + where());
        }
        return v;
    }

    LineReader& _reader;
    PlyEncoding _encoding;
    std::vector<std::string_view> _tokens;
    std::size_t _next = 0;
    std::size_t _offset = 0;  // bytes of binary body consumed (after the header)
};

double colorUnit(double value, PlyType type) {
    return (type == PlyType::Float32 || type == PlyType::Float64) ? value : value / 255.0;
}

struct PlyHeader {
    PlyEncoding encoding = PlyEncoding::Ascii;
    std::vector<PlyElement> elements;
};

PlyEncoding readFormatLine(const LineReader& reader, const std::vector<std::string_view>& t) {
    if (t.size() != 3) {
        reader.fail("expected 'format <encoding> 1.0'");
    }
    if (t[1] == "ascii") {
        return PlyEncoding::Ascii;
    }
    if (t[1] == "binary_little_endian") {
        return PlyEncoding::LittleEndian;
    }
    if (t[1] == "binary_big_endian") {
        return PlyEncoding::BigEndian;
    }
    reader.fail("unknown PLY format '" + std::string(t[1].substr(0, 40)) + "'");
}

PlyProperty readPropertyLine(const LineReader& reader, const std::vector<std::string_view>& t) {
    if (t.size() == 5 && t[1] == "list") {
        const auto countType = plyType(t[2]);
        const auto itemType = plyType(t[3]);
        if (!countType || !itemType) {
            reader.fail("unknown list property types");
        }
        return {std::string(t[4]), *itemType, true, *countType};
    }
    if (t.size() == 3) {
        const auto type = plyType(t[1]);
        if (!type) {
            reader.fail("unknown property type '" + std::string(t[1].substr(0, 40)) + "'");
        }
        return {std::string(t[2]), *type, false, PlyType::Uint8};
    }
    reader.fail(
        "expected 'property <type> <name>' or 'property list <count type> "
        "<item type> <name>'");
}

// Reads the header up to and including 'end_header'.
PlyHeader readPlyHeader(LineReader& reader) {
    std::vector<std::string_view> t;
    if (!reader.next(t, 0) || t.size() != 1 || t[0] != "ply") {
        reader.fail("not a PLY file: the first line must be 'ply'");
    }
    std::optional<PlyEncoding> encoding;
    PlyHeader header;
    for (;;) {
        if (!reader.next(t, 0)) {
            reader.fail("the header has no 'end_header'");
        }
        if (t[0] == "end_header") {
            break;
        }
        if (t[0] == "comment" || t[0] == "obj_info") {
            continue;
        }
        if (t[0] == "format") {
            encoding = readFormatLine(reader, t);
        } else if (t[0] == "element") {
            if (t.size() != 3) {
                reader.fail("expected 'element <name> <count>'");
            }
            header.elements.push_back(
                {std::string(t[1]), reader.count(t[2], "element count", kMaxFileFaces), {}});
        } else if (t[0] == "property") {
            if (header.elements.empty()) {
                reader.fail("a property before any element");
            }
            header.elements.back().properties.push_back(readPropertyLine(reader, t));
        } else {
            reader.fail("unknown header line '" + std::string(t[0].substr(0, 40)) + "'");
        }
    }
    if (!encoding) {
        reader.fail("the header has no 'format' line");
    }
    header.encoding = *encoding;
    return header;
}

void checkVertexElement(const LineReader& reader, const PlyElement& element) {
    if (element.count > kMaxFileVertices) {
        reader.fail("too many vertices");
    }
    for (const char* axis : {"x", "y", "z"}) {
        if (std::none_of(element.properties.begin(), element.properties.end(),
                         [&](const PlyProperty& p) { return p.name == axis && !p.list; })) {
            reader.fail(std::string("the vertex element has no '") + axis + "' property");
        }
    }
}

// What one element instance (a line of an ascii body) holds that the mesh keeps.
struct PlyRecord {
    Vec3 position;
    std::array<double, 4> color = {0, 0, 0, 1};
    bool hasColor = false;
    std::vector<std::uint32_t> face;
    bool hasFace = false;
};

// Reads a list property; keeps its items when they are the vertex indices of face `i`.
void readListProperty(PlyValues& values, const PlyProperty& prop, bool isFace, std::size_t i,
                      std::size_t vertexCount, PlyRecord& record) {
    const double n = values.read(prop.countType);
    if (n < 0 || n > 1'000'000) {
        values.fail("list length " + std::to_string(n) + " is out of range");
    }
    const bool indices = isFace && (prop.name == "vertex_indices" || prop.name == "vertex_index");
    for (std::size_t k = 0; k < static_cast<std::size_t>(n); ++k) {
        const double v = values.read(prop.type);
        if (indices) {
            if (v < 0 || v >= static_cast<double>(vertexCount)) {
                values.fail("face " + std::to_string(i) + " refers to vertex " +
                            std::to_string(static_cast<long long>(v)) + " but only " +
                            std::to_string(vertexCount) + " exist");
            }
            record.face.push_back(static_cast<std::uint32_t>(v));
        }
    }
    record.hasFace = record.hasFace || indices;
}

// Keeps a vertex's coordinate or colour component; other properties are skipped.
void keepVertexProperty(const PlyProperty& prop, double v, PlyRecord& record) {
    if (prop.name == "x") {
        record.position.x = v;
    } else if (prop.name == "y") {
        record.position.y = v;
    } else if (prop.name == "z") {
        record.position.z = v;
    } else if (prop.name == "red" || prop.name == "r") {
        record.color[0] = colorUnit(v, prop.type), record.hasColor = true;
    } else if (prop.name == "green" || prop.name == "g") {
        record.color[1] = colorUnit(v, prop.type), record.hasColor = true;
    } else if (prop.name == "blue" || prop.name == "b") {
        record.color[2] = colorUnit(v, prop.type), record.hasColor = true;
    } else if (prop.name == "alpha" || prop.name == "a") {
        record.color[3] = colorUnit(v, prop.type);
    }
}

// Vertex `i`: its position, and its colour once any vertex has one (earlier ones white).
void addPlyVertex(PolyMesh& mesh, const PlyRecord& record, std::size_t i) {
    mesh.positions.push_back(record.position);
    if (record.hasColor) {
        auto byte = [](double u) {
            return static_cast<Rgba>(std::clamp(u, 0.0, 1.0) * 255.0 + 0.5);
        };
        mesh.vertexColors.resize(i, 0xffffffffu);
        mesh.vertexColors.push_back((byte(record.color[0]) << 24) | (byte(record.color[1]) << 16) |
                                    (byte(record.color[2]) << 8) | byte(record.color[3]));
    } else if (!mesh.vertexColors.empty()) {
        mesh.vertexColors.push_back(0xffffffffu);
    }
}

void addPlyFace(const PlyValues& values, PolyMesh& mesh, PlyRecord& record, std::size_t i) {
    std::vector<std::uint32_t>& face = record.face;
    if (face.size() < 3) {
        values.fail("face " + std::to_string(i) + " has fewer than 3 vertices");
    }
    for (std::size_t k = 0; k < face.size(); ++k) {
        if (face[k] == face[(k + 1) % face.size()]) {
            values.fail("face " + std::to_string(i) + " repeats vertex " + std::to_string(face[k]) +
                        " consecutively");
        }
    }
    mesh.faces.push_back(std::move(face));
}

// Reads every instance of `element`, keeping vertices and faces in `mesh`.
void readPlyElement(PlyValues& values, const PlyElement& element, std::size_t vertexCount,
                    PolyMesh& mesh) {
    const bool isVertex = element.name == "vertex";
    const bool isFace = element.name == "face";
    for (std::size_t i = 0; i < element.count; ++i) {
        values.beginElement(element.name + " " + std::to_string(i));
        PlyRecord record;
        for (const auto& prop : element.properties) {
            if (prop.list) {
                readListProperty(values, prop, isFace, i, vertexCount, record);
                continue;
            }
            const double v = values.read(prop.type);
            if (isVertex) {
                keepVertexProperty(prop, v, record);
            }
        }
        values.endElement();
        if (isVertex) {
            addPlyVertex(mesh, record, i);
        } else if (isFace && record.hasFace) {
            addPlyFace(values, mesh, record, i);
        }
    }
}

}  // namespace

PolyMesh readPly(std::istream& in, const std::string& source) {
    LineReader reader(in, source);
    const PlyHeader header = readPlyHeader(reader);
    PolyMesh mesh;
    PlyValues values(reader, header.encoding);
    std::size_t vertexCount = 0;
    for (const auto& element : header.elements) {
        if (element.name == "vertex") {
            checkVertexElement(reader, element);
            vertexCount = element.count;
        }
        readPlyElement(values, element, vertexCount, mesh);
    }
    return mesh;
}

}  // namespace nb::ops::io
