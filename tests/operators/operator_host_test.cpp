// The operator host over real sockets against a fake viewer: registration, the active
// operator, declines with reasons, live generators, selection-driven mesh operators, and
// the nubuck-operators process itself.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <stdlib.h>
#include <sys/wait.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <thread>

#include "builtin_operator.h"
#include "fake_viewer.h"
#include "nb/ops/mesh_io.h"
#include "nb/ops/operator_host.h"
#include "nb/ops/operator_ids.h"
#include "nb/ops/platonic_solids.h"

extern char** environ;

namespace nb::ops {
namespace {

using test::FakeViewer;
namespace pb = test::pb;

std::filesystem::path privateFolder() {
    std::string pattern = (std::filesystem::temp_directory_path() / "nb_host_XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) {
        throw std::runtime_error("mkdtemp failed");
    }
    return pattern;
}

// Runs an OperatorHost with its own session on a thread, as the process would.
class HostThread {
public:
    HostThread(const std::string& endpoint, const std::filesystem::path& folder) {
        _thread = std::thread([this, endpoint, folder] {
            ConnectOptions options;
            options.endpoint = endpoint;
            options.clientName = "nubuck-operators";
            options.role = ClientRole::OperatorHost;
            options.waitForViewer = false;
            Session session = Session::connect(options);
            OperatorHost host(session);
            host.addBuiltinOperators(folder);
            host.run(_stop);
        });
    }
    ~HostThread() {
        _stop = true;
        _thread.join();
    }

private:
    std::atomic<bool> _stop{false};
    std::thread _thread;
};

class OperatorHostTest : public ::testing::Test {
protected:
    void SetUp() override {
        folder = privateFolder();
        endpoint = "ipc://" + (folder / "viewer.sock").string();
        viewer = std::make_unique<FakeViewer>(endpoint);
    }
    void TearDown() override {
        host.reset();
        viewer.reset();
        std::filesystem::remove_all(folder);
    }

    // Starts the host and collects its registrations and panels (in whatever order the
    // session sends them).
    void startHost() {
        host = std::make_unique<HostThread>(endpoint, folder);
        int panels = 0;
        while (ops.size() < kBuiltinOperatorCount || panels < int(kBuiltinOperatorCount)) {
            auto e = viewer->waitFor([](const pb::Envelope& x) {
                return x.has_register_operator() || x.has_define_panel();
            });
            ASSERT_TRUE(e) << ops.size() << " registrations, " << panels << " panels";
            if (e->has_register_operator()) {
                ops[e->register_operator().label()] = e->register_operator();
            } else {
                ++panels;
            }
        }
    }

    std::uint32_t op(const std::string& label) { return ops.at(label).op(); }

    void invoke(const std::string& label) {
        pb::Event e;
        e.mutable_operator_invoked()->set_op(op(label));
        viewer->sendEvent(e);
    }

    void widget(const std::string& label, std::uint32_t widgetId, double number) {
        pb::Event e;
        e.mutable_widget()->set_op(op(label));
        e.mutable_widget()->set_widget(widgetId);
        e.mutable_widget()->mutable_value()->set_number(number);
        viewer->sendEvent(e);
    }

    void comboWidget(const std::string& label, std::uint32_t widgetId, std::uint32_t index) {
        pb::Event e;
        e.mutable_widget()->set_op(op(label));
        e.mutable_widget()->set_widget(widgetId);
        e.mutable_widget()->mutable_value()->set_index(index);
        viewer->sendEvent(e);
    }

    void pathWidget(const std::string& label, std::uint32_t widgetId, const std::string& path) {
        pb::Event e;
        e.mutable_widget()->set_op(op(label));
        e.mutable_widget()->set_widget(widgetId);
        e.mutable_widget()->mutable_value()->set_text(path);
        viewer->sendEvent(e);
    }

    // The next log line at `level` or above that contains `text`.
    std::optional<std::string> logged(const std::string& text,
                                      pb::LogLevel level = pb::LOG_LEVEL_ERROR) {
        auto e = viewer->waitFor([&](const pb::Envelope& x) {
            return x.has_log() && x.log().level() >= level &&
                   x.log().text().find(text) != std::string::npos;
        });
        if (!e) {
            return std::nullopt;
        }
        return e->log().text();
    }

    std::optional<pb::OperatorFinished> finished(const std::string& label) {
        const auto id = op(label);
        auto e = viewer->waitFor([id](const pb::Envelope& x) {
            return x.has_operator_finished() && x.operator_finished().op() == id;
        });
        if (!e) {
            return std::nullopt;
        }
        return e->operator_finished();
    }

    std::optional<pb::GraphDiff> nextGraph() {
        auto e = viewer->waitFor([](const pb::Envelope& x) { return x.has_graph_diff(); });
        if (!e) {
            return std::nullopt;
        }
        return e->graph_diff();
    }

