#pragma once
// Placing text labels on a picture so they do not overlap: each label takes the first of a few
// positions around its anchor that is free (greedy, in the order labels are added), so the
// important ones (added first) keep their place. Pixel coordinates, y down.

#include <optional>
#include <vector>

#include <Eigen/Core>

namespace mjnav {

class LabelLayout {
 public:
  struct Box {
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  ///< top-left and bottom-right
  };

  /// Keeps `box` free of labels (a marker, a legend).
  void Reserve(const Box& box) { taken_.push_back(box); }

  /// Where a `width` x `height` label near `anchor` goes: centred on it, else above, below,
  /// right or left of it, else one step further out; nullopt when all of those are taken.
  /// The box returned is reserved.
  std::optional<Box> Place(const Eigen::Vector2d& anchor, double width, double height);

 private:
  bool Free(const Box& b) const;
  std::vector<Box> taken_;
};

}  // namespace mjnav
