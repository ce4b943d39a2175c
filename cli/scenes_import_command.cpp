// mjnav scenes import: a whole apartment or room mesh becomes a scene with a grid.

#include <cstdio>
#include <memory>

#include "cli/commands.h"
#include "cli/validators.h"
#include "cli/grid_options.h"
#include "scenes/mesh_scene_import.h"

namespace mjnav::cli {
namespace {

struct ImportOptions {
  std::string mesh;
  std::string out;
  std::string up = "z";
  double scale = 1.0;
  int triangle_budget = 200000;
  GridFlags grid;
};

void RunImport(const ImportOptions& opt) {
  scenes::MeshImportParams params;
  params.up = opt.up;
  params.scale = opt.scale;
  params.triangle_budget = opt.triangle_budget;
  params.grid = opt.grid.ToParams();
  NavGraph graph = scenes::ImportMeshScene(opt.mesh, params, opt.out);
  std::printf("%s: %d navigable nodes, %d states\n", opt.out.c_str(), graph.num_nodes(),
              graph.num_states());
}

}  // namespace

void SetupScenesImportCommand(CLI::App& scenes) {
  auto opt = std::make_shared<ImportOptions>();
  CLI::App* cmd = scenes.add_subcommand(
      "import", "Turn a whole apartment or room mesh (any format assimp reads: OBJ, GLB, PLY, FBX, "
                "...; open meshes too) into a scene folder with a grid; the floor height is detected");
  cmd->add_option("MESH", opt->mesh, "mesh file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", opt->out, "scene folder to write")->required();
  cmd->add_option("--up", opt->up, "the file's up axis")->check(CLI::IsMember({"y", "z"}))->capture_default_str();
  cmd->add_option("--scale", opt->scale, "multiplier from file units to metres")
      ->check(FinitePositive())
      ->capture_default_str();
  cmd->add_option("--triangle-budget", opt->triangle_budget, "simplify the mesh to about this many triangles")
      ->check(CLI::Range(100, 20000000))
      ->capture_default_str();
  AddGridFlags(*cmd, opt->grid);
  cmd->callback([opt] { RunImport(*opt); });
}

}  // namespace mjnav::cli
