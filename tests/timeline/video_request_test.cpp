// A client asks a real headless viewer for a video of its own run (Session::trySaveVideo,
// Query.video): the file decodes with libavformat with the frames, size and rate the
// reply names ((to - from + 1) steps, round(step_secs * fps) frames each), its frames show
// the steps (a range's first and last frame differ where the step moved the mesh), and
// bad arguments get a reply error that names them, at once and without a file.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <ostream>
#include <string>

#include "child_process.h"
#include "decoded_video.h"
#include "image_compare.h"
#include "nb/nb.h"

namespace nb {
namespace {

using testsupport::ChildProcess;
using testsupport::TempDir;
using viewer::render::testing::compareImages;
using viewer::render::testing::ImageTolerance;
using namespace std::chrono_literals;

constexpr std::uint32_t kWidth = 320;
constexpr std::uint32_t kHeight = 240;

class VideoRequestTest : public ::testing::Test {
protected:
    void SetUp() override {
        viewer.emplace(testsupport::startViewer(dir, dir.endpoint("viewer")));
        ConnectOptions options;
        options.endpoint = dir.endpoint("viewer");
        options.clientName = "video-request";
        Result<Session> connected = Session::tryConnect(options);
        ASSERT_TRUE(connected) << connected.error().message;
        session.emplace(std::move(connected.value()));
    }

    // Three steps: a square fan is built, its centre moves far, its faces turn orange.
    void runThreeSteps() {
        Graph graph;
        const VertexId corners[4] = {
            graph.addVertex(Vec3{-1, -1, 0}), graph.addVertex(Vec3{1, -1, 0}),
            graph.addVertex(Vec3{1, 1, 0}), graph.addVertex(Vec3{-1, 1, 0})};
        const VertexId centre = graph.addVertex(Vec3{0, 0, 0});
        std::vector<FaceId> faces;
        for (int k = 0; k < 4; ++k)
            faces.push_back(graph.addFace({corners[k], corners[(k + 1) % 4], centre}));
        const MeshId mesh = session->createMesh(graph);
        ASSERT_TRUE(session->tryStep({"build", "the fan", 1}));
        graph.setPosition(centre, Vec3{0.9, 0.9, 0});
        session->updateMesh(mesh, graph);
        ASSERT_TRUE(session->tryStep({"move", "the centre", 2}));
        for (FaceId f : faces)
            graph.setColor(f, Color{0.95f, 0.6f, 0.1f, 1});
        session->updateMesh(mesh, graph);
        ASSERT_TRUE(session->tryStep({"paint", "the faces", 3}));
    }

