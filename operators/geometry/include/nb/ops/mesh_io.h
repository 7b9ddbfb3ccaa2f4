#pragma once

#include <cstddef>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "nb/ops/poly_mesh.h"

// Mesh files: .obj, .off and .ply (read), .obj and .off (write), and .geom (read and
// write; Nubuck's own text format that keeps exact coordinates, colours, edges and faces,
// see operators/GEOM_FORMAT.md). Readers never trust a file: every count, index and number
// is checked, and the first problem is reported with its line (or, in binary PLY, its
// byte offset).
namespace nb::ops {

enum class MeshFormat { Obj, Off, Ply, Geom };

// The format named by a path's extension (case-insensitive), or nullopt.
std::optional<MeshFormat> formatFromPath(const std::filesystem::path& path);

// A file that cannot be read or written. what() is "<source>:<line>: <message>" (or
// "<source>: <message>" when no line applies), ready to show to the user.
class MeshFileError : public std::runtime_error {
public:
    MeshFileError(std::string source, std::size_t line, const std::string& message);

    std::size_t line() const { return _line; }  // 1-based; 0 = no particular line
    const std::string& message() const { return _message; }

private:
    std::size_t _line;
    std::string _message;
};

// Largest element counts a reader accepts, so a corrupt header cannot exhaust memory.
inline constexpr std::size_t kMaxFileVertices = 50'000'000;
inline constexpr std::size_t kMaxFileFaces = 100'000'000;

// Reads a mesh; the format comes from the extension. Throws MeshFileError.
PolyMesh readMesh(const std::filesystem::path& path);
// Reads from a stream; `source` names it in error messages. Throws MeshFileError.
PolyMesh readMesh(std::istream& in, MeshFormat format, const std::string& source);

// Writes a mesh (.obj, .off or .geom; .ply is read-only). Returns a note about what the
// format could not keep (exact coordinates in .obj/.off, free edges and colours in .off),
// empty when nothing was lost. Throws MeshFileError when the file cannot be written or the
// mesh is invalid.
std::string writeMesh(const PolyMesh& mesh, const std::filesystem::path& path);
std::string writeMesh(const PolyMesh& mesh, std::ostream& out, MeshFormat format);

}  // namespace nb::ops
