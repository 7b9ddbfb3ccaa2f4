#include "viewer/ui/inspector.h"

#include <QFontDatabase>

#include "viewer/core/history.h"
#include "viewer/world/selection_report.h"

#include <string>

namespace nb::viewer::ui {

Inspector::Inspector(const World& world, QWidget* parent) : QPlainTextEdit(parent), _world(world) {
    setReadOnly(true);
    setLineWrapMode(QPlainTextEdit::NoWrap);
    setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
}

std::uint64_t Inspector::signature() const {
    // Mixes the selection's revision with the revisions of the meshes it touches.
    std::uint64_t h = _world.selectionRevision() * 0x9E3779B97F4A7C15ull;
    for (const auto& [key, mesh] : _world.meshes()) {
        if (_world.isSelected(EntityKey::mesh(key)) || mesh->graph().selectedVertexCount() > 0) {
            h = (h ^ mesh->revision()) * 0x100000001B3ull;
        }
    }
    for (const EntityKey& entity : _world.selectedEntities()) {
        if (const TextEntity* text = _world.text(TextKey{entity.owner, entity.id});
            text && entity.kind == EntityKind::Text) {
            h = (h ^ text->revision()) * 0x100000001B3ull;
        }
    }
    if (_history) {
        h = (h ^ (_history->lastPosition() + 1)) * 0x100000001B3ull;
        h = (h ^ _history->firstPosition()) * 0x100000001B3ull;
    }
    return h;
}

namespace {

// "created at step 3 (insert: point 3 of 14), moved at steps 5, 9"
std::string describeEvents(const History& history, const std::vector<ElementEvent>& events) {
    std::string text;
    for (std::size_t i = 0; i < events.size();) {
        const ElementEvent::What what = events[i].what;
        std::vector<std::size_t> positions;
        for (; i < events.size() && events[i].what == what; ++i)
            positions.push_back(events[i].position);
        if (!text.empty())
            text += ", ";
        text += elementEventName(what);
        text += positions.size() == 1 ? " at step " : " at steps ";
        for (std::size_t k = 0; k < positions.size() && k < 12; ++k)
            text += (k ? ", " : "") + std::to_string(positions[k]);
        if (positions.size() > 12)
            text += ", ... (" + std::to_string(positions.size()) + " in all)";
        if (positions.size() == 1) {
            const HistoryStep& step = history.step(positions.front());
            if (!step.phase.empty() || !step.description.empty())
                text +=
                    " (" + step.phase + (step.phase.empty() ? "" : ": ") + step.description + ")";
        }
    }
    return text.empty() ? "no change in the steps kept" : text;
}

// "; edges 4, 5 and face 2 went with it at step 7", for each step that removed `vertex`.
std::string describeRemovedAlong(const History& history, MeshKey mesh, std::uint32_t vertex,
                                 const std::vector<ElementEvent>& events) {
    auto list = [](const char* one, const char* many, const std::vector<std::uint32_t>& ids) {
        std::string text = ids.size() == 1 ? one : many;
        for (std::size_t k = 0; k < ids.size() && k < 12; ++k)
            text += (k ? ", " : " ") + std::to_string(ids[k]);
        return ids.size() > 12 ? text + ", ..." : text;
    };
    std::string text;
    for (const ElementEvent& event : events) {
        if (event.what != ElementEvent::What::Removed)
            continue;
        const History::RemovedAlong along = history.removedAlong(mesh, vertex, event.position);
        if (along.edges.empty() && along.faces.empty())
            continue;
        text += "; ";
        if (!along.edges.empty())
            text += list("edge", "edges", along.edges);
        if (!along.edges.empty() && !along.faces.empty())
            text += " and ";
        if (!along.faces.empty())
            text += list("face", "faces", along.faces);
        text += " went with it at step " + std::to_string(event.position);
    }
    return text;
}

}  // namespace

std::string Inspector::historyReport() const {
    if (!_history || _history->lastPosition() == _history->firstPosition()) {
        return {};
    }
    constexpr std::size_t kMaxVertices = 20;
    std::string text;
    const Selection selection = _world.selection();
    for (const SelectedVertices& selected : selection.vertices) {
        std::size_t shown = 0;
        for (VertexId v : selected.vertices) {
            if (shown++ == kMaxVertices) {
                text += "  (more vertices not shown)\n";
                break;
            }
            const std::vector<ElementEvent> events =
                _history->elementHistory(selected.mesh, ElementKind::Vertex, v.value);
            text += "  vertex " + std::to_string(v.value) + ": " +
                    describeEvents(*_history, events) +
                    describeRemovedAlong(*_history, selected.mesh, v.value, events) + "\n";
        }
    }
    return text.empty() ? text : "History (steps of the timeline)\n" + text;
}

void Inspector::refresh() {
    if (!_shown) {
        return;  // read when shown
    }
    const std::uint64_t now = signature();
    if (_shownOnce && now == _shownSignature) {
        return;
    }
    _shownOnce = true;
    _shownSignature = now;
    std::string report = selectionReport(_world);
    if (const std::string history = historyReport(); !history.empty()) {
        report += "\n" + history;
    }
    setPlainText(QString::fromStdString(report));
}

void Inspector::setShown(bool shown) {
    _shown = shown;
    refresh();
}

}  // namespace nb::viewer::ui
