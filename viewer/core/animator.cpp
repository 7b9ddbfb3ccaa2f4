#include "viewer/core/animator.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace nb::viewer {

namespace {

std::size_t components(AnimatedProperty p) {
    return p == AnimatedProperty::Position ? 3 : p == AnimatedProperty::Color ? 4 : 1;
}

void currentValue(const Mesh& mesh, ElementKind kind, AnimatedProperty property, Slot s,
                  double out[4]) {
    const MeshGraph& g = mesh.graph();
    const MeshProperties& p = mesh.properties();
    switch (property) {
        case AnimatedProperty::Position:
            for (int k = 0; k < 3; ++k)
                out[k] = g.positions()[3 * std::size_t(s) + k];
            break;
        case AnimatedProperty::Color: {
            const auto states = kind == ElementKind::Vertex ? g.vertexStates()
                                : kind == ElementKind::Edge ? g.edgeStates()
                                                            : g.faceStates();
            const auto colors = kind == ElementKind::Vertex ? g.vertexColors()
                                : kind == ElementKind::Edge ? g.edgeColors()
                                                            : g.faceColors();
            glm::vec4 c = kind == ElementKind::Vertex ? p.defaultVertexColor
                          : kind == ElementKind::Edge ? p.defaultEdgeColor
                                                      : p.defaultFaceColor;
            if (states[s] & kStateOwnColor) {
                const Rgba own{colors[s]};
                c = {own.r(), own.g(), own.b(), own.a()};
            }
            for (int k = 0; k < 4; ++k)
                out[k] = c[k];
            break;
        }
        case AnimatedProperty::Size: {
            const auto states = kind == ElementKind::Vertex ? g.vertexStates() : g.edgeStates();
            const auto sizes = kind == ElementKind::Vertex ? g.vertexSizes() : g.edgeSizes();
            out[0] = (states[s] & kStateOwnSize)
                         ? sizes[s]
                         : (kind == ElementKind::Vertex ? p.defaultVertexSize : p.defaultEdgeWidth);
            break;
        }
    }
}

void write(MeshGraph& g, ElementKind kind, AnimatedProperty property, Slot s, const double* v,
           std::uint64_t revision) {
    switch (property) {
        case AnimatedProperty::Position:
            g.setPosition(s, v[0], v[1], v[2], revision);
            break;
        case AnimatedProperty::Color:
            g.setColor(kind, s,
                       Rgba::fromFloats(float(v[0]), float(v[1]), float(v[2]), float(v[3])),
                       revision);
            break;
        case AnimatedProperty::Size:
            g.setSize(kind, s, float(v[0]), revision);
            break;
    }
}

}  // namespace

CommandResult Animator::start(AnimationSpec spec, World& world, Clock::time_point now) {
    if (isRunning(spec.session, spec.animation)) {
        return CommandError{ErrorCode::DuplicateId, "animation",
                            "animation " + std::to_string(spec.animation) + " is running already"};
    }
    Running r{spec.session, spec.animation, {}, {}, now};
    for (std::size_t t = 0; t < spec.tracks.size(); ++t) {
        const AnimationTrack& track = spec.tracks[t];
        const std::string path = "tracks[" + std::to_string(t) + "]";
        const Mesh* mesh = world.mesh(track.mesh);
        if (!mesh) {
            return CommandError{ErrorCode::UnknownId, path + ".mesh",
                                "mesh " + std::to_string(track.mesh.id) + " does not exist"};
        }
        Track running{track.mesh, track.kind, track.property, {}};
        const std::size_t n = components(track.property);
        running.elements.reserve(track.ids.size());
        for (std::size_t i = 0; i < track.ids.size(); ++i) {
            const Slot s = mesh->graph().slotOf(track.kind, track.ids[i]);
            if (s == kNoSlot) {
                return CommandError{ErrorCode::UnknownId, path + ".ids[" + std::to_string(i) + "]",
                                    "element " + std::to_string(track.ids[i]) +
                                        " does not exist in mesh " + std::to_string(track.mesh.id)};
            }
            Element e{track.ids[i], {}, {}, 0};
            currentValue(*mesh, track.kind, track.property, s, e.start);
            double distance2 = 0;
            for (std::size_t k = 0; k < n; ++k) {
                e.target[k] = track.targets[i * n + k];
                distance2 += (e.target[k] - e.start[k]) * (e.target[k] - e.start[k]);
            }
            const double distance = std::sqrt(distance2);
            switch (spec.timing) {
                case AnimationTiming::FixedTime:
                    e.durationSecs = spec.durationSecs;
                    break;
                case AnimationTiming::Velocity:
                    e.durationSecs = distance / spec.velocity;
                    break;
                case AnimationTiming::Acceleration:
                    e.durationSecs = std::sqrt(2 * distance / spec.acceleration);
                    break;
            }
            running.elements.push_back(e);
        }
        r.tracks.push_back(std::move(running));
    }
    r.spec = std::move(spec);
    _running.push_back(std::move(r));
    refreshSpecs();
    return std::nullopt;
}

