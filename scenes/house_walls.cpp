// The house generator's stages 2b and 3 (scenes/house_parts.h): windows in the exterior walls
// (realistic style) and the wall boxes around rooms, doors and windows.

#include <algorithm>
#include <cmath>

#include "scenes/house_parts.h"

namespace mjnav::scenes::house {

// ---------------------------------------------------------------------------------------
// Stage 2b (realistic style): windows, one in every stretch of exterior wall long enough,
// clear of corners and doors. Placed from the layout alone (no random draws), so a house has
// the same rooms, doors and furniture in both styles.

void PlaceWindows(SceneSpec& spec, const Rect& footprint) {
  constexpr double kCornerMargin = 0.45, kDoorMargin = 0.35, kMinWidth = 0.7;
  for (const Room& r : spec.rooms)
    for (const Edge& e : EdgesOf(r.rect)) {
      if (!OnOutside(e, footprint)) continue;
      Pieces free = CutOpenings(e, {{e.lo + kCornerMargin, e.hi - kCornerMargin}}, spec.doors, kDoorMargin);
      for (auto [lo, hi] : free) {
        const bool small = r.type == "bathroom";
        const double width = Snap5cm(std::min(small ? 0.6 : 1.4, hi - lo));
        if (width < (small ? 0.5 : kMinWidth) - 1e-9) continue;
        Window w;
        const double c = Snap5cm((lo + hi) / 2);
        w.along_x = e.along_x;
        w.center = e.along_x ? Eigen::Vector2d(c, e.fixed) : Eigen::Vector2d(e.fixed, c);
        w.width = width;
        w.top = std::min(2.1, spec.wall_height - 0.3);
        w.sill = std::min(small ? 1.4 : 0.9, w.top - 0.4);
        w.room = r.id;
        w.outward = -e.inward;
        spec.windows.push_back(w);
      }
    }
}

// ---------------------------------------------------------------------------------------
// Stage 3: walls. Each room gets half of every wall on its side, in its own colour; the
// outside gets the outer half of the outer walls. A window leaves a sill below its opening
// and a lintel above it.

void BuildWalls(SceneSpec& spec, const Rect& footprint, double thickness) {
  const Rgba outside = {0.82f, 0.8f, 0.76f, 1.f};
  auto emit = [&](const Edge& e, double offset, int room, const Rgba& color) {
    auto add = [&](double lo, double hi, double base, double height) {
      Wall w;
      double c = e.fixed + offset;
      w.a = e.along_x ? Eigen::Vector2d(lo, c) : Eigen::Vector2d(c, lo);
      w.b = e.along_x ? Eigen::Vector2d(hi, c) : Eigen::Vector2d(c, hi);
      w.thickness = thickness / 2;
      w.base = base;
      w.height = height;
      w.room = room;
      w.color = color;
      spec.walls.push_back(w);
    };
    Pieces full = CutOpenings(e, CutOpenings(e, {{e.lo, e.hi}}, spec.doors, 0), spec.windows, 0);
    for (auto [lo, hi] : full) add(lo, hi, 0, spec.wall_height);
    // Whether an opening lies on this edge (CutOpenings leaves the edge whole otherwise).
    auto on_edge = [&](const auto& opening) {
      using Opening = std::decay_t<decltype(opening)>;
      Pieces rest = CutOpenings(e, {{e.lo, e.hi}}, std::vector<Opening>{opening}, 0);
      return !(rest.size() == 1 && Near(rest[0].first, e.lo) && Near(rest[0].second, e.hi));
    };
    auto span = [](const auto& opening) {
      const double along = opening.along_x ? opening.center.x() : opening.center.y();
      return std::make_pair(along - opening.width / 2, along + opening.width / 2);
    };
    for (const Window& win : spec.windows) {
      if (!on_edge(win)) continue;
      auto [lo, hi] = span(win);
      add(lo, hi, 0, win.sill);
      add(lo, hi, win.top, spec.wall_height - win.top);
    }
    // Realistic houses close the wall above each door; flat ones keep the full-height
    // openings they always had.
    if (spec.realistic())
      for (const Door& d : spec.doors) {
        if (!on_edge(d) || d.height >= spec.wall_height - 1e-6) continue;
        auto [lo, hi] = span(d);
        add(lo, hi, d.height, spec.wall_height - d.height);
      }
  };
  for (const Room& r : spec.rooms)
    for (const Edge& e : EdgesOf(r.rect)) {
      double inward = e.along_x ? e.inward.y() : e.inward.x();
      emit(e, inward * thickness / 4, r.id, r.wall_color);
      if (OnOutside(e, footprint)) emit(e, -inward * thickness / 4, -1, outside);
    }
}

}  // namespace mjnav::scenes::house
