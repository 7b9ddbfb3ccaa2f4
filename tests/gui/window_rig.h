#pragma once
// What the main-window GUI tests start from: the real viewer core on an ipc endpoint in a
// temporary folder, the real main window as its host (screenshots go to that folder), and
// the core pumped by the Qt event loop. Also finds menu actions by their text and lists a
// mesh's live vertex positions.

#include "viewer/ui/core_event_pump.h"
#include "viewer/ui/main_window.h"

#include "viewer/core/viewer_core.h"

#include <QAction>
#include <QMenu>
#include <QTemporaryDir>
#include <QTest>

#include <memory>
#include <string>
#include <vector>

namespace nb::viewer::testing {

/// The action labelled `text` in `menu` or its submenus.
inline QAction* findAction(QMenu* menu, const QString& text) {
    for (QAction* action : menu->actions()) {
        if (action->menu() != nullptr) {
            if (QAction* inner = findAction(action->menu(), text)) {
                return inner;
            }
        } else if (action->text() == text) {
            return action;
        }
    }
    return nullptr;
}

/// The positions of the live vertices of `graph`, in slot order (mesh coordinates).
inline std::vector<glm::dvec3> livePositions(const MeshGraph& graph) {
    std::vector<glm::dvec3> out;
    for (Slot s = 0; s < graph.vertexSlotCount(); ++s) {
        if (graph.vertexStates()[s] & kStateAlive) {
            out.push_back(graph.position(s));
        }
    }
    return out;
}

/// Presses `key` on `target` while `window` is the active window (window shortcuts only
/// reach the active window) until `happened()` holds. Another program on the display may
/// take the focus between activation and key press, so it activates and presses again, up
/// to `attempts` times; true once `happened()` held.
template <class Happened>
bool pressInActiveWindow(QWidget* window, QWidget* target, Qt::Key key,
                         Qt::KeyboardModifiers modifiers, Happened happened, int attempts = 10) {
    for (int i = 0; i < attempts; ++i) {
        window->activateWindow();
        if (QTest::qWaitForWindowActive(window, 2000)) {
            QTest::keyClick(target, key, modifiers);
            if (happened()) {
                return true;
            }
        }
    }
    return happened();
}

struct WindowRig {
    std::unique_ptr<QTemporaryDir> dir;
    std::unique_ptr<ViewerCore> core;
    std::unique_ptr<ui::MainWindow> window;
    std::unique_ptr<ui::CoreEventPump> pump;

    /// Starts everything and shows the window (with `windowOptions`, screenshots into the
    /// rig's folder); returns why not, or empty.
    std::string start(ui::MainWindowOptions windowOptions = {}) {
        dir = std::make_unique<QTemporaryDir>();
        if (!dir->isValid()) {
            return "no temporary folder";
        }
        ViewerCoreOptions options;
        options.endpoint = "ipc://" + dir->filePath("viewer.sock").toStdString();
        core = std::make_unique<ViewerCore>(options);
        std::string error;
        if (!core->start(&error)) {
            return error;
        }
        windowOptions.screenshotDir = dir->path();
        window = std::make_unique<ui::MainWindow>(*core, windowOptions);
        core->setHost(window.get());
        pump = std::make_unique<ui::CoreEventPump>(*core);
        window->show();
        if (!QTest::qWaitForWindowExposed(window.get())) {
            return "the main window was not exposed";
        }
        return {};
    }

    void stop() {
        pump.reset();
        if (core) {
            core->setHost(nullptr);
        }
        window.reset();
        if (core) {
            core->stop();
        }
        core.reset();
        dir.reset();
    }
};

}  // namespace nb::viewer::testing
