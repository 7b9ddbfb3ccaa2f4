#pragma once

#include <filesystem>

#include "builtin_operator.h"

namespace nb::ops {

/// Scene > Load Mesh: lists the mesh files (.obj .off .ply .geom) of the mesh folder in a
/// combo box; invoking loads the chosen one into a new mesh, choosing another file replaces
/// it live. A file that fails to parse is reported with its line and changes nothing (on
/// invoke the operator declines with that message). The protocol has no text field, so the
/// folder is the host's (--mesh-dir, NUBUCK_MESH_DIR, or the working directory).
class LoadMeshOperator final : public BuiltinOperator {
public:
    explicit LoadMeshOperator(std::filesystem::path folder) : _folder(std::move(folder)) {}
    OperatorSpec spec() const override;
    Panel panel() const override;
    InvokeOutcome invoke(OperatorContext& context) override;
    void widgetChanged(OperatorContext& context, const WidgetEvent& event) override;
    std::set<MeshId> resultMeshes() const override { return _made; }

private:
    std::vector<std::string> scan() const;
    /// Loads file `_files[_current]`; returns the error text, empty on success.
    std::string load(OperatorContext& context);
    void publishFiles(OperatorContext& context);

    std::filesystem::path _folder;
    std::vector<std::string> _files;
    std::uint32_t _current = 0;
    ResultMesh _result{"Loaded Mesh", RenderMode::All};
    std::set<MeshId> _made;
};

/// Scene > Save Mesh: saves each selected mesh to "<mesh folder>/<mesh name>.<format>" at
/// once (.geom keeps exact coordinates, colours and faces; .obj/.off keep doubles and
/// say what they lose); choosing another format saves again in it. Declines when nothing is
/// selected.
class SaveMeshOperator final : public BuiltinOperator {
public:
    explicit SaveMeshOperator(std::filesystem::path folder) : _folder(std::move(folder)) {}
    OperatorSpec spec() const override;
    Panel panel() const override;
    InvokeOutcome invoke(OperatorContext& context) override;
    void widgetChanged(OperatorContext& context, const WidgetEvent& event) override;

private:
    /// Saves the selection; returns the reason when nothing could be saved.
    std::string save(OperatorContext& context);

    std::filesystem::path _folder;
    std::uint32_t _format = 0;
};

}  // namespace nb::ops
