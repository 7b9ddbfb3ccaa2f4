/// \file
/// nb::Panel: the widgets shown while an operator is active.
/// \ingroup panels
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "nb/ids.h"
#include "nb/result.h"
#include "nb/widget_value.h"

namespace nb {

/// \addtogroup panels
/// @{

/// How a box lays out its children (and which way a slider runs).
enum class Orientation : std::uint8_t { Vertical, Horizontal };

/// A push button; a click arrives as a WidgetEvent with an empty value.
struct ButtonSpec {
    friend bool operator==(const ButtonSpec&, const ButtonSpec&) = default;
};
/// A checkbox; changes arrive as `bool` values.
struct CheckboxSpec {
    /// The initial state.
    bool checked = false;
    friend bool operator==(const CheckboxSpec&, const CheckboxSpec&) = default;
};
/// A number field; changes arrive as `double` values (integers for an integer spin box).
struct SpinBoxSpec {
    bool decimal = false;  ///< false: an integer spin box
    /// The initial value, in [minimum, maximum].
    double value = 0.0;
    /// The smallest value.
    double minimum = 0.0;
    /// The largest value.
    double maximum = 100.0;
    /// The change per arrow click; > 0.
    double step = 1.0;
    /// Digits after the point of a decimal spin box.
    std::uint32_t decimals = 0;
    bool progressBar = false;  ///< drawn like a progress bar
    friend bool operator==(const SpinBoxSpec&, const SpinBoxSpec&) = default;
};
/// A slider; changes arrive as `double` values.
struct SliderSpec {
    /// The initial value, in [minimum, maximum].
    double value = 0.0;
    /// The smallest value.
    double minimum = 0.0;
    /// The largest value.
    double maximum = 100.0;
    /// The change per key press; > 0.
    double step = 1.0;
    /// Which way it runs.
    Orientation orientation = Orientation::Horizontal;
    friend bool operator==(const SliderSpec&, const SliderSpec&) = default;
};
/// A drop-down list; changes arrive as the chosen index (`std::uint32_t`).
struct ComboBoxSpec {
    /// The entries.
    std::vector<std::string> items{};
    /// The index of the initially chosen entry.
    std::uint32_t current = 0;
    friend bool operator==(const ComboBoxSpec&, const ComboBoxSpec&) = default;
};
/// A line of text (updated with a `std::string` WidgetUpdate value).
struct LabelSpec {
    /// The text.
    std::string text{};
    friend bool operator==(const LabelSpec&, const LabelSpec&) = default;
};
/// Whether a file-path widget's dialog chooses a file to read or one to write.
enum class FileDialogMode : std::uint8_t {
    Open,  ///< an existing file
    Save   ///< a file to write (the viewer asks before overwriting one)
};
/// A path: a line edit and a "..." button that opens the viewer's file dialog. The user's
/// choice, typed or from the dialog, arrives as a `std::string` value: the path as the
/// viewer's file system names it (absolute when chosen in the dialog). Update the shown
/// path with a `std::string` WidgetUpdate value.
struct FilePathSpec {
    /// The initial path; may be empty.
    std::string path{};
    /// Open or save dialog.
    FileDialogMode mode = FileDialogMode::Open;
    /// The dialog's filter, each with its dot (".obj"); empty: any file.
    std::vector<std::string> extensions{};
    friend bool operator==(const FilePathSpec&, const FilePathSpec&) = default;
};
struct WidgetSpec;
/// A box of widgets laid out in a row or a column.
struct BoxSpec {
    /// Row or column.
    Orientation orientation = Orientation::Vertical;
    /// The widgets in it, in order.
    std::vector<WidgetSpec> children{};
    /// Boxes are equal when their orientation and children are.
    friend bool operator==(const BoxSpec&, const BoxSpec&);
};

/// One widget of a panel. `id` is what events name; boxes get ids from the builder.
struct WidgetSpec {
    /// The id its events carry; unique within the panel.
    WidgetId id{};
    std::string text{};  ///< caption: button text, checkbox text, field label
    /// Shown when the pointer rests on it; may be empty.
    std::string tooltip{};
    /// Shown greyed out and not editable.
    bool disabled = false;
    /// What kind of widget it is, with its kind's settings.
    std::variant<ButtonSpec, CheckboxSpec, SpinBoxSpec, SliderSpec, ComboBoxSpec, LabelSpec,
                 BoxSpec, FilePathSpec>
        kind{};
    friend bool operator==(const WidgetSpec&, const WidgetSpec&) = default;
};
/// Boxes are equal when their orientation and children are.
inline bool operator==(const BoxSpec& a, const BoxSpec& b) {
    return a.orientation == b.orientation && a.children == b.children;
}

/// Builds a panel: a vertical box that widgets are appended to, with nested boxes
/// opened by `beginBox` and closed by `endBox`.
///
///     nb::Panel panel;
///     panel.intSpinBox(kCount, "Points", 100, 3, 100000)
///          .beginBox(nb::Orientation::Horizontal)
///          .button(kRun, "Run").button(kStep, "Step")
///          .endBox();
///
/// Widget ids are yours and must be unique within the panel (`validate` checks);
/// box ids are assigned from 0x80000000 up. A value type; not synchronized.
class Panel {
public:
    /// An empty panel (an open vertical root box).
    Panel();

