#pragma once

#include <QPlainTextEdit>

#include <cstdint>

#include "viewer/world/world.h"

namespace nb::viewer::ui {

/// The element inspector: the selection described in text that can be read and copied
/// (selectionReport): meshes with their element counts, selected vertices with their
/// positions and the exact rational coordinates their client sent. It refreshes only
/// while shown and only when the selection or a selected mesh changed.
class Inspector : public QPlainTextEdit {
    Q_OBJECT
public:
    explicit Inspector(const World& world, QWidget* parent = nullptr);

    /// Call when the world changed.
    void refresh();
    /// Whether the inspector can be seen (its dock is not behind another tab); it reads
    /// the world again when it comes into view.
    void setShown(bool shown);
    bool shown() const { return _shown; }

private:
    std::uint64_t signature() const;

    const World& _world;
    std::uint64_t _shownSignature = 0;
    bool _shownOnce = false;
    bool _shown = false;
};

}  // namespace nb::viewer::ui
