#pragma once

#include <optional>
#include <set>
#include <string>
#include <variant>
#include <vector>

#include "nb/graph.h"
#include "nb/ops/poly_mesh.h"
#include "nb/session.h"

namespace nb::ops {

/// What an operator's invoke decided.
struct InvokeOutcome {
    enum class Kind { Done, Running, Declined };
    Kind kind = Kind::Done;
    std::string reason;  ///< for Declined: why, in words for the log

    static InvokeOutcome done() { return {Kind::Done, {}}; }
    static InvokeOutcome running() { return {Kind::Running, {}}; }
    static InvokeOutcome declined(std::string why) { return {Kind::Declined, std::move(why)}; }
};

/// A mesh in the viewer as an operator's input: where it came from and its graph.
struct SelectedMesh {
    EntityRef entity;
    std::string name;
    Graph graph;
    MeshProperties properties;
    std::vector<VertexId> vertices;  ///< selected vertices (edit mode); empty: the whole mesh
};

/// What operators may use while they run: the session, selection and snapshot queries,
/// the log. Owned by the OperatorHost; valid during the operator's callbacks.
class OperatorContext {
public:
    explicit OperatorContext(Session& session) : _session(session) {}

    Session& session() { return _session; }

    /// Whether `owner`, as a selection or snapshot names it, is this session (0 or its
    /// own instance): the entities this client may change.
    bool owns(ClientInstance owner) const {
        return owner == 0 || owner == _session.clientInstance();
    }

    /// `known` (e.g. from a SelectionChanged event), or else the viewer's selection;
    /// the reason when the query fails.
    std::variant<Selection, std::string> selection(const std::optional<Selection>& known = {});

    /// The selected meshes (object mode) or the meshes with selected vertices (edit mode),
    /// with their graphs from a snapshot; `exclude` drops this host's own meshes. Uses
    /// `known` (e.g. from a SelectionChanged event) or else queries the selection.
    /// Returns the reason when nothing usable is selected or a query fails.
    std::variant<std::vector<SelectedMesh>, std::string> selectedMeshes(
        const std::set<MeshId>& exclude = {}, const std::optional<Selection>& known = {});

    /// The world-space points of the selection (see selectedMeshes), all exact.
    std::variant<PointSet, std::string> selectedPoints(const std::set<MeshId>& exclude = {},
                                                       const std::optional<Selection>& known = {});

    void info(const std::string& text) { _session.log(text, LogLevel::Info); }
    void warning(const std::string& text) { _session.log(text, LogLevel::Warning); }
    void error(const std::string& text) { _session.log(text, LogLevel::Error); }

private:
    Session& _session;
};

/// One built-in operator. The host registers it (spec and panel), makes it the active
/// operator when the viewer invokes it, and routes widget and selection events to it
/// while it is active. Non-blocking operators (generators, mesh operators) do their work
/// in invoke() and again on every panel change; blocking ones (algorithms) return
/// Running and call OperatorHost::operatorFinished when done, or stop in finish() when
/// popped. Callbacks must not throw for bad input; the host still catches and reports.
class BuiltinOperator {
public:
    virtual ~BuiltinOperator() = default;

    virtual OperatorSpec spec() const = 0;
    virtual Panel panel() const { return Panel(); }
    virtual InvokeOutcome invoke(OperatorContext& context) = 0;
    virtual void widgetChanged(OperatorContext& /*context*/, const WidgetEvent& /*event*/) {}
    virtual void selectionChanged(OperatorContext& /*context*/, const Selection& /*selection*/) {}
    /// The operator stops being active (another one was invoked, or it was popped).
    virtual void finish(OperatorContext& /*context*/) {}
    /// Meshes this operator created, so selection-driven operators can skip them.
    virtual std::set<MeshId> resultMeshes() const { return {}; }

    void setId(OperatorId id) { _id = id; }
    OperatorId id() const { return _id; }

protected:
    /// Shows `text` in the panel's status label (widget `labelId`).
    void setStatus(OperatorContext& context, WidgetId labelId, const std::string& text) {
        WidgetUpdate update;
        update.value = text;
        context.session().updateWidget(_id, labelId, update);
    }

private:
    OperatorId _id;
};

/// The mesh an operator shows its result in: created on first use, then updated with
/// diffs (Session::updateMesh compares with what the mesh showed).
class ResultMesh {
public:
    ResultMesh(std::string name, RenderMode mode) : _name(std::move(name)), _mode(mode) {}

    /// Starts a new result mesh on the next show() (a new invocation makes a new object).
    void reset() { _mesh.reset(); }
    /// Shows `graph`: creates the mesh, or sends what changed (marks `graph`'s changes
    /// as sent, as Session::updateMesh does).
    void show(Session& session, Graph& graph);
    /// show() for a graph that is not kept.
    void show(Session& session, Graph&& graph) { show(session, graph); }
    /// Renames the mesh (now, if it exists, and for the next one made).
    void setName(Session& session, std::string name);
    std::optional<MeshId> mesh() const { return _mesh; }

private:
    std::string _name;
    RenderMode _mode;
    std::optional<MeshId> _mesh;
};

}  // namespace nb::ops
