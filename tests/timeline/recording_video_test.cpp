// Video export end to end: a real client's run is recorded against a real viewer, then
// `nubuck-replay --video` has the real viewer render it offline into MP4 (H.264) and WebM
// (VP9). The files are decoded with libavformat/libavcodec: the frame count follows the
// recording's length (ceil(duration * fps) + 1), size and frame rate are the ones asked
// for, and the first and the last frame match headless screenshots of the world
// at those times (the recording cut at that time, replayed into `nubuck --headless
// --screenshot`). Bad video arguments are refused before any work, and no file is made.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>
#include <thread>
#include <vector>

#include <stdlib.h>

#include "child_process.h"
#include "decoded_video.h"
#include "image_compare.h"
#include "nb/nb.h"

namespace nb {
namespace {

using testsupport::ChildProcess;
using testsupport::requiredEnv;
using testsupport::TempDir;
using viewer::render::RgbaImage;
using viewer::render::testing::compareImages;
using viewer::render::testing::ImageTolerance;
using namespace std::chrono_literals;

constexpr int kWidth = 320;
constexpr int kHeight = 240;
constexpr int kFps = 30;

// The golden-image tolerance of tests/render (10 per channel, 0.5% of the pixels) is for
// one renderer against itself; a lossy codec at its quality setting (H.264 CRF 18, VP9
// CRF 24, both yuv420p) also smears each one-pixel black edge over the 2x2 block of its
// chroma samples and rings beside it. Measured at 320x240 on the fan: H.264 has 4.2% of the
// pixels off by more than 10, 1.0% by more than 32 (worst 80), all on the edges and vertex
// discs; flat areas stay within 4. So a channel may differ by 32 on at most 2% of the
// pixels: twice what was measured, and far below what tells the frames apart (the first
// and the last frame differ in over a third of the image; checked below).
const ImageTolerance kVideoTolerance{32, 0.02, -1};

// One record of a recording file (libnbclient's format, proto/PROTOCOL.md "Recordings").
struct Record {
    std::uint64_t atMicros = 0;
    std::string bytes;  // the whole record: time, length, body
};

struct RecordingFile {
    std::string header;  // magic and client name lines
    std::vector<Record> records;
};

RecordingFile readRecording(const std::string& path) {
    RecordingFile file;
    std::ifstream in(path, std::ios::binary);
    std::string magic, name;
    std::getline(in, magic);
    std::getline(in, name);
    file.header = magic + "\n" + name + "\n";
    for (;;) {
        std::array<unsigned char, 12> head{};
        if (!in.read(reinterpret_cast<char*>(head.data()), 12))
            break;
        Record r;
        std::uint32_t length = 0;
        for (int i = 0; i < 8; ++i)
            r.atMicros |= std::uint64_t(head[i]) << (8 * i);
        for (int i = 0; i < 4; ++i)
            length |= std::uint32_t(head[8 + i]) << (8 * i);
        std::string body(length, '\0');
        in.read(body.data(), length);
        r.bytes.assign(reinterpret_cast<const char*>(head.data()), 12);
        r.bytes += body;
        file.records.push_back(std::move(r));
    }
    return file;
}

// The recording cut after the messages recorded up to `sinceFirstMicros` after the first.
void writeCut(const RecordingFile& file, std::uint64_t sinceFirstMicros, const std::string& path) {
    std::ofstream out(path, std::ios::binary);
    out << file.header;
    for (const Record& r : file.records) {
        if (r.atMicros - file.records.front().atMicros <= sinceFirstMicros)
            out << r.bytes;
    }
}

// The run: a square fan of four faces around a centre vertex and a step checkpoint; the
// centre moves (inside the square, so the framing stays), the faces blend to new colours (an
// animation the client waits for), and the centre moves once more.
void recordRun(const std::string& endpoint, const std::string& file) {
    ConnectOptions options;
    options.endpoint = endpoint;
    options.clientName = "video-run";
    options.recordPath = file;
    Result<Session> connected = Session::tryConnect(options);
    ASSERT_TRUE(connected) << connected.error().message;
    Session& session = connected.value();
    Graph graph;
    const VertexId corners[4] = {graph.addVertex(Vec3{-1, -1, 0}), graph.addVertex(Vec3{1, -1, 0}),
                                 graph.addVertex(Vec3{1, 1, 0}), graph.addVertex(Vec3{-1, 1, 0})};
    const VertexId centre = graph.addVertex(Vec3{0, 0, 0});
    std::vector<FaceId> faces;
    for (int k = 0; k < 4; ++k) {
        faces.push_back(graph.addFace({corners[k], corners[(k + 1) % 4], centre}));
        graph.setColor(faces.back(), Color{0.2f, 0.3f, 0.9f, 1});
    }
    MeshProperties properties;
    properties.name = "fan";
    const MeshId mesh = session.createMesh(graph, properties);
    // A step checkpoint (answered by the recording viewer at once): a point in time of the
    // video, where nothing waits.
    ASSERT_TRUE(session.tryStep({"build", "the fan", 1}));
    ASSERT_TRUE(session.trySync());
    std::this_thread::sleep_for(300ms);
    graph.setPosition(centre, Vec3{0.6, 0.5, 0});
    session.updateMesh(mesh, graph);
    ASSERT_TRUE(session.trySync());
    std::this_thread::sleep_for(300ms);
    const std::vector<Color> targets(4, Color{0.95f, 0.6f, 0.1f, 1});
    Animation blend;
    blend.blendColors(mesh, faces, targets).fixedTime(0.4);
    session.animate(blend);
    Result<void> waited = session.tryWaitForAnimations();
    ASSERT_TRUE(waited) << waited.error().message;
    std::this_thread::sleep_for(100ms);
    graph.setPosition(centre, Vec3{-0.5, -0.4, 0});
    for (FaceId f : faces)
        graph.setColor(f, Color{0.95f, 0.6f, 0.1f, 1});
    session.updateMesh(mesh, graph);
    ASSERT_TRUE(session.trySync());
}

struct ProgramRun {
    int code = -1;
    std::string output;
};

ProgramRun runProgram(const std::string& program, const std::vector<std::string>& args,
                      const std::string& log, const std::vector<std::string>& environment = {}) {
    ChildProcess p(program, args, log, environment);
    const std::optional<int> code = p.wait(120s);
    EXPECT_TRUE(code.has_value()) << p.output();
    return {code.value_or(-1), p.output()};
}

class RecordingVideoTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        dir = new TempDir();
        recording = dir->path() + "/run.nbrec";
        ChildProcess viewer = testsupport::startViewer(*dir, dir->endpoint("recorder"));
        recordRun(dir->endpoint("recorder"), recording);
    }
    static void TearDownTestSuite() {
        delete dir;
        dir = nullptr;
    }