    /// Appends a push button with caption `text`.
    Panel& button(WidgetId id, std::string text);
    /// Appends a checkbox.
    Panel& checkbox(WidgetId id, std::string text, bool checked = false);
    /// Appends an integer spin box; expects minimum <= value <= maximum (validate() checks).
    Panel& intSpinBox(WidgetId id, std::string text, std::int64_t value, std::int64_t minimum,
                      std::int64_t maximum, std::int64_t step = 1, bool progressBar = false);
    /// Appends a decimal spin box showing `decimals` digits after the point.
    Panel& decimalSpinBox(WidgetId id, std::string text, double value, double minimum,
                          double maximum, double step = 0.1, std::uint32_t decimals = 2,
                          bool progressBar = false);
    /// Appends a slider.
    Panel& slider(WidgetId id, std::string text, double value, double minimum, double maximum,
                  double step = 1.0, Orientation orientation = Orientation::Horizontal);
    /// Appends a drop-down list of `items`, `current` chosen.
    Panel& comboBox(WidgetId id, std::string text, std::vector<std::string> items,
                    std::uint32_t current = 0);
    /// Appends a line of text.
    Panel& label(WidgetId id, std::string text);
    /// Appends a file path field with a "..." button that opens the viewer's file dialog
    /// (open or save, filtered to `extensions` such as ".obj"; empty: any file).
    Panel& filePath(WidgetId id, std::string text, FileDialogMode mode,
                    std::vector<std::string> extensions = {}, std::string path = {});
    /// Appends any widget spec (e.g. one built by hand).
    Panel& add(WidgetSpec widget);

    /// Sets the tooltip / disabled state of the widget added last.
    Panel& tooltip(std::string text);
    /// Sets the disabled state of the widget added last.
    Panel& disabled(bool isDisabled = true);

    /// Opens a nested box; later widgets go into it until endBox().
    Panel& beginBox(Orientation orientation);
    /// Expects an open box.
    Panel& endBox();

    /// The root box. Open boxes are included as they are.
    const WidgetSpec& root() const { return _root; }
    /// Checks unique ids, min <= value <= max, step > 0, finite numbers, combo indices,
    /// file extensions that start with a dot, balanced boxes.
    Result<void> validate() const;

private:
    WidgetSpec* currentBox();
    WidgetSpec _root;
    std::vector<std::size_t> _openPath;  // child indices from the root to the open box
    std::uint32_t _nextBoxId = 0x80000000u;
};

/// A change to one widget: value, enabled state, range, combo items.
struct WidgetUpdate {
    WidgetValue value{};  ///< monostate: keep the value
    /// Set: enables or disables the widget.
    std::optional<bool> disabled{};
    /// Set: the new minimum of a spin box or slider.
    std::optional<double> minimum{};
    /// Set: the new maximum of a spin box or slider.
    std::optional<double> maximum{};
    std::vector<std::string> items{};  ///< non-empty: replaces a combo box's items
};

/// @}

}  // namespace nb
