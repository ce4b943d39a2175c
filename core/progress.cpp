#include "core/progress.h"

#include <unistd.h>

#include <cstdio>

namespace mjnav {
namespace {

std::string FormatDuration(double seconds) {
  if (!(seconds >= 0) || seconds > 360000) return "--:--";
  int s = static_cast<int>(seconds + 0.5);
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%d:%02d:%02d", s / 3600, (s / 60) % 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%02d:%02d", s / 60, s % 60);
  return buf;
}

}  // namespace

ProgressBar::ProgressBar(std::string label, int64_t total, std::string unit, bool shown)
    : label_(std::move(label)), unit_(std::move(unit)), total_(total), shown_(shown) {
  tty_ = ::isatty(STDERR_FILENO) != 0;
  start_ = last_draw_ = std::chrono::steady_clock::now();
  Draw(false);
}

ProgressBar::~ProgressBar() {
  if (!finished_ && tty_ && shown_) std::fputc('\n', stderr);
}

void ProgressBar::Update(int64_t done) {
  done_ = done;
  auto now = std::chrono::steady_clock::now();
  double since = std::chrono::duration<double>(now - last_draw_).count();
  if (since >= (tty_ ? 0.2 : 10.0)) Draw(false);
}

void ProgressBar::Finish() {
  if (finished_) return;
  Draw(true);
  finished_ = true;
}

void ProgressBar::Draw(bool final_line) {
  if (!shown_) return;
  auto now = std::chrono::steady_clock::now();
  last_draw_ = now;
  double elapsed = std::chrono::duration<double>(now - start_).count();
  double rate = elapsed > 0 ? done_ / elapsed : 0.0;
  double left = rate > 0 ? (total_ - done_) / rate : -1.0;
  constexpr int kWidth = 24;
  int filled = total_ > 0 ? static_cast<int>(kWidth * done_ / total_) : 0;
  std::string bar(filled, '#');
  bar.resize(kWidth, '.');
  std::fprintf(stderr, "%s%s [%s] %lld/%lld %s  %.1f/s  %s %s%s%s%s", tty_ ? "\r" : "",
               label_.c_str(), bar.c_str(), static_cast<long long>(done_),
               static_cast<long long>(total_), unit_.c_str(), rate,
               final_line ? "took" : "left", FormatDuration(final_line ? elapsed : left).c_str(),
               note_.empty() ? "" : "  ", note_.c_str(), (tty_ && !final_line) ? "\033[K" : "\n");
  std::fflush(stderr);
}

}  // namespace mjnav
