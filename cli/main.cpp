// The mjnav executable: wires the subcommands and turns errors into one line and exit 1.

#include <malloc.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <new>
#include <string>

#include <mujoco/mujoco.h>

#include "cli/commands.h"
#include "cli/flag_suggestion.h"
#include "core/error.h"
#include "core/interrupt.h"
#include "core/text_sinks.h"

namespace {

// MuJoCo's default handler exits the process; throw instead, so main reports it.
void ThrowMujocoError(const char* message) { throw mjnav::Error(std::string("MuJoCo: ") + message); }
void PrintMujocoWarning(const char* message) { std::fprintf(stderr, "MuJoCo warning: %s\n", message); }

// A message on one line of printable text: names in it (a study's, a folder's) may hold a
// newline or a terminal escape (PrintableText shows them as \n, \x1b); library texts (torch's
// backtraces) span many lines, of which the first says what failed.
std::string OneLine(const std::string& text, bool ours = false) {
  std::string line = mjnav::PrintableText(ours ? text : text.substr(0, text.find('\n')));
  return line.size() > 2000 ? line.substr(0, 2000) + "..." : line;
}

// Prints the error and exits 1 without the libraries' teardown: by then every output was
// closed or removed (destructors ran while the error unwound), and HDF5 1.10 crashes in its
// teardown closing a file a failed write left open (a full disk; dataset/h5_util.h).
[[noreturn]] void Fail(const std::string& message, bool ours = false) {
  std::fprintf(stderr, "mjnav: error: %s\n", OneLine(message, ours).c_str());
  std::fflush(nullptr);
  std::_Exit(1);
}

}  // namespace

int main(int argc, char** argv) {
  // LibTorch allocates and frees tensors of tens of MB at every training step (a paper-width
  // layer's gradients and temporaries). glibc maps each of those afresh, and the page faults cost
  // more than the arithmetic (TD-A3C at paper widths: 0.1 -> 1.9 updates/s, docs/PERFORMANCE.md).
  // Keep them on the heap, which keeps freed memory for the next step.
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mjnav::InstallInterruptCleanup();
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
  mjnav::cli::SetupScenesExportMeshCommand(*scenes);
  mjnav::cli::SetupRenderCommand(app);
  mjnav::cli::SetupDatasetCommand(app);
  mjnav::cli::SetupExportCommand(app);
  mjnav::cli::SetupSplitCommand(app);
  mjnav::cli::SetupTrainCommand(app);
  mjnav::cli::SetupNeoCommand(app);
  mjnav::cli::SetupBenchCommand(app);
  mjnav::cli::SetupProbeStopCommand(app);
  mjnav::cli::SetupExportTasksCommand(app);
  mjnav::cli::SetupReportCommand(app);
  mjnav::cli::SetupStudyCommand(app);
  mjnav::cli::SetupBenchScenesCommand(app);
  mjnav::cli::SetupBenchRenderCommand(app);
  mjnav::cli::SetupBenchTrainCommand(app);
  mjnav::cli::SetupBenchEnvCommand(app);
  mjnav::cli::SetupTorchScriptServeCommand(app);

  // Flag errors read like every other error: one line, "mjnav: error: ...".
  app.failure_message([](const CLI::App* top, const CLI::Error& e) {
    // The suggestion repeats the flag as given: one printable line too (a newline, an escape).
    return std::string("mjnav: error: ") + OneLine(e.what()) + OneLine(mjnav::cli::FlagSuggestion(*top, e), true) +
           " (see --help)\n";
  });

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const mjnav::Error& e) {
    Fail(e.what(), true);
  } catch (const std::bad_alloc&) {
    // The limits on what inputs claim (core/limits.h) should make this unreachable.
    Fail("out of memory");
  } catch (const std::exception& e) {
    // A library's exception that no reader turned into a message of ours: still one line.
    Fail(e.what());
  } catch (...) {
    // H5::Exception and other library types not derived from std::exception.
    Fail("a library failed with an unexpected error");
  }
  return 0;
}
