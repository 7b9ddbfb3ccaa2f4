#pragma once
// What the viewer core needs from whoever hosts it: the Qt main window, the headless
// renderer, or the plain headless core of `nubuck --headless`. The core calls these on
// its own thread (the Qt main thread) from processIncoming() and tick(); a host must not
// call back into ViewerCore::processIncoming() from inside them. Every method has a
// default, so a host overrides only what it can do; requests it cannot serve answer with
// an error that the core forwards to the client.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "viewer/world/animation_spec.h"
#include "viewer/world/host_requests.h"
#include "viewer/world/log_model.h"
#include "viewer/world/operator_registry.h"
#include "viewer/world/panel_spec.h"
#include "viewer/world/world_types.h"

namespace nb::viewer {

class History;

// A connected (or recently disconnected) client session, for status displays.
struct SessionInfo {
    SessionId session;
    ClientInstance instance;
    std::string clientName;
    bool connected = false;
};

class ViewerHost {
public:
    virtual ~ViewerHost() = default;

    // The world changed (entities, graphs, properties, selection): schedule a redraw.
    // Called at most once per processIncoming()/tick() call.
    virtual void worldChanged() {}
    virtual void logAppended(const LogEntry& /*entry*/) {}
    // Operators registered/unregistered or the active operator changed.
    virtual void operatorsChanged() {}
    // A panel was defined, replaced or removed.
    virtual void panelChanged(OperatorKey /*op*/) {}
    // A widget of a stored panel changed (the model already holds the new state).
    virtual void widgetUpdated(const WidgetUpdate& /*update*/) {}
    virtual void connectionsChanged() {}
    // A client reached a step checkpoint; with `wait` it blocks until the host sends a
    // StepPermissionEvent, and the checkpoint is already among
    // ViewerCore::pendingCheckpoints(). Return true when the host will answer (e.g. shows
    // step buttons); false makes the core grant STEP_MODE_RUN at once. Not called for the
    // checkpoints the core answers itself after NEXT_PHASE or RUN.
    virtual bool stepCheckpointReached(const StepCheckpointInfo& /*checkpoint*/) { return false; }
    virtual void vertexEditorChanged(const VertexEditorSpec& /*editor*/) {}
    // A client's SyncQuery was answered: everything it sent before is in the world.
    virtual void clientSynced(SessionId /*session*/) {}
    // A client said Goodbye or timed out (its waiting checkpoint is gone already).
    virtual void clientDisconnected(SessionId /*session*/) {}

    // Renders the world to a PNG. Synchronous.
    virtual ScreenshotResult takeScreenshot(const ScreenshotRequest& /*request*/) {
        ScreenshotResult result;
        result.error =
            "this viewer has no renderer (screenshots need a window or headless rendering)";
        return result;
    }
    // Renders steps of `history` into a video file (VideoQuery). Synchronous; the host
    // may show progress and let the user cancel (an error then).
    virtual VideoResult saveVideo(const VideoRequest& /*request*/, History& /*history*/) {
        VideoResult result;
        result.error = "this viewer has no renderer (videos need a window or headless rendering)";
        return result;
    }
    virtual std::optional<CameraState> camera() const { return std::nullopt; }
    // The cursor over the render view (published to a lecture's students).
    virtual std::optional<PointerState> pointer() const { return std::nullopt; }
    // Sets the camera, or frames the whole scene when `frameScene`. Returns an error
    // message, or empty on success.
    virtual std::string setCamera(const CameraState& /*camera*/, bool /*frameScene*/) {
        return "this viewer has no camera (no renderer)";
    }
};

}  // namespace nb::viewer
