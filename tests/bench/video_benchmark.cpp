#include "video_benchmark.h"

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include "torus_mesh.h"
#include "torus_world.h"
#include "viewer/headless/headless_host.h"
#include "viewer/video/video_writer.h"
#include "viewer/world/world.h"

namespace nb::bench {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

void runVideoBenchmark(const BenchConfig& config, Report& report) {
    namespace v = nb::viewer;
    const char* name = "video.encode_overhead";
    const char* description = "1920x1080 H.264 frames/s / headless screenshot frames/s";
    auto fail = [&](const std::string& why) {
        report.notMeasured(name, description, "x", GoalKind::AtLeast, 0.5, why);
    };
    const glm::ivec2 size{1920, 1080};
    const TorusGrid grid = TorusGrid::withTriangles(config.videoTriangles);
    const std::vector<double> positions = grid.positions();
    const std::vector<std::uint32_t> triangles = grid.triangles();
    v::World world;
    if (const std::string e = addTriangleMesh(world, positions, triangles, {}); !e.empty())
        return fail(e);

    std::string error;
    v::headless::HeadlessHostOptions hostOptions;
    hostOptions.frameOnce = true;  // the same camera for every frame of both
    auto host = v::headless::HeadlessHost::create(world, hostOptions, error);
    if (!host)
        return fail("no headless rendering: " + error);
    const std::filesystem::path folder = std::filesystem::temp_directory_path() /
                                         ("nubuck-bench-video-" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder);
    struct Cleanup {
        std::filesystem::path folder;
        ~Cleanup() {
            std::error_code ignored;
            std::filesystem::remove_all(folder, ignored);
        }
    } cleanup{folder};
    // Warm up (programs compiled, buffers uploaded) before either is timed.
    if (!host->renderImage(size, error))
        return fail("render: " + error);

    const int frames = config.videoFrames;
    auto screenshots = [&]() -> std::optional<double> {
        const auto start = Clock::now();
        for (int i = 0; i < frames; ++i) {
            v::ScreenshotRequest request{std::uint32_t(size.x), std::uint32_t(size.y),
                                         (folder / "shot.png").string(), false,
                                         v::ImageFormat::Png};
            const v::ScreenshotResult result = host->takeScreenshot(request);
            if (!result.error.empty()) {
                error = "screenshot: " + result.error;
                return std::nullopt;
            }
        }
        return secondsSince(start);
    };
    auto video = [&]() -> std::optional<double> {
        v::video::VideoOptions options;
        options.path = (folder / "frames.mp4").string();
        options.widthPx = size.x;
        options.heightPx = size.y;
        options.fps = 30;
        const auto start = Clock::now();
        auto writer = v::video::VideoWriter::create(options, error);
        if (!writer)
            return std::nullopt;
        for (int i = 0; i < frames; ++i) {
            const auto image = host->renderImage(size, error);
            if (!image || !writer->write(*image, error))
                return std::nullopt;
        }
        if (!writer->finish(error))
            return std::nullopt;
        return secondsSince(start);
    };
    // Alternated, so a burst of load on the machine hits both alike; the best of each.
    double shotBest = 0, videoBest = 0;
    for (int round = 0; round < 2; ++round) {
        const std::optional<double> s = screenshots();
        if (!s)
            return fail(error);
        const std::optional<double> e = video();
        if (!e)
            return fail("video: " + error);
        shotBest = round == 0 ? *s : std::min(shotBest, *s);
        videoBest = round == 0 ? *e : std::min(videoBest, *e);
    }
    if (shotBest <= 0 || videoBest <= 0)
        return fail("a time was not positive");
    Figure f;
    f.name = name;
    f.description = description;
    f.value = shotBest / videoBest;  // (frames / video time) / (frames / screenshot time)
    f.unit = "x";
    f.baselineName = "headless screenshots (render + PNG file), same scene and size";
    f.baseline = frames / shotBest;
    f.baselineUnit = "frames/s";
    f.goalKind = GoalKind::AtLeast;
    f.goal = 0.5;
    f.note = std::to_string(frames) + " frames of a " + std::to_string(grid.triangleCount()) +
             "-triangle torus at 1920x1080, best of 2 rounds: video " +
             std::to_string(frames / videoBest) + " frames/s (libx264 veryfast, CRF 18), " +
             "screenshots " + std::to_string(frames / shotBest) + " frames/s";
    report.add(f);
}

}  // namespace nb::bench
