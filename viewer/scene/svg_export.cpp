#include "viewer/scene/svg_export.h"

#include "viewer/render/readable_detail.h"

#include "viewer/scene/element_labels.h"
#include "viewer/world/world_position.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

namespace nb::viewer::scene {
namespace {

// A vertex seen by the camera: its pixel, its NDC depth (affine in screen space along any
// projected line or plane, so it interpolates exactly), and its distance in front of the eye.
struct ScreenPoint {
    glm::dvec2 px{0.0};
    double z = 0.0;
    double depth = 0.0;
    bool inFront = false;
};

class Projection {
public:
    explicit Projection(const SvgView& view)
        : _viewFromWorld(view.viewFromWorld),
          _clipFromView(view.clipFromView),
          _size(view.sizePx) {}

    ScreenPoint project(const glm::dvec3& world, glm::dvec3* inView = nullptr) const {
        const glm::dvec4 v = _viewFromWorld * glm::dvec4(world, 1.0);
        const glm::dvec4 clip = _clipFromView * v;
        if (inView != nullptr) {
            *inView = glm::dvec3(v);
        }
        ScreenPoint p;
        p.depth = -v.z;
        // In front of the near plane (elements reaching behind it are left out whole,
        // not clipped).
        p.inFront = clip.w > 1e-12 && std::isfinite(clip.w) && clip.z >= -clip.w;
        if (!p.inFront) {
            return p;
        }
        const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
        // Far outside the image nothing is drawn anyway; bounded numbers keep the text short.
        constexpr double kFar = 1e7;
        p.px = {std::clamp((ndc.x + 1.0) * 0.5 * _size.x, -kFar, kFar),
                std::clamp((1.0 - ndc.y) * 0.5 * _size.y, -kFar, kFar)};
        p.z = ndc.z;
        return p;
    }

    bool orthographic() const { return _clipFromView[2][3] == 0.0; }
    // One world unit of `up` at `world`, in pixels.
    double pixelsPerUnit(const glm::dvec3& world) const {
        const glm::dvec3 up = glm::transpose(glm::dmat3(_viewFromWorld)) * glm::dvec3(0, 1, 0);
        const ScreenPoint a = project(world), b = project(world + up);
        return a.inFront && b.inFront ? glm::length(a.px - b.px) : 0.0;
    }

private:
    glm::dmat4 _viewFromWorld;
    glm::dmat4 _clipFromView;
    glm::dvec2 _size;
};

// The opaque triangles on screen, bucketed in a grid of square cells: answers whether a
// point at a depth lies behind one of them.
class Occluders {
public:
    explicit Occluders(glm::ivec2 sizePx)
        : _cols(std::max(1, (sizePx.x + kCell - 1) / kCell)),
          _rows(std::max(1, (sizePx.y + kCell - 1) / kCell)),
          _cells(std::size_t(_cols) * std::size_t(_rows)) {}

    // False once the cells hold kMaxEntries: a view too complex to cut lines against.
    bool add(const ScreenPoint& a, const ScreenPoint& b, const ScreenPoint& c) {
        const glm::dvec2 lo = glm::min(a.px, glm::min(b.px, c.px));
        const glm::dvec2 hi = glm::max(a.px, glm::max(b.px, c.px));
        const int x0 = std::max(0, cellOf(lo.x, _cols));
        const int y0 = std::max(0, cellOf(lo.y, _rows));
        const int x1 = std::min(_cols - 1, cellOf(hi.x, _cols));
        const int y1 = std::min(_rows - 1, cellOf(hi.y, _rows));
        if (x0 > x1 || y0 > y1) {
            return true;  // off screen
        }
        _entries += std::size_t(x1 - x0 + 1) * std::size_t(y1 - y0 + 1);
        if (_entries > kMaxEntries) {
            return false;
        }
        const auto index = std::uint32_t(_triangles.size());
        _triangles.push_back({a, b, c});
        for (int y = y0; y <= y1; ++y) {
            for (int x = x0; x <= x1; ++x) {
                _cells[std::size_t(y) * std::size_t(_cols) + std::size_t(x)].push_back(index);
            }
        }
        return true;
    }

