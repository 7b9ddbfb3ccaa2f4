#pragma once

// The algorithms of nb/ops/algorithms.h written once against a CGAL kernel `K`. Included
// only by exact_kernel_algorithms.cpp (Epeck) and inexact_kernel_algorithms.cpp (Epick):
// these are the two translation units of the geometry library that see CGAL.

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Projection_traits_xy_3.h>
#include <CGAL/Projection_traits_xz_3.h>
#include <CGAL/Projection_traits_yz_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <type_traits>
#include <vector>

#include "distinct_points.h"
#include "nb/cgal/voronoi_cells.h"
#include "nb/ops/algorithms.h"
#include "nb/ops/rational_text.h"

namespace nb::ops::cgal_impl {

template <class K>
inline constexpr bool kExactConstructions = !std::is_floating_point_v<typename K::FT>;

template <class K>
typename K::FT toFt(const PointSet& ps, std::size_t i, int axis) {
    const Vec3& p = ps.positions[i];
    const double value = axis == 0 ? p.x : axis == 1 ? p.y : p.z;
    if constexpr (kExactConstructions<K>) {
        if (!ps.exact.empty()) {
            const ExactPoint3& e = ps.exact[i];
            const std::string& text = axis == 0 ? e.x : axis == 1 ? e.y : e.z;
            const auto canonical = rational::canonical(text);
            if (!canonical) {
                throw std::invalid_argument("point " + std::to_string(i) +
                                            " has invalid exact text '" + text + "'");
            }
            return typename K::FT(typename K::FT::Exact_type(*canonical));
        }
    }
    return typename K::FT(value);
}

template <class K>
std::string toText(const typename K::FT& value) {
    std::ostringstream os;
    os << CGAL::exact(value);
    const auto canonical = rational::canonical(os.str());
    if (!canonical) {
        throw std::logic_error("unexpected exact number text '" + os.str() + "'");
    }
    return *canonical;
}

template <class K>
std::vector<typename K::Point_3> toPoints3(const PointSet& ps) {
    std::vector<typename K::Point_3> out;
    out.reserve(ps.size());
    if (ps.exact.empty() || !kExactConstructions<K>) {
        // The doubles are the points: one construction per point, as from any doubles.
        for (const Vec3& p : ps.positions) {
            out.emplace_back(p.x, p.y, p.z);
        }
        return out;
    }
    for (std::size_t i = 0; i < ps.size(); ++i) {
        out.emplace_back(toFt<K>(ps, i, 0), toFt<K>(ps, i, 1), toFt<K>(ps, i, 2));
    }
    return out;
}

// Indices of the distinct points, the smallest index of each group of equal points,
// sorted lexicographically (so binary search maps a point back to its index).
template <class P, class Less>
std::vector<std::uint32_t> distinctSorted(const std::vector<P>& pts, Less less) {
    std::vector<std::uint32_t> order(pts.size());
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return less(pts[a], pts[b]); });
    std::vector<std::uint32_t> distinct;
    for (std::uint32_t i : order) {
        if (distinct.empty() || less(pts[distinct.back()], pts[i])) {
            distinct.push_back(i);
        }
    }
    return distinct;
}

template <class P, class Less>
std::uint32_t indexOf(const std::vector<P>& pts, const std::vector<std::uint32_t>& sorted,
                      const P& p, Less less) {
    const auto it = std::lower_bound(sorted.begin(), sorted.end(), p,
                                     [&](std::uint32_t a, const P& q) { return less(pts[a], q); });
    if (it == sorted.end() || less(p, pts[*it])) {
        throw std::logic_error("hull vertex is not an input point");
    }
    return *it;
}

// Copies input vertex `i` (drawing position and exact text) into `mesh`.
inline std::uint32_t copyVertex(PolyMesh& mesh, const PointSet& ps, std::uint32_t i, bool flatten) {
    Vec3 p = ps.positions[i];
    std::optional<ExactPoint3> e;
    if (!ps.exact.empty()) {
        e = ps.exact[i];
        if (flatten) {
            e->z = "0";
        }
    }
    if (flatten) {
        p.z = 0.0;
    }
    return mesh.addVertex(p, e);
}

// The input of a hull: the points in the kernel, the distinct ones among them and the way
// back from a hull vertex to its input index.
template <class K>
struct HullInput {
    using P = typename K::Point_3;
    static bool less(const P& a, const P& b) { return CGAL::compare_xyz(a, b) == CGAL::SMALLER; }

