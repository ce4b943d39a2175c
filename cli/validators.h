#pragma once
// Flag checks shared by the subcommands, stricter than CLI11's own: CLI::Range lets "nan"
// through (every comparison with NaN is false) and an unsigned option takes "-1" as 2^64 - 1.

#include <CLI/CLI.hpp>

namespace mjnav::cli {

/// A real number in [min, max]; NaN and infinities are refused.
CLI::Validator FiniteRange(double min, double max);
/// A finite real number > 0.
CLI::Validator FinitePositive();
/// A seed: a decimal integer in [0, 2^64 - 1], no sign.
CLI::Validator SeedNumber();

/// --force: `what` names what it replaces ("an earlier bench in --out").
CLI::Option* AddForceFlag(CLI::App& cmd, bool& force, const std::string& what);

/// The command line that gives what `cmd` was given: "mjnav bench --data d --agent random ...",
/// each option as parsed (positionals first), for the records a run keeps of itself.
std::string CommandLineOf(const CLI::App& cmd);

}  // namespace mjnav::cli
