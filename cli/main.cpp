// The mjnav executable: wires the subcommands and turns errors into one line and exit 1.

#include <cstdio>
#include <exception>

#include <mujoco/mujoco.h>

#include "cli/commands.h"
#include "core/error.h"

namespace {

// MuJoCo's default handler exits the process; throw instead, so main reports it.
void ThrowMujocoError(const char* message) { throw mjnav::Error(std::string("MuJoCo: ") + message); }
void PrintMujocoWarning(const char* message) { std::fprintf(stderr, "MuJoCo warning: %s\n", message); }

}  // namespace

int main(int argc, char** argv) {
  mju_user_error = ThrowMujocoError;
  mju_user_warning = PrintMujocoWarning;

  CLI::App app{
      "mjnav: a headless benchmark for target-driven visual navigation.\n"
      "Builds furnished houses as MuJoCo scenes with a navigation grid, renders every grid view,\n"
      "trains NeoNav and its baselines, and scores them with the NeoNav paper's protocol."};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("mjnav ") + MJNAV_VERSION);

  mjnav::cli::SetupCatalogCommand(app);
  CLI::App* scenes = app.add_subcommand("scenes", "Generate, import and inspect scenes");
  scenes->require_subcommand(1);
  mjnav::cli::SetupScenesGenerateCommand(*scenes);
  mjnav::cli::SetupScenesImportCommand(*scenes);
  mjnav::cli::SetupScenesImportAvdCommand(*scenes);
  mjnav::cli::SetupScenesInfoCommand(*scenes);
  mjnav::cli::SetupScenesMapCommand(*scenes);
  mjnav::cli::SetupRenderCommand(app);
  mjnav::cli::SetupDatasetCommand(app);
  mjnav::cli::SetupExportCommand(app);
  mjnav::cli::SetupSplitCommand(app);
  mjnav::cli::SetupTrainCommand(app);
  mjnav::cli::SetupNeoCommand(app);
  mjnav::cli::SetupBenchCommand(app);
  mjnav::cli::SetupExportTasksCommand(app);
  mjnav::cli::SetupReportCommand(app);
  mjnav::cli::SetupBenchScenesCommand(app);
  mjnav::cli::SetupBenchRenderCommand(app);
  mjnav::cli::SetupBenchTrainCommand(app);
  mjnav::cli::SetupBenchEnvCommand(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mjnav: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