    static std::string replayBinary() { return requiredEnv("NUBUCK_BIN_DIR") + "/nubuck-replay"; }

    // A headless screenshot of the world the recording `file` builds (replayed at its pace,
    // so its animation ends as it did).
    static RgbaImage screenshotOf(const std::string& file, const std::string& name) {
        const std::string png = dir->path() + "/" + name + ".png";
        const std::string endpoint = dir->endpoint(name);
        ChildProcess viewer = testsupport::startViewer(
            *dir, endpoint, false,
            {"--screenshot", png, "--size", std::to_string(kWidth) + "x" + std::to_string(kHeight),
             "--timeout", "60"});
        const ProgramRun replay = runProgram(replayBinary(), {file, "--viewer", endpoint},
                                             dir->path() + "/" + name + ".log");
        EXPECT_EQ(replay.code, 0) << replay.output;
        EXPECT_EQ(viewer.wait(60s), std::optional<int>(0)) << viewer.output();
        std::string error;
        auto image = viewer::render::readPng(png, error);
        EXPECT_TRUE(image) << error;
        RgbaImage result = image.value_or(RgbaImage{});
        for (std::size_t i = 3; i < result.pixels.size(); i += 4)
            result.pixels[i] = 255;  // video has no alpha
        return result;
    }

    static TempDir* dir;
    static std::string recording;
};

