#include "viewer/net/lecture_json.h"

#include <google/protobuf/util/json_util.h>

#include "nubuck/v1/lecture.pb.h"

namespace nb::viewer::net {

namespace {

template <typename Message>
std::optional<std::string> toJson(const Message& message, const char* kind) {
    google::protobuf::util::JsonPrintOptions options;
    options.preserve_proto_field_names = true;
    std::string body;
    if (!google::protobuf::util::MessageToJsonString(message, &body, options).ok())
        return std::nullopt;
    return std::string("{\"") + kind + "\":" + body + "}";
}

}  // namespace

std::optional<LectureJson> lectureUpdateJson(std::span<const std::uint8_t> frame) {
    nubuck::v1::LectureUpdate update;
    if (!update.ParseFromArray(frame.data(), int(frame.size())))
        return std::nullopt;
    auto json = toJson(update, "update");
    if (!json)
        return std::nullopt;
    return LectureJson{std::move(*json), update.sequence(), update.has_heartbeat(), {}};
}

std::optional<LectureJson> lectureSnapshotJson(std::span<const std::uint8_t> frame) {
    nubuck::v1::LectureSnapshot snapshot;
    if (!snapshot.ParseFromArray(frame.data(), int(frame.size())))
        return std::nullopt;
    auto json = toJson(snapshot, "snapshot");
    if (!json)
        return std::nullopt;
    return LectureJson{std::move(*json), snapshot.sequence(), false, snapshot.refused()};
}

}  // namespace nb::viewer::net
