#include "core/shell_words.h"

#include <cstring>
#include <sstream>

#include "core/error.h"
#include "core/text_sinks.h"

namespace mjnav {

std::string ShellQuote(const std::string& word) {
  // No shell word (no argv element) can hold a NUL: the shell would cut it there.
  MJNAV_CHECK(word.find('\0') == std::string::npos,
              "'" << PrintableText(word) << "' holds a NUL character and cannot be a shell word");
  const char* safe = "@%+=:,./_-";
  bool plain = !word.empty();
  for (char c : word)
    plain = plain && ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      (c != '\0' && std::strchr(safe, c) != nullptr));
  if (plain) return word;
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string ShellCommand(const std::vector<std::string>& words) {
  std::string line;
  for (const std::string& w : words) line += (line.empty() ? "" : " ") + ShellQuote(w);
  return line;
}

std::vector<std::string> SplitWords(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

}  // namespace mjnav
