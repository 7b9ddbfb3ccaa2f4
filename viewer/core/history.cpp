#include "viewer/core/history.h"

#include <algorithm>
#include <deque>
#include <utility>

#include "viewer/core/graph_diff_inverse.h"
#include "viewer/net/lecture_codec.h"

namespace nb::viewer {

using Clock = std::chrono::steady_clock;

namespace {

// The lecture number the history's frames carry (they never leave the process).
constexpr std::uint64_t kHistoryLecture = 1;
// Keyframes are at least this far apart in change bytes, so a history of tiny worlds does
// not take a snapshot at every step.
constexpr std::size_t kMinKeyframeSpacing = 64u << 10;

std::string mib(std::size_t bytes) {
    return std::to_string((bytes + (1u << 19)) >> 20) + " MiB";
}

// Notes what the world commands of a step do, per mesh, without applying them.
class ChangeCollector final : public WorldCommands {
public:
    std::map<MeshKey, MeshStepChanges> meshes;

    CommandResult createMesh(MeshKey mesh, const MeshPropertiesUpdate&) override {
        meshes[mesh].created = true;
        return std::nullopt;
    }
    CommandResult createText(TextKey, const TextPropertiesUpdate&) override { return std::nullopt; }
    CommandResult destroyEntity(EntityKey entity) override {
        if (entity.kind == EntityKind::Mesh)
            meshes[MeshKey{entity.owner, entity.id}].destroyed = true;
        return std::nullopt;
    }
    CommandResult setMeshProperties(MeshKey mesh, const MeshPropertiesUpdate&) override {
        meshes[mesh].propertiesChanged = true;
        return std::nullopt;
    }
    CommandResult setTextProperties(TextKey, const TextPropertiesUpdate&) override {
        return std::nullopt;
    }
    CommandResult applyTransformation(MeshKey mesh) override {
        meshes[mesh].propertiesChanged = true;
        return std::nullopt;
    }
    CommandResult applyGraphDiff(MeshKey mesh, const GraphDiffView& diff) override {
        MeshStepChanges& c = meshes[mesh];
        c.reset = c.reset || diff.reset;
        auto append = [](std::vector<std::uint32_t>& to, std::span<const std::uint32_t> ids) {
            to.insert(to.end(), ids.begin(), ids.end());
        };
        append(c.removedFaces, diff.removedFaces);
        append(c.removedEdges, diff.removedEdges);
        append(c.removedVertices, diff.removedVertices);
        for (std::size_t i = 0; i < diff.addedVertices.count(); ++i)
            c.addedVertices.push_back(diff.addedVertices.idAt(i));
        for (std::size_t i = 0; i < diff.addedEdges.count(); ++i)
            c.addedEdges.push_back(diff.addedEdges.idAt(i));
        for (std::size_t i = 0; i < diff.addedFaces.count(); ++i)
            c.addedFaces.push_back(diff.addedFaces.idAt(i));
        append(c.movedVertices, diff.movedVertices.ids);
        auto changed = [&c](ElementKind kind) -> std::vector<std::uint32_t>& {
            return kind == ElementKind::Vertex ? c.changedVertices
                   : kind == ElementKind::Edge ? c.changedEdges
                                               : c.changedFaces;
        };
        for (const ColorAttributeView& a : diff.colors)
            append(changed(a.kind), a.ids);
        for (const SizeAttributeView& a : diff.sizes)
            append(changed(a.kind), a.ids);
        for (const FlagAttributeView& a : diff.flags) {
            append(changed(a.kind), a.setIds);
            append(changed(a.kind), a.clearedIds);
        }
        for (const LabelAttributeView& a : diff.labels)
            append(changed(a.kind), a.ids);
        return std::nullopt;
    }
};

bool contains(const std::vector<std::uint32_t>& ids, std::uint32_t id) {
    return std::find(ids.begin(), ids.end(), id) != ids.end();
}

// Whether edge or face `id` of `graph` goes along when a diff removes `vertices` and
// `edges` (a vertex takes its edges and faces, an edge its faces).
bool goesAlong(const MeshGraph& graph, ElementKind kind, std::uint32_t id,
               const std::vector<std::uint32_t>& vertices,
               const std::vector<std::uint32_t>& edges) {
    const auto ids = graph.vertexIds();
    if (kind == ElementKind::Edge) {
        const Slot e = graph.edgeSlot(EdgeId{id});
        return e != kNoSlot && (contains(vertices, ids[graph.edgeEndpoints()[2 * e]]) ||
                                contains(vertices, ids[graph.edgeEndpoints()[2 * e + 1]]));
    }
    const Slot f = graph.faceSlot(FaceId{id});
    if (kind != ElementKind::Face || f == kNoSlot)
        return false;
    std::vector<Slot> cycle;
    graph.faceCycle(f, cycle);
    for (std::size_t i = 0; i < cycle.size(); ++i) {
        if (contains(vertices, ids[cycle[i]]))
            return true;
        const Slot e = graph.edgeBetween(cycle[i], cycle[(i + 1) % cycle.size()]);
        if (e != kNoSlot && contains(edges, graph.edgeIds()[e]))
            return true;
    }
    return false;
}

}  // namespace

const char* elementEventName(ElementEvent::What what) {
    switch (what) {
        case ElementEvent::What::Created:
            return "created";
        case ElementEvent::What::Moved:
            return "moved";
        case ElementEvent::What::Changed:
            return "changed";
        case ElementEvent::What::Removed:
            return "removed";
    }
    return "?";
}

class History::Impl final : public WorldJournal {
public:
    // How to take back one change of a step: destroy an entity the step created (no
    // diffs), or apply `diffs` to the mesh `entity`.
    // How to take back one change of a step: frames of the lecture encoding (as compact
    // as the change itself), applied in order.
    struct Undo {
        std::vector<std::string> frames;
    };
    struct StepUndo {
        bool invertible = false;
        std::vector<Undo> ops;  // in the order the changes were made
        std::size_t bytes = 0;
    };

