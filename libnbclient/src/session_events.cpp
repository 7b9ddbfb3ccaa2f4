// nb::Session: handlers, event processing, animations, stepping, queries and camera.
#include <cmath>
#include <cstdio>

#include "nb/session.h"
#include "session_core.h"

namespace nb {

using detail::plainResult;

using detail::Notice;
using detail::SessionCore;

namespace {

HandlerId add(const std::unique_ptr<SessionCore>& core, SessionCore::AnyHandler handler,
              std::optional<std::pair<OperatorId, WidgetId>> widget = {}) {
    if (!core)
        return HandlerId{};
    return core->addHandler(std::move(handler), widget);
}

Error unknownMesh(std::uint32_t id) {
    return Error{ErrorCode::UnknownId,
                 "mesh " + std::to_string(id) + " does not exist in this session",
                 {},
                 0};
}

}  // namespace

HandlerId Session::onOperatorInvoked(std::function<void(const OperatorInvokedEvent&)> h) {
    return add(_core, std::move(h));
}
HandlerId Session::onOperatorFinishRequest(
    std::function<void(const OperatorFinishRequestEvent&)> h) {
    return add(_core, std::move(h));
}
HandlerId Session::onWidget(std::function<void(const WidgetEvent&)> h) {
    return add(_core, std::move(h));
}
HandlerId Session::onWidget(OperatorId op, WidgetId widget,
                            std::function<void(const WidgetEvent&)> h) {
    return add(_core, std::move(h), std::pair{op, widget});
}
HandlerId Session::onMouse(std::function<void(const MouseEvent&)> h) {
    return add(_core, std::move(h));
}
HandlerId Session::onKey(std::function<void(const KeyEvent&)> h) {
    return add(_core, std::move(h));
}
HandlerId Session::onSelectionChanged(std::function<void(const SelectionChangedEvent&)> h) {
    return add(_core, std::move(h));
}
HandlerId Session::onVertexEdited(std::function<void(const VertexEditedEvent&)> h) {
    return add(_core, std::move(h));
}
HandlerId Session::onAnimationsDone(std::function<void(const AnimationsDoneEvent&)> h) {
    return add(_core, std::move(h));
}
HandlerId Session::onStepPermission(std::function<void(const StepPermissionEvent&)> h) {
    return add(_core, std::move(h));
}
void Session::removeHandler(HandlerId handler) {
    if (_core)
        _core->removeHandler(handler);
}

std::size_t Session::processEvents(std::chrono::milliseconds timeout) {
    if (!_core)
        return 0;
    return _core->processEvents(timeout);
}

// --- animations ---------------------------------------------------------------------

Result<AnimationId> Session::tryAnimate(const Animation& animation) {
    if (!_core || _core->closed())
        return SessionCore::closedError();
    SessionCore& core = *_core;
    for (double v : {animation.durationSecs(), animation.velocityValue(),
                     animation.accelerationValue(), animation.playForSecs()}) {
        if (!std::isfinite(v) || v < 0) {
            return Error{ErrorCode::InvalidArgument,
                         "animation timing values must be finite and >= 0",
                         {},
                         0};
        }
    }
    std::uint64_t version;
    std::uint32_t id = core.nextAnimation;
    std::string body = detail::encodeAnimation(id, animation);
    if (auto ok = core.checkSize(body.size(), "the animation"); !ok)
        return ok.error();
    {
        std::lock_guard lock(core.state().mutex);
        for (const AnimationTrack& t : animation.tracks()) {
            std::size_t per = t.property == AnimatedProperty::Position ? 3
                              : t.property == AnimatedProperty::Color  ? 4
                                                                       : 1;
            if (t.targets.size() != per * t.ids.size()) {
                return Error{ErrorCode::InvalidArgument,
                             "animation track of mesh " + std::to_string(t.mesh.value()) + ": " +
                                 std::to_string(t.ids.size()) + " ids need " +
                                 std::to_string(per * t.ids.size()) + " targets, got " +
                                 std::to_string(t.targets.size()),
                             {},
                             0};
            }
            for (double v : t.targets) {
                if (!std::isfinite(v))
                    return Error{ErrorCode::NotFinite, "animation targets must be finite", {}, 0};
            }
            if (t.owner != 0)
                continue;  // another client's mesh: the viewer checks it
            auto it = core.state().meshes.find(t.mesh.value());
            if (it == core.state().meshes.end())
                return unknownMesh(t.mesh.value());
            const Graph& g = it->second.mirror;
            for (std::uint32_t element : t.ids) {
                bool exists = t.kind == ElementKind::Vertex ? g.contains(VertexId{element})
                              : t.kind == ElementKind::Edge ? g.contains(EdgeId{element})
                                                            : g.contains(FaceId{element});
                if (!exists) {
                    return Error{ErrorCode::UnknownId,
                                 "animation: element " + std::to_string(element) +
                                     " does not exist in mesh " + std::to_string(t.mesh.value()) +
                                     " (as last sent)",
                                 {},
                                 0};
                }
            }
        }
        core.state().applyAnimationTargets(animation);
        version = ++core.state().version;
    }
    ++core.nextAnimation;
    core.pushStateful(version, std::move(body));
    return AnimationId{id};
}

AnimationId Session::animate(const Animation& animation) {
    return plainResult(_core.get(), tryAnimate(animation));
}

Result<void> Session::tryStopAnimation(AnimationId animation) {
    if (!_core || _core->closed())
        return SessionCore::closedError();
    _core->pushVolatile(detail::encodeStopAnimation(animation.value()));
    return {};
}

void Session::stopAnimation(AnimationId animation) {
    plainResult(_core.get(), tryStopAnimation(animation));
}

void Session::waitForAnimations(std::span<const AnimationId> animations,
                                std::chrono::milliseconds timeout) {
    plainResult(_core.get(), tryWaitForAnimations(animations, timeout));
}

Result<void> Session::tryWaitForAnimations(std::span<const AnimationId> animations,
                                           std::chrono::milliseconds timeout) {
    if (!_core || _core->closed())
        return SessionCore::closedError();
    SessionCore& core = *_core;
    std::uint32_t barrier = core.nextBarrier++;
    std::string body = detail::encodeWaitForAnimations(barrier, animations);
    auto wait = timeout.count() > 0 ? timeout : core.options().requestTimeout;
    auto notice = core.request(
        std::move(body),
        [&](Notice& n) {
            if (n.kind != Notice::Kind::Message)
                return false;
            auto* e = std::get_if<detail::EventMessage>(n.message.get());
            auto* done = e ? std::get_if<AnimationsDoneEvent>(e) : nullptr;
            return done && done->barrier.value() == barrier;
        },
        wait, "end of the animations");
    if (!notice)
        return notice.error();
    return {};
}

Result<CheckpointId> Session::tryCheckpoint(const StepCheckpoint& checkpoint) {
    if (!_core || _core->closed())
        return SessionCore::closedError();
    std::string body = detail::encodeStepCheckpoint(_core->nextCheckpoint, checkpoint, false);
    if (auto ok = _core->checkSize(body.size(), "the checkpoint"); !ok)
        return ok.error();
    std::uint32_t id = _core->nextCheckpoint++;
    _core->pushVolatile(std::move(body));
    return CheckpointId{id};
}

CheckpointId Session::checkpoint(const StepCheckpoint& checkpoint) {
    return plainResult(_core.get(), tryCheckpoint(checkpoint));
}

StepMode Session::step(const StepCheckpoint& checkpoint, std::chrono::milliseconds timeout) {
    return plainResult(_core.get(), tryStep(checkpoint, timeout));
}

Result<StepMode> Session::tryStep(const StepCheckpoint& checkpoint,
                                  std::chrono::milliseconds timeout) {
    if (!_core || _core->closed())
        return SessionCore::closedError();
    SessionCore& core = *_core;
    std::uint32_t id = core.nextCheckpoint++;
    std::string body = detail::encodeStepCheckpoint(id, checkpoint, true);
    if (auto ok = core.checkSize(body.size(), "the checkpoint"); !ok)
        return ok.error();
    StepMode mode = StepMode::Step;
    auto notice = core.request(
        std::move(body),
        [&](Notice& n) {
            if (n.kind != Notice::Kind::Message)
                return false;
            auto* e = std::get_if<detail::EventMessage>(n.message.get());
            auto* permission = e ? std::get_if<StepPermissionEvent>(e) : nullptr;
            if (!permission || permission->checkpoint.value() != id)
                return false;
            mode = permission->mode;
            return true;
        },
        timeout.count() > 0 ? std::optional(timeout) : std::nullopt, "step permission");
    if (!notice)
        return notice.error();
    return mode;
}

// --- queries ------------------------------------------------------------------------

namespace {

template <class T>
Result<T> resultOf(Result<detail::QueryReplyMessage> reply, const char* what) {
    if (!reply)
        return reply.error();
    if (auto* value = std::get_if<T>(&reply.value().result))
        return std::move(*value);
    return Error{ErrorCode::Protocol,
                 std::string("the viewer's reply to a ") + what + " query carries no " + what,
                 {},
                 0};
}

}  // namespace

Result<Selection> Session::trySelection() {
    if (!_core)
        return SessionCore::closedError();
    return resultOf<Selection>(_core->query(detail::QueryKind::Selection), "selection");
}

Result<Snapshot> Session::trySnapshot() {
    if (!_core)
        return SessionCore::closedError();
    return resultOf<Snapshot>(_core->query(detail::QueryKind::Snapshot), "snapshot");
}

Result<Snapshot> Session::trySnapshot(std::span<const EntityRef> entities) {
    if (!_core)
        return SessionCore::closedError();
    if (entities.empty())
        return Snapshot{};  // on the wire, no entities would mean the whole world
    return resultOf<Snapshot>(_core->query(detail::QueryKind::Snapshot, {}, entities), "snapshot");
}

Result<WorldHash> Session::tryWorldHash() {
    if (!_core)
        return SessionCore::closedError();
    return resultOf<WorldHash>(_core->query(detail::QueryKind::WorldHash), "world hash");
}

Result<void> Session::trySync() {
    if (!_core)
        return SessionCore::closedError();
    auto r = resultOf<std::uint64_t>(_core->query(detail::QueryKind::Sync), "sync");
    if (!r)
        return r.error();
    return {};
}

Result<Screenshot> Session::tryScreenshot(const ScreenshotRequest& request) {
    if (!_core)
        return SessionCore::closedError();
    return resultOf<Screenshot>(_core->query(detail::QueryKind::Screenshot, request), "screenshot");
}

Result<Video> Session::trySaveVideo(const VideoRequest& request) {
    if (!_core)
        return SessionCore::closedError();
    if (request.path.empty())
        return Error{ErrorCode::InvalidArgument, "a video needs a path to be written to", {}, 0};
    return resultOf<Video>(_core->query(detail::QueryKind::Video, {}, {}, request), "video");
}

Result<Camera> Session::tryCamera() {
    if (!_core)
        return SessionCore::closedError();
    return resultOf<Camera>(_core->query(detail::QueryKind::Camera), "camera");
}

Result<void> Session::trySetCamera(const Camera& camera) {
    if (!_core || _core->closed())
        return SessionCore::closedError();
    if (!camera.eye.isFinite() || !camera.target.isFinite() || !camera.up.isFinite() ||
        !std::isfinite(camera.fovYDegrees)) {
        return Error{ErrorCode::NotFinite, "camera values must be finite", {}, 0};
    }
    _core->pushVolatile(detail::encodeSetCamera(camera, false));
    return {};
}

Result<void> Session::tryFrameScene() {
    if (!_core || _core->closed())
        return SessionCore::closedError();
    _core->pushVolatile(detail::encodeSetCamera(Camera{}, true));
    return {};
}

// --- the plain forms of the queries and camera calls ---------------------------------

Selection Session::selection() {
    return plainResult(_core.get(), trySelection());
}
Snapshot Session::snapshot() {
    return plainResult(_core.get(), trySnapshot());
}
Snapshot Session::snapshot(std::span<const EntityRef> entities) {
    return plainResult(_core.get(), trySnapshot(entities));
}
WorldHash Session::worldHash() {
    return plainResult(_core.get(), tryWorldHash());
}
void Session::sync() {
    plainResult(_core.get(), trySync());
}
Screenshot Session::screenshot(const ScreenshotRequest& request) {
    return plainResult(_core.get(), tryScreenshot(request));
}
Video Session::saveVideo(const VideoRequest& request) {
    return plainResult(_core.get(), trySaveVideo(request));
}
Camera Session::camera() {
    return plainResult(_core.get(), tryCamera());
}
void Session::setCamera(const Camera& camera) {
    plainResult(_core.get(), trySetCamera(camera));
}
void Session::frameScene() {
    plainResult(_core.get(), tryFrameScene());
}

}  // namespace nb
