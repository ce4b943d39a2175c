#include "core/shard.h"

#include <catch2/catch.hpp>

#include "core/error.h"

using namespace mjnav;

namespace {

std::string ErrorOf(const std::string& text, const Environment& env = {}) {
  try {
    ResolveShard(text, env);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("shard I/N takes the positions I modulo N", "[core]") {
  const Shard s = ParseShard("1/3");
  CHECK(s.index == 1);
  CHECK(s.count == 3);
  CHECK(s.source == "--shard");
  CHECK(!s.Mine(0));
  CHECK(s.Mine(1));
  CHECK(s.Mine(4));
  CHECK(s.ToString() == "1/3");
  // Every position belongs to exactly one shard.
  for (long long k = 0; k < 20; ++k) {
    int owners = 0;
    for (int i = 0; i < 3; ++i) owners += ParseShard(std::to_string(i) + "/3").Mine(k);
    CHECK(owners == 1);
  }
  CHECK(ResolveShard("", {}).Whole());
  CHECK(s.Positions(8) == std::vector<size_t>{1, 4, 7});
  CHECK(s.Positions(1).empty());
  CHECK(ParseShard("0/1").Positions(3) == std::vector<size_t>{0, 1, 2});
}

TEST_CASE("bad --shard values are refused naming the flag", "[core]") {
  CHECK_THAT(ErrorOf("2/2"), Catch::Contains("--shard 2/2") && Catch::Contains("the last of 2 is 1"));
  CHECK_THAT(ErrorOf("0/0"), Catch::Contains("--shard 0/0") && Catch::Contains("N = 0"));
  CHECK_THAT(ErrorOf("-1/2"), Catch::Contains("--shard -1/2"));
  CHECK_THAT(ErrorOf("a/b"), Catch::Contains("expected I/N"));
  CHECK_THAT(ErrorOf("1/2x"), Catch::Contains("expected I/N"));
  CHECK_THAT(ErrorOf("1"), Catch::Contains("expected I/N"));
}

TEST_CASE("a Slurm array task takes its place in the array as its shard", "[core]") {
  // sbatch --array=0-3: task 2 is shard 2/4.
  Shard s = ResolveShard("", {{"SLURM_ARRAY_TASK_ID", "2"}, {"SLURM_ARRAY_TASK_MIN", "0"},
                              {"SLURM_ARRAY_TASK_MAX", "3"}, {"SLURM_ARRAY_TASK_COUNT", "4"}});
  CHECK(s.ToString() == "2/4");
  CHECK(s.source == "SLURM_ARRAY_TASK_ID");
  // --array=5-8: ids start at 5.
  s = ResolveShard("", {{"SLURM_ARRAY_TASK_ID", "5"}, {"SLURM_ARRAY_TASK_MIN", "5"}, {"SLURM_ARRAY_TASK_MAX", "8"}});
  CHECK(s.ToString() == "0/4");
  // --array=0-6:2 is four tasks 0, 2, 4, 6.
  s = ResolveShard("", {{"SLURM_ARRAY_TASK_ID", "6"}, {"SLURM_ARRAY_TASK_MIN", "0"}, {"SLURM_ARRAY_TASK_MAX", "6"},
                        {"SLURM_ARRAY_TASK_STEP", "2"}, {"SLURM_ARRAY_TASK_COUNT", "4"}});
  CHECK(s.ToString() == "3/4");
  // The flag wins over the environment.
  s = ResolveShard("1/2", {{"SLURM_ARRAY_TASK_ID", "0"}, {"SLURM_ARRAY_TASK_MIN", "0"}, {"SLURM_ARRAY_TASK_MAX", "3"}});
  CHECK(s.ToString() == "1/2");
  CHECK(s.source == "--shard");
}

TEST_CASE("Slurm arrays without a place for their tasks are refused", "[core]") {
  // --array=1,4,9: three tasks whose ids have gaps.
  CHECK_THAT(ErrorOf("", {{"SLURM_ARRAY_TASK_ID", "4"}, {"SLURM_ARRAY_TASK_MIN", "1"}, {"SLURM_ARRAY_TASK_MAX", "9"},
                          {"SLURM_ARRAY_TASK_COUNT", "3"}}),
             Catch::Contains("SLURM_ARRAY_TASK_COUNT=3") && Catch::Contains("gaps"));
  CHECK_THAT(ErrorOf("", {{"SLURM_ARRAY_TASK_ID", "x"}, {"SLURM_ARRAY_TASK_MIN", "0"}, {"SLURM_ARRAY_TASK_MAX", "3"}}),
             Catch::Contains("SLURM_ARRAY_TASK_ID=x"));
  CHECK_THAT(ErrorOf("", {{"SLURM_ARRAY_TASK_ID", "2"}}), Catch::Contains("give --shard I/N"));
  CHECK_THAT(ErrorOf("", {{"SLURM_ARRAY_TASK_ID", "9"}, {"SLURM_ARRAY_TASK_MIN", "0"}, {"SLURM_ARRAY_TASK_MAX", "3"}}),
             Catch::Contains("above SLURM_ARRAY_TASK_MAX=3"));
  CHECK_THAT(ErrorOf("", {{"SLURM_ARRAY_TASK_ID", "1"}, {"SLURM_ARRAY_TASK_MIN", "0"}, {"SLURM_ARRAY_TASK_MAX", "4"},
                          {"SLURM_ARRAY_TASK_STEP", "2"}}),
             Catch::Contains("not on the array's range"));
}
