#include "viewer/ui/operator_panel.h"

#include "viewer/core/viewer_core.h"
#include "viewer/ui/file_dialogs.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QToolButton>

#include <algorithm>
#include <climits>
#include <cmath>

namespace nb::viewer::ui {

namespace {

// A slider has integer positions; a double range maps to `ticks` steps of `step`.
struct SliderSteps {
    double step = 1;
    int ticks = 0;
};

SliderSteps sliderSteps(const SliderSpec& slider) {
    const double span = std::max(0.0, slider.maximum - slider.minimum);
    SliderSteps steps;
    steps.step = slider.step > 0 ? slider.step : span / 100.0;
    if (steps.step > 0) {
        steps.ticks = int(std::clamp(std::round(span / steps.step), 0.0, 1e6));
    }
    return steps;
}

int clampToInt(double value) {
    return int(std::clamp(std::round(value), double(INT_MIN), double(INT_MAX)));
}

// The progress-bar look: the bar shows where `value` lies in [minimum, maximum].
void showProgress(QProgressBar* bar, double value, double minimum, double maximum) {
    if (bar != nullptr) {
        const double span = maximum - minimum;
        bar->setValue(span > 0 ? int(std::round(1000 * (value - minimum) / span)) : 0);
    }
}

QString qs(const std::string& text) {
    return QString::fromStdString(text);
}

// Fields that show their caption as a separate label (buttons and checkboxes carry it).
bool hasCaptionLabel(const WidgetSpec& spec) {
    return !spec.text.empty() && (std::holds_alternative<SpinBoxSpec>(spec.kind) ||
                                  std::holds_alternative<SliderSpec>(spec.kind) ||
                                  std::holds_alternative<ComboBoxSpec>(spec.kind) ||
                                  std::holds_alternative<LabelSpec>(spec.kind) ||
                                  std::holds_alternative<FilePathSpec>(spec.kind));
}

}  // namespace

OperatorPanel::OperatorPanel(ViewerCore& core, const FileDialogs& dialogs, QWidget* parent)
    : QWidget(parent), _core(core), _dialogs(dialogs) {
    _layout = new QVBoxLayout(this);
    _empty = new QLabel(this);
    _empty->setObjectName(QStringLiteral("emptyPanel"));
    _empty->setAlignment(Qt::AlignCenter);
    _empty->setWordWrap(true);
    _layout->addWidget(_empty);
    _layout->addStretch(1);
    rebuild();
}

void OperatorPanel::showOperator(std::optional<OperatorKey> op) {
    _op = op;
    rebuild();
}

void OperatorPanel::panelChanged(OperatorKey op) {
    if (_op && *_op == op) {
        rebuild();
    }
}

void OperatorPanel::widgetUpdated(const WidgetUpdate& update) {
    if (!_op || *_op != update.op) {
        return;
    }
    const PanelSpec* panel = _core.panels().find(update.op);
    const auto built = _built.find(update.widget);
    if (panel == nullptr || built == _built.end()) {
        return;
    }
    const WidgetSpec* spec = findWidget(panel->root, update.widget);
    if (spec == nullptr) {
        return;
    }
    // The model holds the client's last value, not the user's edits since: an update
    // without a value (e.g. only disabling) keeps what the widget shows.
    WidgetSpec state = *spec;
    if (std::holds_alternative<std::monostate>(update.value)) {
        keepShownValue(built->second, state);
    }
    applyState(built->second, state);
}

void OperatorPanel::keepShownValue(const Built& built, WidgetSpec& spec) const {
    if (auto* check = std::get_if<CheckboxSpec>(&spec.kind)) {
        check->checked = static_cast<QCheckBox*>(built.widget)->isChecked();
    } else if (auto* spin = std::get_if<SpinBoxSpec>(&spec.kind)) {
        if (auto* box = qobject_cast<QDoubleSpinBox*>(built.widget)) {
            spin->value = box->value();
        } else if (auto* ibox = qobject_cast<QSpinBox*>(built.widget)) {
            spin->value = ibox->value();
        }
    } else if (auto* slider = std::get_if<SliderSpec>(&spec.kind)) {
        // Positions are relative to the old minimum, which the model no longer holds.
        const auto* old = static_cast<QSlider*>(built.widget);
        slider->value = old->property("nbValue").toDouble();
    } else if (auto* combo = std::get_if<ComboBoxSpec>(&spec.kind)) {
        const int index = static_cast<QComboBox*>(built.widget)->currentIndex();
        if (index >= 0 && std::size_t(index) < combo->items.size()) {
            combo->current = std::uint32_t(index);
        }
    } else if (auto* file = std::get_if<FilePathSpec>(&spec.kind)) {
        file->path = static_cast<QLineEdit*>(built.widget)->text().toStdString();
    }
}

QWidget* OperatorPanel::widgetFor(std::uint32_t id) const {
    const auto found = _built.find(id);
    return found == _built.end() ? nullptr : found->second.widget;
}

QString OperatorPanel::emptyText() const {
    return _empty->isHidden() ? QString() : _empty->text();
}

void OperatorPanel::rebuild() {
    _built.clear();
    if (_content != nullptr) {
        // Later: the rebuild may run inside a signal of one of these widgets.
        _content->hide();
        _content->deleteLater();
        _content = nullptr;
    }
    const PanelSpec* panel = _op ? _core.panels().find(*_op) : nullptr;
    if (panel == nullptr) {
        _empty->setText(_op ? tr("This operator has no panel.") : tr("No operator is active."));
        _empty->show();
        return;
    }
    _empty->hide();
    if (std::holds_alternative<BoxLayoutSpec>(panel->root.kind)) {
        _content = build(panel->root);
    } else {
        // A single widget: put it in a form so its caption shows.
        _content = new QWidget;
        BoxLayoutSpec box;
        box.children.push_back(panel->root);
        buildBox(box, new QFormLayout(_content));
    }
    _layout->insertWidget(0, _content);
}

QWidget* OperatorPanel::build(const WidgetSpec& spec) {
    if (const auto* box = std::get_if<BoxLayoutSpec>(&spec.kind)) {
        auto* container = new QWidget;
        container->setObjectName(QStringLiteral("widget%1").arg(spec.id));
        QLayout* layout = box->orientation == Orientation::Horizontal
                              ? static_cast<QLayout*>(new QHBoxLayout(container))
                              : static_cast<QLayout*>(new QFormLayout(container));
        layout->setContentsMargins(0, 0, 0, 0);
        buildBox(*box, layout);
        container->setToolTip(qs(spec.tooltip));
        container->setEnabled(!spec.disabled);
        _built[spec.id] = {container, nullptr};
        return container;
    }
    return buildField(spec);
}

void OperatorPanel::buildBox(const BoxLayoutSpec& box, QLayout* layout) {
    auto* form = qobject_cast<QFormLayout*>(layout);
    for (const WidgetSpec& child : box.children) {
        QWidget* widget = build(child);
        const bool caption = hasCaptionLabel(child);
        if (form != nullptr) {
            if (caption) {
                form->addRow(qs(child.text), widget);
            } else {
                form->addRow(widget);
            }
        } else {
            if (caption) {
                layout->addWidget(new QLabel(qs(child.text)));
            }
            layout->addWidget(widget);
        }
    }
}

QWidget* OperatorPanel::buildField(const WidgetSpec& spec) {
    const std::uint32_t id = spec.id;
    Built built;
    QWidget* outer = nullptr;  // what goes into the layout
    if (std::holds_alternative<ButtonSpec>(spec.kind)) {
        auto* button = new QPushButton(qs(spec.text));
        connect(button, &QPushButton::clicked, this, [this, id] { send(id, std::monostate{}); });
        built.widget = button;
    } else if (std::holds_alternative<CheckboxSpec>(spec.kind)) {
        auto* box = new QCheckBox(qs(spec.text));
        connect(box, &QCheckBox::toggled, this, [this, id](bool on) { send(id, on); });
        built.widget = box;
    } else if (const auto* spin = std::get_if<SpinBoxSpec>(&spec.kind)) {
        QProgressBar* bar = spin->progressBar ? new QProgressBar : nullptr;
        if (spin->decimal) {
            auto* box = new QDoubleSpinBox;
            connect(box, &QDoubleSpinBox::valueChanged, this, [this, id, box, bar](double value) {
                showProgress(bar, value, box->minimum(), box->maximum());
                send(id, value);
            });
            built.widget = box;
        } else {
            auto* box = new QSpinBox;
            connect(box, &QSpinBox::valueChanged, this, [this, id, box, bar](int value) {
                showProgress(bar, value, box->minimum(), box->maximum());
                send(id, double(value));
            });
            built.widget = box;
        }
        if (bar != nullptr) {
            outer = new QWidget;
            auto* row = new QHBoxLayout(outer);
            row->setContentsMargins(0, 0, 0, 0);
            built.bar = bar;
            built.bar->setObjectName(QStringLiteral("widget%1Bar").arg(id));
            built.bar->setRange(0, 1000);
            row->addWidget(built.widget);
            row->addWidget(built.bar, 1);
        }
    } else if (const auto* slider = std::get_if<SliderSpec>(&spec.kind)) {
        auto* widget = new QSlider(slider->orientation == Orientation::Vertical ? Qt::Vertical
                                                                                : Qt::Horizontal);
        connect(widget, &QSlider::valueChanged, this, [this, id](int position) {
            const PanelSpec* panel = _op ? _core.panels().find(*_op) : nullptr;
            const WidgetSpec* current = panel ? findWidget(panel->root, id) : nullptr;
            if (const auto* s = current ? std::get_if<SliderSpec>(&current->kind) : nullptr) {
                const double value =
                    std::min(s->maximum, s->minimum + position * sliderSteps(*s).step);
                widgetFor(id)->setProperty("nbValue", value);
                send(id, value);
            }
        });
        built.widget = widget;
    } else if (std::holds_alternative<ComboBoxSpec>(spec.kind)) {
        auto* combo = new QComboBox;
        connect(combo, &QComboBox::currentIndexChanged, this, [this, id](int index) {
            if (index >= 0) {
                send(id, std::uint32_t(index));
            }
        });
        built.widget = combo;
    } else if (const auto* file = std::get_if<FilePathSpec>(&spec.kind)) {
        outer = buildFilePath(id, *file, built);
    } else {
        auto* label = new QLabel;
        label->setWordWrap(true);
        built.widget = label;
    }
    built.widget->setObjectName(QStringLiteral("widget%1").arg(id));
    applyState(built, spec);
    _built[id] = built;
    return outer != nullptr ? outer : built.widget;
}

void OperatorPanel::applyState(const Built& built, const WidgetSpec& spec) {
    const QSignalBlocker blocker(built.widget);
    built.widget->setEnabled(!spec.disabled);
    built.widget->setToolTip(qs(spec.tooltip));
    if (const auto* check = std::get_if<CheckboxSpec>(&spec.kind)) {
        static_cast<QCheckBox*>(built.widget)->setChecked(check->checked);
    } else if (const auto* spin = std::get_if<SpinBoxSpec>(&spec.kind)) {
        if (auto* box = qobject_cast<QDoubleSpinBox*>(built.widget)) {
            box->setDecimals(int(std::min<std::uint32_t>(spin->decimals, 15)));
            box->setRange(spin->minimum, spin->maximum);
            box->setSingleStep(spin->step);
            box->setValue(spin->value);
        } else if (auto* ibox = qobject_cast<QSpinBox*>(built.widget)) {
            ibox->setRange(clampToInt(spin->minimum), clampToInt(spin->maximum));
            ibox->setSingleStep(std::max(1, clampToInt(spin->step)));
            ibox->setValue(clampToInt(spin->value));
        }
        showProgress(built.bar, spin->value, spin->minimum, spin->maximum);
    } else if (const auto* slider = std::get_if<SliderSpec>(&spec.kind)) {
        auto* widget = static_cast<QSlider*>(built.widget);
        const SliderSteps steps = sliderSteps(*slider);
        widget->setRange(0, steps.ticks);
        widget->setProperty("nbValue", slider->value);
        widget->setValue(steps.step > 0 ? clampToInt((slider->value - slider->minimum) / steps.step)
                                        : 0);
    } else if (const auto* combo = std::get_if<ComboBoxSpec>(&spec.kind)) {
        auto* widget = static_cast<QComboBox*>(built.widget);
        widget->clear();
        for (const std::string& item : combo->items) {
            widget->addItem(qs(item));
        }
        widget->setCurrentIndex(int(std::min<std::size_t>(combo->current, combo->items.size())));
    } else if (const auto* label = std::get_if<LabelSpec>(&spec.kind)) {
        static_cast<QLabel*>(built.widget)->setText(qs(label->text));
    } else if (const auto* file = std::get_if<FilePathSpec>(&spec.kind)) {
        static_cast<QLineEdit*>(built.widget)->setText(qs(file->path));
    }
}

QWidget* OperatorPanel::buildFilePath(std::uint32_t id, const FilePathSpec& spec, Built& built) {
    auto* outer = new QWidget;
    auto* row = new QHBoxLayout(outer);
    row->setContentsMargins(0, 0, 0, 0);
    auto* edit = new QLineEdit;
    auto* browse = new QToolButton;
    browse->setText(QStringLiteral("..."));
    browse->setObjectName(QStringLiteral("widget%1Browse").arg(id));
    browse->setToolTip(spec.mode == FileDialogMode::Save ? tr("Choose where to save")
                                                         : tr("Choose a file"));
    row->addWidget(edit, 1);
    row->addWidget(browse);
    // Typed paths go out once, when editing ends with a change (not on every key).
    connect(edit, &QLineEdit::editingFinished, this, [this, id, edit] {
        if (edit->isModified()) {
            edit->setModified(false);
            send(id, edit->text().toStdString());
        }
    });
    const FileDialogs::Chooser& chooser =
        spec.mode == FileDialogMode::Save ? _dialogs.save : _dialogs.open;
    const QString filter = nameFilter(tr("Files"), spec.extensions);
    connect(browse, &QToolButton::clicked, this, [this, id, edit, &chooser, filter] {
        const QString folder = QFileInfo(edit->text()).absolutePath();
        const QString path = chooser(this, tr("Choose a file"), folder, filter);
        if (!path.isEmpty()) {
            edit->setText(path);
            edit->setModified(false);
            send(id, path.toStdString());
        }
    });
    built.widget = edit;
    return outer;
}

void OperatorPanel::send(std::uint32_t widget, WidgetValue value) {
    if (!_op) {
        return;
    }
    std::string error;
    if (!_core.sendEvent(WidgetEventData{*_op, widget, std::move(value)}, &error)) {
        _core.logMessage(LogLevel::Error, "cannot send widget event: " + error);
    }
}

}  // namespace nb::viewer::ui