TempDir* RecordingVideoTest::dir = nullptr;
std::string RecordingVideoTest::recording;

std::int64_t expectedFrames(const RecordingFile& file, int fps) {
    const std::int64_t duration =
        std::int64_t(file.records.back().atMicros - file.records.front().atMicros);
    return (duration * fps + 999999) / 1000000 + 1;
}

void expectMatches(const RgbaImage& frame, const RgbaImage& screenshot, const char* what) {
    const auto c = compareImages(frame, screenshot, kVideoTolerance);
    EXPECT_TRUE(c.passes(kVideoTolerance))
        << what << ": " << c.differingPixels << " pixels differ (" << c.differingFraction * 100
        << "%), worst channel " << c.maxChannelDifference << ", same size " << c.sameSize;
}

// How far the faces' red channel went from `before` to `after` in `during`, averaged over
// the pixels of the blue faces of `before`.
double colourProgress(const RgbaImage& before, const RgbaImage& during, const RgbaImage& after) {
    double moved = 0, whole = 0;
    for (int y = 0; y < before.height; ++y) {
        for (int x = 0; x < before.width; ++x) {
            const std::uint8_t* b = before.pixel(x, y);
            if (int(b[2]) <= int(b[0]) + 60)
                continue;  // background, an edge or a vertex
            moved += double(during.pixel(x, y)[0]) - double(b[0]);
            whole += double(after.pixel(x, y)[0]) - double(b[0]);
        }
    }
    return whole > 0 ? moved / whole : -1.0;
}

class RecordingVideoFormatTest : public RecordingVideoTest,
                                 public ::testing::WithParamInterface<const char*> {};

