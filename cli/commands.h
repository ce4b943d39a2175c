#pragma once
// One Setup function per subcommand file; main() only wires them.

#include <CLI/CLI.hpp>

namespace mjnav::cli {

void SetupCatalogCommand(CLI::App& app);
void SetupScenesGenerateCommand(CLI::App& scenes);
void SetupScenesImportCommand(CLI::App& scenes);
void SetupScenesInfoCommand(CLI::App& scenes);
void SetupScenesMapCommand(CLI::App& scenes);
void SetupScenesExportMeshCommand(CLI::App& scenes);
void SetupBenchScenesCommand(CLI::App& app);
void SetupRenderCommand(CLI::App& app);
void SetupDatasetCommand(CLI::App& app);
void SetupExportCommand(CLI::App& app);
void SetupSplitCommand(CLI::App& app);
void SetupTrainCommand(CLI::App& app);
void SetupBenchTrainCommand(CLI::App& app);
void SetupReportCommand(CLI::App& app);
void SetupNeoCommand(CLI::App& app);
void SetupBenchCommand(CLI::App& app);
void SetupBenchMergeCommand(CLI::App& bench);
void SetupBenchEnvCommand(CLI::App& app);
void SetupExportTasksCommand(CLI::App& app);
void SetupScenesImportAvdCommand(CLI::App& scenes);
void SetupBenchRenderCommand(CLI::App& app);
void SetupStudyCommand(CLI::App& app);
void SetupTorchScriptServeCommand(CLI::App& app);
void SetupProbeStopCommand(CLI::App& app);

}  // namespace mjnav::cli
