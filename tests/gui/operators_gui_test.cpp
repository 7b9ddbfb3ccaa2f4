// The built-in operators end to end: the real main window and viewer core with the real
// operator host process (nubuck-operators, started and restarted by the viewer's
// OperatorHostProcess), driven like a user: menus, the operator panel's spin box, a right
// click on the points. Random Points follows its count spin box without anything else
// pressed; Convex Hull of the selected points is their closed convex hull with the bare
// CGAL hull's vertex count; a host killed with SIGKILL comes back and its operators work;
// the editing workflow (Tab, vertex picks, M, T, J, X) turns a cube into the thesis's wedge.
#include "window_rig.h"

#include "viewer/ui/operator_panel.h"
#include "viewer/ui/outliner.h"
#include "viewer/ui/render_view.h"

#include "nb/ops/operator_ids.h"
#include "nb/ops/operator_paths.h"
#include "nb/session.h"
#include "viewer/app/operator_host_process.h"
#include "viewer/core/viewer_core.h"
#include "viewer/input/picking.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>

#include <glm/geometric.hpp>

#include <csignal>
#include <map>
#include <set>

#include <signal.h>

using nb::viewer::Mesh;
using nb::viewer::MeshGraph;
using nb::viewer::MeshKey;
using nb::viewer::OperatorMenu;
using nb::viewer::ViewerCore;
using nb::viewer::testing::findAction;
using nb::viewer::testing::livePositions;
using nb::viewer::ui::MainWindow;

class OperatorsGuiTest : public QObject {
    Q_OBJECT

private slots:
    void init() {
        const std::string error = _rig.start();
        QVERIFY2(error.empty(), error.c_str());
        _core = _rig.core.get();
        _window = _rig.window.get();
        _host = std::make_unique<nb::viewer::OperatorHostProcess>(
            *_core, _core->endpoint(), QStringLiteral(NUBUCK_OPERATORS_PROGRAM));
        _host->start();
        QTRY_VERIFY_WITH_TIMEOUT(operatorCount() == nb::ops::kBuiltinOperatorCount, 20000);
    }

    void cleanup() {
        _host.reset();
        _rig.stop();
    }

    void randomPointsFollowTheCountSpinBox() {
        const MeshKey points = invokeRandomPoints();
        const std::uint64_t hash = _core->world().hash();
        QSpinBox* count = countSpinBox();
        const int before = int(_core->world().mesh(points)->graph().vertexCount());
        QCOMPARE(count->value(), before);
        const int wanted = before == 250 ? 260 : 250;
        count->setFocus();
        count->selectAll();
        QTest::keyClicks(count, QString::number(wanted));
        // Nothing else is pressed: the world follows the spin box.
        QTRY_COMPARE_WITH_TIMEOUT(int(_core->world().mesh(points)->graph().vertexCount()), wanted,
                                  10000);
        QVERIFY(_core->world().hash() != hash);
        QCOMPARE(_core->world().meshes().size(), std::size_t(1));
    }

