#pragma once

#include <filesystem>

#include "builtin_operator.h"

namespace nb::ops {

/// Scene > Load Mesh (and the viewer's File > Open, drops and command line): a file-path
/// widget (.obj .off .ply .geom) whose dialog the viewer opens. Invoking starts a new
/// result mesh; each path chosen then loads into it, so choosing another file replaces it
/// live. A relative path is read from the mesh folder (--mesh-dir, NUBUCK_MESH_DIR, or the
/// working directory). A file that fails to parse is logged as an error naming the file
/// and its line, and changes nothing.
class LoadMeshOperator final : public BuiltinOperator {
public:
    explicit LoadMeshOperator(std::filesystem::path folder) : _folder(std::move(folder)) {}
    OperatorSpec spec() const override;
    Panel panel() const override;
    InvokeOutcome invoke(OperatorContext& context) override;
    void widgetChanged(OperatorContext& context, const WidgetEvent& event) override;
    std::set<MeshId> resultMeshes() const override { return _made; }

private:
    /// Loads `path`; returns the error text, empty on success.
    std::string load(OperatorContext& context, const std::filesystem::path& path);

    std::filesystem::path _folder;
    ResultMesh _result{"Loaded Mesh", RenderMode::All};
    std::set<MeshId> _made;
};

/// Scene > Save Mesh (and the viewer's File > Save As): a file-path widget (.geom .obj .off)
/// whose dialog the viewer opens; each path chosen saves the selected meshes there, in
/// the format its extension names (.geom keeps exact coordinates, colours and faces;
/// .obj/.off keep doubles and say what they lose). With several meshes selected, each
/// goes to "<stem>-<mesh name><extension>" beside the path. Invoking declines when
/// nothing is selected.
class SaveMeshOperator final : public BuiltinOperator {
public:
    explicit SaveMeshOperator(std::filesystem::path folder) : _folder(std::move(folder)) {}
    OperatorSpec spec() const override;
    Panel panel() const override;
    InvokeOutcome invoke(OperatorContext& context) override;
    void widgetChanged(OperatorContext& context, const WidgetEvent& event) override;

private:
    /// Saves the selection to `path`; returns the reason when nothing could be saved.
    std::string save(OperatorContext& context, const std::filesystem::path& path);

    std::filesystem::path _folder;
};

}  // namespace nb::ops
