// nb::Session: validation and encoding of every call; the queues and the I/O thread are
// in SessionCore and IoThread.
#include "nb/session.h"

#include <cmath>
#include <cstdarg>
#include <cstdio>

#include "session_core.h"

namespace nb {

using detail::SessionCore;
using detail::SessionState;

namespace {

Error invalid(std::string message) {
    return Error{ErrorCode::InvalidArgument, std::move(message), {}, 0};
}

Error unknown(const char* kind, std::uint32_t id) {
    return Error{ErrorCode::UnknownId,
                 std::string(kind) + " " + std::to_string(id) + " does not exist in this session",
                 {},
                 0};
}

bool finite(float v) {
    return std::isfinite(v);
}

Result<void> checkVec(const std::optional<Vec3>& v, const char* what, bool positive = false) {
    if (!v)
        return {};
    if (!v->isFinite())
        return Error{ErrorCode::NotFinite, std::string(what) + " must be finite", {}, 0};
    if (positive && (v->x <= 0 || v->y <= 0 || v->z <= 0)) {
        return invalid(std::string(what) + " must be > 0 in every component");
    }
    return {};
}

Result<void> checkProperties(const MeshProperties& p) {
    if (auto r = checkVec(p.worldPosition, "worldPosition"); !r)
        return r;
    if (auto r = checkVec(p.worldScale, "worldScale", true); !r)
        return r;
    if (p.opacity && !(*p.opacity >= 0.0f && *p.opacity <= 1.0f)) {
        return invalid("opacity must be in [0, 1]");
    }
    for (const auto& size : {p.defaultVertexSize, p.defaultEdgeWidth}) {
        if (size && !(finite(*size) && *size >= 0.0f)) {
            return invalid("default sizes must be finite and >= 0");
        }
    }
    return {};
}

Result<void> checkProperties(const TextProperties& p) {
    if (auto r = checkVec(p.worldPosition, "worldPosition"); !r)
        return r;
    if (p.size && !(finite(*p.size) && *p.size > 0.0f))
        return invalid("text size must be finite and > 0");
    return {};
}

const WidgetSpec* findWidget(const WidgetSpec& w, std::uint32_t id) {
    if (w.id.value() == id)
        return &w;
    if (const auto* box = std::get_if<BoxSpec>(&w.kind)) {
        for (const WidgetSpec& child : box->children) {
            if (const WidgetSpec* found = findWidget(child, id))
                return found;
        }
    }
    return nullptr;
}

// A MeshProperties that sets one field, for the single-property setters.
template <class Field, class Value>
MeshProperties withProperty(Field MeshProperties::*field, Value value) {
    MeshProperties properties;
    properties.*field = std::move(value);
    return properties;
}

}  // namespace

using detail::plainResult;

// The bodies below use this to bail out on a closed or default-constructed session.
#define NB_CORE_OR_CLOSED()                \
    if (!_core || _core->closed())         \
        return SessionCore::closedError(); \
    SessionCore& core = *_core

Session::Session() = default;
Session::~Session() = default;
Session::Session(Session&& other) noexcept = default;
Session& Session::operator=(Session&& other) noexcept = default;
Session::Session(std::unique_ptr<detail::SessionCore> core) : _core(std::move(core)) {}

Result<Session> Session::tryConnect(ConnectOptions options) {
    auto [core, error] = SessionCore::connect(std::move(options));
    if (error)
        return *error;
    return Session(std::move(core));
}

Session Session::connect(ConnectOptions options) {
    auto [core, error] = SessionCore::connect(std::move(options));
    if (error)
        core->report(*error);
    return Session(std::move(core));
}

ConnectionState Session::state() const {
    if (!_core)
        return ConnectionState::Closed;
    return _core->channel().state.load();
}

const std::string& Session::endpoint() const {
    static const std::string none;
    return _core ? _core->endpoint() : none;
}

ClientInstance Session::clientInstance() const {
    return _core ? _core->instance() : 0;
}

std::uint32_t Session::sessionNumber() const {
    return _core ? _core->channel().sessionNumber.load() : 0;
}

SessionStats Session::stats() const {
    if (!_core)
        return {};
    auto& c = _core->channel();
    return {c.framesSent.load(), c.bytesSent.load(), c.framesReceived.load(), c.connects.load()};
}

void Session::setErrorHandler(std::function<void(const Error&)> handler) {
    if (_core)
        _core->setErrorHandler(std::move(handler));
}

void Session::close() {
    if (_core)
        _core->close();
}

// --- entities -----------------------------------------------------------------------

Result<MeshId> Session::tryCreateMesh(const MeshProperties& properties) {
    NB_CORE_OR_CLOSED();
    if (auto ok = checkProperties(properties); !ok)
        return ok.error();
    std::uint32_t id = core.nextMesh;
    std::string body = detail::encodeCreateMesh(id, properties);
    if (auto ok = core.checkSize(body.size(), "CreateMesh"); !ok)
        return ok.error();
    ++core.nextMesh;
    if (auto ok = core.commitStateful(std::move(body),
                                      [&](SessionState& state) {
                                          state.meshes[id].properties = properties;
                                          return Result<void>{};
                                      });
        !ok)
        return ok.error();
    return MeshId{id};
}

MeshId Session::createMesh(const MeshProperties& properties) {
    return plainResult(_core.get(), tryCreateMesh(properties));
}

Result<MeshId> Session::tryCreateMesh(Graph& graph, const MeshProperties& properties) {
    auto mesh = tryCreateMesh(properties);
    if (!mesh)
        return mesh;
    if (auto sent = tryUpdateMesh(mesh.value(), graph); !sent)
        return sent.error();
    return mesh;
}

Result<MeshId> Session::tryCreateMesh(Graph&& graph, const MeshProperties& properties) {
    return tryCreateMesh(graph, properties);
}

MeshId Session::createMesh(Graph& graph, const MeshProperties& properties) {
    // As before the pair existed: a mesh whose graph fails to send is still created.
    MeshId mesh = createMesh(properties);
    if (mesh.isValid())
        updateMesh(mesh, graph);
    return mesh;
}

MeshId Session::createMesh(Graph&& graph, const MeshProperties& properties) {
    return createMesh(graph, properties);
}

Result<TextId> Session::tryCreateText(const TextProperties& properties) {
    NB_CORE_OR_CLOSED();
    if (auto ok = checkProperties(properties); !ok)
        return ok.error();
    std::uint32_t id = core.nextText;
    std::string body = detail::encodeCreateText(id, properties);
    if (auto ok = core.checkSize(body.size(), "CreateText"); !ok)
        return ok.error();
    ++core.nextText;
    if (auto ok = core.commitStateful(std::move(body),
                                      [&](SessionState& state) {
                                          state.texts[id] = properties;
                                          return Result<void>{};
                                      });
        !ok)
        return ok.error();
    return TextId{id};
}

TextId Session::createText(const TextProperties& properties) {
    return plainResult(_core.get(), tryCreateText(properties));
}

Result<void> Session::tryDestroy(MeshId mesh) {
    NB_CORE_OR_CLOSED();
    return core.commitStateful(detail::encodeDestroy(EntityKind::Mesh, mesh.value()),
                               [&](SessionState& state) -> Result<void> {
                                   if (!state.meshes.erase(mesh.value()))
                                       return unknown("mesh", mesh.value());
                                   return {};
                               });
}

Result<void> Session::tryDestroy(TextId text) {
    NB_CORE_OR_CLOSED();
    return core.commitStateful(detail::encodeDestroy(EntityKind::Text, text.value()),
                               [&](SessionState& state) -> Result<void> {
                                   if (!state.texts.erase(text.value()))
                                       return unknown("text", text.value());
                                   return {};
                               });
}

void Session::destroy(MeshId mesh) {
    plainResult(_core.get(), tryDestroy(mesh));
}
void Session::destroy(TextId text) {
    plainResult(_core.get(), tryDestroy(text));
}

Result<void> Session::trySetMeshProperties(MeshId mesh, const MeshProperties& properties) {
    NB_CORE_OR_CLOSED();
    if (auto ok = checkProperties(properties); !ok)
        return ok;
    std::string body = detail::encodeSetMeshProperties(mesh.value(), properties);
    if (auto ok = core.checkSize(body.size(), "SetMeshProperties"); !ok)
        return ok;
    return core.commitStateful(std::move(body), [&](SessionState& state) -> Result<void> {
        auto it = state.meshes.find(mesh.value());
        if (it == state.meshes.end())
            return unknown("mesh", mesh.value());
        it->second.properties.merge(properties);
        return {};
    });
}

void Session::setMeshProperties(MeshId mesh, const MeshProperties& properties) {
    plainResult(_core.get(), trySetMeshProperties(mesh, properties));
}

Result<void> Session::trySetName(MeshId mesh, std::string name) {
    return trySetMeshProperties(mesh, withProperty(&MeshProperties::name, std::move(name)));
}
Result<void> Session::trySetRenderMode(MeshId mesh, RenderMode mode) {
    return trySetMeshProperties(mesh, withProperty(&MeshProperties::renderMode, mode));
}
Result<void> Session::trySetShading(MeshId mesh, ShadingMode shading) {
    return trySetMeshProperties(mesh, withProperty(&MeshProperties::shading, shading));
}
Result<void> Session::trySetTransparency(MeshId mesh, TransparencyMode mode, float opacity) {
    MeshProperties p = withProperty(&MeshProperties::transparencyMode, mode);
    p.opacity = opacity;
    return trySetMeshProperties(mesh, p);
}
Result<void> Session::trySetElementStyle(MeshId mesh, ElementStyle style) {
    return trySetMeshProperties(mesh, withProperty(&MeshProperties::elementStyle, style));
}
Result<void> Session::trySetHiddenLines(MeshId mesh, bool hiddenLines) {
    return trySetMeshProperties(mesh, withProperty(&MeshProperties::hiddenLines, hiddenLines));
}
Result<void> Session::trySetVisible(MeshId mesh, bool visible) {
    return trySetMeshProperties(mesh, withProperty(&MeshProperties::visible, visible));
}
Result<void> Session::trySetWorldPosition(MeshId mesh, const Vec3& position) {
    return trySetMeshProperties(mesh, withProperty(&MeshProperties::worldPosition, position));
}
Result<void> Session::trySetWorldScale(MeshId mesh, const Vec3& scale) {
    return trySetMeshProperties(mesh, withProperty(&MeshProperties::worldScale, scale));
}

void Session::setName(MeshId mesh, std::string name) {
    plainResult(_core.get(), trySetName(mesh, std::move(name)));
}
void Session::setRenderMode(MeshId mesh, RenderMode mode) {
    plainResult(_core.get(), trySetRenderMode(mesh, mode));
}
void Session::setShading(MeshId mesh, ShadingMode shading) {
    plainResult(_core.get(), trySetShading(mesh, shading));
}
void Session::setTransparency(MeshId mesh, TransparencyMode mode, float opacity) {
    plainResult(_core.get(), trySetTransparency(mesh, mode, opacity));
}
void Session::setElementStyle(MeshId mesh, ElementStyle style) {
    plainResult(_core.get(), trySetElementStyle(mesh, style));
}
void Session::setHiddenLines(MeshId mesh, bool hiddenLines) {
    plainResult(_core.get(), trySetHiddenLines(mesh, hiddenLines));
}
void Session::setVisible(MeshId mesh, bool visible) {
    plainResult(_core.get(), trySetVisible(mesh, visible));
}
void Session::setWorldPosition(MeshId mesh, const Vec3& position) {
    plainResult(_core.get(), trySetWorldPosition(mesh, position));
}
void Session::setWorldScale(MeshId mesh, const Vec3& scale) {
    plainResult(_core.get(), trySetWorldScale(mesh, scale));
}

Result<void> Session::trySetTextProperties(TextId text, const TextProperties& properties) {
    NB_CORE_OR_CLOSED();
    if (auto ok = checkProperties(properties); !ok)
        return ok;
    std::string body = detail::encodeSetTextProperties(text.value(), properties);
    if (auto ok = core.checkSize(body.size(), "SetTextProperties"); !ok)
        return ok;
    return core.commitStateful(std::move(body), [&](SessionState& state) -> Result<void> {
        auto it = state.texts.find(text.value());
        if (it == state.texts.end())
            return unknown("text", text.value());
        it->second.merge(properties);
        return {};
    });
}

void Session::setTextProperties(TextId text, const TextProperties& properties) {
    plainResult(_core.get(), trySetTextProperties(text, properties));
}

Result<void> Session::tryApplyTransformation(MeshId mesh) {
    NB_CORE_OR_CLOSED();
    return core.commitStateful(detail::encodeApplyTransformation(mesh.value()),
                               [&](SessionState& state) -> Result<void> {
                                   if (!state.meshes.count(mesh.value()))
                                       return unknown("mesh", mesh.value());
                                   state.applyTransformation(mesh.value());
                                   return {};
                               });
}

void Session::applyTransformation(MeshId mesh) {
    plainResult(_core.get(), tryApplyTransformation(mesh));
}

// --- graphs -------------------------------------------------------------------------

Result<UpdateStats> Session::tryUpdateMesh(MeshId mesh, Graph& graph) {
    NB_CORE_OR_CLOSED();
    std::vector<std::string> chunks;
    std::uint64_t version = 0;
    detail::MeshRecord* record = nullptr;
    bool copyMirror = false;
    {
        std::lock_guard lock(core.state().mutex);
        auto it = core.state().meshes.find(mesh.value());
        if (it == core.state().meshes.end())
            return unknown("mesh", mesh.value());
        record = &it->second;
        // Frames made before any viewer answered go out in the form every 1.x viewer takes.
        const bool denseMoves = core.channel().viewerProtocolMinor.load() >= 1;
        auto prepared = detail::beginMeshUpdate(*record, mesh.value(), graph,
                                                core.channel().maxFrameBytes.load(), denseMoves);
        if (!prepared)
            return prepared.error();
        chunks = std::move(prepared.value().chunks);
        copyMirror = prepared.value().mirrorCopyPending;
        if (!chunks.empty()) {
            version = core.state().version + 1;
            // A pending mirror copy commits the version only once the mirror holds the
            // graph: a re-send before that sends the old mirror and keeps these chunks.
            if (!copyMirror)
                core.state().version = version;
        }
    }
    UpdateStats stats;
    for (auto& chunk : chunks) {
        ++stats.frames;
        stats.bytes += chunk.size();
        core.pushStateful(version, std::move(chunk));
    }
    if (copyMirror) {
        // A whole graph: copied after queueing, so the viewer applies the chunks
        // meanwhile. Only the user's thread changes the version and the records (the I/O
        // thread reads them under the mutex), so `record` and `version` are still ours.
        Graph copy(graph);
        std::lock_guard lock(core.state().mutex);
        record->mirror = std::move(copy);
        core.state().version = version;
    }
    return stats;
}

Result<UpdateStats> Session::tryUpdateMesh(MeshId mesh, Graph&& graph) {
    return tryUpdateMesh(mesh, graph);
}

void Session::updateMesh(MeshId mesh, Graph& graph) {
    plainResult(_core.get(), tryUpdateMesh(mesh, graph));
}

void Session::updateMesh(MeshId mesh, Graph&& graph) {
    plainResult(_core.get(), tryUpdateMesh(mesh, graph));
}

// --- log ----------------------------------------------------------------------------

Result<void> Session::tryLog(std::string_view text, LogLevel level) {
    NB_CORE_OR_CLOSED();
    // Refuse before copying: the text alone decides.
    if (auto ok = core.checkSize(text.size(), "the log message"); !ok)
        return ok;
    std::string body = detail::encodeLog(level, text);
    if (auto ok = core.checkSize(body.size(), "the log message"); !ok)
        return ok;
    core.pushVolatile(std::move(body));
    return {};
}

void Session::log(std::string_view text, LogLevel level) {
    plainResult(_core.get(), tryLog(text, level));
}

namespace {

std::string vformat(const char* format, va_list args) {
    va_list copy;
    va_copy(copy, args);
    int size = std::vsnprintf(nullptr, 0, format, copy);
    va_end(copy);
    if (size <= 0)
        return {};
    std::string text(static_cast<std::size_t>(size), '\0');
    std::vsnprintf(text.data(), text.size() + 1, format, args);
    return text;
}

}  // namespace

void Session::logf(const char* format, ...) {
    va_list args;
    va_start(args, format);
    std::string text = vformat(format, args);
    va_end(args);
    log(text, LogLevel::Info);
}

void Session::logf(LogLevel level, const char* format, ...) {
    va_list args;
    va_start(args, format);
    std::string text = vformat(format, args);
    va_end(args);
    log(text, level);
}

LogStream Session::logStream(LogLevel level) {
    return LogStream(*this, level);
}

// --- operators and panels -----------------------------------------------------------

Result<OperatorId> Session::tryRegisterOperator(const OperatorSpec& spec) {
    NB_CORE_OR_CLOSED();
    if (spec.label.empty())
        return invalid("an operator needs a non-empty label");
    std::uint32_t id = core.nextOperator;
    std::string body = detail::encodeRegisterOperator(id, spec);
    if (auto ok = core.checkSize(body.size(), "RegisterOperator"); !ok)
        return ok.error();
    ++core.nextOperator;
    if (auto ok = core.commitStateful(std::move(body),
                                      [&](SessionState& state) {
                                          state.operators[id].spec = spec;
                                          return Result<void>{};
                                      });
        !ok)
        return ok.error();
    return OperatorId{id};
}

OperatorId Session::registerOperator(const OperatorSpec& spec) {
    return plainResult(_core.get(), tryRegisterOperator(spec));
}

Result<void> Session::tryUnregisterOperator(OperatorId op) {
    NB_CORE_OR_CLOSED();
    return core.commitStateful(detail::encodeUnregisterOperator(op.value()),
                               [&](SessionState& state) -> Result<void> {
                                   if (!state.operators.erase(op.value()))
                                       return unknown("operator", op.value());
                                   return {};
                               });
}

void Session::unregisterOperator(OperatorId op) {
    plainResult(_core.get(), tryUnregisterOperator(op));
}

namespace {

Result<void> requireOperator(SessionCore& core, OperatorId op) {
    std::lock_guard lock(core.state().mutex);
    if (!core.state().operators.count(op.value()))
        return unknown("operator", op.value());
    return {};
}

}  // namespace

Result<void> Session::tryFinishOperator(OperatorId op) {
    NB_CORE_OR_CLOSED();
    if (auto ok = requireOperator(core, op); !ok)
        return ok;
    core.pushVolatile(detail::encodeOperatorFinished(op.value(), false, {}));
    return {};
}

void Session::finishOperator(OperatorId op) {
    plainResult(_core.get(), tryFinishOperator(op));
}

Result<void> Session::tryDeclineOperator(OperatorId op, std::string reason) {
    NB_CORE_OR_CLOSED();
    if (auto ok = requireOperator(core, op); !ok)
        return ok;
    core.pushVolatile(detail::encodeOperatorFinished(op.value(), true, reason));
    return {};
}

void Session::declineOperator(OperatorId op, std::string reason) {
    plainResult(_core.get(), tryDeclineOperator(op, std::move(reason)));
}

Result<void> Session::tryDefinePanel(OperatorId op, const Panel& panel) {
    NB_CORE_OR_CLOSED();
    if (auto ok = panel.validate(); !ok)
        return ok;
    std::string body = detail::encodeDefinePanel(op.value(), panel.root());
    if (auto ok = core.checkSize(body.size(), "DefinePanel"); !ok)
        return ok;
    return core.commitStateful(std::move(body), [&](SessionState& state) -> Result<void> {
        auto it = state.operators.find(op.value());
        if (it == state.operators.end())
            return unknown("operator", op.value());
        it->second.panel = panel.root();
        return {};
    });
}

void Session::definePanel(OperatorId op, const Panel& panel) {
    plainResult(_core.get(), tryDefinePanel(op, panel));
}

Result<void> Session::tryUpdateWidget(OperatorId op, WidgetId widget, const WidgetUpdate& update) {
    NB_CORE_OR_CLOSED();
    if (const auto* d = std::get_if<double>(&update.value); d && !std::isfinite(*d)) {
        return Error{ErrorCode::NotFinite, "a widget value must be finite", {}, 0};
    }
    for (const auto& bound : {update.minimum, update.maximum}) {
        if (bound && !std::isfinite(*bound)) {
            return Error{ErrorCode::NotFinite, "widget bounds must be finite", {}, 0};
        }
    }
    std::string body = detail::encodeUpdateWidget(op.value(), widget.value(), update);
    if (auto ok = core.checkSize(body.size(), "UpdateWidget"); !ok)
        return ok;
    return core.commitStateful(std::move(body), [&](SessionState& state) -> Result<void> {
        auto it = state.operators.find(op.value());
        if (it == state.operators.end())
            return unknown("operator", op.value());
        if (!it->second.panel || !findWidget(*it->second.panel, widget.value())) {
            return Error{ErrorCode::UnknownId,
                         "widget " + std::to_string(widget.value()) +
                             " is not in the panel of operator " + std::to_string(op.value()),
                         {},
                         0};
        }
        state.applyWidgetValue(op.value(), widget.value(), update);
        return {};
    });
}

void Session::updateWidget(OperatorId op, WidgetId widget, const WidgetUpdate& update) {
    plainResult(_core.get(), tryUpdateWidget(op, widget, update));
}

Result<void> Session::tryEnableVertexEditor(MeshId mesh, bool enabled, std::uint32_t axisFlags,
                                            VertexEditorScope scope) {
    NB_CORE_OR_CLOSED();
    const bool editModeOnly = scope == VertexEditorScope::EditMode;
    return core.commitStateful(
        detail::encodeEnableVertexEditor(mesh.value(), 0, enabled, axisFlags, editModeOnly),
        [&](SessionState& state) -> Result<void> {
            auto it = state.meshes.find(mesh.value());
            if (it == state.meshes.end())
                return unknown("mesh", mesh.value());
            it->second.vertexEditor = enabled;
            it->second.vertexEditorAxes = axisFlags;
            it->second.vertexEditorEditModeOnly = editModeOnly;
            return {};
        });
}

void Session::enableVertexEditor(MeshId mesh, bool enabled, std::uint32_t axisFlags,
                                 VertexEditorScope scope) {
    plainResult(_core.get(), tryEnableVertexEditor(mesh, enabled, axisFlags, scope));
}

#undef NB_CORE_OR_CLOSED

}  // namespace nb
