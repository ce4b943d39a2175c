#pragma once
// Names of the geoms in a scene's MJCF. They carry the object id and category, so a geom
// id of the compiled model maps back to its object (segmentation, maps, visibility).

#include <string>

namespace mjnav::scenes {

/// "obj12_refrigerator_p3": part 3 of object 12.
std::string ObjectGeomName(int object_id, const std::string& category, int part);
std::string WallGeomName(int wall);
std::string FloorGeomName(int room);
/// Parts of an imported mesh (structure: walls, floor, ceiling, built-in furniture).
std::string StructureGeomName(int part);

/// Object id of a geom named by ObjectGeomName, or -1 for structure, walls and floors.
int ObjectIdOfGeom(const std::string& geom_name);

}  // namespace mjnav::scenes