bool Animator::step(Running& r, World& world, double elapsed) {
    const AnimationSpec& spec = r.spec;
    if (spec.playMode == AnimationPlayMode::For && elapsed >= spec.playForSecs) {
        return true;
    }
    bool done = true;
    for (Track& track : r.tracks) {
        std::uint64_t revision = 0;
        MeshGraph* g = world.editableGraph(track.mesh, &revision);
        if (!g) {
            continue;  // the mesh was destroyed meanwhile
        }
        const std::size_t n = components(track.property);
        for (const Element& e : track.elements) {
            const Slot s = g->slotOf(track.kind, e.id);
            if (s == kNoSlot) {
                continue;
            }
            double t = elapsed;
            if (spec.playMode == AnimationPlayMode::UntilEvent && e.durationSecs > 0) {
                t = std::fmod(elapsed, e.durationSecs);  // loops until StopAnimation
            }
            double p = e.durationSecs <= 0 ? 1.0 : std::min(1.0, t / e.durationSecs);
            if (spec.timing == AnimationTiming::Acceleration) {
                p = p * p;  // from rest: distance grows with the square of time
            }
            if (elapsed < e.durationSecs || spec.playMode == AnimationPlayMode::UntilEvent) {
                done = false;
            }
            double v[4];
            for (std::size_t k = 0; k < n; ++k)
                v[k] = e.start[k] + (e.target[k] - e.start[k]) * p;
            write(*g, track.kind, track.property, s, v, revision);
        }
    }
    return done && spec.playMode != AnimationPlayMode::UntilEvent;
}

void Animator::finish(Running& r, World& world) {
    for (Track& track : r.tracks) {
        const Mesh* mesh = world.mesh(track.mesh);
        if (!mesh) {
            continue;
        }
        if (track.property == AnimatedProperty::Position) {
            // Final positions go in like a diff's moves, which also drops stale exact text.
            std::vector<std::uint32_t> ids;
            std::vector<double> positions;
            for (const Element& e : track.elements) {
                if (mesh->graph().vertexSlot(VertexId{e.id}) == kNoSlot)
                    continue;
                ids.push_back(e.id);
                positions.insert(positions.end(), e.target, e.target + 3);
            }
            world.moveVertices(track.mesh, ids, positions);
            continue;
        }
        std::uint64_t revision = 0;
        MeshGraph* g = world.editableGraph(track.mesh, &revision);
        for (const Element& e : track.elements) {
            const Slot s = g->slotOf(track.kind, e.id);
            if (s != kNoSlot)
                write(*g, track.kind, track.property, s, e.target, revision);
        }
    }
}

CommandResult Animator::stop(SessionId session, std::uint32_t animation, World& world) {
    for (auto it = _running.begin(); it != _running.end(); ++it) {
        if (it->session == session && it->animation == animation) {
            finish(*it, world);
            _running.erase(it);
            refreshSpecs();
            return std::nullopt;
        }
    }
    return CommandError{ErrorCode::UnknownId, "animation",
                        "animation " + std::to_string(animation) + " is not running"};
}

void Animator::addBarrier(AnimationBarrier barrier) {
    if (satisfied(barrier)) {
        _ready.push_back(std::move(barrier));
    } else {
        _barriers.push_back(std::move(barrier));
    }
}

template <class Ends>
void Animator::finishWhere(World& world, Ends&& ends) {
    bool ended = false;
    for (auto it = _running.begin(); it != _running.end();) {
        if (ends(*it)) {
            finish(*it, world);
            it = _running.erase(it);
            ended = true;
        } else {
            ++it;
        }
    }
    if (ended) {
        refreshSpecs();
    }
}

void Animator::finishWaitedFor(SessionId session, World& world) {
    const auto waited = [&](const Running& r) {
        return std::any_of(_barriers.begin(), _barriers.end(), [&](const AnimationBarrier& b) {
            return b.session == session && r.session == session &&
                   (b.animations.empty() || std::find(b.animations.begin(), b.animations.end(),
                                                      r.animation) != b.animations.end());
        });
    };
    finishWhere(world, waited);
}

void Animator::removeSession(SessionId session) {
    auto gone = [&](const AnimationBarrier& b) { return b.session == session; };
    _barriers.erase(std::remove_if(_barriers.begin(), _barriers.end(), gone), _barriers.end());
    _ready.erase(std::remove_if(_ready.begin(), _ready.end(), gone), _ready.end());
}

std::vector<AnimationBarrier> Animator::advance(World& world, Clock::time_point now) {
    finishWhere(world, [&](Running& r) {
        const double elapsed = std::chrono::duration<double>(now - r.started).count();
        return step(r, world, std::max(0.0, elapsed));
    });
    std::vector<AnimationBarrier> result;
    result.swap(_ready);
    for (auto it = _barriers.begin(); it != _barriers.end();) {
        if (satisfied(*it)) {
            result.push_back(std::move(*it));
            it = _barriers.erase(it);
        } else {
            ++it;
        }
    }
    return result;
}

bool Animator::isRunning(SessionId session, std::uint32_t animation) const {
    return std::any_of(_running.begin(), _running.end(), [&](const Running& r) {
        return r.session == session && r.animation == animation;
    });
}

bool Animator::satisfied(const AnimationBarrier& barrier) const {
    if (barrier.animations.empty()) {
        return std::none_of(_running.begin(), _running.end(),
                            [&](const Running& r) { return r.session == barrier.session; });
    }
    return std::none_of(barrier.animations.begin(), barrier.animations.end(),
                        [&](std::uint32_t a) { return isRunning(barrier.session, a); });
}

void Animator::refreshSpecs() {
    _specs.clear();
    for (const Running& r : _running)
        _specs.push_back(r.spec);
}

}  // namespace nb::viewer
