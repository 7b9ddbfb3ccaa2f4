#pragma once
// The checkpoints at which clients wait for the user, oldest first, and what the user last
// granted each client. A grant drops the checkpoint it answers; after STEP_MODE_NEXT_PHASE
// the gate itself answers STEP to the session's following checkpoints while their phase is
// the phase of the granted one, and stops at the first checkpoint of another phase; after
// STEP_MODE_RUN it answers RUN to every later checkpoint of the session. STEP and ABORT
// leave the decision to the user again. Everything of a session ends with the session (a
// client that reconnects starts over).

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "viewer/world/animation_spec.h"
#include "viewer/world/viewer_event.h"

namespace nb::viewer {

class StepGate {
public:
    // A client reached `checkpoint`: any checkpoint ends the session's earlier wait (its
    // client no longer waits there). Returns the gate's own answer (the checkpoint is not
    // stored), or nullopt: a waiting checkpoint is stored and waits for grant().
    // Checkpoints that do not wait are never stored and never answered.
    std::optional<StepMode> arrive(const StepCheckpointInfo& checkpoint);
    // The user's answer to a waiting checkpoint: drops it and remembers `mode` for the
    // session. Returns false when that checkpoint does not wait.
    bool grant(SessionId session, std::uint32_t checkpoint, StepMode mode);
    // Drops a waiting checkpoint without an answer (its client is not told).
    void drop(SessionId session, std::uint32_t checkpoint);
    // Forgets the session's waiting checkpoint and its granted mode.
    void removeSession(SessionId session);

    // Oldest first.
    const std::vector<StepCheckpointInfo>& waiting() const { return _waiting; }

private:
    struct Granted {
        StepMode mode = StepMode::Step;
        std::string phase;  // of the checkpoint NEXT_PHASE was granted at
    };
    std::vector<StepCheckpointInfo> _waiting;
    std::map<SessionId, Granted> _granted;  // only NEXT_PHASE and RUN
};

}  // namespace nb::viewer
