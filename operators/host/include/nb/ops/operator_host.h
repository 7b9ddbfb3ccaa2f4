#pragma once

#include <atomic>
#include <chrono>
#include <deque>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "nb/session.h"

namespace nb::ops {

class BuiltinOperator;
class OperatorContext;
class OwnMeshEditor;

/// The built-in operator host: registers the built-in operators (menus, shortcuts,
/// panels) on a session and runs them. Exactly one operator is active; it receives widget
/// and selection events. Invocation: the new operator's invoke runs first; if it declines
/// (e.g. nothing selected) the host logs why and replies OperatorFinished{declined,
/// reason}, and the previous operator stays active; otherwise the previous one is
/// finished and the new one becomes active. Non-blocking operators (generators, mesh
/// operators) reply OperatorFinished at once and stay active, updating live on panel
/// changes; blocking ones (algorithms) reply when done or when popped (finish request).
///
/// Not synchronized: drive it from the thread that owns the session. The session must
/// outlive the host.
class OperatorHost {
public:
    /// Registers nothing yet; call addBuiltinOperators() and/or add().
    explicit OperatorHost(Session& session);
    ~OperatorHost();
    OperatorHost(const OperatorHost&) = delete;
    OperatorHost& operator=(const OperatorHost&) = delete;

    /// Registers the seven built-in operators in the order of BuiltinOperatorIndex.
    /// `meshFolder` is where relative paths of Load Mesh and Save Mesh lead.
    void addBuiltinOperators(const std::filesystem::path& meshFolder);
    /// Registers one operator (spec and panel) and takes ownership.
    OperatorId add(std::unique_ptr<BuiltinOperator> op);

    std::optional<OperatorId> activeOperator() const { return _active; }

    /// A blocking operator reports that it has finished on its own.
    void operatorFinished(OperatorId op);

    /// Delivers events until `stop` becomes true, the session is closed or refused, or
    /// (when `exitAfterViewerLoss` is set) no viewer has answered for that long after the
    /// first connection. Returns a process exit code: 0 for a requested stop or a lost
    /// viewer, 1 when refused.
    int run(const std::atomic<bool>& stop,
            std::optional<std::chrono::milliseconds> exitAfterViewerLoss = std::nullopt);

private:
    void dispatch(std::function<void()> handler);
    BuiltinOperator* find(OperatorId op);
    void invoked(OperatorId op);
    void finishRequested(OperatorId op);
    void widget(const WidgetEvent& event);
    void selection(const Selection& selection);

    Session& _session;
    std::unique_ptr<OperatorContext> _context;
    std::unique_ptr<OwnMeshEditor> _meshEditor;
    std::vector<std::unique_ptr<BuiltinOperator>> _operators;
    std::optional<OperatorId> _active;
    std::deque<std::function<void()>> _pending;
    bool _dispatching = false;
};

}  // namespace nb::ops
