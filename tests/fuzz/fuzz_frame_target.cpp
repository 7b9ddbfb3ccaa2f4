// libFuzzer target over the viewer's decode + validate + apply path: every input is one
// client frame, processed on a long-lived world (viewer/net/fuzz_entry.h), which aborts
// when a rejected frame changed the world or the world cannot be encoded as a snapshot.
// Built by the `fuzz` preset with clang (-fsanitize=fuzzer,address,undefined).

#include <cstddef>
#include <cstdint>
#include <span>

#include "viewer/net/fuzz_entry.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    nb::viewer::net::processFrameForFuzzing(std::span<const std::uint8_t>(data, size));
    return 0;
}
