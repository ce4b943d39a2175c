// mjnav scenes info: what a scene folder holds.

#include <cstdio>
#include <map>
#include <memory>

#include "cli/commands.h"
#include "core/json_io.h"
#include "scenes/scene_folder.h"

namespace mjnav::cli {
namespace {

struct InfoOptions {
  std::string scene;
  bool json = false;
};

void RunInfo(const InfoOptions& opt) {
  scenes::LoadedScene s = scenes::LoadSceneFolder(opt.scene);
  std::map<std::string, int> per_category;
  for (const auto& o : s.spec.objects) ++per_category[o.category];
  if (opt.json) {
    Json j;
    j["name"] = s.spec.name;
    j["kind"] = s.spec.kind;
    j["navigable_nodes"] = s.graph.num_nodes();
    j["states"] = s.graph.num_states();
    j["grid"] = s.spec.grid.ToJson();
    j["rooms"] = Json::array();
    for (const auto& r : s.spec.rooms)
      j["rooms"].push_back({{"id", r.id}, {"type", r.type}, {"area_m2", r.rect.area()}});
    j["objects"] = Json::array();
    for (const auto& o : s.spec.objects)
      j["objects"].push_back({{"id", o.id}, {"category", o.category}, {"name", o.name},
                              {"room", o.room}, {"catalog_id", o.catalog_id}});
    j["objects_per_category"] = per_category;
    std::printf("%s\n", j.dump(1).c_str());
    return;
  }
  const GridParams& g = s.spec.grid;
  std::printf("scene      %s (%s, seed %llu, catalog %s)\n", s.spec.name.c_str(), s.spec.kind.c_str(),
              static_cast<unsigned long long>(s.spec.seed), s.spec.catalog.c_str());
  std::printf("grid       cell %.2f m, %d views, agent radius %.2f m, camera %.2f m, fov %.0f deg\n",
              g.cell, g.views, g.agent_radius, g.camera_height, g.fov_deg);
  std::printf("navigable  %d nodes, %d states\n", s.graph.num_nodes(), s.graph.num_states());
  std::printf("rooms      %zu\n", s.spec.rooms.size());
  for (const auto& r : s.spec.rooms)
    std::printf("  %2d %-12s %.1f x %.1f m\n", r.id, r.type.c_str(), r.rect.width(), r.rect.depth());
  std::printf("objects    %zu\n", s.spec.objects.size());
  for (const auto& [category, n] : per_category) std::printf("  %-13s %d\n", category.empty() ? "(none)" : category.c_str(), n);
}

}  // namespace

void SetupScenesInfoCommand(CLI::App& scenes) {
  auto opt = std::make_shared<InfoOptions>();
  CLI::App* cmd = scenes.add_subcommand(
      "info", "Rooms, objects per category, navigable nodes, states and grid parameters of a scene");
  cmd->add_option("SCENE_DIR", opt->scene, "a scene folder written by scenes generate or import")
      ->required();
  cmd->add_flag("--json", opt->json, "print JSON (keys navigable_nodes, states, rooms, objects, grid)");
  cmd->callback([opt] { RunInfo(*opt); });
}

}  // namespace mjnav::cli
