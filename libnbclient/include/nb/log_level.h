/// \file
/// Severity of a log message.
/// \ingroup session
#pragma once

#include <cstdint>

namespace nb {

/// \addtogroup session
/// @{

/// Severity of a log message; the viewer's log colours and filters by it.
enum class LogLevel : std::uint8_t { Debug, Info, Warning, Error };

/// @}

}  // namespace nb
