#include "nb/ops/platonic_solids.h"

#include <gmpxx.h>

#include <map>
#include <stdexcept>
#include <vector>

#include "nb/ops/rational_text.h"

namespace nb::ops {
namespace {

struct QPoint {
    mpq_class x, y, z;
};

using Faces = std::vector<std::vector<std::uint32_t>>;

mpq_class q(std::string_view text) {
    mpq_class v(std::string(text), 10);
    v.canonicalize();
    return v;
}

QPoint sub(const QPoint& a, const QPoint& b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}

QPoint cross(const QPoint& a, const QPoint& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

mpq_class dot(const QPoint& a, const QPoint& b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

// Every triangle of a simplicial convex polytope: triples whose plane has all other
// vertices strictly on one side, oriented so the rest lies behind. Exact, and cheap for
// the dozen vertices of a platonic solid.
Faces simplicialFaces(const std::vector<QPoint>& v) {
    Faces faces;
    const auto n = static_cast<std::uint32_t>(v.size());
    for (std::uint32_t i = 0; i < n; ++i) {
        for (std::uint32_t j = i + 1; j < n; ++j) {
            for (std::uint32_t k = j + 1; k < n; ++k) {
                const QPoint normal = cross(sub(v[j], v[i]), sub(v[k], v[i]));
                int sideSign = 0;
                bool face = true;
                for (std::uint32_t m = 0; m < n && face; ++m) {
                    if (m == i || m == j || m == k) {
                        continue;
                    }
                    const int s = sgn(dot(normal, sub(v[m], v[i])));
                    if (s == 0 || (sideSign != 0 && s != sideSign)) {
                        face = false;
                    }
                    sideSign = s;
                }
                if (face) {
                    // The others lie on the negative side: i, j, k is counter-clockwise.
                    faces.push_back(sideSign < 0 ? std::vector<std::uint32_t>{i, j, k}
                                                 : std::vector<std::uint32_t>{i, k, j});
                }
            }
        }
    }
    return faces;
}

// The polar dual: one vertex per face (the pole n/d of its plane n.x = d), one face per
// vertex (the poles of the faces around it, in counter-clockwise order).
std::pair<std::vector<QPoint>, Faces> polarDual(const std::vector<QPoint>& v, const Faces& faces) {
    std::vector<QPoint> poles;
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> faceOfHalfedge;
    for (std::uint32_t f = 0; f < faces.size(); ++f) {
        const auto& c = faces[f];
        const QPoint n = cross(sub(v[c[1]], v[c[0]]), sub(v[c[2]], v[c[0]]));
        const mpq_class d = dot(n, v[c[0]]);
        poles.push_back({n.x / d, n.y / d, n.z / d});
        for (std::size_t k = 0; k < c.size(); ++k) {
            faceOfHalfedge[{c[k], c[(k + 1) % c.size()]}] = f;
        }
    }
    Faces dualFaces(v.size());
    for (std::uint32_t vertex = 0; vertex < v.size(); ++vertex) {
        // Start at any face holding an outgoing halfedge, then walk around the vertex:
        // the face after (vertex -> a) is the one holding (vertex -> prev of vertex).
        std::uint32_t start = 0;
        std::uint32_t target = 0;
        for (const auto& [he, f] : faceOfHalfedge) {
            if (he.first == vertex) {
                start = f;
                target = he.second;
                break;
            }
        }
        std::uint32_t f = start;
        do {
            dualFaces[vertex].push_back(f);
            const auto& c = faces[f];
            std::size_t at = 0;
            while (c[at] != vertex) {
                ++at;
            }
            const std::uint32_t prev = c[(at + c.size() - 1) % c.size()];
            target = prev;
            f = faceOfHalfedge.at({vertex, target});
        } while (f != start);
    }
    return {poles, dualFaces};
}

std::vector<QPoint> icosahedronVertices() {
    const mpq_class g = q(kGoldenRatioApproximation);
    std::vector<QPoint> v;
    for (int s1 : {-1, 1}) {
        for (int s2 : {-1, 1}) {
            const mpq_class a = s1;
            const mpq_class b = s2 * g;
            v.push_back({0, a, b});
            v.push_back({a, b, 0});
            v.push_back({b, 0, a});
        }
    }
    return v;
}

PolyMesh toMesh(const std::vector<QPoint>& v, Faces faces, const mpq_class& scale) {
    PolyMesh mesh;
    for (const auto& p : v) {
        const ExactPoint3 e{mpq_class(p.x * scale).get_str(), mpq_class(p.y * scale).get_str(),
                            mpq_class(p.z * scale).get_str()};
        mesh.addVertex(rational::doublesFromExact(e), e);
    }
    mesh.faces = std::move(faces);
    return mesh;
}

}  // namespace

std::optional<PolyMesh> platonicSolid(PlatonicSolid solid, std::string_view scale) {
    if (!rational::isValid(scale)) {
        return std::nullopt;
    }
    const mpq_class s = q(scale);
    if (s <= 0) {
        return std::nullopt;
    }
    switch (solid) {
        case PlatonicSolid::Tetrahedron: {
            const std::vector<QPoint> v = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
            return toMesh(v, simplicialFaces(v), s);
        }
        case PlatonicSolid::Cube: {
            std::vector<QPoint> v;
            for (int i = 0; i < 8; ++i) {  // bit 0: x, bit 1: y, bit 2: z
                v.push_back({(i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : -1});
            }
            Faces faces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
            return toMesh(v, std::move(faces), s);
        }
        case PlatonicSolid::Octahedron: {
            const std::vector<QPoint> v = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                           {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
            return toMesh(v, simplicialFaces(v), s);
        }
        case PlatonicSolid::Icosahedron: {
            const auto v = icosahedronVertices();
            return toMesh(v, simplicialFaces(v), s);
        }
        case PlatonicSolid::Dodecahedron: {
            const auto v = icosahedronVertices();
            auto [poles, faces] = polarDual(v, simplicialFaces(v));
            const mpq_class g = q(kGoldenRatioApproximation);
            return toMesh(poles, std::move(faces), s * g * g);
        }
    }
    return std::nullopt;
}

}  // namespace nb::ops
