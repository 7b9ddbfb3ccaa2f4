// MergeView: shows a HullMerge in the viewer and lets the user step through it. Each
// report of the merge becomes a log line and a step checkpoint; the drawing follows the
// thesis' figure 3.8: the pivot edge red, the search cursors red (the best so far) and
// yellow (the candidate being examined), the shadow edges purple, the band of new faces
// semi-transparent. Before the wrap joins them, the two inputs slide apart along x at a
// constant velocity and come back accelerating, the pair about to be merged seen as two
// (the animation is waited for before the first step). With `pauses` false it runs
// without waiting for the user (screenshots, tests); with `animates` false without the
// slide.
#pragma once

#include <algorithm>
#include <array>
#include <cstdio>
#include <functional>
#include <span>
#include <string>
#include <tuple>
#include <vector>

#include "hull_merge.h"
#include "nb/cgal/point_range.h"
#include "nb/nb.h"

namespace preparata_hong {

inline const nb::Color kPivotColor{0.9f, 0.1f, 0.1f, 1.0f};
inline const nb::Color kBestCursorColor{0.9f, 0.1f, 0.1f, 1.0f};
inline const nb::Color kExaminedCursorColor{1.0f, 0.85f, 0.1f, 1.0f};
inline const nb::Color kShadowColor{0.6f, 0.2f, 0.85f, 1.0f};
inline const nb::Color kEdgeColor{0.2f, 0.2f, 0.25f, 1.0f};

inline const char* phaseName(MergePhase phase) {
    switch (phase) {
        case MergePhase::SupportingLine:
            return "supporting line";
        case MergePhase::Wrap:
            return "wrap";
        case MergePhase::RemoveHiddenFaces:
            return "remove hidden faces";
        case MergePhase::Done:
            return "done";
    }
    return "?";
}

template <class Point>
nb::VertexId addPoint(nb::Graph& graph, const Point& p) {
    const nb::adapters::VertexPosition at = nb::cgal::position(p);
    return at.exact ? graph.addVertex(*at.exact) : graph.addVertex(at.drawn);
}

template <class Kernel>
class MergeView : public MergeObserver {
public:
    // Called once per step in no-pause mode, after the step is drawn (for screenshots).
    using StepHook = std::function<void(MergePhase phase, std::size_t bandFaces)>;

    MergeView(nb::Session& session, bool pauses, bool animates)
        : _session(session), _pauses(pauses), _animates(animates) {
        _leftMesh = session.createMesh({.name = "Left polyhedron",
                                        .renderMode = nb::RenderMode::All,
                                        .defaultVertexColor = nb::Color{0.15f, 0.15f, 0.2f, 1.0f},
                                        .defaultEdgeColor = kEdgeColor,
                                        .defaultFaceColor = nb::Color{0.55f, 0.7f, 0.9f, 1.0f},
                                        .defaultVertexSize = 6.0f});
        _rightMesh = session.createMesh({.name = "Right polyhedron",
                                         .renderMode = nb::RenderMode::All,
                                         .defaultVertexColor = nb::Color{0.15f, 0.15f, 0.2f, 1.0f},
                                         .defaultEdgeColor = kEdgeColor,
                                         .defaultFaceColor = nb::Color{0.6f, 0.85f, 0.6f, 1.0f},
                                         .defaultVertexSize = 6.0f});
        _bandMesh = session.createMesh({.name = "Wrapping faces",
                                        .renderMode = nb::RenderMode::Faces | nb::RenderMode::Edges,
                                        .transparencyMode = nb::TransparencyMode::Sorted,
                                        .opacity = 0.45f,
                                        .defaultEdgeColor = nb::Color{0.4f, 0.4f, 0.45f, 1.0f},
                                        .defaultFaceColor = nb::Color{1.0f, 0.8f, 0.5f, 1.0f}});
        _cursorMesh =
            session.createMesh({.name = "Pivot and cursors", .renderMode = nb::RenderMode::Edges});
    }

    void setStepHook(StepHook hook) { _hook = std::move(hook); }

