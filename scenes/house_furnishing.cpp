// The house generator's exterior door and stage 4, the furniture (scenes/house_parts.h): each
// room type's items against walls, in free space and on top of others, without overlap and with
// free floor within reach of each.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <functional>
#include <map>
#include <type_traits>

#include "core/error.h"
#include "scenes/category.h"
#include "scenes/house_parts.h"

namespace mjnav::scenes::house {
namespace {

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

}  // namespace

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

}  // namespace mjnav::scenes::house
