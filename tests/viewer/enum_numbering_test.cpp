// The enums libnbclient's public API and the viewer both define count alike, so a value
// means the same on either side of the wire (each side converts to protobuf in one place:
// libnbclient/src/proto_convert.h, viewer/net/wire_enums.h). The checks are at compile
// time; the test only makes the file part of the suite.
#include "viewer/world/log_model.h"
#include "viewer/world/world_types.h"

#include <nb/element_kind.h>
#include <nb/log_level.h>

#include <gtest/gtest.h>

namespace {

template <typename A, typename B>
constexpr bool sameValue(A a, B b) {
    return static_cast<int>(a) == static_cast<int>(b);
}

static_assert(sameValue(nb::EntityKind::Mesh, nb::viewer::EntityKind::Mesh));
static_assert(sameValue(nb::EntityKind::Text, nb::viewer::EntityKind::Text));
static_assert(sameValue(nb::EntityKind::TransformGizmo, nb::viewer::EntityKind::TransformGizmo));

static_assert(sameValue(nb::ElementKind::Vertex, nb::viewer::ElementKind::Vertex));
static_assert(sameValue(nb::ElementKind::Edge, nb::viewer::ElementKind::Edge));
static_assert(sameValue(nb::ElementKind::Face, nb::viewer::ElementKind::Face));

static_assert(sameValue(nb::LogLevel::Debug, nb::viewer::LogLevel::Debug));
static_assert(sameValue(nb::LogLevel::Info, nb::viewer::LogLevel::Info));
static_assert(sameValue(nb::LogLevel::Warning, nb::viewer::LogLevel::Warning));
static_assert(sameValue(nb::LogLevel::Error, nb::viewer::LogLevel::Error));

TEST(EnumNumbering, ClientAndViewerCountFromZero) {
    EXPECT_EQ(static_cast<int>(nb::viewer::ElementKind::Vertex), 0);
    EXPECT_EQ(static_cast<int>(nb::viewer::LogLevel::Debug), 0);
}

}  // namespace
