// HullMerge: the merge step of Preparata and Hong's divide-and-conquer 3-D convex hull.
// Two x-separated convex polyhedra are wrapped by a band of triangles, the way a plane
// rolled around them would touch them: first the supporting line below both, then one
// triangle per turn of the plane around the pivot edge, then the faces the band hides
// are removed. Every predicate is CGAL's exact orientation on the kernel's points.
//
// The search for each winning vertex examines every neighbour of the pivot's two ends
// (the plain quadratic-time variant; Preparata and Hong resume it at the last candidate
// for linear time). Each candidate, each added face and each removed face is reported to
// a MergeObserver, which draws it and may stop the merge.
#pragma once

#include <CGAL/enum.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "convex_polyhedron.h"

namespace preparata_hong {

enum class MergePhase { SupportingLine, Wrap, RemoveHiddenFaces, Done };
enum class Side { Left, Right };

// The edge the plane turns around: one point of each polyhedron.
struct PivotEdge {
    PointId left, right;
    friend bool operator==(const PivotEdge&, const PivotEdge&) = default;
};

// One candidate examined in the search for the winning vertex: `sign` is the exact
// orientation(left, right, best, candidate); positive puts the candidate outside the
// plane through the pivot and the best so far, so it wins. The first candidate of a
// search has no rival (`first`, sign 0) and is the best at once.
struct CandidateTest {
    PivotEdge pivot;
    PointId best;
    PointId candidate;
    CGAL::Orientation sign = CGAL::COPLANAR;
    bool first = false;
    bool candidateWins = false;
};

// What a merge shows; each call returns false to stop the merge there.
class MergeObserver {
public:
    virtual ~MergeObserver() = default;
    virtual bool phaseBegins(MergePhase phase) = 0;
    virtual bool supportingLineFound(PivotEdge pivot) = 0;
    virtual bool candidateExamined(const CandidateTest& test) = 0;
    // A face (pivot.left, pivot.right, winner) of the band; `next` is the new pivot.
    virtual bool faceAdded(const std::array<PointId, 3>& face, PivotEdge next) = 0;
    virtual bool hiddenFaceRemoved(Side side, std::size_t face) = 0;
};

template <class Kernel>
class HullMerge {
public:
    using Point = typename Kernel::Point_3;
    using Point2 = typename Kernel::Point_2;

    // Expects two polyhedra that passed checkConvexPolyhedron, the left one entirely at
    // smaller x than the right one (see `checkSeparated`).
    HullMerge(const ConvexPolyhedron<Kernel>& left, const ConvexPolyhedron<Kernel>& right)
        : _left(left), _right(right), _leftCount(static_cast<std::uint32_t>(left.points.size())) {
        _points = left.points;
        _points.insert(_points.end(), right.points.begin(), right.points.end());
        _neighbours = neighbours(left);
        for (auto ring : neighbours(right)) {
            for (std::uint32_t& v : ring) {
                v += _leftCount;
            }
            _neighbours.push_back(std::move(ring));
        }
    }

    // Declines a pair whose x-ranges overlap or touch.
    static nb::Result<void> checkSeparated(const ConvexPolyhedron<Kernel>& left,
                                           const ConvexPolyhedron<Kernel>& right) {
        for (const Point& p : left.points) {
            for (const Point& q : right.points) {
                if (!(p.x() < q.x())) {
                    return declined(
                        "the polyhedra are not separated along x: a point of the left one "
                        "lies at x >= a point of the right one");
                }
            }
        }
        return {};
    }

