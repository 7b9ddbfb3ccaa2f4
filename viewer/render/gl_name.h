#pragma once

#include <cstdint>

namespace nb::viewer::render {

/// The name of a GL object (a GlName) and a GL enumerant (a GlEnum), as the renderer's
/// headers hand them around. They are plain integers so that these headers need no GL
/// header: whoever fills a RenderScene (the scene sync, its tests) compiles and runs without
/// GL. Only the renderer's sources include libepoxy; gl_name.cpp checks that the types agree.
using GlName = std::uint32_t;
using GlEnum = std::uint32_t;

}  // namespace nb::viewer::render
