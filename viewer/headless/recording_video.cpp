#include "viewer/headless/recording_video.h"

#include <chrono>
#include <filesystem>
#include <memory>

#include "viewer/core/recording_player.h"
#include "viewer/core/viewer_core.h"
#include "viewer/headless/headless_host.h"
#include "viewer/video/video_writer.h"

namespace nb::viewer::headless {

namespace {

// ceil(duration * fps) + 1, in integers (microseconds times frames per second).
std::int64_t frameCountOf(std::chrono::microseconds duration, int fps) {
    return (duration.count() * fps + 999999) / 1000000 + 1;
}

// The time of frame `i`, exact to the nanosecond.
std::chrono::nanoseconds frameTime(std::int64_t i, int fps) {
    return std::chrono::nanoseconds(i * 1000000000 / fps);
}

bool animationEndsItself(const std::vector<AnimationSpec>& animations) {
    for (const AnimationSpec& a : animations) {
        if (a.playMode != AnimationPlayMode::UntilEvent)
            return true;
    }
    return false;
}

// Everything one export holds; the file is removed again unless the export finished.
class Export {
public:
    explicit Export(const RecordingVideoOptions& options) : _options(options) {}
    ~Export() {
        if (_writer && !_finished) {
            _writer.reset();
            std::error_code ignored;
            std::filesystem::remove(_options.video.path, ignored);
        }
    }

    bool open(RecordingVideoStats& stats, std::string& error) {
        if (!_options.video.validate(error))
            return false;
        const auto start = std::chrono::steady_clock::now();
        _player = RecordingPlayer::open(_options.recordingPath, _core, start, error);
        if (!_player)
            return false;
        // A corrupt time (up to 2^53 us) would make a video of centuries.
        if (_player->duration() > std::chrono::hours(RecordingVideoOptions::kMaxHours)) {
            error = _options.recordingPath + " lasts " +
                    std::to_string(_player->duration().count() / 1000000) +
                    " s: longer than a video of it may be (" +
                    std::to_string(RecordingVideoOptions::kMaxHours) + " hours)";
            return false;
        }
        HeadlessHostOptions hostOptions;
        hostOptions.frameOnce = true;
        hostOptions.samples = _options.samples;
        _host = HeadlessHost::create(_core.world(), hostOptions, error);
        if (!_host) {
            error = "headless rendering is unavailable: " + error;
            return false;
        }
        _core.setHost(_host.get());
        _writer = video::VideoWriter::create(_options.video, error);
        if (!_writer)
            return false;
        stats.clientName = _player->clientName();
        stats.durationSecs = std::chrono::duration<double>(_player->duration()).count();
        return true;
    }

    bool run(RecordingVideoStats& stats, std::string& error) {
        const int fps = _options.video.fps;
        const std::int64_t frames = frameCountOf(_player->duration(), fps);
        const std::int64_t tailLimit =
            frames + std::int64_t(RecordingVideoOptions::kMaxTailSecs) * fps;
        const glm::ivec2 size(_options.video.widthPx, _options.video.heightPx);
        std::int64_t i = 0;
        for (; i < frames || (i < tailLimit && animationEndsItself(_core.animations())); ++i) {
            if (!_player->advanceTo(frameTime(i, fps), error))
                return false;
            const auto image = _host->renderImage(size, error);
            if (!image) {
                error = "frame " + std::to_string(i) + ": " + error;
                return false;
            }
            if (!_writer->write(*image, error))
                return false;
            if (_options.progress && !_options.progress(i + 1, std::max(frames, i + 1))) {
                error = "cancelled: " + _options.video.path + " was not written";
                return false;
            }
        }
        if (!_writer->finish(error))
            return false;
        _finished = true;
        _core.setHost(nullptr);
        stats.frames = i;
        stats.messages = _player->messagesPlayed();
        return true;
    }

private:
    const RecordingVideoOptions& _options;
    ViewerCore _core;  // never started: no socket, the recording is its only client
    std::unique_ptr<RecordingPlayer> _player;
    std::unique_ptr<HeadlessHost> _host;
    std::unique_ptr<video::VideoWriter> _writer;
    bool _finished = false;
};

}  // namespace

bool renderRecordingVideo(const RecordingVideoOptions& options, RecordingVideoStats& stats,
                          std::string& error) {
    Export job(options);
    return job.open(stats, error) && job.run(stats, error);
}

}  // namespace nb::viewer::headless