    // Runs the merge, reporting to `observer`. Returns the merged hull, or an error when
    // the observer stopped it or the input is not in general position.
    nb::Result<ConvexPolyhedron<Kernel>> run(MergeObserver& observer) {
        if (!observer.phaseBegins(MergePhase::SupportingLine)) {
            return stopped();
        }
        const PivotEdge start = supportingLine();
        if (!observer.supportingLineFound(start) || !observer.phaseBegins(MergePhase::Wrap)) {
            return stopped();
        }
        if (nb::Result<void> wrapped = wrap(start, observer); !wrapped) {
            return wrapped.error();
        }
        if (!observer.phaseBegins(MergePhase::RemoveHiddenFaces)) {
            return stopped();
        }
        nb::Result<ConvexPolyhedron<Kernel>> hull = removeHiddenFaces(observer);
        if (hull && !observer.phaseBegins(MergePhase::Done)) {
            return stopped();
        }
        return hull;
    }

    const std::vector<Point>& points() const { return _points; }
    const std::vector<std::array<PointId, 3>>& band() const { return _band; }
    bool isLeft(PointId p) const { return index(p) < _leftCount; }
    // "L3" for point 3 of the left polyhedron, "R0" for point 0 of the right one.
    std::string name(PointId p) const {
        return isLeft(p) ? "L" + std::to_string(index(p))
                         : "R" + std::to_string(index(p) - _leftCount);
    }
    // The edges of one polyhedron that the band's faces share, in wrapping order; an
    // edge may appear twice (the circuit need not be simple).
    const std::vector<std::pair<PointId, PointId>>& shadowEdges(Side side) const {
        return side == Side::Left ? _leftShadow : _rightShadow;
    }
    // How often the most visited shadow edge of `side` is visited.
    int mostShadowVisits(Side side) const {
        std::map<std::pair<std::uint32_t, std::uint32_t>, int> visits;
        int most = 0;
        for (const auto& [u, v] : shadowEdges(side)) {
            const std::uint32_t a = index(u), b = index(v);
            most = std::max(most, ++visits[{std::min(a, b), std::max(a, b)}]);
        }
        return most;
    }
    // The faces (of the input with `side`) that survived, after the run.
    const std::vector<std::size_t>& keptFaces(Side side) const {
        return side == Side::Left ? _leftKept : _rightKept;
    }

private:
    static nb::Error stopped() { return declined("the merge was stopped"); }

    // The lower common tangent of the two polyhedra seen along y: the plane through it
    // parallel to y supports both from below. Among collinear choices, the innermost.
    PivotEdge supportingLine() const {
        auto seen = [](const Point& p) { return Point2(p.x(), p.z()); };
        std::optional<PivotEdge> best;
        for (std::uint32_t a = 0; a < _leftCount; ++a) {
            for (std::uint32_t b = _leftCount; b < _points.size(); ++b) {
                const Point2 pa = seen(_points[a]), pb = seen(_points[b]);
                bool supports = true;
                for (std::uint32_t p = 0; p < _points.size() && supports; ++p) {
                    supports = CGAL::orientation(pa, pb, seen(_points[p])) != CGAL::RIGHT_TURN;
                }
                if (!supports) {
                    continue;
                }
                if (!best || _points[a].x() > _points[index(best->left)].x() ||
                    (a == index(best->left) && _points[b].x() < _points[index(best->right)].x())) {
                    best = PivotEdge{PointId{a}, PointId{b}};
                }
            }
        }
        return *best;  // the two extreme tangent points always support
    }

