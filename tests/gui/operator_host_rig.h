#pragma once
// The main window with the real operator host process (nubuck-operators at
// NUBUCK_OPERATORS_PROGRAM, started by the viewer's OperatorHostProcess), and the user's
// shortcut for the Platonic Solid cube the editing tests start from.

#include "window_rig.h"

#include "viewer/ui/render_view.h"

#include "nb/ops/operator_ids.h"
#include "viewer/app/operator_host_process.h"

#include <memory>
#include <optional>
#include <string>

namespace nb::viewer::testing {

struct OperatorHostRig {
    WindowRig window;
    std::unique_ptr<OperatorHostProcess> host;

    /// Starts the window and the host and waits for its operators; returns why not, or empty.
    std::string start() {
        if (std::string error = window.start(); !error.empty()) {
            return error;
        }
        host = std::make_unique<OperatorHostProcess>(*window.core, window.core->endpoint(),
                                                     QStringLiteral(NUBUCK_OPERATORS_PROGRAM));
        host->start();
        const bool registered = QTest::qWaitFor(
            [&] {
                return window.core->operators().operators().size() ==
                       nb::ops::kBuiltinOperatorCount;
            },
            20000);
        return registered ? std::string() : "the operator host registered no operators";
    }

    void stop() {
        host.reset();
        window.stop();
    }

    ui::MainWindow& mainWindow() { return *window.window; }
    ui::RenderView* view() { return window.window->renderView(); }
    const World& world() const { return window.core->world(); }

    /// Ctrl+Shift+P in the render view (Scene > Platonic Solid, a cube by default): the
    /// cube once it has its eight corners, framed in the view; nothing when none came.
    std::optional<MeshKey> makeCube() {
        ui::RenderView* view = window.window->renderView();
        const World& world = window.core->world();
        std::optional<MeshKey> cube;
        auto arrived = [&] {
            for (const auto& [key, mesh] : world.meshes()) {
                if (mesh->graph().vertexCount() == 8) {
                    cube = key;
                }
            }
            return cube.has_value();
        };
        view->setFocus();
        if (!pressInActiveWindow(window.window.get(), view, Qt::Key_P,
                                 Qt::ControlModifier | Qt::ShiftModifier,
                                 [&] { return QTest::qWaitFor(arrived, 5000); })) {
            return std::nullopt;
        }
        view->frameScene();
        return cube;
    }
};

}  // namespace nb::viewer::testing
