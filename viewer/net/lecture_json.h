#pragma once
// The lecture stream for browsers: each frame of the update socket (LectureUpdate) and
// each snapshot (LectureSnapshot) transcoded to one JSON text by protobuf's canonical
// JSON mapping, with the field names of the .proto files, inside an object that says what
// it is: {"update": {...}} or {"snapshot": {...}}. 64-bit numbers are JSON strings, enums
// their names, and fields at their default value are left out. PROTOCOL.md, "Browsers".

#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace nb::viewer::net {

struct LectureJson {
    std::string json;
    std::uint64_t sequence = 0;
    bool heartbeat = false;
    std::string refused;  // a snapshot's: non-empty when it is a refusal, saying why
};

// Nothing when the frame is not a LectureUpdate.
std::optional<LectureJson> lectureUpdateJson(std::span<const std::uint8_t> frame);
// Nothing when the frame is not a LectureSnapshot. A refused snapshot transcodes too
// (its `refused` says why).
std::optional<LectureJson> lectureSnapshotJson(std::span<const std::uint8_t> frame);

}  // namespace nb::viewer::net