    void convexHullOfTheSelectedPoints() {
        const MeshKey points = invokeRandomPoints();
        // Points in the ball: most are inside, so the hull has fewer vertices than points.
        auto* domain = _window->operatorPanel()->findChild<QComboBox*>(
            QStringLiteral("widget%1").arg(nb::ops::widgets::kPointsDomain));
        QVERIFY(domain != nullptr);
        domain->setCurrentIndex(int(nb::ops::PointDomain::Ball));
        QSpinBox* count = countSpinBox();
        count->setFocus();
        count->selectAll();
        QTest::keyClicks(count, "300");
        QTRY_COMPARE_WITH_TIMEOUT(_core->world().mesh(points)->graph().vertexCount(),
                                  std::size_t(300), 10000);
        selectByRightClick(points);

        QAction* hull = findAction(_window->operatorMenu(OperatorMenu::Object), "Convex Hull");
        QVERIFY(hull != nullptr);
        hull->trigger();
        QTRY_COMPARE_WITH_TIMEOUT(_core->world().meshes().size(), std::size_t(2), 20000);
        MeshKey hullKey{};
        for (const auto& [key, mesh] : _core->world().meshes()) {
            if (key != points) {
                hullKey = key;
            }
        }
        QTRY_VERIFY_WITH_TIMEOUT(_core->world().mesh(hullKey)->graph().faceCount() > 0, 20000);
        const Mesh& mesh = *_core->world().mesh(hullKey);
        const MeshGraph& graph = mesh.graph();
        const std::vector<glm::dvec3> input = livePositions(_core->world().mesh(points)->graph());

        // Closed: every undirected edge of the face cycles is used by exactly two faces.
        std::map<std::pair<nb::viewer::Slot, nb::viewer::Slot>, int> uses;
        std::vector<nb::viewer::Slot> cycle;
        double minExtent = 1e30;
        for (nb::viewer::Slot f = 0; f < graph.faceSlotCount(); ++f) {
            if (!(graph.faceStates()[f] & nb::viewer::kStateAlive)) {
                continue;
            }
            graph.faceCycle(f, cycle);
            QVERIFY(cycle.size() >= 3);
            for (std::size_t i = 0; i < cycle.size(); ++i) {
                const auto a = cycle[i];
                const auto b = cycle[(i + 1) % cycle.size()];
                ++uses[{std::min(a, b), std::max(a, b)}];
            }
            // Convex: every input point lies on the inner side of every face's plane
            // (outward normals, counter-clockwise cycles).
            const glm::dvec3 p0 = graph.position(cycle[0]);
            glm::dvec3 normal(0.0);
            for (std::size_t i = 0; i < cycle.size(); ++i) {
                normal += glm::cross(graph.position(cycle[i]) - p0,
                                     graph.position(cycle[(i + 1) % cycle.size()]) - p0);
            }
            QVERIFY(glm::length(normal) > 0.0);
            normal = glm::normalize(normal);
            for (const glm::dvec3& p : input) {
                const double side = glm::dot(p - p0, normal);
                QVERIFY2(side <= 1e-9, qPrintable(QString::number(side)));
                minExtent = std::min(minExtent, -side);
            }
        }
        for (const auto& [edge, n] : uses) {
            QCOMPARE(n, 2);
        }
        QCOMPARE(uses.size(), graph.edgeCount());
        // Euler characteristic 2, and the bare CGAL hull's vertex count.
        QCOMPARE(long(graph.vertexCount()) - long(graph.edgeCount()) + long(graph.faceCount()), 2L);
        nb::ops::PointSet set;
        for (const glm::dvec3& p : input) {
            set.positions.push_back({p.x, p.y, p.z});
        }
        QCOMPARE(graph.vertexCount(), nb::ops::bareCgalHull(set));
        QVERIFY(graph.vertexCount() < input.size());
        // Every hull vertex is an input point.
        for (nb::viewer::Slot s = 0; s < graph.vertexSlotCount(); ++s) {
            if (!(graph.vertexStates()[s] & nb::viewer::kStateAlive)) {
                continue;
            }
            const glm::dvec3 v = graph.position(s);
            QVERIFY(std::any_of(input.begin(), input.end(),
                                [&](const glm::dvec3& p) { return glm::length(p - v) < 1e-12; }));
        }
    }

    void killedHostComesBackWithItsOperators() {
        const qint64 pid = _host->processId();
        QVERIFY(pid > 0);
        const std::set<std::uint32_t> oldSessions = operatorSessions();
        QCOMPARE(oldSessions.size(), std::size_t(1));
        QCOMPARE(::kill(pid_t(pid), SIGKILL), 0);
        // The viewer restarts the host; the new session registers all its operators and
        // the dead session's operators go when it times out.
        QTRY_VERIFY_WITH_TIMEOUT(_host->starts() == 2 && _host->processId() > 0, 20000);
        QVERIFY(_host->processId() != pid);
        QTRY_VERIFY_WITH_TIMEOUT(
            operatorCount() == nb::ops::kBuiltinOperatorCount && operatorSessions() != oldSessions,
            20000);
        QVERIFY(_window->logWidget() != nullptr);
        // The restarted host's operators work.
        invokeRandomPoints();
    }

