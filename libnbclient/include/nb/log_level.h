// Severity of a log message.
#pragma once

#include <cstdint>

namespace nb {

enum class LogLevel : std::uint8_t { Debug, Info, Warning, Error };

}  // namespace nb
