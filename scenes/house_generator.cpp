#include "scenes/house_generator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <map>
#include <optional>
#include <type_traits>

#include "core/error.h"
#include "scenes/category.h"

namespace mjnav::scenes {
namespace {

constexpr double kModule = 0.5;      // room corners and door centres lie on this lattice
constexpr double kMinRoomSide = 2.5;  // m
constexpr double kDoorMargin = 0.3;   // m between a door opening and a room corner
constexpr double kObjectGap = 0.05;   // m between neighbouring objects
constexpr double kReachDistance = 0.75;  // m: every object has free floor this close

double Snap(double x) { return std::round(x / kModule) * kModule; }
double Snap5cm(double x) { return std::round(x / 0.05) * 0.05; }

enum class Placement { kWall, kFree, kOnTop };

struct ItemRule {
  const char* category;
  Placement where;
  int min_count;
  int max_count;
  const char* support = "";  // for kOnTop
};

// What each room type holds; required items (min_count > 0) come first, supports before what
// stands on them.
const std::vector<ItemRule>& RulesFor(const std::string& type) {
  static const std::map<std::string, std::vector<ItemRule>> kRules = {
      {"kitchen",
       {{"Refrigerator", Placement::kWall, 1, 1},
        {"Sink", Placement::kWall, 1, 1},
        {"Microwave", Placement::kOnTop, 1, 1, "Cabinet"},
        {"Table", Placement::kFree, 1, 1},
        {"Stove", Placement::kWall, 0, 1},
        {"Cabinet", Placement::kWall, 0, 1},
        {"Chair", Placement::kFree, 0, 2}}},
      {"living_room",
       {{"Couch", Placement::kWall, 1, 1},
        {"TV", Placement::kOnTop, 1, 1, "Cabinet"},
        {"Table", Placement::kFree, 1, 1},
        {"Chair", Placement::kFree, 0, 2},
        {"Cabinet", Placement::kWall, 0, 1},
        {"Plant", Placement::kWall, 0, 1}}},
      {"bedroom",
       {{"Bed", Placement::kWall, 1, 1},
        {"Cabinet", Placement::kWall, 0, 2},
        {"Desk", Placement::kWall, 0, 1},
        {"Chair", Placement::kFree, 0, 1},
        {"Plant", Placement::kWall, 0, 1}}},
      {"bathroom",
       {{"Toilet", Placement::kWall, 1, 1},
        {"Sink", Placement::kWall, 1, 1},
        {"Bathtub", Placement::kWall, 0, 1}}},
      {"hallway", {{"Cabinet", Placement::kWall, 0, 1}, {"Plant", Placement::kWall, 0, 1}}},
  };
  return kRules.at(type);
}

// A room edge on a wall line: the line is x = fixed (along_x false) or y = fixed.
struct Edge {
  bool along_x = true;
  double fixed = 0;
  double lo = 0, hi = 0;
  Eigen::Vector2d inward = Eigen::Vector2d::Zero();  // towards the room
};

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

const CatalogEntry* PickModel(const Catalog& catalog, const std::string& category, Rng& rng,
                              const std::function<bool(const CatalogEntry&)>& fits) {
  std::vector<const CatalogEntry*> options;
  for (const CatalogEntry* e : catalog.OfCategory(category))
    if (fits(*e)) options.push_back(e);
  if (options.empty()) return nullptr;
  return options[UniformInt(rng, static_cast<int>(options.size()))];
}

SceneObject MakeObject(const SceneSpec& spec, const CatalogEntry& e, int room) {
  SceneObject o;
  o.id = static_cast<int>(spec.objects.size());
  o.category = e.category;
  o.catalog_id = e.id;
  o.name = e.name;
  o.room = room;
  o.size = e.size;
  o.position.z() = e.elevation;
  o.creator = e.creator;
  o.license = e.license;
  return o;
}

// The exterior door: an opening in an outside wall with a closed door model in it (the Exit).
bool PlaceExteriorDoor(SceneSpec& spec, const Rect& footprint, const Catalog& catalog,
                       double wall_thickness, Rng& rng) {
  const CatalogEntry* model = PickModel(catalog, "Exit", rng, [&](const CatalogEntry& e) {
    return e.size.x() >= 0.7 && e.size.x() <= 1.25 && e.size.z() <= spec.wall_height - 0.1;
  });
  MJNAV_CHECK(model != nullptr, "catalog " << catalog.name()
                                           << ": no Exit door model 0.7 to 1.25 m wide");
  const double opening = std::ceil(model->size.x() / 0.05) * 0.05 + 0.02;
  static const char* kPreferred[] = {"hallway", "living_room", "kitchen", "bedroom", "bathroom"};
  for (const char* type : kPreferred) {
    std::vector<std::pair<int, Edge>> options;
    for (const Room& r : spec.rooms) {
      if (r.type != type) continue;
      for (const Edge& e : EdgesOf(r.rect)) {
        if (OnOutside(e, footprint) && !DoorCenters(e, opening).empty()) options.push_back({r.id, e});
      }
    }
    if (options.empty()) continue;
    auto [room, edge] = options[UniformInt(rng, static_cast<int>(options.size()))];
    auto centers = DoorCenters(edge, opening);
    double c = centers[UniformInt(rng, static_cast<int>(centers.size()))];
    Door d;
    d.along_x = edge.along_x;
    d.center = edge.along_x ? Eigen::Vector2d(c, edge.fixed) : Eigen::Vector2d(edge.fixed, c);
    d.width = opening;
    d.height = std::min(model->size.z() + 0.05, spec.wall_height - 0.05);
    d.rooms[0] = room;
    d.rooms[1] = -1;
    d.exterior = true;
    spec.doors.push_back(d);

    SceneObject o = MakeObject(spec, *model, room);
    o.position = Eigen::Vector3d(d.center.x(), d.center.y(), 0.0);
    // Front towards the room (inward normal), depth fitted into the wall.
    o.yaw_deg = YawFacing(edge.inward);
    o.size = Eigen::Vector3d(opening - 0.02, wall_thickness - 0.01, model->size.z());
    spec.objects.push_back(o);
    return true;
  }
  return false;
}

// [lo, hi] with the openings on the edge's line cut out.
using Pieces = std::vector<std::pair<double, double>>;
template <typename Opening>
Pieces CutOpenings(const Edge& e, Pieces pieces, const std::vector<Opening>& openings,
                   double margin) {
  for (const Opening& d : openings) {
    if (d.along_x != e.along_x) continue;
    double fixed = d.along_x ? d.center.y() : d.center.x();
    double along = d.along_x ? d.center.x() : d.center.y();
    if (!Near(fixed, e.fixed)) continue;
    Pieces next;
    for (auto [lo, hi] : pieces) {
      double cut_lo = along - d.width / 2 - margin, cut_hi = along + d.width / 2 + margin;
      if (cut_hi <= lo || cut_lo >= hi) {
        next.push_back({lo, hi});
        continue;
      }
      if (cut_lo > lo + 1e-6) next.push_back({lo, cut_lo});
      if (cut_hi < hi - 1e-6) next.push_back({cut_hi, hi});
    }
    pieces = next;
  }
  return pieces;
}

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

// ---------------------------------------------------------------------------------------
// Stage 4: furniture.

class RoomPlacer {
 public:
  RoomPlacer(SceneSpec& spec, const Room& room, double wall_thickness, double agent_radius)
      : spec_(spec), room_(room), radius_(agent_radius) {
    interior_ = {room.rect.x0 + wall_thickness / 2, room.rect.y0 + wall_thickness / 2,
                 room.rect.x1 - wall_thickness / 2, room.rect.y1 - wall_thickness / 2};
    for (const Door& d : spec.doors) {
      if (d.rooms[0] != room.id && d.rooms[1] != room.id) continue;
      double half = d.width / 2 + 0.15;
      Rect zone = d.along_x ? Rect{d.center.x() - half, d.center.y() - 1.0, d.center.x() + half, d.center.y() + 1.0}
                            : Rect{d.center.x() - 1.0, d.center.y() - half, d.center.x() + 1.0, d.center.y() + half};
      zones_.push_back(zone);
      // A point just inside the room in front of the opening.
      Eigen::Vector2d in = d.center;
      Eigen::Vector2d mid(room.rect.x0 + room.rect.width() / 2, room.rect.y0 + room.rect.depth() / 2);
      double step = wall_thickness / 2 + radius_ + 0.1;
      if (d.along_x) in.y() += (mid.y() > d.center.y() ? step : -step);
      else in.x() += (mid.x() > d.center.x() ? step : -step);
      entries_.push_back(in);
    }
  }

