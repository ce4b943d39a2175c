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

TEST_CASE("Java properties: UTF-16 surrogate pairs become one character, lone ones U+FFFD", "[scenes]") {
  // Sweet Home 3D writes characters beyond U+FFFF as two \u escapes; a name goes into scene.json,
  // which must be valid UTF-8.
  auto p = ParseJavaProperties("pair=sofa \\uD83D\\uDECB\nlone=a\\uD83Db\nlow=\\uDC00\n");
  CHECK(p.at("pair") == "sofa \xF0\x9F\x9B\x8B");
  CHECK(p.at("lone") == "a\xEF\xBF\xBD" "b");
  CHECK(p.at("low") == "\xEF\xBF\xBD");
}
