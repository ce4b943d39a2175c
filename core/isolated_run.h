#pragma once
// Running a piece of work in a child process, so that a library crashing or hanging on a
// malformed input (assimp on a truncated IFC file) becomes one clear error instead of taking
// mjnav down without a word.

#include <cstddef>
#include <functional>
#include <string>

namespace mjnav {

/// Runs `work` in a forked copy of this process, with at most `seconds` of wall time and, when
/// `memory_bytes` > 0, that much address space (not applied under AddressSanitizer, whose
/// shadow memory needs more). Returns "" when `work` returned 0, else what happened, for a
/// message: "crashed (signal SIGSEGV)", "did not finish within 300 s", "ran out of memory",
/// "failed (exit status 3)". The child's output is discarded (under AddressSanitizer a crash is
/// its report and exit status 1, so "failed" stands for it there).
std::string RunIsolated(const std::function<int()>& work, double seconds, size_t memory_bytes = 0);

}  // namespace mjnav
