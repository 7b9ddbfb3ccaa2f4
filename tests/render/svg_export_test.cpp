// The SVG export over a real world: what is drawn, in which order, what hidden-line
// removal leaves out, and that the document is well-formed XML. No GL.
#include "viewer/scene/svg_export.h"

#include "diff_builder.h"
#include "viewer/input/camera.h"

#include <QString>
#include <QXmlStreamReader>

#include <gtest/gtest.h>

#include <map>
#include <vector>

namespace nb::viewer::scene {
namespace {

using test::DiffBuilder;

// One element of the document: its name, attributes and text, in document order, with
// the id of the group it is in.
struct Element {
    QString name;
    QString group;
    std::map<QString, QString> attributes;
    QString text;
};

std::vector<Element> parse(const std::string& svg) {
    QXmlStreamReader xml(QString::fromStdString(svg));
    std::vector<Element> elements;
    QString group;
    while (!xml.atEnd()) {
        xml.readNext();
        if (xml.isStartElement()) {
            Element e{xml.name().toString(), group, {}, {}};
            for (const auto& a : xml.attributes()) {
                e.attributes[a.name().toString()] = a.value().toString();
            }
            if (e.name == QLatin1String("g")) {
                group = e.attributes[QStringLiteral("id")];
            }
            elements.push_back(std::move(e));
        } else if (xml.isCharacters() && !elements.empty()) {
            elements.back().text += xml.text();
        } else if (xml.isEndElement() && xml.name() == QLatin1String("g")) {
            group.clear();
        }
    }
    EXPECT_FALSE(xml.hasError()) << xml.errorString().toStdString();
    return elements;
}

int count(const std::vector<Element>& elements, const char* name, const char* group) {
    int n = 0;
    for (const Element& e : elements) {
        n += e.name == QLatin1String(name) && e.group == QLatin1String(group);
    }
    return n;
}

const ClientInstance kClient{1};

void addCube(World& world, std::uint32_t mesh, bool hiddenLines) {
    MeshPropertiesUpdate props;
    props.hiddenLines = hiddenLines;
    ASSERT_FALSE(world.createMesh({kClient, mesh}, props));
    DiffBuilder d;
    const double p[8][3] = {{-0.5, -0.5, -0.5}, {0.5, -0.5, -0.5}, {0.5, 0.5, -0.5},
                            {-0.5, 0.5, -0.5},  {-0.5, -0.5, 0.5}, {0.5, -0.5, 0.5},
                            {0.5, 0.5, 0.5},    {-0.5, 0.5, 0.5}};
    for (std::uint32_t v = 0; v < 8; ++v) {
        d.vertex(v, p[v][0], p[v][1], p[v][2]);
    }
    // Counter-clockwise seen from outside.
    d.face(0, {0, 3, 2, 1});
    d.face(1, {4, 5, 6, 7});
    d.face(2, {0, 1, 5, 4});
    d.face(3, {2, 3, 7, 6});
    d.face(4, {1, 2, 6, 5});
    d.face(5, {0, 4, 7, 3});
    d.firstImplicitEdgeId = 0;
    ASSERT_FALSE(world.applyGraphDiff({kClient, mesh}, d.view()));
}

SvgView viewFrom(const glm::vec3& eye) {
    input::Camera camera;
    camera.setLookAt(eye, glm::vec3(0.0f), glm::vec3(0, 1, 0));
    SvgView view;
    view.sizePx = {640, 480};
    view.viewFromWorld = camera.viewFromWorld();
    view.clipFromView = camera.clipFromView(640.0f / 480.0f);
    return view;
}

TEST(SvgExportTest, ACubeSeenFromACornerShowsThreeFacesNineEdgesAndSevenVertices) {
    World world;
    world.clientConnected(kClient, "test");
    addCube(world, 1, false);
    std::string error;
    const std::string svg = exportSvg(world, viewFrom({2.0f, 1.5f, 3.0f}), error);
    ASSERT_TRUE(error.empty()) << error;
    const auto elements = parse(svg);
    ASSERT_FALSE(elements.empty());
    EXPECT_EQ(elements.front().name, QLatin1String("svg"));
    EXPECT_EQ(elements.front().attributes.at(QStringLiteral("width")), QLatin1String("640"));
    // The back faces of the closed cube are left out; the three in front are lit apart.
    EXPECT_EQ(count(elements, "polygon", "faces"), 3);
    std::map<QString, int> fills;
    for (const Element& e : elements) {
        if (e.name == QLatin1String("polygon")) {
            ++fills[e.attributes.at(QStringLiteral("fill"))];
        }
    }
    EXPECT_EQ(fills.size(), 3u);
    // The corner away from the eye and its three edges are behind the faces.
    EXPECT_EQ(count(elements, "line", "edges"), 9);
    EXPECT_EQ(count(elements, "circle", "vertices"), 7);
    EXPECT_EQ(count(elements, "line", "hidden-lines"), 0);
}

TEST(SvgExportTest, HiddenLinesAreDrawnDashedWhenTheMeshAsksForThem) {
    World world;
    world.clientConnected(kClient, "test");
    addCube(world, 1, true);
    std::string error;
    const auto elements = parse(exportSvg(world, viewFrom({2.0f, 1.5f, 3.0f}), error));
    EXPECT_EQ(count(elements, "line", "edges"), 9);
    EXPECT_EQ(count(elements, "line", "hidden-lines"), 3);
    bool dashed = false;
    for (const Element& e : elements) {
        if (e.name == QLatin1String("g") &&
            e.attributes.at(QStringLiteral("id")) == QLatin1String("hidden-lines")) {
            dashed = e.attributes.count(QStringLiteral("stroke-dasharray")) > 0;
        }
    }
    EXPECT_TRUE(dashed);
}

TEST(SvgExportTest, ImpostorSizesAreWorldUnits) {
    World world;
    world.clientConnected(kClient, "test");
    addCube(world, 1, false);
    MeshPropertiesUpdate style;
    style.elementStyle = ElementStyle::Impostors;
    style.defaultVertexSize = 0.2f;  // a fifth of the cube's side
    ASSERT_FALSE(world.setMeshProperties({kClient, 1}, style));
    std::string error;
    const auto elements = parse(exportSvg(world, viewFrom({0.0f, 0.0f, 4.0f}), error));
    // Seen head-on the front square is some 100 px wide: the spheres are ~20 px across.
    double side = 0.0;
    for (const Element& e : elements) {
        if (e.name == QLatin1String("polygon")) {
            double minX = 1e9, maxX = -1e9;
            for (const QString& pair : e.attributes.at(QStringLiteral("points")).split(' ')) {
                const double x = pair.section(',', 0, 0).toDouble();
                minX = std::min(minX, x);
                maxX = std::max(maxX, x);
            }
            side = std::max(side, maxX - minX);
        }
    }
    ASSERT_GT(side, 50.0);
    int spheres = 0;
    for (const Element& e : elements) {
        if (e.name == QLatin1String("circle") && e.group == QLatin1String("vertices") &&
            e.attributes.at(QStringLiteral("fill")) == QLatin1String("url(#sphere)")) {
            ++spheres;
            const double diameter = 2.0 * e.attributes.at(QStringLiteral("r")).toDouble();
            // The front corners are nearer than the face's centre, the back ones farther.
            EXPECT_GT(diameter, 0.15 * side);
            EXPECT_LT(diameter, 0.3 * side);
        }
    }
    EXPECT_EQ(spheres, 4);  // the back corners are behind the front face
}

TEST(SvgExportTest, NearerFacesArePaintedLaterAndHideWhatIsBehindThem) {
    World world;
    world.clientConnected(kClient, "test");
    // Two squares facing the eye on the z axis, the red one nearer; a labelled vertex
    // behind the red one and one in front of it.
    MeshPropertiesUpdate props;
    props.renderMode = kRenderFaces | kRenderVertices;
    ASSERT_FALSE(world.createMesh({kClient, 1}, props));
    DiffBuilder d;
    d.vertex(0, -1, -1, -1);
    d.vertex(1, 1, -1, -1);
    d.vertex(2, 1, 1, -1);
    d.vertex(3, -1, 1, -1);
    d.vertex(4, -0.5, -0.5, 0.5);
    d.vertex(5, 0.5, -0.5, 0.5);
    d.vertex(6, 0.5, 0.5, 0.5);
    d.vertex(7, -0.5, 0.5, 0.5);
    d.vertex(8, 0.1, 0.1, 0);    // between the squares: hidden
    d.vertex(9, 0.1, 0.1, 1.0);  // in front of both
    d.face(0, {0, 1, 2, 3});
    d.face(1, {4, 5, 6, 7});
    d.colors.push_back({ElementKind::Face, {0, 1}, {0x0000FFFFu, 0xFF0000FFu}});
    d.labels.push_back({ElementKind::Vertex, {8, 9}, {"hidden", "<a&b>"}});
    d.firstImplicitEdgeId = 0;
    ASSERT_FALSE(world.applyGraphDiff({kClient, 1}, d.view()));
    SvgView view = viewFrom({0.0f, 0.0f, 5.0f});
    TextPropertiesUpdate text;
    text.text = "title";
    text.worldPosition = glm::dvec3(0.0, 1.5, 0.0);
    text.size = 0.2f;
    ASSERT_FALSE(world.createText({kClient, 2}, text));
    std::string error;
    const auto elements = parse(exportSvg(world, view, error));
    ASSERT_TRUE(error.empty()) << error;
    std::vector<QString> fills;
    std::vector<QString> texts;
    for (const Element& e : elements) {
        if (e.name == QLatin1String("polygon")) {
            fills.push_back(e.attributes.at(QStringLiteral("fill")));
        } else if (e.name == QLatin1String("text")) {
            texts.push_back(e.text.trimmed());
        }
    }
    ASSERT_EQ(fills.size(), 2u);
    // The red one is nearer: it comes second.
    EXPECT_GT(fills[1].mid(1, 2).toInt(nullptr, 16), 0);
    EXPECT_EQ(fills[1].mid(5, 2).toInt(nullptr, 16), 0);
    EXPECT_GT(fills[0].mid(5, 2).toInt(nullptr, 16), 0);
    // All but the one between the squares: the blue corners stick out around the red one.
    EXPECT_EQ(count(elements, "circle", "vertices"), 9);
    ASSERT_EQ(texts.size(), 2u);
    EXPECT_EQ(texts[0], QLatin1String("<a&b>"));
    EXPECT_EQ(texts[1], QLatin1String("title"));
}

TEST(SvgExportTest, WhatReachesBehindTheEyeIsLeftOutAndTheRestDrawn) {
    World world;
    world.clientConnected(kClient, "test");
    MeshPropertiesUpdate props;
    ASSERT_FALSE(world.createMesh({kClient, 1}, props));
    DiffBuilder d;
    d.vertex(0, -1, -1, 0);
    d.vertex(1, 1, -1, 0);
    d.vertex(2, 0, 1, 0);
    d.vertex(3, -1, -1, 10);     // behind the eye at z = 5
    d.vertex(4, 1, -1, 4.9999);  // just in front of the eye: projects far outside
    d.face(0, {0, 1, 2});
    d.face(1, {0, 1, 3});
    d.face(2, {0, 1, 4});
    d.firstImplicitEdgeId = 0;
    ASSERT_FALSE(world.applyGraphDiff({kClient, 1}, d.view()));
    std::string error;
    const std::string svg = exportSvg(world, viewFrom({0.0f, 0.0f, 5.0f}), error);
    ASSERT_TRUE(error.empty()) << error;
    const auto elements = parse(svg);  // well-formed, with bounded numbers
    EXPECT_EQ(count(elements, "polygon", "faces"), 1);
    EXPECT_LT(svg.size(), 20000u);
}

TEST(SvgExportTest, HiddenMeshesDrawNothingAndHugeViewsAreRefused) {
    World world;
    world.clientConnected(kClient, "test");
    addCube(world, 1, false);
    MeshPropertiesUpdate hide;
    hide.visible = false;
    ASSERT_FALSE(world.setMeshProperties({kClient, 1}, hide));
    std::string error;
    auto elements = parse(exportSvg(world, viewFrom({2.0f, 1.5f, 3.0f}), error));
    EXPECT_EQ(count(elements, "polygon", "faces"), 0);
    EXPECT_EQ(count(elements, "line", "edges"), 0);

    MeshPropertiesUpdate points;
    points.renderMode = kRenderVertices;
    ASSERT_FALSE(world.createMesh({kClient, 2}, points));
    DiffBuilder d;
    for (std::uint32_t v = 0; v <= kSvgMaxElements; ++v) {
        d.vertex(v, double(v % 1000) / 1000.0, double(v / 1000) / 1000.0, 0.0);
    }
    ASSERT_FALSE(world.applyGraphDiff({kClient, 2}, d.view()));
    const std::string svg = exportSvg(world, viewFrom({0.0f, 0.0f, 3.0f}), error);
    EXPECT_TRUE(svg.empty());
    EXPECT_NE(error.find("at most"), std::string::npos) << error;
}

}  // namespace
}  // namespace nb::viewer::scene