    // Shows a new pair; expects `merge` to outlive the merge's run.
    void begin(const HullMerge<Kernel>& merge, const std::string& title) {
        _merge = &merge;
        _title = title;
        _left = nb::Graph();
        _right = nb::Graph();
        _band = nb::Graph();
        _cursors = nb::Graph();
        _leftCount = 0;
        for (std::uint32_t p = 0; p < merge.points().size(); ++p) {
            const bool left = merge.isLeft(PointId{p});
            _leftCount += left;
            addPoint(left ? _left : _right, merge.points()[p]);
            addPoint(_band, merge.points()[p]);
            addPoint(_cursors, merge.points()[p]);
        }
        for (std::uint32_t p = 0; p < merge.points().size(); ++p) {
            _band.setVisible(nb::VertexId{p}, false);
            _cursors.setVisible(nb::VertexId{p}, false);
        }
        _session.setVisible(_leftMesh, true);
        _session.setVisible(_rightMesh, true);
        _session.setVisible(_bandMesh, true);
        _session.setVisible(_cursorMesh, true);
    }

    // Adds the faces of the inputs (their ids are the inputs' face indices).
    void showInputs(const ConvexPolyhedron<Kernel>& left, const ConvexPolyhedron<Kernel>& right) {
        for (const auto& [poly, graph] : {std::pair{&left, &_left}, std::pair{&right, &_right}}) {
            for (const auto& face : poly->faces) {
                std::vector<nb::VertexId> cycle;
                for (std::uint32_t v : face) {
                    cycle.push_back(nb::VertexId{v});
                }
                graph->addFace(cycle);
            }
            // Every edge gets its look anew: a fresh graph's unset colour would keep the
            // shadow colour the viewer holds for an edge of the same id from a past merge.
            for (nb::EdgeId e : graph->edges()) {
                graph->setColor(e, kEdgeColor);
                graph->setSize(e, 1.5f);
            }
        }
        send();
        slideApartAndBack();
    }

    bool phaseBegins(MergePhase phase) override {
        _phase = phase;
        if (phase == MergePhase::Done) {
            clearCursors();
        }
        return step(std::string(phaseName(phase)) + " begins");
    }

    bool supportingLineFound(PivotEdge pivot) override {
        setPivot(pivot);
        return step("supporting line " + name(pivot.left) + "-" + name(pivot.right) +
                    ": the plane through it parallel to y has every point on or above it");
    }

    bool candidateExamined(const CandidateTest& test) override {
        setPivot(test.pivot);
        showCursor(test.pivot, test.best, kBestCursorColor);
        showCursor(test.pivot, test.candidate, kExaminedCursorColor);
        if (test.first) {
            return step("pivot " + pivotName(test.pivot) + ": first candidate " +
                        name(test.candidate) + " is the best so far");
        }
        const char* sign = test.sign == CGAL::POSITIVE ? "+1" : "-1";
        return step("pivot " + pivotName(test.pivot) + ": candidate " + name(test.candidate) +
                    " against best " + name(test.best) + ": orientation(" + name(test.pivot.left) +
                    ", " + name(test.pivot.right) + ", " + name(test.best) + ", " +
                    name(test.candidate) + ") = " + sign + ", " +
                    (test.candidateWins ? name(test.candidate) + " lies outside the plane and wins"
                                        : name(test.best) + " stays, the candidate lies behind"));
    }

    bool faceAdded(const std::array<PointId, 3>& face, PivotEdge next) override {
        _band.addFace({vertex(face[0]), vertex(face[1]), vertex(face[2])});
        const bool left = _merge->isLeft(face[2]);
        const PointId shared = left ? face[0] : face[1];
        nb::Graph& graph = left ? _left : _right;
        const auto edge = graph.findEdge(local(shared), local(face[2]));
        if (edge) {
            graph.setColor(*edge, kShadowColor);
            graph.setSize(*edge, 4.0f);
        }
        clearCursors();
        setPivot(next);
        return step("face " + name(face[0]) + "-" + name(face[1]) + "-" + name(face[2]) +
                    " added (" + std::to_string(_merge->band().size()) + " so far), winner " +
                    name(face[2]) + ", shadow edge " + name(shared) + "-" + name(face[2]) +
                    ", next pivot " + pivotName(next));
    }

    bool hiddenFaceRemoved(Side side, std::size_t face) override {
        (side == Side::Left ? _left : _right).removeFace(nb::FaceId{std::uint32_t(face)});
        return step("face " + std::to_string(face) + " of the " +
                    (side == Side::Left ? "left" : "right") +
                    " polyhedron is hidden: a point of the other one lies in front of it");
    }

    // False once the user aborted or the viewer is gone.
    bool going() const { return _going; }

private:
    nb::VertexId vertex(PointId p) const { return nb::VertexId{index(p)}; }
    nb::VertexId local(PointId p) const {
        return nb::VertexId{_merge->isLeft(p) ? index(p) : index(p) - _leftCount};
    }
    std::string name(PointId p) const { return _merge->name(p); }
    std::string pivotName(PivotEdge pivot) const {
        return name(pivot.left) + "-" + name(pivot.right);
    }

