// Starting a viewer process for a session that finds none.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "nb/connect_options.h"
#include "nb/result.h"

namespace nb::detail {

/// Why the viewer key given (ConnectOptions::viewerKey, else NUBUCK_VIEWER_KEY) cannot be
/// used; nothing when none is given or it is a key.
std::optional<Error> viewerKeyProblem(const ConnectOptions& options);

/// Starts `binary --listen <endpoint> <arguments...>` detached (its own session, not a
/// child of this process, so it outlives the client and leaves no zombie).
Result<void> spawnViewer(const std::string& binary, const std::string& endpoint,
                         const std::vector<std::string>& arguments);

}  // namespace nb::detail