    bool covers(const glm::dvec2& p, double z) const {
        const int x = cellOf(p.x, _cols), y = cellOf(p.y, _rows);
        if (x < 0 || y < 0 || x >= _cols || y >= _rows) {
            return false;
        }
        // A point on a face is not behind it: only clearly nearer faces count.
        const double margin = 1e-7 * (1.0 + std::fabs(z));
        for (std::uint32_t index : _cells[std::size_t(y) * std::size_t(_cols) + std::size_t(x)]) {
            const auto& t = _triangles[index];
            const glm::dvec2 e1 = t[1].px - t[0].px, e2 = t[2].px - t[0].px, d = p - t[0].px;
            const double det = e1.x * e2.y - e1.y * e2.x;
            if (std::fabs(det) < 1e-12) {
                continue;  // seen edge-on
            }
            const double u = (d.x * e2.y - d.y * e2.x) / det;
            const double v = (e1.x * d.y - e1.y * d.x) / det;
            if (u < 0.0 || v < 0.0 || u + v > 1.0) {
                continue;
            }
            const double faceZ = t[0].z + u * (t[1].z - t[0].z) + v * (t[2].z - t[0].z);
            if (faceZ < z - margin) {
                return true;
            }
        }
        return false;
    }

private:
    static constexpr int kCell = 32;
    // 256 MB of cell entries at most.
    static constexpr std::size_t kMaxEntries = std::size_t(64) << 20;

    // The cell of a coordinate, -1 or `count` when outside (clamped before converting).
    static int cellOf(double v, int count) {
        return int(std::clamp(std::floor(v / kCell), -1.0, double(count)));
    }

    std::size_t _entries = 0;
    int _cols;
    int _rows;
    std::vector<std::array<ScreenPoint, 3>> _triangles;
    std::vector<std::vector<std::uint32_t>> _cells;
};

glm::vec4 unpack(std::uint32_t packed) {
    return glm::vec4(float(packed >> 24), float((packed >> 16) & 0xFF), float((packed >> 8) & 0xFF),
                     float(packed & 0xFF)) /
           255.0f;
}

glm::vec4 elementColor(std::span<const std::uint32_t> colors, std::uint8_t state, Slot slot,
                       const glm::vec4& fallback) {
    return (state & kStateOwnColor) && slot < colors.size() ? unpack(colors[slot]) : fallback;
}

float elementSize(std::span<const float> sizes, std::uint8_t state, Slot slot, float fallback) {
    return (state & kStateOwnSize) && slot < sizes.size() ? sizes[slot] : fallback;
}

bool shown(std::uint8_t state) {
    return (state & kStateAlive) && (state & kStateVisible);
}

// Appends printf-formatted text.
template <class... Args>
void put(std::string& out, const char* format, Args... args) {
    char buffer[256];
    const int n = std::snprintf(buffer, sizeof buffer, format, args...);
    out.append(buffer, std::size_t(std::clamp(n, 0, int(sizeof buffer) - 1)));
}

std::string hex(const glm::vec3& rgb) {
    auto c = [](float v) { return int(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
    char buffer[8];
    std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", c(rgb.r), c(rgb.g), c(rgb.b));
    return buffer;
}

void putEscaped(std::string& out, std::string_view text) {
    for (char ch : text) {
        switch (ch) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            default:
                // Control characters are not allowed in XML 1.0; tabs and newlines are.
                if (static_cast<unsigned char>(ch) >= 0x20 || ch == '\t' || ch == '\n') {
                    out += ch;
                }
        }
    }
}

struct FaceItem {
    double depth;
    std::uint32_t first;  // into the corner pixels
    std::uint32_t count;
    glm::vec3 rgb;
    float alpha;
};

struct Label {
    glm::dvec2 px;
    double fontPx;
    bool centred;
    glm::vec4 color;
    std::string text;
};

// Flat Lambert under the camera's three lights, the normal turned to the eye, as the
// renderer's faces.
glm::vec3 lit(const glm::vec3& base, const std::vector<glm::dvec3>& corners, bool orthographic,
              const render::Lighting& lighting) {
    glm::dvec3 normal(0.0);  // Newell's normal of the polygon
    for (std::size_t k = 0; k < corners.size(); ++k) {
        const glm::dvec3& a = corners[k];
        const glm::dvec3& b = corners[(k + 1) % corners.size()];
        normal += glm::dvec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x),
                             (a.x - b.x) * (a.y + b.y));
    }
    const double length = glm::length(normal);
    if (!(length > 0.0)) {
        return base * lighting.ambient;
    }
    normal /= length;
    const glm::dvec3 toEye = orthographic ? glm::dvec3(0, 0, 1) : -corners[0];
    if (glm::dot(normal, toEye) < 0.0) {
        normal = -normal;
    }
    glm::vec3 light = lighting.ambient;
    for (int i = 0; i < 3; ++i) {
        light += lighting.colors[i] *
                 float(std::max(glm::dot(normal, glm::dvec3(lighting.directionsInView[i])), 0.0));
    }
    return base * light;
}

// What the renderer draws of the mesh's vertices and edges in this view (all of them,
// unless the mesh draws them where readable only).
render::ReadableElements readableIn(const Mesh& mesh, const SvgView& view) {
    const MeshProperties& p = mesh.properties();
    const MeshGraph& g = mesh.graph();
    if (!(p.renderMode & kRenderReadable))
        return {};
    glm::dvec3 low(1e300), high(-1e300);
    const auto states = g.vertexStates();
    for (Slot v = 0; v < g.vertexSlotCount(); ++v) {
        if (states[v] & kStateAlive) {
            low = glm::min(low, g.position(v));
            high = glm::max(high, g.position(v));
        }
    }
    if (g.vertexCount() == 0)
        return {};
    const glm::mat4 worldFromLocal = glm::scale(
        glm::translate(glm::mat4(1.0f), glm::vec3(p.worldPosition)), glm::vec3(p.worldScale));
    return render::readableElementsInView(
        p.renderMode & kRenderFaces && g.faceCount() > 0,
        p.renderMode & kRenderEdges && g.edgeCount() > 0, float(g.typicalEdgeLength()),
        std::uint32_t(g.vertexCount()), glm::vec3(low), glm::vec3(high), p.defaultVertexSize,
        view.viewFromWorld * worldFromLocal, view.clipFromView, float(view.sizePx.y));
}

std::size_t shownElements(const World& world) {
    std::size_t count = 0;
    for (const auto& [key, mesh] : world.meshes()) {
        const MeshProperties& p = mesh->properties();
        const MeshGraph& g = mesh->graph();
        if (!p.visible) {
            continue;
        }
        count += (p.renderMode & kRenderFaces ? g.faceCount() : 0) +
                 (p.renderMode & kRenderEdges ? g.edgeCount() : 0) +
                 (p.renderMode & kRenderVertices ? g.vertexCount() : 0);
    }
    return count;
}

// What the export gathers from the world before it writes the document: the faces to be
// painted back to front, the opaque faces as occluders, and the SVG text of the edges,
// hidden lines and vertices, which are cut against the occluders once all faces are known.
struct SvgContent {
    explicit SvgContent(const SvgView& view)
        : projection(view), scale(std::max(0.01f, view.pixelScale)), occluders(view.sizePx) {}

