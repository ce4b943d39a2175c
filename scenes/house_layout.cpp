// The house generator's stages 1 and 2 (scenes/house_parts.h): a footprint split into rooms,
// their types and colours, and interior doors on shared walls that connect them all.

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "scenes/house_parts.h"

namespace mjnav::scenes::house {
namespace {

// ---------------------------------------------------------------------------------------
// Stage 1: structure.

std::vector<Room> SplitFootprint(const Rect& footprint, int n, Rng& rng) {
  std::vector<Room> rooms(1);
  rooms[0].rect = footprint;
  while (static_cast<int>(rooms.size()) < n) {
    std::vector<int> order(rooms.size());
    for (size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return rooms[a].rect.area() > rooms[b].rect.area(); });
    bool split = false;
    for (int k : order) {
      Rect r = rooms[k].rect;
      bool cut_x = r.width() >= r.depth();  // cut across the longer side
      for (int tries = 0; tries < 2 && !split; ++tries, cut_x = !cut_x) {
        double lo = cut_x ? r.x0 : r.y0, hi = cut_x ? r.x1 : r.y1;
        double min_cut = lo + kMinRoomSide, max_cut = hi - kMinRoomSide;
        if (max_cut < min_cut - 1e-9) continue;
        double cut = Snap(lo + (hi - lo) * Uniform(rng, 0.38, 0.62));
        cut = std::clamp(cut, std::ceil(min_cut / kModule - 1e-9) * kModule,
                         std::floor(max_cut / kModule + 1e-9) * kModule);
        if (cut < min_cut - 1e-9 || cut > max_cut + 1e-9) continue;
        Room a = rooms[k], b = rooms[k];
        if (cut_x) {
          a.rect.x1 = cut;
          b.rect.x0 = cut;
        } else {
          a.rect.y1 = cut;
          b.rect.y0 = cut;
        }
        rooms[k] = a;
        rooms.push_back(b);
        split = true;
      }
      if (split) break;
    }
    if (!split) return {};
  }
  return rooms;
}

void AssignRoomTypes(std::vector<Room>& rooms, const std::string& kind) {
  if (kind != "house") {
    for (Room& r : rooms) r.type = kind;
    return;
  }
  std::vector<int> order(rooms.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return rooms[a].rect.area() > rooms[b].rect.area(); });
  for (Room& r : rooms) r.type = "bedroom";
  rooms[order[0]].type = "living_room";
  rooms[order[1]].type = "kitchen";
  rooms[order.back()].type = "bathroom";
  if (rooms.size() >= 6) {
    // The most elongated remaining room becomes a hallway.
    int best = -1;
    double best_aspect = 1.8;
    for (size_t k = 2; k + 1 < order.size(); ++k) {
      const Rect& r = rooms[order[k]].rect;
      double aspect = std::max(r.width(), r.depth()) / std::min(r.width(), r.depth());
      if (aspect > best_aspect) best = order[k], best_aspect = aspect;
    }
    if (best >= 0) rooms[best].type = "hallway";
  }
}

void AssignColors(std::vector<Room>& rooms, Rng& rng) {
  const double base = Uniform01(rng);
  for (size_t k = 0; k < rooms.size(); ++k) {
    Room& r = rooms[k];
    double hue = base + 0.618034 * static_cast<double>(k);
    r.wall_color = Hsv(hue, 0.22, 0.93);
    double v = 0.45 + 0.08 * static_cast<double>(k % 4);
    if (r.type == "bathroom" || r.type == "kitchen")
      r.floor_color = Hsv(0.55 + 0.1 * static_cast<double>(k % 3), 0.12, v + 0.25);  // tiles
    else
      r.floor_color = Hsv(0.07 + 0.02 * static_cast<double>(k % 3), 0.5, v);  // wood
  }
}

// ---------------------------------------------------------------------------------------
// Stage 2: doors. Returns false when the rooms cannot all be connected.

bool PlaceInteriorDoors(SceneSpec& spec, double width, Rng& rng) {
  const int n = static_cast<int>(spec.rooms.size());
  struct Link {
    int a, b;
    Edge edge;
    std::vector<double> centers;
  };
  std::vector<Link> links;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      if (auto e = SharedEdge(spec.rooms[a].rect, spec.rooms[b].rect)) {
        auto centers = DoorCenters(*e, width);
        if (!centers.empty()) links.push_back({a, b, *e, centers});
      }
  auto is_bath = [&](int r) { return spec.rooms[r].type == "bathroom"; };
  int root = 0;
  for (int r = 0; r < n; ++r)
    if (spec.rooms[r].type == "living_room") root = r;
  std::vector<bool> reached(n, false);
  reached[root] = true;
  std::vector<bool> used(links.size(), false);
  auto add_door = [&](size_t k) {
    const Link& l = links[k];
    double c = l.centers[UniformInt(rng, static_cast<int>(l.centers.size()))];
    Door d;
    d.along_x = l.edge.along_x;
    d.center = l.edge.along_x ? Eigen::Vector2d(c, l.edge.fixed) : Eigen::Vector2d(l.edge.fixed, c);
    d.width = width;
    d.height = std::min(2.1, spec.wall_height - 0.2);
    d.rooms[0] = l.a;
    d.rooms[1] = l.b;
    spec.doors.push_back(d);
    used[k] = true;
  };
  // Random spanning tree grown from the living room; bathrooms stay leaves.
  for (int added = 1; added < n; ++added) {
    std::vector<size_t> frontier, fallback;
    for (size_t k = 0; k < links.size(); ++k) {
      const Link& l = links[k];
      if (reached[l.a] == reached[l.b]) continue;
      int inside = reached[l.a] ? l.a : l.b;
      (is_bath(inside) ? fallback : frontier).push_back(k);
    }
    if (frontier.empty()) frontier = fallback;
    if (frontier.empty()) return false;
    size_t k = frontier[UniformInt(rng, static_cast<int>(frontier.size()))];
    reached[links[k].a] = reached[links[k].b] = true;
    add_door(k);
  }
  // A few loops make the house less tree-like, never through a bathroom.
  for (size_t k = 0; k < links.size(); ++k)
    if (!used[k] && !is_bath(links[k].a) && !is_bath(links[k].b) && Uniform01(rng) < 0.3) add_door(k);
  return true;
}

}  // namespace