    struct Keyframe {
        std::size_t position = 0;  // the world after this many steps
        std::size_t update = 0;    // the first update after it
        std::string snapshot;
    };

    explicit Impl(World& w) : live(w), encoder(kHistoryLecture, w) { attach(); }
    ~Impl() override { live.removeJournal(this); }

    // Starts recording: the live world as it is becomes the oldest position kept.
    void attach() {
        keyframes.push_back(
            {lastPosition(), firstUpdate + updates.size(), encoder.snapshot(std::nullopt, {})});
        stats.keyframeBytes = keyframes.back().snapshot.size();
        stats.keyframes = 1;
        live.addJournal(this);
        attached = true;
    }

    // Stops recording and forgets everything; the numbering of steps goes on.
    void detach() {
        live.removeJournal(this);
        attached = false;
        encoder.takeUpdates();
        openFrames.clear();
        firstPosition = lastPosition();
        firstUpdate += updates.size();
        steps.clear();
        stepEnds.clear();
        undos.clear();
        undo.clear();
        invertible = true;
        stats.inverseBytes = 0;
        updates.clear();
        updateMicros.clear();
        keyframes.clear();
        stats.changeBytes = stats.keyframeBytes = stats.keyframes = 0;
        sinceKeyframe = 0;
        open = false;
        openChanges = 0;
        shown.reset();
        pastPosition.reset();
        pastExtra = 0;
        past.clear();
    }

    // A change that the step's inverse cannot undo: stepping back over it rebuilds.
    void opaque() {
        changed();
        invertible = false;
    }

    // A change was applied: the current step is open from now on.
    void changed() {
        if (!open) {
            open = true;
            openedAt = Clock::now();
        }
        ++openChanges;
    }

