#pragma once
// What the inspector shows: the selected entities and vertices, with exact coordinates.

#include <cstddef>
#include <string>

#include "viewer/world/world.h"

namespace nb::viewer {

// A plain-text description of the world's selection, for reading and copying: for each
// selected mesh its name, client, element counts and placement; for each selected text its
// text; for selected vertices (at most `maxVertices` in all) their id, position (the
// shortest decimal that reads back as the same double), exact rational coordinates when
// the client sent them, and label. An empty selection says how to select.
std::string selectionReport(const World& world, std::size_t maxVertices = 200);

}  // namespace nb::viewer
