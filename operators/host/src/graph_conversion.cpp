#include "nb/ops/graph_conversion.h"

#include <algorithm>
#include <stdexcept>

#include "nb/ops/rational_text.h"

namespace nb::ops {
namespace {

nb::ExactPoint3 toNb(const ops::ExactPoint3& p) {
    auto parse = [](const std::string& text) {
        auto r = Rational::parse(text);
        if (!r) {
            throw std::invalid_argument("invalid exact coordinate '" + text + "'");
        }
        return r.value();
    };
    return {parse(p.x), parse(p.y), parse(p.z)};
}

ops::ExactPoint3 toOps(const nb::ExactPoint3& p) {
    return {p.x.text(), p.y.text(), p.z.text()};
}

}  // namespace

Graph toGraph(const PolyMesh& mesh) {
    if (const auto problem = mesh.validate(); !problem.empty()) {
        throw std::invalid_argument("invalid mesh: " + problem);
    }
    Graph graph;
    for (std::size_t i = 0; i < mesh.vertexCount(); ++i) {
        const Vec3& p = mesh.positions[i];
        const VertexId v = mesh.hasExact() ? graph.addVertex(toNb(mesh.exact[i]))
                                           : graph.addVertex(nb::Vec3{p.x, p.y, p.z});
        if (!mesh.vertexColors.empty()) {
            graph.setColor(v, Color::fromRgba8(mesh.vertexColors[i]));
        }
    }
    std::vector<VertexId> cycle;
    for (std::size_t f = 0; f < mesh.faces.size(); ++f) {
        cycle.clear();
        for (auto v : mesh.faces[f]) {
            cycle.push_back(VertexId(v));
        }
        const FaceId face = graph.addFace(cycle);
        if (!mesh.faceColors.empty()) {
            graph.setColor(face, Color::fromRgba8(mesh.faceColors[f]));
        }
    }
    for (const auto& e : mesh.edges) {
        if (!graph.findEdge(VertexId(e[0]), VertexId(e[1]))) {
            graph.addEdge(VertexId(e[0]), VertexId(e[1]));
        }
    }
    return graph;
}

void PointGraph::assign(const PolyMesh& points) {
    const std::size_t count = points.vertexCount();
    // List entry i always gets the same id, so the ids stay 0, 1, ... however the count
    // goes up and down (the viewer and the diffs are cheapest for dense ids).
    auto place = [&](std::size_t i) {
        const Vec3& p = points.positions[i];
        if (i == _ids.size()) {
            _ids.push_back(points.hasExact() ? _graph.addVertex(toNb(points.exact[i]))
                                             : _graph.addVertex(nb::Vec3{p.x, p.y, p.z}));
        } else if (points.hasExact()) {
            _graph.insertVertex(_ids[i], toNb(points.exact[i]));
        } else {
            _graph.insertVertex(_ids[i], nb::Vec3{p.x, p.y, p.z});
        }
    };
    const std::size_t kept = std::min(count, _count);
    for (std::size_t i = 0; i < kept; ++i) {
        const VertexId v = _ids[i];
        if (points.vertexColors.empty() && _graph.color(v)) {
            // A colour cannot be unset: the vertex comes back without one.
            _graph.removeVertex(v);
            place(i);
        } else if (points.hasExact()) {
            const nb::ExactPoint3 exact = toNb(points.exact[i]);
            if (_graph.exactPosition(v) != exact) {
                _graph.setPosition(v, exact);
            }
        } else {
            const nb::Vec3 p{points.positions[i].x, points.positions[i].y, points.positions[i].z};
            if (_graph.hasExactPosition(v) || _graph.position(v) != p) {
                _graph.setPosition(v, p);
            }
        }
    }
    for (std::size_t i = kept; i < _count; ++i) {
        _graph.removeVertex(_ids[i]);
    }
    _ids.reserve(count);
    for (std::size_t i = kept; i < count; ++i) {
        place(i);
    }
    _count = count;
    if (!points.vertexColors.empty()) {
        for (std::size_t i = 0; i < count; ++i) {
            const Color color = Color::fromRgba8(points.vertexColors[i]);
            if (_graph.color(_ids[i]) != color) {
                _graph.setColor(_ids[i], color);
            }
        }
    }
}

void PointGraph::clear() {
    _graph = Graph();
    _ids.clear();
    _count = 0;
}

PolyMesh toPolyMesh(const Graph& graph) {
    PolyMesh mesh;
    const auto vertices = graph.vertices();
    bool anyExact = false;
    for (VertexId v : vertices) {
        anyExact = anyExact || graph.hasExactPosition(v);
    }
    std::vector<std::uint32_t> index(graph.vertexIdBound(), 0);
    bool anyColor = false;
    for (VertexId v : vertices) {
        anyColor = anyColor || graph.color(v).has_value();
    }
    for (VertexId v : vertices) {
        const nb::Vec3 p = graph.position(v);
        std::optional<ops::ExactPoint3> exact;
        if (anyExact) {
            const auto e = graph.exactPosition(v);
            exact = e ? toOps(*e) : rational::exactFromDoubles({p.x, p.y, p.z});
        }
        index[v.value()] = mesh.addVertex({p.x, p.y, p.z}, exact);
        if (anyColor) {
            mesh.vertexColors.push_back(graph.color(v).value_or(Color{}).toRgba8());
        }
    }
    bool anyFaceColor = false;
    const auto faces = graph.faces();
    for (FaceId f : faces) {
        anyFaceColor = anyFaceColor || graph.color(f).has_value();
    }
    for (FaceId f : faces) {
        std::vector<std::uint32_t> cycle;
        for (VertexId v : graph.faceVertices(f)) {
            cycle.push_back(index[v.value()]);
        }
        mesh.faces.push_back(std::move(cycle));
        if (anyFaceColor) {
            mesh.faceColors.push_back(graph.color(f).value_or(Color{}).toRgba8());
        }
    }
    for (EdgeId e : graph.edges()) {
        const auto [u, v] = graph.endpoints(e);
        if (!graph.leftFace(u, v) && !graph.leftFace(v, u)) {
            mesh.edges.push_back({index[u.value()], index[v.value()]});
        }
    }
    return mesh;
}

namespace {

bool hasIdentityTransform(const InputMesh& input) {
    return input.properties.worldScale.value_or(nb::Vec3{1, 1, 1}) == nb::Vec3{1, 1, 1} &&
           input.properties.worldPosition.value_or(nb::Vec3{0, 0, 0}) == nb::Vec3{0, 0, 0};
}

// The vertices an input names (all of its graph's when it names none).
std::vector<VertexId> inputVertices(const InputMesh& input) {
    return input.vertices.empty() ? input.graph->vertices() : input.vertices;
}

// Whether any input point differs from its doubles: exact text or a transform.
bool needsExactPoints(const std::vector<InputMesh>& meshes,
                      const std::vector<std::vector<VertexId>>& vertices) {
    for (std::size_t i = 0; i < meshes.size(); ++i) {
        const InputMesh& input = meshes[i];
        if (!hasIdentityTransform(input) ||
            std::any_of(vertices[i].begin(), vertices[i].end(), [&](VertexId v) {
                return input.graph->contains(v) && input.graph->hasExactPosition(v);
            })) {
            return true;
        }
    }
    return false;
}

}  // namespace

PointSet worldPoints(const std::vector<InputMesh>& meshes) {
    PointSet points;
    // Without exact text and transforms the doubles are the exact points: no text needed.
    std::vector<std::vector<VertexId>> vertices;
    for (const auto& input : meshes)
        vertices.push_back(inputVertices(input));
    const bool needExact = needsExactPoints(meshes, vertices);
    std::size_t total = 0;
    for (const auto& v : vertices)
        total += v.size();
    points.positions.reserve(total);
    if (needExact) {
        points.exact.reserve(total);
    }
    for (std::size_t i = 0; i < meshes.size(); ++i) {
        const InputMesh& input = meshes[i];
        const nb::Vec3 scale = input.properties.worldScale.value_or(nb::Vec3{1, 1, 1});
        const nb::Vec3 offset = input.properties.worldPosition.value_or(nb::Vec3{0, 0, 0});
        const bool identity = hasIdentityTransform(input);
        const ops::ExactPoint3 s = rational::exactFromDoubles({scale.x, scale.y, scale.z});
        const ops::ExactPoint3 o = rational::exactFromDoubles({offset.x, offset.y, offset.z});
        for (VertexId v : vertices[i]) {
            if (!input.graph->contains(v)) {
                continue;
            }
            const nb::Vec3 p = input.graph->position(v);
            if (!needExact) {
                points.positions.push_back({p.x, p.y, p.z});
                continue;
            }
            const auto e = input.graph->exactPosition(v);
            ops::ExactPoint3 exact = e ? toOps(*e) : rational::exactFromDoubles({p.x, p.y, p.z});
            Vec3 drawn{p.x, p.y, p.z};
            if (!identity) {
                exact = {rational::add(rational::multiply(exact.x, s.x), o.x),
                         rational::add(rational::multiply(exact.y, s.y), o.y),
                         rational::add(rational::multiply(exact.z, s.z), o.z)};
                drawn = rational::doublesFromExact(exact);
            }
            points.positions.push_back(drawn);
            points.exact.push_back(std::move(exact));
        }
    }
    return points;
}

Graph joinedGraph(const std::vector<InputMesh>& meshes) {
    Graph joined;
    std::vector<VertexId> index;  // the input graph's vertex id -> the joined graph's
    for (const InputMesh& input : meshes) {
        const Graph& graph = *input.graph;
        const std::vector<VertexId> vertices = graph.vertices();
        const PointSet points = worldPoints({InputMesh{&graph, input.properties, vertices}});
        index.assign(graph.vertexIdBound(), VertexId());
        for (std::size_t i = 0; i < vertices.size(); ++i) {
            const VertexId v = vertices[i];
            const Vec3& p = points.positions[i];
            const VertexId to = graph.hasExactPosition(v)
                                    ? joined.addVertex(toNb(points.exact[i]))
                                    : joined.addVertex(nb::Vec3{p.x, p.y, p.z});
            index[v.value()] = to;
            if (auto color = graph.color(v).has_value() ? graph.color(v)
                                                        : input.properties.defaultVertexColor) {
                joined.setColor(to, *color);
            }
        }
        // Edges first, in the input's orientation, so that the faces find them.
        for (EdgeId e : graph.edges()) {
            const auto [u, v] = graph.endpoints(e);
            const EdgeId to = joined.addEdge(index[u.value()], index[v.value()]);
            if (auto color = graph.color(e).has_value() ? graph.color(e)
                                                        : input.properties.defaultEdgeColor) {
                joined.setColor(to, *color);
            }
        }
        std::vector<VertexId> cycle;
        for (FaceId f : graph.faces()) {
            cycle.clear();
            for (VertexId v : graph.faceVertices(f)) {
                cycle.push_back(index[v.value()]);
            }
            const FaceId to = joined.addFace(cycle);
            if (auto color = graph.color(f).has_value() ? graph.color(f)
                                                        : input.properties.defaultFaceColor) {
                joined.setColor(to, *color);
            }
        }
    }
    return joined;
}

}  // namespace nb::ops