    explicit HullInput(const PointSet& points) : ps(points), pts(toPoints3<K>(points)) {
        // Without exact text the points are their doubles: equal doubles are equal points,
        // so hashing them finds the duplicates, in input order and without a sort.
        // `distinct` is then in input order (sorted by sortDistinct() only for
        // lower-dimensional input); with exact text it is in lexicographic order.
        if (points.exact.empty()) {
            hashed.emplace(points.positions);
        }
        distinct = hashed ? hashed->order() : distinctSorted(pts, less);
    }

    std::uint32_t inputIndexOf(const P& p) const {
        return hashed ? hashed->find({CGAL::to_double(p.x()), CGAL::to_double(p.y()),
                                      CGAL::to_double(p.z())})
                      : indexOf(pts, distinct, p, less);
    }

    // The first point of `distinct` off the line through its first two, if any, and
    // whether some point lies off their plane: whether the points span space does not
    // depend on the order, the lower-dimensional results do.
    void span(const P*& p2, bool& spatial) const {
        p2 = nullptr;
        spatial = false;
        for (std::uint32_t i : distinct) {
            if (!CGAL::collinear(pts[distinct[0]], pts[distinct[1]], pts[i])) {
                p2 = &pts[i];
                break;
            }
        }
        for (std::size_t k = 0; p2 != nullptr && k < distinct.size(); ++k) {
            if (!CGAL::coplanar(pts[distinct[0]], pts[distinct[1]], *p2, pts[distinct[k]])) {
                spatial = true;
                break;
            }
        }
    }

    // Lexicographic order of the doubles, as with exact text: the choice of p0, p1, p2
    // fixes the segment's ends and the polygon's orientation.
    void sortDistinct() {
        auto lessDoubles = [&](std::uint32_t a, std::uint32_t b) {
            const Vec3& u = ps.positions[a];
            const Vec3& v = ps.positions[b];
            return std::tie(u.x, u.y, u.z) < std::tie(v.x, v.y, v.z);
        };
        std::sort(distinct.begin(), distinct.end(), lessDoubles);
    }

    // The distinct points in input order, not sorted: in nubuck-bench's hull figure
    // (100,000 random points) convex_hull_3 took longer on the lexicographically sorted
    // points. Without duplicates that is `pts` itself.
    const std::vector<P>& hullPoints() {
        if (distinct.size() == pts.size()) {
            return pts;
        }
        std::vector<std::uint32_t> inputOrder = distinct;
        std::sort(inputOrder.begin(), inputOrder.end());
        distinctPoints.reserve(inputOrder.size());
        for (std::uint32_t i : inputOrder) {
            distinctPoints.push_back(pts[i]);
        }
        return distinctPoints;
    }

    const PointSet& ps;
    std::vector<P> pts;
    std::optional<DistinctPoints> hashed;
    std::vector<std::uint32_t> distinct;
    std::vector<P> distinctPoints;
};

// The hull of coplanar points spanned by p0, p1, p2: one face, oriented so its normal
// agrees with (p1 - p0) x (p2 - p0).
template <class K>
void planarHull(const HullInput<K>& input, const std::vector<typename K::Point_3>& hullInput,
                const typename K::Point_3& p2, HullResult& result) {
    using P = typename K::Point_3;
    const P& p0 = input.pts[input.distinct[0]];
    const P& p1 = input.pts[input.distinct[1]];
    result.dimension = 2;
    result.message += "the points are coplanar: the hull is a polygon";
    const auto n = CGAL::cross_product(p1 - p0, p2 - p0);
    const auto ax = CGAL::abs(n.x()), ay = CGAL::abs(n.y()), az = CGAL::abs(n.z());
    std::vector<P> polygon;
    if (az >= ax && az >= ay) {
        CGAL::convex_hull_2(hullInput.begin(), hullInput.end(), std::back_inserter(polygon),
                            CGAL::Projection_traits_xy_3<K>());
    } else if (ax >= ay) {
        CGAL::convex_hull_2(hullInput.begin(), hullInput.end(), std::back_inserter(polygon),
                            CGAL::Projection_traits_yz_3<K>());
    } else {
        CGAL::convex_hull_2(hullInput.begin(), hullInput.end(), std::back_inserter(polygon),
                            CGAL::Projection_traits_xz_3<K>());
    }
    // Orient the face so its normal agrees with n (counter-clockwise seen from n's tip).
    if (polygon.size() >= 3 &&
        CGAL::cross_product(polygon[1] - polygon[0], polygon[2] - polygon[0]) * n < 0) {
        std::reverse(polygon.begin(), polygon.end());
    }
    std::vector<std::uint32_t> face;
    for (const P& p : polygon) {
        const auto i = input.inputIndexOf(p);
        result.inputIndex.push_back(i);
        face.push_back(copyVertex(result.mesh, input.ps, i, false));
    }
    result.mesh.faces.push_back(std::move(face));
}

