/// \file
/// Recordings: every message a session sends, with its time, in a file that
/// `Session::tryReplay` (or the `nubuck-replay` program) sends to a viewer again later —
/// a run of an algorithm shown in class without the algorithm, or a bug report that shows
/// exactly what a client did. Set ConnectOptions::recordPath, or `NUBUCK_RECORD=<file>` in
/// the environment of any client, to record.
/// \ingroup recordings
#pragma once

#include <cstddef>
#include <string>

#include "nb/result.h"

namespace nb {

/// \addtogroup recordings
/// @{

/// How Session::tryReplay sends a recording.
struct ReplayOptions {
    /// 1: the recorded timing; 2: twice as fast; 0: as fast as the viewer takes it.
    double speed = 1.0;
    /// Step checkpoints that waited for the user wait for the viewer's answer again (Step,
    /// Next Phase, Run, Abort, as the recorded client did); false leaves them out.
    bool steps = true;
};

/// What a replay did.
struct ReplayStats {
    std::size_t messages = 0;      ///< sent to the viewer
    std::size_t checkpoints = 0;   ///< waited at
    double recordedSeconds = 0.0;  ///< from the first to the last message
    bool aborted = false;          ///< the user answered Abort at a checkpoint
};

/// The client name a recording was made under (replays connect under it, so the world
/// hash of the replayed world is the original's). Throws nb::Exception for a file that
/// is missing or not a recording (a value call: see nb::Session, "Errors").
std::string recordingClientName(const std::string& path);
/// Like recordingClientName, returning the error.
Result<std::string> tryRecordingClientName(const std::string& path);

/// @}

}  // namespace nb
