#include "viewer/ui/inspector.h"

#include <QFontDatabase>

#include "viewer/world/selection_report.h"

namespace nb::viewer::ui {

Inspector::Inspector(const World& world, QWidget* parent) : QPlainTextEdit(parent), _world(world) {
    setReadOnly(true);
    setLineWrapMode(QPlainTextEdit::NoWrap);
    setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
}

std::uint64_t Inspector::signature() const {
    // Mixes the selection's revision with the revisions of the meshes it touches.
    std::uint64_t h = _world.selectionRevision() * 0x9E3779B97F4A7C15ull;
    for (const auto& [key, mesh] : _world.meshes()) {
        if (_world.isSelected(EntityKey::mesh(key)) || mesh->graph().selectedVertexCount() > 0) {
            h = (h ^ mesh->revision()) * 0x100000001B3ull;
        }
    }
    for (const EntityKey& entity : _world.selectedEntities()) {
        if (const TextEntity* text = _world.text(TextKey{entity.owner, entity.id});
            text && entity.kind == EntityKind::Text) {
            h = (h ^ text->revision()) * 0x100000001B3ull;
        }
    }
    return h;
}

void Inspector::refresh() {
    if (!_shown) {
        return;  // read when shown
    }
    const std::uint64_t now = signature();
    if (_shownOnce && now == _shownSignature) {
        return;
    }
    _shownOnce = true;
    _shownSignature = now;
    setPlainText(QString::fromStdString(selectionReport(_world)));
}

void Inspector::setShown(bool shown) {
    _shown = shown;
    refresh();
}

}  // namespace nb::viewer::ui