    // --- WorldJournal: each call goes to the encoder, which stores the change -------------
    CommandResult createMesh(MeshKey mesh, const MeshPropertiesUpdate& properties) override {
        changed();
        undo.push_back(undoFrames([&] { undoEncoder.destroyEntity(EntityKey::mesh(mesh)); }));
        return encoder.createMesh(mesh, properties);
    }
    CommandResult createText(TextKey text, const TextPropertiesUpdate& properties) override {
        changed();
        undo.push_back(undoFrames([&] { undoEncoder.destroyEntity(EntityKey::text(text)); }));
        return encoder.createText(text, properties);
    }
    CommandResult destroyEntity(EntityKey entity) override {
        opaque();
        return encoder.destroyEntity(entity);
    }
    CommandResult setMeshProperties(MeshKey mesh, const MeshPropertiesUpdate& properties) override {
        opaque();
        return encoder.setMeshProperties(mesh, properties);
    }
    CommandResult setTextProperties(TextKey text, const TextPropertiesUpdate& properties) override {
        opaque();
        return encoder.setTextProperties(text, properties);
    }
    CommandResult applyTransformation(MeshKey mesh) override {
        opaque();
        return encoder.applyTransformation(mesh);
    }
    void beforeGraphDiff(MeshKey mesh, const GraphDiffView& diff) override {
        if (invertible)
            invertible = inverter.before(live.mesh(mesh)->graph(), diff);
    }
    CommandResult applyGraphDiff(MeshKey mesh, const GraphDiffView& diff) override {
        changed();
        if (invertible) {
            std::vector<OwnedGraphDiff> diffs;
            invertible = inverter.after(live.mesh(mesh)->graph(), diffs);
            if (invertible) {
                undo.push_back(undoFrames([&] {
                    for (const OwnedGraphDiff& d : diffs)
                        undoEncoder.applyGraphDiff(mesh, d.view());
                }));
            }
        }
        return encoder.applyGraphDiff(mesh, diff);
    }
    void clientChanged(ClientInstance client, const std::string& name, bool connected) override {
        opaque();
        encoder.clientChanged(client, name, connected);
    }
    void clientEntitiesRemoved(ClientInstance client) override {
        opaque();
        encoder.clientEntitiesRemoved(client);
    }
    void graphEdited(MeshKey mesh, std::uint64_t revision) override {
        opaque();
        encoder.graphEdited(mesh, revision);
    }
    void beforeGraphChange() override { encoder.beforeGraphChange(); }
    void worldCleared() override {
        opaque();
        encoder.worldCleared();
    }

    // --- Steps ---------------------------------------------------------------------------

    // The step ending now: the changes since the last step, under `step`'s label.
    void close(HistoryStep step) {
        // The frames seen while animations ran keep their times from the first of them;
        // the rest came with (or after) the last one.
        const std::int64_t lastMicros =
            openFrames.empty() ? 0 : micros(openFrames.back().second - openFrames.front().second);
        for (auto& [frame, at] : openFrames) {
            updateMicros.push_back(micros(at - openFrames.front().second));
            step.bytes += frame.size();
            updates.push_back(std::move(frame));
        }
        step.changes = openFrames.size();
        openFrames.clear();
        std::vector<std::string> frames = encoder.takeUpdates();
        step.changes += frames.size();
        for (std::string& frame : frames) {
            step.bytes += frame.size();
            updates.push_back(std::move(frame));
            updateMicros.push_back(lastMicros);
        }
        stats.changeBytes += step.bytes;
        stats.receivedBytes += step.bytes;
        sinceKeyframe += step.bytes;
        steps.push_back(std::move(step));
        stepEnds.push_back(firstUpdate + updates.size());
        StepUndo stepUndo;
        stepUndo.invertible = invertible;
        if (invertible) {
            stepUndo.ops = std::move(undo);
            for (const Undo& op : stepUndo.ops)
                for (const std::string& frame : op.frames)
                    stepUndo.bytes += frame.size();
            stats.inverseBytes += stepUndo.bytes;
        }
        undos.push_back(std::move(stepUndo));
        undo.clear();
        invertible = true;
        open = false;
        openChanges = 0;
        // A keyframe once the changes since the last one outweigh the world (its memory is
        // a few times its encoding): rebuilding from it is then cheaper than replaying.
        if (sinceKeyframe >= std::max(live.memoryBytes(), kMinKeyframeSpacing))
            takeKeyframe();
        enforceCap();
    }

    void takeKeyframe() {
        keyframes.push_back(
            {lastPosition(), firstUpdate + updates.size(), encoder.snapshot(std::nullopt, {})});
        stats.keyframeBytes += keyframes.back().snapshot.size();
        stats.keyframes = keyframes.size();
        sinceKeyframe = 0;
    }

    // Drops the oldest steps, a keyframe's worth at a time, while the history is too big.
    void enforceCap() {
        if (stats.memoryBytes() <= cap)
            return;
        if (keyframes.size() < 2)
            takeKeyframe();  // the newest step becomes the oldest kept
        const std::size_t before = firstPosition;
        while (stats.memoryBytes() > cap && keyframes.size() >= 2)
            dropOldestKeyframe();
        if (firstPosition == before)
            return;
        stats.droppedSteps += firstPosition - before;
        if (shown && *shown < firstPosition)
            shown.reset();  // that step is gone: the view goes live
        if (log) {
            log("history: dropped the oldest steps " + std::to_string(before + 1) + " to " +
                std::to_string(firstPosition) + " (the history holds at most " + mib(cap) +
                ", console variable h_memory_mib)");
        }
    }

