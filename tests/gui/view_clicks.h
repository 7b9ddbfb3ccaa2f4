#pragma once
// Where the main window's render view draws a mesh's vertices, and right clicks on them:
// what the GUI tests with the operator host use to pick vertices like a user.

#include "viewer/ui/main_window.h"
#include "viewer/ui/render_view.h"

#include "viewer/core/viewer_core.h"
#include "viewer/input/picking.h"

#include <QTest>

#include <vector>

namespace nb::viewer::testing {

/// Where a vertex of the mesh is drawn, in widget coordinates ((-1, -1) when off screen).
inline QPoint widgetPointOf(ui::MainWindow& window, MeshKey mesh, VertexId vertex) {
    ui::RenderView* view = window.renderView();
    const tools::PickView pick = view->pickView();
    const MeshGraph& graph = view->world().mesh(mesh)->graph();
    const auto px = input::projectToPixel(
        pick.clipFromWorld, glm::vec3(graph.position(graph.vertexSlot(vertex))), pick.viewportPx);
    const qreal ratio = view->devicePixelRatioF();
    return px ? QPoint(int(px->x / ratio), int(px->y / ratio)) : QPoint(-1, -1);
}

/// Whether the vertex is drawn at least `apartPx` (Manhattan) from every other live vertex
/// of its mesh, so that a right click on it picks it.
inline bool pickable(ui::MainWindow& window, MeshKey mesh, VertexId vertex, int apartPx = 20) {
    const MeshGraph& graph = window.renderView()->world().mesh(mesh)->graph();
    const QPoint p = widgetPointOf(window, mesh, vertex);
    for (Slot s = 0; s < graph.vertexSlotCount(); ++s) {
        const VertexId other{graph.vertexIds()[s]};
        if ((graph.vertexStates()[s] & kStateAlive) && other != vertex &&
            (widgetPointOf(window, mesh, other) - p).manhattanLength() < apartPx) {
            return false;
        }
    }
    return p.x() >= 0;
}

/// The vertex cycles of the mesh's live faces.
inline std::vector<std::vector<VertexId>> faceCycles(const MeshGraph& graph) {
    std::vector<std::vector<VertexId>> faces;
    std::vector<Slot> cycle;
    for (Slot f = 0; f < graph.faceSlotCount(); ++f) {
        if (!(graph.faceStates()[f] & kStateAlive)) {
            continue;
        }
        graph.faceCycle(f, cycle);
        std::vector<VertexId> ids;
        for (const Slot s : cycle) {
            ids.push_back(VertexId{graph.vertexIds()[s]});
        }
        faces.push_back(std::move(ids));
    }
    return faces;
}

/// A right click on the vertex (Shift: adds it), as the user does it.
inline void rightClickVertex(ui::MainWindow& window, MeshKey mesh, VertexId vertex,
                             Qt::KeyboardModifiers modifiers = {}) {
    QTest::mouseClick(window.renderView(), Qt::RightButton, modifiers,
                      widgetPointOf(window, mesh, vertex));
}

}  // namespace nb::viewer::testing
