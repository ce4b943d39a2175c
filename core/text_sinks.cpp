#include "core/text_sinks.h"

#include <cstdint>
#include <cstdio>
#include <cstring>

#include "core/error.h"

namespace mjnav {

namespace {

/// The length of the UTF-8 sequence at text[i] and its code point, or 0 when the bytes there
/// are not one (overlong forms, surrogates and values past U+10FFFF are not UTF-8).
size_t DecodeUtf8(const std::string& text, size_t i, uint32_t& code) {
  const auto byte = [&](size_t k) { return uint8_t(text[k]); };
  const uint8_t b = byte(i);
  size_t n = 0;
  if (b < 0x80) {
    code = b;
    return 1;
  }
  if (b >= 0xc2 && b <= 0xdf) n = 2, code = b & 0x1f;
  else if (b >= 0xe0 && b <= 0xef) n = 3, code = b & 0x0f;
  else if (b >= 0xf0 && b <= 0xf4) n = 4, code = b & 0x07;
  else return 0;
  if (i + n > text.size()) return 0;
  for (size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xc0) != 0x80) return 0;
    code = (code << 6) | (byte(i + k) & 0x3f);
  }
  const uint32_t smallest[] = {0, 0, 0x80, 0x800, 0x10000};
  if (code < smallest[n] || code > 0x10ffff || (code >= 0xd800 && code <= 0xdfff)) return 0;
  return n;
}

/// Code points shown as \uXXXX: C1 controls, line and paragraph separators, and the
/// bidirectional overrides and isolates that reorder how a terminal or an editor shows text.
bool EscapedCodePoint(uint32_t c) {
  return (c >= 0x80 && c <= 0x9f) || c == 0x2028 || c == 0x2029 || (c >= 0x202a && c <= 0x202e) ||
         (c >= 0x2066 && c <= 0x2069) || c == 0xfeff;
}

std::string Hex(const char* format, uint32_t value) {
  char s[16];
  std::snprintf(s, sizeof s, format, value);
  return s;
}

}  // namespace

std::string PrintableText(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size();) {
    uint32_t code = 0;
    const size_t n = DecodeUtf8(text, i, code);
    if (n == 0) {
      out += Hex("\\x%02x", uint8_t(text[i]));
      ++i;
      continue;
    }
    if (code == '\n') out += "\\n";
    else if (code == '\r') out += "\\r";
    else if (code == '\t') out += "\\t";
    else if (code == 0) out += "\\0";
    else if (code < 0x20 || code == 0x7f) out += Hex("\\x%02x", code);
    else if (EscapedCodePoint(code)) out += Hex("\\u%04x", code);
    else out.append(text, i, n);
    i += n;
  }
  return out;
}

std::string ShellComment(const std::string& text) { return "# " + PrintableText(text); }

std::string LatexText(const std::string& text) {
  const std::string s = PrintableText(text);
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (s.compare(i, 2, "\u00b1") == 0) {
      out += "$\\pm$";
      ++i;
    } else if (c == '\\') {
      out += "\\textbackslash{}";
    } else if (c == '^') {
      out += "\\textasciicircum{}";
    } else if (c == '~') {
      out += "\\textasciitilde{}";
    } else if (std::strchr("%&_#${}", c) != nullptr) {
      out += std::string("\\") + c;
    } else if (c == '[') {
      out += "{[}";  // a cell starting with [ would be read as an optional argument
    } else {
      out += c;
    }
  }
  return out;
}

std::string CsvField(const std::string& text) {
  std::string s = PrintableText(text);
  if (!s.empty() && std::strchr("=+-@", s[0]) != nullptr) s = "'" + s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string MarkdownText(const std::string& text) {
  const std::string s = PrintableText(text);
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (std::strchr("\\`[]|", c) != nullptr || (i == 0 && std::strchr("#+-!=*", c) != nullptr))
      out += std::string("\\") + c;  // [ ] make links, | a column, #+-=* at a line's start a heading or a list
    else out += c;
  }
  return out;
}

std::string HtmlText(const std::string& text) {
  const std::string s = PrintableText(text);
  std::string out;
  for (char c : s) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else if (c == '\'') out += "&#39;";
    else out += c;
  }
  return out;
}

std::string UrlPath(const std::string& path) {
  std::string out;
  for (char c : path) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       (c != '\0' && std::strchr("/._~-", c) != nullptr);
    out += plain ? std::string(1, c) : Hex("%%%02X", uint8_t(c));
  }
  return out;
}

std::string FileNamePart(const std::string& text) {
  std::string out;
  for (char c : text.substr(0, 100)) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                       c == '_' || c == '-';
    out += plain ? c : '_';
  }
  if (out.empty() || out[0] == '.') out = "_" + out.substr(out.empty() ? 0 : 1);
  return out;
}

bool IsPlainName(const std::string& name) {
  bool plain = !name.empty() && name.size() <= kMaxPlainNameBytes;
  for (size_t i = 0; plain && i < name.size(); ++i) {
    const char c = name[i];
    const bool alnum = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    plain = alnum || (i > 0 && (c == '.' || c == '_' || c == '-'));
  }
  return plain;
}

std::string PlainNameRule() {
  return "must be 1 to " + std::to_string(kMaxPlainNameBytes) +
         " letters, digits, '.', '_' or '-', starting with a letter or digit";
}

void CheckPlainName(const std::string& name, const std::string& what) {
  MJNAV_CHECK(IsPlainName(name), what << ": '" << PrintableText(name.substr(0, 2 * kMaxPlainNameBytes)) << "' "
                                      << PlainNameRule());
}

}  // namespace mjnav
