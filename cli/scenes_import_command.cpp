// mjnav scenes import: a whole apartment, house or room mesh becomes a scene with a grid.

#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include "cli/commands.h"
#include "cli/validators.h"
#include "cli/grid_options.h"
#include "core/atomic_file.h"
#include "scenes/mesh_scene_import.h"

namespace mjnav::cli {
namespace {

struct ImportOptions {
  std::string mesh;
  std::string out;
  scenes::MeshImportParams params;
  GridFlags grid;
  bool force = false;
};

void RunImport(ImportOptions opt) {
  opt.params.grid = opt.grid.ToParams();
  RefuseToReplace(opt.out, "--out", opt.force);
  scenes::MeshImportResult r = scenes::ImportMeshScene(opt.mesh, opt.params, opt.out);
  for (const auto& w : r.warnings) std::fprintf(stderr, "mjnav: warning: %s: %s\n", opt.mesh.c_str(), w.c_str());
  if (r.floors.empty())
    std::printf("floor: %.2f m (--floor-z)\n", r.floor_z);
  else
    std::printf("floor levels found (up axis %s): %s; floor used: %.2f m%s\n", r.up.c_str(),
                scenes::DescribeFloorLevels(r.floors).c_str(), r.floor_z,
                opt.params.storey >= 0 ? " (--storey)" : " (the largest; --storey N for another)");
  if (r.excluded_parts > 0) std::printf("--exclude dropped %d parts\n", r.excluded_parts);
  std::printf("objects: %d (%d with a category)\n", r.objects, r.categorised);
  if (!r.blockers.empty()) {
    std::printf("floor points blocked most by:");
    for (size_t k = 0; k < r.blockers.size() && k < 5; ++k)
      std::printf("%s %s (%d)", k ? "," : "", r.blockers[k].first.c_str(), r.blockers[k].second);
    std::printf("\n  (drop parts that should not block, such as door leaves, with --exclude REGEX)\n");
  }
  for (const auto& h : r.hints) std::printf("hint: %s\n", h.c_str());
  std::printf("%s: %d navigable nodes, %d states\n", opt.out.c_str(), r.graph.num_nodes(), r.graph.num_states());
}

}  // namespace

void SetupScenesImportCommand(CLI::App& scenes) {
  auto opt = std::make_shared<ImportOptions>();
  CLI::App* cmd = scenes.add_subcommand(
      "import", "Turn a whole apartment, house or room mesh (any format assimp reads: OBJ, GLB, PLY, FBX,\n"
                "IFC, ...; open meshes too) into a scene folder with a grid: the floor is the horizontal surface\n"
                "with headroom of the largest area (or --storey, --floor-z); furniture becomes objects");
  cmd->add_option("MESH", opt->mesh, "mesh file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", opt->out, "scene folder to write")->required();
  AddForceFlag(*cmd, opt->force, "a scene folder at --out");
  cmd->add_option("--up", opt->params.up, "the file's up axis: y, z, or auto (y for glTF and IFC, else z)")
      ->check(CLI::IsMember({"y", "z", "auto"}))
      ->capture_default_str();
  cmd->add_option("--scale", opt->params.scale, "multiplier from file units to metres (0.01 for centimetres)")
      ->check(FinitePositive())
      ->capture_default_str();
  cmd->add_option("--floor-z", opt->params.floor_z, "the floor's height in m (after --up and --scale) instead of detecting it")
      ->check(FiniteRange(-10000.0, 10000.0));
  cmd->add_option("--storey", opt->params.storey, "stand on floor level N (0 = the lowest) of those detected")
      ->check(CLI::Range(0, 1000));
  cmd->add_option("--exclude", opt->params.exclude,
                  "drop the parts whose node or material name matches this regular expression (case-insensitive,\n"
                  "RE2 syntax: no back-references or look-around; linear time), e.g. 'IfcDoor|swing' for door leaves");
  cmd->add_option("--objects", opt->params.objects_file,
                  "JSON [{\"match\": \"REGEX\", \"category\": \"Couch\"}, ...]: node or material names -> categories,\n"
                  "before the built-in names (IFC furniture classes, sofa, fridge, Bett, Tisch, ...)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--triangle-budget", opt->params.triangle_budget, "simplify the mesh to about this many triangles")
      ->check(CLI::Range(100, 20000000))
      ->capture_default_str();
  AddGridFlags(*cmd, opt->grid);
  cmd->get_option("--floor-z")->excludes(cmd->get_option("--storey"));
  cmd->callback([opt] { RunImport(*opt); });
}

}  // namespace mjnav::cli
