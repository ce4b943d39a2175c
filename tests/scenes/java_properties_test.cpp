#include "scenes/java_properties.h"

#include <catch2/catch.hpp>

using mjnav::scenes::ParseJavaProperties;

TEST_CASE("Java properties: separators, comments, escapes, continuations, Latin-1", "[scenes]") {
  std::string text =
      "# comment\n! also a comment\nname#1=Washbasin\nwidth#1 : 71.9\nkey\\ with\\ spaces value\n"
      "multi=first \\\n    second\nunicode=Bill 50\\u20ac\nlatin=\xA9 eTeks\r\nempty=\n";
  auto p = ParseJavaProperties(text);
  CHECK(p.at("name#1") == "Washbasin");
  CHECK(p.at("width#1") == "71.9");
  CHECK(p.at("key with spaces") == "value");
  CHECK(p.at("multi") == "first second");
  CHECK(p.at("unicode") == "Bill 50\xE2\x82\xAC");
  CHECK(p.at("latin") == "\xC2\xA9 eTeks");
  CHECK(p.at("empty").empty());
  CHECK(p.count("# comment") == 0);
}
