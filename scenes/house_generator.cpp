#include "scenes/house_generator.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "scenes/house_parts.h"

namespace mjnav::scenes {

using namespace house;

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
  if (!LayOutRooms(params, rng, spec, footprint)) return false;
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
