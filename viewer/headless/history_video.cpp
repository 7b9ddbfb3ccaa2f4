#include "viewer/headless/history_video.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>

#include "viewer/core/history.h"
#include "viewer/headless/headless_host.h"
#include "viewer/video/video_writer.h"

namespace nb::viewer::headless {

namespace {

// Shows again, when it goes, what the history showed when it came.
class ShownPositionGuard {
public:
    explicit ShownPositionGuard(History& history)
        : _history(history), _shown(history.shownPosition()) {}
    ~ShownPositionGuard() {
        if (!_shown || !_history.show(*_shown))
            _history.showLive();
    }
    ShownPositionGuard(const ShownPositionGuard&) = delete;
    ShownPositionGuard& operator=(const ShownPositionGuard&) = delete;

private:
    History& _history;
    std::optional<std::size_t> _shown;
};

}  // namespace

std::int64_t HistoryVideoOptions::framesPerStep() const {
    return std::max<std::int64_t>(1, std::llround(stepSecs * video.fps));
}

std::int64_t HistoryVideoOptions::framesOfStep(const History& history, std::size_t position) const {
    const std::int64_t playMicros = history.stepDuration(position).count();
    const std::int64_t playing = (playMicros * video.fps + 999999) / 1000000 + 1;
    return std::max(framesPerStep(), playMicros > 0 ? playing : 0);
}

std::int64_t HistoryVideoOptions::frameCount(const History& history) const {
    std::int64_t n = 0;
    for (std::size_t p = fromPosition; p <= toPosition; ++p)
        n += framesOfStep(history, p);
    return n;
}

bool checkHistoryVideo(const HistoryVideoOptions& options, const History& history,
                       std::string& error) {
    if (!options.video.validate(error))
        return false;
    if (!(options.stepSecs > 0.0) || options.stepSecs > HistoryVideoOptions::kMaxStepSecs) {
        error = "step duration " + std::to_string(options.stepSecs) +
                " s: a step is shown for more than 0 and at most 3600 s";
        return false;
    }
    if (!history.recording()) {
        error = "the timeline is off (h_memory_mib 0): there are no steps to render";
        return false;
    }
    const std::size_t first = history.firstPosition();
    const std::size_t last = history.lastPosition();
    if (last == first) {
        error = "the timeline holds no steps yet: nothing to render";
        return false;
    }
    if (options.fromPosition < first || options.toPosition > last) {
        error = "steps " + std::to_string(options.fromPosition) + ".." +
                std::to_string(options.toPosition) + " are not in the timeline (it holds " +
                std::to_string(first) + ".." + std::to_string(last) + ")";
        return false;
    }
    if (options.fromPosition > options.toPosition) {
        error = "the range " + std::to_string(options.fromPosition) + ".." +
                std::to_string(options.toPosition) + " is empty (from is after to)";
        return false;
    }
    return true;
}

bool historyVideoOptions(const VideoRequest& request, const History& history,
                         HistoryVideoOptions& options, std::string& error) {
    options.video.path = request.path;
    if (request.width != 0 || request.height != 0) {
        if (request.width == 0 || request.height == 0) {
            error = "video width and height must both be 0 (the default size) or both positive";
            return false;
        }
        // VideoOptions::validate names a size beyond its limit.
        options.video.widthPx = int(std::min<std::uint32_t>(request.width, 1u << 20));
        options.video.heightPx = int(std::min<std::uint32_t>(request.height, 1u << 20));
    }
    if (request.fps != 0)
        options.video.fps = int(std::min<std::uint32_t>(request.fps, 1u << 20));
    options.fromPosition = request.fromStep != 0 ? request.fromStep : history.firstPosition();
    options.toPosition = request.toStep != 0 ? request.toStep : history.lastPosition();
    if (request.stepSecs != 0.0)
        options.stepSecs = request.stepSecs;
    return checkHistoryVideo(options, history, error);
}

std::optional<std::int64_t> renderHistoryVideo(History& history, const HistoryVideoOptions& options,
                                               std::string& error) {
    if (!checkHistoryVideo(options, history, error))
        return std::nullopt;
    ShownPositionGuard restore(history);
    if (!history.show(options.fromPosition, &error))
        return std::nullopt;
    HeadlessHostOptions hostOptions;
    hostOptions.frameOnce = true;
    hostOptions.samples = options.samples;
    // The past world stays the same object from position to position.
    std::unique_ptr<HeadlessHost> host =
        HeadlessHost::create(history.shownWorld(), hostOptions, error);
    if (!host) {
        error = "headless rendering is unavailable: " + error;
        return std::nullopt;
    }
    if (options.camera) {
        if (std::string e = host->setCamera(*options.camera, false); !e.empty()) {
            error = "camera: " + e;
            return std::nullopt;
        }
    }
    std::unique_ptr<video::VideoWriter> writer = video::VideoWriter::create(options.video, error);
    if (!writer)
        return std::nullopt;
    bool finished = false;
    struct RemoveUnlessFinished {
        std::unique_ptr<video::VideoWriter>& writer;
        const std::string& path;
        const bool& finished;
        ~RemoveUnlessFinished() {
            if (finished)
                return;
            writer.reset();
            std::error_code ignored;
            std::filesystem::remove(path, ignored);
        }
    } removeUnlessFinished{writer, options.video.path, finished};

    const glm::ivec2 size(options.video.widthPx, options.video.heightPx);
    const std::int64_t total = options.frameCount(history);
    std::optional<render::RgbaImage> image;
    std::int64_t done = 0;
    for (std::size_t position = options.fromPosition; position <= options.toPosition; ++position) {
        const std::chrono::microseconds play = history.stepDuration(position);
        const std::int64_t frames = options.framesOfStep(history, position);
        bool atEnd = false;
        for (std::int64_t k = 0; k < frames; ++k) {
            // Frames after the step's play are all alike: rendered once.
            const std::chrono::microseconds at(k * 1000000 / options.video.fps);
            if (!atEnd) {
                atEnd = at >= play;
                if (!(atEnd ? history.show(position, &error)
                            : history.showPlaying(position, at, &error)))
                    return std::nullopt;
                image = host->renderImage(size, error);
                if (!image) {
                    error = "step " + std::to_string(position) + ": " + error;
                    return std::nullopt;
                }
            }
            if (!writer->write(*image, error))
                return std::nullopt;
            ++done;
            if (options.progress && !options.progress(done, total)) {
                error = "cancelled: " + options.video.path + " was not written";
                return std::nullopt;
            }
        }
    }
    if (!writer->finish(error))
        return std::nullopt;
    finished = true;
    return done;
}

VideoResult saveHistoryVideo(const VideoRequest& request, History& history,
                             std::optional<CameraState> camera,
                             std::function<bool(std::int64_t, std::int64_t)> progress) {
    VideoResult result;
    HistoryVideoOptions options;
    if (!historyVideoOptions(request, history, options, result.error))
        return result;
    options.camera = std::move(camera);
    options.progress = std::move(progress);
    const std::optional<std::int64_t> frames = renderHistoryVideo(history, options, result.error);
    if (!frames)
        return result;
    result.path = options.video.path;
    result.width = std::uint32_t(options.video.widthPx);
    result.height = std::uint32_t(options.video.heightPx);
    result.fps = std::uint32_t(options.video.fps);
    result.frames = std::uint64_t(*frames);
    result.fromStep = std::uint32_t(options.fromPosition);
    result.toStep = std::uint32_t(options.toPosition);
    return result;
}

}  // namespace nb::viewer::headless