  const Rect& interior() const { return interior_; }

  bool Fits(const Rect& f, int support) const {
    if (f.x0 < interior_.x0 + 0.01 || f.y0 < interior_.y0 + 0.01 || f.x1 > interior_.x1 - 0.01 ||
        f.y1 > interior_.y1 - 0.01)
      return false;
    for (const Rect& z : zones_)
      if (f.Overlaps(z)) return false;
    for (const SceneObject& o : spec_.objects) {
      if (o.room != room_.id || o.id == support || o.support >= 0) continue;
      if (o.category == "Exit") continue;  // in the wall, and its zone is already kept clear
      if (f.Overlaps(o.Footprint(), kObjectGap)) return false;
    }
    return true;
  }

  // Free floor must connect every door of the room and come near every object.
  bool StaysNavigable(const Rect& extra) const {
    const double res = 0.1;
    const int nx = static_cast<int>(interior_.width() / res), ny = static_cast<int>(interior_.depth() / res);
    if (nx < 2 || ny < 2) return false;
    std::vector<Rect> blocks{extra};
    std::vector<Rect> targets{extra};
    for (const SceneObject& o : spec_.objects) {
      if (o.room != room_.id || o.category == "Exit") continue;
      targets.push_back(o.Footprint());
      if (o.support < 0) blocks.push_back(o.Footprint());
    }
    auto center = [&](int i, int j) {
      return Eigen::Vector2d(interior_.x0 + (i + 0.5) * res, interior_.y0 + (j + 0.5) * res);
    };
    std::vector<uint8_t> open(static_cast<size_t>(nx) * ny, 0);
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        Eigen::Vector2d p = center(i, j);
        bool ok = interior_.Contains(p.x(), p.y(), radius_);
        for (const Rect& b : blocks) ok = ok && b.Distance(p) >= radius_;
        open[static_cast<size_t>(j) * nx + i] = ok;
      }
    auto cell_of = [&](const Eigen::Vector2d& p) {
      int i = std::clamp(static_cast<int>((p.x() - interior_.x0) / res), 0, nx - 1);
      int j = std::clamp(static_cast<int>((p.y() - interior_.y0) / res), 0, ny - 1);
      return j * nx + i;
    };
    if (entries_.empty()) return false;
    std::vector<uint8_t> seen(open.size(), 0);
    int start = cell_of(entries_[0]);
    if (!open[start]) return false;
    std::deque<int> queue{start};
    seen[start] = 1;
    int reached = 0;
    while (!queue.empty()) {
      int c = queue.front();
      queue.pop_front();
      ++reached;
      int i = c % nx, j = c / nx;
      const int di[4] = {1, -1, 0, 0}, dj[4] = {0, 0, 1, -1};
      for (int k = 0; k < 4; ++k) {
        int a = i + di[k], b = j + dj[k];
        if (a < 0 || b < 0 || a >= nx || b >= ny) continue;
        int t = b * nx + a;
        if (open[t] && !seen[t]) {
          seen[t] = 1;
          queue.push_back(t);
        }
      }
    }
    for (const Eigen::Vector2d& e : entries_)
      if (!seen[cell_of(e)]) return false;
    for (const Rect& t : targets) {
      bool near = false;
      for (int c = 0; c < nx * ny && !near; ++c)
        near = seen[c] && t.Distance(center(c % nx, c / nx)) <= kReachDistance;
      if (!near) return false;
    }
    return reached >= 0.3 * nx * ny;
  }

