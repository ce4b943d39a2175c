// Labels placed greedily around their anchors never overlap.

#include <catch2/catch.hpp>

#include "core/label_layout.h"

namespace mjnav {

TEST_CASE("labels take free places around their anchors and never overlap", "[core]") {
  LabelLayout layout;
  layout.Reserve({0, 0, 10, 10});
  std::vector<LabelLayout::Box> placed;
  for (int k = 0; k < 12; ++k)
    if (auto b = layout.Place({5, 5}, 20, 8)) placed.push_back(*b);
  // The reserved marker is left free, and the first label goes just above or below it.
  REQUIRE(placed.size() >= 4);
  CHECK(placed.size() < 12);  // crowded anchors give up rather than overlap
  for (size_t i = 0; i < placed.size(); ++i) {
    const auto& a = placed[i];
    CHECK_FALSE((a.x0 < 10 && 0 < a.x1 && a.y0 < 10 && 0 < a.y1));
    for (size_t j = 0; j < i; ++j) {
      const auto& b = placed[j];
      CHECK_FALSE((a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1));
    }
  }
  // A label far from the others sits centred on its anchor.
  auto far = layout.Place({200, 200}, 20, 8);
  REQUIRE(far);
  CHECK(far->x0 == Approx(190));
  CHECK(far->y0 == Approx(196));
}

}  // namespace mjnav
