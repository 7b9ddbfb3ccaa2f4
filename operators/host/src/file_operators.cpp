#include "file_operators.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <optional>
#include <string>
#include <vector>

#include "nb/ops/graph_conversion.h"
#include "nb/ops/mesh_io.h"
#include "nb/ops/operator_ids.h"

namespace nb::ops {
namespace {

const std::vector<std::string> kLoadExtensions = {".obj", ".off", ".ply", ".geom"};
constexpr std::array<const char*, 3> kSaveExtensions = {".geom", ".obj", ".off"};

// A file name from a mesh name: letters, digits, '-', '_' and '.'; never empty, never
// a path (so a mesh name cannot write outside the folder).
std::string fileStem(const std::string& name) {
    std::string out;
    for (unsigned char c : name) {
        out.push_back(std::isalnum(c) || c == '-' || c == '_' || c == '.' ? static_cast<char>(c)
                                                                          : '_');
    }
    while (!out.empty() && out.front() == '.') {
        out.erase(out.begin());
    }
    return out.empty() ? "mesh" : out.substr(0, 100);
}

// The path a file-path widget event carries, relative ones taken from `folder`; nullopt
// for another widget or an empty path.
std::optional<std::filesystem::path> chosenPath(const WidgetEvent& event, std::uint32_t widget,
                                                const std::filesystem::path& folder) {
    const auto* text = std::get_if<std::string>(&event.value);
    if (event.widget.value() != widget || text == nullptr || text->empty()) {
        return std::nullopt;
    }
    const std::filesystem::path path(*text);
    return path.is_relative() ? folder / path : path;
}

}  // namespace

// ---- Load -------------------------------------------------------------------------------

OperatorSpec LoadMeshOperator::spec() const {
    return {Menu::Scene, "Load Mesh",
            "",          OperatorKind::Generator,
            "",          "Load a .obj, .off, .ply or .geom file into a new mesh"};
}

Panel LoadMeshOperator::panel() const {
    Panel p;
    p.filePath(WidgetId(widgets::kLoadPath), "File", FileDialogMode::Open, kLoadExtensions)
        .tooltip("A relative path is read from " + _folder.string())
        .label(WidgetId(widgets::kStatus), "");
    return p;
}

InvokeOutcome LoadMeshOperator::invoke(OperatorContext& context) {
    _result.reset();
    setStatus(context, WidgetId(widgets::kStatus), "choose a file (.obj .off .ply .geom)");
    return InvokeOutcome::done();
}

void LoadMeshOperator::widgetChanged(OperatorContext& context, const WidgetEvent& event) {
    if (const auto path = chosenPath(event, widgets::kLoadPath, _folder)) {
        if (auto problem = load(context, *path); !problem.empty()) {
            context.error(problem);
        }
    }
}

std::string LoadMeshOperator::load(OperatorContext& context, const std::filesystem::path& path) {
    try {
        const PolyMesh mesh = readMesh(path);
        _result.setName(context.session(), path.stem().string());
        _result.show(context.session(), toGraph(mesh));
        if (_result.mesh()) {
            _made.insert(*_result.mesh());
        }
        const std::string summary = std::to_string(mesh.vertexCount()) + " vertices, " +
                                    std::to_string(mesh.faces.size()) + " faces" +
                                    (mesh.hasExact() ? ", exact" : "");
        context.info("Loaded " + path.string() + ": " + summary);
        setStatus(context, WidgetId(widgets::kStatus), summary);
        // The panel shows the file loaded, whoever chose it (the panel, File > Open, a drop).
        WidgetUpdate shown;
        shown.value = path.string();
        context.session().updateWidget(id(), WidgetId(widgets::kLoadPath), shown);
        return {};
    } catch (const MeshFileError& e) {
        setStatus(context, WidgetId(widgets::kStatus), e.what());
        return std::string("cannot load ") + e.what();
    }
}

// ---- Save -------------------------------------------------------------------------------

OperatorSpec SaveMeshOperator::spec() const {
    return {Menu::Scene, "Save Mesh",
            "Ctrl+S",    OperatorKind::Mesh,
            "",          "Save the selected meshes to a file (.geom keeps exact coordinates)"};
}

Panel SaveMeshOperator::panel() const {
    Panel p;
    p.filePath(WidgetId(widgets::kSavePath), "File", FileDialogMode::Save,
               {kSaveExtensions.begin(), kSaveExtensions.end()})
        .tooltip("A relative path is written into " + _folder.string())
        .label(WidgetId(widgets::kStatus), "");
    return p;
}

InvokeOutcome SaveMeshOperator::invoke(OperatorContext& context) {
    auto selected = context.selectedMeshes();
    if (auto* reason = std::get_if<std::string>(&selected)) {
        return InvokeOutcome::declined(*reason);
    }
    setStatus(context, WidgetId(widgets::kStatus), "choose a file (.geom .obj .off)");
    return InvokeOutcome::done();
}

void SaveMeshOperator::widgetChanged(OperatorContext& context, const WidgetEvent& event) {
    if (const auto path = chosenPath(event, widgets::kSavePath, _folder)) {
        if (auto problem = save(context, *path); !problem.empty()) {
            context.error("Save Mesh: " + problem);
        }
    }
}

std::string SaveMeshOperator::save(OperatorContext& context, const std::filesystem::path& path) {
    const std::string extension = path.extension().string();
    if (std::find(kSaveExtensions.begin(), kSaveExtensions.end(), extension) ==
        kSaveExtensions.end()) {
        return "cannot save " + path.string() + ": the extension must be .geom, .obj or .off";
    }
    auto selected = context.selectedMeshes();
    if (auto* reason = std::get_if<std::string>(&selected)) {
        return "cannot save " + path.string() + ": " + *reason;
    }
    const auto& meshes = std::get<std::vector<SelectedMesh>>(selected);
    std::string status;
    for (const auto& m : meshes) {
        const auto target =
            meshes.size() == 1
                ? path
                : path.parent_path() / (path.stem().string() + "-" + fileStem(m.name) + extension);
        try {
            const auto lost = writeMesh(toPolyMesh(m.graph), target);
            context.info("Saved '" + m.name + "' to " + target.string() +
                         (lost.empty() ? std::string() : " (" + lost + ")"));
            status = "saved " + target.filename().string();
        } catch (const MeshFileError& e) {
            return std::string("cannot save ") + e.what();
        }
    }
    setStatus(context, WidgetId(widgets::kStatus), status);
    return {};
}

}  // namespace nb::ops
