// The transform gizmo in the window, against the real operator host: it shows at the
// selected vertices of a Platonic Solid cube in edit mode only, and a left drag on its y
// handle moves the vertex along y alone (Ctrl snapping it to 0.1 units), while a left drag
// beside the handles turns the camera and moves nothing. 2 switches it to scale: G, X, 3,
// Enter makes an edge three times as long, exactly.
#include "operator_host_rig.h"
#include "view_clicks.h"

#include "viewer/ui/render_view.h"

#include "viewer/core/viewer_core.h"
#include "viewer/tools/transform_gizmo.h"
#include "viewer/ui/placement_fields.h"

#include <QLineEdit>
#include <QMouseEvent>
#include <QStatusBar>

#include <glm/geometric.hpp>

#include <cmath>

using nb::viewer::MeshGraph;
using nb::viewer::MeshKey;
using nb::viewer::VertexId;
using nb::viewer::testing::pressInActiveWindow;
using nb::viewer::testing::rightClickVertex;
using nb::viewer::tools::TransformGizmo;

class TransformGizmoGuiTest : public QObject {
    Q_OBJECT

private slots:
    void init() {
        const std::string error = _rig.start();
        QVERIFY2(error.empty(), error.c_str());
        const std::optional<MeshKey> cube = _rig.makeCube();
        QVERIFY2(cube.has_value(), "Ctrl+Shift+P made no cube");
        _cube = *cube;
    }

    void cleanup() { _rig.stop(); }

    void yHandleMovesTheSelectedVertexAlongY() {
        nb::viewer::ui::MainWindow& window = _rig.mainWindow();
        nb::viewer::ui::RenderView* view = _rig.view();
        const MeshKey cube = _cube;
        const MeshGraph& graph = _rig.world().mesh(cube)->graph();
        VertexId corner{};
        for (nb::viewer::Slot s = 0; s < graph.vertexSlotCount(); ++s) {
            if (nb::viewer::testing::pickable(window, cube, VertexId{graph.vertexIds()[s]})) {
                corner = VertexId{graph.vertexIds()[s]};
                break;
            }
        }
        rightClickVertex(window, cube, corner);  // selects the cube
        QVERIFY(_rig.world().isSelected(nb::viewer::EntityKey::mesh(cube)));
        QVERIFY2(!view->gizmoPlacement(), "no gizmo in object mode");
        QVERIFY(pressInActiveWindow(&window, view, Qt::Key_Tab, {},
                                    [&] { return window.editModeAction()->isChecked(); }));
        rightClickVertex(window, cube, corner);
        const auto placement = view->gizmoPlacement();
        QVERIFY2(placement.has_value(), "the gizmo shows at the selected vertex");
        const glm::dvec3 start = graph.position(graph.vertexSlot(corner));
        QCOMPARE(placement->originWorld, start);

        // Grasp the y handle two thirds along it and pull 40 pixels further along it.
        const nb::viewer::tools::PickView pick = view->pickView();
        const auto originPx = nb::viewer::input::projectToPixel(
            pick.clipFromWorld, glm::vec3(placement->originWorld), pick.viewportPx);
        const auto tipPx = TransformGizmo::tipPx(pick, *placement, 1);
        QVERIFY(originPx && tipPx);
        const glm::vec2 from = glm::vec2(originPx->x, originPx->y);
        const glm::vec2 along = glm::normalize(*tipPx - from);
        const glm::vec2 grasp = from + (*tipPx - from) * 0.66f;
        const glm::vec2 pulled = grasp + along * 40.0f;
        QCOMPARE(TransformGizmo::handleAt(pick, *placement, grasp), std::optional<int>(1));
        const qreal ratio = view->devicePixelRatioF();
        auto widgetPoint = [&](glm::vec2 px) {
            return QPoint(int(px.x / ratio), int(px.y / ratio));
        };
        QTest::mousePress(view, Qt::LeftButton, {}, widgetPoint(grasp));
        QVERIFY(view->grabbing());
        moveWithLeftHeld(widgetPoint(pulled), Qt::ControlModifier);
        QTest::mouseRelease(view, Qt::LeftButton, {}, widgetPoint(pulled));
        QVERIFY(!view->grabbing());
        const glm::dvec3 moved = graph.position(graph.vertexSlot(corner));
        QCOMPARE(moved.x, start.x);
        QCOMPARE(moved.z, start.z);
        QVERIFY2(moved.y > start.y + 0.05, qPrintable(QString::number(moved.y - start.y)));
        // Ctrl snapped the move to a multiple of 0.1.
        const double steps = (moved.y - start.y) / 0.1;
        QVERIFY2(std::abs(steps - std::round(steps)) < 1e-9, qPrintable(QString::number(steps)));

        // Beside the handles a left drag turns the camera; the vertex stays.
        // A point 60 pixels from the origin that no handle covers.
        const auto placed = view->gizmoPlacement();
        QVERIFY(placed.has_value());
        std::optional<glm::vec2> free;
        for (int step = 0; step < 16 && !free; ++step) {
            const float angle = float(step) * 0.3927f;
            const glm::vec2 p = from + 60.0f * glm::vec2(std::cos(angle), std::sin(angle));
            if (!TransformGizmo::handleAt(view->pickView(), *placed, p)) {
                free = p;
            }
        }
        QVERIFY(free.has_value());
        const glm::vec2 beside = *free;
        QTest::mousePress(view, Qt::LeftButton, {}, widgetPoint(beside));
        QVERIFY(!view->grabbing());
        moveWithLeftHeld(widgetPoint(beside + glm::vec2(30.0f, 0.0f)), {});
        QTest::mouseRelease(view, Qt::LeftButton, {}, widgetPoint(beside + glm::vec2(30.0f, 0.0f)));
        QCOMPARE(graph.position(graph.vertexSlot(corner)), moved);
    }

