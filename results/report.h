#pragma once
// One Markdown page that gathers the tables, curves and trajectory maps of several `mjnav
// bench` folders (mjnav report); pictures are linked relative to the page, so the page and
// the folders can be moved together and opened in any Markdown viewer.

#include <filesystem>
#include <string>
#include <vector>

namespace mjnav::results {

/// The page for `bench_dirs` (in the paper's order, PaperOrder), to be written at `page`.
/// Fails naming a folder that has no table.md (not written by mjnav bench).
std::string BuildReport(const std::vector<std::filesystem::path>& bench_dirs, const std::filesystem::path& page);

}  // namespace mjnav::results
