#include "core/canvas.h"

#include <catch2/catch.hpp>

#include "core/atomic_file.h"

using namespace mjnav;

TEST_CASE("canvas draws shapes and text and writes a PNG", "[core]") {
  Canvas c(40, 30, {255, 255, 255});
  c.FillRect(2, 2, 10, 10, {255, 0, 0});
  CHECK(c.At(5, 5) == Rgb{255, 0, 0});
  CHECK(c.At(15, 5) == Rgb{255, 255, 255});
  c.FillPolygon({{20, 2}, {38, 2}, {38, 20}}, {0, 255, 0});
  CHECK(c.At(36, 4) == Rgb{0, 255, 0});
  CHECK(c.At(21, 18) == Rgb{255, 255, 255});
  c.FillCircle({10, 22}, 3, {0, 0, 255});
  CHECK(c.At(10, 22) == Rgb{0, 0, 255});
  Canvas t(60, 12);
  t.Text(1, 1, "EXIT", {0, 0, 0});
  int dark = 0;
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 60; ++x) dark += t.At(x, y)[0] == 0;
  CHECK(dark > 10);
  CHECK(Canvas::TextWidth("EXIT") > 10);
  auto path = std::filesystem::temp_directory_path() / "mjnav_canvas.png";
  c.WritePng(path);
  CHECK(ReadFile(path).substr(1, 3) == "PNG");
  std::filesystem::remove(path);
}

TEST_CASE("text keeps every stroke of its last letters (the T of EXIT, the k of Desk)", "[core]") {
  // Each glyph drawn alone, then within a word: the same dark pixels where it stands.
  auto dark_in = [](const Canvas& c, int x0, int x1) {
    int n = 0;
    for (int y = 0; y < c.height(); ++y)
      for (int x = x0; x < x1; ++x) n += c.At(x, y)[0] == 0;
    return n;
  };
  for (const std::string word : {"EXIT", "Desk", "Microwave", "WWWWWWWWWWk"}) {
    INFO(word);
    Canvas whole(400, 40);
    whole.Text(0, 0, word, {0, 0, 0}, 2);
    const std::string last = word.substr(word.size() - 1);
    const int at = Canvas::TextWidth(word.substr(0, word.size() - 1), 2);
    Canvas alone(400, 40);
    alone.Text(at, 0, last, {0, 0, 0}, 2);
    CHECK(dark_in(whole, at, 400) == dark_in(alone, at, 400));
    CHECK(dark_in(alone, at, 400) > 0);
  }
}
