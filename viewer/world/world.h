#pragma once
// The viewer's world: every entity (meshes with their graphs, text labels) of every
// client, which clients are connected, the selection, and the canonical world hash.
// No Qt widgets and no GL: the renderer reads it, the net layer changes it through the
// WorldCommands interface, viewer-side tools (vertex editor, animations) through the
// direct editing calls. Single-threaded: used only on the viewer core's thread.
//
// Revisions: one counter for the whole world increases with every change; each mesh
// and text remembers the revision of its last change, and World::revision() is the
// latest of all. Renderers compare revisions to find what to redraw and upload (see
// Mesh::changesSince()).

#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "viewer/world/entity_properties.h"
#include "viewer/world/mesh_graph.h"
#include "viewer/world/world_commands.h"
#include "viewer/world/world_journal.h"
#include "viewer/world/world_types.h"

namespace nb::viewer {

class Mesh {
public:
    explicit Mesh(MeshKey key) : _key(key) {}

    MeshKey key() const { return _key; }
    const MeshProperties& properties() const { return _properties; }
    const MeshGraph& graph() const { return _graph; }

    // The revision of the last change to this mesh (graph or properties).
    std::uint64_t revision() const;
    // The revision at which this mesh was created (a consumer whose remembered revision
    // is older saw another mesh of the same key, if any).
    std::uint64_t createdRevision() const { return _createdRevision; }
    // The changes after revision `since` (0 = everything).
    MeshChanges changesSince(std::uint64_t since) const;
    // The mesh's part of the canonical world hash (world_hash.cpp): what the client sent,
    // not the viewer's state. Computed once per revision, so hashing a world after a
    // change costs a pass over the changed meshes only.
    std::uint64_t contentHash() const;

private:
    friend class World;
    MeshKey _key;
    MeshProperties _properties;
    MeshGraph _graph;
    // Selected vertex ids in the order they were selected; may hold ids that are no
    // longer selected or alive (World::selection() checks each against the graph).
    std::vector<VertexId> _selectionOrder;
    std::uint64_t _createdRevision = 0;
    std::uint64_t _propertiesRevision = 0;
    mutable bool _hashed = false;
    mutable std::uint64_t _hashedRevision = 0;
    mutable std::uint64_t _hash = 0;
};

class TextEntity {
public:
    explicit TextEntity(TextKey key) : _key(key) {}
    TextKey key() const { return _key; }
    const TextProperties& properties() const { return _properties; }
    std::uint64_t revision() const { return _revision; }

private:
    friend class World;
    TextKey _key;
    TextProperties _properties;
    std::uint64_t _revision = 0;
};

// What the world knows about a client instance.
struct ClientRecord {
    std::string name;
    bool connected = false;
};

// Selected vertices of one mesh, in the order the user selected them (Merge Vertices
// keeps the first one's position).
struct SelectedVertices {
    MeshKey mesh;
    std::vector<VertexId> vertices;
};

struct Selection {
    std::vector<EntityKey> entities;
    std::vector<SelectedVertices> vertices;
};

class World final : public WorldCommands {
public:
    using MeshMap = std::map<MeshKey, std::unique_ptr<Mesh>>;
    using TextMap = std::map<TextKey, std::unique_ptr<TextEntity>>;

    World() = default;
    World(const World&) = delete;
    World& operator=(const World&) = delete;

    // --- WorldCommands ---------------------------------------------------------------
    CommandResult createMesh(MeshKey mesh, const MeshPropertiesUpdate& properties) override;
    CommandResult createText(TextKey text, const TextPropertiesUpdate& properties) override;
    CommandResult destroyEntity(EntityKey entity) override;
    CommandResult setMeshProperties(MeshKey mesh, const MeshPropertiesUpdate& properties) override;
    CommandResult setTextProperties(TextKey text, const TextPropertiesUpdate& properties) override;
    CommandResult applyTransformation(MeshKey mesh) override;
    CommandResult applyGraphDiff(MeshKey mesh, const GraphDiffView& diff) override;