    void dropOldestKeyframe() {
        stats.keyframeBytes -= keyframes.front().snapshot.size();
        keyframes.pop_front();
        const Keyframe& base = keyframes.front();
        while (firstUpdate < base.update) {
            stats.changeBytes -= updates.front().size();
            updates.pop_front();
            updateMicros.pop_front();
            ++firstUpdate;
        }
        while (firstPosition < base.position) {
            stats.inverseBytes -= undos.front().bytes;
            undos.pop_front();
            steps.pop_front();
            stepEnds.pop_front();
            ++firstPosition;
        }
        stats.keyframes = keyframes.size();
        // A shown past world beyond the new base stays valid.
    }

    std::size_t lastPosition() const { return firstPosition + steps.size(); }

    // The first update after `position`.
    std::size_t updateAt(std::size_t position) const {
        return position == firstPosition ? keyframes.front().update
                                         : stepEnds[position - firstPosition - 1];
    }

    // --- Showing the past ----------------------------------------------------------------

    // Applies one frame of the lecture encoding to the past world.
    CommandResult applyFrame(const std::string& frame) {
        net::LectureUpdateHeader header;
        net::LectureSideEffects effects;
        CommandResult e = decoder.parseUpdate(
            {reinterpret_cast<const std::uint8_t*>(frame.data()), frame.size()}, &header);
        if (!e)
            e = decoder.applyUpdate(past, &effects);
        return e;
    }

    // The frames `encode` makes with the undo encoder.
    template <class Encode>
    Undo undoFrames(Encode encode) {
        encode();
        return Undo{undoEncoder.takeUpdates()};
    }

    // Bytes of the changes from `from` up to `to`.
    std::size_t updateBytes(std::size_t from, std::size_t to) const {
        std::size_t n = 0;
        for (std::size_t p = from + 1; p <= to; ++p)
            n += steps[p - firstPosition - 1].bytes;
        return n;
    }

    // Steps back from the position shown to `position` through the steps' inverses, when
    // every step in between has one and that is cheaper than rebuilding from `keyframe`.
    bool undoTo(std::size_t position, const Keyframe& keyframe) {
        if (!pastPosition || *pastPosition <= position || position < firstPosition)
            return false;
        std::size_t bytes = 0;
        for (std::size_t p = position + 1; p <= *pastPosition; ++p) {
            const StepUndo& u = undos[p - firstPosition - 1];
            if (!u.invertible)
                return false;
            bytes += u.bytes;
        }
        if (bytes > keyframe.snapshot.size() + updateBytes(keyframe.position, position))
            return false;
        for (std::size_t p = *pastPosition; p > position; --p) {
            const StepUndo& u = undos[p - firstPosition - 1];
            for (auto op = u.ops.rbegin(); op != u.ops.rend(); ++op) {
                CommandResult e;
                for (const std::string& frame : op->frames) {
                    if (!e)
                        e = applyFrame(frame);
                }
                if (e) {
                    pastPosition.reset();  // half undone: rebuild from a keyframe
                    return false;
                }
            }
            pastPosition = p - 1;
            ++stats.stepsUndone;
        }
        return true;
    }

    CommandResult rebuild(std::size_t position) {
        if (pastExtra != 0) {
            // Part of step *pastPosition + 1 is in `past` (it was playing): forward from
            // there, else from a keyframe (a step's inverse undoes whole steps only).
            const std::size_t extra = std::exchange(pastExtra, 0);
            if (pastPosition && position > *pastPosition && *pastPosition >= firstPosition) {
                const std::size_t from = updateAt(*pastPosition) + extra;
                pastPosition.reset();
                if (CommandResult e = applyUpdates(from, updateAt(position)))
                    return e;
                pastPosition = position;
                return std::nullopt;
            }
            pastPosition.reset();
        }
        // Forward from the position shown when that is cheaper than from a keyframe.
        auto keyframe = std::prev(
            std::upper_bound(keyframes.begin(), keyframes.end(), position,
                             [](std::size_t p, const Keyframe& k) { return p < k.position; }));
        if (undoTo(position, *keyframe))
            return std::nullopt;
        std::size_t from = keyframe->update;
        const bool forward =
            pastPosition && *pastPosition <= position && *pastPosition >= keyframe->position;
        if (forward) {
            from = updateAt(*pastPosition);
        } else {
            net::LectureSnapshotInfo info;
            const std::string& s = keyframe->snapshot;
            pastPosition.reset();
            if (CommandResult e = decoder.applySnapshot(
                    {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()}, past, &info))
                return e;
        }
        if (CommandResult e = applyUpdates(from, updateAt(position))) {
            pastPosition.reset();
            return e;
        }
        pastPosition = position;
        return std::nullopt;
    }

