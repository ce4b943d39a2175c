// A training run's folder (agent/common/run_folder.h), shared by NeoNav's trainer and the
// actor-critic one: what a fresh run drops, which log rows a resumed run keeps.

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "agent/common/run_folder.h"

using namespace mjnav;
using namespace mjnav::agent;
namespace fs = std::filesystem;

namespace {

/// A fresh, empty folder for one test.
fs::path Scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("mjnav_run_folder_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void Write(const fs::path& file, const std::string& text) { std::ofstream(file, std::ios::binary) << text; }

std::string Read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const char* kHeader = "stage,epoch,loss\n";
// Stage 1 epochs 1-2, stage 2 epochs 1-2, then a row a kill cut short (no newline).
const char* kRows = "1,1,0.9\n1,2,0.8\n2,1,0.7\n2,2,0.6\n2,3,0.5";

}  // namespace

TEST_CASE("a fresh run drops the earlier checkpoint, best.pt and log rows") {
  RunFolder run(Scratch("fresh") / "run", kHeader);
  fs::create_directories(run.dir());
  Write(run.checkpoint(), "old");
  Write(run.best(), "old");
  Write(run.dir() / RunFolder::kLog, std::string(kHeader) + kRows);
  run.Start(/*resume=*/false, /*resumed=*/false, 1, 0);
  CHECK_FALSE(fs::exists(run.checkpoint()));
  CHECK_FALSE(fs::exists(run.best()));
  CHECK(Read(run.dir() / RunFolder::kLog) == kHeader);
}

TEST_CASE("a resumed run keeps the log rows its checkpoint holds, and its checkpoint and best.pt") {
  RunFolder run(Scratch("resume"), kHeader);
  Write(run.checkpoint(), "ckpt");
  Write(run.best(), "best");
  SECTION("after stage 2 epoch 1: the rows up to it, not the later one nor the cut row") {
    Write(run.dir() / RunFolder::kLog, std::string(kHeader) + kRows);
    run.Start(true, true, 2, 1);
    CHECK(Read(run.dir() / RunFolder::kLog) == std::string(kHeader) + "1,1,0.9\n1,2,0.8\n2,1,0.7\n");
    CHECK(Read(run.checkpoint()) == "ckpt");
    CHECK(Read(run.best()) == "best");
  }
  SECTION("a row that is not a row (damaged) goes") {
    Write(run.dir() / RunFolder::kLog, std::string(kHeader) + "1,1,0.9\ngarbage\n1,x,3\n");
    run.Start(true, true, 2, 2);
    CHECK(Read(run.dir() / RunFolder::kLog) == std::string(kHeader) + "1,1,0.9\n");
  }
  SECTION("updates past 2^31 compare as numbers (the actor-critic loop's)") {
    Write(run.dir() / RunFolder::kLog, std::string(kHeader) + "2,3000000000,1\n2,3000000001,1\n");
    run.Start(true, true, 2, 3000000000LL);
    CHECK(Read(run.dir() / RunFolder::kLog) == std::string(kHeader) + "2,3000000000,1\n");
  }
  // Appending goes on after the kept rows.
  run.log().Append("3,1,0.1\n");
  run.log().Flush();
  CHECK(Read(run.dir() / RunFolder::kLog).size() > std::string(kHeader).size());
}

TEST_CASE("resuming without a checkpoint keeps no log row and drops best.pt") {
  RunFolder run(Scratch("nothing"), kHeader);
  Write(run.best(), "best of a run whose checkpoint is gone");
  Write(run.dir() / RunFolder::kLog, std::string(kHeader) + kRows);
  run.Start(true, false, 1, 0);
  CHECK_FALSE(fs::exists(run.best()));
  CHECK(Read(run.dir() / RunFolder::kLog) == kHeader);
  run.WriteRunJson({{"stage", 1}});
  CHECK(Read(run.dir() / RunFolder::kRunJson).find("\"stage\"") != std::string::npos);
}
