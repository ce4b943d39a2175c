#pragma once
// One escaping function per place a name from an input ends up: a terminal or log line, a shell
// comment, LaTeX, CSV, Markdown, HTML/XML and a file name. Names come from study files, run
// configs, TorchScript attributes, datasets and folder names, so any of them may hold a
// newline, NUL, ESC, quotes, a backslash or markup; each function turns every byte into text
// that its sink reads as plain characters. Shell words are core/shell_words.h.

#include <string>

namespace mjnav {

/// Longest study, agent or split name (CheckPlainName).
constexpr size_t kMaxPlainNameBytes = 64;

/// `text` as one line of printable text: control characters (C0, DEL and UTF-8's C1) become
/// escapes (`\n`, `\t`, `\0`, `\x1b`, `\u0085`), bytes that are not UTF-8 become `\xNN`; what
/// is left is valid UTF-8 without a line break or a terminal escape sequence.
std::string PrintableText(const std::string& text);

/// A shell comment: "# " + PrintableText(text), which no character can end early.
std::string ShellComment(const std::string& text);

/// Text for a LaTeX document (table cells, captions): PrintableText, then the ten special
/// characters as LaTeX's commands for them (`\` is \textbackslash{}, so no input can name a
/// control sequence such as \input); "±" is $\pm$.
std::string LatexText(const std::string& text);

/// One CSV field (RFC 4180): always in double quotes, a quote doubled, PrintableText first (one
/// record per line), and a field a spreadsheet would read as a formula (=, +, -, @ first) led
/// by an apostrophe.
std::string CsvField(const std::string& text);

/// Text for Markdown (table cells, headings, lists): PrintableText, then what makes structure
/// escaped (`[`, `]`, `|`, backslash, backtick, a heading or list mark at the start) and HTML's
/// `<`, `>` and `&` as entities, so no name makes a link, an image, a table column, code or raw
/// HTML. Emphasis marks inside a name (`house_0000`) are left as they are.
std::string MarkdownText(const std::string& text);

/// Text for HTML or XML content and attribute values: PrintableText (XML forbids most control
/// characters even as references), then `&`, `<`, `>`, `"` and `'` as entities.
std::string HtmlText(const std::string& text);

/// A relative path as a URL path (Markdown link targets, HTML href): every byte outside
/// [A-Za-z0-9/._~-] percent-encoded, so a space, a parenthesis or a newline cannot end the link.
std::string UrlPath(const std::string& path);

/// `text` made into one safe file-name component: every byte outside [A-Za-z0-9._-] becomes
/// '_', a leading '.' too (no hidden file, no "..", no '/'), empty becomes "_", at most 100 bytes.
std::string FileNamePart(const std::string& text);

/// Whether `name` is a plain name: 1 to kMaxPlainNameBytes characters of [A-Za-z0-9._-],
/// starting with a letter or digit. Study, agent and split names must be plain where they
/// enter, since they become folder names, Slurm job names and table rows.
bool IsPlainName(const std::string& name);

/// Fails ("WHAT: 'NAME' must be 1 to 64 letters, ...") unless IsPlainName(name).
void CheckPlainName(const std::string& name, const std::string& what);

/// The rule, for messages: "must be 1 to 64 letters, digits, '.', '_' or '-', ...".
std::string PlainNameRule();

}  // namespace mjnav
