#pragma once
// Where to stand in an imported mesh: floor levels are horizontal surfaces with headroom.
// A floor slab of a BIM or CAD export has two faces; its underside has the slab's thickness
// above it, its top a storey's height: only the top is a floor. Open meshes and either winding
// work, as no normal direction is trusted.

#include <string>
#include <vector>

#include "scenes/mesh.h"

namespace mjnav::scenes {

struct FloorLevel {
  double z = 0;     ///< m
  double area = 0;  ///< m^2 of horizontal surface at this height with the headroom above it
};

/// Floor levels of `mesh` (z up): horizontal surfaces (2 cm height bins, measured on a grid of
/// cells at most 0.1 m wide) with at least `headroom` m free above them (up to the next
/// horizontal surface: a slab, a ceiling), levels holding at least 30% of the largest level's area,
/// at least `headroom` apart, by height. When the mesh has ceilings or roofs (floor covered by
/// any surface but a wall, a pitched roof too, of at least 20% of the largest level's area) only
/// covered surfaces count: a flat roof's top is no floor.
std::vector<FloorLevel> DetectFloorLevels(const Mesh& mesh, double headroom);

/// The level to stand on: `storey` (0 = the lowest) when >= 0, else the largest. Fails naming
/// the levels found when `storey` is out of range or there are none.
FloorLevel ChooseFloorLevel(const std::vector<FloorLevel>& levels, int storey, const std::string& where);

/// "0.00 m (86.2 m^2), 2.70 m (51.3 m^2)".
std::string DescribeFloorLevels(const std::vector<FloorLevel>& levels);

}  // namespace mjnav::scenes
