#pragma once

#include "viewer/ui/video_export_dialog.h"
#include "viewer/world/host_requests.h"

#include <optional>
#include <string>

class QWidget;

namespace nb::viewer {
class History;
}

namespace nb::viewer::ui {

/// Renders what `settings` asks for offline (headless/history_video.h for the timeline,
/// headless/recording_video.h for a recording) while a modal progress dialog over `parent`
/// counts the frames; its Cancel stops the work and removes the partial file. Timeline
/// frames use `camera` when given. Events are processed between frames, so clients' changes
/// keep arriving (the history appends them); must not run inside a ViewerHost call.
/// Releases Qt's GL context before each frame (EGL refuses a context while another API's
/// is current). Returns the frames written, nothing with the reason (or "cancelled").
std::optional<std::int64_t> exportVideoWithProgress(QWidget* parent, History& history,
                                                    const VideoExportSettings& settings,
                                                    std::optional<CameraState> camera,
                                                    std::string& error);

}  // namespace nb::viewer::ui
