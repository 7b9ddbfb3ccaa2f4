#pragma once

// Exact predicates on rational text for the tests: they check the algorithms' results
// independently of CGAL, with GMP rationals.

#include <gmpxx.h>

#include <array>
#include <string>

#include "nb/ops/poly_mesh.h"

namespace nb::ops::test {

inline mpq_class q(const std::string& text) {
    mpq_class v(text, 10);
    v.canonicalize();
    return v;
}

using Q3 = std::array<mpq_class, 3>;

// The exact coordinates of point i: its exact text, or its doubles when there is none.
inline Q3 exactOf(const PolyMesh& m, std::uint32_t i) {
    if (m.exact.empty()) {
        const Vec3& p = m.positions[i];
        return {mpq_class(p.x), mpq_class(p.y), mpq_class(p.z)};
    }
    return {q(m.exact[i].x), q(m.exact[i].y), q(m.exact[i].z)};
}

inline Q3 exactOf(const PointSet& s, std::uint32_t i) {
    if (s.exact.empty()) {
        const Vec3& p = s.positions[i];
        return {mpq_class(p.x), mpq_class(p.y), mpq_class(p.z)};
    }
    return {q(s.exact[i].x), q(s.exact[i].y), q(s.exact[i].z)};
}

inline Q3 sub(const Q3& a, const Q3& b) {
    return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

inline Q3 cross(const Q3& a, const Q3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

inline mpq_class dot(const Q3& a, const Q3& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// Sign of the volume of (a, b, c, d): > 0 when d lies on the positive side (the side the
// counter-clockwise normal of a, b, c points to).
inline int orient(const Q3& a, const Q3& b, const Q3& c, const Q3& d) {
    return sgn(dot(cross(sub(b, a), sub(c, a)), sub(d, a)));
}

// > 0 when d is strictly inside the circle through counter-clockwise a, b, c (xy only).
inline int inCircle(const Q3& a, const Q3& b, const Q3& c, const Q3& d) {
    auto row = [&](const Q3& p) {
        const mpq_class dx = p[0] - d[0], dy = p[1] - d[1];
        return std::array<mpq_class, 3>{dx, dy, dx * dx + dy * dy};
    };
    const auto r0 = row(a), r1 = row(b), r2 = row(c);
    const mpq_class det = r0[0] * (r1[1] * r2[2] - r1[2] * r2[1]) -
                          r0[1] * (r1[0] * r2[2] - r1[2] * r2[0]) +
                          r0[2] * (r1[0] * r2[1] - r1[1] * r2[0]);
    return sgn(det);
}

}  // namespace nb::ops::test
