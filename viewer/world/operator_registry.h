#pragma once
// Operators registered by clients (menu entries with shortcuts), which one is active, and
// the algorithm that runs (blocks every other operator until it finishes or is popped).
// Operators belong to the session that registered them and disappear with it; the
// client re-registers them after a reconnect.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "viewer/world/world_types.h"

namespace nb::viewer {

struct OperatorKey {
    SessionId session;
    std::uint32_t op = 0;
    friend auto operator<=>(const OperatorKey&, const OperatorKey&) = default;
};

enum class OperatorMenu : std::uint8_t {
    Unspecified = 0,
    Scene = 1,
    Object = 2,
    Vertex = 3,
    Algorithm = 4
};

// Generators and mesh/vertex operators are non-blocking; algorithms block.
enum class OperatorKind : std::uint8_t {
    Unspecified = 0,
    Generator = 1,
    Mesh = 2,
    Vertex = 3,
    Algorithm = 4
};

struct OperatorSpec {
    OperatorKey key;
    OperatorMenu menu = OperatorMenu::Unspecified;
    std::string label;
    std::string shortcut;
    OperatorKind kind = OperatorKind::Unspecified;
    std::string submenu;
    std::string description;
};

class OperatorRegistry {
public:
    // Registers or replaces an operator.
    void add(OperatorSpec spec);
    // Returns whether it existed.
    bool remove(OperatorKey key);
    void removeSession(SessionId session);
    const OperatorSpec* find(OperatorKey key) const;
    const std::map<OperatorKey, OperatorSpec>& operators() const { return _operators; }

    std::optional<OperatorKey> active() const { return _active; }
    void setActive(std::optional<OperatorKey> key) { _active = key; }

    // The algorithm invoked and not yet finished or popped: while it runs, no other
    // operator can be invoked. Removing it (or its session) ends it.
    std::optional<OperatorKey> running() const { return _running; }
    void setRunning(std::optional<OperatorKey> key) { _running = key; }
    // Whether `key` may be invoked now: nothing runs, or `key` itself does.
    bool canInvoke(OperatorKey key) const { return !_running || *_running == key; }

private:
    std::map<OperatorKey, OperatorSpec> _operators;
    std::optional<OperatorKey> _active;
    std::optional<OperatorKey> _running;
};

}  // namespace nb::viewer