 private:
  SceneSpec& spec_;
  const Room& room_;
  double radius_;
  Rect interior_;
  std::vector<Rect> zones_;
  std::vector<Eigen::Vector2d> entries_;
};

// Tries random poses for `o` against a wall or in free space; on success appends it.
bool PlaceOnFloor(SceneSpec& spec, RoomPlacer& placer, SceneObject o, Placement where, Rng& rng) {
  const Rect& in = placer.interior();
  for (int attempt = 0; attempt < 60; ++attempt) {
    if (where == Placement::kWall) {
      int side = UniformInt(rng, 4);  // EdgesOf order: bottom, top, left, right
      o.yaw_deg = YawFacing(EdgesOf(in)[side].inward);  // front away from the wall
      Eigen::Vector2d fp = o.FootprintSize();
      const double gap = 0.02;
      if (side < 2) {
        double lo = in.x0 + fp.x() / 2 + gap, hi = in.x1 - fp.x() / 2 - gap;
        if (hi < lo) continue;
        o.position.x() = Snap5cm(Uniform(rng, lo, hi));
        o.position.y() = side == 0 ? in.y0 + gap + fp.y() / 2 : in.y1 - gap - fp.y() / 2;
      } else {
        double lo = in.y0 + fp.y() / 2 + gap, hi = in.y1 - fp.y() / 2 - gap;
        if (hi < lo) continue;
        o.position.y() = Snap5cm(Uniform(rng, lo, hi));
        o.position.x() = side == 2 ? in.x0 + gap + fp.x() / 2 : in.x1 - gap - fp.x() / 2;
      }
    } else {
      o.yaw_deg = 90.0 * UniformInt(rng, 4);
      Eigen::Vector2d fp = o.FootprintSize();
      double margin = 0.5;
      double xlo = in.x0 + fp.x() / 2 + margin, xhi = in.x1 - fp.x() / 2 - margin;
      double ylo = in.y0 + fp.y() / 2 + margin, yhi = in.y1 - fp.y() / 2 - margin;
      if (xhi < xlo || yhi < ylo) continue;
      o.position.x() = Snap5cm(Uniform(rng, xlo, xhi));
      o.position.y() = Snap5cm(Uniform(rng, ylo, yhi));
    }
    Rect f = o.Footprint();
    if (placer.Fits(f, -1) && placer.StaysNavigable(f)) {
      spec.objects.push_back(o);
      return true;
    }
  }
  return false;
}

bool FitsOn(const CatalogEntry& item, const SceneObject& support) {
  return item.size.x() <= support.size.x() - 0.02 && item.size.y() <= support.size.y() - 0.02;
}

bool IsCounter(const CatalogEntry& e) {
  return e.size.z() >= 0.4 && e.size.z() <= 1.1 && e.elevation < 0.05;
}

std::string SizeText(const Eigen::Vector3d& size) {
  char text[48];
  std::snprintf(text, sizeof text, "%.2f x %.2f m", size.x(), size.y());
  return text;
}

// A catalog whose every model of `category` is too large for every counter of `support` can
// never place it: say which, instead of failing layout after layout.
void CheckSomeModelFitsOn(const Catalog& catalog, const std::string& category, const std::string& support) {
  const CatalogEntry* smallest = nullptr;
  for (const CatalogEntry* e : catalog.OfCategory(category))
    if (!smallest || e->size.x() * e->size.y() < smallest->size.x() * smallest->size.y()) smallest = e;
  if (smallest == nullptr) return;  // a missing category is reported where it is picked
  const CatalogEntry* widest = nullptr;
  for (const CatalogEntry* e : catalog.OfCategory(support)) {
    if (!IsCounter(*e)) continue;
    for (const CatalogEntry* m : catalog.OfCategory(category))
      if (e->size.x() >= m->size.x() + 0.02 && e->size.y() >= m->size.y() + 0.02) return;
    if (!widest || e->size.x() > widest->size.x()) widest = e;
  }
  MJNAV_FAIL("catalog " << catalog.name() << ": no " << category << " model fits on a " << support
                        << " counter (0.4-1.1 m high): the smallest " << category << ", '" << smallest->id
                        << "', is " << SizeText(smallest->size) << ", the widest counter"
                        << (widest ? ", '" + widest->id + "', is " + SizeText(widest->size) : std::string(" does not exist"))
                        << " (2 cm to spare each way needed)");
}

bool FurnishRoom(SceneSpec& spec, const Room& room, const Catalog& catalog,
                 const GeneratorParams& params, Rng& rng, std::string& problem) {
  RoomPlacer placer(spec, room, params.wall_thickness, params.grid.agent_radius);
  const Rect& in = placer.interior();
  auto fits_room = [&](const CatalogEntry& e) {
    double longest = std::max(e.size.x(), e.size.y()), shortest = std::min(e.size.x(), e.size.y());
    return e.size.z() + e.elevation <= params.wall_height - 0.15 &&
           longest <= std::max(in.width(), in.depth()) - 0.8 &&
           shortest <= std::min(in.width(), in.depth()) - 0.8;
  };
  for (const ItemRule& rule : RulesFor(room.type)) {
    int count = UniformIntInclusive(rng, rule.min_count, rule.max_count);
    for (int k = 0; k < count; ++k) {
      bool required = k < rule.min_count;
      const CatalogEntry* model = PickModel(catalog, rule.category, rng, fits_room);
      if (model == nullptr) {
        MJNAV_CHECK(!required, "catalog " << catalog.name() << ": no model of category "
                                          << rule.category << " fits a " << room.type << " of "
                                          << room.rect.width() << " x " << room.rect.depth()
                                          << " m (a default house needs Table, Exit, Couch, "
                                             "Refrigerator, Sink, TV, Microwave)");
        continue;
      }
      bool placed = false;
      if (rule.where == Placement::kOnTop) {
        if (required) CheckSomeModelFitsOn(catalog, rule.category, rule.support);
        // Stand it on a free support of the room, or on a new counter placed for it.
        const SceneObject* support = nullptr;
        for (const SceneObject& o : spec.objects) {
          bool taken = false;
          for (const SceneObject& other : spec.objects) taken = taken || other.support == o.id;
          if (o.room == room.id && o.category == rule.support && !taken && FitsOn(*model, o) &&
              IsCounter(catalog.Find(o.catalog_id)))
            support = &o;
        }
        if (support == nullptr) {
          const CatalogEntry* base = PickModel(catalog, rule.support, rng, [&](const CatalogEntry& e) {
            return fits_room(e) && IsCounter(e) && e.size.x() >= model->size.x() + 0.02 &&
                   e.size.y() >= model->size.y() + 0.02;
          });
          if (base && PlaceOnFloor(spec, placer, MakeObject(spec, *base, room.id), Placement::kWall, rng))
            support = &spec.objects.back();
        }
        if (support != nullptr) {
          SceneObject o = MakeObject(spec, *model, room.id);
          o.support = support->id;
          o.yaw_deg = support->yaw_deg;
          o.position = Eigen::Vector3d(support->position.x(), support->position.y(),
                                       support->position.z() + support->size.z() + 0.002);
          spec.objects.push_back(o);
          placed = true;
        }
      } else {
        placed = PlaceOnFloor(spec, placer, MakeObject(spec, *model, room.id), rule.where, rng);
      }
      if (!placed && required) {
        problem = std::string("no place for ") + rule.category + " '" + model->id + "' (" + SizeText(model->size) +
                  ") in " + room.type + " " + std::to_string(room.id) + " of " +
                  SizeText({room.rect.width(), room.rect.depth(), 0});
        return false;
      }
    }
  }
  return true;
}

}  // namespace

