#pragma once
// The stages of the house generator (scenes/house_generator.h), each in its own file so that it
// can be tested on its own: the layout of rooms and interior doors (house_layout.cpp), windows
// and walls (house_walls.cpp), the exterior door and the furniture (house_furnishing.cpp), and
// the geometry of room edges they share. Internal to scenes/ and its tests.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/rng.h"
#include "scenes/catalog.h"
#include "scenes/house_generator.h"
#include "scenes/scene_spec.h"

namespace mjnav::scenes::house {

inline constexpr double kModule = 0.5;      // room corners and door centres lie on this lattice
inline constexpr double kMinRoomSide = 2.5;  // m
inline constexpr double kDoorMargin = 0.3;   // m between a door opening and a room corner
inline constexpr double kObjectGap = 0.05;   // m between neighbouring objects
inline constexpr double kReachDistance = 0.75;  // m: every object has free floor this close

inline double Snap(double x) { return std::round(x / kModule) * kModule; }
inline double Snap5cm(double x) { return std::round(x / 0.05) * 0.05; }

// A room edge on a wall line: the line is x = fixed (along_x false) or y = fixed.
struct Edge {
  bool along_x = true;
  double fixed = 0;
  double lo = 0, hi = 0;
  Eigen::Vector2d inward = Eigen::Vector2d::Zero();  // towards the room
};

// Yaw that turns a model's front (+y) along `inward` (an axis direction).
double YawFacing(const Eigen::Vector2d& inward);
/// The four edges of `r`, each with its inward normal.
std::vector<Edge> EdgesOf(const Rect& r);
bool Near(double a, double b);
// Whether the edge lies on the house's outline.
bool OnOutside(const Edge& e, const Rect& footprint);
/// The stretch two rooms share, seen from `a`; none when they only touch at a corner.
std::optional<Edge> SharedEdge(const Rect& a, const Rect& b);
// Door centres on the module lattice that keep `width` clear of the edge's ends.
std::vector<double> DoorCenters(const Edge& e, double width);
Rgba Hsv(double h, double s, double v);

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

// Stages 1 and 2 (house_layout.cpp): the footprint, its rooms (types and colours) and the
// interior doors that connect them all, bathrooms as leaves. False when this attempt's draws
// do not fit; `footprint` receives the house's outline.
bool LayOutRooms(const GeneratorParams& params, Rng& rng, SceneSpec& spec, Rect& footprint);

// Stage 2 (house_furnishing.cpp): the exterior door, an opening in an outside wall with a
// closed door model in it (the Exit).
bool PlaceExteriorDoor(SceneSpec& spec, const Rect& footprint, const Catalog& catalog, double wall_thickness, Rng& rng);
// Stages 2b and 3 (house_walls.cpp).
void PlaceWindows(SceneSpec& spec, const Rect& footprint);
void BuildWalls(SceneSpec& spec, const Rect& footprint, double thickness);
// Stage 4 (house_furnishing.cpp): the room's furniture by its type's rules; false with
// `problem` when a required item found no place.
bool FurnishRoom(SceneSpec& spec, const Room& room, const Catalog& catalog, const GeneratorParams& params, Rng& rng,
                 std::string& problem);

}  // namespace mjnav::scenes::house
