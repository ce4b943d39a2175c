#pragma once
// A progress bar for long work: items done, rate, time left. Writes to stderr, redrawn in
// place on a terminal and as occasional plain lines otherwise (logs, CI).

#include <chrono>
#include <cstdint>
#include <string>

namespace mjnav {

/// Seconds since `start` on the steady clock (for timings printed by benchmarks and logs).
inline double SecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

class ProgressBar {
 public:
  /// `shown` false draws nothing (the ranks of a data-parallel group other than rank 0).
  ProgressBar(std::string label, int64_t total, std::string unit = "items", bool shown = true);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  /// Sets the number of items done; redraws at most a few times a second.
  void Update(int64_t done);
  void Add(int64_t n = 1) { Update(done_ + n); }
  /// Extra text shown after the rate, e.g. the current loss terms.
  void SetNote(std::string note) { note_ = std::move(note); }
  /// Draws the final state and ends the line.
  void Finish();

 private:
  void Draw(bool final_line);

  std::string label_;
  std::string unit_;
  std::string note_;
  int64_t total_ = 0;
  int64_t done_ = 0;
  bool tty_ = false;
  bool finished_ = false;
  bool shown_ = true;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace mjnav
