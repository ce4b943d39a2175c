#pragma once
// One self-contained HTML page of several `mjnav bench` folders (mjnav report --out X.html):
// no network, no framework, every picture inside it (SVG inline, PNG as data URIs), so it can
// be mailed or archived as one file and opened in any browser.
//
// Sections follow the paper: the datasets, then cross-target, cross-scene (stop on before stop
// off), path reversal and the semantic goals; each with how it was run (software version,
// command, seeds, split and dataset hashes, machine, wall time, from run_info.json), its
// tables, its curves and a few trajectory maps; then the training curves of every run.

#include <filesystem>
#include <string>
#include <vector>

namespace mjnav::results {

/// Fails naming a folder without results.json and table.html (not written by mjnav bench).
std::string BuildHtmlReport(const std::vector<std::filesystem::path>& bench_dirs);

/// The paper's order of a bench folder: by suite (cross-target, cross-scene, reversed,
/// semantic), stop on before stop off; unknown suites last.
int PaperOrder(const std::string& suite, bool stop);
/// PaperOrder of a bench folder, from its results.json (or run_info.json when results.json
/// was left out, as in results/reference); last when it has neither.
int PaperOrderOf(const std::filesystem::path& bench_dir);

}  // namespace mjnav::results
