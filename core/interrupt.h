#pragma once
// Ctrl-C (SIGINT) and SIGTERM during a long job: this process's temporary files and staging
// folders are removed, one line says what is complete and how to go on, and the process exits
// 130 (SIGINT) or 143 (SIGTERM). Everything in the handler is async-signal-safe: the paths and
// the line are kept in fixed buffers, set before the signal can come.

#include <filesystem>
#include <string>

namespace mjnav {

/// Installs the handlers (mjnav's main does, once).
void InstallInterruptCleanup();

/// A temporary file or staging folder this process is writing, removed on an interrupt until
/// the handle is destroyed (after the rename into place, or the removal on failure). At most
/// 64 at a time are tracked; past that, a path is left to `--resume`'s RemoveStaleStaging.
class TemporaryRegistration {
 public:
  /// `only_if_empty`: a folder the job created for its output, removed only when nothing is in
  /// it (after the temporary files are gone), as a failed command leaves it.
  explicit TemporaryRegistration(const std::filesystem::path& path, bool only_if_empty = false);
  ~TemporaryRegistration();
  TemporaryRegistration(const TemporaryRegistration&) = delete;
  TemporaryRegistration& operator=(const TemporaryRegistration&) = delete;

 private:
  int slot_ = -1;
};

/// What the interrupt line says after "mjnav: interrupted (SIGINT): ", e.g. "2 of 5 datasets are
/// complete in data/; run the same command with --resume to render the rest" (at most 1 KiB).
/// Empty: "nothing it wrote is left half-written".
void SetInterruptNote(const std::string& note);

}  // namespace mjnav