TEST_P(RecordingVideoFormatTest, DecodesWithTheRecordingsFramesSizeRateAndPictures) {
    const std::string extension = GetParam();
    const std::string out = dir->path() + "/run" + extension;
    const ProgramRun run = runProgram(
        replayBinary(),
        {recording, "--video", out, "--size",
         std::to_string(kWidth) + "x" + std::to_string(kHeight), "--fps", std::to_string(kFps)},
        dir->path() + "/video" + extension + ".log");
    ASSERT_EQ(run.code, 0) << run.output;
    const RecordingFile file = readRecording(recording);
    ASSERT_GE(file.records.size(), 6u);
    const std::int64_t frames = expectedFrames(file, kFps);
    EXPECT_NE(
        run.output.find("video frame " + std::to_string(frames) + "/" + std::to_string(frames)),
        std::string::npos)
        << run.output;

    // A frame between the first move (0.3 s in) and the animation (0.3 s later): one frame
    // after the move's time.
    const std::uint64_t first = file.records.front().atMicros;
    std::uint64_t moveMicros = 0;
    for (const Record& r : file.records) {
        if (r.atMicros - first > 200000) {
            moveMicros = r.atMicros - first;
            break;
        }
    }
    ASSERT_GT(moveMicros, 0u);
    const std::int64_t middle = std::int64_t((moveMicros * kFps + 999999) / 1000000) + 1;
    ASSERT_LT(middle, frames);
    // The colour animation (0.4 s) came the next 0.3 s later; a frame near its half and
    // one just after its end (the client waited for it, then 0.1 s, before moving again).
    std::uint64_t animationMicros = 0;
    for (const Record& r : file.records) {
        if (r.atMicros - first > moveMicros + 200000) {
            animationMicros = r.atMicros - first;
            break;
        }
    }
    ASSERT_GT(animationMicros, 0u);
    const std::int64_t during = std::int64_t(((animationMicros + 200000) * kFps) / 1000000);
    const std::int64_t after = std::int64_t(((animationMicros + 400000) * kFps + 999999) / 1000000);
    const double expectedProgress = (double(during) / kFps - double(animationMicros) * 1e-6) / 0.4;

    testsupport::DecodedVideo video;
    std::string error;
    ASSERT_TRUE(testsupport::decodeVideo(out, {middle, during, after}, video, error)) << error;
    ASSERT_EQ(video.picked.size(), 3u);
    // The blend is linear in time and the faces' shading is linear in their colour, so over
    // the faces the red channel has moved by the animation's progress at that frame's time.
    const double progress =
        colourProgress(video.picked[middle], video.picked[during], video.picked[after]);
    EXPECT_NEAR(progress, expectedProgress, 0.05)
        << "frame " << during << " at " << double(during) / kFps << " s, animation at "
        << double(animationMicros) * 1e-6 << " s";
    EXPECT_EQ(video.codec, extension == ".mp4" ? "h264" : "vp9");
    EXPECT_EQ(video.width, kWidth);
    EXPECT_EQ(video.height, kHeight);
    EXPECT_EQ(video.frameRateNum, kFps * video.frameRateDen)
        << video.frameRateNum << "/" << video.frameRateDen;
    EXPECT_EQ(video.frames, frames);

    // The first frame: the world after the first message; the last: after all of them.
    // The first frame: the world after the first message (an empty mesh); the middle one:
    // after the move; the last: after every message, the animation's colours in place.
    const std::string tag = extension.substr(1);
    const std::string firstCut = dir->path() + "/first-" + tag + ".nbrec";
    writeCut(file, 0, firstCut);
    const std::string middleCut = dir->path() + "/middle-" + tag + ".nbrec";
    writeCut(file, std::uint64_t(middle) * 1000000 / kFps, middleCut);
    const RgbaImage firstShot = screenshotOf(firstCut, "first-" + tag);
    const RgbaImage middleShot = screenshotOf(middleCut, "middle-" + tag);
    const RgbaImage lastShot = screenshotOf(recording, "last-" + tag);
    expectMatches(video.first, firstShot, "first frame");
    ASSERT_EQ(video.picked.count(middle), 1u);
    expectMatches(video.picked[middle], middleShot, "middle frame");
    expectMatches(video.last, lastShot, "last frame");
    // The three differ, so no comparison passes by accident.
    EXPECT_FALSE(compareImages(firstShot, middleShot, kVideoTolerance).passes(kVideoTolerance));
    EXPECT_FALSE(compareImages(middleShot, lastShot, kVideoTolerance).passes(kVideoTolerance));
}

INSTANTIATE_TEST_SUITE_P(Containers, RecordingVideoFormatTest, ::testing::Values(".mp4", ".webm"),
                         [](const auto& test) { return std::string(test.param + 1); });

struct BadArguments {
    const char* name;
    std::vector<std::string> args;  // after the recording; "@" is the temporary folder
    const char* message;            // part of the error
    const char* file;               // what must not exist afterwards ("" for none)

    friend void PrintTo(const BadArguments& bad, std::ostream* out) { *out << bad.name; }
};

class RecordingVideoArgumentsTest : public RecordingVideoTest,
                                    public ::testing::WithParamInterface<BadArguments> {};

