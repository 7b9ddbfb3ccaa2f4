#pragma once

#include <optional>
#include <span>
#include <string_view>

namespace nb::shaders {

/// One GLSL source file of shaders/, embedded into the binary at build time.
struct ShaderSource {
    std::string_view name;  ///< file name, e.g. "faces.frag"
    std::string_view text;  ///< the file's full text
};

/// Every embedded shader file, in the order of shaders/CMakeLists.txt. The views point to
/// static storage and stay valid for the whole program.
std::span<const ShaderSource> allShaderSources();

/// The text of the shader file `name`, or nothing when no such file was embedded.
std::optional<std::string_view> findShaderSource(std::string_view name);

}  // namespace nb::shaders