    void editingMergesTransformsJoinsAndDeletes() {
        const MeshKey cube = invokeGenerator("Platonic Solid");  // a cube of side 2
        QTRY_COMPARE_WITH_TIMEOUT(_core->world().mesh(cube)->graph().vertexCount(), std::size_t(8),
                                  10000);
        selectByRightClick(cube);
        nb::viewer::ui::RenderView* view = _window->renderView();
        QVERIFY(_window->modeLabel()->text().startsWith("Object mode"));

        // Tab: edit mode. Two vertices of one face edge, picked with right clicks.
        focusRenderView();
        QTest::keyClick(view, Qt::Key_Tab);
        QVERIFY(_window->editModeAction()->isChecked());
        QVERIFY(_window->modeLabel()->text().startsWith("Edit mode"));
        const auto [keep, remove] = pickableEdge(cube);
        QVERIFY(keep != remove);
        const MeshGraph& before = _core->world().mesh(cube)->graph();
        const glm::dvec3 kept = before.position(before.vertexSlot(keep));
        QTest::mouseClick(view, Qt::RightButton, {}, widgetPointOf(cube, keep));
        QTest::mouseClick(view, Qt::RightButton, Qt::ShiftModifier, widgetPointOf(cube, remove));
        const nb::viewer::Selection selection = _core->world().selection();
        QCOMPARE(selection.vertices.size(), std::size_t(1));
        QCOMPARE(selection.vertices[0].vertices, (std::vector<nb::viewer::VertexId>{keep, remove}));
        QVERIFY(_core->world().isSelected(nb::viewer::EntityKey::mesh(cube)));

        // M: the second merges into the first, which stays where it was.
        QTest::keyClick(view, Qt::Key_M);
        QTRY_COMPARE_WITH_TIMEOUT(_core->world().mesh(cube)->graph().vertexCount(), std::size_t(7),
                                  10000);
        const MeshGraph& merged = _core->world().mesh(cube)->graph();
        QCOMPARE(merged.vertexSlot(remove), nb::viewer::kNoSlot);
        QCOMPARE(merged.position(merged.vertexSlot(keep)), kept);
        QCOMPARE(merged.edgeCount(), std::size_t(11));
        QCOMPARE(merged.faceCount(), std::size_t(6));

        // Tab again: object mode, the vertex selection goes, the mesh stays selected. (The
        // view's Tab is a widget shortcut: the merge's panel may have taken the focus.)
        focusView();
        QTest::keyClick(view, Qt::Key_Tab);
        QVERIFY(!_window->editModeAction()->isChecked());
        QVERIFY(_core->world().selection().vertices.empty());
        QVERIFY(_core->world().isSelected(nb::viewer::EntityKey::mesh(cube)));

        // T: the panel moves the mesh live; Apply bakes it into the vertices.
        QTest::keyClick(view, Qt::Key_T);
        // Once the panel shows the cube's transform, the spin boxes are the user's.
        auto* status = panelWidget<QLabel>(nb::ops::widgets::kStatus);
        QVERIFY(status != nullptr);
        QTRY_COMPARE_WITH_TIMEOUT(status->text(), QStringLiteral("1 mesh"), 10000);
        auto* x = panelWidget<QDoubleSpinBox>(nb::ops::widgets::kTranslateX);
        QVERIFY(x != nullptr);
        x->setValue(2.5);
        QTRY_COMPARE_WITH_TIMEOUT(_core->world().mesh(cube)->properties().worldPosition.x, 2.5,
                                  10000);
        auto* apply = panelWidget<QPushButton>(nb::ops::widgets::kApplyTransformation);
        QVERIFY(apply != nullptr);
        apply->click();
        QTRY_COMPARE_WITH_TIMEOUT(_core->world().mesh(cube)->properties().worldPosition.x, 0.0,
                                  10000);
        const MeshGraph& baked = _core->world().mesh(cube)->graph();
        QCOMPARE(baked.position(baked.vertexSlot(keep)).x, kept.x + 2.5);

        // J: a new mesh with the cube's graph; X deletes the selected cube, the copy stays.
        const MeshKey joined = joinSelected(cube);
        QTRY_COMPARE_WITH_TIMEOUT(_core->world().mesh(joined)->graph().vertexCount(),
                                  std::size_t(7), 10000);
        QCOMPARE(_core->world().mesh(joined)->graph().faceCount(), std::size_t(6));
        focusView();
        QTest::keyClick(view, Qt::Key_X);
        QTRY_VERIFY_WITH_TIMEOUT(_core->world().mesh(cube) == nullptr, 10000);
        QVERIFY(_core->world().mesh(joined) != nullptr);
    }

