#pragma once
// A regular expression the user gives (`scenes import --exclude`, the rules of `--objects`),
// matched with RE2: time linear in the text and memory bounded whatever the pattern, so a
// pattern such as (a+)+$ cannot make an import run forever as it does in std::regex. RE2's
// syntax is ECMAScript's without back-references and look-around (docs/RELIABILITY.md).

#include <memory>
#include <string>

namespace re2 {
class RE2;
}

namespace mjnav::scenes {

/// Longest pattern accepted, bytes.
constexpr size_t kMaxPatternBytes = 1000;

class UserPattern {
 public:
  UserPattern() = default;
  /// Compiles `pattern`, case-insensitive; a syntax error or a pattern over kMaxPatternBytes
  /// fails ("WHAT: not a regular expression (RE2 syntax): missing ): (a+").
  UserPattern(const std::string& pattern, const std::string& what);

  /// Whether the pattern matches anywhere in `text` (false for an empty pattern object).
  bool Search(const std::string& text) const;
  const std::string& text() const { return text_; }

 private:
  std::string text_;
  std::shared_ptr<const re2::RE2> re_;
};

}  // namespace mjnav::scenes