    void twoScalesTheSelectionByKeyboardExactly() {
        nb::viewer::ui::MainWindow& window = _rig.mainWindow();
        nb::viewer::ui::RenderView* view = _rig.view();
        const MeshGraph& graph = _rig.world().mesh(_cube)->graph();
        const auto edge = selectEdgeAlongX();
        QVERIFY2(edge.has_value(), "no clickable edge along x");
        const double a0 = graph.position(graph.vertexSlot(edge->first)).x;
        const double b0 = graph.position(graph.vertexSlot(edge->second)).x;

        // 2: scale mode; G, X, 3, Enter: the edge three times as long about its centre.
        QVERIFY(pressInActiveWindow(&window, view, Qt::Key_2, {}, [&] {
            return window.statusBar()->currentMessage().startsWith("Gizmo: scale");
        }));
        QVERIFY(
            pressInActiveWindow(&window, view, Qt::Key_G, {}, [&] { return view->grabbing(); }));
        QVERIFY(pressInActiveWindow(&window, view, Qt::Key_X, {}, [&] {
            return window.statusBar()->currentMessage().startsWith("Scale x");
        }));
        QVERIFY(pressInActiveWindow(&window, view, Qt::Key_3, {}, [&] {
            return window.statusBar()->currentMessage().startsWith("Scale x: 3");
        }));
        QVERIFY(pressInActiveWindow(&window, view, Qt::Key_Return, {},
                                    [&] { return !view->grabbing(); }));
        const double center = (a0 + b0) / 2.0;
        QCOMPARE(graph.position(graph.vertexSlot(edge->first)).x, center + 3.0 * (a0 - center));
        QCOMPARE(graph.position(graph.vertexSlot(edge->second)).x, center + 3.0 * (b0 - center));
        const std::string exactA(graph.exact(graph.vertexSlot(edge->first)));
        QCOMPARE(QString::fromStdString(exactA).split('\n').front(),
                 QString::number(int(center + 3.0 * (a0 - center))));
    }

    void threeRotatesTheSelectionByKeyboardExactly() {
        nb::viewer::ui::MainWindow& window = _rig.mainWindow();
        nb::viewer::ui::RenderView* view = _rig.view();
        const MeshGraph& graph = _rig.world().mesh(_cube)->graph();
        const auto edge = selectEdgeAlongX();
        QVERIFY2(edge.has_value(), "no clickable edge along x");
        const glm::dvec3 a0 = graph.position(graph.vertexSlot(edge->first));
        const glm::dvec3 b0 = graph.position(graph.vertexSlot(edge->second));

        // 3: rotate mode, the gizmo's tips become rings; G, Z, 9, 0, Enter: a quarter turn
        // about z through the edge's centre turns it from x to y.
        QVERIFY(pressInActiveWindow(&window, view, Qt::Key_3, {}, [&] {
            return window.statusBar()->currentMessage().startsWith("Gizmo: rotate");
        }));
        QVERIFY(view->gizmoTips() == nb::viewer::render::GizmoTips::Rings);
        QVERIFY(
            pressInActiveWindow(&window, view, Qt::Key_G, {}, [&] { return view->grabbing(); }));
        QVERIFY(pressInActiveWindow(&window, view, Qt::Key_Z, {}, [&] {
            return window.statusBar()->currentMessage().startsWith("Rotate z");
        }));
        QVERIFY(pressInActiveWindow(&window, view, Qt::Key_9, {}, [&] {
            return window.statusBar()->currentMessage().startsWith("Rotate z: 9");
        }));
        QVERIFY(pressInActiveWindow(&window, view, Qt::Key_0, {}, [&] {
            return window.statusBar()->currentMessage().startsWith("Rotate z: 90");
        }));
        QVERIFY(pressInActiveWindow(&window, view, Qt::Key_Return, {},
                                    [&] { return !view->grabbing(); }));
        const glm::dvec3 center = (a0 + b0) / 2.0;
        const glm::dvec3 a1 = graph.position(graph.vertexSlot(edge->first));
        const glm::dvec3 b1 = graph.position(graph.vertexSlot(edge->second));
        // (x, y) - c turns to (-(y - c.y), x - c.x) + c.
        QCOMPARE(a1.x, center.x - (a0.y - center.y));
        QCOMPARE(a1.y, center.y + (a0.x - center.x));
        QCOMPARE(b1.y, center.y + (b0.x - center.x));
        QCOMPARE(a1.z, a0.z);
        QVERIFY(!QString::fromStdString(std::string(graph.exact(graph.vertexSlot(edge->first))))
                     .isEmpty());
        // 1: back to translate, square tips.
        QVERIFY(pressInActiveWindow(&window, view, Qt::Key_1, {}, [&] {
            return window.statusBar()->currentMessage().startsWith("Gizmo: translate");
        }));
        QVERIFY(view->gizmoTips() == nb::viewer::render::GizmoTips::Squares);
    }

