#include "viewer/core/recording_player.h"

#include "viewer/core/viewer_core.h"

#include <vector>

namespace nb::viewer {

std::unique_ptr<RecordingPlayer> RecordingPlayer::open(const std::string& path, ViewerCore& core,
                                                       std::chrono::steady_clock::time_point start,
                                                       std::string& error) {
    std::unique_ptr<RecordingPlayer> player(new RecordingPlayer(core, start));
    // First pass: times only, so a broken file fails before any work.
    std::unique_ptr<net::RecordingReader> scan = net::RecordingReader::open(path, error);
    if (!scan)
        return nullptr;
    net::RecordedFrame frame;
    std::int64_t first = -1, last = 0;
    for (;;) {
        const net::RecordingReader::Next next = scan->next(frame, false, error);
        if (next == net::RecordingReader::Next::Error)
            return nullptr;
        if (next == net::RecordingReader::Next::End)
            break;
        if (first < 0)
            first = frame.atMicros;
        last = frame.atMicros;
    }
    player->_clientName = scan->clientName();
    player->_duration = std::chrono::microseconds(first < 0 ? 0 : last - first);
    player->_reader = net::RecordingReader::open(path, error);
    if (!player->_reader)
        return nullptr;
    player->_session = core.openLocalSession(player->_clientName, start);
    if (!player->readAhead(error))
        return nullptr;
    return player;
}

bool RecordingPlayer::readAhead(std::string& error) {
    const net::RecordingReader::Next next = _reader->next(_next, true, error);
    if (next == net::RecordingReader::Next::Error)
        return false;
    _haveNext = next == net::RecordingReader::Next::Message;
    _done = !_haveNext;
    if (_haveNext && _firstAtMicros < 0)
        _firstAtMicros = _next.atMicros;
    return true;
}

bool RecordingPlayer::advanceTo(std::chrono::nanoseconds sinceFirst, std::string& error) {
    while (_haveNext) {
        const std::chrono::microseconds at(_next.atMicros - _firstAtMicros);
        if (at > sinceFirst)
            break;
        if (!_next.query) {
            const auto* bytes = reinterpret_cast<const std::uint8_t*>(_next.envelope.data());
            // A rejected message is logged by the core, as a live client's would be.
            _core.deliverLocal(_session, {bytes, _next.envelope.size()}, _start + at);
            ++_played;
        }
        if (!readAhead(error))
            return false;
    }
    _core.tick(_start + sinceFirst);
    return true;
}

std::optional<std::size_t> playRecordingIntoHistory(const std::string& path, ViewerCore& core,
                                                    std::string& error) {
    // The whole file is checked before anything is played (a cut file changes nothing).
    std::unique_ptr<net::RecordingReader> scan = net::RecordingReader::open(path, error);
    if (!scan)
        return std::nullopt;
    net::RecordedFrame frame;
    for (;;) {
        const net::RecordingReader::Next next = scan->next(frame, false, error);
        if (next == net::RecordingReader::Next::Error)
            return std::nullopt;
        if (next == net::RecordingReader::Next::End)
            break;
    }
    std::unique_ptr<net::RecordingReader> reader = net::RecordingReader::open(path, error);
    if (!reader)
        return std::nullopt;
    History& history = core.history();
    history.closeStep(std::chrono::steady_clock::now());  // what came before is a step
    const std::size_t before = history.lastPosition();
    const SessionId session =
        core.openLocalSession(reader->clientName(), std::chrono::steady_clock::now());
    constexpr std::int64_t kTimeStepMicros = 100000;
    std::int64_t stepStart = -1;
    for (;;) {
        const net::RecordingReader::Next next = reader->next(frame, true, error);
        if (next == net::RecordingReader::Next::Error)
            return std::nullopt;  // checked above; only a file changed meanwhile gets here
        if (next == net::RecordingReader::Next::End)
            break;
        // A client that never steps gets a step per 100 ms of its recorded time.
        if (stepStart >= 0 && frame.atMicros - stepStart >= kTimeStepMicros &&
            !history.clientsStep()) {
            history.closeStep(std::chrono::steady_clock::now());
            stepStart = -1;
        }
        if (frame.query)
            continue;
        if (stepStart < 0)
            stepStart = frame.atMicros;
        const auto* bytes = reinterpret_cast<const std::uint8_t*>(frame.envelope.data());
        core.deliverLocal(session, {bytes, frame.envelope.size()},
                          std::chrono::steady_clock::now());
        // The recorded client went on only once the animations it waited for had ended.
        core.finishAnimationsWaitedFor(session);
    }
    history.closeStep(std::chrono::steady_clock::now());
    return history.lastPosition() - before;
}

}  // namespace nb::viewer