// The boundary cycles (in surface-mesh vertex indices) of the groups of coplanar
// neighbouring triangles of a triangulated hull, and how many cycles each vertex is on.
template <class Mesh>
std::vector<std::vector<std::uint32_t>> coplanarFaceCycles(const Mesh& sm,
                                                           std::vector<int>& faceCount) {
    // Union-find over the hull's triangles: neighbours across an edge join when coplanar.
    std::vector<std::uint32_t> parent(sm.number_of_faces());
    std::iota(parent.begin(), parent.end(), 0u);
    auto find = [&](std::uint32_t f) {
        while (parent[f] != f) {
            parent[f] = parent[parent[f]];
            f = parent[f];
        }
        return f;
    };
    for (auto e : sm.edges()) {
        const auto h = sm.halfedge(e);
        const auto o = sm.opposite(h);
        const auto& a = sm.point(sm.source(h));
        const auto& b = sm.point(sm.target(h));
        const auto& c = sm.point(sm.target(sm.next(h)));
        const auto& d = sm.point(sm.target(sm.next(o)));
        if (CGAL::coplanar(a, b, c, d)) {
            parent[find(sm.face(h).idx())] = find(sm.face(o).idx());
        }
    }
    // Each group's boundary is one convex cycle; walk it from source to target.
    std::map<std::uint32_t, std::map<std::uint32_t, typename Mesh::Halfedge_index>> boundary;
    for (auto h : sm.halfedges()) {
        const auto g = find(sm.face(h).idx());
        if (g != find(sm.face(sm.opposite(h)).idx())) {
            boundary[g][sm.source(h).idx()] = h;
        }
    }
    std::vector<std::vector<std::uint32_t>> polygons;
    faceCount.assign(sm.number_of_vertices(), 0);
    for (auto& [group, bySource] : boundary) {
        std::vector<std::uint32_t> cycle;
        auto h = bySource.begin()->second;
        const auto start = h;
        do {
            cycle.push_back(sm.source(h).idx());
            ++faceCount[sm.source(h).idx()];
            h = bySource.at(sm.target(h).idx());
        } while (h != start && cycle.size() <= bySource.size());
        polygons.push_back(std::move(cycle));
    }
    return polygons;
}

// The hull of points that span space: convex_hull_3, coplanar triangles merged into
// polygons, only extreme vertices kept, in a deterministic order.
template <class K>
void spatialHull(const HullInput<K>& input, const std::vector<typename K::Point_3>& hullInput,
                 HullResult& result) {
    using P = typename K::Point_3;
    result.dimension = 3;
    using Mesh = CGAL::Surface_mesh<P>;
    Mesh sm;
    CGAL::convex_hull_3(hullInput.begin(), hullInput.end(), sm);
    std::vector<int> faceCount;
    const std::vector<std::vector<std::uint32_t>> polygons = coplanarFaceCycles(sm, faceCount);
    // Vertices on fewer than three faces lie inside a face or an edge: not extreme.
    std::vector<std::int64_t> outId(sm.number_of_vertices(), -1);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> extreme;  // (input index, sm index)
    for (auto v : sm.vertices()) {
        if (faceCount[v.idx()] >= 3) {
            extreme.emplace_back(input.inputIndexOf(sm.point(v)), v.idx());
        }
    }
    std::sort(extreme.begin(), extreme.end());
    for (const auto& [inputIndex, smIndex] : extreme) {
        outId[smIndex] = copyVertex(result.mesh, input.ps, inputIndex, false);
        result.inputIndex.push_back(inputIndex);
    }
    for (const auto& cycle : polygons) {
        std::vector<std::uint32_t> face;
        for (std::uint32_t v : cycle) {
            if (outId[v] >= 0) {
                face.push_back(static_cast<std::uint32_t>(outId[v]));
            }
        }
        result.mesh.faces.push_back(std::move(face));
    }
    // A deterministic face order (by smallest vertex, then cycle) for stable ids.
    for (auto& face : result.mesh.faces) {
        std::rotate(face.begin(), std::min_element(face.begin(), face.end()), face.end());
    }
    std::sort(result.mesh.faces.begin(), result.mesh.faces.end());
    if (!result.message.empty()) {
        result.message.pop_back();  // trailing space after the duplicate note
    }
}