void GeneratorParams::Validate() const {
  MJNAV_CHECK(kind == "house" || kind == "kitchen" || kind == "living_room" || kind == "bedroom" ||
                  kind == "bathroom",
              "kind: '" << kind << "' is not one of house, kitchen, living_room, bedroom, bathroom");
  MJNAV_CHECK(min_rooms >= 3 && max_rooms <= 8 && min_rooms <= max_rooms,
              "rooms: " << min_rooms << ":" << max_rooms << " must satisfy 3 <= MIN <= MAX <= 8");
  MJNAV_CHECK(wall_height >= grid.agent_height + 0.3 && wall_height <= 5,
              "wall_height: " << wall_height << " must be in [agent_height + 0.3, 5] m");
  MJNAV_CHECK(style == kStyleFlat || style == kStyleRealistic,
              "style: '" << style << "' is not one of realistic, flat");
  MJNAV_CHECK(triangle_budget >= 12 && triangle_budget <= 1'000'000,
              "triangle_budget: " << triangle_budget << " must be in [12, 1000000]");
  grid.Validate();
}

int GeneratorParams::MinNavigableNodes() const {
  if (kind != "house") return 1;
  return static_cast<int>(std::ceil(150.0 * (0.5 / grid.cell) * (0.5 / grid.cell)));
}

