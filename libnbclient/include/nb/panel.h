// nb::Panel: the widgets shown while an operator is active.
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

enum class Orientation : std::uint8_t { Vertical, Horizontal };

struct ButtonSpec {
    friend bool operator==(const ButtonSpec&, const ButtonSpec&) = default;
};
struct CheckboxSpec {
    bool checked = false;
    friend bool operator==(const CheckboxSpec&, const CheckboxSpec&) = default;
};
struct SpinBoxSpec {
    bool decimal = false;  ///< false: an integer spin box
    double value = 0.0;
    double minimum = 0.0;
    double maximum = 100.0;
    double step = 1.0;
    std::uint32_t decimals = 0;
    bool progressBar = false;  ///< drawn like a progress bar
    friend bool operator==(const SpinBoxSpec&, const SpinBoxSpec&) = default;
};
struct SliderSpec {
    double value = 0.0;
    double minimum = 0.0;
    double maximum = 100.0;
    double step = 1.0;
    Orientation orientation = Orientation::Horizontal;
    friend bool operator==(const SliderSpec&, const SliderSpec&) = default;
};
struct ComboBoxSpec {
    std::vector<std::string> items;
    std::uint32_t current = 0;
    friend bool operator==(const ComboBoxSpec&, const ComboBoxSpec&) = default;
};
struct LabelSpec {
    std::string text;
    friend bool operator==(const LabelSpec&, const LabelSpec&) = default;
};
struct WidgetSpec;
struct BoxSpec {
    Orientation orientation = Orientation::Vertical;
    std::vector<WidgetSpec> children;
    friend bool operator==(const BoxSpec&, const BoxSpec&);
};

/// One widget of a panel. `id` is what events name; boxes get ids from the builder.
struct WidgetSpec {
    WidgetId id;
    std::string text;  ///< caption: button text, checkbox text, field label
    std::string tooltip;
    bool disabled = false;
    std::variant<ButtonSpec, CheckboxSpec, SpinBoxSpec, SliderSpec, ComboBoxSpec, LabelSpec,
                 BoxSpec>
        kind;
    friend bool operator==(const WidgetSpec&, const WidgetSpec&) = default;
};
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
    Panel();

    Panel& button(WidgetId id, std::string text);
    Panel& checkbox(WidgetId id, std::string text, bool checked = false);
    Panel& intSpinBox(WidgetId id, std::string text, std::int64_t value, std::int64_t minimum,
                      std::int64_t maximum, std::int64_t step = 1, bool progressBar = false);
    Panel& decimalSpinBox(WidgetId id, std::string text, double value, double minimum,
                          double maximum, double step = 0.1, std::uint32_t decimals = 2,
                          bool progressBar = false);
    Panel& slider(WidgetId id, std::string text, double value, double minimum, double maximum,
                  double step = 1.0, Orientation orientation = Orientation::Horizontal);
    Panel& comboBox(WidgetId id, std::string text, std::vector<std::string> items,
                    std::uint32_t current = 0);
    Panel& label(WidgetId id, std::string text);
    /// Appends any widget spec (e.g. one built by hand).
    Panel& add(WidgetSpec widget);

    /// Sets the tooltip / disabled state of the widget added last.
    Panel& tooltip(std::string text);
    Panel& disabled(bool isDisabled = true);

    Panel& beginBox(Orientation orientation);
    /// Expects an open box.
    Panel& endBox();

    /// The root box. Open boxes are included as they are.
    const WidgetSpec& root() const { return _root; }
    /// Checks unique ids, min <= value <= max, step > 0, finite numbers, combo indices,
    /// balanced boxes.
    Result<void> validate() const;

private:
    WidgetSpec* currentBox();
    WidgetSpec _root;
    std::vector<std::size_t> _openPath;  // child indices from the root to the open box
    std::uint32_t _nextBoxId = 0x80000000u;
};

/// A change to one widget: value, enabled state, range, combo items.
struct WidgetUpdate {
    WidgetValue value;  ///< monostate: keep the value
    std::optional<bool> disabled;
    std::optional<double> minimum;
    std::optional<double> maximum;
    std::vector<std::string> items;  ///< non-empty: replaces a combo box's items
};

}  // namespace nb