    nb::Result<void> wrap(const PivotEdge start, MergeObserver& observer) {
        PivotEdge pivot = start;
        const std::size_t limit = 2 * _points.size() + 4;  // a band has fewer faces
        do {
            if (_band.size() > limit) {
                return declined("the band does not close: the input is degenerate");
            }
            std::vector<std::uint32_t> candidates = _neighbours[index(pivot.left)];
            const auto& right = _neighbours[index(pivot.right)];
            candidates.insert(candidates.end(), right.begin(), right.end());
            PointId best{candidates.front()};
            if (!observer.candidateExamined({pivot, best, best, CGAL::COPLANAR, true, true})) {
                return stopped();
            }
            for (std::size_t k = 1; k < candidates.size(); ++k) {
                const PointId candidate{candidates[k]};
                const CGAL::Orientation sign =
                    CGAL::orientation(_points[index(pivot.left)], _points[index(pivot.right)],
                                      _points[index(best)], _points[index(candidate)]);
                if (sign == CGAL::COPLANAR) {
                    return declined("points " + name(pivot.left) + ", " + name(pivot.right) + ", " +
                                    name(best) + " and " + name(candidate) +
                                    " are coplanar: the input is not in general position "
                                    "(coplanar faces across the two are not handled)");
                }
                const bool wins = sign == CGAL::POSITIVE;
                if (!observer.candidateExamined({pivot, best, candidate, sign, false, wins})) {
                    return stopped();
                }
                if (wins) {
                    best = candidate;
                }
            }
            const std::array<PointId, 3> face{pivot.left, pivot.right, best};
            _band.push_back(face);
            if (isLeft(best)) {
                _leftShadow.push_back({pivot.left, best});
                pivot = {best, pivot.right};
            } else {
                _rightShadow.push_back({pivot.right, best});
                pivot = {pivot.left, best};
            }
            if (!observer.faceAdded(face, pivot)) {
                return stopped();
            }
        } while (!(pivot == start));
        return {};
    }

    // A face of one polyhedron stays on the hull iff every point of the other lies
    // strictly behind it (for x-separated polyhedra in general position a face is either
    // wholly on the hull or hidden).
    nb::Result<ConvexPolyhedron<Kernel>> removeHiddenFaces(MergeObserver& observer) {
        ConvexPolyhedron<Kernel> hull;
        std::map<std::uint32_t, std::uint32_t> compact;
        auto id = [&](std::uint32_t global) {
            auto [it, added] = compact.try_emplace(global, std::uint32_t(hull.points.size()));
            if (added) {
                hull.points.push_back(_points[global]);
            }
            return it->second;
        };
        for (const Side side : {Side::Left, Side::Right}) {
            const ConvexPolyhedron<Kernel>& mine = side == Side::Left ? _left : _right;
            const ConvexPolyhedron<Kernel>& other = side == Side::Left ? _right : _left;
            const std::uint32_t offset = side == Side::Left ? 0 : _leftCount;
            for (std::size_t f = 0; f < mine.faces.size(); ++f) {
                const auto& face = mine.faces[f];
                bool visible = true;
                for (const Point& q : other.points) {
                    const CGAL::Orientation o = CGAL::orientation(
                        mine.points[face[0]], mine.points[face[1]], mine.points[face[2]], q);
                    if (o == CGAL::COPLANAR) {
                        return declined(
                            "a point lies in the plane of a face of the other "
                            "polyhedron: the input is not in general position");
                    }
                    visible = visible && o == CGAL::NEGATIVE;
                }
                if (!visible) {
                    if (!observer.hiddenFaceRemoved(side, f)) {
                        return stopped();
                    }
                    continue;
                }
                (side == Side::Left ? _leftKept : _rightKept).push_back(f);
                std::vector<std::uint32_t> kept;
                for (std::uint32_t v : face) {
                    kept.push_back(id(v + offset));
                }
                hull.faces.push_back(std::move(kept));
            }
        }
        for (const auto& face : _band) {
            hull.faces.push_back({id(index(face[0])), id(index(face[1])), id(index(face[2]))});
        }
        return hull;
    }

    const ConvexPolyhedron<Kernel>& _left;
    const ConvexPolyhedron<Kernel>& _right;
    std::uint32_t _leftCount;
    std::vector<Point> _points;
    std::vector<std::vector<std::uint32_t>> _neighbours;
    std::vector<std::array<PointId, 3>> _band;
    std::vector<std::pair<PointId, PointId>> _leftShadow, _rightShadow;
    std::vector<std::size_t> _leftKept, _rightKept;
};

}  // namespace preparata_hong
