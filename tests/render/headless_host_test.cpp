// `nubuck --headless`: the real viewer core with the EGL host, no display. A client asks
// for screenshots and sets the camera over ZeroMQ.
#include "protocol_peer.h"

#include "viewer/headless/headless_host.h"

#include "viewer/core/viewer_core.h"
#include "viewer/world/world.h"

#include <QImage>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace nb::viewer::headless {
namespace {

class HeadlessHostTest : public ::testing::Test {
protected:
    void SetUp() override {
        char pattern[] = "/tmp/nb-headless-XXXXXX";
        ASSERT_NE(::mkdtemp(pattern), nullptr);
        _dir = pattern;
        ViewerCoreOptions options;
        options.endpoint = "ipc://" + (_dir / "viewer.sock").string();
        _core = std::make_unique<ViewerCore>(options);
        std::string error;
        ASSERT_TRUE(_core->start(&error)) << error;
        _host = HeadlessHost::create(_core->world(), {}, error);
        ASSERT_NE(_host, nullptr) << error;
        _core->setHost(_host.get());
        _peer = std::make_unique<testing::ProtocolPeer>(options.endpoint, [this] {
            _core->processIncoming();
            _core->tick(std::chrono::steady_clock::now());
        });
        ASSERT_TRUE(_peer->handshake("headless-test", 0xbeef));
    }
    void TearDown() override {
        _peer.reset();
        if (_core) {
            _core->setHost(nullptr);
            _core->stop();
        }
        _host.reset();
        _core.reset();
        std::filesystem::remove_all(_dir);
    }

    void sendCube() {
        nubuck::v1::Envelope create;
        create.mutable_create_mesh()->set_mesh(1);
        _peer->send(create);
        nubuck::v1::Envelope diff;
        auto* graph = diff.mutable_graph_diff();
        graph->set_mesh(1);
        graph->set_reset(true);
        const double positions[] = {-0.5, -0.5, -0.5, 0.5,  -0.5, -0.5, 0.5, 0.5,
                                    -0.5, -0.5, 0.5,  -0.5, -0.5, -0.5, 0.5, 0.5,
                                    -0.5, 0.5,  0.5,  0.5,  0.5,  -0.5, 0.5, 0.5};
        for (double p : positions) {
            graph->mutable_added_vertices()->add_positions(p);
        }
        const std::uint32_t cycles[] = {0, 3, 2, 1, 4, 5, 6, 7, 0, 1, 5, 4,
                                        2, 3, 7, 6, 1, 2, 6, 5, 0, 4, 7, 3};
        graph->mutable_added_faces()->set_uniform_size(4);
        for (std::uint32_t v : cycles) {
            graph->mutable_added_faces()->add_vertex_ids(v);
        }
        _peer->send(diff);
    }

    std::optional<nubuck::v1::QueryReply> ask(nubuck::v1::Query query) {
        const std::uint32_t number = ++_queries;
        query.set_query(number);
        nubuck::v1::Envelope envelope;
        *envelope.mutable_query() = std::move(query);
        _peer->send(envelope);
        const auto reply = _peer->waitFor([number](const nubuck::v1::Envelope& e) {
            return e.has_query_reply() && e.query_reply().query() == number;
        });
        if (!reply) {
            return std::nullopt;
        }
        return reply->query_reply();
    }

