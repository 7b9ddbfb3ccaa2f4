#include "viewer/render/gl_name.h"

#include <epoxy/gl.h>

#include <type_traits>

namespace nb::viewer::render {

static_assert(std::is_same_v<GlName, GLuint>, "GlName must be GL's object name type");
static_assert(std::is_same_v<GlEnum, GLenum>, "GlEnum must be GL's enumerant type");

}  // namespace nb::viewer::render
