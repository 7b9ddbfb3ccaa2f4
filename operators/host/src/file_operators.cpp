#include "file_operators.h"

#include <algorithm>
#include <array>
#include <cctype>

#include "nb/ops/graph_conversion.h"
#include "nb/ops/mesh_io.h"
#include "nb/ops/operator_ids.h"

namespace nb::ops {
namespace {

constexpr const char* kNoFiles = "(no mesh files)";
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

}  // namespace

// ---- Load -------------------------------------------------------------------------------

OperatorSpec LoadMeshOperator::spec() const {
    return {Menu::Scene, "Load Mesh",
            "Ctrl+O",    OperatorKind::Generator,
            "",          "Load a .obj, .off, .ply or .geom file from the mesh folder"};
}

Panel LoadMeshOperator::panel() const {
    auto files = scan();
    if (files.empty()) {
        files.push_back(kNoFiles);  // a combo box needs an item
    }
    Panel p;
    p.label(WidgetId(101), "Folder: " + _folder.string())
        .comboBox(WidgetId(widgets::kLoadFile), "File", std::move(files), 0)
        .button(WidgetId(widgets::kLoadRescan), "Rescan folder")
        .label(WidgetId(widgets::kStatus), "");
    return p;
}

std::vector<std::string> LoadMeshOperator::scan() const {
    std::vector<std::string> files;
    std::error_code ec;
    for (auto it = std::filesystem::directory_iterator(_folder, ec);
         !ec && it != std::filesystem::directory_iterator(); it.increment(ec)) {
        if (it->is_regular_file(ec) && formatFromPath(it->path())) {
            files.push_back(it->path().filename().string());
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

void LoadMeshOperator::publishFiles(OperatorContext& context) {
    WidgetUpdate update;
    update.items = _files.empty() ? std::vector<std::string>{kNoFiles} : _files;
    update.value =
        std::min<std::uint32_t>(_current, static_cast<std::uint32_t>(update.items.size() - 1));
    context.session().updateWidget(id(), WidgetId(widgets::kLoadFile), update);
}

InvokeOutcome LoadMeshOperator::invoke(OperatorContext& context) {
    _files = scan();
    publishFiles(context);
    if (_files.empty()) {
        return InvokeOutcome::declined("no mesh files (.obj .off .ply .geom) in " +
                                       _folder.string());
    }
    _current = std::min<std::uint32_t>(_current, static_cast<std::uint32_t>(_files.size() - 1));
    _result.reset();
    if (auto problem = load(context); !problem.empty()) {
        return InvokeOutcome::declined(problem);
    }
    return InvokeOutcome::done();
}

void LoadMeshOperator::widgetChanged(OperatorContext& context, const WidgetEvent& event) {
    if (event.widget.value() == widgets::kLoadRescan) {
        _files = scan();
        publishFiles(context);
        return;
    }
    if (event.widget.value() != widgets::kLoadFile) {
        return;
    }
    const auto* i = std::get_if<std::uint32_t>(&event.value);
    if (!i || *i >= _files.size()) {
        return;
    }
    _current = *i;
    if (auto problem = load(context); !problem.empty()) {
        context.error(problem);
    }
}

std::string LoadMeshOperator::load(OperatorContext& context) {
    const auto path = _folder / _files[_current];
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
        return {};
    } catch (const MeshFileError& e) {
        setStatus(context, WidgetId(widgets::kStatus), e.what());
        return std::string("cannot load ") + e.what();
    }
}

// ---- Save -------------------------------------------------------------------------------

OperatorSpec SaveMeshOperator::spec() const {
    return {
        Menu::Scene, "Save Mesh",
        "Ctrl+S",    OperatorKind::Mesh,
        "",          "Save the selected meshes to the mesh folder (.geom keeps exact coordinates)"};
}

Panel SaveMeshOperator::panel() const {
    Panel p;
    p.label(WidgetId(101), "Folder: " + _folder.string())
        .comboBox(WidgetId(widgets::kSaveFormat), "Format",
                  {kSaveExtensions.begin(), kSaveExtensions.end()}, _format)
        .label(WidgetId(widgets::kStatus), "");
    return p;
}

InvokeOutcome SaveMeshOperator::invoke(OperatorContext& context) {
    if (auto problem = save(context); !problem.empty()) {
        return InvokeOutcome::declined(problem);
    }
    return InvokeOutcome::done();
}

void SaveMeshOperator::widgetChanged(OperatorContext& context, const WidgetEvent& event) {
    const auto* i = std::get_if<std::uint32_t>(&event.value);
    if (event.widget.value() != widgets::kSaveFormat || !i || *i >= kSaveExtensions.size()) {
        return;
    }
    _format = *i;
    if (auto problem = save(context); !problem.empty()) {
        context.error("Save Mesh: " + problem);
    }
}

std::string SaveMeshOperator::save(OperatorContext& context) {
    auto selected = context.selectedMeshes();
    if (auto* reason = std::get_if<std::string>(&selected)) {
        return *reason;
    }
    std::string status;
    for (const auto& m : std::get<std::vector<SelectedMesh>>(selected)) {
        const auto path = _folder / (fileStem(m.name) + kSaveExtensions[_format]);
        try {
            const auto lost = writeMesh(toPolyMesh(m.graph), path);
            context.info("Saved '" + m.name + "' to " + path.string() +
                         (lost.empty() ? std::string() : " (" + lost + ")"));
            status = "saved " + path.filename().string();
        } catch (const MeshFileError& e) {
            return std::string("cannot save: ") + e.what();
        }
    }
    setStatus(context, WidgetId(widgets::kStatus), status);
    return {};
}

}  // namespace nb::ops
