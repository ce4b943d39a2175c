#include "core/json_io.h"

#include <catch2/catch.hpp>

#include <filesystem>

#include "core/atomic_file.h"
#include "core/error.h"

using namespace mjnav;

TEST_CASE("JsonField names the file and the field in every error", "[core]") {
  Json j = Json::parse(R"({"objects": [{"size": [1, -2, 3], "extra": 1}], "name": 5})");
  JsonField root(j, "scene.json");
  REQUIRE_THROWS_WITH(root["objects"][0]["size"][1].PositiveNumber(),
                      "scene.json: objects[0].size[1]: must be positive, got -2");
  REQUIRE_THROWS_WITH(root["objects"][0].AllowOnly({"size"}),
                      "scene.json: objects[0].extra: unknown field");
  REQUIRE_THROWS_WITH(root["name"].String(), "scene.json: name: must be a string");
  REQUIRE_THROWS_WITH(root["rooms"], "scene.json: rooms: missing");
  REQUIRE_THROWS_WITH(root["objects"][3], "scene.json: objects[3]: missing");
  CHECK(root["objects"][0]["size"][2].Number() == 3);
}

TEST_CASE("a file that is not JSON is reported with its name", "[core]") {
  auto path = std::filesystem::temp_directory_path() / "mjnav_bad.json";
  WriteFileAtomic(path, "{\"a\": ");
  REQUIRE_THROWS_WITH(ReadJsonFile(path), Catch::StartsWith(path.string() + ": not valid JSON"));
  REQUIRE_THROWS_WITH(ReadJsonFile("/nonexistent/x.json"), Catch::StartsWith("/nonexistent/x.json: cannot open"));
  std::filesystem::remove(path);
}

TEST_CASE("JSON is written with sorted keys, the same value giving the same bytes", "[core]") {
  auto a = std::filesystem::temp_directory_path() / "mjnav_a.json";
  Json j;
  j["zeta"] = 1;
  j["alpha"] = {1.5, 2.25};
  WriteJsonFile(a, j);
  std::string text = ReadFile(a);
  CHECK(text.find("alpha") < text.find("zeta"));
  CHECK(ReadJsonFile(a) == j);
  std::filesystem::remove(a);
}
