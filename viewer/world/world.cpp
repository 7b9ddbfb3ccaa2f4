#include "viewer/world/world.h"

#include <gmp.h>

#include <algorithm>
#include <string>

namespace nb::viewer {

namespace {

CommandError unknownMesh(MeshKey key, const char* field) {
    return CommandError{ErrorCode::UnknownId, field,
                        "mesh " + std::to_string(key.id) + " does not exist"};
}

// Exact p * scale + offset for one rational coordinate text; scale and offset are doubles,
// hence exact rationals themselves. Returns false on text GMP cannot read.
bool transformRational(std::string_view text, double scale, double offset, std::string& out) {
    mpq_t p, s, o;
    mpq_inits(p, s, o, nullptr);
    if (!text.empty() && text[0] == '+') {
        text.remove_prefix(1);  // GMP reads a sign only as '-'
    }
    const std::string copy(text);
    bool ok = mpq_set_str(p, copy.c_str(), 10) == 0;
    if (ok) {
        mpq_canonicalize(p);
        mpq_set_d(s, scale);
        mpq_set_d(o, offset);
        mpq_mul(p, p, s);
        mpq_add(p, p, o);
        char* str = mpq_get_str(nullptr, 10, p);
        out = str;
        void (*freeFunc)(void*, size_t);
        mp_get_memory_functions(nullptr, nullptr, &freeFunc);
        freeFunc(str, std::char_traits<char>::length(str) + 1);
    }
    mpq_clears(p, s, o, nullptr);
    return ok;
}

}  // namespace

std::uint64_t Mesh::revision() const {
    return std::max(_graph.revision(), _propertiesRevision);
}

MeshChanges Mesh::changesSince(std::uint64_t since) const {
    MeshChanges changes;
    _graph.changesSince(since, changes);
    if (since < _createdRevision) {
        changes.full = true;
        changes.topology = true;
    }
    changes.properties = changes.full || since < _propertiesRevision;
    changes.revision = revision();
    return changes;
}

// --- Entities -------------------------------------------------------------------------

Mesh* World::findMesh(MeshKey key) {
    auto it = _meshes.find(key);
    return it == _meshes.end() ? nullptr : it->second.get();
}

const Mesh* World::mesh(MeshKey key) const {
    auto it = _meshes.find(key);
    return it == _meshes.end() ? nullptr : it->second.get();
}

const TextEntity* World::text(TextKey key) const {
    auto it = _texts.find(key);
    return it == _texts.end() ? nullptr : it->second.get();
}

CommandResult World::createMesh(MeshKey key, const MeshPropertiesUpdate& properties) {
    if (_meshes.count(key)) {
        return CommandError{ErrorCode::DuplicateId, "mesh",
                            "mesh " + std::to_string(key.id) + " exists already"};
    }
    if (auto e = validateMeshProperties(properties)) {
        e->field = "properties." + e->field;
        return e;
    }
    auto mesh = std::make_unique<Mesh>(key);
    properties.applyTo(mesh->_properties);
    const std::uint64_t rev = nextRevision();
    mesh->_createdRevision = rev;
    mesh->_propertiesRevision = rev;
    mesh->_graph.clear(rev);
    _meshes.emplace(key, std::move(mesh));
    _structureRevision = rev;
    for (WorldJournal* journal : _journals) {
        journal->createMesh(key, properties);
    }
    return std::nullopt;
}

CommandResult World::createText(TextKey key, const TextPropertiesUpdate& properties) {
    if (_texts.count(key)) {
        return CommandError{ErrorCode::DuplicateId, "text",
                            "text " + std::to_string(key.id) + " exists already"};
    }
    if (auto e = validateTextProperties(properties)) {
        e->field = "properties." + e->field;
        return e;
    }
    auto text = std::make_unique<TextEntity>(key);
    properties.applyTo(text->_properties);
    text->_revision = nextRevision();
    _structureRevision = text->_revision;
    _texts.emplace(key, std::move(text));
    for (WorldJournal* journal : _journals) {
        journal->createText(key, properties);
    }
    return std::nullopt;
}

CommandResult World::destroyEntity(EntityKey entity) {
    forgetSelected(entity);
    bool erased = false;
    if (entity.kind == EntityKind::Mesh) {
        erased = _meshes.erase(MeshKey{entity.owner, entity.id}) > 0;
    } else if (entity.kind == EntityKind::Text) {
        erased = _texts.erase(TextKey{entity.owner, entity.id}) > 0;
    } else {
        return CommandError{ErrorCode::Unsupported, "entity.kind",
                            "transform gizmos are not supported by this viewer yet"};
    }
    if (!erased) {
        return CommandError{ErrorCode::UnknownId, "entity.id",
                            std::string(entity.kind == EntityKind::Mesh ? "mesh " : "text ") +
                                std::to_string(entity.id) + " does not exist"};
    }
    _structureRevision = nextRevision();
    for (WorldJournal* journal : _journals) {
        journal->destroyEntity(entity);
    }
    return std::nullopt;
}

CommandResult World::setMeshProperties(MeshKey key, const MeshPropertiesUpdate& properties) {
    Mesh* mesh = findMesh(key);
    if (!mesh) {
        return unknownMesh(key, "mesh");
    }
    if (auto e = validateMeshProperties(properties)) {
        e->field = "properties." + e->field;
        return e;
    }
    properties.applyTo(mesh->_properties);
    mesh->_propertiesRevision = nextRevision();
    for (WorldJournal* journal : _journals) {
        journal->setMeshProperties(key, properties);
    }
    return std::nullopt;
}

CommandResult World::setTextProperties(TextKey key, const TextPropertiesUpdate& properties) {
    auto it = _texts.find(key);
    if (it == _texts.end()) {
        return CommandError{ErrorCode::UnknownId, "text",
                            "text " + std::to_string(key.id) + " does not exist"};
    }
    if (auto e = validateTextProperties(properties)) {
        e->field = "properties." + e->field;
        return e;
    }
    properties.applyTo(it->second->_properties);
    it->second->_revision = nextRevision();
    for (WorldJournal* journal : _journals) {
        journal->setTextProperties(key, properties);
    }
    return std::nullopt;
}

CommandResult World::applyTransformation(MeshKey key) {
    Mesh* mesh = findMesh(key);
    if (!mesh) {
        return unknownMesh(key, "mesh");
    }
    MeshProperties& props = mesh->_properties;
    const double scale[3] = {props.worldScale.x, props.worldScale.y, props.worldScale.z};
    const double offset[3] = {props.worldPosition.x, props.worldPosition.y, props.worldPosition.z};
    MeshGraph& graph = mesh->_graph;
    // Compute every new exact text first, so a failure changes nothing.
    std::vector<std::pair<Slot, std::string>> exact;
    if (graph.hasExact()) {
        std::string joined, part;
        for (Slot s = 0; s < graph.vertexSlotCount(); ++s) {
            std::string_view text = graph.exact(s);
            if (text.empty() || !(graph.vertexStates()[s] & kStateAlive)) {
                continue;
            }
            joined.clear();
            for (int k = 0; k < 3; ++k) {
                const std::size_t end = k < 2 ? text.find('\n') : text.size();
                if (!transformRational(text.substr(0, end), scale[k], offset[k], part)) {
                    return CommandError{ErrorCode::Internal, "mesh",
                                        "cannot read exact coordinate of a vertex"};
                }
                joined += part;
                if (k < 2) {
                    joined += '\n';
                    text.remove_prefix(end + 1);
                }
            }
            exact.emplace_back(s, joined);
        }
    }
    for (WorldJournal* journal : _journals) {
        journal->beforeGraphChange();
    }
    const std::uint64_t rev = nextRevision();
    graph.transformPositions(scale, offset, rev);
    for (const auto& [slot, text] : exact) {
        graph.setExact(slot, text, rev);
    }
    props.worldPosition = glm::dvec3(0.0);
    props.worldScale = glm::dvec3(1.0);
    mesh->_propertiesRevision = rev;
    for (WorldJournal* journal : _journals) {
        journal->applyTransformation(key);
    }
    return std::nullopt;
}

CommandResult World::applyGraphDiff(MeshKey key, const GraphDiffView& diff) {
    Mesh* mesh = findMesh(key);
    if (!mesh) {
        return unknownMesh(key, "mesh");
    }
    DiffPlan& plan = _diffPlan;
    if (auto e = mesh->_graph.validate(diff, &plan)) {
        plan = DiffPlan();
        return e;
    }
    for (WorldJournal* journal : _journals) {
        journal->beforeGraphChange();
        journal->beforeGraphDiff(key, diff);
    }
    const std::size_t selectedBefore = mesh->_graph.selectedVertexCount();
    mesh->_graph.apply(diff, nextRevision(), &plan);
    if (!diff.moreFollows) {
        plan = DiffPlan();
    }
    if (mesh->_graph.selectedVertexCount() != selectedBefore) {
        _selectionRevision = _revision;  // selected vertices were removed
    }
    for (WorldJournal* journal : _journals) {
        journal->applyGraphDiff(key, diff);
    }
    return std::nullopt;
}

// --- Clients --------------------------------------------------------------------------

void World::clientConnected(ClientInstance client, const std::string& name) {
    ClientRecord& record = _clients[client];
    record.name = name;
    record.connected = true;
    nextRevision();
    for (WorldJournal* journal : _journals) {
        journal->clientChanged(client, name, true);
    }
}

void World::clientDisconnected(ClientInstance client) {
    auto it = _clients.find(client);
    if (it != _clients.end() && it->second.connected) {
        it->second.connected = false;
        nextRevision();
        for (WorldJournal* journal : _journals) {
            journal->clientChanged(client, it->second.name, false);
        }
    }
}

void World::removeClientEntities(ClientInstance client) {
    bool removed = false;
    for (auto it = _meshes.begin(); it != _meshes.end();) {
        if (it->first.owner == client) {
            forgetSelected(EntityKey::mesh(it->first));
            it = _meshes.erase(it);
            removed = true;
        } else {
            ++it;
        }
    }
    for (auto it = _texts.begin(); it != _texts.end();) {
        if (it->first.owner == client) {
            forgetSelected(EntityKey::text(it->first));
            it = _texts.erase(it);
            removed = true;
        } else {
            ++it;
        }
    }
    if (removed) {
        _structureRevision = nextRevision();
        for (WorldJournal* journal : _journals) {
            journal->clientEntitiesRemoved(client);
        }
    }
}

void World::clear() {
    _meshes.clear();
    _texts.clear();
    _clients.clear();
    _selectedEntities.clear();
    _structureRevision = nextRevision();
    _selectionRevision = _structureRevision;
    for (WorldJournal* journal : _journals) {
        journal->worldCleared();
    }
}

bool World::isClientConnected(ClientInstance client) const {
    auto it = _clients.find(client);
    return it != _clients.end() && it->second.connected;
}

const ClientRecord* World::client(ClientInstance client) const {
    auto it = _clients.find(client);
    return it == _clients.end() ? nullptr : &it->second;
}

// --- Selection and edits ----------------------------------------------------------------

Selection World::selection() const {
    Selection selection;
    selection.entities.assign(_selectedEntities.begin(), _selectedEntities.end());
    for (const auto& [key, mesh] : _meshes) {
        const MeshGraph& g = mesh->graph();
        SelectedVertices selected{key, {}};
        const auto states = g.vertexStates();
        for (VertexId v : mesh->_selectionOrder) {
            const Slot s = g.vertexSlot(v);
            if (s != kNoSlot &&
                (states[s] & (kStateAlive | kStateSelected)) == (kStateAlive | kStateSelected)) {
                selected.vertices.push_back(v);
            }
        }
        if (!selected.vertices.empty()) {
            selection.vertices.push_back(std::move(selected));
        }
    }
    return selection;
}

void World::setEntitySelected(EntityKey entity, bool selected) {
    const bool exists = entity.kind == EntityKind::Mesh
                            ? _meshes.count(MeshKey{entity.owner, entity.id}) > 0
                            : _texts.count(TextKey{entity.owner, entity.id}) > 0;
    if (!exists) {
        return;
    }
    const bool changed =
        selected ? _selectedEntities.insert(entity).second : _selectedEntities.erase(entity) > 0;
    if (changed) {
        _selectionRevision = nextRevision();
    }
}

void World::forgetSelected(EntityKey entity) {
    bool dropped = _selectedEntities.erase(entity) > 0;
    if (entity.kind == EntityKind::Mesh) {
        const Mesh* mesh = findMesh(MeshKey{entity.owner, entity.id});
        dropped = dropped || (mesh && mesh->graph().selectedVertexCount() > 0);
    }
    if (dropped) {
        _selectionRevision = nextRevision();
    }
}

void World::setVerticesSelected(MeshKey key, std::span<const VertexId> vertices, bool selected) {
    Mesh* mesh = findMesh(key);
    if (!mesh) {
        return;
    }
    const std::uint64_t rev = nextRevision();
    auto& order = mesh->_selectionOrder;
    for (VertexId v : vertices) {
        const Slot s = mesh->_graph.vertexSlot(v);
        if (s == kNoSlot) {
            continue;
        }
        const bool was = mesh->_graph.vertexStates()[s] & kStateSelected;
        if (selected && !was) {
            std::erase(order, v);  // an entry left from before the vertex was removed
            order.push_back(v);
        } else if (!selected && was) {
            std::erase(order, v);
        }
        mesh->_graph.setSelected(s, selected, rev);
    }
    // Vertices removed while selected leave entries behind; drop them (keeping the
    // order) before they outnumber the mesh's vertices.
    if (order.size() > 64 && order.size() > 2 * mesh->_graph.vertexCount()) {
        const MeshGraph& g = mesh->_graph;
        std::erase_if(order, [&g](VertexId v) {
            const Slot s = g.vertexSlot(v);
            return s == kNoSlot || !(g.vertexStates()[s] & kStateSelected);
        });
    }
    _selectionRevision = rev;
}

void World::clearVertexSelection(MeshKey key) {
    Mesh* mesh = findMesh(key);
    if (!mesh) {
        return;
    }
    const std::uint64_t rev = nextRevision();
    const auto states = mesh->_graph.vertexStates();
    for (Slot s = 0; s < states.size(); ++s) {
        if (states[s] & kStateSelected) {
            mesh->_graph.setSelected(s, false, rev);
        }
    }
    _selectionRevision = rev;
    mesh->_selectionOrder.clear();
}

void World::clearEntitySelection() {
    if (!_selectedEntities.empty()) {
        _selectedEntities.clear();
        _selectionRevision = nextRevision();
    }
}

void World::clearSelection() {
    _selectedEntities.clear();
    const std::uint64_t rev = nextRevision();
    _selectionRevision = rev;
    for (auto& [key, mesh] : _meshes) {
        const auto states = mesh->_graph.vertexStates();
        for (Slot s = 0; s < states.size(); ++s) {
            if (states[s] & kStateSelected) {
                mesh->_graph.setSelected(s, false, rev);
            }
        }
        mesh->_selectionOrder.clear();
    }
}

CommandResult World::moveVertices(MeshKey key, std::span<const std::uint32_t> vertexIds,
                                  std::span<const double> positions) {
    return moveVertices(key, vertexIds, positions, {});
}

CommandResult World::moveVertices(MeshKey key, std::span<const std::uint32_t> vertexIds,
                                  std::span<const double> positions,
                                  std::vector<std::string_view> exact) {
    GraphDiffView diff;
    diff.movedVertices.ids = vertexIds;
    diff.movedVertices.positions = positions;
    diff.movedVertices.exact = std::move(exact);
    return applyGraphDiff(key, diff);
}

MeshGraph* World::editableGraph(MeshKey key, std::uint64_t* revision) {
    Mesh* mesh = findMesh(key);
    if (!mesh) {
        return nullptr;
    }
    *revision = nextRevision();
    for (WorldJournal* journal : _journals) {
        journal->graphEdited(key, *revision);
    }
    return &mesh->_graph;
}

std::size_t World::memoryBytes() const {
    std::size_t bytes = sizeof(*this);
    for (const auto& [key, mesh] : _meshes) {
        bytes += sizeof(Mesh) + mesh->_properties.name.capacity() + mesh->_graph.memoryBytes() -
                 sizeof(MeshGraph) + 64;  // map node
    }
    for (const auto& [key, text] : _texts) {
        bytes += sizeof(TextEntity) + text->_properties.text.capacity() + 64;
    }
    return bytes;
}

void World::addJournal(WorldJournal* journal) {
    if (journal != nullptr && !hasJournal(journal)) {
        _journals.push_back(journal);
    }
}

void World::removeJournal(WorldJournal* journal) {
    std::erase(_journals, journal);
}

bool World::hasJournal(const WorldJournal* journal) const {
    return std::find(_journals.begin(), _journals.end(), journal) != _journals.end();
}

}  // namespace nb::viewer