    Projection projection;
    double scale;
    Occluders occluders;
    std::vector<FaceItem> faces;
    std::vector<glm::dvec2> cornerPx;
    std::vector<Label> labels;
    // Per visible mesh, in the world's order: its vertices seen by the camera, projected
    // once for the faces and again used for the edges, vertices and labels.
    std::vector<std::vector<ScreenPoint>> projected;
    std::string edgesOut, hiddenOut, verticesOut;
    // Scratch space, reused across meshes.
    std::vector<glm::dvec3> inView;
    std::vector<Slot> cycle;
    std::vector<glm::dvec3> corners;
};

// Projects the live vertices of `mesh` into a new entry of `content.projected` (and their
// view-space positions into `content.inView`).
std::vector<ScreenPoint>& projectVertices(SvgContent& content, const Mesh& mesh) {
    const MeshGraph& g = mesh.graph();
    const std::uint32_t vertexSlots = g.vertexSlotCount();
    std::vector<ScreenPoint>& points = content.projected.emplace_back(vertexSlots);
    content.inView.assign(vertexSlots, glm::dvec3(0.0));
    const auto vertexStates = g.vertexStates();
    for (Slot v = 0; v < vertexSlots; ++v) {
        if (vertexStates[v] & kStateAlive) {
            points[v] = content.projection.project(worldPositionOf(mesh, v), &content.inView[v]);
        }
    }
    return points;
}

// Collects the faces of `mesh` to be painted back to front later; the opaque ones become
// occluders, which hide edges and vertices. Returns false (and says why in `error`) when
// the occluders overflow.
bool collectFaces(SvgContent& content, const Mesh& mesh, const std::vector<ScreenPoint>& points,
                  const SvgView& view, std::string& error) {
    const MeshProperties& p = mesh.properties();
    const MeshGraph& g = mesh.graph();
    const float opacity = std::clamp(p.opacity, 0.0f, 1.0f);
    const bool orthographic = content.projection.orthographic();
    const int outside = g.isClosedSurface() && g.hiddenFaceCount() == 0 ? g.orientation() : 0;
    const bool cullBack = outside != 0 && opacity >= 1.0f;
    const auto states = g.faceStates();
    std::vector<Slot>& cycle = content.cycle;
    for (Slot f = 0; f < g.faceSlotCount(); ++f) {
        if (!shown(states[f])) {
            continue;
        }
        g.faceCycle(f, cycle);
        if (cycle.size() < 3 ||
            std::any_of(cycle.begin(), cycle.end(), [&](Slot v) { return !points[v].inFront; })) {
            continue;
        }
        const glm::vec4 color = elementColor(g.faceColors(), states[f], f, p.defaultFaceColor);
        const float alpha = color.a * opacity;
        if (alpha <= 0.0f) {
            continue;
        }
        double area = 0.0;  // in pixels, y down: negative = counter-clockwise on screen
        for (std::size_t k = 0; k < cycle.size(); ++k) {
            const glm::dvec2& a = points[cycle[k]].px;
            const glm::dvec2& b = points[cycle[(k + 1) % cycle.size()]].px;
            area += a.x * b.y - a.y * b.x;
        }
        if (cullBack && -area * outside <= 0.0) {
            continue;  // the back of a closed opaque surface: never seen
        }
        content.corners.clear();
        FaceItem item{
            0.0, std::uint32_t(content.cornerPx.size()), std::uint32_t(cycle.size()), {}, alpha};
        for (Slot v : cycle) {
            content.corners.push_back(content.inView[v]);
            content.cornerPx.push_back(points[v].px);
            item.depth += points[v].depth;
        }
        item.depth /= double(cycle.size());
        const glm::vec3 base(color);
        item.rgb = p.shading == ShadingMode::Unlit
                       ? base
                       : lit(base, content.corners, orthographic, view.lighting);
        content.faces.push_back(item);
        if (alpha >= 1.0f) {
            for (std::size_t k = 1; k + 1 < cycle.size(); ++k) {
                if (!content.occluders.add(points[cycle[0]], points[cycle[k]],
                                           points[cycle[k + 1]])) {
                    error =
                        "the view's faces cover the image too many times over to "
                        "remove hidden lines; export a smaller image or fewer faces";
                    return false;
                }
            }
        }
    }
    return true;
}

// How one mesh's element sizes become pixels: impostor spheres and cylinders have their
// sizes in world units, the others in pixels.
struct MeshPixels {
    const SvgContent& content;
    bool impostors;
    double operator()(double size, const glm::dvec3& at) const {
        return impostors ? size * content.projection.pixelsPerUnit(at) : size * content.scale;
    }
};

// Writes one edge from `a` to `b` as pieces of about 3 px, each drawn or hidden by whether
// its middle is covered; runs of equal pieces become one line.
void writeEdgePieces(SvgContent& content, const ScreenPoint& a, const ScreenPoint& b,
                     const glm::vec4& color, float opacity, double width, bool hiddenLines) {
    const int pieces = std::clamp(int(std::ceil(glm::length(b.px - a.px) / 3.0)), 1, 512);
    auto at = [&](double t) { return a.px + t * (b.px - a.px); };
    int runStart = 0;
    bool runHidden = false;
    for (int i = 0; i <= pieces; ++i) {
        bool hidden = runHidden;
        if (i < pieces) {
            const double t = (i + 0.5) / pieces;
            hidden = content.occluders.covers(at(t), a.z + t * (b.z - a.z));
        }
        if (i > 0 && (i == pieces || hidden != runHidden)) {
            const glm::dvec2 from = at(double(runStart) / pieces);
            const glm::dvec2 to = at(double(i) / pieces);
            std::string& out = runHidden ? content.hiddenOut : content.edgesOut;
            if (!runHidden || hiddenLines) {
                put(out, "<line x1=\"%.2f\" y1=\"%.2f\" x2=\"%.2f\" y2=\"%.2f\"", from.x, from.y,
                    to.x, to.y);
                out += " stroke=\"" + hex(glm::vec3(color)) + "\"";
                put(out, " stroke-width=\"%.2f\"", runHidden ? width * 0.6 : width);
                if (color.a * opacity < 1.0f) {
                    put(out, " stroke-opacity=\"%.3f\"", color.a * opacity);
                }
                out += "/>\n";
            }
            runStart = i;
        }
        runHidden = hidden;
    }
}

// Writes the shown edges of `mesh`, cut against the occluders.
void writeEdges(SvgContent& content, const Mesh& mesh, const std::vector<ScreenPoint>& points,
                const MeshPixels& pixels) {
    const MeshProperties& p = mesh.properties();
    const MeshGraph& g = mesh.graph();
    const float opacity = std::clamp(p.opacity, 0.0f, 1.0f);
    const auto states = g.edgeStates();
    const auto endpoints = g.edgeEndpoints();
    for (Slot e = 0; e < g.edgeSlotCount(); ++e) {
        if (!shown(states[e])) {
            continue;
        }
        const Slot tail = endpoints[2 * std::size_t(e)];
        const Slot head = endpoints[2 * std::size_t(e) + 1];
        const ScreenPoint& a = points[tail];
        const ScreenPoint& b = points[head];
        if (!a.inFront || !b.inFront) {
            continue;
        }
        const glm::vec4 color = elementColor(g.edgeColors(), states[e], e, p.defaultEdgeColor);
        const double width =
            pixels(elementSize(g.edgeSizes(), states[e], e, p.defaultEdgeWidth),
                   0.5 * (worldPositionOf(mesh, tail) + worldPositionOf(mesh, head)));
        if (color.a * opacity <= 0.0f || width <= 0.0) {
            continue;
        }
        writeEdgePieces(content, a, b, color, opacity, width, p.hiddenLines);
    }
}

// Writes the shown vertices of `mesh` that no opaque face covers.
void writeVertices(SvgContent& content, const Mesh& mesh, const std::vector<ScreenPoint>& points,
                   const MeshPixels& pixels, float vertexScale) {
    const MeshProperties& p = mesh.properties();
    const MeshGraph& g = mesh.graph();
    const float opacity = std::clamp(p.opacity, 0.0f, 1.0f);
    const auto vertexStates = g.vertexStates();
    std::string& out = content.verticesOut;
    for (Slot v = 0; v < g.vertexSlotCount(); ++v) {
        const ScreenPoint& s = points[v];
        if (!shown(vertexStates[v]) || !s.inFront || content.occluders.covers(s.px, s.z)) {
            continue;
        }
        const glm::vec4 color =
            elementColor(g.vertexColors(), vertexStates[v], v, p.defaultVertexColor);
        const double diameter =
            pixels(elementSize(g.vertexSizes(), vertexStates[v], v, p.defaultVertexSize),
                   worldPositionOf(mesh, v)) *
            (pixels.impostors ? 1.0 : vertexScale);
        if (color.a * opacity <= 0.0f || diameter <= 0.0) {
            continue;
        }
        put(out, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"%.2f\"", s.px.x, s.px.y, diameter / 2);
        out += " fill=\"" + hex(glm::vec3(color)) + "\"";
        if (color.a * opacity < 1.0f) {
            put(out, " fill-opacity=\"%.3f\"", color.a * opacity);
        }
        out += "/>\n";
        if (pixels.impostors) {  // a highlight and a shaded rim make the disc a sphere
            put(out, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"%.2f\" fill=\"url(#sphere)\"/>\n", s.px.x,
                s.px.y, diameter / 2);
        }
    }
}

// Where the label of an element sits, in the mesh's local space: a vertex, the middle of
// an edge, the centroid of a face's corners.
glm::dvec3 labelAnchor(const MeshGraph& g, ElementKind kind, Slot slot, std::vector<Slot>& cycle) {
    glm::dvec3 local(0.0);
    if (kind == ElementKind::Vertex) {
        local = g.position(slot);
    } else if (kind == ElementKind::Edge) {
        const auto endpoints = g.edgeEndpoints();
        local = 0.5 * (g.position(endpoints[2 * std::size_t(slot)]) +
                       g.position(endpoints[2 * std::size_t(slot) + 1]));
    } else {
        g.faceCycle(slot, cycle);
        for (Slot v : cycle) {
            local += g.position(v);
        }
        local /= double(std::max<std::size_t>(1, cycle.size()));
    }
    return local;
}

// Collects the element labels of `mesh` that no opaque face covers, at the places the
// renderer puts them.
void collectElementLabels(SvgContent& content, const Mesh& mesh) {
    const MeshProperties& p = mesh.properties();
    const MeshGraph& g = mesh.graph();
    for (ElementKind kind : {ElementKind::Vertex, ElementKind::Edge, ElementKind::Face}) {
        if (g.labelCount(kind) == 0) {
            continue;
        }
        const auto states = kind == ElementKind::Vertex ? g.vertexStates()
                            : kind == ElementKind::Edge ? g.edgeStates()
                                                        : g.faceStates();
        for (Slot slot = 0; slot < states.size(); ++slot) {
            const std::string_view text = g.label(kind, slot);
            if (text.empty() || !shown(states[slot])) {
                continue;
            }
            const glm::dvec3 local = labelAnchor(g, kind, slot, content.cycle);
            const ScreenPoint s =
                content.projection.project(local * p.worldScale + p.worldPosition);
            if (!s.inFront || content.occluders.covers(s.px, s.z)) {
                continue;
            }
            const bool vertex = kind == ElementKind::Vertex;
            const glm::dvec2 offset = vertex ? glm::dvec2(ElementLabels::kVertexOffsetPx.x,
                                                          -ElementLabels::kVertexOffsetPx.y) *
                                                   content.scale
                                             : glm::dvec2(0.0);
            content.labels.push_back({s.px + offset, 16.0 * content.scale, !vertex,
                                      ElementLabels::kColor, std::string(text)});
        }
    }
}

// Collects the world's text entities that no opaque face covers.
void collectTextLabels(SvgContent& content, const World& world) {
    for (const auto& [key, text] : world.texts()) {
        const TextProperties& t = text->properties();
        if (!t.visible || t.size <= 0.0f || t.text.empty()) {
            continue;
        }
        const ScreenPoint s = content.projection.project(t.worldPosition);
        const double fontPx = t.size * content.projection.pixelsPerUnit(t.worldPosition);
        if (!s.inFront || fontPx < 0.5 || content.occluders.covers(s.px, s.z)) {
            continue;
        }
        content.labels.push_back({s.px, fontPx, false, t.color, t.text});
    }
}

// The document's head: its size, the background and sphere gradients, the background.
void writeDocumentHead(std::string& out, const SvgView& view) {
    const int w = view.sizePx.x, h = view.sizePx.y;
    out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    put(out,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" "
        "viewBox=\"0 0 %d %d\">\n",
        w, h, w, h);
    out +=
        "<title>Nubuck view</title>\n<defs><linearGradient id=\"background\" x1=\"0\" "
        "y1=\"0\" x2=\"0\" y2=\"1\"><stop offset=\"0\" stop-color=\"" +
        hex(view.background.top) + "\"/><stop offset=\"1\" stop-color=\"" +
        hex(view.background.bottom) +
        "\"/></linearGradient><radialGradient id=\"sphere\" cx=\"0.5\" cy=\"0.5\" r=\"0.5\" "
        "fx=\"0.35\" fy=\"0.3\"><stop offset=\"0\" stop-color=\"#ffffff\" "
        "stop-opacity=\"0.55\"/><stop offset=\"0.45\" stop-color=\"#ffffff\" "
        "stop-opacity=\"0\"/><stop offset=\"1\" stop-color=\"#000000\" "
        "stop-opacity=\"0.35\"/></radialGradient></defs>\n";
    put(out, "<rect width=\"%d\" height=\"%d\" fill=\"url(#background)\"/>\n", w, h);
}

// The faces, in the order they were sorted (back to front).
void writeFaces(std::string& out, const SvgContent& content) {
    // A thin outline in the fill's colour closes the hairline gaps renderers leave between
    // neighbouring polygons.
    out += "<g id=\"faces\" stroke-linejoin=\"round\">\n";
    for (const FaceItem& face : content.faces) {
        out += "<polygon points=\"";
        for (std::uint32_t k = 0; k < face.count; ++k) {
            const glm::dvec2& c = content.cornerPx[face.first + k];
            put(out, k == 0 ? "%.2f,%.2f" : " %.2f,%.2f", c.x, c.y);
        }
        const std::string color = hex(face.rgb);
        out += "\" fill=\"" + color + "\"";
        if (face.alpha < 1.0f) {
            put(out, " fill-opacity=\"%.3f\"", face.alpha);
        } else {
            out += " stroke=\"" + color + "\" stroke-width=\"0.5\"";
        }
        out += "/>\n";
    }
    out += "</g>\n";
}

void writeLabels(std::string& out, const SvgContent& content) {
    put(out,
        "<g id=\"labels\" font-family=\"DejaVu Sans, sans-serif\" stroke=\"%s\" "
        "stroke-width=\"%.1f\" stroke-linejoin=\"round\" paint-order=\"stroke\">\n",
        hex(ElementLabels::kHaloColor).c_str(), 3.0 * content.scale);
    for (const Label& label : content.labels) {
        put(out, "<text x=\"%.2f\" y=\"%.2f\" font-size=\"%.1f\"", label.px.x, label.px.y,
            label.fontPx);
        out += " fill=\"" + hex(glm::vec3(label.color)) + "\"";
        if (label.centred) {
            out += " text-anchor=\"middle\" dominant-baseline=\"central\"";
        } else {
            out += " dominant-baseline=\"central\"";
        }
        out += ">";
        putEscaped(out, label.text);
        out += "</text>\n";
    }
    out += "</g>\n";
}

// The whole document from what was collected; sorts the faces back to front first.
std::string writeDocument(SvgContent& content, const SvgView& view) {
    std::stable_sort(content.faces.begin(), content.faces.end(),
                     [](const FaceItem& a, const FaceItem& b) { return a.depth > b.depth; });
    std::string out;
    out.reserve(256 + content.faces.size() * 96 + content.edgesOut.size() +
                content.hiddenOut.size() + content.verticesOut.size());
    writeDocumentHead(out, view);
    writeFaces(out, content);
    if (!content.hiddenOut.empty()) {
        put(out,
            "<g id=\"hidden-lines\" stroke-linecap=\"butt\" stroke-dasharray=\"%.1f %.1f\" "
            "opacity=\"0.55\">\n",
            5.0 * content.scale, 4.0 * content.scale);
        out += content.hiddenOut + "</g>\n";
    }
    out += "<g id=\"edges\" stroke-linecap=\"round\">\n" + content.edgesOut + "</g>\n";
    out += "<g id=\"vertices\">\n" + content.verticesOut + "</g>\n";
    writeLabels(out, content);
    out += "</svg>\n";
    return out;
}

}  // namespace