    std::filesystem::path _dir;
    std::unique_ptr<ViewerCore> _core;
    std::unique_ptr<HeadlessHost> _host;
    std::unique_ptr<testing::ProtocolPeer> _peer;
    std::uint32_t _queries = 0;
};

TEST_F(HeadlessHostTest, ScreenshotQueryWritesAndReturnsThePng) {
    sendCube();
    nubuck::v1::Query query;
    auto* shot = query.mutable_screenshot();
    shot->set_width(320);
    shot->set_height(240);
    shot->set_path((_dir / "cube.png").string());
    shot->set_return_png(true);
    const auto reply = ask(query);
    ASSERT_TRUE(reply.has_value());
    ASSERT_TRUE(reply->error().empty()) << reply->error();
    EXPECT_EQ(reply->screenshot().width(), 320u);
    const std::string& png = reply->screenshot().png();
    QImage image;
    ASSERT_TRUE(image.loadFromData(reinterpret_cast<const uchar*>(png.data()), int(png.size())));
    EXPECT_EQ(image.size(), QSize(320, 240));
    // The cube is framed: the middle is not background.
    EXPECT_NE(image.pixelColor(160, 120), image.pixelColor(2, 2));
    const QImage onDisk(QString::fromStdString((_dir / "cube.png").string()));
    EXPECT_EQ(onDisk.size(), QSize(320, 240));
}

TEST_F(HeadlessHostTest, SvgScreenshotIsAVectorDrawingOfTheSameView) {
    sendCube();
    nubuck::v1::Query query;
    auto* shot = query.mutable_screenshot();
    shot->set_width(320);
    shot->set_height(240);
    shot->set_path((_dir / "cube.svg").string());
    shot->set_return_png(true);
    shot->set_format(nubuck::v1::IMAGE_FORMAT_SVG);
    const auto reply = ask(query);
    ASSERT_TRUE(reply.has_value());
    ASSERT_TRUE(reply->error().empty()) << reply->error();
    EXPECT_EQ(reply->screenshot().width(), 320u);
    EXPECT_TRUE(reply->screenshot().png().empty());
    const std::string& svg = reply->screenshot().svg();
    EXPECT_NE(svg.find("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"320\" height=\"240\""),
              std::string::npos);
    // The framed cube: its front faces are polygons, its visible edges lines.
    EXPECT_NE(svg.find("<polygon"), std::string::npos);
    EXPECT_NE(svg.find("<line"), std::string::npos);
    std::ifstream file(_dir / "cube.svg");
    const std::string onDisk((std::istreambuf_iterator<char>(file)), {});
    EXPECT_EQ(onDisk, svg);

    nubuck::v1::Envelope bad;
    bad.mutable_query()->set_query(++_queries);
    bad.mutable_query()->mutable_screenshot()->set_return_png(true);
    bad.mutable_query()->mutable_screenshot()->set_format(nubuck::v1::ImageFormat(7));
    _peer->send(bad);
    const auto refusal =
        _peer->waitFor([](const nubuck::v1::Envelope& e) { return e.has_error(); });
    ASSERT_TRUE(refusal.has_value());
    EXPECT_NE(refusal->error().message().find("image format"), std::string::npos)
        << refusal->error().message();
}

TEST_F(HeadlessHostTest, SetCameraThenCameraQuery) {
    sendCube();
    nubuck::v1::Envelope set;
    auto* camera = set.mutable_set_camera()->mutable_camera();
    camera->mutable_eye()->set_z(4.0);
    camera->mutable_up()->set_y(1.0);
    camera->set_fov_y_degrees(30.0);
    camera->set_orthographic(true);
    _peer->send(set);
    nubuck::v1::Query query;
    query.mutable_camera();
    const auto reply = ask(query);
    ASSERT_TRUE(reply.has_value());
    ASSERT_TRUE(reply->error().empty()) << reply->error();
    EXPECT_NEAR(reply->camera().eye().z(), 4.0, 1e-5);
    EXPECT_NEAR(reply->camera().fov_y_degrees(), 30.0, 1e-4);
    EXPECT_TRUE(reply->camera().orthographic());
}

TEST_F(HeadlessHostTest, BadScreenshotRequestsGetAnError) {
    // Half a size: refused, by the core's validation (Error) or by the host (reply error).
    nubuck::v1::Envelope envelope;
    envelope.mutable_query()->set_query(++_queries);
    envelope.mutable_query()->mutable_screenshot()->set_width(0);
    envelope.mutable_query()->mutable_screenshot()->set_height(10);
    _peer->send(envelope);
    const std::uint32_t number = _queries;
    const auto refusal = _peer->waitFor([number](const nubuck::v1::Envelope& e) {
        return e.has_error() || (e.has_query_reply() && e.query_reply().query() == number);
    });
    ASSERT_TRUE(refusal.has_value());
    const std::string message =
        refusal->has_error() ? refusal->error().message() : refusal->query_reply().error();
    EXPECT_FALSE(message.empty());

    // A folder that does not exist: the host's error names the path.
    nubuck::v1::Query query;
    query.mutable_screenshot()->set_width(64);
    query.mutable_screenshot()->set_height(64);
    query.mutable_screenshot()->set_path((_dir / "no-such-dir" / "x.png").string());
    const auto reply = ask(query);
    ASSERT_TRUE(reply.has_value());
    EXPECT_NE(reply->error().find("no-such-dir"), std::string::npos) << reply->error();
}

// The camera of a video (frameOnce) frames the first image with content and keeps it while
// the content moves; screenshots (the default) frame each image anew.
TEST(HeadlessHostFraming, FrameOnceKeepsTheFirstFramingWhileContentMoves) {
    for (const bool once : {true, false}) {
        World world;
        HeadlessHostOptions options;
        options.frameOnce = once;
        std::string error;
        auto host = HeadlessHost::create(world, options, error);
        ASSERT_NE(host, nullptr) << error;
        const glm::ivec2 size{64, 48};
        ASSERT_TRUE(host->renderImage(size, error)) << error;  // empty: nothing to frame
        const MeshKey key{ClientInstance{1}, 1};
        world.clientConnected(key.owner, "framing");
        ASSERT_FALSE(world.createMesh(key, MeshPropertiesUpdate{}));
        const double positions[] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
        const std::uint32_t triangle[] = {0, 1, 2};
        GraphDiffView diff;
        diff.reset = true;
        diff.addedVertices.positions = positions;
        diff.addedFaces.uniformSize = 3;
        diff.addedFaces.vertexIds = triangle;
        ASSERT_FALSE(world.applyGraphDiff(key, diff));
        ASSERT_TRUE(host->renderImage(size, error)) << error;
        const glm::dvec3 framedEye = host->camera()->eye;
        const std::uint32_t moved[] = {1};
        const double far[] = {40, 0, 0};
        GraphDiffView move;
        move.movedVertices.ids = moved;
        move.movedVertices.positions = far;
        ASSERT_FALSE(world.applyGraphDiff(key, move));
        ASSERT_TRUE(host->renderImage(size, error)) << error;
        if (once) {
            EXPECT_EQ(host->camera()->eye, framedEye);
        } else {
            EXPECT_NE(host->camera()->eye, framedEye);
        }
    }
}

// `nubuck --headless --grid`: every image has the ground grid and the axes; without the
// option none has (the golden images are rendered without it).
TEST(HeadlessHostGrid, TheGridOptionDrawsTheGridAndAxesInEveryImage) {
    World world;
    std::vector<std::uint8_t> pixels[2];
    for (const bool grid : {false, true}) {
        HeadlessHostOptions options;
        options.grid = grid;
        std::string error;
        auto host = HeadlessHost::create(world, options, error);
        ASSERT_NE(host, nullptr) << error;
        const auto image = host->renderImage({64, 48}, error);
        ASSERT_TRUE(image) << error;
        pixels[grid] = image->pixels;
        long long red = 0;  // the x axis
        for (std::size_t p = 0; p + 3 < image->pixels.size(); p += 4) {
            red +=
                image->pixels[p] > 150 && image->pixels[p + 1] < 110 && image->pixels[p + 2] < 110;
        }
        EXPECT_EQ(red > 0, grid) << red << " red pixels";
    }
    EXPECT_NE(pixels[0], pixels[1]);
}

}  // namespace
}  // namespace nb::viewer::headless
