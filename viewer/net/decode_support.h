#pragma once
// Shared helpers of the decoder files (private to viewer/net).

#include <cmath>
#include <string>

#include "nubuck/v1/common.pb.h"
#include "viewer/net/wire_enums.h"
#include "viewer/world/world_types.h"

namespace nb::viewer::net::detail {

inline CommandError fail(ErrorCode code, std::string field, std::string message) {
    return CommandError{code, std::move(field), std::move(message)};
}

inline std::string at(const std::string& path, std::size_t i) {
    return path + "[" + std::to_string(i) + "]";
}

inline CommandResult checkFinite(double v, const std::string& field) {
    if (!std::isfinite(v)) {
        return fail(ErrorCode::NotFinite, field, "not a finite number");
    }
    return std::nullopt;
}

inline CommandError badEnum(const std::string& field, int value) {
    return fail(ErrorCode::OutOfRange, field,
                "value " + std::to_string(value) + " is not a valid choice here");
}

inline ClientInstance resolveOwner(std::uint64_t owner, ClientInstance sender) {
    return owner == 0 ? sender : ClientInstance{owner};
}

}  // namespace nb::viewer::net::detail