std::string exportSvg(const World& world, const SvgView& view, std::string& error) {
    if (const std::size_t n = shownElements(world); n > kSvgMaxElements) {
        error = "the view shows " + std::to_string(n) + " faces, edges and vertices; an SVG " +
                "export takes at most " + std::to_string(kSvgMaxElements);
        return {};
    }
    SvgContent content(view);
    for (const auto& [key, mesh] : world.meshes()) {
        if (!mesh->properties().visible) {
            continue;
        }
        const std::vector<ScreenPoint>& points = projectVertices(content, *mesh);
        if (mesh->properties().renderMode & kRenderFaces &&
            !collectFaces(content, *mesh, points, view, error)) {
            return {};
        }
    }
    // Every opaque face is known now: edges, vertices and labels are cut against them.
    std::size_t visibleIndex = 0;
    for (const auto& [key, mesh] : world.meshes()) {
        const MeshProperties& p = mesh->properties();
        if (!p.visible) {
            continue;
        }
        const std::vector<ScreenPoint>& points = content.projected[visibleIndex++];
        const MeshPixels pixels{content, p.elementStyle == ElementStyle::Impostors};
        const render::ReadableElements readable = readableIn(*mesh, view);
        if (p.renderMode & kRenderEdges && readable.edges) {
            writeEdges(content, *mesh, points, pixels);
        }
        if (p.renderMode & kRenderVertices && readable.vertices) {
            writeVertices(content, *mesh, points, pixels, readable.vertexScale);
        }
        if (p.renderMode != 0) {
            collectElementLabels(content, *mesh);
        }
    }
    collectTextLabels(content, world);
    return writeDocument(content, view);
}

}  // namespace nb::viewer::scene
