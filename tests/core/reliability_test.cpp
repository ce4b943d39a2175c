// The shared checks behind docs/RELIABILITY.md: checked integers, JSON depth, path names,
// output folders and stale staging files.

#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_io.h"
#include "core/path_name.h"

using namespace mjnav;
namespace fs = std::filesystem;

TEST_CASE("JSON integers are range-checked before narrowing", "[core]") {
  Json j = Json::parse(R"({"a": 4294967299, "b": -1, "c": 1.5, "d": 7, "e": 18446744073709551615})");
  JsonField root(j, "f.json");
  REQUIRE_THROWS_WITH(root["a"].Int(), "f.json: a: must be an integer in [-2147483648, 2147483647], got 4294967299");
  REQUIRE_THROWS_WITH(root["b"].Int(0, 10), "f.json: b: must be an integer in [0, 10], got -1");
  REQUIRE_THROWS_WITH(root["c"].Int(), "f.json: c: must be an integer");
  REQUIRE_THROWS_WITH(root["b"].UInt64(), "f.json: b: must not be negative, got -1");
  CHECK(root["d"].Int(0, 10) == 7);
  CHECK(root["e"].UInt64() == 18446744073709551615ull);
  REQUIRE_THROWS_WITH(root["d"].NumberIn(0, 5), "f.json: d: must be in [0, 5], got 7");
}

TEST_CASE("JSON nested beyond the limit or with numbers beyond a double is refused", "[core]") {
  std::string deep(100000, '[');
  deep += std::string(100000, ']');
  REQUIRE_THROWS_WITH(ParseJson(deep, "deep.json"), "deep.json: nested deeper than 64 levels");
  REQUIRE_THROWS_WITH(ParseJson("[1e400]", "big.json"), "big.json: not valid JSON: a number is out of range");
  CHECK(ParseJson(std::string(64, '[') + std::string(64, ']'), "ok.json").is_array());
}

TEST_CASE("names from inputs must be plain file names", "[core]") {
  for (const char* bad : {"", ".", "..", "../x", "/abs", "a/b", "a\\b", "a\nb"})
    REQUIRE_THROWS_WITH(CheckFileName(bad, "d.h5: attribute 'scene'"),
                        Catch::StartsWith("d.h5: attribute 'scene': '") && Catch::Contains("is not a plain file name"));
  REQUIRE_THROWS_WITH(CheckFileName(std::string(300, 'x'), "w"), Catch::Contains("longer than 200 bytes"));
  CHECK_NOTHROW(CheckFileName("house_0000", "w"));
  CHECK(JoinFileName("out", "a.h5", "w") == fs::path("out/a.h5"));
}

TEST_CASE("a failed command removes the output folders it created, if empty", "[core]") {
  const fs::path root = fs::temp_directory_path() / "mjnav_output_dir_test";
  fs::remove_all(root);
  fs::create_directories(root);
  { OutputDir out(root / "a" / "b", "--out"); CHECK(fs::is_directory(root / "a" / "b")); }
  CHECK(!fs::exists(root / "a"));
  {
    OutputDir out(root / "a" / "b", "--out");
    out.Keep();
  }
  CHECK(fs::is_directory(root / "a" / "b"));
  CHECK(IsSameOrInside(root / "a" / "b", root / "a"));
  CHECK(IsSameOrInside(root / "a/", root / "a"));
  CHECK(!IsSameOrInside(root / "ab", root / "a"));
  fs::remove_all(root);
}

TEST_CASE("only staging files of processes that are gone are removed", "[core]") {
  const fs::path dir = fs::temp_directory_path() / "mjnav_stale_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path live = dir / ("a.h5.partial.tmp-" + std::to_string(getppid()));  // alive: our parent
  const fs::path dead = dir / "b.h5.partial.tmp-999999999";                        // beyond pid_max
  const fs::path mine = dir / ("c.h5.partial.tmp-" + std::to_string(getpid()));
  for (const auto& p : {live, dead, mine}) std::ofstream(p) << "x";
  CHECK(RemoveStaleStaging(dir) == 2);
  CHECK(fs::exists(live));
  CHECK(!fs::exists(dead));
  CHECK(!fs::exists(mine));
  fs::remove_all(dir);
}
