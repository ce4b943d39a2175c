#include "scenes/java_properties.h"

#include <cstdint>
#include <vector>

namespace mjnav::scenes {
namespace {

void AppendUtf8(std::string& out, uint32_t cp) {
  if (cp >= 0xD800 && cp <= 0xDFFF) cp = 0xFFFD;  // a lone surrogate is no character
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

int HexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// The code unit of a \uXXXX escape starting at s[k] (the 'u'), advancing k past its digits.
uint32_t CodeUnit(const std::string& s, size_t& k) {
  uint32_t unit = 0;
  int digits = 0;
  while (digits < 4 && k + 1 < s.size() && HexValue(s[k + 1]) >= 0) {
    unit = unit * 16 + HexValue(s[++k]);
    ++digits;
  }
  return unit;
}

// Joins continued lines into logical lines (escapes still in place).
std::vector<std::string> LogicalLines(const std::string& bytes) {
  std::vector<std::string> lines;
  std::string current;
  bool continuing = false;
  size_t pos = 0;
  while (pos <= bytes.size()) {
    size_t end = bytes.find_first_of("\r\n", pos);
    if (end == std::string::npos) end = bytes.size();
    std::string line = bytes.substr(pos, end - pos);
    pos = end + 1;
    if (end < bytes.size() && bytes[end] == '\r' && pos < bytes.size() && bytes[pos] == '\n') ++pos;
    size_t first = line.find_first_not_of(" \t\f");
    line = first == std::string::npos ? "" : line.substr(first);
    if (!continuing && (line.empty() || line[0] == '#' || line[0] == '!')) {
      if (end >= bytes.size()) break;
      continue;
    }
    size_t backslashes = 0;
    while (backslashes < line.size() && line[line.size() - 1 - backslashes] == '\\') ++backslashes;
    bool continues = backslashes % 2 == 1;
    if (continues) line.pop_back();
    current += line;
    continuing = continues;
    if (!continuing) {
      lines.push_back(std::move(current));
      current.clear();
    }
    if (end >= bytes.size()) break;
  }
  if (!current.empty()) lines.push_back(std::move(current));
  return lines;
}

// Decodes escapes of one key or value; bytes >= 0x80 are ISO-8859-1.
std::string Unescape(const std::string& s) {
  std::string out;
  for (size_t k = 0; k < s.size(); ++k) {
    unsigned char c = static_cast<unsigned char>(s[k]);
    if (c != '\\' || k + 1 == s.size()) {
      AppendUtf8(out, c);
      continue;
    }
    char e = s[++k];
    switch (e) {
      case 't': out += '\t'; break;
      case 'n': out += '\n'; break;
      case 'r': out += '\r'; break;
      case 'f': out += '\f'; break;
      case 'u': {
        // Java strings are UTF-16: a high surrogate and a low one make one character.
        uint32_t cp = CodeUnit(s, k);
        if (cp >= 0xD800 && cp <= 0xDBFF && k + 2 < s.size() && s[k + 1] == '\\' && s[k + 2] == 'u') {
          size_t next = k + 2;
          const uint32_t low = CodeUnit(s, next);
          if (low >= 0xDC00 && low <= 0xDFFF) {
            cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
            k = next;
          }
        }
        AppendUtf8(out, cp);
        break;
      }
      default: AppendUtf8(out, static_cast<unsigned char>(e));
    }
  }
  return out;
}

}  // namespace

std::map<std::string, std::string> ParseJavaProperties(const std::string& bytes) {
  std::map<std::string, std::string> props;
  for (const std::string& line : LogicalLines(bytes)) {
    size_t k = 0;
    while (k < line.size()) {
      char c = line[k];
      if (c == '\\') {
        k += 2;
        continue;
      }
      if (c == '=' || c == ':' || c == ' ' || c == '\t' || c == '\f') break;
      ++k;
    }
    std::string key = line.substr(0, std::min(k, line.size()));
    size_t v = k;
    while (v < line.size() && (line[v] == ' ' || line[v] == '\t' || line[v] == '\f')) ++v;
    if (v < line.size() && (line[v] == '=' || line[v] == ':')) ++v;
    while (v < line.size() && (line[v] == ' ' || line[v] == '\t' || line[v] == '\f')) ++v;
    props[Unescape(key)] = Unescape(line.substr(std::min(v, line.size())));
  }
  return props;
}

}  // namespace mjnav::scenes
