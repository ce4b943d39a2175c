// The house generator's layout stage on its own (scenes/house_parts.h): rooms that tile the
// footprint, interior doors on the walls two rooms share, and every room reachable from every
// other through them, for many seeds and room counts.

#include <catch2/catch.hpp>

#include <cmath>
#include <deque>
#include <vector>

#include "core/rng.h"
#include "scenes/house_parts.h"

using namespace mjnav;
using namespace mjnav::scenes;

namespace {

/// Whether `d` lies on the stretch of wall rooms a and b share, running along it.
bool OnSharedWall(const Door& d, const Room& a, const Room& b) {
  const auto edge = house::SharedEdge(a.rect, b.rect);
  if (!edge || edge->along_x != d.along_x) return false;
  const double fixed = d.along_x ? d.center.y() : d.center.x();
  const double along = d.along_x ? d.center.x() : d.center.y();
  return std::fabs(fixed - edge->fixed) < 1e-6 && along - d.width / 2 >= edge->lo - 1e-6 &&
         along + d.width / 2 <= edge->hi + 1e-6;
}

/// The rooms reached from room 0 through the interior doors.
std::vector<bool> Reached(const SceneSpec& spec) {
  std::vector<bool> reached(spec.rooms.size(), false);
  std::deque<int> queue{0};
  reached[0] = true;
  while (!queue.empty()) {
    const int r = queue.front();
    queue.pop_front();
    for (const Door& d : spec.doors)
      for (int side : {0, 1})
        if (!d.exterior && d.rooms[side] == r && !reached[size_t(d.rooms[1 - side])]) {
          reached[size_t(d.rooms[1 - side])] = true;
          queue.push_back(d.rooms[1 - side]);
        }
  }
  return reached;
}

}  // namespace

TEST_CASE("the layout stage: rooms tile the footprint, doors on shared walls, every room reachable") {
  int laid_out = 0;
  for (int rooms : {3, 5, 8})
    for (uint64_t seed = 0; seed < 40; ++seed) {
      GeneratorParams params;
      params.min_rooms = params.max_rooms = rooms;
      Rng rng(seed);
      SceneSpec spec;
      Rect footprint;
      if (!house::LayOutRooms(params, rng, spec, footprint)) continue;  // a failed attempt: drawn again
      ++laid_out;
      INFO(rooms << " rooms, seed " << seed);
      REQUIRE(int(spec.rooms.size()) == rooms);
      double area = 0;
      for (size_t i = 0; i < spec.rooms.size(); ++i) {
        const Room& r = spec.rooms[i];
        CHECK(r.id == int(i));
        CHECK(!r.type.empty());
        CHECK(r.rect.x0 >= footprint.x0 - 1e-9);
        CHECK(r.rect.x1 <= footprint.x1 + 1e-9);
        CHECK(r.rect.y0 >= footprint.y0 - 1e-9);
        CHECK(r.rect.y1 <= footprint.y1 + 1e-9);
        // Room corners on the module lattice.
        for (double c : {r.rect.x0, r.rect.y0, r.rect.x1, r.rect.y1})
          CHECK(std::fabs(c / house::kModule - std::round(c / house::kModule)) < 1e-9);
        area += r.rect.area();
        for (size_t j = 0; j < i; ++j) CHECK_FALSE(r.rect.Overlaps(spec.rooms[j].rect, -1e-6));
      }
      CHECK(area == Approx(footprint.area()));  // no gaps: they tile it
      for (const Door& d : spec.doors) {
        CHECK_FALSE(d.exterior);  // the exterior door is a later stage
        REQUIRE(d.rooms[0] >= 0);
        REQUIRE(d.rooms[1] >= 0);
        CHECK(d.rooms[0] != d.rooms[1]);
        CHECK(d.width == Approx(InteriorDoorWidth(params.grid)));
        CHECK(OnSharedWall(d, spec.rooms[size_t(d.rooms[0])], spec.rooms[size_t(d.rooms[1])]));
      }
      for (bool r : Reached(spec)) CHECK(r);
    }
  // Most attempts lay out; the generator draws again after one that does not.
  CHECK(laid_out >= 100);
}

TEST_CASE("the layout stage gives a single room one room and no doors, and the same draws the same layout") {
  GeneratorParams params;
  params.kind = "kitchen";
  Rng rng(3);
  SceneSpec spec;
  Rect footprint;
  REQUIRE(house::LayOutRooms(params, rng, spec, footprint));
  REQUIRE(spec.rooms.size() == 1);
  CHECK(spec.rooms[0].type == "kitchen");
  CHECK(spec.doors.empty());
  CHECK(spec.rooms[0].rect.area() == Approx(footprint.area()));

  GeneratorParams house_params;
  Rng a(11), b(11);
  SceneSpec sa, sb;
  Rect fa, fb;
  const bool ok_a = house::LayOutRooms(house_params, a, sa, fa), ok_b = house::LayOutRooms(house_params, b, sb, fb);
  REQUIRE(ok_a == ok_b);
  REQUIRE(sa.rooms.size() == sb.rooms.size());
  for (size_t i = 0; i < sa.rooms.size(); ++i) {
    CHECK(sa.rooms[i].rect.x0 == sb.rooms[i].rect.x0);
    CHECK(sa.rooms[i].rect.y1 == sb.rooms[i].rect.y1);
    CHECK(sa.rooms[i].type == sb.rooms[i].type);
  }
  CHECK(sa.doors.size() == sb.doors.size());
}
