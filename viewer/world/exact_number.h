#pragma once
// Exact rational text for the viewer's own numbers.

#include <string>

namespace nb::viewer {

// The exact value of a finite double as "p" or "p/q" in lowest terms (every double is a
// dyadic rational), e.g. 0.5 -> "1/2". Used where a snapshot must carry exact text for a
// vertex the client sent without it.
std::string exactTextOfDouble(double value);

}  // namespace nb::viewer
