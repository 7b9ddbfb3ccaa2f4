// Protocol v1 frames from the viewer -> nb types.
#include <utility>

#include "graph_access.h"
#include "graph_encoder.h"
#include "message_codec.h"
#include "nb/rational.h"
#include "proto_convert.h"

namespace nb::detail {

namespace pb = nubuck::v1;

namespace {

Error protocolError(std::string message) {
    return Error{ErrorCode::Protocol, std::move(message), {}, 0};
}

std::optional<EntityRef> entityRef(const pb::EntityRef& ref, ClientInstance owner) {
    EntityRef out;
    switch (ref.kind()) {
        case pb::ENTITY_KIND_MESH:
            out.kind = EntityKind::Mesh;
            break;
        case pb::ENTITY_KIND_TEXT:
            out.kind = EntityKind::Text;
            break;
        case pb::ENTITY_KIND_TRANSFORM_GIZMO:
            out.kind = EntityKind::TransformGizmo;
            break;
        default:
            return std::nullopt;
    }
    out.id = ref.id();
    out.owner = owner;
    return out;
}

Selection selectionFrom(const pb::Selection& s) {
    Selection out;
    for (int i = 0; i < s.entities_size(); ++i) {
        ClientInstance owner = i < s.owners_size() ? s.owners(i) : 0;
        if (auto ref = entityRef(s.entities(i), owner))
            out.entities.push_back(*ref);
    }
    for (const auto& v : s.vertices()) {
        SelectedVertices sv{MeshId{v.mesh()}, v.owner(), {}};
        for (std::uint32_t id : v.vertex_ids())
            sv.vertices.emplace_back(id);
        out.vertices.push_back(std::move(sv));
    }
    return out;
}

WidgetValue widgetValue(const pb::WidgetValue& v) {
    switch (v.value_case()) {
        case pb::WidgetValue::kChecked:
            return v.checked();
        case pb::WidgetValue::kNumber:
            return v.number();
        case pb::WidgetValue::kIndex:
            return v.index();
        case pb::WidgetValue::kText:
            return v.text();
        default:
            return std::monostate{};
    }
}

Result<EventMessage> eventFrom(const pb::Event& e) {
    switch (e.kind_case()) {
        case pb::Event::kOperatorInvoked:
            return EventMessage{OperatorInvokedEvent{OperatorId{e.operator_invoked().op()}}};
        case pb::Event::kOperatorFinish:
            return EventMessage{OperatorFinishRequestEvent{OperatorId{e.operator_finish().op()}}};
        case pb::Event::kWidget: {
            const auto& w = e.widget();
            return EventMessage{
                WidgetEvent{OperatorId{w.op()}, WidgetId{w.widget()},
                            w.has_value() ? widgetValue(w.value()) : WidgetValue{}}};
        }
        case pb::Event::kMouse: {
            const auto& m = e.mouse();
            MouseEvent out;
            switch (m.action()) {
                case pb::MOUSE_ACTION_PRESS:
                    out.action = MouseAction::Press;
                    break;
                case pb::MOUSE_ACTION_RELEASE:
                    out.action = MouseAction::Release;
                    break;
                case pb::MOUSE_ACTION_WHEEL:
                    out.action = MouseAction::Wheel;
                    break;
                case pb::MOUSE_ACTION_DOUBLE_CLICK:
                    out.action = MouseAction::DoubleClick;
                    break;
                default:
                    out.action = MouseAction::Move;
                    break;
            }
            switch (m.button()) {
                case pb::MOUSE_BUTTON_LEFT:
                    out.button = MouseButton::Left;
                    break;
                case pb::MOUSE_BUTTON_RIGHT:
                    out.button = MouseButton::Right;
                    break;
                case pb::MOUSE_BUTTON_MIDDLE:
                    out.button = MouseButton::Middle;
                    break;
                default:
                    out.button = MouseButton::None;
                    break;
            }
            out.modifiers = m.modifiers();
            out.x = m.x();
            out.y = m.y();
            out.wheelDelta = m.wheel_delta();
            out.rayOrigin = fromProto(m.ray_origin());
            out.rayDirection = fromProto(m.ray_direction());
            if (m.has_picked())
                out.picked = entityRef(m.picked(), m.picked_owner());
            if (m.has_picked_vertex())
                out.pickedVertex = VertexId{m.picked_vertex()};
            return EventMessage{std::move(out)};
        }
        case pb::Event::kKey: {
            const auto& k = e.key();
            KeyEvent out;
            out.action =
                k.action() == pb::KEY_ACTION_RELEASE ? KeyAction::Release : KeyAction::Press;
            out.key = k.key();
            out.text = k.text();
            out.modifiers = k.modifiers();
            out.autoRepeat = k.auto_repeat();
            return EventMessage{std::move(out)};
        }
        case pb::Event::kSelectionChanged:
            return EventMessage{
                SelectionChangedEvent{selectionFrom(e.selection_changed().selection())}};
        case pb::Event::kVertexEdited: {
            const auto& v = e.vertex_edited();
            if (v.positions_size() != 3 * v.vertex_ids_size()) {
                return protocolError("vertex_edited: needs 3 positions per vertex id");
            }
            VertexEditedEvent out;
            out.mesh = MeshId{v.mesh()};
            out.owner = v.owner();
            switch (v.reason()) {
                case pb::EDIT_REASON_BEGIN_DRAG:
                    out.reason = EditReason::BeginDrag;
                    break;
                case pb::EDIT_REASON_DRAG:
                    out.reason = EditReason::Drag;
                    break;
                case pb::EDIT_REASON_END_DRAG:
                    out.reason = EditReason::EndDrag;
                    break;
                default:
                    out.reason = EditReason::Select;
                    break;
            }
            for (int i = 0; i < v.vertex_ids_size(); ++i) {
                out.vertices.emplace_back(v.vertex_ids(i));
                out.positions.push_back(
                    {v.positions(3 * i), v.positions(3 * i + 1), v.positions(3 * i + 2)});
            }
            if (v.exact_offset_size() == 3) {
                auto x = Rational::parse(v.exact_offset(0));
                auto y = Rational::parse(v.exact_offset(1));
                auto z = Rational::parse(v.exact_offset(2));
                if (!x || !y || !z) {
                    return protocolError("vertex_edited: exact_offset is not three rationals");
                }
                out.exactOffset = ExactPoint3{x.value(), y.value(), z.value()};
            } else if (v.exact_offset_size() != 0) {
                return protocolError("vertex_edited: exact_offset needs x, y and z");
            }
            return EventMessage{std::move(out)};
        }
        case pb::Event::kAnimationsDone:
            return EventMessage{AnimationsDoneEvent{BarrierId{e.animations_done().barrier()}}};
        case pb::Event::kStepPermission: {
            const auto& s = e.step_permission();
            StepMode mode = StepMode::Step;
            switch (s.mode()) {
                case pb::STEP_MODE_NEXT_PHASE:
                    mode = StepMode::NextPhase;
                    break;
                case pb::STEP_MODE_RUN:
                    mode = StepMode::Run;
                    break;
                case pb::STEP_MODE_ABORT:
                    mode = StepMode::Abort;
                    break;
                default:
                    break;
            }
            return EventMessage{StepPermissionEvent{CheckpointId{s.checkpoint()}, mode}};
        }
        default:
            return protocolError("an event of an unknown kind");
    }
}

Result<QueryReplyMessage> replyFrom(const pb::QueryReply& r) {
    QueryReplyMessage out;
    out.query = r.query();
    out.error = r.error();
    switch (r.result_case()) {
        case pb::QueryReply::kSelection:
            out.result = selectionFrom(r.selection());
            break;
        case pb::QueryReply::kSnapshot: {
            Snapshot snap;
            snap.worldHash = r.snapshot().world_hash();
            for (const auto& m : r.snapshot().meshes()) {
                MeshSnapshot ms;
                ms.mesh = MeshId{m.mesh()};
                ms.owner = m.owner();
                ms.properties = fromProto(m.properties());
                ms.ownerConnected = m.owner_connected();
                if (auto ok = applyGraphDiff(ms.graph, m.graph()); !ok) {
                    return protocolError("snapshot of mesh " + std::to_string(m.mesh()) + ": " +
                                         ok.error().describe());
                }
                // The graph is what the viewer shows, not a change to send: edited and
                // passed to updateMesh it is compared with what was sent, so only the
                // edit goes out (a pending reset would send it whole).
                GraphAccess::consumeChanges(ms.graph);
                snap.meshes.push_back(std::move(ms));
            }
            for (const auto& t : r.snapshot().texts()) {
                snap.texts.push_back(
                    {TextId{t.text()}, t.owner(), fromProto(t.properties()), t.owner_connected()});
            }
            out.result = std::move(snap);
            break;
        }
        case pb::QueryReply::kWorldHash:
            out.result = WorldHash{r.world_hash().hash(), r.world_hash().entity_count()};
            break;
        case pb::QueryReply::kCamera:
            out.result = fromProto(r.camera());
            break;
        case pb::QueryReply::kSyncedSeq:
            out.result = r.synced_seq();
            break;
        case pb::QueryReply::kScreenshot: {
            const auto& s = r.screenshot();
            Screenshot shot{s.width(), s.height(), s.path(), {}, s.svg()};
            shot.png.assign(s.png().begin(), s.png().end());
            out.result = std::move(shot);
            break;
        }
        case pb::QueryReply::kVideo: {
            const auto& v = r.video();
            out.result = Video{v.path(),   v.width(),     v.height(), v.fps(),
                               v.frames(), v.from_step(), v.to_step()};
            break;
        }
        default:
            break;
    }
    return out;
}

}  // namespace

Result<IncomingMessage> decodeIncoming(std::string_view frame) {
    pb::Envelope e;
    if (!e.ParseFromArray(frame.data(), static_cast<int>(frame.size()))) {
        return protocolError("a frame from the viewer does not parse as nubuck.v1.Envelope");
    }
    switch (e.body_case()) {
        case pb::Envelope::kWelcome: {
            const auto& w = e.welcome();
            return IncomingMessage{
                WelcomeMessage{w.session(), w.protocol_major(), w.protocol_minor(), w.viewer_name(),
                               w.limits().max_frame_bytes(), w.limits().heartbeat_interval_ms(),
                               w.limits().heartbeat_timeout_ms()}};
        }
        case pb::Envelope::kRefused:
            return IncomingMessage{RefusedMessage{
                e.refused().reason(), e.refused().protocol_major(), e.refused().protocol_minor()}};
        case pb::Envelope::kHeartbeat:
            return IncomingMessage{HeartbeatMessage{}};
        case pb::Envelope::kGoodbye:
            return IncomingMessage{GoodbyeMessage{e.goodbye().reason()}};
        case pb::Envelope::kError: {
            const auto& err = e.error();
            ViewerErrorMessage out;
            out.error =
                Error{fromProto(err.code()), err.message(), err.field(), err.offending_seq()};
            out.noHandshake = err.code() == pb::ERROR_CODE_NO_HANDSHAKE;
            return IncomingMessage{std::move(out)};
        }
        case pb::Envelope::kEvent: {
            auto event = eventFrom(e.event());
            if (!event)
                return event.error();
            return IncomingMessage{std::move(event).value()};
        }
        case pb::Envelope::kQueryReply: {
            auto reply = replyFrom(e.query_reply());
            if (!reply)
                return reply.error();
            return IncomingMessage{std::move(reply).value()};
        }
        default:
            return protocolError("the viewer sent a message a client does not expect (body " +
                                 std::to_string(static_cast<int>(e.body_case())) + ")");
    }
}

std::optional<std::uint32_t> waitingCheckpointOf(std::string_view body) {
    pb::Envelope e;
    if (!e.ParseFromArray(body.data(), int(body.size())) || !e.has_step_checkpoint() ||
        !e.step_checkpoint().wait()) {
        return std::nullopt;
    }
    return e.step_checkpoint().checkpoint();
}

bool isQuery(std::string_view body) {
    pb::Envelope e;
    return e.ParseFromArray(body.data(), int(body.size())) && e.has_query();
}

bool isStepCheckpoint(std::string_view body) {
    pb::Envelope e;
    return e.ParseFromArray(body.data(), int(body.size())) && e.has_step_checkpoint();
}

}  // namespace nb::detail
