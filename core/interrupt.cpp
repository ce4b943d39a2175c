#include "core/interrupt.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cerrno>
#include <cstring>

namespace mjnav {

namespace {

constexpr int kSlots = 64;
constexpr size_t kPathMax = 4096;

enum SlotState : int { kFree = 0, kFilling = 1, kReady = 2, kReadyIfEmpty = 3 };

struct Slot {
  std::atomic<int> state{kFree};
  char path[kPathMax];
};

Slot g_slots[kSlots];
// The note: two buffers, the one in use named by an index, so the handler never reads one
// that is being written.
char g_notes[2][1024];
std::atomic<int> g_note{0};

void WriteAll(const char* text) {
  size_t left = std::strlen(text);
  while (left > 0) {
    const ssize_t n = ::write(STDERR_FILENO, text, left);
    if (n <= 0) return;
    text += n;
    left -= size_t(n);
  }
}

/// Removes a folder and what it holds with system calls only (no allocation): an opened
/// descriptor, getdents64, unlinkat. Depth-limited; links are removed, never followed.
void RemoveTree(int parent, const char* name, int depth) {
  if (::unlinkat(parent, name, 0) == 0 || errno != EISDIR || depth > 16) return;
  const int fd = ::openat(parent, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return;
  alignas(8) char buffer[4096];
  for (;;) {
    const long n = ::syscall(SYS_getdents64, fd, buffer, sizeof buffer);
    if (n <= 0) break;
    for (long at = 0; at < n;) {
      struct Entry {
        uint64_t ino;
        int64_t off;
        unsigned short reclen;
        unsigned char type;
        char name[1];
      };
      const Entry* e = reinterpret_cast<const Entry*>(buffer + at);
      at += e->reclen;
      if (std::strcmp(e->name, ".") == 0 || std::strcmp(e->name, "..") == 0) continue;
      RemoveTree(fd, e->name, depth + 1);
    }
  }
  ::close(fd);
  ::unlinkat(parent, name, AT_REMOVEDIR);
}

void OnSignal(int signal) {
  static volatile sig_atomic_t handling = 0;
  if (handling) _exit(128 + signal);
  handling = 1;
  for (Slot& s : g_slots)
    if (s.state.load() == kReady) RemoveTree(AT_FDCWD, s.path, 0);
  // Empty output folders, deepest first (a few passes: their slots are in no set order).
  for (int pass = 0; pass < 4; ++pass)
    for (int k = kSlots - 1; k >= 0; --k)
      if (g_slots[k].state.load() == kReadyIfEmpty) ::rmdir(g_slots[k].path);
  WriteAll(signal == SIGINT ? "\nmjnav: interrupted (SIGINT): " : "\nmjnav: stopped (SIGTERM): ");
  const char* note = g_notes[g_note.load()];
  WriteAll(*note ? note : "nothing it was writing is left half-written");
  WriteAll("\n");
  _exit(128 + signal);
}

}  // namespace

void InstallInterruptCleanup() {
  struct sigaction action {};
  action.sa_handler = OnSignal;
  sigemptyset(&action.sa_mask);
  sigaddset(&action.sa_mask, SIGINT);
  sigaddset(&action.sa_mask, SIGTERM);
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);
}

TemporaryRegistration::TemporaryRegistration(const std::filesystem::path& path, bool only_if_empty) {
  std::error_code ec;
  const std::string absolute = std::filesystem::absolute(path, ec).string();
  if (ec || absolute.size() >= kPathMax) return;
  for (int k = 0; k < kSlots; ++k) {
    int expected = kFree;
    if (!g_slots[k].state.compare_exchange_strong(expected, kFilling)) continue;
    std::memcpy(g_slots[k].path, absolute.c_str(), absolute.size() + 1);
    g_slots[k].state.store(only_if_empty ? kReadyIfEmpty : kReady);
    slot_ = k;
    return;
  }
}

TemporaryRegistration::~TemporaryRegistration() {
  if (slot_ >= 0) g_slots[slot_].state.store(kFree);
}

void SetInterruptNote(const std::string& note) {
  const int next = 1 - g_note.load();
  const size_t n = std::min(note.size(), sizeof g_notes[next] - 1);
  std::memcpy(g_notes[next], note.data(), n);
  g_notes[next][n] = '\0';
  g_note.store(next);
}

}  // namespace mjnav
