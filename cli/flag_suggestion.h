#pragma once
// "did you mean --success-angle?" for a mistyped flag: the nearest option name, by edit
// distance, of the subcommand that was given it.

#include <string>

#include <CLI/CLI.hpp>

namespace mjnav::cli {

/// For a parse error of `app` (the top-level App) where flags were given that it does not know:
/// " (--y: did you mean --x?)" for the first such flag with a near option name in the deepest
/// subcommand that was given (or its parents), "" when none is near.
std::string FlagSuggestion(const CLI::App& app, const CLI::Error& error);

/// Levenshtein distance (insertions, deletions, substitutions), for tests.
size_t EditDistance(const std::string& a, const std::string& b);

}  // namespace mjnav::cli
