#pragma once

#include "viewer/world/entity_properties.h"
#include "viewer/world/world.h"

#include <QTreeWidget>

#include <vector>

namespace nb::viewer::ui {

/// The list of meshes with their display settings: name, visible, render mode (which
/// of vertices / edges / faces are drawn), shading, transparency, how vertices and edges
/// are drawn (element style) and whether hidden lines are drawn dashed. Edits are reported
/// as property updates; the window applies them to the world, so the outliner itself
/// never changes anything and always shows what the world holds. Rows of selected meshes
/// are shown selected; a click on a row's name reports meshClicked (with Shift held:
/// add or remove), and the window changes the world's selection.
class Outliner : public QTreeWidget {
    Q_OBJECT

public:
    enum Column {
        NameColumn,
        VisibleColumn,
        RenderColumn,
        ShadingColumn,
        TransparencyColumn,
        ElementsColumn,
        HiddenLinesColumn,
    };

    explicit Outliner(QWidget* parent = nullptr);

    /// Shows the meshes of `world`; cheap when nothing changed.
    void refresh(const World& world);

    /// The mesh shown in `row`.
    MeshKey meshAt(int row) const { return _rows.at(std::size_t(row)); }
    int rowCount() const { return int(_rows.size()); }
    /// Whether `row` shows a selected mesh.
    bool isRowSelected(int row) const;
    /// Does nothing: the world's selection decides which rows are selected.
    void selectAll() override {}

signals:
    void propertiesEdited(nb::viewer::MeshKey mesh, const nb::viewer::MeshPropertiesUpdate& update);
    void meshClicked(nb::viewer::MeshKey mesh, bool shift);

protected:
    void mouseReleaseEvent(QMouseEvent* event) override;
    /// The user's clicks, drags and keys never select rows themselves: only refresh()
    /// shows the world's selection.
    QItemSelectionModel::SelectionFlags selectionCommand(const QModelIndex& index,
                                                         const QEvent* event) const override;

private:
    void buildRow(int row, MeshKey key);
    void showProperties(int row, const MeshProperties& properties);

    std::vector<MeshKey> _rows;
    std::uint64_t _shownRevision = ~std::uint64_t{0};
    bool _shiftClick = false;
};

}  // namespace nb::viewer::ui
