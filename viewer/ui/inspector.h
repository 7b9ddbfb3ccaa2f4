#pragma once

#include <QPlainTextEdit>

#include <cstdint>

#include "viewer/world/world.h"

namespace nb::viewer {
class History;
}

namespace nb::viewer::ui {

/// The element inspector: the selection described in text that can be read and copied
/// (selectionReport): meshes with their element counts, selected vertices with their
/// positions and the exact rational coordinates their client sent, and, with a history,
/// when each selected mesh and vertex was created, moved, changed and removed (the steps
/// of the timeline). It refreshes only while shown and only when the selection, a
/// selected mesh or the history changed.
class Inspector : public QPlainTextEdit {
    Q_OBJECT
public:
    explicit Inspector(const World& world, QWidget* parent = nullptr);

    /// Call when the world changed.
    void refresh();
    /// The history whose steps the report names; nullptr = none. Must outlive the
    /// inspector or be reset first.
    void setHistory(const History* history) { _history = history; }
    /// The history part of the report (empty without a history or a selection).
    std::string historyReport() const;
    /// Whether the inspector can be seen (its dock is not behind another tab); it reads
    /// the world again when it comes into view.
    void setShown(bool shown);
    bool shown() const { return _shown; }

private:
    std::uint64_t signature() const;

    const World& _world;
    const History* _history = nullptr;
    std::uint64_t _shownSignature = 0;
    bool _shownOnce = false;
    bool _shown = false;
};

}  // namespace nb::viewer::ui
