#pragma once
// What every fuzz target shares (docs/RELIABILITY.md): an input is either read or refused with
// mjnav::Error. Any other exception (std::terminate), a crash, a sanitizer report, a timeout or
// a broken invariant of an accepted input is a finding.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "core/error.h"

namespace mjnav::fuzz {

inline std::string Text(const uint8_t* data, size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// Runs `read`; an mjnav::Error is a clean refusal, anything else escapes to the fuzzer.
template <class Read>
void ReadOrRefuse(Read&& read) {
  try {
    read();
  } catch (const mjnav::Error&) {
  }
}

/// Stops the fuzzer when an accepted input breaks `what`.
inline void Require(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "fuzz: invariant broken: %s\n", what);
  std::abort();
}

/// A fresh folder of this process under $TMPDIR (kept for the process's lifetime).
inline std::filesystem::path ScratchDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("mjnav-fuzz-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline void WriteBytes(const std::filesystem::path& file, const uint8_t* data, size_t size) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  Require(static_cast<bool>(out), "the scratch file could be written");
}

/// The corpus fixtures (tests/corpus/corpus.py), for targets whose input refers to datasets:
/// $MJNAV_FUZZ_FIXTURES, set by tests/fuzz/run_fuzzers.sh.
inline std::filesystem::path FixturesDir() {
  const char* dir = std::getenv("MJNAV_FUZZ_FIXTURES");
  if (!dir || !std::filesystem::is_directory(dir)) {
    std::fprintf(stderr, "fuzz: set MJNAV_FUZZ_FIXTURES to the corpus fixtures folder\n");
    std::exit(2);
  }
  return dir;
}

}  // namespace mjnav::fuzz
