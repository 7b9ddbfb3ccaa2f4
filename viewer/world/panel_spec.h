#pragma once
// Operator panels as the UI builds them: a tree of widget specs (viewer-side copies of
// DefinePanel), plus the model that keeps one panel per operator and applies
// UpdateWidget changes to it.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "viewer/world/operator_registry.h"
#include "viewer/world/world_types.h"

namespace nb::viewer {

enum class Orientation : std::uint8_t { Vertical = 0, Horizontal = 1 };

struct WidgetSpec;

struct ButtonSpec {};
struct CheckboxSpec {
    bool checked = false;
};
struct SpinBoxSpec {
    bool decimal = false;
    double value = 0, minimum = 0, maximum = 0, step = 1;
    std::uint32_t decimals = 0;
    bool progressBar = false;
};
struct SliderSpec {
    double value = 0, minimum = 0, maximum = 0, step = 1;
    Orientation orientation = Orientation::Horizontal;
};
struct ComboBoxSpec {
    std::vector<std::string> items;
    std::uint32_t current = 0;
};
struct LabelSpec {
    std::string text;
};
enum class FileDialogMode : std::uint8_t { Open = 0, Save = 1 };
// A path field with a "..." button opening a file dialog; its value is the path text.
struct FilePathSpec {
    std::string path;
    FileDialogMode mode = FileDialogMode::Open;
    std::vector<std::string> extensions;  // ".obj"; empty: any file
};
struct BoxLayoutSpec {
    Orientation orientation = Orientation::Vertical;
    std::vector<WidgetSpec> children;
};

using WidgetKindSpec = std::variant<ButtonSpec, CheckboxSpec, SpinBoxSpec, SliderSpec, ComboBoxSpec,
                                    LabelSpec, BoxLayoutSpec, FilePathSpec>;

struct WidgetSpec {
    std::uint32_t id = 0;  // unique within the panel
    std::string text;
    std::string tooltip;
    bool disabled = false;
    WidgetKindSpec kind;
};

// A widget value: none (button click), checked, number, combo index, or label text or path.
using WidgetValue = std::variant<std::monostate, bool, double, std::uint32_t, std::string>;

struct WidgetUpdate {
    OperatorKey op;
    std::uint32_t widget = 0;
    WidgetValue value;
    std::optional<bool> disabled;
    std::optional<double> minimum;
    std::optional<double> maximum;
    std::vector<std::string> items;  // combo box: replaces the items when non-empty
};

struct PanelSpec {
    OperatorKey op;
    WidgetSpec root;
};

class PanelModel {
public:
    // Defines or replaces the panel of `panel.op`. Expects unique widget ids (the decoder
    // checks them).
    void define(PanelSpec panel);
    void removeSession(SessionId session);
    bool remove(OperatorKey op);
    const PanelSpec* find(OperatorKey op) const;
    const std::map<OperatorKey, PanelSpec>& panels() const { return _panels; }

    // Applies an update to the stored panel; rejects unknown panels/widgets and values of
    // the wrong kind. The error field is relative to UpdateWidget (e.g. "value").
    CommandResult update(const WidgetUpdate& update);

private:
    std::map<OperatorKey, PanelSpec> _panels;
};

// Finds a widget by id in a tree, or nullptr.
const WidgetSpec* findWidget(const WidgetSpec& root, std::uint32_t id);
WidgetSpec* findWidget(WidgetSpec& root, std::uint32_t id);

}  // namespace nb::viewer
