// RunIsolated: a crash, a hang or a failure of the work becomes a description, never our death.

#include <catch2/catch.hpp>

#include <cstdlib>
#include <new>
#include <thread>

#include "core/isolated_run.h"

using namespace mjnav;

TEST_CASE("isolated run: the child's end is reported, this process goes on") {
  CHECK(RunIsolated([] { return 0; }, 10).empty());
  CHECK(RunIsolated([] { return 3; }, 10) == "failed (exit status 3)");
  CHECK(RunIsolated(
            [] {
              std::abort();
              return 0;
            },
            10) == "crashed (signal SIGABRT)");
  CHECK(RunIsolated(
            [] {
              std::this_thread::sleep_for(std::chrono::seconds(30));
              return 0;
            },
            0.3) == "did not finish within 0.3 s");
  CHECK(RunIsolated([]() -> int { throw std::bad_alloc(); }, 10) == "ran out of memory");
}
