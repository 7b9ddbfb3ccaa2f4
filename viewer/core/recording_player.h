#pragma once
// Plays a client's recording (`NUBUCK_RECORD`, net/recording_reader.h) into a viewer core
// by a clock the caller moves, not by wall time: every message reaches the core, as a
// local session (ViewerCore::deliverLocal), at its recorded time after the first one, and
// animations advance to exactly the time asked for. Offline rendering (a video of the
// recording) asks for each frame's time in turn.
//
// Queries the recorded client asked (sync, snapshot, screenshot, ...) are left out: their
// answers were for the recorded run. Step checkpoints are points in time: the core answers
// them itself as for any host without step buttons, nothing waits.
//
// Not thread-safe: use it on the core's thread, as the core itself.

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "viewer/net/recording_reader.h"
#include "viewer/world/world_types.h"

namespace nb::viewer {

class ViewerCore;

class RecordingPlayer {
public:
    /// Reads `path` through once (times only) to learn its length and to find a cut or
    /// corrupt record before anything is played; nullptr with a message naming the file
    /// and the message otherwise. `start` is the core clock's time of the first message.
    /// `core` must outlive the player.
    static std::unique_ptr<RecordingPlayer> open(const std::string& path, ViewerCore& core,
                                                 std::chrono::steady_clock::time_point start,
                                                 std::string& error);

    const std::string& clientName() const { return _clientName; }
    /// From the first recorded message to the last.
    std::chrono::microseconds duration() const { return _duration; }
    /// Messages played so far (queries left out).
    std::size_t messagesPlayed() const { return _played; }
    /// Whether every message has been played.
    bool done() const { return _done; }

    /// Delivers every message recorded up to `sinceFirst` after the first message (at its
    /// own time), then ticks the core at start + `sinceFirst`, which advances its
    /// animations to that time. Expects times that do not go back. False with a message
    /// when the file turned out unreadable (what came before it is played).
    bool advanceTo(std::chrono::nanoseconds sinceFirst, std::string& error);

private:
    RecordingPlayer(ViewerCore& core, std::chrono::steady_clock::time_point start)
        : _core(core), _start(start) {}
    bool readAhead(std::string& error);

    ViewerCore& _core;
    std::chrono::steady_clock::time_point _start;
    std::unique_ptr<net::RecordingReader> _reader;
    std::string _clientName;
    std::chrono::microseconds _duration{0};
    std::int64_t _firstAtMicros = -1;
    net::RecordedFrame _next;  // read, not yet played
    bool _haveNext = false;
    bool _done = false;
    std::size_t _played = 0;
    SessionId _session;
};

/// Plays the whole recording at `path` into `core` at once, as a local session, so that
/// the timeline holds its run: a step per step checkpoint, or per 100 ms of recorded time
/// for a client that never steps (nothing waits; animations start when they are played,
/// and those the client waited for end at once, since its next message came after them).
/// Returns the number of steps it added; nothing, with a message, for a file that cannot
/// be read (checked whole before anything is played, so a cut file changes nothing).
std::optional<std::size_t> playRecordingIntoHistory(const std::string& path, ViewerCore& core,
                                                    std::string& error);

}  // namespace nb::viewer