TEST_P(RecordingVideoArgumentsTest, AreRefusedBeforeAnyWork) {
    const BadArguments& bad = GetParam();
    std::vector<std::string> args{recording};
    for (std::string a : bad.args) {
        if (a.rfind("@", 0) == 0)
            a = dir->path() + a.substr(1);
        args.push_back(a);
    }
    const auto start = std::chrono::steady_clock::now();
    const ProgramRun run =
        runProgram(replayBinary(), args, dir->path() + "/bad-" + bad.name + ".log");
    EXPECT_EQ(run.code, 2) << run.output;
    EXPECT_NE(run.output.find(bad.message), std::string::npos) << run.output;
    // Refused at once: nothing was rendered (the recording alone is over a second long).
    EXPECT_LT(std::chrono::steady_clock::now() - start, 5s);
    EXPECT_EQ(run.output.find("video frame"), std::string::npos) << run.output;
    if (*bad.file) {
        std::string path = bad.file;
        if (path.rfind("@", 0) == 0)
            path = dir->path() + path.substr(1);
        EXPECT_FALSE(std::filesystem::exists(path)) << path;
    }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, RecordingVideoArgumentsTest,
    ::testing::Values(
        BadArguments{
            "avi", {"--video", "@/out.avi"}, "unknown video container '.avi'", "@/out.avi"},
        BadArguments{"no_extension", {"--video", "@/out"}, "unknown video container", "@/out"},
        BadArguments{
            "odd_size", {"--video", "@/odd.mp4", "--size", "1921x1080"}, "is odd", "@/odd.mp4"},
        BadArguments{"fps_zero", {"--video", "@/zero.mp4", "--fps", "0"}, "--fps", "@/zero.mp4"},
        BadArguments{
            "fps_too_high", {"--video", "@/fast.webm", "--fps", "1000"}, "--fps", "@/fast.webm"},
        BadArguments{"unwritable", {"--video", "/proc/x.mp4"}, "cannot write /proc/x.mp4", ""},
        BadArguments{
            "no_folder", {"--video", "@/missing/out.mp4"}, "does not exist", "@/missing/out.mp4"},
        BadArguments{"size_without_video", {"--size", "640x480"}, "options of --video", ""},
        BadArguments{"video_and_viewer",
                     {"--video", "@/v.mp4", "--viewer", "ipc:///tmp/none"},
                     "renders offline",
                     "@/v.mp4"}),
    [](const auto& test) { return std::string(test.param.name); });

TEST_F(RecordingVideoTest, ABrokenOrEndlessRecordingOrAMissingViewerIsNamedAndLeavesNoFile) {
    const std::string garbage = dir->path() + "/garbage.nbrec";
    std::ofstream(garbage) << "hello\n";
    const std::string out = dir->path() + "/garbage.mp4";
    ProgramRun run =
        runProgram(replayBinary(), {garbage, "--video", out}, dir->path() + "/garbage.log");
    EXPECT_EQ(run.code, 1) << run.output;
    EXPECT_NE(run.output.find("not a Nubuck recording"), std::string::npos) << run.output;
    EXPECT_FALSE(std::filesystem::exists(out));

    // A recording whose second message is dated ~35 years on (a corrupt time): refused
    // instead of rendering for ever.
    RecordingFile file = readRecording(recording);
    ASSERT_GE(file.records.size(), 2u);
    const std::uint64_t late = std::uint64_t(1) << 50;
    for (int i = 0; i < 8; ++i)
        file.records[1].bytes[i] = char((late >> (8 * i)) & 0xFF);
    const std::string endless = dir->path() + "/endless.nbrec";
    {
        std::ofstream cut(endless, std::ios::binary);
        cut << file.header << file.records[0].bytes << file.records[1].bytes;
    }
    run = runProgram(replayBinary(), {endless, "--video", out}, dir->path() + "/endless.log");
    EXPECT_EQ(run.code, 1) << run.output;
    EXPECT_NE(run.output.find("longer than a video of it may be"), std::string::npos) << run.output;
    EXPECT_FALSE(std::filesystem::exists(out));

    // The test environment names the viewer; a child inherits this process's environment.
    const std::string viewer = requiredEnv("NUBUCK_VIEWER_BINARY");
    ::setenv("NUBUCK_VIEWER_BINARY", (dir->path() + "/no-such-nubuck").c_str(), 1);
    run = runProgram(replayBinary(), {recording, "--video", out}, dir->path() + "/noviewer.log");
    ::setenv("NUBUCK_VIEWER_BINARY", viewer.c_str(), 1);
    EXPECT_EQ(run.code, 1) << run.output;
    EXPECT_NE(run.output.find("NUBUCK_VIEWER_BINARY"), std::string::npos) << run.output;
    EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace nb