double InteriorDoorWidth(const GridParams& grid) {
  return std::max(0.9, std::ceil((2 * grid.agent_radius + grid.cell + 0.1) / 0.1 - 1e-9) * 0.1);
}

bool GenerateLayout(const GeneratorParams& params, const Catalog& catalog, Rng& rng,
                    SceneSpec& spec, std::string* problem) {
  params.Validate();
  std::string problem_text;
  spec.kind = params.kind;
  spec.grid = params.grid;
  spec.wall_height = params.wall_height;
  spec.triangle_budget = params.triangle_budget;
  spec.catalog = catalog.name();
  spec.style = params.style;
  spec.rooms.clear();
  spec.walls.clear();
  spec.doors.clear();
  spec.windows.clear();
  spec.objects.clear();

  Rect footprint;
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
  if (!PlaceExteriorDoor(spec, footprint, catalog, params.wall_thickness, rng)) return false;
  if (spec.realistic()) PlaceWindows(spec, footprint);
  BuildWalls(spec, footprint, params.wall_thickness);
  for (const Room& room : spec.rooms)
    if (!FurnishRoom(spec, room, catalog, params, rng, problem_text)) {
      if (problem) *problem = problem_text;
      return false;
    }
  return true;
}

}  // namespace mjnav::scenes
