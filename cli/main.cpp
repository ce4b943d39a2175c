// The mjnav executable: wires the subcommands and turns errors into one line and exit 1.

#include <cstdio>
#include <exception>
#include <new>
#include <string>

#include <mujoco/mujoco.h>

#include "cli/commands.h"
#include "core/error.h"

namespace {

// MuJoCo's default handler exits the process; throw instead, so main reports it.
void ThrowMujocoError(const char* message) { throw mjnav::Error(std::string("MuJoCo: ") + message); }
void PrintMujocoWarning(const char* message) { std::fprintf(stderr, "MuJoCo warning: %s\n", message); }

// A message on one line: library texts (torch's backtraces) can span many.
std::string OneLine(const std::string& text) {
  std::string line = text.substr(0, text.find('\n'));
  return line.size() > 2000 ? line.substr(0, 2000) + "..." : line;
}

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

  // Flag errors read like every other error: one line, "mjnav: error: ...".
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return std::string("mjnav: error: ") + OneLine(e.what()) + " (see --help)\n";
  });

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const mjnav::Error& e) {
    std::fprintf(stderr, "mjnav: error: %s\n", OneLine(e.what()).c_str());
    return 1;
  } catch (const std::bad_alloc&) {
    // The limits on what inputs claim (core/limits.h) should make this unreachable.
    std::fprintf(stderr, "mjnav: error: out of memory\n");
    return 1;
  } catch (const std::exception& e) {
    // A library's exception that no reader turned into a message of ours: still one line.
    std::fprintf(stderr, "mjnav: error: %s\n", OneLine(e.what()).c_str());
    return 1;
  } catch (...) {
    // H5::Exception and other library types not derived from std::exception.
    std::fprintf(stderr, "mjnav: error: a library failed with an unexpected error\n");
    return 1;
  }
  return 0;
}