    void inspectorFieldsPlaceTheSelectionsCentreExactly() {
        nb::viewer::ui::MainWindow& window = _rig.mainWindow();
        const MeshGraph& graph = _rig.world().mesh(_cube)->graph();
        auto* fields = window.placementFields();
        QVERIFY(fields != nullptr);
        QVERIFY(!fields->field(0)->isEnabled());  // nothing selected to move
        const auto edge = selectEdgeAlongX();
        QVERIFY2(edge.has_value(), "no clickable edge along x");
        const glm::dvec3 a0 = graph.position(graph.vertexSlot(edge->first));
        const glm::dvec3 b0 = graph.position(graph.vertexSlot(edge->second));
        QTRY_VERIFY(fields->field(1)->isEnabled());
        QVERIFY(!fields->field(1)->text().isEmpty());  // the centre's exact y
        // y = 7/2 typed: both corners lifted so their centre's y is exactly 7/2.
        fields->field(1)->setFocus();
        fields->field(1)->setText(QStringLiteral("7/2"));
        QTest::keyClick(fields->field(1), Qt::Key_Return);
        QCOMPARE(graph.position(graph.vertexSlot(edge->first)).y, 3.5);
        QCOMPARE(graph.position(graph.vertexSlot(edge->second)).y, 3.5);
        QCOMPARE(graph.position(graph.vertexSlot(edge->first)).x, a0.x);
        QCOMPARE(graph.position(graph.vertexSlot(edge->second)).x, b0.x);
        QCOMPARE(QString::fromStdString(std::string(graph.exact(graph.vertexSlot(edge->first))))
                     .split('\n')
                     .at(1),
                 QStringLiteral("7/2"));
        // Not a number: refused in the status bar, nothing moves.
        fields->field(0)->setText(QStringLiteral("left"));
        QTest::keyClick(fields->field(0), Qt::Key_Return);
        QVERIFY2(window.statusBar()->currentMessage().contains("not a number"),
                 qPrintable(window.statusBar()->currentMessage()));
        QCOMPARE(graph.position(graph.vertexSlot(edge->first)).x, a0.x);
    }

private:
    // Selects, in edit mode, two corners of a face edge along x that can both be clicked.
    std::optional<std::pair<VertexId, VertexId>> selectEdgeAlongX() {
        nb::viewer::ui::MainWindow& window = _rig.mainWindow();
        nb::viewer::ui::RenderView* view = _rig.view();
        const MeshKey cube = _cube;
        const MeshGraph& graph = _rig.world().mesh(cube)->graph();
        std::optional<std::pair<VertexId, VertexId>> edge;
        for (const auto& cycle : nb::viewer::testing::faceCycles(graph)) {
            for (std::size_t i = 0; i < cycle.size() && !edge; ++i) {
                const VertexId a = cycle[i], b = cycle[(i + 1) % cycle.size()];
                const glm::dvec3 d =
                    graph.position(graph.vertexSlot(a)) - graph.position(graph.vertexSlot(b));
                if (d.y == 0.0 && d.z == 0.0 && nb::viewer::testing::pickable(window, cube, a) &&
                    nb::viewer::testing::pickable(window, cube, b)) {
                    edge = std::pair{a, b};
                }
            }
        }
        if (!edge) {
            return std::nullopt;
        }
        rightClickVertex(window, cube, edge->first);
        if (!pressInActiveWindow(&window, view, Qt::Key_Tab, {},
                                 [&] { return window.editModeAction()->isChecked(); })) {
            return std::nullopt;
        }
        rightClickVertex(window, cube, edge->first);
        rightClickVertex(window, cube, edge->second, Qt::ShiftModifier);
        return edge;
    }

    // A mouse move with the left button held (QTest's moves carry no button or modifier).
    void moveWithLeftHeld(QPoint to, Qt::KeyboardModifiers modifiers) {
        QWidget* view = _rig.view();
        QMouseEvent move(QEvent::MouseMove, QPointF(to), view->mapToGlobal(QPointF(to)),
                         Qt::NoButton, Qt::LeftButton, modifiers);
        QCoreApplication::sendEvent(view, &move);
    }

    nb::viewer::testing::OperatorHostRig _rig;
    MeshKey _cube{};
};

QTEST_MAIN(TransformGizmoGuiTest)
#include "transform_gizmo_gui_test.moc"