template <class K>
HullResult convexHull(const PointSet& ps) {
    using P = typename K::Point_3;
    HullResult result;
    HullInput<K> input(ps);
    const std::vector<std::uint32_t>& distinct = input.distinct;
    if (distinct.size() < input.pts.size()) {
        result.message =
            std::to_string(input.pts.size() - distinct.size()) + " duplicate point(s) ignored. ";
    }
    auto emit = [&](const std::vector<std::uint32_t>& inputIds) {
        for (std::uint32_t i : inputIds) {
            copyVertex(result.mesh, ps, i, false);
            result.inputIndex.push_back(i);
        }
    };
    if (distinct.empty()) {
        result.dimension = -1;
        result.message += "no points: the hull is empty";
        return result;
    }
    if (distinct.size() == 1) {
        result.dimension = 0;
        result.message += "all points coincide: the hull is a single point";
        emit({distinct[0]});
        return result;
    }
    const P* p2 = nullptr;
    bool spatial = false;
    input.span(p2, spatial);
    if (input.hashed && !spatial) {
        input.sortDistinct();
        input.span(p2, spatial);
    }
    if (p2 == nullptr) {
        // Lexicographic order is the order along the line: the ends are the extremes.
        result.dimension = 1;
        result.message += "the points are collinear: the hull is a segment";
        emit({distinct.front(), distinct.back()});
        result.mesh.edges.push_back({0, 1});
        return result;
    }
    const std::vector<P>& hullInput = input.hullPoints();
    if (!spatial) {
        planarHull(input, hullInput, *p2, result);
    } else {
        spatialHull(input, hullInput, result);
    }
    return result;
}

template <class K>
std::size_t bareHullVertexCount(const PointSet& ps) {
    std::vector<typename K::Point_3> pts;
    pts.reserve(ps.size());
    for (const auto& p : ps.positions) {
        pts.emplace_back(p.x, p.y, p.z);
    }
    CGAL::Surface_mesh<typename K::Point_3> sm;
    if (pts.size() >= 4) {
        CGAL::convex_hull_3(pts.begin(), pts.end(), sm);
    }
    return sm.number_of_vertices();
}

template <class K>
std::vector<typename K::Point_2> toPoints2(const PointSet& ps) {
    std::vector<typename K::Point_2> out;
    out.reserve(ps.size());
    for (std::size_t i = 0; i < ps.size(); ++i) {
        out.emplace_back(toFt<K>(ps, i, 0), toFt<K>(ps, i, 1));
    }
    return out;
}

template <class K>
using DelaunayWithIndex = CGAL::Delaunay_triangulation_2<
    K, CGAL::Triangulation_data_structure_2<
           CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, K>>>;

// The Delaunay triangulation of the distinct xy-points; `distinct` receives their indices.
template <class K>
DelaunayWithIndex<K> triangulate(const std::vector<typename K::Point_2>& pts,
                                 std::vector<std::uint32_t>& distinct) {
    using P = typename K::Point_2;
    auto less = [](const P& a, const P& b) { return CGAL::compare_xy(a, b) == CGAL::SMALLER; };
    distinct = distinctSorted(pts, less);
    std::vector<std::pair<P, std::uint32_t>> input;
    input.reserve(distinct.size());
    for (std::uint32_t i : distinct) {
        input.emplace_back(pts[i], i);
    }
    DelaunayWithIndex<K> dt;
    dt.insert(input.begin(), input.end());
    return dt;
}

template <class K>
TetrahedralizationResult delaunay3(const PointSet& ps) {
    using Vb = CGAL::Triangulation_vertex_base_with_info_3<std::uint32_t, K>;
    using Tds =
        CGAL::Triangulation_data_structure_3<Vb, CGAL::Delaunay_triangulation_cell_base_3<K>>;
    using Delaunay = CGAL::Delaunay_triangulation_3<K, Tds>;
    const auto pts = toPoints3<K>(ps);
    std::vector<std::pair<typename K::Point_3, std::uint32_t>> input;
    input.reserve(pts.size());
    for (std::uint32_t i = 0; i < pts.size(); ++i) {
        input.emplace_back(pts[i], i);
    }
    Delaunay dt(input.begin(), input.end());
    TetrahedralizationResult result;
    result.dimension = pts.empty() ? -1 : dt.dimension();
    if (dt.number_of_vertices() < pts.size()) {
        result.message =
            std::to_string(pts.size() - dt.number_of_vertices()) + " equal point(s) merged";
    }
    if (result.dimension < 3) {
        static const char* const spans[] = {"there are no points", "the points are one point",
                                            "the points span a line", "the points span a plane"};
        result.message += (result.message.empty() ? "" : "; ") +
                          std::string(spans[result.dimension + 1]) + ": there are no tetrahedra";
        return result;
    }
    for (auto c = dt.finite_cells_begin(); c != dt.finite_cells_end(); ++c) {
        result.cells.push_back({c->vertex(0)->info(), c->vertex(1)->info(), c->vertex(2)->info(),
                                c->vertex(3)->info()});
    }
    std::sort(result.cells.begin(), result.cells.end());
    return result;
}

