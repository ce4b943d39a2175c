// mjnav neo: the current view, NeoNav's imagined next view and the real next view side by side.

#include <cstdio>
#include <memory>

#include "agent/neonav/imagine.h"
#include "cli/commands.h"
#include "core/canvas.h"
#include "core/nav_graph.h"
#include "dataset/contact_sheet.h"

namespace mjnav::cli {
namespace {

struct NeoFlags {
  std::string run, data, out;
  int state = 0, target = 0;
};

Rgb PixelOf(const agent::ImaginedView& v, const std::vector<float>& image, int x, int y) {
  const size_t n = size_t(v.width) * v.height, i = size_t(y) * v.width + x;
  if (v.modality == "depth") {
    float mask = image[n + i], depth = image[i];
    return mask > 0.5f ? dataset::DepthColor(depth, 1.0f) : Rgb{0, 0, 0};
  }
  auto c = [&](int k) { return uint8_t(255.0f * image[k * n + i] + 0.5f); };
  return {c(0), c(1), c(2)};
}

void RunNeo(const NeoFlags& f) {
  agent::ImaginedView v = agent::Imagine(f.run, f.data, f.state, f.target);
  const int scale = 3, cell = v.width * scale, margin = 10, title = 14;
  Canvas canvas(3 * cell + 4 * margin, v.height * scale + title + 2 * margin + 12);
  const char* labels[3] = {"current view", "imagined next view", "real next view"};
  const std::vector<float>* images[3] = {&v.current, &v.imagined, &v.real};
  for (int k = 0; k < 3; ++k) {
    const int x0 = margin + k * (cell + margin), y0 = title + margin;
    canvas.Text(x0, margin / 2, labels[k], {0, 0, 0});
    for (int y = 0; y < v.height; ++y)
      for (int x = 0; x < v.width; ++x)
        canvas.FillRect(x0 + x * scale, y0 + y * scale, x0 + (x + 1) * scale, y0 + (y + 1) * scale,
                        PixelOf(v, *images[k], x, y));
  }
  char caption[160];
  std::snprintf(caption, sizeof caption, "state %d -> target %d: %s, next state %d (%s)", f.state, f.target,
                ActionName(v.action), v.next_state, v.modality.c_str());
  canvas.Text(margin, title + margin + v.height * scale + 4, caption, {0, 0, 0});
  canvas.WritePng(f.out);
  std::printf("wrote %s: %s\n", f.out.c_str(), caption);
}

}  // namespace

void SetupNeoCommand(CLI::App& app) {
  auto f = std::make_shared<NeoFlags>();
  CLI::App* cmd = app.add_subcommand(
      "neo", "Show NeoNav's imagined next observation beside the current and the real next view\n"
             "(runs trained with --pixel-decoder)");
  cmd->add_option("RUN_DIR", f->run, "a training run folder (mjnav train)")->required();
  cmd->add_option("--data", f->data, "a dataset file (.h5) of the scene")->required();
  cmd->add_option("--state", f->state, "current state")->required();
  cmd->add_option("--target", f->target, "target state")->required();
  cmd->add_option("--out", f->out, "PNG to write")->required();
  cmd->callback([f] { RunNeo(*f); });
}

}  // namespace mjnav::cli
