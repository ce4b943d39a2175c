// mjnav torchscript-serve: the process a TorchScript agent runs in during `mjnav bench`
// (agent/torchscript/torchscript_policy.h). Started by bench, never by hand: hidden from --help.

#include <cstdio>
#include <cstdlib>
#include <memory>

#include "agent/torchscript/torchscript_policy.h"
#include "cli/commands.h"

namespace mjnav::cli {

namespace {

struct ServeFlags {
  std::string module;
  std::vector<std::string> datasets;
  std::string device = "cpu";
  double memory_gb = 8;
};

}  // namespace

void SetupTorchScriptServeCommand(CLI::App& app) {
  auto f = std::make_shared<ServeFlags>();
  CLI::App* cmd = app.add_subcommand("torchscript-serve", "a TorchScript agent's own process, started by bench");
  cmd->group("");  // hidden: bench starts it with the descriptors it talks on
  cmd->add_option("MODULE", f->module)->required();
  cmd->add_option("DATASETS", f->datasets);
  cmd->add_option("--device", f->device);
  cmd->add_option("--memory-gb", f->memory_gb);
  cmd->callback([f] {
    std::vector<std::filesystem::path> files(f->datasets.begin(), f->datasets.end());
    const int status = agent::ServeTorchScript(f->module, files, f->device, f->memory_gb);
    std::fflush(nullptr);
    std::_Exit(status);  // as main's errors: no library teardown (HDF5's crashes on some)
  });
}

}  // namespace mjnav::cli
