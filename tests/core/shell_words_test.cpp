// Shell words: what a POSIX shell reads back as the same word.

#include <catch2/catch.hpp>

#include "core/shell_words.h"

using namespace mjnav;

TEST_CASE("shell words: plain words stay, others are single-quoted so the shell reads them back") {
  CHECK(ShellQuote("--out=/tmp/a_b-c.d:1,2@x%+") == "--out=/tmp/a_b-c.d:1,2@x%+");
  CHECK(ShellQuote("") == "''");
  CHECK(ShellQuote("a b") == "'a b'");
  CHECK(ShellQuote("$HOME") == "'$HOME'");
  CHECK(ShellQuote("it's") == "'it'\\''s'");
  CHECK(ShellCommand({"mjnav", "study", "my study.json"}) == "mjnav study 'my study.json'");
  CHECK(SplitWords("  --partition=cpu\t--time 1:00:00 \n") ==
        std::vector<std::string>{"--partition=cpu", "--time", "1:00:00"});
  CHECK(SplitWords("").empty());
}