    // --- Clients -----------------------------------------------------------------------
    // Records (or renames) a client and marks it connected.
    void clientConnected(ClientInstance client, const std::string& name);
    // Marks a client disconnected; its entities stay, reported as owner_connected = false.
    void clientDisconnected(ClientInstance client);
    // Destroys every entity of `client` (Hello with resync = true).
    void removeClientEntities(ClientInstance client);
    bool isClientConnected(ClientInstance client) const;
    const ClientRecord* client(ClientInstance client) const;
    const std::map<ClientInstance, ClientRecord>& clients() const { return _clients; }

    // --- Reading -----------------------------------------------------------------------
    const MeshMap& meshes() const { return _meshes; }
    const TextMap& texts() const { return _texts; }
    const Mesh* mesh(MeshKey key) const;
    const TextEntity* text(TextKey key) const;
    std::size_t entityCount() const { return _meshes.size() + _texts.size(); }

    // The latest revision of any change in the world (entities, properties, graphs,
    // connection state, selection).
    std::uint64_t revision() const { return _revision; }
    // The latest revision at which entities were created or destroyed.
    std::uint64_t structureRevision() const { return _structureRevision; }
    // The latest revision at which the selection changed: by a selection call, or because
    // a selected entity was destroyed or a selected vertex removed (the viewer then tells
    // the clients, who otherwise would keep a selection that no longer exists).
    std::uint64_t selectionRevision() const { return _selectionRevision; }

    // The canonical 64-bit world hash of PROTOCOL.md: entities ordered by client name,
    // kind and id; properties; elements ordered by id with positions, exact text,
    // attributes and cycles. Independent of client instances, sessions and connection
    // state. Costs O(n log n) in the number of elements.
    std::uint64_t hash() const;

    // --- Selection and viewer-side edits -------------------------------------------------
    Selection selection() const;
    bool isSelected(EntityKey entity) const { return _selectedEntities.count(entity) > 0; }
    // Selected entities in key order (cheap: no vertex scan, unlike selection()).
    const std::set<EntityKey>& selectedEntities() const { return _selectedEntities; }
    void setEntitySelected(EntityKey entity, bool selected);
    // Clears the selected entities; vertex selections stay.
    void clearEntitySelection();
    // Expects an existing mesh; unknown vertex ids are ignored. Newly selected vertices
    // go to the end of the mesh's selection order.
    void setVerticesSelected(MeshKey mesh, std::span<const VertexId> vertices, bool selected);
    void clearSelection();
    // Clears the selected vertices of one mesh.
    void clearVertexSelection(MeshKey mesh);
    // Moves vertices of a mesh (vertex editor, finished animations). Validated like a diff.
    CommandResult moveVertices(MeshKey mesh, std::span<const std::uint32_t> vertexIds,
                               std::span<const double> positions);
    // The same with exact coordinates: `exact` is empty or x, y, z texts per id.
    CommandResult moveVertices(MeshKey mesh, std::span<const std::uint32_t> vertexIds,
                               std::span<const double> positions,
                               std::vector<std::string_view> exact);
    // Direct access for animations; expects valid slots. Bumps the mesh's revision.
    MeshGraph* editableGraph(MeshKey mesh, std::uint64_t* revision);

    // Removes every entity, client and selection (a student viewer before a snapshot).
    void clear();

    // Journals hear of every applied change (see world_journal.h), in the order they were
    // added: the lecture's encoder, the history, tests. Not owned; each must outlive the
    // world or be removed first. Adding one twice has no effect.
    void addJournal(WorldJournal* journal);
    void removeJournal(WorldJournal* journal);
    bool hasJournal(const WorldJournal* journal) const;

    // Bytes allocated by the world (all meshes, texts, indices).
    std::size_t memoryBytes() const;

private:
    std::uint64_t nextRevision() { return ++_revision; }
    // Drops `entity` from the selection (its selected vertices too, which leave with it).
    void forgetSelected(EntityKey entity);
    Mesh* findMesh(MeshKey key);

    MeshMap _meshes;
    TextMap _texts;
    std::vector<WorldJournal*> _journals;
    std::map<ClientInstance, ClientRecord> _clients;
    std::set<EntityKey> _selectedEntities;
    std::uint64_t _revision = 0;
    std::uint64_t _structureRevision = 0;
    std::uint64_t _selectionRevision = 0;
    // Reused by the chunks of one graph update (its buffers stay mapped), dropped after
    // the last chunk.
    DiffPlan _diffPlan;
};

}  // namespace nb::viewer
