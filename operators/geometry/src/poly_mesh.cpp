#include "nb/ops/poly_mesh.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <utility>

#include "nb/ops/rational_text.h"

namespace nb::ops {

std::uint32_t PolyMesh::addVertex(const Vec3& position,
                                  const std::optional<ExactPoint3>& exactPoint) {
    if (!positions.empty() && exactPoint.has_value() != hasExact()) {
        throw std::logic_error("PolyMesh::addVertex: exact coordinates for some vertices only");
    }
    const auto id = static_cast<std::uint32_t>(positions.size());
    positions.push_back(position);
    if (exactPoint) {
        exact.push_back(*exactPoint);
    }
    return id;
}

std::string PolyMesh::validate() const {
    const auto n = positions.size();
    if (!exact.empty() && exact.size() != n) {
        return "exact coordinates given for " + std::to_string(exact.size()) + " of " +
               std::to_string(n) + " vertices";
    }
    for (std::size_t i = 0; i < n; ++i) {
        const auto& p = positions[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
            return "vertex " + std::to_string(i) + " has a non-finite coordinate";
        }
        if (!exact.empty()) {
            for (const auto* t : {&exact[i].x, &exact[i].y, &exact[i].z}) {
                if (!rational::isValid(*t)) {
                    return "vertex " + std::to_string(i) + " has invalid exact text '" + *t + "'";
                }
            }
        }
    }
    for (std::size_t f = 0; f < faces.size(); ++f) {
        const auto& cycle = faces[f];
        if (cycle.size() < 3) {
            return "face " + std::to_string(f) + " has fewer than 3 vertices";
        }
        for (std::size_t k = 0; k < cycle.size(); ++k) {
            if (cycle[k] >= n) {
                return "face " + std::to_string(f) + " refers to vertex " +
                       std::to_string(cycle[k]) + " of " + std::to_string(n);
            }
            if (cycle[k] == cycle[(k + 1) % cycle.size()]) {
                return "face " + std::to_string(f) + " repeats vertex " + std::to_string(cycle[k]);
            }
        }
    }
    for (std::size_t e = 0; e < edges.size(); ++e) {
        if (edges[e][0] >= n || edges[e][1] >= n || edges[e][0] == edges[e][1]) {
            return "edge " + std::to_string(e) + " has invalid endpoints";
        }
    }
    if (!vertexColors.empty() && vertexColors.size() != n) {
        return "vertex colours given for " + std::to_string(vertexColors.size()) + " of " +
               std::to_string(n) + " vertices";
    }
    if (!faceColors.empty() && faceColors.size() != faces.size()) {
        return "face colours given for " + std::to_string(faceColors.size()) + " of " +
               std::to_string(faces.size()) + " faces";
    }
    return {};
}

std::size_t PolyMesh::edgeCount() const {
    std::set<std::pair<std::uint32_t, std::uint32_t>> unique;
    auto add = [&](std::uint32_t a, std::uint32_t b) {
        unique.emplace(std::min(a, b), std::max(a, b));
    };
    for (const auto& e : edges) {
        add(e[0], e[1]);
    }
    for (const auto& cycle : faces) {
        for (std::size_t k = 0; k < cycle.size(); ++k) {
            add(cycle[k], cycle[(k + 1) % cycle.size()]);
        }
    }
    return unique.size();
}

PointSet pointsOf(const PolyMesh& mesh) {
    return {mesh.positions, mesh.exact};
}

}  // namespace nb::ops
