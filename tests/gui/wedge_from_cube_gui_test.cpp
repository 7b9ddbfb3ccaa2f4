// The thesis' second example, building its input in the viewer (section 3.2): O'Rourke's
// wedge made from a Platonic Solid cube by mouse and keyboard alone, against the real
// operator host. Ctrl+Shift+P makes the cube, a right click selects it, Tab enters edit
// mode, right click and Shift + right click pick two vertex pairs that M merges so that one
// face collapses to an edge, and G, Y, 1, Enter moves that edge by exactly +1 in y. The
// world's exact coordinates are checked, then the saved .geom file's.
#include "operator_host_rig.h"
#include "view_clicks.h"

#include "viewer/ui/file_dialogs.h"
#include "viewer/ui/file_menu.h"
#include "viewer/ui/render_view.h"

#include "nb/ops/mesh_io.h"
#include "viewer/core/viewer_core.h"

#include <QDir>
#include <QFile>
#include <QStatusBar>

#include <glm/geometric.hpp>

#include <array>
#include <filesystem>
#include <map>
#include <set>
#include <string>

using nb::viewer::MeshGraph;
using nb::viewer::MeshKey;
using nb::viewer::Slot;
using nb::viewer::VertexId;
using nb::viewer::testing::pressInActiveWindow;
using nb::viewer::testing::rightClickVertex;

namespace {

using ExactXyz = std::array<std::string, 3>;

// The exact coordinates of every live vertex, by id ("" where a vertex has none).
std::map<std::uint32_t, ExactXyz> exactCoordinates(const MeshGraph& graph) {
    std::map<std::uint32_t, ExactXyz> out;
    for (Slot s = 0; s < graph.vertexSlotCount(); ++s) {
        if (!(graph.vertexStates()[s] & nb::viewer::kStateAlive)) {
            continue;
        }
        const QStringList parts = QString::fromStdString(std::string(graph.exact(s))).split('\n');
        ExactXyz xyz;
        for (int i = 0; i < 3 && i < parts.size(); ++i) {
            xyz[std::size_t(i)] = parts[i].toStdString();
        }
        out[graph.vertexIds()[s]] = xyz;
    }
    return out;
}

std::string plusOne(const std::string& integer) {
    return std::to_string(std::stoll(integer) + 1);
}

}  // namespace

class WedgeFromCubeGuiTest : public QObject {
    Q_OBJECT

private slots:
    void init() {
        QVERIFY(_meshDir.isValid());
        // The operator host saves into the folder it inherits.
        qputenv("NUBUCK_MESH_DIR", _meshDir.path().toLocal8Bit());
        const std::string error = _rig.start();
        QVERIFY2(error.empty(), error.c_str());
    }

    void cleanup() { _rig.stop(); }

