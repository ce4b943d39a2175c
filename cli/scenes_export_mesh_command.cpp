// mjnav scenes export-mesh: a scene's geometry as one mesh file (glTF binary for habitat-sim).

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "cli/commands.h"
#include "core/atomic_file.h"
#include "scenes/mujoco_model.h"
#include "scenes/scene_folder.h"
#include "scenes/scene_mesh_export.h"

namespace mjnav::cli {
namespace {

namespace fs = std::filesystem;

struct ExportMeshOptions {
  std::string scene;
  std::string format = "glb";
  std::string out;
};

void RunExportMesh(const ExportMeshOptions& opt) {
  CheckReplaceable(opt.out);  // a link, FIFO or device named by --out: refused before any work
  scenes::ModelPtr model = scenes::LoadMjcf(fs::path(opt.scene) / scenes::kSceneXml);
  scenes::DataPtr data = scenes::MakeData(model.get());
  scenes::Mesh mesh = scenes::ModelMesh(model.get(), data.get());
  const fs::path out(opt.out);
  std::optional<OutputDir> folder;  // created when missing, removed again on failure
  if (out.has_parent_path()) folder.emplace(out.parent_path(), "--out");
  scenes::ExportMeshFile(mesh, "glb2", out);
  if (folder) folder->Keep();
  std::printf("%s: %d triangles in %zu colours\n", opt.out.c_str(), mesh.num_triangles(), mesh.parts.size());
}

}  // namespace

void SetupScenesExportMeshCommand(CLI::App& scenes) {
  auto opt = std::make_shared<ExportMeshOptions>();
  CLI::App* cmd = scenes.add_subcommand(
      "export-mesh",
      "Write a scene's geometry as one mesh file: glb (glTF 2 binary, y up, metres: the scene_id\n"
      "file habitat-sim loads for mjnav's Habitat episodes)");
  cmd->add_option("SCENE_DIR", opt->scene, "a scene folder (scene.xml)")->required();
  cmd->add_option("--format", opt->format, "glb")->check(CLI::IsMember({"glb"}))->capture_default_str();
  cmd->add_option("--out", opt->out, "the file to write, e.g. scenes/NAME.glb")->required();
  cmd->callback([opt] { RunExportMesh(*opt); });
}

}  // namespace mjnav::cli
