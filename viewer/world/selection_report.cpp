#include "viewer/world/selection_report.h"

#include <charconv>
#include <string_view>

namespace nb::viewer {

namespace {

void appendNumber(std::string& out, double value) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    out.append(buffer, result.ptr);
}

void appendVector(std::string& out, glm::dvec3 v) {
    out += '(';
    for (int i = 0; i < 3; ++i) {
        if (i > 0) {
            out += ", ";
        }
        appendNumber(out, v[i]);
    }
    out += ')';
}

std::string clientName(const World& world, ClientInstance owner) {
    const ClientRecord* client = world.client(owner);
    if (client == nullptr) {
        return "unknown client";
    }
    return "client '" + client->name + "'" + (client->connected ? "" : " (disconnected)");
}

std::string renderModeName(std::uint32_t mode) {
    if (mode == 0) {
        return "none (invisible, selectable)";
    }
    std::string out;
    for (auto [bit, name] : {std::pair{kRenderVertices, "vertices"},
                             std::pair{kRenderEdges, "edges"}, std::pair{kRenderFaces, "faces"}}) {
        if (mode & bit) {
            out += out.empty() ? name : std::string(" + ") + name;
        }
    }
    return out + (mode & kRenderReadable && mode & (kRenderVertices | kRenderEdges)
                      ? " (where readable)"
                      : "");
}

void describeMesh(std::string& out, const World& world, MeshKey key, const Mesh& mesh) {
    const MeshProperties& p = mesh.properties();
    const MeshGraph& g = mesh.graph();
    out += "Mesh " + std::to_string(key.id) + " \"" + p.name + "\" of " +
           clientName(world, key.owner) + "\n";
    out += "  " + std::to_string(g.vertexCount()) + " vertices, " + std::to_string(g.edgeCount()) +
           " edges, " + std::to_string(g.faceCount()) + " faces" +
           (g.isClosedSurface() ? ", a closed surface" : "") + "\n";
    out += "  world position ";
    appendVector(out, p.worldPosition);
    out += ", scale ";
    appendVector(out, p.worldScale);
    out += "\n  shows " + renderModeName(p.renderMode) + (p.visible ? "" : ", hidden") + "\n";
}

// "x\ny\nz" as "(x, y, z)".
std::string exactTriple(std::string_view joined) {
    std::string out = "(";
    for (char c : joined) {
        out += c == '\n' ? std::string_view(", ") : std::string_view(&c, 1);
    }
    return out + ")";
}

}  // namespace

std::string selectionReport(const World& world, std::size_t maxVertices) {
    const Selection selection = world.selection();
    if (selection.entities.empty() && selection.vertices.empty()) {
        return "Nothing is selected. Right click a mesh to select it (Shift adds), or click it "
               "in the outliner.\n";
    }
    std::string out;
    for (const EntityKey& entity : selection.entities) {
        if (entity.kind == EntityKind::Mesh) {
            const MeshKey key{entity.owner, entity.id};
            if (const Mesh* mesh = world.mesh(key)) {
                describeMesh(out, world, key, *mesh);
            }
        } else if (entity.kind == EntityKind::Text) {
            if (const TextEntity* text = world.text(TextKey{entity.owner, entity.id})) {
                out += "Text " + std::to_string(entity.id) + " of " +
                       clientName(world, entity.owner) + ": \"" + text->properties().text +
                       "\" at ";
                appendVector(out, text->properties().worldPosition);
                out += "\n";
            }
        }
    }
    std::size_t listed = 0;
    std::size_t total = 0;
    for (const SelectedVertices& selected : selection.vertices) {
        const Mesh* mesh = world.mesh(selected.mesh);
        if (mesh == nullptr) {
            continue;
        }
        total += selected.vertices.size();
        const MeshGraph& g = mesh->graph();
        out += "Selected vertices of mesh " + std::to_string(selected.mesh.id) + " \"" +
               mesh->properties().name + "\": " + std::to_string(selected.vertices.size()) + "\n";
        for (VertexId id : selected.vertices) {
            if (listed == maxVertices) {
                break;
            }
            const Slot slot = g.vertexSlot(id);
            if (slot == kNoSlot) {
                continue;
            }
            ++listed;
            out += "  vertex " + std::to_string(id.value) + "  ";
            appendVector(out, g.position(slot));
            if (const std::string_view exact = g.exact(slot); !exact.empty()) {
                out += "  exact " + exactTriple(exact);
            }
            if (const std::string_view label = g.label(ElementKind::Vertex, slot); !label.empty()) {
                out += "  label \"" + std::string(label) + "\"";
            }
            out += "\n";
        }
    }
    if (listed < total) {
        out += "  ... and " + std::to_string(total - listed) + " more vertices\n";
    }
    return out;
}

}  // namespace nb::viewer