    void wedgeFromCubeByMouseAndKeyboard() {
        nb::viewer::ui::MainWindow& window = _rig.mainWindow();
        nb::viewer::ui::RenderView* view = _rig.view();
        const auto& world = _rig.world();

        // Ctrl+Shift+P: Scene > Platonic Solid, a cube by default.
        const std::optional<MeshKey> made = _rig.makeCube();
        QVERIFY2(made.has_value(), "Ctrl+Shift+P made no cube");
        const MeshKey cube = *made;
        const std::map<std::uint32_t, ExactXyz> corners =
            exactCoordinates(world.mesh(cube)->graph());
        for (const auto& [id, xyz] : corners) {
            QVERIFY2(!xyz[0].empty(), "the cube's corners are exact");
        }

        // A right click selects the cube, Tab enters edit mode.
        const VertexId anyCorner{corners.begin()->first};
        rightClickVertex(window, cube, anyCorner);
        QVERIFY(world.isSelected(nb::viewer::EntityKey::mesh(cube)));
        view->setFocus();
        QVERIFY(pressInActiveWindow(&window, view, Qt::Key_Tab, {},
                                    [&] { return window.editModeAction()->isChecked(); }));

        // A face whose four corners can be clicked, a-b-c-d around it: merging d into a
        // and c into b (the thesis' pairs (1,3) and (5,7) of its face 1573) leaves the
        // edge a-b where the face was.
        std::vector<VertexId> face;
        for (const auto& cycle : nb::viewer::testing::faceCycles(world.mesh(cube)->graph())) {
            if (cycle.size() == 4 && std::all_of(cycle.begin(), cycle.end(), [&](VertexId v) {
                    return nb::viewer::testing::pickable(window, cube, v);
                })) {
                face = cycle;
                break;
            }
        }
        QVERIFY2(face.size() == 4, "no face with four clickable corners");
        const VertexId a = face[0], b = face[1], c = face[2], d = face[3];
        mergePair(cube, a, d, 7);
        mergePair(cube, b, c, 6);
        const MeshGraph& wedge = world.mesh(cube)->graph();
        QCOMPARE(wedge.vertexCount(), std::size_t(6));
        QCOMPARE(wedge.edgeCount(), std::size_t(9));
        QCOMPARE(wedge.faceCount(), std::size_t(5));

        // The edge a-b, selected, moved by G, Y, 1, Enter: exactly +1 in y.
        rightClickVertex(window, cube, a);
        rightClickVertex(window, cube, b, Qt::ShiftModifier);
        QCOMPARE(world.selection().vertices.size(), std::size_t(1));
        QCOMPARE(world.selection().vertices[0].vertices, (std::vector<VertexId>{a, b}));
        view->setFocus();
        QVERIFY(
            pressInActiveWindow(&window, view, Qt::Key_G, {}, [&] { return view->grabbing(); }));
        QVERIFY(pressInActiveWindow(&window, view, Qt::Key_Y, {}, [&] {
            return window.statusBar()->currentMessage().startsWith("Move y");
        }));
        QVERIFY(pressInActiveWindow(&window, view, Qt::Key_1, {}, [&] {
            return window.statusBar()->currentMessage().startsWith("Move y: 1");
        }));
        QVERIFY(pressInActiveWindow(&window, view, Qt::Key_Return, {},
                                    [&] { return !view->grabbing(); }));

        std::map<std::uint32_t, ExactXyz> expected;
        for (const auto& [id, xyz] : corners) {
            if (id != c.value && id != d.value) {
                expected[id] = xyz;
            }
        }
        expected[a.value][1] = plusOne(corners.at(a.value)[1]);
        expected[b.value][1] = plusOne(corners.at(b.value)[1]);
        QCOMPARE(exactCoordinates(world.mesh(cube)->graph()), expected);
        const MeshGraph& moved = world.mesh(cube)->graph();
        QCOMPARE(moved.position(moved.vertexSlot(a)).y, std::stod(expected[a.value][1]));
        // The operator host took the move as its own, exactly.
        QTRY_VERIFY_WITH_TIMEOUT(hostLogged("by (0, 1, 0) exactly"), 10000);

        // Saved as .geom: the file has the same exact coordinates.
        const std::filesystem::path saved = saveSelectedAsGeom();
        QVERIFY2(!saved.empty(), "no .geom file was saved");
        const nb::ops::PolyMesh file = nb::ops::readMesh(saved);
        QVERIFY(file.hasExact());
        std::multiset<ExactXyz> inFile, inWorld;
        for (const nb::ops::ExactPoint3& p : file.exact) {
            inFile.insert({p.x, p.y, p.z});
        }
        for (const auto& [id, xyz] : expected) {
            inWorld.insert(xyz);
        }
        QCOMPARE(inFile, inWorld);
        QCOMPARE(file.faces.size(), std::size_t(5));
    }

private:
    // Right click `keep`, Shift + right click `remove`, M: `remove` merges into `keep`.
    void mergePair(MeshKey mesh, VertexId keep, VertexId remove, std::size_t verticesAfter) {
        nb::viewer::ui::MainWindow& window = _rig.mainWindow();
        const auto& world = _rig.world();
        rightClickVertex(window, mesh, keep);
        rightClickVertex(window, mesh, remove, Qt::ShiftModifier);
        QCOMPARE(world.selection().vertices.size(), std::size_t(1));
        QCOMPARE(world.selection().vertices[0].vertices, (std::vector<VertexId>{keep, remove}));
        window.renderView()->setFocus();
        QVERIFY(pressInActiveWindow(&window, window.renderView(), Qt::Key_M, {}, [&] {
            return QTest::qWaitFor(
                [&] { return world.mesh(mesh)->graph().vertexCount() == verticesAfter; }, 5000);
        }));
    }

    // Saves the selected mesh with File > Save As (Ctrl+Shift+S) as wedge.geom in the
    // operator host's mesh folder, in object mode as the thesis does; the save dialog is
    // the test's (it answers what a user would type); returns the file.
    std::filesystem::path saveSelectedAsGeom() {
        nb::viewer::ui::MainWindow& window = _rig.mainWindow();
        nb::viewer::ui::RenderView* view = _rig.view();
        view->setFocus();
        if (!pressInActiveWindow(&window, view, Qt::Key_Tab, {},
                                 [&] { return !window.editModeAction()->isChecked(); })) {
            return {};
        }
        const QString target = QDir(_meshDir.path()).filePath(QStringLiteral("wedge.geom"));
        window.fileMenu()->dialogs().save = [&](QWidget*, const QString&, const QString&,
                                                const QString&) { return target; };
        view->setFocus();
        if (!pressInActiveWindow(
                &window, view, Qt::Key_S, Qt::ControlModifier | Qt::ShiftModifier,
                [&] { return QTest::qWaitFor([&] { return QFile::exists(target); }, 5000); })) {
            return {};
        }
        // Written once the host logs it.
        if (!QTest::qWaitFor([&] { return hostLogged("Saved '"); }, 10000)) {
            return {};
        }
        return target.toStdString();
    }

    bool hostLogged(const std::string& part) const {
        for (const auto& entry : _rig.window.core->log().entries()) {
            if (entry.text.find(part) != std::string::npos) {
                return true;
            }
        }
        return false;
    }

    QTemporaryDir _meshDir;
    nb::viewer::testing::OperatorHostRig _rig;
};

QTEST_MAIN(WedgeFromCubeGuiTest)
#include "wedge_from_cube_gui_test.moc"