// Yaw that turns a model's front (+y) along `inward` (an axis direction).
double YawFacing(const Eigen::Vector2d& inward) {
  return inward.y() > 0.5 ? 0 : inward.y() < -0.5 ? 180 : inward.x() > 0.5 ? 270 : 90;
}

std::vector<Edge> EdgesOf(const Rect& r) {
  return {{true, r.y0, r.x0, r.x1, {0, 1}},
          {true, r.y1, r.x0, r.x1, {0, -1}},
          {false, r.x0, r.y0, r.y1, {1, 0}},
          {false, r.x1, r.y0, r.y1, {-1, 0}}};
}

bool Near(double a, double b) { return std::fabs(a - b) < 1e-6; }

// Whether the edge lies on the house's outline.
bool OnOutside(const Edge& e, const Rect& footprint) {
  return e.along_x ? (Near(e.fixed, footprint.y0) || Near(e.fixed, footprint.y1))
                   : (Near(e.fixed, footprint.x0) || Near(e.fixed, footprint.x1));
}

std::optional<Edge> SharedEdge(const Rect& a, const Rect& b) {
  for (const Edge& e : EdgesOf(a))
    for (const Edge& f : EdgesOf(b)) {
      if (e.along_x != f.along_x || !Near(e.fixed, f.fixed) || e.inward.dot(f.inward) > -0.5) continue;
      double lo = std::max(e.lo, f.lo), hi = std::min(e.hi, f.hi);
      if (hi - lo > 1e-6) return Edge{e.along_x, e.fixed, lo, hi, e.inward};
    }
  return std::nullopt;
}

// Door centres on the module lattice that keep `width` clear of the edge's ends.
std::vector<double> DoorCenters(const Edge& e, double width) {
  std::vector<double> out;
  double first = std::ceil((e.lo + width / 2 + kDoorMargin) / kModule - 1e-9) * kModule;
  for (double c = first; c <= e.hi - width / 2 - kDoorMargin + 1e-9; c += kModule) out.push_back(c);
  return out;
}

Rgba Hsv(double h, double s, double v) {
  h = h - std::floor(h);
  double i = std::floor(h * 6), f = h * 6 - i;
  double p = v * (1 - s), q = v * (1 - f * s), t = v * (1 - (1 - f) * s);
  double r, g, b;
  switch (static_cast<int>(i) % 6) {
    case 0: r = v, g = t, b = p; break;
    case 1: r = q, g = v, b = p; break;
    case 2: r = p, g = v, b = t; break;
    case 3: r = p, g = q, b = v; break;
    case 4: r = t, g = p, b = v; break;
    default: r = v, g = p, b = q;
  }
  auto q3 = [](double x) { return static_cast<float>(std::round(x * 1000) / 1000); };
  return {q3(r), q3(g), q3(b), 1.f};
}

bool LayOutRooms(const GeneratorParams& params, Rng& rng, SceneSpec& spec, Rect& footprint) {
  int n = 1;
  if (params.kind == "house") {
    n = UniformIntInclusive(rng, params.min_rooms, params.max_rooms);
    // Large enough for 150 navigable nodes at 0.5 m once furnished, even with 3 rooms.
    double area = std::max(75.0, n * Uniform(rng, 13.0, 17.0));
    double aspect = Uniform(rng, 1.1, 1.6);
    double w = std::max(2 * kMinRoomSide, Snap(std::sqrt(area * aspect)));
    double d = std::max(2 * kMinRoomSide, Snap(area / w));
    footprint = {0, 0, w, d};
  } else {
    static const std::map<std::string, std::array<double, 4>> kSizes = {
        {"kitchen", {3.5, 5.0, 3.0, 4.5}},
        {"living_room", {4.0, 6.0, 3.5, 5.0}},
        {"bedroom", {3.5, 4.5, 3.0, 4.0}},
        {"bathroom", {2.5, 3.5, 2.5, 3.0}}};
    const auto& s = kSizes.at(params.kind);
    footprint = {0, 0, Snap(Uniform(rng, s[0], s[1])), Snap(Uniform(rng, s[2], s[3]))};
  }
  spec.rooms = SplitFootprint(footprint, n, rng);
  if (spec.rooms.empty()) return false;
  for (size_t k = 0; k < spec.rooms.size(); ++k) spec.rooms[k].id = static_cast<int>(k);
  AssignRoomTypes(spec.rooms, params.kind);
  AssignColors(spec.rooms, rng);

  if (!PlaceInteriorDoors(spec, InteriorDoorWidth(params.grid), rng)) return false;
  return true;
}

}  // namespace mjnav::scenes::house
