#include "viewer/ui/outliner.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHeaderView>
#include <QMouseEvent>
#include <QSignalBlocker>

#include <array>
#include <cmath>

namespace nb::viewer::ui {
namespace {

struct RenderModeChoice {
    const char* label;
    std::uint32_t bits;
};

constexpr std::array<RenderModeChoice, 8> kRenderModes = {{
    {"Automatic: edges and vertices where readable", kRenderAll | kRenderReadable},
    {"Faces, edges, vertices", kRenderAll},
    {"Faces and edges", kRenderFaces | kRenderEdges},
    {"Faces", kRenderFaces},
    {"Edges and vertices", kRenderEdges | kRenderVertices},
    {"Edges", kRenderEdges},
    {"Vertices", kRenderVertices},
    {"Faces and vertices", kRenderFaces | kRenderVertices},
}};

struct ShadingChoice {
    const char* label;
    ShadingMode mode;
};

// The renderer draws flat Lambert or unlit today; other modes show as what they draw.
constexpr std::array<ShadingChoice, 2> kShadings = {{
    {"Flat (Lambert)", ShadingMode::Default},
    {"Unlit", ShadingMode::Unlit},
}};

struct ElementStyleChoice {
    const char* label;
    ElementStyle style;
};

// The viewer draws billboards unless told otherwise, so the default shows as them.
constexpr std::array<ElementStyleChoice, 3> kElementStyles = {{
    {"Billboards", ElementStyle::Default},
    {"Lines", ElementStyle::Lines},
    {"Impostors", ElementStyle::Impostors},
}};

int elementStyleIndex(ElementStyle style) {
    for (std::size_t i = 0; i < kElementStyles.size(); ++i) {
        if (kElementStyles[i].style == style) {
            return int(i);
        }
    }
    return 0;  // Billboards
}

QString meshLabel(MeshKey key, const MeshProperties& properties) {
    if (!properties.name.empty()) {
        return QString::fromStdString(properties.name);
    }
    return QStringLiteral("mesh %1").arg(key.id);
}

}  // namespace

Outliner::Outliner(QWidget* parent) : QTreeWidget(parent) {
    setColumnCount(7);
    setHeaderLabels({tr("Name"), tr("Visible"), tr("Render"), tr("Shading"), tr("Transparency"),
                     tr("Elements"), tr("Hidden lines")});
    setRootIsDecorated(false);
    setUniformRowHeights(true);
    header()->setSectionResizeMode(NameColumn, QHeaderView::Stretch);
    for (int column = VisibleColumn; column <= HiddenLinesColumn; ++column) {
        header()->setSectionResizeMode(column, QHeaderView::ResizeToContents);
    }
    // Rows show the world's selection; clicks only report, refresh() shows the result.
    setSelectionMode(QAbstractItemView::MultiSelection);
    connect(this, &QTreeWidget::itemClicked, this, [this](QTreeWidgetItem* item, int) {
        const int row = indexOfTopLevelItem(item);
        if (row >= 0 && row < int(_rows.size())) {
            emit meshClicked(_rows[std::size_t(row)], _shiftClick);
        }
    });
}

void Outliner::mouseReleaseEvent(QMouseEvent* event) {
    // itemClicked comes from inside the release; it reads the modifiers noted here.
    _shiftClick = event->modifiers() & Qt::ShiftModifier;
    QTreeWidget::mouseReleaseEvent(event);
    _shiftClick = false;
}

QItemSelectionModel::SelectionFlags Outliner::selectionCommand(const QModelIndex&,
                                                               const QEvent*) const {
    return QItemSelectionModel::NoUpdate;
}

bool Outliner::isRowSelected(int row) const {
    const QTreeWidgetItem* item = topLevelItem(row);
    return item != nullptr && item->isSelected();
}

void Outliner::refresh(const World& world) {
    std::vector<MeshKey> keys;
    keys.reserve(world.meshes().size());
    for (const auto& [key, mesh] : world.meshes()) {
        keys.push_back(key);
    }
    if (keys != _rows) {
        clear();
        _rows = keys;
        for (int row = 0; row < int(_rows.size()); ++row) {
            buildRow(row, _rows[std::size_t(row)]);
        }
        _shownRevision = ~std::uint64_t{0};
    }
    if (world.revision() == _shownRevision) {
        return;
    }
    _shownRevision = world.revision();
    for (int row = 0; row < int(_rows.size()); ++row) {
        if (const Mesh* mesh = world.mesh(_rows[std::size_t(row)])) {
            showProperties(row, mesh->properties());
        }
        if (QTreeWidgetItem* item = topLevelItem(row)) {
            const QSignalBlocker blocker(this);
            item->setSelected(world.isSelected(EntityKey::mesh(_rows[std::size_t(row)])));
        }
    }
}

void Outliner::buildRow(int row, MeshKey key) {
    auto* item = new QTreeWidgetItem(this);
    item->setData(NameColumn, Qt::UserRole, row);

    auto* visible = new QCheckBox(this);
    visible->setObjectName(QStringLiteral("visible"));
    connect(visible, &QCheckBox::toggled, this, [this, key](bool checked) {
        MeshPropertiesUpdate update;
        update.visible = checked;
        emit propertiesEdited(key, update);
    });
    setItemWidget(item, VisibleColumn, visible);

    auto* renderMode = new QComboBox(this);
    renderMode->setObjectName(QStringLiteral("renderMode"));
    for (const RenderModeChoice& choice : kRenderModes) {
        renderMode->addItem(tr(choice.label), choice.bits);
    }
    connect(renderMode, &QComboBox::activated, this, [this, key, renderMode](int index) {
        MeshPropertiesUpdate update;
        update.renderMode = renderMode->itemData(index).toUInt();
        emit propertiesEdited(key, update);
    });
    setItemWidget(item, RenderColumn, renderMode);

    auto* shading = new QComboBox(this);
    shading->setObjectName(QStringLiteral("shading"));
    for (const ShadingChoice& choice : kShadings) {
        shading->addItem(tr(choice.label), int(choice.mode));
    }
    connect(shading, &QComboBox::activated, this, [this, key, shading](int index) {
        MeshPropertiesUpdate update;
        update.shading = ShadingMode(shading->itemData(index).toInt());
        emit propertiesEdited(key, update);
    });
    setItemWidget(item, ShadingColumn, shading);

    auto* transparency = new QDoubleSpinBox(this);
    transparency->setObjectName(QStringLiteral("transparency"));
    transparency->setRange(0.0, 1.0);
    transparency->setSingleStep(0.1);
    transparency->setDecimals(2);
    connect(transparency, &QDoubleSpinBox::valueChanged, this, [this, key](double value) {
        MeshPropertiesUpdate update;
        update.opacity = float(1.0 - value);
        emit propertiesEdited(key, update);
    });
    setItemWidget(item, TransparencyColumn, transparency);

    auto* elements = new QComboBox(this);
    elements->setObjectName(QStringLiteral("elementStyle"));
    for (const ElementStyleChoice& choice : kElementStyles) {
        elements->addItem(tr(choice.label), int(choice.style));
    }
    connect(elements, &QComboBox::activated, this, [this, key, elements](int index) {
        MeshPropertiesUpdate update;
        update.elementStyle = ElementStyle(elements->itemData(index).toInt());
        emit propertiesEdited(key, update);
    });
    setItemWidget(item, ElementsColumn, elements);

    auto* hiddenLines = new QCheckBox(this);
    hiddenLines->setObjectName(QStringLiteral("hiddenLines"));
    connect(hiddenLines, &QCheckBox::toggled, this, [this, key](bool checked) {
        MeshPropertiesUpdate update;
        update.hiddenLines = checked;
        emit propertiesEdited(key, update);
    });
    setItemWidget(item, HiddenLinesColumn, hiddenLines);
}

void Outliner::showProperties(int row, const MeshProperties& properties) {
    QTreeWidgetItem* item = topLevelItem(row);
    if (item == nullptr) {
        return;
    }
    item->setText(NameColumn, meshLabel(_rows[std::size_t(row)], properties));
    if (auto* visible = qobject_cast<QCheckBox*>(itemWidget(item, VisibleColumn))) {
        const QSignalBlocker blocker(visible);
        visible->setChecked(properties.visible);
    }
    if (auto* renderMode = qobject_cast<QComboBox*>(itemWidget(item, RenderColumn))) {
        const QSignalBlocker blocker(renderMode);
        int index = renderMode->findData(properties.renderMode);
        if (index < 0) {
            // A combination the list lacks (e.g. none): show it as its own entry.
            renderMode->addItem(tr("Custom (%1)").arg(properties.renderMode),
                                properties.renderMode);
            index = renderMode->count() - 1;
        }
        renderMode->setCurrentIndex(index);
    }
    if (auto* shading = qobject_cast<QComboBox*>(itemWidget(item, ShadingColumn))) {
        const QSignalBlocker blocker(shading);
        shading->setCurrentIndex(properties.shading == ShadingMode::Unlit ? 1 : 0);
    }
    if (auto* transparency = qobject_cast<QDoubleSpinBox*>(itemWidget(item, TransparencyColumn))) {
        const QSignalBlocker blocker(transparency);
        transparency->setValue(1.0 - double(properties.opacity));
    }
    if (auto* elements = qobject_cast<QComboBox*>(itemWidget(item, ElementsColumn))) {
        const QSignalBlocker blocker(elements);
        elements->setCurrentIndex(elementStyleIndex(properties.elementStyle));
    }
    if (auto* hiddenLines = qobject_cast<QCheckBox*>(itemWidget(item, HiddenLinesColumn))) {
        const QSignalBlocker blocker(hiddenLines);
        hiddenLines->setChecked(properties.hiddenLines);
    }
}

}  // namespace nb::viewer::ui
