#include "viewer/net/fuzz_entry.h"

#include <cstdlib>
#include <memory>

#include "viewer/net/frame_decoder.h"
#include "viewer/net/frame_encoder.h"

namespace nb::viewer::net {

namespace {

// Accepts every valid session message without acting on it.
class DiscardingSession final : public SessionMessages {
public:
    CommandResult onHeartbeat() override { return std::nullopt; }
    CommandResult onGoodbye(const std::string&) override { return std::nullopt; }
    CommandResult onLog(LogLevel, const std::string&) override { return std::nullopt; }
    CommandResult onRegisterOperator(OperatorSpec) override { return std::nullopt; }
    CommandResult onUnregisterOperator(std::uint32_t) override { return std::nullopt; }
    CommandResult onOperatorFinished(const OperatorFinishedMessage&) override {
        return std::nullopt;
    }
    CommandResult onDefinePanel(PanelSpec) override { return std::nullopt; }
    CommandResult onUpdateWidget(WidgetUpdate) override { return std::nullopt; }
    CommandResult onEnableVertexEditor(VertexEditorSpec) override { return std::nullopt; }
    CommandResult onAnimation(AnimationSpec) override { return std::nullopt; }
    CommandResult onStopAnimation(std::uint32_t) override { return std::nullopt; }
    CommandResult onWaitForAnimations(AnimationBarrier) override { return std::nullopt; }
    CommandResult onStepCheckpoint(StepCheckpointInfo) override { return std::nullopt; }
    CommandResult onQuery(const QueryMessage&) override { return std::nullopt; }
    CommandResult onSetCamera(const SetCameraMessage&) override { return std::nullopt; }
};

}  // namespace

CommandResult processFrame(std::span<const std::uint8_t> frame, World& world,
                           ClientInstance sender) {
    static FrameDecoder decoder;
    DiscardingSession session;
    FrameHeader header;
    if (auto e = decoder.parse(frame, &header)) {
        return e;
    }
    if (header.body == BodyKind::Hello) {
        return std::nullopt;  // the handshake belongs to the core; nothing to apply
    }
    return decoder.dispatch(sender, world, session);
}

void processFrameForFuzzing(std::span<const std::uint8_t> frame) {
    static std::unique_ptr<World> world;
    static int calls = 0;
    if (!world || ++calls % 1000 == 0) {
        world = std::make_unique<World>();
        world->clientConnected(ClientInstance{1}, "fuzz");
    }
    const std::uint64_t hashBefore = world->hash();
    const CommandResult result = processFrame(frame, *world);
    // A rejected frame must leave the world exactly as it was.
    if (result && world->hash() != hashBefore) {
        std::abort();
    }
    static FrameEncoder encoder;
    (void)encoder.snapshot({}, 0, *world, {});
}

}  // namespace nb::viewer::net
