// detail::SessionChannel: the two queues between the user's thread and the I/O thread.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>

#include "message_codec.h"
#include "nb/error.h"
#include "nb/session.h"

namespace nb::detail {

/// A frame body from the user's thread. Stateful frames change what SessionState holds
/// and may be dropped when a re-send covers their version; volatile frames (log, queries,
/// checkpoints) are sent once, after the re-send when there is one.
struct OutgoingFrame {
    enum class Kind : std::uint8_t { Stateful, Volatile };
    Kind kind = Kind::Volatile;
    std::uint64_t version = 0;
    std::string body;
    /// Non-zero for a request (query, sync, barrier, step): the I/O thread remembers the
    /// seq it went out with, so a viewer error naming that seq reaches the waiting request.
    std::uint32_t request = 0;
};

/// What the I/O thread tells the user's thread.
struct Notice {
    enum class Kind : std::uint8_t { Message, Connected, Lost, Refused, Error };
    Kind kind = Kind::Message;
    std::unique_ptr<IncomingMessage> message;  // Kind::Message
    Error error;                               // Kind::Refused, Kind::Error, Kind::Lost
    std::uint64_t connection = 0;              // Kind::Connected, Kind::Lost: which one
};

/// Mutex-protected queues plus the I/O thread's ZeroMQ wakeup: ZeroMQ sockets stay in
/// the I/O thread (never shared between threads); plain C++ queues carry the data so
/// nothing is copied through inproc and nothing leaks on shutdown.
struct SessionChannel {
    static constexpr std::size_t kMaxQueuedFrames = 1000;
    static constexpr std::size_t kMaxQueuedBytes = 256u << 20;

    std::mutex mutex;
    std::condition_variable toIoSpace;  // the user's thread waits for room
    std::condition_variable toUserReady;
    std::deque<OutgoingFrame> toIo;
    std::size_t toIoBytes = 0;
    std::deque<Notice> toUser;
    bool stopRequested = false;
    Error refusedError;  // valid once state is Refused
    std::string goodbyeReason = "session closed";

    // Status the user's thread reads without waiting.
    std::atomic<ConnectionState> state{ConnectionState::Connecting};
    std::atomic<std::uint32_t> sessionNumber{0};
    std::atomic<std::uint32_t> maxFrameBytes{static_cast<std::uint32_t>(kMaxFrameBytes)};
    /// The protocol minor version of the viewer last connected (0 until then): 1.1 and
    /// later take dense vertex moves.
    std::atomic<std::uint32_t> viewerProtocolMinor{0};
    std::atomic<std::uint64_t> framesSent{0};
    std::atomic<std::uint64_t> bytesSent{0};
    std::atomic<std::uint64_t> framesReceived{0};
    std::atomic<std::uint64_t> connects{0};
    // While the user waits for a screenshot, the viewer may render for longer than the
    // heartbeat timeout without a word: the I/O thread then waits up to this long (ms) for
    // it instead; 0 = the heartbeat timeout.
    std::atomic<std::int64_t> patienceMs{0};

    void notify(Notice notice) {
        {
            std::lock_guard lock(mutex);
            toUser.push_back(std::move(notice));
        }
        toUserReady.notify_all();
    }
};

}  // namespace nb::detail