    // A world of its own moved forward through the history, for the questions of an
    // inspector that need the world before a step (what a removal took along).
    struct Scratch {
        World world;
        net::LectureDecoder decoder;
        std::optional<std::size_t> at;
    };
    CommandResult advance(Scratch& s, std::size_t position) const {
        if (!s.at || *s.at > position || *s.at < firstPosition) {
            const Keyframe& k = *std::prev(
                std::upper_bound(keyframes.begin(), keyframes.end(), position,
                                 [](std::size_t p, const Keyframe& f) { return p < f.position; }));
            net::LectureSnapshotInfo info;
            s.at.reset();
            if (CommandResult e = s.decoder.applySnapshot(
                    {reinterpret_cast<const std::uint8_t*>(k.snapshot.data()), k.snapshot.size()},
                    s.world, &info))
                return e;
            s.at = k.position;
        }
        for (std::size_t u = updateAt(*s.at); u < updateAt(position); ++u) {
            const std::string& frame = updates[u - firstUpdate];
            net::LectureUpdateHeader header;
            net::LectureSideEffects effects;
            CommandResult e = s.decoder.parseUpdate(
                {reinterpret_cast<const std::uint8_t*>(frame.data()), frame.size()}, &header);
            if (!e)
                e = s.decoder.applyUpdate(s.world, &effects);
            if (e) {
                s.at.reset();
                return e;
            }
        }
        s.at = position;
        return std::nullopt;
    }

    // `position` is shown once the past world holds it (`e` empty); otherwise the view goes
    // live and the reason is told.
    bool shownAfter(std::size_t position, CommandResult e, const char* how, std::string* error) {
        if (!e) {
            shown = position;
            return true;
        }
        shown.reset();
        const std::string why = "history: step " + std::to_string(position) + " could not be " +
                                how + ": " + e->message;
        if (error)
            *error = why;
        if (log)
            log(why);
        return false;
    }

    // Applies updates [from, to) to the past world.
    CommandResult applyUpdates(std::size_t from, std::size_t to) {
        for (std::size_t u = from; u < to; ++u) {
            if (CommandResult e = applyFrame(updates[u - firstUpdate]))
                return e;
        }
        return std::nullopt;
    }

    // The past world within the step ending at `position` (> firstPosition): the world
    // before it and the step's updates seen up to `elapsedMicros` into it.
    CommandResult play(std::size_t position, std::int64_t elapsedMicros) {
        const std::size_t begin = updateAt(position - 1);
        const std::size_t end = updateAt(position);
        std::size_t upto = begin;
        while (upto < end && updateMicros[upto - firstUpdate] <= elapsedMicros)
            ++upto;
        if (upto == end)
            return rebuild(position);
        const bool goesOn =
            pastPosition && *pastPosition == position - 1 && begin + pastExtra <= upto;
        if (!goesOn) {
            if (CommandResult e = rebuild(position - 1))
                return e;
        }
        if (CommandResult e = applyUpdates(begin + pastExtra, upto)) {
            pastPosition.reset();
            pastExtra = 0;
            return e;
        }
        pastExtra = upto - begin;
        return std::nullopt;
    }

    static std::int64_t micros(Clock::duration d) {
        return std::chrono::duration_cast<std::chrono::microseconds>(d).count();
    }

