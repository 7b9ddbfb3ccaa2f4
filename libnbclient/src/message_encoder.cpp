// nb types -> protocol v1 envelope bodies (client -> viewer).
#include <utility>

#include "message_codec.h"
#include "proto_convert.h"

namespace nb::detail {

namespace pb = nubuck::v1;

namespace {

std::string serialize(const pb::Envelope& envelope) {
    std::string out;
    envelope.SerializeToString(&out);
    return out;
}

void putVarint(std::string& out, std::uint64_t value) {
    while (value >= 0x80) {
        out.push_back(static_cast<char>((value & 0x7f) | 0x80));
        value >>= 7;
    }
    out.push_back(static_cast<char>(value));
}

pb::ShadingMode wireShading(ShadingMode m) {
    switch (m) {
        case ShadingMode::ViewerDefault:
            return pb::SHADING_MODE_UNSPECIFIED;
        case ShadingMode::Flat:
            return pb::SHADING_MODE_FLAT;
        case ShadingMode::Smooth:
            return pb::SHADING_MODE_SMOOTH;
        case ShadingMode::Lambert:
            return pb::SHADING_MODE_LAMBERT;
        case ShadingMode::BlinnPhong:
            return pb::SHADING_MODE_BLINN_PHONG;
        case ShadingMode::CookTorrance:
            return pb::SHADING_MODE_COOK_TORRANCE;
        case ShadingMode::Unlit:
            return pb::SHADING_MODE_UNLIT;
    }
    return pb::SHADING_MODE_UNSPECIFIED;
}

ShadingMode nbShading(pb::ShadingMode m) {
    switch (m) {
        case pb::SHADING_MODE_FLAT:
            return ShadingMode::Flat;
        case pb::SHADING_MODE_SMOOTH:
            return ShadingMode::Smooth;
        case pb::SHADING_MODE_LAMBERT:
            return ShadingMode::Lambert;
        case pb::SHADING_MODE_BLINN_PHONG:
            return ShadingMode::BlinnPhong;
        case pb::SHADING_MODE_COOK_TORRANCE:
            return ShadingMode::CookTorrance;
        case pb::SHADING_MODE_UNLIT:
            return ShadingMode::Unlit;
        default:
            return ShadingMode::ViewerDefault;
    }
}

pb::ElementStyle wireElementStyle(ElementStyle s) {
    switch (s) {
        case ElementStyle::Lines:
            return pb::ELEMENT_STYLE_LINES;
        case ElementStyle::Billboards:
            return pb::ELEMENT_STYLE_BILLBOARDS;
        case ElementStyle::Impostors:
            return pb::ELEMENT_STYLE_IMPOSTORS;
        case ElementStyle::ViewerDefault:
            break;
    }
    return pb::ELEMENT_STYLE_UNSPECIFIED;
}

ElementStyle nbElementStyle(pb::ElementStyle s) {
    switch (s) {
        case pb::ELEMENT_STYLE_LINES:
            return ElementStyle::Lines;
        case pb::ELEMENT_STYLE_BILLBOARDS:
            return ElementStyle::Billboards;
        case pb::ELEMENT_STYLE_IMPOSTORS:
            return ElementStyle::Impostors;
        default:
            return ElementStyle::ViewerDefault;
    }
}

pb::TransparencyMode wireTransparency(TransparencyMode m) {
    switch (m) {
        case TransparencyMode::Opaque:
            return pb::TRANSPARENCY_MODE_OPAQUE;
        case TransparencyMode::BackFront:
            return pb::TRANSPARENCY_MODE_BACK_FRONT;
        case TransparencyMode::Sorted:
            return pb::TRANSPARENCY_MODE_SORTED;
        case TransparencyMode::DepthPeeling:
            return pb::TRANSPARENCY_MODE_DEPTH_PEELING;
    }
    return pb::TRANSPARENCY_MODE_UNSPECIFIED;
}

TransparencyMode nbTransparency(pb::TransparencyMode m) {
    switch (m) {
        case pb::TRANSPARENCY_MODE_BACK_FRONT:
            return TransparencyMode::BackFront;
        case pb::TRANSPARENCY_MODE_SORTED:
            return TransparencyMode::Sorted;
        case pb::TRANSPARENCY_MODE_DEPTH_PEELING:
            return TransparencyMode::DepthPeeling;
        default:
            return TransparencyMode::Opaque;
    }
}

pb::Orientation wireOrientation(Orientation o) {
    return o == Orientation::Horizontal ? pb::ORIENTATION_HORIZONTAL : pb::ORIENTATION_VERTICAL;
}

void toProto(const WidgetValue& value, pb::WidgetValue* out) {
    if (auto* b = std::get_if<bool>(&value))
        out->set_checked(*b);
    if (auto* d = std::get_if<double>(&value))
        out->set_number(*d);
    if (auto* i = std::get_if<std::uint32_t>(&value))
        out->set_index(*i);
    if (auto* s = std::get_if<std::string>(&value))
        out->set_text(*s);
}

void toProto(const WidgetSpec& w, pb::Widget* out) {
    out->set_id(w.id.value());
    out->set_text(w.text);
    out->set_tooltip(w.tooltip);
    out->set_disabled(w.disabled);
    std::visit(
        [&](const auto& kind) {
            using T = std::decay_t<decltype(kind)>;
            if constexpr (std::is_same_v<T, ButtonSpec>) {
                out->mutable_button();
            } else if constexpr (std::is_same_v<T, CheckboxSpec>) {
                out->mutable_checkbox()->set_checked(kind.checked);
            } else if constexpr (std::is_same_v<T, SpinBoxSpec>) {
                auto* s = out->mutable_spin_box();
                s->set_decimal(kind.decimal);
                s->set_value(kind.value);
                s->set_minimum(kind.minimum);
                s->set_maximum(kind.maximum);
                s->set_step(kind.step);
                s->set_decimals(kind.decimals);
                s->set_progress_bar(kind.progressBar);
            } else if constexpr (std::is_same_v<T, SliderSpec>) {
                auto* s = out->mutable_slider();
                s->set_value(kind.value);
                s->set_minimum(kind.minimum);
                s->set_maximum(kind.maximum);
                s->set_step(kind.step);
                s->set_orientation(wireOrientation(kind.orientation));
            } else if constexpr (std::is_same_v<T, ComboBoxSpec>) {
                auto* c = out->mutable_combo_box();
                for (const auto& item : kind.items)
                    c->add_items(item);
                c->set_current(kind.current);
            } else if constexpr (std::is_same_v<T, LabelSpec>) {
                out->mutable_label()->set_text(kind.text);
            } else if constexpr (std::is_same_v<T, FilePathSpec>) {
                auto* f = out->mutable_file_path();
                f->set_path(kind.path);
                f->set_mode(kind.mode == FileDialogMode::Save ? pb::FILE_DIALOG_MODE_SAVE
                                                              : pb::FILE_DIALOG_MODE_OPEN);
                for (const auto& extension : kind.extensions)
                    f->add_extensions(extension);
            } else if constexpr (std::is_same_v<T, BoxSpec>) {
                auto* box = out->mutable_box();
                box->set_orientation(wireOrientation(kind.orientation));
                for (const WidgetSpec& child : kind.children)
                    toProto(child, box->add_children());
            }
        },
        w.kind);
}

}  // namespace

// --- shared value types -------------------------------------------------------------

void toProto(const Vec3& v, pb::Vec3* out) {
    out->set_x(v.x);
    out->set_y(v.y);
    out->set_z(v.z);
}
Vec3 fromProto(const pb::Vec3& v) {
    return {v.x(), v.y(), v.z()};
}
void toProto(const Color& c, pb::Color* out) {
    out->set_r(c.r);
    out->set_g(c.g);
    out->set_b(c.b);
    out->set_a(c.a);
}
Color fromProto(const pb::Color& c) {
    return {c.r(), c.g(), c.b(), c.a()};
}

void toProto(const MeshProperties& p, pb::MeshProperties* out) {
    if (p.name)
        out->set_name(*p.name);
    if (p.renderMode)
        out->set_render_mode(static_cast<std::uint32_t>(*p.renderMode));
    if (p.shading)
        out->set_shading(wireShading(*p.shading));
    if (p.transparencyMode)
        out->set_transparency_mode(wireTransparency(*p.transparencyMode));
    if (p.opacity)
        out->set_opacity(*p.opacity);
    if (p.visible)
        out->set_visible(*p.visible);
    if (p.worldPosition)
        toProto(*p.worldPosition, out->mutable_world_position());
    if (p.worldScale)
        toProto(*p.worldScale, out->mutable_world_scale());
    if (p.defaultVertexColor)
        toProto(*p.defaultVertexColor, out->mutable_default_vertex_color());
    if (p.defaultEdgeColor)
        toProto(*p.defaultEdgeColor, out->mutable_default_edge_color());
    if (p.defaultFaceColor)
        toProto(*p.defaultFaceColor, out->mutable_default_face_color());
    if (p.defaultVertexSize)
        out->set_default_vertex_size(*p.defaultVertexSize);
    if (p.defaultEdgeWidth)
        out->set_default_edge_width(*p.defaultEdgeWidth);
    if (p.elementStyle)
        out->set_element_style(wireElementStyle(*p.elementStyle));
    if (p.hiddenLines)
        out->set_hidden_lines(*p.hiddenLines);
}

MeshProperties fromProto(const pb::MeshProperties& p) {
    MeshProperties out;
    if (p.has_name())
        out.name = p.name();
    if (p.has_render_mode())
        out.renderMode = static_cast<RenderMode>(p.render_mode() & 15u);
    if (p.has_shading())
        out.shading = nbShading(p.shading());
    if (p.has_transparency_mode())
        out.transparencyMode = nbTransparency(p.transparency_mode());
    if (p.has_opacity())
        out.opacity = p.opacity();
    if (p.has_visible())
        out.visible = p.visible();
    if (p.has_world_position())
        out.worldPosition = fromProto(p.world_position());
    if (p.has_world_scale())
        out.worldScale = fromProto(p.world_scale());
    if (p.has_default_vertex_color())
        out.defaultVertexColor = fromProto(p.default_vertex_color());
    if (p.has_default_edge_color())
        out.defaultEdgeColor = fromProto(p.default_edge_color());
    if (p.has_default_face_color())
        out.defaultFaceColor = fromProto(p.default_face_color());
    if (p.has_default_vertex_size())
        out.defaultVertexSize = p.default_vertex_size();
    if (p.has_default_edge_width())
        out.defaultEdgeWidth = p.default_edge_width();
    if (p.has_element_style())
        out.elementStyle = nbElementStyle(p.element_style());
    if (p.has_hidden_lines())
        out.hiddenLines = p.hidden_lines();
    return out;
}

void toProto(const TextProperties& p, pb::TextProperties* out) {
    if (p.text)
        out->set_text(*p.text);
    if (p.worldPosition)
        toProto(*p.worldPosition, out->mutable_world_position());
    if (p.color)
        toProto(*p.color, out->mutable_color());
    if (p.size)
        out->set_size(*p.size);
    if (p.visible)
        out->set_visible(*p.visible);
}

TextProperties fromProto(const pb::TextProperties& p) {
    TextProperties out;
    if (p.has_text())
        out.text = p.text();
    if (p.has_world_position())
        out.worldPosition = fromProto(p.world_position());
    if (p.has_color())
        out.color = fromProto(p.color());
    if (p.has_size())
        out.size = p.size();
    if (p.has_visible())
        out.visible = p.visible();
    return out;
}

void toProto(const Camera& c, pb::Camera* out) {
    toProto(c.eye, out->mutable_eye());
    toProto(c.target, out->mutable_target());
    toProto(c.up, out->mutable_up());
    out->set_fov_y_degrees(c.fovYDegrees);
    out->set_orthographic(c.orthographic);
}

Camera fromProto(const pb::Camera& c) {
    return {fromProto(c.eye()), fromProto(c.target()), fromProto(c.up()), c.fov_y_degrees(),
            c.orthographic()};
}

// --- frames -------------------------------------------------------------------------

std::string stampFrame(std::uint32_t session, std::uint64_t seq, std::string_view body) {
    std::string out;
    out.reserve(body.size() + kFrameHeaderBytes);
    if (session != 0) {
        out.push_back(static_cast<char>(1 << 3));  // field 1, varint
        putVarint(out, session);
    }
    out.push_back(static_cast<char>(2 << 3));  // field 2, varint
    putVarint(out, seq);
    out.append(body);
    return out;
}

std::string encodeHello(const std::string& clientName, ClientInstance instance, ClientRole role,
                        bool resync, const std::string& accessToken) {
    pb::Envelope e;
    auto* h = e.mutable_hello();
    h->set_protocol_major(kProtocolMajor);
    h->set_protocol_minor(kProtocolMinor);
    h->set_client_name(clientName);
    h->set_client_instance(instance);
    h->set_role(role == ClientRole::OperatorHost ? pb::PEER_ROLE_OPERATOR_HOST
                                                 : pb::PEER_ROLE_CLIENT);
    h->set_resync(resync);
    h->set_access_token(accessToken);
    return serialize(e);
}

std::string encodeHeartbeat() {
    pb::Envelope e;
    e.mutable_heartbeat();
    return serialize(e);
}

std::string encodeGoodbye(const std::string& reason) {
    pb::Envelope e;
    e.mutable_goodbye()->set_reason(reason);
    return serialize(e);
}

std::string encodeCreateMesh(std::uint32_t mesh, const MeshProperties& properties) {
    pb::Envelope e;
    auto* m = e.mutable_create_mesh();
    m->set_mesh(mesh);
    toProto(properties, m->mutable_properties());
    return serialize(e);
}

std::string encodeCreateText(std::uint32_t text, const TextProperties& properties) {
    pb::Envelope e;
    auto* t = e.mutable_create_text();
    t->set_text(text);
    toProto(properties, t->mutable_properties());
    return serialize(e);
}

std::string encodeDestroy(EntityKind kind, std::uint32_t id) {
    pb::Envelope e;
    auto* ref = e.mutable_destroy_entity()->mutable_entity();
    ref->set_kind(kind == EntityKind::Mesh   ? pb::ENTITY_KIND_MESH
                  : kind == EntityKind::Text ? pb::ENTITY_KIND_TEXT
                                             : pb::ENTITY_KIND_TRANSFORM_GIZMO);
    ref->set_id(id);
    return serialize(e);
}

std::string encodeSetMeshProperties(std::uint32_t mesh, const MeshProperties& properties) {
    pb::Envelope e;
    auto* m = e.mutable_set_mesh_properties();
    m->set_mesh(mesh);
    toProto(properties, m->mutable_properties());
    return serialize(e);
}

std::string encodeSetTextProperties(std::uint32_t text, const TextProperties& properties) {
    pb::Envelope e;
    auto* t = e.mutable_set_text_properties();
    t->set_text(text);
    toProto(properties, t->mutable_properties());
    return serialize(e);
}

std::string encodeApplyTransformation(std::uint32_t mesh) {
    pb::Envelope e;
    e.mutable_apply_transformation()->set_mesh(mesh);
    return serialize(e);
}

std::string encodeLog(LogLevel level, std::string_view text) {
    pb::Envelope e;
    auto* l = e.mutable_log();
    l->set_level(toProto(level));
    l->set_text(std::string(text));
    return serialize(e);
}

std::string encodeRegisterOperator(std::uint32_t op, const OperatorSpec& spec) {
    pb::Envelope e;
    auto* r = e.mutable_register_operator();
    r->set_op(op);
    switch (spec.menu) {
        case Menu::Scene:
            r->set_menu(pb::MENU_SCENE);
            break;
        case Menu::Object:
            r->set_menu(pb::MENU_OBJECT);
            break;
        case Menu::Vertex:
            r->set_menu(pb::MENU_VERTEX);
            break;
        case Menu::Algorithm:
            r->set_menu(pb::MENU_ALGORITHM);
            break;
    }
    r->set_label(spec.label);
    r->set_shortcut(spec.shortcut);
    switch (spec.kind) {
        case OperatorKind::Generator:
            r->set_kind(pb::OPERATOR_KIND_GENERATOR);
            break;
        case OperatorKind::Mesh:
            r->set_kind(pb::OPERATOR_KIND_MESH);
            break;
        case OperatorKind::Vertex:
            r->set_kind(pb::OPERATOR_KIND_VERTEX);
            break;
        case OperatorKind::Algorithm:
            r->set_kind(pb::OPERATOR_KIND_ALGORITHM);
            break;
    }
    r->set_submenu(spec.submenu);
    r->set_description(spec.description);
    return serialize(e);
}

std::string encodeUnregisterOperator(std::uint32_t op) {
    pb::Envelope e;
    e.mutable_unregister_operator()->set_op(op);
    return serialize(e);
}

std::string encodeOperatorFinished(std::uint32_t op, bool declined, const std::string& reason) {
    pb::Envelope e;
    auto* f = e.mutable_operator_finished();
    f->set_op(op);
    f->set_declined(declined);
    f->set_reason(reason);
    return serialize(e);
}

std::string encodeDefinePanel(std::uint32_t op, const WidgetSpec& root) {
    pb::Envelope e;
    auto* p = e.mutable_define_panel();
    p->set_op(op);
    toProto(root, p->mutable_root());
    return serialize(e);
}

std::string encodeUpdateWidget(std::uint32_t op, std::uint32_t widget, const WidgetUpdate& update) {
    pb::Envelope e;
    auto* u = e.mutable_update_widget();
    u->set_op(op);
    u->set_widget(widget);
    if (!std::holds_alternative<std::monostate>(update.value)) {
        toProto(update.value, u->mutable_value());
    }
    if (update.disabled)
        u->set_disabled(*update.disabled);
    if (update.minimum)
        u->set_minimum(*update.minimum);
    if (update.maximum)
        u->set_maximum(*update.maximum);
    for (const auto& item : update.items)
        u->add_items(item);
    return serialize(e);
}

std::string encodeEnableVertexEditor(std::uint32_t mesh, ClientInstance owner, bool enabled,
                                     std::uint32_t axisFlags, bool editModeOnly) {
    pb::Envelope e;
    auto* v = e.mutable_enable_vertex_editor();
    v->set_mesh(mesh);
    v->set_owner(owner);
    v->set_enabled(enabled);
    v->set_axis_flags(axisFlags);
    v->set_edit_mode_only(editModeOnly);
    return serialize(e);
}

std::string encodeAnimation(std::uint32_t animation, const Animation& spec) {
    pb::Envelope e;
    auto* a = e.mutable_animation();
    a->set_animation(animation);
    for (const AnimationTrack& t : spec.tracks()) {
        auto* track = a->add_tracks();
        track->set_mesh(t.mesh.value());
        track->set_owner(t.owner);
        track->set_kind(toProto(t.kind));
        track->mutable_ids()->Add(t.ids.begin(), t.ids.end());
        switch (t.property) {
            case AnimatedProperty::Position:
                track->set_property(pb::ANIMATED_PROPERTY_POSITION);
                break;
            case AnimatedProperty::Color:
                track->set_property(pb::ANIMATED_PROPERTY_COLOR);
                break;
            case AnimatedProperty::Size:
                track->set_property(pb::ANIMATED_PROPERTY_SIZE);
                break;
        }
        track->mutable_targets()->Add(t.targets.begin(), t.targets.end());
    }
    switch (spec.timing()) {
        case Timing::FixedTime:
            a->set_timing(pb::TIMING_FIXED_TIME);
            break;
        case Timing::Velocity:
            a->set_timing(pb::TIMING_VELOCITY);
            break;
        case Timing::Acceleration:
            a->set_timing(pb::TIMING_ACCELERATION);
            break;
    }
    a->set_duration_secs(spec.durationSecs());
    a->set_velocity(spec.velocityValue());
    a->set_acceleration(spec.accelerationValue());
    switch (spec.playMode()) {
        case PlayMode::UntilDone:
            a->set_play_mode(pb::PLAY_MODE_UNTIL_DONE);
            break;
        case PlayMode::For:
            a->set_play_mode(pb::PLAY_MODE_FOR);
            break;
        case PlayMode::UntilEvent:
            a->set_play_mode(pb::PLAY_MODE_UNTIL_EVENT);
            break;
    }
    a->set_play_for_secs(spec.playForSecs());
    return serialize(e);
}

std::string encodeStopAnimation(std::uint32_t animation) {
    pb::Envelope e;
    e.mutable_stop_animation()->set_animation(animation);
    return serialize(e);
}

std::string encodeWaitForAnimations(std::uint32_t barrier,
                                    std::span<const AnimationId> animations) {
    pb::Envelope e;
    auto* w = e.mutable_wait_for_animations();
    w->set_barrier(barrier);
    for (AnimationId a : animations)
        w->add_animations(a.value());
    return serialize(e);
}

std::string encodeStepCheckpoint(std::uint32_t checkpoint, const StepCheckpoint& spec, bool wait) {
    pb::Envelope e;
    auto* s = e.mutable_step_checkpoint();
    s->set_checkpoint(checkpoint);
    s->set_phase(spec.phase);
    s->set_description(spec.description);
    s->set_step_index(spec.stepIndex);
    s->set_wait(wait);
    return serialize(e);
}

std::string encodeSetCamera(const Camera& camera, bool frameScene) {
    pb::Envelope e;
    auto* c = e.mutable_set_camera();
    if (!frameScene)
        toProto(camera, c->mutable_camera());
    c->set_frame_scene(frameScene);
    return serialize(e);
}

std::string encodeQuery(std::uint32_t query, QueryKind kind, const ScreenshotRequest& screenshot,
                        std::span<const EntityRef> entities, const VideoRequest& video) {
    pb::Envelope e;
    auto* q = e.mutable_query();
    q->set_query(query);
    switch (kind) {
        case QueryKind::Selection:
            q->mutable_selection();
            break;
        case QueryKind::Snapshot: {
            auto* s = q->mutable_snapshot();
            for (const EntityRef& entity : entities) {
                auto* ref = s->add_entities();
                ref->set_kind(entity.kind == EntityKind::Mesh ? pb::ENTITY_KIND_MESH
                                                              : pb::ENTITY_KIND_TEXT);
                ref->set_id(entity.id);
                s->add_owners(entity.owner);
            }
            break;
        }
        case QueryKind::WorldHash:
            q->mutable_world_hash();
            break;
        case QueryKind::Camera:
            q->mutable_camera();
            break;
        case QueryKind::Sync:
            q->mutable_sync();
            break;
        case QueryKind::Screenshot: {
            auto* s = q->mutable_screenshot();
            s->set_width(screenshot.width);
            s->set_height(screenshot.height);
            s->set_path(screenshot.path);
            s->set_return_png(screenshot.returnPng);
            s->set_format(screenshot.format == ImageFormat::Svg ? pb::IMAGE_FORMAT_SVG
                                                                : pb::IMAGE_FORMAT_PNG);
            break;
        }
        case QueryKind::Video: {
            auto* v = q->mutable_video();
            v->set_path(video.path);
            v->set_width(video.width);
            v->set_height(video.height);
            v->set_fps(video.fps);
            v->set_from_step(video.fromStep);
            v->set_to_step(video.toStep);
            v->set_step_secs(video.stepSecs);
            break;
        }
    }
    return serialize(e);
}

}  // namespace nb::detail
