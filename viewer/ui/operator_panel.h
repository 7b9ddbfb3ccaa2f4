#pragma once

#include "viewer/world/operator_registry.h"
#include "viewer/world/panel_spec.h"

#include <QWidget>

#include <cstdint>
#include <map>
#include <optional>

class QLabel;
class QLayout;
class QProgressBar;
class QVBoxLayout;

namespace nb::viewer {
class ViewerCore;
}

namespace nb::viewer::ui {

struct FileDialogs;

/// The panel of one operator, built as Qt widgets from the PanelSpec the core keeps:
/// buttons, checkboxes, spin boxes, sliders, combo boxes, labels and file paths in vertical
/// (form-like: captions left of fields) or horizontal boxes. User changes go to the
/// operator's client as widget events through ViewerCore::sendEvent. Client updates are
/// read back from the core's PanelModel and applied with the widget's signals blocked, so
/// they never echo an event to the client. A spin box with the progress-bar look is a
/// spin box with a progress bar beside it that follows its value. A file path is a line
/// edit (its path goes to the client when editing finishes) and a "..." button that asks
/// through the window's FileDialogs and sends the chosen path.
///
/// Every widget's object name is "widget<id>" (tests and style sheets find them by it);
/// a file path's button is "widget<id>Browse".
class OperatorPanel : public QWidget {
    Q_OBJECT

public:
    /// `dialogs` serve the file-path widgets; they must outlive the panel.
    OperatorPanel(ViewerCore& core, const FileDialogs& dialogs, QWidget* parent = nullptr);

    /// Shows the panel of `op`, or the empty state for nullopt. Rebuilds the widgets.
    void showOperator(std::optional<OperatorKey> op);
    std::optional<OperatorKey> shownOperator() const { return _op; }

    /// The core replaced or removed the panel of `op`: rebuild when it is the shown one.
    void panelChanged(OperatorKey op);
    /// Applies the model's state of the updated widget (no event goes back).
    void widgetUpdated(const WidgetUpdate& update);

    /// The Qt widget built for widget `id`, or nullptr.
    QWidget* widgetFor(std::uint32_t id) const;
    /// The text shown when there is no panel (empty state), or empty while a panel shows.
    QString emptyText() const;

private:
    struct Built {
        QWidget* widget = nullptr;
        QProgressBar* bar = nullptr;  // spin boxes with the progress-bar look
    };

    void rebuild();
    QWidget* build(const WidgetSpec& spec);
    QWidget* buildField(const WidgetSpec& spec);
    void buildBox(const BoxLayoutSpec& box, QLayout* layout);
    void applyState(const Built& built, const WidgetSpec& spec);
    void keepShownValue(const Built& built, WidgetSpec& spec) const;
    void send(std::uint32_t widget, WidgetValue value);
    QWidget* buildFilePath(std::uint32_t id, const FilePathSpec& spec, Built& built);

    ViewerCore& _core;
    const FileDialogs& _dialogs;
    std::optional<OperatorKey> _op;
    QVBoxLayout* _layout = nullptr;
    QLabel* _empty = nullptr;
    QWidget* _content = nullptr;
    std::map<std::uint32_t, Built> _built;
};

}  // namespace nb::viewer::ui
