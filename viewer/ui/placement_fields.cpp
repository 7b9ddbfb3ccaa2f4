#include "viewer/ui/placement_fields.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>

namespace nb::viewer::ui {

PlacementFields::PlacementFields(QWidget* parent) : QWidget(parent) {
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(4, 2, 4, 2);
    layout->addWidget(new QLabel(tr("Centre"), this));
    static const char* const kAxes[] = {"x", "y", "z"};
    for (int axis = 0; axis < 3; ++axis) {
        layout->addWidget(new QLabel(QString::fromLatin1(kAxes[axis]), this));
        auto* field = new QLineEdit(this);
        field->setObjectName(QStringLiteral("placement_%1").arg(QLatin1String(kAxes[axis])));
        field->setToolTip(
            tr("The %1 of the centre of the selected vertices that can be moved; type a "
               "number (2, -0.25, 1/3) and Enter to move them there, exactly")
                .arg(QLatin1String(kAxes[axis])));
        connect(field, &QLineEdit::returnPressed, this,
                [this, axis, field] { emit placeRequested(axis, field->text()); });
        layout->addWidget(field, 1);
        _fields[std::size_t(axis)] = field;
    }
    setCenter(std::nullopt);
}

void PlacementFields::setCenter(const std::optional<std::array<std::string, 3>>& center) {
    for (std::size_t axis = 0; axis < 3; ++axis) {
        QLineEdit* field = _fields[axis];
        field->setEnabled(center.has_value());
        if (!field->hasFocus() || !center) {
            field->setText(center ? QString::fromStdString((*center)[axis]) : QString());
        }
    }
}

}  // namespace nb::viewer::ui