    TempDir dir;
    std::optional<ChildProcess> viewer;
    std::optional<Session> session;
};

TEST_F(VideoRequestTest, TheRunsVideoDecodesWithTheStepsFramesSizeAndRate) {
    runThreeSteps();
    const std::string out = dir.path() + "/run.mp4";
    VideoRequest request{out, kWidth, kHeight, 10};
    request.stepSecs = 0.5;  // 5 frames per step
    Result<Video> video = session->trySaveVideo(request);
    ASSERT_TRUE(video) << video.error().message;
    EXPECT_EQ(video.value().path, out);
    EXPECT_EQ(video.value().fromStep, 0u);  // the whole history: from the empty world
    EXPECT_GE(video.value().toStep, 3u);
    EXPECT_EQ(video.value().frames,
              std::uint64_t(video.value().toStep - video.value().fromStep + 1) * 5);

    testsupport::DecodedVideo decoded;
    std::string error;
    ASSERT_TRUE(testsupport::decodeVideo(out, {}, decoded, error)) << error;
    EXPECT_EQ(decoded.codec, "h264");
    EXPECT_EQ(decoded.width, int(kWidth));
    EXPECT_EQ(decoded.height, int(kHeight));
    EXPECT_EQ(decoded.frameRateNum, 10 * decoded.frameRateDen);
    EXPECT_EQ(decoded.frames, std::int64_t(video.value().frames));
}

TEST_F(VideoRequestTest, ARangeShowsItsFirstAndLastStep) {
    runThreeSteps();
    ASSERT_TRUE(session->trySync());
    const std::string out = dir.path() + "/range.webm";
    VideoRequest request{out, kWidth, kHeight, 4};
    Result<Video> all = session->trySaveVideo({dir.path() + "/all.mp4", kWidth, kHeight, 4});
    ASSERT_TRUE(all) << all.error().message;
    // The last two steps: the moved centre, then the painted faces.
    request.fromStep = all.value().toStep - 1;
    request.toStep = all.value().toStep;
    Result<Video> video = session->trySaveVideo(request);
    ASSERT_TRUE(video) << video.error().message;
    EXPECT_EQ(video.value().frames, 8u);  // 2 steps of 1 s at 4 fps

    testsupport::DecodedVideo decoded;
    std::string error;
    ASSERT_TRUE(testsupport::decodeVideo(out, {3, 4}, decoded, error)) << error;
    EXPECT_EQ(decoded.codec, "vp9");
    EXPECT_EQ(decoded.frames, 8);
    const ImageTolerance sameStep{32, 0.02, -1};
    // Frames of one step are alike; the painted faces tell the two steps apart.
    EXPECT_TRUE(compareImages(decoded.first, decoded.picked.at(3), sameStep).passes(sameStep));
    EXPECT_TRUE(compareImages(decoded.picked.at(4), decoded.last, sameStep).passes(sameStep));
    const auto across = compareImages(decoded.first, decoded.last, sameStep);
    EXPECT_GT(across.differingFraction, 0.05) << across.differingPixels << " pixels differ";
}

// A step whose animation ran is played in the video at the animation's times: it gets
// as many frames as the play lasted (more than the step's own), and its frames between
// show the blend part of the way.
TEST_F(VideoRequestTest, AnAnimatedStepPlaysItsAnimation) {
    Graph graph;
    const VertexId corners[4] = {graph.addVertex(Vec3{-1, -1, 0}), graph.addVertex(Vec3{1, -1, 0}),
                                 graph.addVertex(Vec3{1, 1, 0}), graph.addVertex(Vec3{-1, 1, 0})};
    std::vector<FaceId> faces{graph.addFace({corners[0], corners[1], corners[2], corners[3]})};
    graph.setColor(faces[0], Color{0.1f, 0.2f, 0.9f, 1});
    const MeshId mesh = session->createMesh(graph);
    ASSERT_TRUE(session->tryStep({"build", "the square", 1}));
    const std::vector<Color> targets{Color{0.95f, 0.6f, 0.1f, 1}};
    Animation blend;
    blend.blendColors(mesh, faces, targets).fixedTime(1.0);
    session->animate(blend);
    Result<void> waited = session->tryWaitForAnimations();
    ASSERT_TRUE(waited) << waited.error().message;
    ASSERT_TRUE(session->tryStep({"paint", "the square", 2}));

    const std::string out = dir.path() + "/played.mp4";
    VideoRequest request{out, kWidth, kHeight, 10};
    request.fromStep = 2;
    request.toStep = 2;
    request.stepSecs = 0.1;  // 1 frame for a step that did not play
    Result<Video> video = session->trySaveVideo(request);
    ASSERT_TRUE(video) << video.error().message;
    // The blend ran about 1 s (ticks of 50 ms): about ten frames more than the one.
    EXPECT_GE(video.value().frames, 8u);
    EXPECT_LE(video.value().frames, 13u);

    testsupport::DecodedVideo decoded;
    std::string error;
    const std::int64_t middle = std::int64_t(video.value().frames / 2);
    ASSERT_TRUE(testsupport::decodeVideo(out, {middle}, decoded, error)) << error;
    EXPECT_EQ(decoded.frames, std::int64_t(video.value().frames));
    // The face's red channel at the image centre: low at the start, high at the end, and
    // part of the way between.
    auto red = [](const viewer::render::RgbaImage& image) {
        return int(image.pixel(image.width / 2, image.height / 2)[0]);
    };
    const int first = red(decoded.first), between = red(decoded.picked.at(middle)),
              last = red(decoded.last);
    EXPECT_LT(first + 60, last) << first << " " << last;
    EXPECT_GT(between, first + 20) << first << " " << between << " " << last;
    EXPECT_LT(between, last - 20) << first << " " << between << " " << last;
}

struct BadRequest {
    const char* name;
    VideoRequest request;  // "@" in the path is the test's folder
    const char* message;
    friend void PrintTo(const BadRequest& bad, std::ostream* out) { *out << bad.name; }
};

class VideoRequestArgumentsTest : public VideoRequestTest,
                                  public ::testing::WithParamInterface<BadRequest> {};

TEST_P(VideoRequestArgumentsTest, IsRefusedAtOnceWithoutAFile) {
    runThreeSteps();
    VideoRequest request = GetParam().request;
    if (request.path.rfind("@", 0) == 0)
        request.path = dir.path() + request.path.substr(1);
    const auto start = std::chrono::steady_clock::now();
    Result<Video> video = session->trySaveVideo(request);
    ASSERT_FALSE(video);
    EXPECT_NE(video.error().message.find(GetParam().message), std::string::npos)
        << video.error().message;
    EXPECT_LT(std::chrono::steady_clock::now() - start, 3s);  // nothing was rendered
    if (!request.path.empty() && request.path.rfind("/proc", 0) != 0) {
        EXPECT_FALSE(std::filesystem::exists(request.path)) << request.path;
    }
    // The session goes on.
    EXPECT_TRUE(session->trySync());
}

INSTANTIATE_TEST_SUITE_P(
    Cases, VideoRequestArgumentsTest,
    ::testing::Values(
        BadRequest{"avi", {"@/out.avi"}, "unknown video container '.avi'"},
        BadRequest{"odd_size", {"@/odd.mp4", 321, 240}, "is odd"},
        BadRequest{"half_size", {"@/half.mp4", 320, 0}, "both be 0"},
        BadRequest{"fps_too_high", {"@/fast.mp4", 0, 0, 1000}, "frame rate 1000"},
        BadRequest{"unwritable", {"/proc/x.mp4"}, "cannot write /proc/x.mp4"},
        BadRequest{"no_folder", {"@/missing/out.mp4"}, "does not exist"},
        BadRequest{"no_path", {""}, "needs a path"},
        BadRequest{"empty_range", {"@/empty.mp4", 0, 0, 0, 3, 1}, "is empty"},
        BadRequest{"beyond_the_end", {"@/beyond.mp4", 0, 0, 0, 1, 99}, "not in the timeline"},
        BadRequest{"negative_step", {"@/neg.mp4", 0, 0, 0, 0, 0, -1.0}, "step_secs"}),
    [](const auto& test) { return std::string(test.param.name); });

}  // namespace
}  // namespace nb
