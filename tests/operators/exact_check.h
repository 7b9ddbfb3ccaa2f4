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

// The determinant of three rows.
inline mpq_class det3(const std::array<mpq_class, 3>& r0, const std::array<mpq_class, 3>& r1,
                      const std::array<mpq_class, 3>& r2) {
    return r0[0] * (r1[1] * r2[2] - r1[2] * r2[1]) - r0[1] * (r1[0] * r2[2] - r1[2] * r2[0]) +
           r0[2] * (r1[0] * r2[1] - r1[1] * r2[0]);
}

// > 0 when d is strictly inside the circle through counter-clockwise a, b, c (xy only).
inline int inCircle(const Q3& a, const Q3& b, const Q3& c, const Q3& d) {
    auto row = [&](const Q3& p) {
        const mpq_class dx = p[0] - d[0], dy = p[1] - d[1];
        return std::array<mpq_class, 3>{dx, dy, dx * dx + dy * dy};
    };
    return sgn(det3(row(a), row(b), row(c)));
}

// The sign of the lifted determinant of e against the sphere through a, b, c, d: the
// determinant of the rows (p - e, |p - e|^2) for p = a, b, c, d. It is 0 when e is on the
// sphere and has opposite signs inside and outside (which sign is which depends on the
// orientation of a, b, c, d: compare with a point known to be outside).
inline int liftedSign(const Q3& a, const Q3& b, const Q3& c, const Q3& d, const Q3& e) {
    std::array<std::array<mpq_class, 4>, 4> m;
    const Q3* rows[] = {&a, &b, &c, &d};
    for (int r = 0; r < 4; ++r) {
        const Q3 v = sub(*rows[r], e);
        m[r] = {v[0], v[1], v[2], dot(v, v)};
    }
    // Expansion along the first row: column `skip` left out of rows 1..3.
    auto minor = [&](int skip) {
        std::array<std::array<mpq_class, 3>, 3> n;
        for (int r = 1; r < 4; ++r) {
            for (int col = 0, k = 0; col < 4; ++col) {
                if (col != skip) {
                    n[r - 1][k++] = m[r][col];
                }
            }
        }
        return det3(n[0], n[1], n[2]);
    };
    mpq_class det = 0;
    for (int col = 0; col < 4; ++col) {
        det += (col % 2 == 0 ? 1 : -1) * m[0][col] * minor(col);
    }
    return sgn(det);
}

}  // namespace nb::ops::test
