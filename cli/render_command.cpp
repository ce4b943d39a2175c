// mjnav render: its flags to renderer::RenderScenes (renderer/render_scenes.h).

#include <memory>

#include "cli/commands.h"
#include "cli/validators.h"
#include "renderer/render_scenes.h"

namespace mjnav::cli {

void SetupRenderCommand(CLI::App& app) {
  auto f = std::make_shared<renderer::RenderScenesOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render",
      "Render every grid view (RGB, metric depth, instance segmentation) of each scene into\n"
      "DATA_DIR/<scene>.h5, with object visibility and target-view candidates");
  cmd->add_option("SCENE_DIR", f->scenes,
                  "scene folders (from scenes generate or scenes import), or a folder of them (every scene in it)")
      ->required();
  cmd->add_option("--out", f->out, "output folder for the datasets (one .h5 per scene)")->required();
  cmd->add_option("--size", f->size, "image width and height in pixels, 16 to 512")
      ->check(CLI::Range(16, 512))
      ->capture_default_str();
  cmd->add_option("--modalities", f->modalities,
                  "comma-separated images to render: rgb, depth, semantic (visibility and "
                  "target candidates need semantic and depth)")
      ->capture_default_str();
  cmd->add_option("--jobs", f->jobs, "render threads, each with its own OSMesa context")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cmd->add_option("--shard", f->shard,
                  "I/N: render only the scenes whose position in the list is I modulo N, so N "
                  "machines can split a set; I is 0-based (0 <= I < N: 0/4 ... 3/4); in a Slurm array job "
                  "it defaults to the task's place in the array (SLURM_ARRAY_TASK_ID), else 0/1");
  cmd->add_flag("--resume", f->resume,
                "skip scenes whose dataset is already complete (checked against --size, "
                "--modalities and the scene hash) and remove what an interrupted run left");
  AddForceFlag(*cmd, f->force, "datasets of an earlier run in --out (render them again)");
  cmd->add_option("--compression", f->compression, "deflate level of the views, 0 (none) to 9")
      ->check(CLI::Range(0, 9))
      ->capture_default_str();
  cmd->add_option("--lod", f->lod,
                  "drop mesh detail that moves a surface by at most this many pixels at 0.5 m "
                  "(0 renders the exact meshes)")
      ->check(FiniteRange(0.0, 4.0))
      ->capture_default_str();
  cmd->callback([f] { renderer::RenderScenes(*f); });
}

}  // namespace mjnav::cli
