// FlipView: shows a LawsonFlips run in the viewer: the triangulation in the plane, its
// points lifted onto the paraboloid beside it, and the tetrahedron of the four lifted
// points of the edge being flipped; each state is a log line and a step checkpoint. The
// edge a flip puts in blends its colour (an animation the view waits for).
#pragma once

#include <CGAL/Kernel_traits.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "nb/cgal/point_range.h"
#include "nb/nb.h"

namespace lawson_flips {

// Where the lifted copy is drawn: beside the plane triangulation, along +x.
inline const nb::Vec3 kLiftedOffset{2.6, 0.0, 0.0};
inline const nb::Color kIllegalColor{0.9f, 0.1f, 0.1f, 1.0f};
inline const nb::Color kFlippedColor{0.1f, 0.7f, 0.25f, 1.0f};
inline const nb::Color kEdgeColor{0.2f, 0.25f, 0.4f, 1.0f};
inline const nb::Color kTetrahedronEdgeColor{0.3f, 0.3f, 0.3f, 1.0f};

template <class Point>
auto lift(const Point& p) {
    using Point3 = typename CGAL::Kernel_traits<Point>::Kernel::Point_3;
    return Point3(p.x(), p.y(), p.x() * p.x() + p.y() * p.y());
}

inline std::pair<std::uint32_t, std::uint32_t> edgeKey(std::uint32_t u, std::uint32_t v) {
    return {std::min(u, v), std::max(u, v)};
}

template <class PointT>
nb::VertexId addPoint(nb::Graph& graph, const PointT& p) {
    const nb::adapters::VertexPosition at = nb::cgal::position(p);
    return at.exact ? graph.addVertex(*at.exact) : graph.addVertex(at.drawn);
}

// The triangulation, its lifted copy and the tetrahedron of the flip in the viewer, and
// the step checkpoints between. Generic over a CGAL 2-D triangulation whose vertices carry
// their point's index as info; the points outlive the view.
template <class Triangulation>
class FlipView {
public:
    using Point = typename Triangulation::Point;
    using Point3 = typename Triangulation::Geom_traits::Point_3;

    FlipView(nb::Session& session, const std::vector<Point>& points, bool pauses, bool animates)
        : _session(session), _points(points), _pauses(pauses), _animates(animates) {
        _planeMesh = session.createMesh({.name = "Triangulation",
                                         .renderMode = nb::RenderMode::All,
                                         .defaultVertexColor = nb::Color{0.1f, 0.1f, 0.1f, 1.0f},
                                         .defaultEdgeColor = kEdgeColor,
                                         .defaultFaceColor = nb::Color{0.92f, 0.93f, 0.97f, 1.0f},
                                         .defaultVertexSize = 6.0f});
        _liftedMesh = session.createMesh({.name = "Lifted triangulation",
                                          .renderMode = nb::RenderMode::All,
                                          .transparencyMode = nb::TransparencyMode::Sorted,
                                          .opacity = 0.6f,
                                          .worldPosition = kLiftedOffset,
                                          .defaultEdgeColor = kEdgeColor,
                                          .defaultFaceColor = nb::Color{0.7f, 0.8f, 0.95f, 1.0f},
                                          .defaultVertexSize = 5.0f});
        _tetrahedronMesh =
            session.createMesh({.name = "Lifted tetrahedron",
                                .renderMode = nb::RenderMode::Faces | nb::RenderMode::Edges,
                                .transparencyMode = nb::TransparencyMode::BackFront,
                                .opacity = 0.5f,
                                .worldPosition = kLiftedOffset,
                                .defaultEdgeColor = kTetrahedronEdgeColor,
                                .defaultFaceColor = nb::Color{1.0f, 0.75f, 0.3f, 1.0f}});
    }

