// nubuck-mirror between two real viewers: what a presenter's viewer holds (created before
// the mirror started: a late join) appears on the student's viewer, changes follow live,
// removals too, and the student's camera follows the presenter's.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <string>
#include <thread>

#include "child_process.h"
#include "client_session.h"
#include "nb/nb.h"

namespace nb {
namespace {

using testsupport::ChildProcess;
using testsupport::connectTo;
using testsupport::requiredEnv;
using testsupport::TempDir;
using namespace std::chrono_literals;

// Polls the student's world until `done` holds (or 20 s pass).
bool eventually(Session& student, const std::function<bool(const Snapshot&)>& done) {
    const auto deadline = std::chrono::steady_clock::now() + 20s;
    while (std::chrono::steady_clock::now() < deadline) {
        Result<Snapshot> world = student.trySnapshot();
        if (world && done(world.value()))
            return true;
        std::this_thread::sleep_for(50ms);
    }
    return false;
}

const MeshSnapshot* meshNamed(const Snapshot& world, const std::string& name) {
    for (const MeshSnapshot& m : world.meshes)
        if (m.properties.name == name)
            return &m;
    return nullptr;
}

TEST(MirrorTest, AStudentViewerFollowsThePresentersWorldAndCamera) {
    TempDir dir;
    ChildProcess presenterViewer = testsupport::startViewer(dir, dir.endpoint("presenter"));
    ChildProcess studentViewer = testsupport::startViewer(dir, dir.endpoint("student"));
    Session teacher = connectTo(dir.endpoint("presenter"), "teacher");
    Graph graph;
    const VertexId a = graph.addVertex(Vec3{0, 0, 0});
    const VertexId b = graph.addVertex(Vec3{1, 0, 0});
    const VertexId c = graph.addVertex(Vec3{0, 1, 0});
    graph.addFace({a, b, c});
    MeshProperties properties;
    properties.name = "lecture";
    const MeshId mesh = teacher.createMesh(graph, properties);
    TextProperties label;
    label.text = "step 1";
    label.worldPosition = Vec3{0, 0, 1};
    const TextId text = teacher.createText(label);
    teacher.setCamera({{1, 2, 6}, {0, 0, 0}, {0, 1, 0}, 40.0, false});
    ASSERT_TRUE(teacher.trySync());

    ChildProcess mirror(requiredEnv("NUBUCK_BIN_DIR") + "/nubuck-mirror",
                        {"--from", dir.endpoint("presenter"), "--to", dir.endpoint("student"),
                         "--to", dir.endpoint("late"), "--interval", "50"},
                        dir.path() + "/mirror.log");
    Session student = connectTo(dir.endpoint("student"), "student");
    // Everything there before the mirror started arrives.
    ASSERT_TRUE(eventually(student, [](const Snapshot& w) {
        const MeshSnapshot* m = meshNamed(w, "lecture");
        return m != nullptr && m->graph.faceCount() == 1 && w.texts.size() == 1;
    })) << mirror.output();
    Result<Snapshot> world = student.trySnapshot();
    ASSERT_TRUE(world);
    EXPECT_EQ(world->texts[0].properties.text.value_or(""), "step 1");
    EXPECT_EQ(meshNamed(world.value(), "lecture")->graph.vertexCount(), 3u);

    // A change follows: only the moved vertex has to travel.
    graph.setPosition(c, Vec3{0, 2, 0});
    teacher.updateMesh(mesh, graph);
    teacher.destroy(text);
    ASSERT_TRUE(teacher.trySync());
    // The world after the change: the vertex moved, the label gone.
    auto changed = [](const Snapshot& w) {
        const MeshSnapshot* m = meshNamed(w, "lecture");
        if (m == nullptr || !w.texts.empty())
            return false;
        for (VertexId v : m->graph.vertices())
            if (m->graph.position(v).y == 2.0)
                return true;
        return false;
    };
    ASSERT_TRUE(eventually(student, changed)) << mirror.output();

    // A student whose viewer comes up only now gets the world as it is.
    ChildProcess lateViewer = testsupport::startViewer(dir, dir.endpoint("late"));
    Session late = connectTo(dir.endpoint("late"), "late student");
    ASSERT_TRUE(eventually(late, changed)) << mirror.output();

    // The camera follows the presenter's.
    auto followed = [&student] {
        Result<Camera> seen = student.tryCamera();
        return seen && std::abs(seen->eye.z - 6.0) < 1e-4 && std::abs(seen->eye.y - 2.0) < 1e-4;
    };
    const auto deadline = std::chrono::steady_clock::now() + 20s;
    while (std::chrono::steady_clock::now() < deadline && !followed())
        std::this_thread::sleep_for(50ms);
    Result<Camera> camera = student.tryCamera();
    ASSERT_TRUE(camera) << camera.error().message;
    EXPECT_NEAR(camera->eye.z, 6.0, 1e-4);
    EXPECT_NEAR(camera->fovYDegrees, 40.0, 1e-3);
    mirror.stop();
}

TEST(MirrorTest, AClassroomViewerWithATokenWelcomesOnlyClientsThatKnowIt) {
    TempDir dir;
    ChildProcess viewer =
        testsupport::startViewer(dir, dir.endpoint(), true, {"--token", "s3cret"});
    ConnectOptions options;
    options.endpoint = dir.endpoint();
    options.clientName = "stranger";
    options.errorHandler = [](const Error&) {};
    Result<Session> stranger = Session::tryConnect(options);
    ASSERT_FALSE(stranger);
    EXPECT_EQ(stranger.error().code, ErrorCode::Refused);
    EXPECT_NE(stranger.error().message.find("access token"), std::string::npos)
        << stranger.error().message;
    options.clientName = "student";
    options.accessToken = "s3cret";
    Result<Session> student = Session::tryConnect(options);
    ASSERT_TRUE(student) << student.error().message;
    EXPECT_TRUE(student.value().trySync());
    // The viewer hands its token to the operator host it starts.
    const auto deadline = std::chrono::steady_clock::now() + 20s;
    while (std::chrono::steady_clock::now() < deadline &&
           viewer.output().find("client 'nubuck-operators' connected") == std::string::npos)
        std::this_thread::sleep_for(50ms);
    EXPECT_NE(viewer.output().find("client 'nubuck-operators' connected"), std::string::npos)
        << viewer.output();
    EXPECT_NE(viewer.output().find("refused client 'stranger'"), std::string::npos);
}

TEST(MirrorTest, BadArgumentsAndAMissingPresenterAreReported) {
    TempDir dir;
    const std::string program = requiredEnv("NUBUCK_BIN_DIR") + "/nubuck-mirror";
    ChildProcess noStudents(program, {"--from", dir.endpoint("nobody")}, dir.path() + "/a.log");
    EXPECT_EQ(noStudents.wait(20s).value_or(-1), 2) << noStudents.output();
    ChildProcess missing(program,
                         {"--from", dir.endpoint("nobody"), "--to", dir.endpoint("x"), "--once"},
                         dir.path() + "/b.log");
    EXPECT_EQ(missing.wait(60s).value_or(-1), 1) << missing.output();
    EXPECT_NE(missing.output().find("presenter"), std::string::npos) << missing.output();
}

}  // namespace
}  // namespace nb
