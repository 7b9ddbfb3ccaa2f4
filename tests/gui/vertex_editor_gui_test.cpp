// The vertex editor with a real client: the vdh_demo sample (a libnbclient program that
// enables a vertex editor on its sites and follows VertexEdited events) runs against the
// real main window. A right-button drag of a site in the render view moves it, and the
// sample's Delaunay triangulation follows: the client got the events and sent its diffs.
#include "window_rig.h"

#include "viewer/ui/render_view.h"

#include "viewer/input/picking.h"

#include <QProcess>

#include <algorithm>

#include <glm/geometric.hpp>

using nb::viewer::Mesh;
using nb::viewer::MeshGraph;
using nb::viewer::MeshKey;
using nb::viewer::Slot;

namespace {

// Whether a live vertex of `graph` lies at (x, y).
bool hasVertexAt(const MeshGraph& graph, double x, double y) {
    const std::vector<glm::dvec3> live = nb::viewer::testing::livePositions(graph);
    return std::any_of(live.begin(), live.end(), [&](const glm::dvec3& p) {
        return std::abs(p.x - x) < 1e-9 && std::abs(p.y - y) < 1e-9;
    });
}

}  // namespace

class VertexEditorGuiTest : public QObject {
    Q_OBJECT

private slots:
    void init() {
        const std::string error = _rig.start();
        QVERIFY2(error.empty(), error.c_str());
    }

    void cleanup() {
        if (_demo.state() != QProcess::NotRunning) {
            _demo.kill();
            _demo.waitForFinished(5000);
        }
        _rig.stop();
    }

    void draggingASiteMovesItAndTheDemoFollows() {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("NUBUCK_VIEWER", QString::fromStdString(_rig.core->endpoint()));
        _demo.setProcessEnvironment(env);
        _demo.setProcessChannelMode(QProcess::ForwardedChannels);
        _demo.start(QStringLiteral(VDH_DEMO_PROGRAM), {"--sites", "12", "--seed", "3"});
        QVERIFY(_demo.waitForStarted(10000));
        const auto& world = _rig.core->world();
        QTRY_COMPARE_WITH_TIMEOUT(_rig.core->vertexEditors().size(), std::size_t(1), 20000);
        const MeshKey sites = _rig.core->vertexEditors().front().mesh;
        const Mesh* delaunay = nullptr;
        auto ready = [&] {
            for (const auto& [key, mesh] : world.meshes()) {
                if (mesh->properties().name == "Delaunay triangulation" &&
                    mesh->graph().edgeCount() > 0) {
                    delaunay = mesh.get();
                }
            }
            return delaunay != nullptr && world.mesh(sites)->graph().vertexCount() == 12;
        };
        QTRY_VERIFY_WITH_TIMEOUT(ready(), 20000);

        // Looking down on the xy-plane, the lifted hull in front of the sites.
        nb::viewer::CameraState top;
        top.eye = {0, 0, 6};
        top.target = {0, 0, 0};
        top.up = {0, 1, 0};
        top.orthographic = true;
        QCOMPARE(_rig.window->setCamera(top, false), std::string());
        nb::viewer::ui::RenderView* view = _rig.window->renderView();
        const MeshGraph& sitesGraph = world.mesh(sites)->graph();
        const Slot slot = sitesGraph.vertexSlot({0});
        const glm::dvec3 start = sitesGraph.position(slot);
        const nb::viewer::tools::PickView pick = view->pickView();
        const auto px = nb::viewer::input::projectToPixel(pick.clipFromWorld, glm::vec3(start),
                                                          pick.viewportPx);
        QVERIFY(px.has_value());
        const qreal ratio = view->devicePixelRatioF();
        const QPoint from(int(px->x / ratio), int(px->y / ratio));
        const QPoint to = from + QPoint(30, -20);
        QTest::mousePress(view, Qt::RightButton, {}, from);
        for (int step = 1; step <= 6; ++step) {
            const QPointF at = QPointF(from) + QPointF(to - from) * (step / 6.0);
            QMouseEvent move(QEvent::MouseMove, at, view->mapToGlobal(at), Qt::NoButton,
                             Qt::RightButton, Qt::NoModifier);
            QApplication::sendEvent(view, &move);
            QTest::qWait(20);
        }
        QTest::mouseRelease(view, Qt::RightButton, {}, to);

        // The site moved right and up in the plane z = 0 (the editor's axes are x and y),
        // and the demo's triangulation follows it. The client's diffs for earlier drag
        // steps may still arrive after the release, each putting the site back where that
        // step had it, with the triangulation to match: wait for the whole way.
        auto movedFar = [&] {
            const glm::dvec3 p = sitesGraph.position(slot);
            return p.x > start.x + 0.05 && p.y > start.y + 0.05;
        };
        auto settled = [&] {
            const glm::dvec3 p = sitesGraph.position(slot);
            return hasVertexAt(delaunay->graph(), p.x, p.y) &&
                   !hasVertexAt(delaunay->graph(), start.x, start.y);
        };
        QTRY_VERIFY_WITH_TIMEOUT(movedFar() && settled(), 20000);
        const glm::dvec3 moved = sitesGraph.position(slot);
        QVERIFY2(
            moved.x > start.x + 0.05 && moved.y > start.y + 0.05,
            qPrintable(
                QString("%1 %2 -> %3 %4").arg(start.x).arg(start.y).arg(moved.x).arg(moved.y)));
        QCOMPARE(moved.z, 0.0);
    }

private:
    nb::viewer::testing::WindowRig _rig;
    QProcess _demo;
};

QTEST_MAIN(VertexEditorGuiTest)
#include "vertex_editor_gui_test.moc"