    void anotherClientsMeshIsKeptWithAReasonAndJoinCopiesIt() {
        // An algorithm's mesh, a triangle, owned by its own session. The session connects
        // in the background: the viewer answers on this thread's event loop.
        nb::ConnectOptions options;
        options.endpoint = _core->endpoint();
        options.clientName = "algorithm";
        options.waitForViewer = false;
        std::optional<nb::Session> session(nb::Session::connect(options));
        nb::Graph triangle;
        const nb::VertexId a = triangle.addVertex(nb::Vec3{0, 0, 0});
        const nb::VertexId b = triangle.addVertex(nb::Vec3{1, 0, 0});
        const nb::VertexId c = triangle.addVertex(nb::Vec3{0, 1, 0});
        triangle.addFace({a, b, c});
        session->createMesh(triangle);
        QTRY_COMPARE_WITH_TIMEOUT(_core->world().meshes().size(), std::size_t(1), 10000);
        const MeshKey theirs = _core->world().meshes().begin()->first;
        selectByRightClick(theirs);
        nb::viewer::ui::RenderView* view = _window->renderView();
        focusRenderView();  // shortcuts need the active window

        const std::uint64_t logged = _core->log().lastSequence();
        QTest::keyClick(view, Qt::Key_X);
        auto declined = [&] {
            for (auto it = _core->log().after(logged); it != _core->log().entries().end(); ++it) {
                if (it->text.find("a client may change only the entities it created") !=
                    std::string::npos) {
                    return true;
                }
            }
            return false;
        };
        QTRY_VERIFY_WITH_TIMEOUT(declined(), 10000);
        QVERIFY(_core->world().mesh(theirs) != nullptr);

        // Join copies it into a mesh of the host, which Delete then may delete.
        const MeshKey copy = joinSelected(theirs);
        QVERIFY(copy.owner != theirs.owner);
        QTRY_COMPARE_WITH_TIMEOUT(_core->world().mesh(copy)->graph().faceCount(), std::size_t(1),
                                  10000);
        emit _window->outliner()->meshClicked(copy, false);  // as a click on its name
        QTest::keyClick(view, Qt::Key_Delete);
        QTRY_VERIFY_WITH_TIMEOUT(_core->world().mesh(copy) == nullptr, 10000);
        QVERIFY(_core->world().mesh(theirs) != nullptr);
    }

private:
    std::size_t operatorCount() const { return _core->operators().operators().size(); }
    std::set<std::uint32_t> operatorSessions() const {
        std::set<std::uint32_t> sessions;
        for (const auto& [key, spec] : _core->operators().operators()) {
            sessions.insert(key.session.value);
        }
        return sessions;
    }

    // Scene > Random Points; returns its mesh once it has points.
    MeshKey invokeRandomPoints() {
        QAction* action = nullptr;
        [&] {
            QTRY_VERIFY_WITH_TIMEOUT(
                (action = findAction(_window->operatorMenu(OperatorMenu::Scene), "Random Points")),
                10000);
        }();
        const std::size_t meshes = _core->world().meshes().size();
        action->trigger();
        MeshKey key{};
        auto hasPoints = [&] {
            for (const auto& [k, mesh] : _core->world().meshes()) {
                if (mesh->graph().vertexCount() > 0 && _core->world().isClientConnected(k.owner) &&
                    (_core->world().meshes().size() > meshes)) {
                    key = k;
                    return true;
                }
            }
            return false;
        };
        [&] { QTRY_VERIFY_WITH_TIMEOUT(hasPoints(), 20000); }();
        return key;
    }

    // Scene > `label`; returns its new mesh once it has vertices.
    MeshKey invokeGenerator(const QString& label) {
        QAction* action = nullptr;
        [&] {
            QTRY_VERIFY_WITH_TIMEOUT(
                (action = findAction(_window->operatorMenu(OperatorMenu::Scene), label)), 10000);
        }();
        action->trigger();
        MeshKey key{};
        [&] {
            QTRY_VERIFY_WITH_TIMEOUT(
                std::any_of(_core->world().meshes().begin(), _core->world().meshes().end(),
                            [&](const auto& entry) {
                                key = entry.first;
                                return entry.second->graph().vertexCount() > 0;
                            }),
                20000);
        }();
        return key;
    }

    template <typename Widget>
    Widget* panelWidget(std::uint32_t id) {
        const QString name = QStringLiteral("widget%1").arg(id);
        Widget* widget = nullptr;
        [&] {
            QTRY_VERIFY_WITH_TIMEOUT(
                (widget = _window->operatorPanel()->findChild<Widget*>(name)) != nullptr, 10000);
        }();
        return widget;
    }

    // The view's keys are widget shortcuts: a panel that took the focus would swallow them.
    void focusView() {
        _window->renderView()->setFocus();
        QTRY_VERIFY(_window->renderView()->hasFocus());
    }

