#pragma once

#include <QWidget>

#include <array>
#include <optional>
#include <string>

class QLineEdit;

namespace nb::viewer::ui {

/// The Inspector's numeric entry: the x, y and z of the centre of the vertices a grab
/// would move (exact rationals when the coordinates are exact), each editable. Typing a
/// number ("2", "-0.25", "1/3") and Enter asks for the centre to land there on that axis
/// (placeRequested); the main window moves the vertices. Disabled while nothing can be
/// moved.
class PlacementFields : public QWidget {
    Q_OBJECT
public:
    explicit PlacementFields(QWidget* parent = nullptr);

    /// Shows the centre's exact world coordinates, or nothing (the fields are disabled).
    /// A field being edited keeps its text.
    void setCenter(const std::optional<std::array<std::string, 3>>& center);
    /// The field of axis 0 (x), 1 (y) or 2 (z).
    QLineEdit* field(int axis) const { return _fields[std::size_t(axis)]; }

signals:
    /// Enter in the field of `axis` with `text` in it.
    void placeRequested(int axis, QString text);

private:
    std::array<QLineEdit*, 3> _fields{};
};

}  // namespace nb::viewer::ui
