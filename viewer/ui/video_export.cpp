#include "viewer/ui/video_export.h"

#include "viewer/headless/history_video.h"
#include "viewer/headless/recording_video.h"

#include <QOpenGLContext>
#include <QProgressDialog>

namespace nb::viewer::ui {

namespace {

void releaseQtGlContext() {
    if (QOpenGLContext* context = QOpenGLContext::currentContext())
        context->doneCurrent();
}

}  // namespace

std::optional<std::int64_t> exportVideoWithProgress(QWidget* parent, History& history,
                                                    const VideoExportSettings& settings,
                                                    std::optional<CameraState> camera,
                                                    std::string& error) {
    QProgressDialog progress(
        QObject::tr("Rendering %1 ...").arg(QString::fromStdString(settings.video.path)),
        QObject::tr("Cancel"), 0, 0, parent);
    progress.setObjectName(QStringLiteral("videoProgress"));
    progress.setWindowTitle(QObject::tr("Export Video"));
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(0);
    progress.setAutoReset(false);
    progress.setAutoClose(false);
    progress.setValue(0);
    releaseQtGlContext();
    // setValue() of a modal dialog processes events, where Cancel is pressed and Qt
    // draws (which makes its own context current again).
    auto onFrame = [&progress](std::int64_t done, std::int64_t total) {
        progress.setMaximum(int(std::min<std::int64_t>(total, 1 << 30)));
        progress.setValue(int(std::min<std::int64_t>(done, 1 << 30)));
        releaseQtGlContext();
        return !progress.wasCanceled();
    };
    if (settings.source == VideoExportSettings::Source::Recording) {
        headless::RecordingVideoOptions options;
        options.recordingPath = settings.recordingPath.toStdString();
        options.video = settings.video;
        options.samples = settings.samples;
        options.progress = onFrame;
        headless::RecordingVideoStats stats;
        if (!headless::renderRecordingVideo(options, stats, error))
            return std::nullopt;
        return stats.frames;
    }
    headless::HistoryVideoOptions options;
    options.video = settings.video;
    options.fromPosition = settings.fromPosition;
    options.toPosition = settings.toPosition;
    options.stepSecs = settings.stepSecs;
    options.samples = settings.samples;
    options.camera = std::move(camera);
    options.progress = onFrame;
    return headless::renderHistoryVideo(history, options, error);
}

}  // namespace nb::viewer::ui
