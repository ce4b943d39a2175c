#include "scenes/geom_names.h"

#include <cctype>
#include <cstdlib>

namespace mjnav::scenes {

std::string ObjectGeomName(int object_id, const std::string& category, int part) {
  std::string slug;
  for (char c : category) slug += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return "obj" + std::to_string(object_id) + "_" + slug + "_p" + std::to_string(part);
}

std::string WallGeomName(int wall) { return "wall" + std::to_string(wall); }
std::string FloorGeomName(int room) { return "floor" + std::to_string(room); }
std::string WindowBackdropGeomName(int window) { return "window" + std::to_string(window) + "_outside"; }
std::string DoorBackdropGeomName(int door) { return "door" + std::to_string(door) + "_outside"; }
bool IsBackdropGeom(const std::string& name) {
  static const std::string kSuffix = "_outside";
  return name.size() > kSuffix.size() && name.compare(name.size() - kSuffix.size(), kSuffix.size(), kSuffix) == 0;
}
std::string StructureGeomName(int part) { return "structure_p" + std::to_string(part); }

int ObjectIdOfGeom(const std::string& name) {
  if (name.rfind("obj", 0) != 0 || name.size() < 4 || !std::isdigit(static_cast<unsigned char>(name[3])))
    return -1;
  return std::atoi(name.c_str() + 3);
}

}  // namespace mjnav::scenes
