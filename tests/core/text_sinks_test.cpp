// Each sink's escaping against what an input name may hold: a newline, NUL, ESC, quotes, a
// backslash, $, backticks, markup, '/' and "..".

#include <catch2/catch.hpp>

#include "core/error.h"
#include "core/shell_words.h"
#include "core/text_sinks.h"

using namespace mjnav;

namespace {
const std::string kNul("a\0b", 3);
const std::string kHostile = std::string("x\ny\rz\t") + kNul + "\x1b[31m'\"\\$`<&>/..";
}  // namespace

TEST_CASE("text sinks: printable text is one line without control characters, valid UTF-8") {
  CHECK(PrintableText("plain text, caf\u00e9") == "plain text, caf\u00e9");
  CHECK(PrintableText("a\nb") == "a\\nb");
  CHECK(PrintableText(kNul) == "a\\0b");
  CHECK(PrintableText("\x1b[2J") == "\\x1b[2J");
  CHECK(PrintableText("\x7f") == "\\x7f");
  CHECK(PrintableText("\xc2\x85") == "\\u0085");     // C1 NEL
  CHECK(PrintableText("\xe2\x80\xae") == "\\u202e");  // right-to-left override
  CHECK(PrintableText("\xff\xc3") == "\\xff\\xc3");  // not UTF-8
  CHECK(PrintableText("\xed\xa0\x80") == "\\xed\\xa0\\x80");  // a surrogate
  const std::string out = PrintableText(kHostile);
  for (char c : out) CHECK((unsigned char)c >= 0x20);
}

TEST_CASE("text sinks: a shell comment cannot end early, a shell word holds any byte but NUL") {
  const std::string comment = ShellComment("study x\nrm -rf ~");
  CHECK(comment == "# study x\\nrm -rf ~");
  CHECK(comment.find('\n') == std::string::npos);
  CHECK(ShellQuote("a\nb") == "'a\nb'");  // inside single quotes a newline is part of the word
  CHECK_THROWS_WITH(ShellQuote(kNul), Catch::Contains("NUL"));
  CHECK_THROWS_WITH(ShellQuote(std::string(1, '\0')), Catch::Contains("NUL"));
}

TEST_CASE("text sinks: LaTeX names no control sequence") {
  CHECK(LatexText("\\input{/etc/passwd}") == "\\textbackslash{}input\\{/etc/passwd\\}");
  CHECK(LatexText("50% & 1_2 #3 $x ^ ~") == "50\\% \\& 1\\_2 \\#3 \\$x \\textasciicircum{} \\textasciitilde{}");
  CHECK(LatexText("[0]") == "{[}0]");
  CHECK(LatexText("1.0 \u00b1 0.5") == "1.0 $\\pm$ 0.5");
  CHECK(LatexText("a\nb") == "a\\textbackslash{}nb");  // no paragraph break inside a cell
  const std::string out = LatexText(kHostile);
  CHECK(out.find('\n') == std::string::npos);
  for (size_t i = 0; i < out.size(); ++i)
    if (out[i] == '\\') CHECK((out.compare(i, 4, "\\tex") == 0 || std::string("%&_#${}").find(out[i + 1]) != std::string::npos));
}

TEST_CASE("text sinks: a CSV field is one quoted field of one record") {
  CHECK(CsvField("NeoNav (cpu)") == "\"NeoNav (cpu)\"");
  CHECK(CsvField("a\"b,c") == "\"a\"\"b,c\"");
  CHECK(CsvField("a\nb") == "\"a\\nb\"");
  CHECK(CsvField("=HYPERLINK(\"x\")") == "\"'=HYPERLINK(\"\"x\"\")\"");
  CHECK(CsvField("-1") == "\"'-1\"");
  CHECK(CsvField(kHostile).find('\n') == std::string::npos);
}

TEST_CASE("text sinks: Markdown text makes no link, column, emphasis or HTML") {
  CHECK(MarkdownText("NeoNav (cpu)") == "NeoNav (cpu)");
  CHECK(MarkdownText("[x](javascript:alert(1))") == "\\[x\\](javascript:alert(1))");
  CHECK(MarkdownText("a|b") == "a\\|b");
  CHECK(MarkdownText("<script>") == "&lt;script&gt;");
  CHECK(MarkdownText("house_0000 `code`") == "house_0000 \\`code\\`");
  CHECK(MarkdownText("* item") == "\\* item");
  CHECK(MarkdownText("# title") == "\\# title");
  CHECK(MarkdownText("a\nb") == "a\\\\nb");
}

TEST_CASE("text sinks: HTML text is content and attribute safe") {
  CHECK(HtmlText("<script>alert('x')</script>") == "&lt;script&gt;alert(&#39;x&#39;)&lt;/script&gt;");
  CHECK(HtmlText("a\"b&c") == "a&quot;b&amp;c");
  CHECK(HtmlText(kNul) == "a\\0b");
}

TEST_CASE("text sinks: URL paths and file-name parts") {
  CHECK(UrlPath("bench on/maps/task_1.svg") == "bench%20on/maps/task_1.svg");
  CHECK(UrlPath("a)b\nc") == "a%29b%0Ac");
  CHECK(FileNamePart("main") == "main");
  CHECK(FileNamePart("../etc/passwd") == "_._etc_passwd");
  CHECK(FileNamePart("a/b") == "a_b");
  CHECK(FileNamePart("") == "_");
  CHECK(FileNamePart(".hidden") == "_hidden");
  CHECK(FileNamePart(kNul) == "a_b");
}

TEST_CASE("text sinks: plain names for studies, agents and splits") {
  for (const char* ok : {"paper-cpu", "neonav_cpu", "houses-8", "a", "A1.b"}) CHECK(IsPlainName(ok));
  for (const std::string& bad : {std::string(""), std::string("-x"), std::string(".x"), std::string("a b"),
                                std::string("a/b"), std::string(".."), std::string("a\nb"), kNul, std::string("a$b"),
                                std::string("a`b`"), std::string(65, 'a'), std::string("caf\u00e9")})
    CHECK_FALSE(IsPlainName(bad));
  CHECK_THROWS_WITH(CheckPlainName("a\nb", "study.json: name"),
                    "study.json: name: 'a\\nb' must be 1 to 64 letters, digits, '.', '_' or '-', starting with a letter or digit");
}
