#include "embedded_shaders.h"

#include <cstddef>

namespace nb::shaders {

namespace detail {
extern const ShaderSource kEmbeddedShaders[];
extern const std::size_t kEmbeddedShaderCount;
}  // namespace detail

std::span<const ShaderSource> allShaderSources() {
    return {detail::kEmbeddedShaders, detail::kEmbeddedShaderCount};
}

std::optional<std::string_view> findShaderSource(std::string_view name) {
    for (const ShaderSource& source : allShaderSources()) {
        if (source.name == name) {
            return source.text;
        }
    }
    return std::nullopt;
}

}  // namespace nb::shaders
