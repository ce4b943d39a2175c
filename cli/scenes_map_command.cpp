// mjnav scenes map: the top-down picture of a scene.

#include <cstdio>
#include <memory>

#include "cli/commands.h"
#include "cli/validators.h"
#include "scenes/mujoco_model.h"
#include "scenes/scene_folder.h"
#include "scenes/scene_map.h"

namespace mjnav::cli {
namespace {

struct MapOptions {
  std::string scene;
  std::string out;  // "": the scene folder's map.png
  double ppm = 48;
};

void RunMap(const MapOptions& opt) {
  scenes::LoadedScene s = scenes::LoadSceneFolder(opt.scene);
  scenes::ModelPtr model = scenes::LoadMjcf(std::filesystem::path(opt.scene) / scenes::kSceneXml);
  const std::filesystem::path out =
      opt.out.empty() ? std::filesystem::path(opt.scene) / scenes::kMapPng : std::filesystem::path(opt.out);
  scenes::DrawSceneMap(s.spec, s.graph, model.get(), opt.ppm).WritePng(out);
  std::printf("%s\n", out.string().c_str());
}

}  // namespace

void SetupScenesMapCommand(CLI::App& scenes) {
  auto opt = std::make_shared<MapOptions>();
  CLI::App* cmd = scenes.add_subcommand(
      "map", "Draw a top-down map: rooms with their names, walls, furniture coloured by category with labels\n"
             "that do not overlap, navigable nodes, the exit");
  cmd->add_option("SCENE_DIR", opt->scene, "a scene folder")->required();
  cmd->add_option("--out", opt->out, "PNG file to write (default: map.png in the scene folder)");
  cmd->add_option("--pixels-per-metre", opt->ppm, "map scale")->check(FiniteRange(4.0, 400.0))->capture_default_str();
  cmd->callback([opt] { RunMap(*opt); });
}

}  // namespace mjnav::cli
