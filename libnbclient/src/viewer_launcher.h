// Starting a viewer process for a session that finds none.
#pragma once

#include <string>
#include <vector>

#include "nb/result.h"

namespace nb::detail {

/// Starts `binary --listen <endpoint> <arguments...>` detached (its own session, not a
/// child of this process, so it outlives the client and leaves no zombie).
Result<void> spawnViewer(const std::string& binary, const std::string& endpoint,
                         const std::vector<std::string>& arguments);

}  // namespace nb::detail