    World& live;
    net::LectureEncoder encoder;
    net::LectureDecoder decoder;
    World past;
    std::deque<std::string> updates;  // update firstUpdate + i at [i]
    // When update firstUpdate + i was seen, from its step's first frame (stepping forward
    // plays a step's animations at these times).
    std::deque<std::int64_t> updateMicros;
    // The open step's frames taken while animations ran, with the time of each.
    std::vector<std::pair<std::string, Clock::time_point>> openFrames;
    std::size_t firstUpdate = 0;
    std::deque<HistoryStep> steps;     // step firstPosition + 1 + i at [i]
    std::deque<std::size_t> stepEnds;  // the first update after each step
    std::deque<StepUndo> undos;        // each step's inverse
    std::vector<Undo> undo;            // of the open step
    bool invertible = true;            // the open step has an exact inverse
    GraphDiffInverter inverter;
    World undoScratch;  // the undo encoder's world: never read (no direct edits)
    net::LectureEncoder undoEncoder{kHistoryLecture, undoScratch};
    std::size_t firstPosition = 0;
    std::deque<Keyframe> keyframes;  // by position; the first is the oldest kept
    std::size_t sinceKeyframe = 0;
    bool attached = false;
    bool open = false;
    std::size_t openChanges = 0;
    Clock::time_point openedAt;
    std::set<SessionId> stepping;
    std::optional<std::size_t> shown;
    std::optional<std::size_t> pastPosition;  // what `past` holds
    std::size_t pastExtra = 0;  // and this many updates of step *pastPosition + 1 (playing)
    std::size_t cap = std::size_t(1) << 30;
    std::chrono::milliseconds timeStep{100};
    std::function<void(const std::string&)> log;
    HistoryStats stats;
};

History::History(World& live) : _impl(std::make_unique<Impl>(live)) {}
History::~History() = default;

void History::setLog(std::function<void(const std::string&)> log) {
    _impl->log = std::move(log);
}

void History::setMemoryCap(std::size_t bytes) {
    Impl& d = *_impl;
    d.cap = bytes;
    if (bytes == 0 && d.attached)
        d.detach();
    else if (bytes > 0 && !d.attached)
        d.attach();
}

bool History::recording() const {
    return _impl->attached;
}

std::size_t History::memoryCap() const {
    return _impl->cap;
}

void History::setTimeStep(std::chrono::milliseconds step) {
    _impl->timeStep = step;
}

void History::checkpoint(const StepCheckpointInfo& checkpoint, const std::string& client) {
    if (!_impl->attached)
        return;
    _impl->stepping.insert(checkpoint.session);
    HistoryStep step;
    step.kind = HistoryStep::Kind::Checkpoint;
    step.client = client;
    step.phase = checkpoint.phase;
    step.description = checkpoint.description;
    step.stepIndex = checkpoint.stepIndex;
    step.checkpoint = checkpoint.checkpoint;
    step.closedAt = Clock::now();
    _impl->close(std::move(step));
}

void History::sessionEnded(SessionId session) {
    _impl->stepping.erase(session);
}

bool History::clientsStep() const {
    return !_impl->stepping.empty();
}

void History::tick(std::chrono::steady_clock::time_point now) {
    Impl& d = *_impl;
    if (d.open && d.stepping.empty() && now - d.openedAt >= d.timeStep)
        closeStep(now);
}

void History::closeStep(std::chrono::steady_clock::time_point now) {
    if (!_impl->open)
        return;
    HistoryStep step;
    step.closedAt = now;
    _impl->close(std::move(step));
}

std::size_t History::firstPosition() const {
    return _impl->firstPosition;
}

std::size_t History::lastPosition() const {
    return _impl->lastPosition();
}

const HistoryStep& History::step(std::size_t position) const {
    return _impl->steps.at(position - _impl->firstPosition - 1);
}

bool History::hasOpenChanges() const {
    return _impl->open;
}

bool History::show(std::size_t position, std::string* error) {
    Impl& d = *_impl;
    if (!d.attached) {
        if (error)
            *error = "the history is off (h_memory_mib 0)";
        return false;
    }
    position = std::clamp(position, d.firstPosition, d.lastPosition());
    return d.shownAfter(position, d.rebuild(position), "rebuilt", error);
}

void History::frame(std::chrono::steady_clock::time_point now) {
    Impl& d = *_impl;
    if (!d.attached)
        return;
    for (std::string& update : d.encoder.takeUpdates())
        d.openFrames.emplace_back(std::move(update), now);
}

std::chrono::microseconds History::stepDuration(std::size_t position) const {
    const Impl& d = *_impl;
    if (position <= d.firstPosition || position > d.lastPosition())
        return {};
    const std::size_t begin = d.updateAt(position - 1);
    const std::size_t end = d.updateAt(position);
    return std::chrono::microseconds(end > begin ? d.updateMicros[end - 1 - d.firstUpdate] : 0);
}

bool History::showPlaying(std::size_t position, std::chrono::microseconds elapsed,
                          std::string* error) {
    Impl& d = *_impl;
    if (!d.attached || position <= d.firstPosition || position > d.lastPosition() ||
        elapsed >= stepDuration(position))
        return show(position, error);
    return d.shownAfter(position, d.play(position, elapsed.count()), "played", error);
}

void History::showLive() {
    _impl->shown.reset();
}

std::optional<std::size_t> History::shownPosition() const {
    return _impl->shown;
}

const World& History::shownWorld() const {
    return _impl->shown ? _impl->past : _impl->live;
}

HistoryStats History::stats() const {
    return _impl->stats;
}

std::map<MeshKey, MeshStepChanges> History::changesOf(std::size_t position) const {
    const Impl& d = *_impl;
    if (position <= d.firstPosition || position > d.lastPosition())
        return {};
    ChangeCollector collector;
    net::LectureDecoder decoder;
    for (std::size_t u = d.updateAt(position - 1); u < d.updateAt(position); ++u) {
        const std::string& frame = d.updates[u - d.firstUpdate];
        net::LectureUpdateHeader header;
        if (!decoder.parseUpdate(
                {reinterpret_cast<const std::uint8_t*>(frame.data()), frame.size()}, &header))
            (void)decoder.dispatchWorldChange(collector);
    }
    return std::move(collector.meshes);
}

std::vector<ElementEvent> History::elementHistory(MeshKey mesh, ElementKind kind,
                                                  std::uint32_t id) const {
    std::vector<ElementEvent> events;
    bool alive = false;  // as far as the steps kept tell
    Impl::Scratch scratch;
    for (std::size_t p = firstPosition() + 1; p <= lastPosition(); ++p) {
        const std::map<MeshKey, MeshStepChanges> changes = changesOf(p);
        const auto found = changes.find(mesh);
        if (found == changes.end())
            continue;
        const MeshStepChanges& c = found->second;
        const bool vertex = kind == ElementKind::Vertex, edge = kind == ElementKind::Edge;
        const auto& added = vertex ? c.addedVertices : edge ? c.addedEdges : c.addedFaces;
        const auto& removals = vertex ? c.removedVertices : edge ? c.removedEdges : c.removedFaces;
        const auto& changed = vertex ? c.changedVertices : edge ? c.changedEdges : c.changedFaces;
        const bool created = contains(added, id);
        // A reset or the mesh's end takes the element only if it was there.
        const bool removed = contains(removals, id) || (alive && (c.destroyed || c.reset));
        if (removed && created) {
            events.push_back(
                {p, alive ? ElementEvent::What::Changed : ElementEvent::What::Created});
        } else if (removed) {
            events.push_back({p, ElementEvent::What::Removed});
        } else if (created) {
            events.push_back({p, ElementEvent::What::Created});
        }
        // Went with a removed vertex or edge the diff named (whether it was there is the
        // world's before the step to say: a face's implicit edges come unnamed).
        bool along = false;
        if (!vertex && !removed &&
            (!c.removedVertices.empty() || (!edge && !c.removedEdges.empty()))) {
            const Mesh* before = nullptr;
            if (!_impl->advance(scratch, p - 1))
                before = scratch.world.mesh(mesh);
            along = before != nullptr &&
                    goesAlong(before->graph(), kind, id, c.removedVertices, c.removedEdges);
            if (along)
                events.push_back({p, ElementEvent::What::Removed});
        }
        alive = created || (alive && !removed && !along);
        if (vertex && contains(c.movedVertices, id) && !created)
            events.push_back({p, ElementEvent::What::Moved});
        if (contains(changed, id) && !created)
            events.push_back({p, ElementEvent::What::Changed});
    }
    return events;
}

History::RemovedAlong History::removedAlong(MeshKey mesh, std::uint32_t vertex,
                                            std::size_t position) const {
    RemovedAlong along;
    if (position <= firstPosition() || position > lastPosition())
        return along;
    Impl::Scratch scratch;
    if (_impl->advance(scratch, position - 1))
        return along;
    const Mesh* before = scratch.world.mesh(mesh);
    const Slot v = before ? before->graph().vertexSlot(VertexId{vertex}) : kNoSlot;
    if (v == kNoSlot)
        return along;
    const MeshGraph& g = before->graph();
    for (Slot e = 0; e < g.edgeSlotCount(); ++e) {
        if ((g.edgeStates()[e] & kStateAlive) &&
            (g.edgeEndpoints()[2 * e] == v || g.edgeEndpoints()[2 * e + 1] == v))
            along.edges.push_back(g.edgeIds()[e]);
    }
    std::vector<Slot> cycle;
    for (Slot f = 0; f < g.faceSlotCount(); ++f) {
        if (!(g.faceStates()[f] & kStateAlive))
            continue;
        g.faceCycle(f, cycle);
        if (std::find(cycle.begin(), cycle.end(), v) != cycle.end())
            along.faces.push_back(g.faceIds()[f]);
    }
    return along;
}

std::map<MeshKey, History::RemovedGeometry> History::removedGeometry(std::size_t position) const {
    std::map<MeshKey, RemovedGeometry> out;
    if (position <= firstPosition() || position > lastPosition())
        return out;
    Impl::Scratch scratch;
    for (const auto& [key, c] : changesOf(position)) {
        const bool all = c.destroyed && !c.created;
        if (!all && c.removedVertices.empty() && c.removedEdges.empty() && c.removedFaces.empty())
            continue;
        if (!scratch.at && _impl->advance(scratch, position - 1))
            return out;
        const Mesh* before = scratch.world.mesh(key);
        if (before == nullptr)
            continue;
        const MeshGraph& g = before->graph();
        const auto ids = [&g](ElementKind kind) {
            return kind == ElementKind::Vertex ? g.vertexIds()
                   : kind == ElementKind::Edge ? g.edgeIds()
                                               : g.faceIds();
        };
        std::vector<bool> goneVertex(g.vertexSlotCount(), all), goneEdge(g.edgeSlotCount(), all);
        for (std::uint32_t id : c.removedVertices)
            if (const Slot s = g.vertexSlot(VertexId{id}); s != kNoSlot)
                goneVertex[s] = true;
        RemovedGeometry& r = out[key];
        r.worldPosition = before->properties().worldPosition;
        r.worldScale = before->properties().worldScale;
        auto put = [&g](std::vector<double>& to, Slot v) {
            to.insert(to.end(), g.positions().begin() + 3 * v, g.positions().begin() + 3 * v + 3);
        };
        for (Slot v = 0; v < g.vertexSlotCount(); ++v)
            if (goneVertex[v] && (g.vertexStates()[v] & kStateAlive))
                put(r.points, v);
        for (Slot e = 0; e < g.edgeSlotCount(); ++e) {
            if (!(g.edgeStates()[e] & kStateAlive))
                continue;
            const Slot a = g.edgeEndpoints()[2 * e], b = g.edgeEndpoints()[2 * e + 1];
            goneEdge[e] = goneEdge[e] || goneVertex[a] || goneVertex[b] ||
                          contains(c.removedEdges, ids(ElementKind::Edge)[e]);
            if (goneEdge[e]) {
                put(r.segments, a);
                put(r.segments, b);
            }
        }
        std::vector<Slot> cycle;
        for (Slot f = 0; f < g.faceSlotCount(); ++f) {
            if (!(g.faceStates()[f] & kStateAlive))
                continue;
            bool gone = all || contains(c.removedFaces, ids(ElementKind::Face)[f]);
            g.faceCycle(f, cycle);
            for (std::size_t i = 0; !gone && i < cycle.size(); ++i) {
                const Slot e = g.edgeBetween(cycle[i], cycle[(i + 1) % cycle.size()]);
                gone = goneVertex[cycle[i]] || (e != kNoSlot && goneEdge[e]);
            }
            if (!gone)
                continue;
            const std::uint32_t first = g.faceFirstTriangle()[f];
            for (std::uint32_t t = first; t < first + g.faceTriangleCount()[f]; ++t)
                for (int k = 0; k < 3; ++k)
                    put(r.triangles, g.triangles()[3 * t + k]);
        }
        if (r.points.empty() && r.segments.empty() && r.triangles.empty())
            out.erase(key);
    }
    return out;
}

}  // namespace nb::viewer
