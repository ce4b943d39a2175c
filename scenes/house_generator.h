#pragma once
// Lays out houses and single rooms: rooms, doors, walls, furniture (ProcTHOR's stage order:
// structure, doors, walls, floor objects). Pure geometry and bookkeeping; the scene builder
// compiles the result and checks it on the real navigation grid.

#include <string>

#include "core/nav_graph.h"
#include "core/rng.h"
#include "scenes/catalog.h"
#include "scenes/scene_spec.h"

namespace mjnav::scenes {

struct GeneratorParams {
  std::string kind = "house";  ///< house, kitchen, living_room, bedroom, bathroom
  int min_rooms = 3;           ///< houses only
  int max_rooms = 8;
  GridParams grid;
  double wall_height = 2.5;
  double wall_thickness = 0.1;
  int triangle_budget = 1500;  ///< per model
  std::string style = kStyleRealistic;  ///< kStyleRealistic (windows) or kStyleFlat

  void Validate() const;
  /// Fewest navigable nodes a house must have: 150 at 0.5 m, scaled with the cell area;
  /// no minimum for single rooms.
  int MinNavigableNodes() const;
};

/// Door opening width that always leaves a lattice point with the agent's clearance inside it.
double InteriorDoorWidth(const GridParams& grid);

/// One layout attempt. Throws mjnav::Error when the catalog lacks a required category or a
/// required model can never fit (a TV wider than every counter); returns false (and leaves
/// `out` unspecified) when this attempt's random draws did not fit, saying why in `problem`
/// when it knows.
bool GenerateLayout(const GeneratorParams& params, const Catalog& catalog, Rng& rng,
                    SceneSpec& out, std::string* problem = nullptr);

}  // namespace mjnav::scenes
