#pragma once

#include "viewer/render/gl_name.h"

#include <cstdint>

#include <string>
#include <string_view>
#include <unordered_map>

namespace nb::viewer::render {

/// Which embedded shader files make up one program (geometry stage optional).
struct ShaderProgramSpec {
    std::string_view name;
    std::string_view vertexFile;
    std::string_view geometryFile;  ///< empty: no geometry stage
    std::string_view fragmentFile;
    /// Lines inserted after each stage's #version line (e.g. "#define X 1\n"): one file,
    /// several programs.
    std::string_view defines = {};
};

/// A linked GL program built from embedded shader files. Owns the GL name; must be
/// created and destroyed with the same GL context current. Uniform locations are looked
/// up once and cached.
class ShaderProgram {
public:
    ShaderProgram() = default;
    ~ShaderProgram();
    ShaderProgram(const ShaderProgram&) = delete;
    ShaderProgram& operator=(const ShaderProgram&) = delete;
    ShaderProgram(ShaderProgram&& other) noexcept;
    ShaderProgram& operator=(ShaderProgram&& other) noexcept;

    /// Compiles and links `spec` in the current context. On failure returns false and
    /// writes the compiler's or linker's log, naming the file, to `error`.
    bool build(const ShaderProgramSpec& spec, std::string& error);

    /// Deletes the GL program. Expects the creating context to be current.
    void release();

    bool isValid() const { return _program != 0; }
    GlName id() const { return _program; }
    void use() const;

    /// The location of `name`, or -1 when the program has no such active uniform.
    std::int32_t uniform(const char* name);

private:
    GlName _program = 0;
    std::unordered_map<std::string, std::int32_t> _uniforms;
};

}  // namespace nb::viewer::render