    std::filesystem::path folder;
    std::string endpoint;
    std::unique_ptr<FakeViewer> viewer;
    std::unique_ptr<HostThread> host;
    std::map<std::string, pb::RegisterOperator> ops;
};

TEST_F(OperatorHostTest, RegistersTheBuiltInOperatorsWithMenusAndShortcuts) {
    startHost();
    ASSERT_EQ(ops.size(), std::size_t(kBuiltinOperatorCount));
    EXPECT_EQ(ops.at("Random Points").kind(), pb::OPERATOR_KIND_GENERATOR);
    EXPECT_EQ(ops.at("Random Points").menu(), pb::MENU_SCENE);
    EXPECT_EQ(ops.at("Convex Hull").shortcut(), "Ctrl+H");
    EXPECT_EQ(ops.at("Convex Hull").menu(), pb::MENU_OBJECT);
    EXPECT_EQ(ops.at("Convex Hull").kind(), pb::OPERATOR_KIND_MESH);
    for (const char* label : {"Platonic Solid", "Delaunay Triangulation", "Voronoi Diagram",
                              "Load Mesh", "Save Mesh", "Delaunay 3D"}) {
        EXPECT_TRUE(ops.count(label)) << label;
    }
    EXPECT_EQ(op("Delaunay 3D"), static_cast<std::uint32_t>(BuiltinOperatorIndex::Delaunay3));
    EXPECT_EQ(op("Random Points"), static_cast<std::uint32_t>(BuiltinOperatorIndex::RandomPoints));
    EXPECT_EQ(op("Save Mesh"), static_cast<std::uint32_t>(BuiltinOperatorIndex::SaveMesh));
}

TEST_F(OperatorHostTest, HullWithNothingSelectedDeclinesWithAReason) {
    startHost();
    invoke("Convex Hull");
    const auto f = finished("Convex Hull");
    ASSERT_TRUE(f);
    EXPECT_TRUE(f->declined());
    EXPECT_NE(f->reason().find("nothing is selected"), std::string::npos) << f->reason();
    // The reason is logged too.
    bool logged = false;
    for (const auto& e : viewer->received) {
        logged = logged ||
                 (e.has_log() && e.log().text().find("nothing is selected") != std::string::npos);
    }
    EXPECT_TRUE(logged);
}

TEST_F(OperatorHostTest, RandomPointsAppearAtOnceAndFollowThePanelLive) {
    startHost();
    invoke("Random Points");
    auto create = viewer->waitFor([](const pb::Envelope& e) { return e.has_create_mesh(); });
    ASSERT_TRUE(create);
    EXPECT_EQ(create->create_mesh().properties().name(), "Random Points");
    auto graph = nextGraph();
    ASSERT_TRUE(graph);
    EXPECT_EQ(graph->added_vertices().positions_size(), 100 * 3);
    // The doubles are the exact coordinates: no exact text on the wire.
    EXPECT_EQ(graph->added_vertices().exact_size(), 0);
    const auto f = finished("Random Points");
    ASSERT_TRUE(f);
    EXPECT_FALSE(f->declined());

    // Fewer points, same seed: the first ten stay put, ninety are removed; nothing else.
    widget("Random Points", widgets::kPointsCount, 10);
    graph = nextGraph();
    ASSERT_TRUE(graph);
    EXPECT_EQ(graph->mesh(), create->create_mesh().mesh());
    EXPECT_EQ(graph->removed_vertices_size(), 90);
    EXPECT_EQ(graph->added_vertices().positions_size(), 0);
    EXPECT_EQ(graph->moved_vertices().ids_size(), 0);

    // A new seed moves all ten.
    widget("Random Points", widgets::kPointsSeed, 99);
    graph = nextGraph();
    ASSERT_TRUE(graph);
    EXPECT_EQ(graph->moved_vertices().ids_size(), 10);
    EXPECT_EQ(graph->moved_vertices().exact_size(), 0);
    auto status = viewer->waitFor([](const pb::Envelope& e) {
        return e.has_update_widget() && e.update_widget().widget() == widgets::kStatus &&
               e.update_widget().value().text() == "10 points";
    });
    EXPECT_TRUE(status);
}

TEST_F(OperatorHostTest, PlatonicSolidHasPolygonalFacesAndSwitchesLive) {
    startHost();
    invoke("Platonic Solid");
    auto graph = nextGraph();
    ASSERT_TRUE(graph);
    EXPECT_EQ(graph->added_vertices().positions_size(), 8 * 3);  // the cube
    const auto& faces = graph->added_faces();
    EXPECT_EQ(faces.uniform_size() == 4 ? faces.vertex_ids_size() / 4 : faces.sizes_size(), 6);
    comboWidget("Platonic Solid", widgets::kSolidKind,
                static_cast<std::uint32_t>(PlatonicSolid::Dodecahedron));
    auto rename = viewer->waitFor([](const pb::Envelope& e) {
        return e.has_set_mesh_properties() &&
               e.set_mesh_properties().properties().name() == "Dodecahedron";
    });
    EXPECT_TRUE(rename);
    graph = nextGraph();
    ASSERT_TRUE(graph);
    int pentagons = 0;
    const auto& df = graph->added_faces();
    if (df.uniform_size() == 5) {
        pentagons = df.vertex_ids_size() / 5;
    } else {
        for (auto s : df.sizes()) {
            pentagons += s == 5;
        }
    }
    EXPECT_EQ(pentagons, 12);
}

pb::Snapshot cubeSnapshot(std::uint32_t mesh, std::uint64_t owner) {
    pb::Snapshot snap;
    auto* m = snap.add_meshes();
    m->set_mesh(mesh);
    m->set_owner(owner);
    m->mutable_properties()->set_name("input cube");
    auto* g = m->mutable_graph();
    g->set_mesh(mesh);
    g->set_reset(true);
    const auto cube = *platonicSolid(PlatonicSolid::Cube, "1/3");
    auto* vb = g->mutable_added_vertices();
    for (std::size_t i = 0; i < cube.vertexCount(); ++i) {
        vb->add_positions(cube.positions[i].x);
        vb->add_positions(cube.positions[i].y);
        vb->add_positions(cube.positions[i].z);
        for (const auto* t : {&cube.exact[i].x, &cube.exact[i].y, &cube.exact[i].z}) {
            vb->add_exact()->set_value(*t);
        }
    }
    // An interior point: not on the hull.
    for (int k = 0; k < 3; ++k) {
        vb->add_positions(0.0);
        vb->add_exact()->set_value("0");
    }
    return snap;
}

// A snapshot of one mesh, `mesh`, whose graph is `shown` (both read when asked).
std::function<pb::Snapshot()> shownSnapshot(const std::atomic<std::uint32_t>& mesh,
                                            const pb::GraphDiff& shown) {
    return [&mesh, &shown] {
        pb::Snapshot snap;
        auto* m = snap.add_meshes();
        m->set_mesh(mesh);
        *m->mutable_graph() = shown;
        return snap;
    };
}

pb::Selection meshSelection(std::uint32_t mesh, std::uint64_t owner) {
    pb::Selection s;
    auto* e = s.add_entities();
    e->set_kind(pb::ENTITY_KIND_MESH);
    e->set_id(mesh);
    s.add_owners(owner);
    return s;
}

TEST_F(OperatorHostTest, HullOfTheSelectedMeshIsExactWithSquareFaces) {
    viewer->selection = [] {
        pb::Selection s;
        auto* e = s.add_entities();
        e->set_kind(pb::ENTITY_KIND_MESH);
        e->set_id(5);
        s.add_owners(77);
        return s;
    };
    viewer->snapshot = [] { return cubeSnapshot(5, 77); };
    startHost();
    invoke("Convex Hull");
    auto create = viewer->waitFor([](const pb::Envelope& e) { return e.has_create_mesh(); });
    ASSERT_TRUE(create);
    EXPECT_EQ(create->create_mesh().properties().name(), "Convex Hull");
    auto graph = nextGraph();
    ASSERT_TRUE(graph);
    EXPECT_EQ(graph->added_vertices().positions_size(), 8 * 3);
    ASSERT_EQ(graph->added_vertices().exact_size(), 8 * 3);
    for (const auto& r : graph->added_vertices().exact()) {
        EXPECT_TRUE(r.value() == "1/3" || r.value() == "-1/3") << r.value();
    }
    const auto& faces = graph->added_faces();
    EXPECT_EQ(faces.vertex_ids_size(), 6 * 4);  // six squares
    if (faces.uniform_size() == 0) {
        ASSERT_EQ(faces.sizes_size(), 6);
    } else {
        EXPECT_EQ(faces.uniform_size(), 4u);
    }
    const auto f = finished("Convex Hull");
    ASSERT_TRUE(f);
    EXPECT_FALSE(f->declined());

    // Switching to the inexact kernel recomputes in place: same hull, nothing to send but
    // the status line.
    comboWidget("Convex Hull", widgets::kKernel, 1);
    EXPECT_TRUE(viewer->waitFor([](const pb::Envelope& e) {
        return e.has_update_widget() && e.update_widget().widget() == widgets::kStatus;
    }));

    // Popping the operator: the host acknowledges.
    pb::Event pop;
    pop.mutable_operator_finish()->set_op(op("Convex Hull"));
    viewer->sendEvent(pop);
    const auto ack = finished("Convex Hull");
    ASSERT_TRUE(ack);
    EXPECT_FALSE(ack->declined());
}

TEST_F(OperatorHostTest, Delaunay3DExplodesTheTetrahedraLiveAndShowsThemWholeExactly) {
    viewer->selection = [] { return meshSelection(5, 77); };
    viewer->snapshot = [] { return cubeSnapshot(5, 77); };
    startHost();
    invoke("Delaunay 3D");
    auto create = viewer->waitFor([](const pb::Envelope& e) { return e.has_create_mesh(); });
    ASSERT_TRUE(create);
    EXPECT_EQ(create->create_mesh().properties().name(), "Delaunay 3D");
    // The cube's corners and its centre: each square splits into two triangles, each a
    // tetrahedron with the centre; every tetrahedron has its own four corners and faces.
    auto graph = nextGraph();
    ASSERT_TRUE(graph);
    constexpr int kTets = 12;
    ASSERT_EQ(graph->added_vertices().positions_size(), kTets * 4 * 3);
    EXPECT_EQ(graph->added_faces().vertex_ids_size(), kTets * 4 * 3);
    // Exploded, the corners are no longer the input's exact points.
    EXPECT_EQ(graph->added_vertices().exact_size(), 0);
    const std::vector<double> exploded(graph->added_vertices().positions().begin(),
                                       graph->added_vertices().positions().end());
    EXPECT_TRUE(viewer->waitFor([](const pb::Envelope& e) {
        return e.has_update_widget() && e.update_widget().widget() == widgets::kStatus &&
               e.update_widget().value().text() == "12 tetrahedra of 9 points";
    }));
    const auto f = finished("Delaunay 3D");
    ASSERT_TRUE(f);
    EXPECT_FALSE(f->declined()) << f->reason();

    // At 0 the tetrahedra sit together again, on the input's exact coordinates.
    widget("Delaunay 3D", widgets::kExplode, 0.0);
    graph = nextGraph();
    ASSERT_TRUE(graph);
    EXPECT_EQ(graph->mesh(), create->create_mesh().mesh());
    EXPECT_EQ(graph->added_vertices().positions_size(), 0);
    ASSERT_EQ(graph->moved_vertices().ids_size(), kTets * 4);
    ASSERT_EQ(graph->moved_vertices().exact_size(), kTets * 4 * 3);
    for (const auto& r : graph->moved_vertices().exact()) {
        EXPECT_TRUE(r.value() == "1/3" || r.value() == "-1/3" || r.value() == "0") << r.value();
    }
    // Every corner came in from where the explosion had put it: farther from the centre.
    const auto& whole = graph->moved_vertices().positions();
    for (int v = 0; v < kTets * 4; ++v) {
        double out = 0, in = 0;
        for (int k = 0; k < 3; ++k) {
            out += exploded[3 * v + k] * exploded[3 * v + k];
            in += whole[3 * v + k] * whole[3 * v + k];
        }
        EXPECT_GT(out, in) << "corner " << v;
    }
    widget("Delaunay 3D", widgets::kExplode, 250.0);  // out of range: ignored
    EXPECT_FALSE(viewer->waitFor([](const pb::Envelope& e) { return e.has_graph_diff(); },
                                 std::chrono::milliseconds(500)));
}

TEST_F(OperatorHostTest, DeclinedInvocationKeepsThePreviousOperatorActive) {
    startHost();
    invoke("Random Points");
    ASSERT_TRUE(finished("Random Points"));
    invoke("Delaunay Triangulation");  // nothing selected
    const auto f = finished("Delaunay Triangulation");
    ASSERT_TRUE(f);
    EXPECT_TRUE(f->declined());
    // Random Points is still the active operator: its panel still works.
    widget("Random Points", widgets::kPointsCount, 3);
    auto graph = nextGraph();
    ASSERT_TRUE(graph);
    EXPECT_EQ(graph->removed_vertices_size(), 97);
}

TEST_F(OperatorHostTest, LoadingAMalformedFileLogsAnErrorNamingTheFileAndLine) {
    const auto path = folder / "sub" / "broken.off";
    std::filesystem::create_directories(path.parent_path());
    {
        std::ofstream bad(path);
        bad << "OFF\n3 1 0\n0 0 0\n1 0 0\n0 one 0\n3 0 1 2\n";
    }
    startHost();
    invoke("Load Mesh");
    const auto f = finished("Load Mesh");
    ASSERT_TRUE(f);
    EXPECT_FALSE(f->declined()) << f->reason();  // it waits for a file
    pathWidget("Load Mesh", widgets::kLoadPath, path.string());
    const auto error = logged(path.string() + ":5:");
    ASSERT_TRUE(error);
    EXPECT_NE(error->find("cannot load"), std::string::npos) << *error;
    // A missing file is an error naming it, too.
    pathWidget("Load Mesh", widgets::kLoadPath, (folder / "missing.obj").string());
    EXPECT_TRUE(logged((folder / "missing.obj").string()));
}

TEST_F(OperatorHostTest, LoadMeshOffersAFilePathWidgetForMeshFiles) {
    host = std::make_unique<HostThread>(endpoint, folder);
    const auto id = static_cast<std::uint32_t>(BuiltinOperatorIndex::LoadMesh);
    auto e = viewer->waitFor([id](const pb::Envelope& x) {
        return x.has_define_panel() && x.define_panel().op() == id;
    });
    ASSERT_TRUE(e);
    const pb::Widget* path = nullptr;
    for (const pb::Widget& w : e->define_panel().root().box().children()) {
        if (w.id() == widgets::kLoadPath) {
            path = &w;
        }
    }
    ASSERT_NE(path, nullptr);
    ASSERT_TRUE(path->has_file_path());
    EXPECT_EQ(path->file_path().mode(), pb::FILE_DIALOG_MODE_OPEN);
    const std::vector<std::string> extensions(path->file_path().extensions().begin(),
                                              path->file_path().extensions().end());
    EXPECT_EQ(extensions, (std::vector<std::string>{".obj", ".off", ".ply", ".geom"}));
}

TEST_F(OperatorHostTest, LoadAndSaveKeepExactCoordinates) {
    writeMesh(*platonicSolid(PlatonicSolid::Octahedron, "2/7"), folder / "octa.geom");
    viewer->selection = [] {
        pb::Selection s;
        auto* e = s.add_entities();
        e->set_kind(pb::ENTITY_KIND_MESH);
        e->set_id(5);
        s.add_owners(77);
        return s;
    };
    viewer->snapshot = [] { return cubeSnapshot(5, 77); };
    startHost();
    invoke("Load Mesh");
    ASSERT_TRUE(finished("Load Mesh"));
    pathWidget("Load Mesh", widgets::kLoadPath, "octa.geom");  // relative: the mesh folder
    auto graph = nextGraph();
    ASSERT_TRUE(graph);
    ASSERT_EQ(graph->added_vertices().exact_size(), 6 * 3);
    EXPECT_EQ(graph->added_vertices().exact(0).value(), "2/7");

    invoke("Save Mesh");  // the selected "input cube"; saved once a path comes
    const auto f = finished("Save Mesh");
    ASSERT_TRUE(f);
    EXPECT_FALSE(f->declined()) << f->reason();
    const auto target = folder / "out" / "cube.geom";
    std::filesystem::create_directories(target.parent_path());
    pathWidget("Save Mesh", widgets::kSavePath, target.string());
    ASSERT_TRUE(logged("Saved 'input cube' to " + target.string(), pb::LOG_LEVEL_INFO));
    const auto saved = readMesh(target);
    EXPECT_EQ(saved.vertexCount(), 9u);
    EXPECT_EQ(saved.exact[0].x, "-1/3");
    // The extension names the format; others are refused, naming the path.
    pathWidget("Save Mesh", widgets::kSavePath, (folder / "cube.ply").string());
    EXPECT_TRUE(logged((folder / "cube.ply").string() + ": the extension must be"));
    EXPECT_FALSE(std::filesystem::exists(folder / "cube.ply"));
}

pb::Selection vertexSelection(std::uint32_t mesh, std::uint64_t owner,
                              std::vector<std::uint32_t> ids) {
    pb::Selection s;
    auto* v = s.add_vertices();
    v->set_mesh(mesh);
    v->set_owner(owner);
    for (auto id : ids) {
        v->add_vertex_ids(id);
    }
    return s;
}

TEST_F(OperatorHostTest, EditingOperatorsDeclineAnEmptySelectionWithAReason) {
    startHost();
    for (const char* label : {"Delete", "Join", "Transform", "Merge Vertices"}) {
        invoke(label);
        const auto f = finished(label);
        ASSERT_TRUE(f) << label;
        EXPECT_TRUE(f->declined()) << label;
        const bool named = f->reason().find("nothing is selected") != std::string::npos ||
                           f->reason().find("select exactly two vertices") != std::string::npos;
        EXPECT_TRUE(named) << label << ": " << f->reason();
    }
    EXPECT_EQ(ops.at("Delete").shortcut(), "X; Delete");
    EXPECT_EQ(ops.at("Merge Vertices").menu(), pb::MENU_VERTEX);
    EXPECT_EQ(ops.at("Transform").kind(), pb::OPERATOR_KIND_MESH);
}

TEST_F(OperatorHostTest, AnotherClientsMeshIsNotDeletedTransformedOrMerged) {
    viewer->selection = [] {
        pb::Selection s = meshSelection(5, 77);
        *s.add_vertices() = vertexSelection(5, 77, {1, 2}).vertices(0);
        return s;
    };
    viewer->snapshot = [] { return cubeSnapshot(5, 77); };
    startHost();
    for (const char* label : {"Delete", "Transform", "Merge Vertices"}) {
        invoke(label);
        const auto f = finished(label);
        ASSERT_TRUE(f) << label;
        EXPECT_TRUE(f->declined()) << label;
        EXPECT_NE(f->reason().find("a client may change only the entities it created"),
                  std::string::npos)
            << label << ": " << f->reason();
    }
    for (const auto& e : viewer->received) {
        EXPECT_FALSE(e.has_destroy_entity() || e.has_set_mesh_properties() || e.has_graph_diff());
    }
}

TEST_F(OperatorHostTest, JoinCopiesAnotherClientsMeshExactlyIntoWorldCoordinates) {
    viewer->selection = [] { return meshSelection(5, 77); };
    viewer->snapshot = [] {
        pb::Snapshot snap = cubeSnapshot(5, 77);
        auto* p = snap.mutable_meshes(0)->mutable_properties();
        p->mutable_world_position()->set_x(1.0);
        p->mutable_world_scale()->set_x(1.0);
        p->mutable_world_scale()->set_y(1.0);
        p->mutable_world_scale()->set_z(3.0);
        return snap;
    };
    startHost();
    invoke("Join");
    auto create = viewer->waitFor([](const pb::Envelope& e) { return e.has_create_mesh(); });
    ASSERT_TRUE(create);
    EXPECT_EQ(create->create_mesh().properties().name(), "input cube (joined)");
    auto graph = nextGraph();
    ASSERT_TRUE(graph);
    const auto& vb = graph->added_vertices();
    ASSERT_EQ(vb.exact_size(), 9 * 3);
    for (int i = 0; i < 8; ++i) {
        EXPECT_TRUE(vb.exact(3 * i).value() == "4/3" || vb.exact(3 * i).value() == "2/3");
        EXPECT_TRUE(vb.exact(3 * i + 2).value() == "1" || vb.exact(3 * i + 2).value() == "-1");
    }
    EXPECT_EQ(vb.exact(3 * 8).value(), "1");  // the interior point (0, 0, 0) moved to x = 1
    const auto f = finished("Join");
    ASSERT_TRUE(f);
    EXPECT_FALSE(f->declined()) << f->reason();
}

TEST_F(OperatorHostTest, OwnMeshesGetAnEditModeEditorAndAFinishedMoveBecomesTheHosts) {
    std::atomic<std::uint32_t> mesh{0};
    pb::GraphDiff shown;
    viewer->snapshot = shownSnapshot(mesh, shown);
    startHost();
    invoke("Platonic Solid");  // the cube, 8 exact corners
    auto create = viewer->waitFor([](const pb::Envelope& e) { return e.has_create_mesh(); });
    ASSERT_TRUE(create);
    mesh = create->create_mesh().mesh();
    auto graph = nextGraph();
    ASSERT_TRUE(graph);
    auto editor =
        viewer->waitFor([](const pb::Envelope& e) { return e.has_enable_vertex_editor(); });
    ASSERT_TRUE(editor);
    EXPECT_EQ(editor->enable_vertex_editor().mesh(), mesh.load());
    EXPECT_TRUE(editor->enable_vertex_editor().enabled());
    EXPECT_TRUE(editor->enable_vertex_editor().edit_mode_only());
    ASSERT_TRUE(finished("Platonic Solid"));

    // The viewer moved vertex 0 by a typed +1 in y: its world holds the exact result, which
    // the host takes at the drag's end and sends as its own (a move of vertex 0 only).
    shown = *graph;
    const std::string y = graph->added_vertices().exact(1).value();
    const std::string moved = std::to_string(std::stoi(y) + 1);
    shown.mutable_added_vertices()->mutable_positions()->Set(1, std::stoi(moved));
    shown.mutable_added_vertices()->mutable_exact(1)->set_value(moved);
    pb::Event end;
    auto* edit = end.mutable_vertex_edited();
    edit->set_mesh(mesh);
    edit->set_reason(pb::EDIT_REASON_END_DRAG);
    edit->add_vertex_ids(0);
    for (const double v : {shown.added_vertices().positions(0), shown.added_vertices().positions(1),
                           shown.added_vertices().positions(2)}) {
        edit->add_positions(v);
    }
    for (const char* c : {"0", "1", "0"}) {
        edit->add_exact_offset(c);
    }
    viewer->sendEvent(end);
    auto diff = nextGraph();
    ASSERT_TRUE(diff);
    EXPECT_FALSE(diff->reset());
    ASSERT_EQ(diff->moved_vertices().ids_size(), 1);
    EXPECT_EQ(diff->moved_vertices().ids(0), 0u);
    ASSERT_EQ(diff->moved_vertices().exact_size(), 3);
    EXPECT_EQ(diff->moved_vertices().exact(1).value(), moved);
    auto log = viewer->waitFor([](const pb::Envelope& e) {
        return e.has_log() && e.log().text().find("by (0, 1, 0) exactly") != std::string::npos;
    });
    EXPECT_TRUE(log);
}

TEST_F(OperatorHostTest, MergeAndDeleteChangeTheHostsOwnMesh) {
    std::atomic<std::uint32_t> mesh{0};
    std::atomic<bool> vertices{true};
    pb::GraphDiff shown;
    viewer->selection = [&] {
        return vertices ? vertexSelection(mesh, 0, {3, 0}) : meshSelection(mesh, 0);
    };
    viewer->snapshot = shownSnapshot(mesh, shown);
    startHost();
    invoke("Platonic Solid");  // the cube, 8 vertices
    auto create = viewer->waitFor([](const pb::Envelope& e) { return e.has_create_mesh(); });
    ASSERT_TRUE(create);
    mesh = create->create_mesh().mesh();
    auto graph = nextGraph();
    ASSERT_TRUE(graph);
    shown = *graph;
    ASSERT_TRUE(finished("Platonic Solid"));

    // Vertex 0 merges into vertex 3 (the first selected): 0 goes, 3 stays where it was.
    invoke("Merge Vertices");
    const auto merged = finished("Merge Vertices");
    ASSERT_TRUE(merged);
    EXPECT_FALSE(merged->declined()) << merged->reason();
    // The diff went out before the reply: the one after the cube's.
    std::optional<pb::GraphDiff> diff;
    for (const auto& e : viewer->received) {
        if (e.has_graph_diff() && e.graph_diff().update() == shown.update() + 1) {
            diff = e.graph_diff();
        }
    }
    ASSERT_TRUE(diff);
    EXPECT_EQ(diff->mesh(), mesh.load());
    ASSERT_EQ(diff->removed_vertices_size(), 1);
    EXPECT_EQ(diff->removed_vertices(0), 0u);
    EXPECT_EQ(diff->moved_vertices().ids_size(), 0);
    EXPECT_EQ(diff->added_vertices().positions_size(), 0);  // a diff, not the whole cube again
    EXPECT_FALSE(diff->reset());

    vertices = false;
    invoke("Delete");
    const auto deleted = finished("Delete");
    ASSERT_TRUE(deleted);
    EXPECT_FALSE(deleted->declined()) << deleted->reason();
    bool destroyed = false;
    for (const auto& e : viewer->received) {
        destroyed =
            destroyed || (e.has_destroy_entity() && e.destroy_entity().entity().id() == mesh);
    }
    EXPECT_TRUE(destroyed);
}

TEST_F(OperatorHostTest, TransformMovesTheSelectedMeshLiveAndApplyBakesIt) {
    std::atomic<std::uint32_t> mesh{0};
    std::atomic<bool> selected{true};
    viewer->selection = [&] { return selected ? meshSelection(mesh, 0) : pb::Selection(); };
    startHost();
    invoke("Platonic Solid");
    auto create = viewer->waitFor([](const pb::Envelope& e) { return e.has_create_mesh(); });
    ASSERT_TRUE(create);
    mesh = create->create_mesh().mesh();
    ASSERT_TRUE(finished("Platonic Solid"));
    invoke("Transform");
    const auto f = finished("Transform");
    ASSERT_TRUE(f);
    EXPECT_FALSE(f->declined()) << f->reason();

    widget("Transform", widgets::kTranslateY, 1.5);
    auto moved = viewer->waitFor([](const pb::Envelope& e) {
        return e.has_set_mesh_properties() &&
               e.set_mesh_properties().properties().has_world_position();
    });
    ASSERT_TRUE(moved);
    EXPECT_EQ(moved->set_mesh_properties().mesh(), mesh.load());
    EXPECT_EQ(moved->set_mesh_properties().properties().world_position().y(), 1.5);
    widget("Transform", widgets::kScaleZ, 0.0);  // not a scale: ignored
    widget("Transform", widgets::kScaleZ, 2.0);
    auto scaled = viewer->waitFor([](const pb::Envelope& e) {
        return e.has_set_mesh_properties() &&
               e.set_mesh_properties().properties().has_world_scale();
    });
    ASSERT_TRUE(scaled);
    EXPECT_EQ(scaled->set_mesh_properties().properties().world_scale().z(), 2.0);

    pb::Event click;
    click.mutable_widget()->set_op(op("Transform"));
    click.mutable_widget()->set_widget(widgets::kApplyTransformation);
    viewer->sendEvent(click);
    auto applied =
        viewer->waitFor([](const pb::Envelope& e) { return e.has_apply_transformation(); });
    ASSERT_TRUE(applied);
    EXPECT_EQ(applied->apply_transformation().mesh(), mesh.load());
    // The panel is back at the identity.
    EXPECT_TRUE(viewer->waitFor([](const pb::Envelope& e) {
        return e.has_update_widget() && e.update_widget().widget() == widgets::kScaleZ &&
               e.update_widget().value().number() == 1.0;
    }));

    // Nothing selected any more: the spin boxes move nothing.
    selected = false;
    pb::Event changed;
    changed.mutable_selection_changed();
    viewer->sendEvent(changed);
    EXPECT_TRUE(viewer->waitFor([](const pb::Envelope& e) {
        return e.has_update_widget() && e.update_widget().widget() == widgets::kStatus &&
               e.update_widget().value().text().find("nothing is selected") != std::string::npos;
    }));
    widget("Transform", widgets::kTranslateX, 3.0);
    EXPECT_FALSE(viewer->waitFor([](const pb::Envelope& e) { return e.has_set_mesh_properties(); },
                                 std::chrono::milliseconds(1000)));
}

// Starts the real executable against `endpoint` with extra arguments.
pid_t spawnHostProcess(const std::string& endpoint, const std::filesystem::path& folder,
                       std::vector<std::string> extra = {}) {
    // NUBUCK_OPERATORS_BINARY, else next to this test (every executable is in bin/).
    std::string binary;
    if (const char* env = std::getenv("NUBUCK_OPERATORS_BINARY"); env != nullptr && *env) {
        binary = env;
    } else {
        binary =
            (std::filesystem::read_symlink("/proc/self/exe").parent_path() / "nubuck-operators")
                .string();
    }
    if (!std::filesystem::exists(binary)) {
        ADD_FAILURE() << "no operator host binary at " << binary;
        return -1;
    }
    std::vector<std::string> args = {binary, "--viewer", endpoint, "--mesh-dir", folder.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    std::vector<char*> argv;
    for (auto& a : args) {
        argv.push_back(a.data());
    }
    argv.push_back(nullptr);
    pid_t pid = -1;
    if (posix_spawn(&pid, binary.c_str(), nullptr, nullptr, argv.data(), environ) != 0) {
        ADD_FAILURE() << "cannot start " << binary;
        return -1;
    }
    return pid;
}

// Waits up to `timeout` for the process to exit; returns its wait status.
std::optional<int> waitForExit(pid_t pid, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
        int status = 0;
        if (waitpid(pid, &status, WNOHANG) == pid) {
            return status;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
    return std::nullopt;
}

// The real executable: registers, declines, and exits cleanly on SIGTERM.
TEST_F(OperatorHostTest, TheProcessRunsAgainstAViewerAndStopsOnSigterm) {
    const pid_t pid = spawnHostProcess(endpoint, folder);
    ASSERT_GT(pid, 0);
    int registrations = 0;
    while (registrations < int(kBuiltinOperatorCount) &&
           viewer->waitFor([](const pb::Envelope& e) { return e.has_register_operator(); })) {
        ++registrations;
    }
    EXPECT_EQ(registrations, int(kBuiltinOperatorCount));
    pb::Event e;
    e.mutable_operator_invoked()->set_op(3);  // Convex Hull, nothing selected
    viewer->sendEvent(e);
    auto f = viewer->waitFor([](const pb::Envelope& x) { return x.has_operator_finished(); });
    ASSERT_TRUE(f);
    EXPECT_TRUE(f->operator_finished().declined());
    kill(pid, SIGTERM);
    const auto status = waitForExit(pid, std::chrono::seconds(20));
    ASSERT_TRUE(status) << "the host did not exit on SIGTERM";
    EXPECT_TRUE(WIFEXITED(*status));
    EXPECT_EQ(WEXITSTATUS(*status), 0);
}

TEST_F(OperatorHostTest, TheProcessExitsWhenTheViewerIsGone) {
    const pid_t pid = spawnHostProcess(endpoint, folder, {"--exit-after-loss", "0.5"});
    ASSERT_GT(pid, 0);
    ASSERT_TRUE(viewer->waitFor([](const pb::Envelope& e) { return e.has_register_operator(); }));
    viewer.reset();  // the viewer disappears: no more heartbeats
    // Heartbeat timeout (3 s) plus the 0.5 s grace, with room for a loaded machine.
    const auto status = waitForExit(pid, std::chrono::seconds(30));
    ASSERT_TRUE(status) << "the host kept running without a viewer";
    EXPECT_TRUE(WIFEXITED(*status));
    EXPECT_EQ(WEXITSTATUS(*status), 0);
}

}  // namespace
}  // namespace nb::ops

namespace nb::ops {
namespace {

// A blocking operator (an algorithm): invoke returns Running, so the host replies only
// when it is popped.
class CountingAlgorithm final : public BuiltinOperator {
public:
    explicit CountingAlgorithm(std::atomic<int>& finishes) : _finishes(finishes) {}
    OperatorSpec spec() const override {
        return {Menu::Algorithm, "Counting Algorithm", "", OperatorKind::Algorithm, "", ""};
    }
    InvokeOutcome invoke(OperatorContext&) override { return InvokeOutcome::running(); }
    void finish(OperatorContext&) override { ++_finishes; }

private:
    std::atomic<int>& _finishes;
};

TEST(OperatorHostLifecycle, BlockingOperatorRepliesOnlyWhenPopped) {
    const auto folder = privateFolder();
    const std::string endpoint = "ipc://" + (folder / "viewer.sock").string();
    test::FakeViewer viewer(endpoint);
    std::atomic<int> finishes{0};
    std::atomic<bool> stop{false};
    std::thread hostThread([&] {
        ConnectOptions options;
        options.endpoint = endpoint;
        options.role = ClientRole::OperatorHost;
        options.waitForViewer = false;
        Session session = Session::connect(options);
        OperatorHost host(session);
        host.add(std::make_unique<CountingAlgorithm>(finishes));
        host.run(stop);
    });
    auto reg = viewer.waitFor([](const pb::Envelope& e) { return e.has_register_operator(); });
    ASSERT_TRUE(reg);
    EXPECT_EQ(reg->register_operator().kind(), pb::OPERATOR_KIND_ALGORITHM);
    const auto op = reg->register_operator().op();
    pb::Event invoke;
    invoke.mutable_operator_invoked()->set_op(op);
    viewer.sendEvent(invoke);
    // While it runs there is no OperatorFinished.
    auto early = viewer.waitFor([](const pb::Envelope& e) { return e.has_operator_finished(); },
                                std::chrono::milliseconds(1500));
    EXPECT_FALSE(early);
    EXPECT_EQ(finishes.load(), 0);
    pb::Event pop;
    pop.mutable_operator_finish()->set_op(op);
    viewer.sendEvent(pop);
    auto done = viewer.waitFor([](const pb::Envelope& e) { return e.has_operator_finished(); });
    ASSERT_TRUE(done);
    EXPECT_FALSE(done->operator_finished().declined());
    EXPECT_EQ(finishes.load(), 1);
    stop = true;
    hostThread.join();
    std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace nb::ops
