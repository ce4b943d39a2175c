#include "core/label_layout.h"

namespace mjnav {

bool LabelLayout::Free(const Box& b) const {
  for (const Box& t : taken_)
    if (b.x0 < t.x1 && t.x0 < b.x1 && b.y0 < t.y1 && t.y0 < b.y1) return false;
  return true;
}

std::optional<LabelLayout::Box> LabelLayout::Place(const Eigen::Vector2d& anchor, double width, double height) {
  const double dx = width / 2 + 2, dy = height + 2;
  const Eigen::Vector2d offsets[] = {{0, 0},       {0, -dy},     {0, dy},         {dx + width / 2, 0},
                                     {-dx - width / 2, 0}, {0, -2 * dy}, {0, 2 * dy}, {dx + width / 2, -dy},
                                     {-dx - width / 2, dy}};
  for (const Eigen::Vector2d& o : offsets) {
    const Eigen::Vector2d c = anchor + o;
    const Box b{c.x() - width / 2, c.y() - height / 2, c.x() + width / 2, c.y() + height / 2};
    if (Free(b)) {
      taken_.push_back(b);
      return b;
    }
  }
  return std::nullopt;
}

}  // namespace mjnav