    void clearCursors() {
        for (nb::EdgeId e : _cursors.edges()) {
            _cursors.removeEdge(e);
        }
    }
    void setPivot(PivotEdge pivot) {
        clearCursors();
        const nb::EdgeId e = _cursors.addEdge(vertex(pivot.left), vertex(pivot.right));
        _cursors.setColor(e, kPivotColor);
        _cursors.setSize(e, 4.0f);
    }
    // The cursor to `p` from the end of the pivot on p's side.
    void showCursor(PivotEdge pivot, PointId p, const nb::Color& color) {
        const PointId from = _merge->isLeft(p) ? pivot.left : pivot.right;
        const auto existing = _cursors.findEdge(vertex(from), vertex(p));
        const nb::EdgeId e = existing ? *existing : _cursors.addEdge(vertex(from), vertex(p));
        _cursors.setColor(e, color);
        _cursors.setSize(e, 4.0f);
    }

    // How long each half of the slide takes, in seconds.
    static constexpr double kSlideSecs = 0.5;

    // The inputs moved apart along x by `offset` each (left to -x, right to +x): an
    // animation of every vertex of both to there.
    nb::Animation slidTo(double offset) const {
        nb::Animation animation;
        for (const auto& [graph, mesh, sign] :
             {std::tuple{&_left, _leftMesh, -1.0}, std::tuple{&_right, _rightMesh, 1.0}}) {
            std::vector<nb::VertexId> ids;
            std::vector<nb::Vec3> targets;
            for (nb::VertexId v : graph->vertices()) {
                nb::Vec3 p = graph->position(v);
                p.x += sign * offset;
                ids.push_back(v);
                targets.push_back(p);
            }
            animation.moveVertices(mesh, ids, targets);
        }
        return animation;
    }

    void slideApartAndBack() {
        if (!_animates) {
            return;
        }
        double lo = 1e300, hi = -1e300;
        for (const nb::Graph* graph : {&_left, &_right}) {
            for (nb::VertexId v : graph->vertices()) {
                lo = std::min(lo, graph->position(v).x);
                hi = std::max(hi, graph->position(v).x);
            }
        }
        const double gap = 0.2 * (hi - lo);
        if (!(gap > 0)) {
            return;
        }
        // Apart at a constant speed, back from rest with a constant acceleration, each in
        // kSlideSecs: d = v t and d = a t^2 / 2.
        play(slidTo(gap).velocity(gap / kSlideSecs));
        play(slidTo(0.0).acceleration(2.0 * gap / (kSlideSecs * kSlideSecs)));
    }

    // Starts an animation and waits until it ended; a refusal is logged, nothing more.
    void play(const nb::Animation& animation) {
        nb::Result<nb::AnimationId> started = _session.tryAnimate(animation);
        nb::Result<void> waited =
            started ? _session.tryWaitForAnimations(std::span(&started.value(), 1))
                    : nb::Result<void>(started.error());
        if (!waited) {
            _session.log("preparata_hong: the slide was not shown: " + waited.error().message,
                         nb::LogLevel::Warning);
        }
    }

    void send() {
        _session.updateMesh(_leftMesh, _left);
        _session.updateMesh(_rightMesh, _right);
        _session.updateMesh(_bandMesh, _band);
        _session.updateMesh(_cursorMesh, _cursors);
    }

    bool step(const std::string& what) {
        send();
        const std::string line = _title + " " + phaseName(_phase) + ": " + what;
        _session.log(line);
        ++_steps;
        if (!_pauses) {
            if (_hook) {
                _hook(_phase, _merge->band().size());
            }
            return _going;
        }
        nb::Result<nb::StepMode> answer =
            _session.tryStep({phaseName(_phase), line, std::uint32_t(_steps)});
        if (!answer) {
            std::fprintf(stderr, "preparata_hong: %s\n", answer.error().message.c_str());
            _going = false;
        } else if (*answer == nb::StepMode::Abort) {
            _going = false;
        }
        return _going;
    }

    nb::Session& _session;
    bool _pauses;
    bool _animates;
    StepHook _hook;
    const HullMerge<Kernel>* _merge = nullptr;
    std::string _title;
    MergePhase _phase = MergePhase::SupportingLine;
    std::uint32_t _leftCount = 0;
    std::size_t _steps = 0;
    bool _going = true;
    nb::Graph _left, _right, _band, _cursors;
    nb::MeshId _leftMesh, _rightMesh, _bandMesh, _cursorMesh;
};

}  // namespace preparata_hong
