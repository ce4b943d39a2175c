#pragma once
// Names of the geoms in a scene's MJCF. They carry the object id and category, so a geom
// id of the compiled model maps back to its object (segmentation, maps, visibility).

#include <string>

namespace mjnav::scenes {

/// "obj12_refrigerator_p3": part 3 of object 12.
std::string ObjectGeomName(int object_id, const std::string& category, int part);
std::string WallGeomName(int wall);
std::string FloorGeomName(int room);
/// The bright backdrop behind window `k` or the exterior door `k` of a realistic house
/// ("window3_outside"): outside the walls, wider than its opening.
std::string WindowBackdropGeomName(int window);
std::string DoorBackdropGeomName(int door);
/// Whether a geom is such a backdrop (not a wall: plans leave it out).
bool IsBackdropGeom(const std::string& geom_name);
/// Parts of an imported mesh (structure: walls, floor, ceiling, built-in furniture).
std::string StructureGeomName(int part);

/// Object id of a geom named by ObjectGeomName, or -1 for structure, walls and floors.
int ObjectIdOfGeom(const std::string& geom_name);

}  // namespace mjnav::scenes