    // J with `selected` the only mesh: returns the new mesh Join made.
    MeshKey joinSelected(MeshKey selected) {
        focusView();
        QTest::keyClick(_window->renderView(), Qt::Key_J);
        [&] { QTRY_COMPARE_WITH_TIMEOUT(_core->world().meshes().size(), std::size_t(2), 10000); }();
        for (const auto& [key, mesh] : _core->world().meshes()) {
            if (key != selected) {
                return key;
            }
        }
        return selected;
    }

    // Keys go to the render view of the active window, as when the user works in it.
    void focusRenderView() {
        _window->activateWindow();
        _window->renderView()->setFocus();
        QTRY_VERIFY_WITH_TIMEOUT(_window->renderView()->hasFocus(), 5000);
    }

    // Where a vertex of the mesh is drawn, in widget coordinates.
    QPoint widgetPointOf(MeshKey mesh, nb::viewer::VertexId vertex) {
        nb::viewer::ui::RenderView* view = _window->renderView();
        const nb::viewer::tools::PickView pick = view->pickView();
        const MeshGraph& graph = _core->world().mesh(mesh)->graph();
        const auto px = nb::viewer::input::projectToPixel(
            pick.clipFromWorld, glm::vec3(graph.position(graph.vertexSlot(vertex))),
            pick.viewportPx);
        const qreal ratio = view->devicePixelRatioF();
        return px ? QPoint(int(px->x / ratio), int(px->y / ratio)) : QPoint(-1, -1);
    }

    // Two vertices of one face edge whose pixels are at least 20 pixels from every other
    // vertex's, so that each right click picks the intended one.
    std::pair<nb::viewer::VertexId, nb::viewer::VertexId> pickableEdge(MeshKey mesh) {
        const MeshGraph& graph = _core->world().mesh(mesh)->graph();
        auto apart = [&](nb::viewer::VertexId v) {
            const QPoint p = widgetPointOf(mesh, v);
            for (nb::viewer::Slot s = 0; s < graph.vertexSlotCount(); ++s) {
                const nb::viewer::VertexId w{graph.vertexIds()[s]};
                if (w != v && (widgetPointOf(mesh, w) - p).manhattanLength() < 20) {
                    return false;
                }
            }
            return p.x() >= 0;
        };
        std::vector<nb::viewer::Slot> cycle;
        for (nb::viewer::Slot f = 0; f < graph.faceSlotCount(); ++f) {
            if (!(graph.faceStates()[f] & nb::viewer::kStateAlive)) {
                continue;
            }
            graph.faceCycle(f, cycle);
            for (std::size_t i = 0; i < cycle.size(); ++i) {
                const nb::viewer::VertexId a{graph.vertexIds()[cycle[i]]};
                const nb::viewer::VertexId b{graph.vertexIds()[cycle[(i + 1) % cycle.size()]]};
                if (apart(a) && apart(b)) {
                    return {a, b};
                }
            }
        }
        return {};
    }

    QSpinBox* countSpinBox() {
        const QString name = QStringLiteral("widget%1").arg(nb::ops::widgets::kPointsCount);
        QSpinBox* count = nullptr;
        [&] {
            QTRY_VERIFY_WITH_TIMEOUT(
                (count = _window->operatorPanel()->findChild<QSpinBox*>(name)) != nullptr, 10000);
        }();
        return count;
    }

    // A right click on one of the mesh's points selects the mesh.
    void selectByRightClick(MeshKey mesh) {
        nb::viewer::ui::RenderView* view = _window->renderView();
        view->frameScene();
        const nb::viewer::tools::PickView pick = view->pickView();
        const MeshGraph& graph = _core->world().mesh(mesh)->graph();
        const glm::vec3 first(graph.position(0));
        const auto px =
            nb::viewer::input::projectToPixel(pick.clipFromWorld, first, pick.viewportPx);
        QVERIFY(px.has_value());
        const qreal ratio = view->devicePixelRatioF();
        QTest::mouseClick(view, Qt::RightButton, {},
                          QPoint(int(px->x / ratio), int(px->y / ratio)));
        QVERIFY(_core->world().isSelected(nb::viewer::EntityKey::mesh(mesh)));
    }

    nb::viewer::testing::WindowRig _rig;
    ViewerCore* _core = nullptr;
    MainWindow* _window = nullptr;
    std::unique_ptr<nb::viewer::OperatorHostProcess> _host;
};

QTEST_MAIN(OperatorsGuiTest)
#include "operators_gui_test.moc"