    // Draws the triangulation; `marked` (if any) in `markColor`, with the tetrahedron of
    // the lifted `quad`.
    void show(const Triangulation& t, std::optional<std::pair<std::uint32_t, std::uint32_t>> marked,
              const nb::Color& markColor, std::optional<std::array<std::uint32_t, 4>> quad) {
        nb::Graph plane, lifted, tetrahedron;
        for (const Point& p : _points) {
            addPoint(plane, p);
            addPoint(lifted, lift(p));
        }
        for (auto f = t.finite_faces_begin(); f != t.finite_faces_end(); ++f) {
            const std::initializer_list<nb::VertexId> cycle{nb::VertexId{f->vertex(0)->info()},
                                                            nb::VertexId{f->vertex(1)->info()},
                                                            nb::VertexId{f->vertex(2)->info()}};
            plane.addFace(cycle);
            lifted.addFace(cycle);
        }
        // Every edge gets its look anew: a fresh graph's unset colour would keep the
        // colour the viewer holds for an edge of the same id.
        for (nb::Graph* g : {&plane, &lifted}) {
            for (nb::EdgeId e : g->edges()) {
                g->setColor(e, kEdgeColor);
                g->setSize(e, 1.5f);
            }
        }
        if (marked) {
            for (nb::Graph* g : {&plane, &lifted}) {
                if (auto e =
                        g->findEdge(nb::VertexId{marked->first}, nb::VertexId{marked->second})) {
                    g->setColor(*e, markColor);
                    g->setSize(*e, 4.0f);
                }
            }
        }
        if (quad) {
            std::array<Point3, 4> corner;
            std::array<nb::VertexId, 4> id;
            for (int k = 0; k < 4; ++k) {
                corner[k] = lift(_points[(*quad)[k]]);
                id[k] = addPoint(tetrahedron, corner[k]);
            }
            // Faces counter-clockwise seen from outside, whatever the corners' order.
            const bool positive =
                CGAL::orientation(corner[0], corner[1], corner[2], corner[3]) == CGAL::POSITIVE;
            const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}};
            for (const auto& f : faces) {
                if (positive) {
                    tetrahedron.addFace({id[f[0]], id[f[1]], id[f[2]]});
                } else {
                    tetrahedron.addFace({id[f[0]], id[f[2]], id[f[1]]});
                }
            }
            for (nb::EdgeId e : tetrahedron.edges()) {
                tetrahedron.setColor(e, kTetrahedronEdgeColor);
                tetrahedron.setSize(e, 1.5f);
            }
            const int a = marked && edgeKey((*quad)[2], (*quad)[3]) == *marked ? 2 : 0;
            if (auto e = tetrahedron.findEdge(id[a], id[a + 1])) {
                tetrahedron.setColor(*e, markColor);
                tetrahedron.setSize(*e, 4.0f);
            }
        }
        _session.updateMesh(_planeMesh, plane);
        _session.updateMesh(_liftedMesh, lifted);
        _session.updateMesh(_tetrahedronMesh, tetrahedron);
        _session.setVisible(_tetrahedronMesh, quad.has_value());
        _plane = std::move(plane);
        _lifted = std::move(lifted);
    }

    // Blends the colour of edge `uv` (as the last show() drew it) to `target` in the plane
    // and in the lifted copy over `secs` seconds, and waits until it is done. The next
    // show() gives the edge its colour again.
    void blendEdge(std::pair<std::uint32_t, std::uint32_t> uv, const nb::Color& target,
                   double secs) {
        if (!_animates) {
            return;
        }
        nb::Animation animation;
        for (const auto& [graph, mesh] :
             {std::pair{&_plane, _planeMesh}, std::pair{&_lifted, _liftedMesh}}) {
            if (auto e = graph->findEdge(nb::VertexId{uv.first}, nb::VertexId{uv.second})) {
                animation.blendColors(mesh, std::span(&*e, 1), std::span(&target, 1));
            }
        }
        animation.fixedTime(secs);
        nb::Result<nb::AnimationId> started = _session.tryAnimate(animation);
        nb::Result<void> waited =
            started ? _session.tryWaitForAnimations(std::span(&started.value(), 1))
                    : nb::Result<void>(started.error());
        if (!waited) {
            _session.log("lawson_flips: the colour blend was not shown: " + waited.error().message,
                         nb::LogLevel::Warning);
        }
    }

    // A log line and a step checkpoint; false once the user aborted.
    bool step(const std::string& phase, const std::string& what) {
        const std::string line = "lawson_flips " + phase + ": " + what;
        _session.log(line);
        ++_steps;
        if (!_pauses) {
            return true;
        }
        nb::Result<nb::StepMode> answer = _session.tryStep({phase, line, std::uint32_t(_steps)});
        if (!answer) {
            std::fprintf(stderr, "lawson_flips: %s\n", answer.error().message.c_str());
            return false;
        }
        return *answer != nb::StepMode::Abort;
    }

private:
    nb::Session& _session;
    const std::vector<Point>& _points;
    bool _pauses;
    bool _animates;
    std::size_t _steps = 0;
    nb::Graph _plane, _lifted;  // as the last show() sent them
    nb::MeshId _planeMesh, _liftedMesh, _tetrahedronMesh;
};

}  // namespace lawson_flips
