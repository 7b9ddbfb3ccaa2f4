// Session::tryReplay: a recording's messages sent again (nb/recording.h).
#include <thread>

#include "recording_file.h"
#include "session_core.h"

namespace nb {

using detail::SessionCore;

Result<ReplayStats> Session::tryReplay(const std::string& path, const ReplayOptions& options) {
    if (!_core || _core->closed())
        return SessionCore::closedError();
    if (!(options.speed == 0.0 || (options.speed >= 1e-3 && options.speed <= 1e6)))
        return Error{ErrorCode::InvalidArgument,
                     "the replay speed must be 0 (as fast as possible) or 0.001 to 1000000",
                     {},
                     0};
    auto reader = detail::RecordingReader::open(path);
    if (!reader)
        return reader.error();
    SessionCore& core = *_core;
    ReplayStats stats;
    const auto start = std::chrono::steady_clock::now();
    // Time spent waiting at checkpoints shifts the rest of the recording, as it did then.
    std::chrono::microseconds waited{0};
    std::chrono::microseconds first{-1};
    bool run = false;  // after Run, no checkpoint waits any more
    while (true) {
        auto next = reader.value().next();
        if (!next)
            return next.error();
        if (!next.value())
            break;
        detail::RecordedMessage& message = *next.value();
        if (first.count() < 0)
            first = message.at;
        stats.recordedSeconds = std::chrono::duration<double>(message.at - first).count();
        if (options.speed > 0.0) {
            const auto due = start + waited +
                             std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                 (message.at - first) / options.speed);
            // Events (e.g. the replayer's own operator invocations) are delivered meanwhile.
            while (std::chrono::steady_clock::now() < due) {
                const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                    due - std::chrono::steady_clock::now());
                core.processEvents(std::max(std::chrono::milliseconds(1), left));
            }
        }
        if (auto ok = core.checkSize(message.body.size(), "a recorded message"); !ok)
            return ok.error();
        const std::optional<std::uint32_t> checkpoint = detail::waitingCheckpointOf(message.body);
        if (detail::isStepCheckpoint(message.body) && (!options.steps || run)) {
            continue;  // nobody is to answer it
        }
        // Queries asked the viewer something for the recorded run (their answers would
        // only be mistaken for this session's own, and screenshots written again).
        if (detail::isQuery(message.body)) {
            continue;
        }
        ++stats.messages;
        if (!checkpoint) {
            core.pushVolatile(std::move(message.body));
            continue;
        }
        const auto before = std::chrono::steady_clock::now();
        StepMode mode = StepMode::Step;
        auto answer = core.request(
            std::move(message.body),
            [&](detail::Notice& n) {
                if (n.kind != detail::Notice::Kind::Message)
                    return false;
                auto* e = std::get_if<detail::EventMessage>(n.message.get());
                auto* permission = e ? std::get_if<StepPermissionEvent>(e) : nullptr;
                if (!permission || permission->checkpoint.value() != *checkpoint)
                    return false;
                mode = permission->mode;
                return true;
            },
            std::nullopt, "step permission");
        if (!answer)
            return answer.error();
        ++stats.checkpoints;
        waited += std::chrono::duration_cast<std::chrono::microseconds>(
            std::chrono::steady_clock::now() - before);
        if (mode == StepMode::Abort) {
            stats.aborted = true;
            break;
        }
        run = run || mode == StepMode::Run;
    }
    if (auto synced = trySync(); !synced)
        return synced.error();
    return stats;
}

ReplayStats Session::replay(const std::string& path, const ReplayOptions& options) {
    return detail::plainResult(_core.get(), tryReplay(path, options));
}

}  // namespace nb
