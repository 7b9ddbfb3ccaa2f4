#include "viewer/core/step_gate.h"

#include <algorithm>

namespace nb::viewer {

std::optional<StepMode> StepGate::arrive(const StepCheckpointInfo& checkpoint) {
    // A session's newer checkpoint replaces the one it waited at (its wait timed out).
    std::erase_if(_waiting,
                  [&](const StepCheckpointInfo& c) { return c.session == checkpoint.session; });
    if (!checkpoint.wait) {
        return std::nullopt;
    }
    if (auto it = _granted.find(checkpoint.session); it != _granted.end()) {
        if (it->second.mode == StepMode::Run) {
            return StepMode::Run;
        }
        if (it->second.phase == checkpoint.phase) {
            return StepMode::Step;
        }
        _granted.erase(it);  // a new phase: the user decides again
    }
    _waiting.push_back(checkpoint);
    return std::nullopt;
}

bool StepGate::grant(SessionId session, std::uint32_t checkpoint, StepMode mode) {
    const auto it = std::find_if(_waiting.begin(), _waiting.end(), [&](const auto& c) {
        return c.session == session && c.checkpoint == checkpoint;
    });
    if (it == _waiting.end()) {
        return false;
    }
    if (mode == StepMode::NextPhase || mode == StepMode::Run) {
        _granted[session] = Granted{mode, it->phase};
    } else {
        _granted.erase(session);
    }
    _waiting.erase(it);
    return true;
}

void StepGate::drop(SessionId session, std::uint32_t checkpoint) {
    std::erase_if(_waiting, [&](const StepCheckpointInfo& c) {
        return c.session == session && c.checkpoint == checkpoint;
    });
}

void StepGate::removeSession(SessionId session) {
    std::erase_if(_waiting, [&](const StepCheckpointInfo& c) { return c.session == session; });
    _granted.erase(session);
}

}  // namespace nb::viewer
