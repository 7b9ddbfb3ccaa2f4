#pragma once
// Reads a client's recording (`NUBUCK_RECORD=run.nbrec`, written by libnbclient; the
// format is in proto/PROTOCOL.md, "Recordings"), so the viewer can play one itself, e.g.
// to render it into a video, without a client process:
//
//   "NUBUCK-RECORDING 1\n" <client name> "\n"
//   per message: u64 microseconds since the session started (little endian),
//                u32 length, a serialized Envelope without session and sequence number

#include <cstdint>
#include <fstream>
#include <memory>
#include <string>

namespace nb::viewer::net {

/// One recorded message.
struct RecordedFrame {
    std::int64_t atMicros = 0;  ///< since the recorded session started; never decreases
    std::string envelope;       ///< the serialized Envelope (empty when read without bodies)
    /// A query (sync, snapshot, screenshot, ...) asked the viewer something for the recorded
    /// run: a playback leaves it out (its answer would reach nobody, a screenshot would be
    /// written again).
    bool query = false;
};

/// Reads a recording message by message (a file is not held in memory whole).
/// Not thread-safe.
class RecordingReader {
public:
    enum class Next : std::uint8_t { Message, End, Error };

    /// Opens `path` and reads its header; nullptr with a message naming the file when it
    /// cannot be read or is not a recording.
    static std::unique_ptr<RecordingReader> open(const std::string& path, std::string& error);

    const std::string& clientName() const { return _clientName; }

    /// Reads the next message into `frame` (with `withBody` false only its time: the body
    /// is skipped). Error with a message naming the message's number for a cut or corrupt
    /// record.
    Next next(RecordedFrame& frame, bool withBody, std::string& error);

private:
    RecordingReader() = default;
    bool fail(const std::string& what, std::string& error) const;

    std::string _path;
    std::ifstream _file;
    std::string _clientName;
    std::size_t _index = 0;
    std::int64_t _lastAtMicros = 0;
};

}  // namespace nb::viewer::net