template <class K>
TriangulationResult delaunay2(const PointSet& ps) {
    TriangulationResult result;
    const auto pts = toPoints2<K>(ps);
    std::vector<std::uint32_t> distinct;
    const auto dt = triangulate<K>(pts, distinct);
    if (distinct.size() < pts.size()) {
        result.message =
            std::to_string(pts.size() - distinct.size()) + " point(s) with duplicate (x, y) merged";
    }
    result.dimension = dt.dimension();
    std::vector<std::uint32_t> sortedInput = distinct;
    std::sort(sortedInput.begin(), sortedInput.end());
    std::map<std::uint32_t, std::uint32_t> outOfInput;
    for (std::uint32_t i : sortedInput) {
        outOfInput[i] = copyVertex(result.mesh, ps, i, true);
        result.inputIndex.push_back(i);
    }
    if (dt.dimension() == 2) {
        for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) {
            result.mesh.faces.push_back({outOfInput.at(f->vertex(0)->info()),
                                         outOfInput.at(f->vertex(1)->info()),
                                         outOfInput.at(f->vertex(2)->info())});
        }
    } else if (dt.dimension() == 1) {
        for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
            const auto f = e->first;
            const int i = e->second;
            result.mesh.edges.push_back({outOfInput.at(f->vertex(f->cw(i))->info()),
                                         outOfInput.at(f->vertex(f->ccw(i))->info())});
        }
        if (result.message.empty()) {
            result.message = "the points are collinear: the triangulation is a path";
        }
    }
    for (auto& face : result.mesh.faces) {
        std::rotate(face.begin(), std::min_element(face.begin(), face.end()), face.end());
    }
    std::sort(result.mesh.faces.begin(), result.mesh.faces.end());
    for (auto& e : result.mesh.edges) {
        if (e[0] > e[1]) {
            std::swap(e[0], e[1]);
        }
    }
    std::sort(result.mesh.edges.begin(), result.mesh.edges.end());
    return result;
}

template <class K>
VoronoiResult voronoi2(const PointSet& ps, double marginFraction) {
    VoronoiResult result;
    if (!std::isfinite(marginFraction) || marginFraction <= 0.0) {
        result.message = "margin must be positive; using 0.25. ";
        marginFraction = 0.25;
    }
    const auto pts = toPoints2<K>(ps);
    std::vector<std::uint32_t> distinct;
    const auto dt = triangulate<K>(pts, distinct);
    if (distinct.size() < pts.size()) {
        result.message += std::to_string(pts.size() - distinct.size()) +
                          " site(s) with duplicate (x, y) merged. ";
    }
    if (distinct.empty()) {
        result.message += "no sites: the diagram is empty";
        return result;
    }
    const auto cells = nb::cgal::voronoiCells(dt, nb::cgal::voronoiBox(dt, marginFraction));
    for (const auto& p : cells.vertices) {
        const Vec3 drawn{CGAL::to_double(p.x()), CGAL::to_double(p.y()), 0.0};
        if constexpr (kExactConstructions<K>) {
            result.mesh.addVertex(drawn, ExactPoint3{toText<K>(p.x()), toText<K>(p.y()), "0"});
        } else {
            result.mesh.addVertex(drawn);
        }
    }
    // Faces in input order of their sites, coloured by that order, for stable output.
    std::vector<std::size_t> order(cells.cells.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return cells.sites[a]->info() < cells.sites[b]->info();
    });
    for (std::size_t k : order) {
        result.mesh.faces.push_back(cells.cells[k]);
        result.mesh.faceColors.push_back(
            nb::cgal::voronoiCellRgba(static_cast<std::uint32_t>(result.siteOfFace.size())));
        result.siteOfFace.push_back(cells.sites[k]->info());
    }
    if (!result.message.empty() && result.message.back() == ' ') {
        result.message.pop_back();
    }
    return result;
}

}  // namespace nb::ops::cgal_impl
