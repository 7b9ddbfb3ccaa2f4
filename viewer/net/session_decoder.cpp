#include "viewer/net/session_decoder.h"

#include <cmath>
#include <set>

#include "viewer/net/decode_support.h"

namespace nb::viewer::net {

namespace pb = nubuck::v1;
using detail::at;
using detail::badEnum;
using detail::checkFinite;
using detail::fail;

namespace {

// Panels nest boxes; protobuf already stops at 100 levels, and a panel deeper than this
// is a mistake rather than a layout.
constexpr int kMaxPanelDepth = 32;

CommandResult checkRange(double value, double minimum, double maximum, const std::string& path) {
    if (auto e = checkFinite(value, path + ".value"))
        return e;
    if (auto e = checkFinite(minimum, path + ".minimum"))
        return e;
    if (auto e = checkFinite(maximum, path + ".maximum"))
        return e;
    if (minimum > maximum) {
        return fail(ErrorCode::OutOfRange, path + ".minimum", "minimum is above maximum");
    }
    if (value < minimum || value > maximum) {
        return fail(ErrorCode::OutOfRange, path + ".value",
                    "value " + std::to_string(value) + " is outside [" + std::to_string(minimum) +
                        ", " + std::to_string(maximum) + "]");
    }
    return std::nullopt;
}

Orientation orientation(int value) {
    return value == pb::ORIENTATION_HORIZONTAL ? Orientation::Horizontal : Orientation::Vertical;
}

CommandResult decodeWidget(const pb::Widget& w, const std::string& path, int depth,
                           std::set<std::uint32_t>& ids, WidgetSpec& out) {
    if (depth > kMaxPanelDepth) {
        return fail(ErrorCode::OutOfRange, path, "panel nests deeper than 32 levels");
    }
    if (!ids.insert(w.id()).second) {
        return fail(ErrorCode::DuplicateId, path + ".id",
                    "widget id " + std::to_string(w.id()) + " is used twice in the panel");
    }
    out.id = w.id();
    out.text = w.text();
    out.tooltip = w.tooltip();
    out.disabled = w.disabled();
    switch (w.kind_case()) {
        case pb::Widget::kButton:
            out.kind = ButtonSpec{};
            break;
        case pb::Widget::kCheckbox:
            out.kind = CheckboxSpec{w.checkbox().checked()};
            break;
        case pb::Widget::kSpinBox: {
            const pb::SpinBox& s = w.spin_box();
            if (auto e = checkRange(s.value(), s.minimum(), s.maximum(), path + ".spin_box")) {
                return e;
            }
            if (auto e = checkFinite(s.step(), path + ".spin_box.step"))
                return e;
            out.kind = SpinBoxSpec{s.decimal(), s.value(),    s.minimum(),     s.maximum(),
                                   s.step(),    s.decimals(), s.progress_bar()};
            break;
        }
        case pb::Widget::kSlider: {
            const pb::Slider& s = w.slider();
            if (auto e = checkRange(s.value(), s.minimum(), s.maximum(), path + ".slider")) {
                return e;
            }
            if (auto e = checkFinite(s.step(), path + ".slider.step"))
                return e;
            out.kind = SliderSpec{s.value(), s.minimum(), s.maximum(), s.step(),
                                  orientation(s.orientation())};
            break;
        }
        case pb::Widget::kComboBox: {
            const pb::ComboBox& c = w.combo_box();
            if (c.items_size() > 0 && c.current() >= std::uint32_t(c.items_size())) {
                return fail(ErrorCode::OutOfRange, path + ".combo_box.current",
                            "current item " + std::to_string(c.current()) + " but only " +
                                std::to_string(c.items_size()) + " items");
            }
            out.kind = ComboBoxSpec{{c.items().begin(), c.items().end()}, c.current()};
            break;
        }
        case pb::Widget::kLabel:
            out.kind = LabelSpec{w.label().text()};
            break;
        case pb::Widget::kFilePath: {
            const pb::FilePath& f = w.file_path();
            if (f.mode() != pb::FILE_DIALOG_MODE_UNSPECIFIED &&
                f.mode() != pb::FILE_DIALOG_MODE_OPEN && f.mode() != pb::FILE_DIALOG_MODE_SAVE) {
                return fail(ErrorCode::OutOfRange, path + ".file_path.mode",
                            "unknown file dialog mode " + std::to_string(f.mode()));
            }
            out.kind = FilePathSpec{
                f.path(),
                f.mode() == pb::FILE_DIALOG_MODE_SAVE ? FileDialogMode::Save : FileDialogMode::Open,
                {f.extensions().begin(), f.extensions().end()}};
            break;
        }
        case pb::Widget::kBox: {
            BoxLayoutSpec box;
            box.orientation = orientation(w.box().orientation());
            box.children.resize(std::size_t(w.box().children_size()));
            for (int i = 0; i < w.box().children_size(); ++i) {
                if (auto e = decodeWidget(w.box().children(i),
                                          at(path + ".box.children", std::size_t(i)), depth + 1,
                                          ids, box.children[std::size_t(i)])) {
                    return e;
                }
            }
            out.kind = std::move(box);
            break;
        }
        case pb::Widget::KIND_NOT_SET:
            return fail(ErrorCode::Malformed, path, "widget has no kind (button, slider, ...)");
    }
    return std::nullopt;
}

CommandResult decodeAnimation(const pb::Animation& a, ClientInstance sender, AnimationSpec& out) {
    out.animation = a.animation();
    switch (a.timing()) {
        case pb::TIMING_UNSPECIFIED:
        case pb::TIMING_FIXED_TIME:
            out.timing = AnimationTiming::FixedTime;
            break;
        case pb::TIMING_VELOCITY:
            out.timing = AnimationTiming::Velocity;
            break;
        case pb::TIMING_ACCELERATION:
            out.timing = AnimationTiming::Acceleration;
            break;
        default:
            return badEnum("timing", a.timing());
    }
    switch (a.play_mode()) {
        case pb::PLAY_MODE_UNSPECIFIED:
        case pb::PLAY_MODE_UNTIL_DONE:
            out.playMode = AnimationPlayMode::UntilDone;
            break;
        case pb::PLAY_MODE_FOR:
            out.playMode = AnimationPlayMode::For;
            break;
        case pb::PLAY_MODE_UNTIL_EVENT:
            out.playMode = AnimationPlayMode::UntilEvent;
            break;
        default:
            return badEnum("play_mode", a.play_mode());
    }
    for (const char* name : {"duration_secs", "velocity", "acceleration", "play_for_secs"}) {
        const double v = std::string_view(name) == "duration_secs"  ? a.duration_secs()
                         : std::string_view(name) == "velocity"     ? a.velocity()
                         : std::string_view(name) == "acceleration" ? a.acceleration()
                                                                    : a.play_for_secs();
        if (auto e = checkFinite(v, name))
            return e;
        if (v < 0)
            return fail(ErrorCode::OutOfRange, name, "must be >= 0");
    }
    if (out.timing == AnimationTiming::Velocity && a.velocity() <= 0) {
        return fail(ErrorCode::OutOfRange, "velocity", "velocity timing needs velocity > 0");
    }
    if (out.timing == AnimationTiming::Acceleration && a.acceleration() <= 0) {
        return fail(ErrorCode::OutOfRange, "acceleration",
                    "acceleration timing needs acceleration > 0");
    }
    out.durationSecs = a.duration_secs();
    out.velocity = a.velocity();
    out.acceleration = a.acceleration();
    out.playForSecs = a.play_for_secs();
    for (int t = 0; t < a.tracks_size(); ++t) {
        const pb::AnimationTrack& track = a.tracks(t);
        const std::string path = at("tracks", std::size_t(t));
        AnimationTrack decoded;
        decoded.mesh = MeshKey{detail::resolveOwner(track.owner(), sender), track.mesh()};
        auto kind = wire::elementKindFromWire(track.kind());
        if (!kind)
            return badEnum(path + ".kind", track.kind());
        decoded.kind = *kind;
        std::size_t perId = 0;
        switch (track.property()) {
            case pb::ANIMATED_PROPERTY_POSITION:
                decoded.property = AnimatedProperty::Position;
                perId = 3;
                if (decoded.kind != ElementKind::Vertex) {
                    return fail(ErrorCode::OutOfRange, path + ".kind",
                                "only vertices have positions");
                }
                break;
            case pb::ANIMATED_PROPERTY_COLOR:
                decoded.property = AnimatedProperty::Color;
                perId = 4;
                break;
            case pb::ANIMATED_PROPERTY_SIZE:
                decoded.property = AnimatedProperty::Size;
                perId = 1;
                if (decoded.kind == ElementKind::Face) {
                    return fail(ErrorCode::OutOfRange, path + ".kind", "faces have no size");
                }
                break;
            default:
                return badEnum(path + ".property", track.property());
        }
        if (std::size_t(track.targets_size()) != perId * std::size_t(track.ids_size())) {
            return fail(ErrorCode::CountMismatch, path + ".targets",
                        std::to_string(track.targets_size()) + " targets for " +
                            std::to_string(track.ids_size()) + " ids (need " +
                            std::to_string(perId) + " per id)");
        }
        for (int i = 0; i < track.targets_size(); ++i) {
            const double v = track.targets(i);
            if (auto e = checkFinite(v, at(path + ".targets", std::size_t(i))))
                return e;
            if ((decoded.property == AnimatedProperty::Color && (v < 0 || v > 1)) ||
                (decoded.property == AnimatedProperty::Size && v < 0)) {
                return fail(ErrorCode::OutOfRange, at(path + ".targets", std::size_t(i)),
                            "target " + std::to_string(v) + " is out of range");
            }
        }
        decoded.ids.assign(track.ids().begin(), track.ids().end());
        decoded.targets.assign(track.targets().begin(), track.targets().end());
        out.tracks.push_back(std::move(decoded));
    }
    return std::nullopt;
}

CommandResult decodeQuery(const pb::Envelope& env, ClientInstance sender, QueryMessage& out) {
    const pb::Query& q = env.query();
    out.query = q.query();
    out.seq = env.seq();
    switch (q.kind_case()) {
        case pb::Query::kSelection:
            out.kind = SelectionQuery{};
            break;
        case pb::Query::kWorldHash:
            out.kind = WorldHashQuery{};
            break;
        case pb::Query::kCamera:
            out.kind = CameraQuery{};
            break;
        case pb::Query::kSync:
            out.kind = SyncQuery{};
            break;
        case pb::Query::kSnapshot: {
            const pb::SnapshotQuery& s = q.snapshot();
            if (s.owners_size() != 0 && s.owners_size() != s.entities_size()) {
                return fail(ErrorCode::CountMismatch, "snapshot.owners",
                            std::to_string(s.owners_size()) + " owners for " +
                                std::to_string(s.entities_size()) + " entities");
            }
            SnapshotQuery decoded;
            for (int i = 0; i < s.entities_size(); ++i) {
                const pb::EntityRef& ref = s.entities(i);
                EntityKind kind;
                if (ref.kind() == pb::ENTITY_KIND_MESH) {
                    kind = EntityKind::Mesh;
                } else if (ref.kind() == pb::ENTITY_KIND_TEXT) {
                    kind = EntityKind::Text;
                } else {
                    return badEnum(at("snapshot.entities", std::size_t(i)) + ".kind", ref.kind());
                }
                const std::uint64_t owner = s.owners_size() ? s.owners(i) : 0;
                decoded.entities.push_back(
                    EntityKey{kind, detail::resolveOwner(owner, sender), ref.id()});
            }
            out.kind = std::move(decoded);
            break;
        }
        case pb::Query::kScreenshot: {
            const pb::ScreenshotQuery& s = q.screenshot();
            constexpr std::uint32_t kMaxSide = 32768;
            if (s.width() > kMaxSide || s.height() > kMaxSide) {
                return fail(ErrorCode::OutOfRange,
                            s.width() > kMaxSide ? "screenshot.width" : "screenshot.height",
                            "screenshots are at most 32768 pixels wide and high");
            }
            if (s.path().empty() && !s.return_png()) {
                return fail(ErrorCode::OutOfRange, "screenshot.path",
                            "neither a path nor return_png: the screenshot would go nowhere");
            }
            if (s.format() != pb::IMAGE_FORMAT_PNG && s.format() != pb::IMAGE_FORMAT_SVG) {
                return fail(ErrorCode::OutOfRange, "screenshot.format",
                            "unknown image format " + std::to_string(int(s.format())));
            }
            out.kind = ScreenshotRequest{
                s.width(), s.height(), s.path(), s.return_png(),
                s.format() == pb::IMAGE_FORMAT_SVG ? ImageFormat::Svg : ImageFormat::Png};
            break;
        }
        case pb::Query::kVideo: {
            // The host checks the rest (size, rate, range, the file) before any work.
            const pb::VideoQuery& v = q.video();
            if (v.path().empty())
                return fail(ErrorCode::OutOfRange, "video.path", "a video needs a file to go to");
            if (!std::isfinite(v.step_secs()) || v.step_secs() < 0.0) {
                return fail(ErrorCode::OutOfRange, "video.step_secs",
                            "step_secs is 0 (the default) or a positive number of seconds");
            }
            out.kind = VideoRequest{v.path(),      v.width(),   v.height(),   v.fps(),
                                    v.from_step(), v.to_step(), v.step_secs()};
            break;
        }
        case pb::Query::KIND_NOT_SET:
            return fail(ErrorCode::Malformed, "kind", "the query asks for nothing");
    }
    return std::nullopt;
}

CommandResult decodeCamera(const pb::SetCamera& s, SetCameraMessage& out) {
    out.frameScene = s.frame_scene();
    if (out.frameScene) {
        return std::nullopt;
    }
    const pb::Camera& c = s.camera();
    const pb::Vec3* vecs[] = {&c.eye(), &c.target(), &c.up()};
    const char* names[] = {"camera.eye", "camera.target", "camera.up"};
    for (int i = 0; i < 3; ++i) {
        for (double v : {vecs[i]->x(), vecs[i]->y(), vecs[i]->z()}) {
            if (auto e = checkFinite(v, names[i]))
                return e;
        }
    }
    out.camera.eye = {c.eye().x(), c.eye().y(), c.eye().z()};
    out.camera.target = {c.target().x(), c.target().y(), c.target().z()};
    out.camera.up = {c.up().x(), c.up().y(), c.up().z()};
    if (out.camera.eye == out.camera.target) {
        return fail(ErrorCode::OutOfRange, "camera.target", "eye and target coincide");
    }
    if (out.camera.up == glm::dvec3(0.0)) {
        return fail(ErrorCode::OutOfRange, "camera.up", "up is the zero vector");
    }
    out.camera.fovYDegrees = c.fov_y_degrees() == 0 ? 45.0 : c.fov_y_degrees();
    if (!std::isfinite(out.camera.fovYDegrees) || out.camera.fovYDegrees <= 0 ||
        out.camera.fovYDegrees >= 180) {
        return fail(ErrorCode::OutOfRange, "camera.fov_y_degrees",
                    "field of view must be in (0, 180)");
    }
    out.camera.orthographic = c.orthographic();
    return std::nullopt;
}

CommandResult prefixed(CommandResult result, const std::string& body) {
    if (result) {
        result->field = result->field.empty() ? body : body + "." + result->field;
    }
    return result;
}

CommandResult decodeRegisterOperator(const pb::RegisterOperator& r, SessionMessages& session) {
    if (r.menu() < 0 || r.menu() > pb::MENU_ALGORITHM)
        return badEnum("menu", r.menu());
    if (r.kind() < 0 || r.kind() > pb::OPERATOR_KIND_ALGORITHM) {
        return badEnum("kind", r.kind());
    }
    if (r.label().empty()) {
        return fail(ErrorCode::OutOfRange, "label", "an operator needs a menu label");
    }
    OperatorSpec spec;
    spec.key.op = r.op();
    spec.menu = OperatorMenu(r.menu());
    spec.label = r.label();
    spec.shortcut = r.shortcut();
    spec.kind = OperatorKind(r.kind());
    spec.submenu = r.submenu();
    spec.description = r.description();
    return session.onRegisterOperator(std::move(spec));
}

CommandResult decodeUpdateWidget(const pb::UpdateWidget& u, SessionMessages& session) {
    WidgetUpdate update;
    update.op.op = u.op();
    update.widget = u.widget();
    switch (u.value().value_case()) {
        case pb::WidgetValue::kChecked:
            update.value = u.value().checked();
            break;
        case pb::WidgetValue::kNumber:
            if (auto e = checkFinite(u.value().number(), "value.number"))
                return e;
            update.value = u.value().number();
            break;
        case pb::WidgetValue::kIndex:
            update.value = u.value().index();
            break;
        case pb::WidgetValue::kText:
            update.value = u.value().text();
            break;
        case pb::WidgetValue::VALUE_NOT_SET:
            break;
    }
    if (u.has_disabled())
        update.disabled = u.disabled();
    if (u.has_minimum()) {
        if (auto e = checkFinite(u.minimum(), "minimum"))
            return e;
        update.minimum = u.minimum();
    }
    if (u.has_maximum()) {
        if (auto e = checkFinite(u.maximum(), "maximum"))
            return e;
        update.maximum = u.maximum();
    }
    update.items.assign(u.items().begin(), u.items().end());
    return session.onUpdateWidget(std::move(update));
}

CommandResult decodeEnableVertexEditor(const pb::EnableVertexEditor& v, ClientInstance sender,
                                       SessionMessages& session) {
    if (v.axis_flags() > 7) {
        return fail(ErrorCode::OutOfRange, "axis_flags", "only bits 0 (x), 1 (y), 2 (z) exist");
    }
    VertexEditorSpec editor;
    editor.mesh = MeshKey{detail::resolveOwner(v.owner(), sender), v.mesh()};
    editor.enabled = v.enabled();
    editor.axisFlags = v.axis_flags();
    editor.editModeOnly = v.edit_mode_only();
    return session.onEnableVertexEditor(editor);
}

CommandResult decodeBody(const pb::Envelope& env, ClientInstance sender, SessionMessages& session) {
    switch (env.body_case()) {
        case pb::Envelope::kLog: {
            const std::optional<LogLevel> level = wire::logLevelFromWire(env.log().level());
            if (!level)
                return badEnum("level", env.log().level());
            return session.onLog(*level, env.log().text());
        }
        case pb::Envelope::kRegisterOperator:
            return decodeRegisterOperator(env.register_operator(), session);
        case pb::Envelope::kUnregisterOperator:
            return session.onUnregisterOperator(env.unregister_operator().op());
        case pb::Envelope::kOperatorFinished: {
            const pb::OperatorFinished& f = env.operator_finished();
            return session.onOperatorFinished({f.op(), f.declined(), f.reason()});
        }
        case pb::Envelope::kDefinePanel: {
            const pb::DefinePanel& d = env.define_panel();
            if (!d.has_root())
                return fail(ErrorCode::Malformed, "root", "the panel has no root widget");
            PanelSpec panel;
            panel.op.op = d.op();
            std::set<std::uint32_t> ids;
            if (auto e = decodeWidget(d.root(), "root", 0, ids, panel.root))
                return e;
            return session.onDefinePanel(std::move(panel));
        }
        case pb::Envelope::kUpdateWidget:
            return decodeUpdateWidget(env.update_widget(), session);
        case pb::Envelope::kEnableVertexEditor:
            return decodeEnableVertexEditor(env.enable_vertex_editor(), sender, session);
        case pb::Envelope::kAnimation: {
            AnimationSpec spec;
            if (auto e = decodeAnimation(env.animation(), sender, spec))
                return e;
            return session.onAnimation(std::move(spec));
        }
        case pb::Envelope::kStopAnimation:
            return session.onStopAnimation(env.stop_animation().animation());
        case pb::Envelope::kWaitForAnimations: {
            const pb::WaitForAnimations& w = env.wait_for_animations();
            AnimationBarrier barrier;
            barrier.barrier = w.barrier();
            barrier.animations.assign(w.animations().begin(), w.animations().end());
            return session.onWaitForAnimations(std::move(barrier));
        }
        case pb::Envelope::kStepCheckpoint: {
            const pb::StepCheckpoint& s = env.step_checkpoint();
            StepCheckpointInfo info;
            info.checkpoint = s.checkpoint();
            info.phase = s.phase();
            info.description = s.description();
            info.stepIndex = s.step_index();
            info.wait = s.wait();
            return session.onStepCheckpoint(std::move(info));
        }
        case pb::Envelope::kQuery: {
            QueryMessage query;
            if (auto e = decodeQuery(env, sender, query))
                return e;
            return session.onQuery(query);
        }
        case pb::Envelope::kSetCamera: {
            SetCameraMessage message;
            if (auto e = decodeCamera(env.set_camera(), message))
                return e;
            return session.onSetCamera(message);
        }
        default:
            return fail(ErrorCode::Unsupported, "body",
                        "message " + std::to_string(int(env.body_case())) +
                            " is not supported by this viewer");
    }
}

}  // namespace

CommandResult decodeSessionBody(const pb::Envelope& env, ClientInstance sender,
                                SessionMessages& session) {
    const auto* field = pb::Envelope::descriptor()->FindFieldByNumber(int(env.body_case()));
    return prefixed(decodeBody(env, sender, session), field ? field->name() : "body");
}

}  // namespace nb::viewer::net
