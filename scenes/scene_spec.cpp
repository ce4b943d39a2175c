#include "scenes/scene_spec.h"

#include <cmath>

#include "core/error.h"
#include "core/limits.h"
#include "core/path_name.h"
#include "scenes/category.h"

namespace mjnav::scenes {
namespace {

Json ColorJson(const Rgba& c) { return {c[0], c[1], c[2], c[3]}; }

Rgba ReadColor(const JsonField& f) {
  if (f.Size() != 4) f.Fail("must be [r, g, b, a]");
  Rgba c;
  for (int k = 0; k < 4; ++k) {
    double v = f[k].Number();
    if (v < 0 || v > 1) f[k].Fail("colour components must be in [0, 1]");
    c[k] = static_cast<float>(v);
  }
  return c;
}

Eigen::Vector2d ReadVec2(const JsonField& f) {
  if (f.Size() != 2) f.Fail("must be [x, y]");
  return {f[0].NumberIn(-kMaxSceneExtent, kMaxSceneExtent),
          f[1].NumberIn(-kMaxSceneExtent, kMaxSceneExtent)};
}

Eigen::Vector3d ReadVec3(const JsonField& f) {
  if (f.Size() != 3) f.Fail("must have 3 numbers");
  return {f[0].NumberIn(-kMaxSceneExtent, kMaxSceneExtent),
          f[1].NumberIn(-kMaxSceneExtent, kMaxSceneExtent),
          f[2].NumberIn(-kMaxSceneExtent, kMaxSceneExtent)};
}

Rect ReadRect(const JsonField& f) {
  if (f.Size() != 4) f.Fail("must be [x0, y0, x1, y1]");
  const double e = kMaxSceneExtent / 2;  // so that a room is at most kMaxSceneExtent wide
  Rect r{f[0].NumberIn(-e, e), f[1].NumberIn(-e, e), f[2].NumberIn(-e, e), f[3].NumberIn(-e, e)};
  if (!(r.x1 > r.x0 && r.y1 > r.y0)) f.Fail("must have x1 > x0 and y1 > y0");
  return r;
}

bool IsRoomType(const std::string& t) {
  return t == "kitchen" || t == "living_room" || t == "bedroom" || t == "bathroom" ||
         t == "hallway";
}

}  // namespace

Eigen::Vector2d SceneObject::FootprintSize() const {
  int quarter = static_cast<int>(std::lround(yaw_deg / 90.0));
  bool swapped = (quarter % 2 + 2) % 2 == 1;
  return swapped ? Eigen::Vector2d(size.y(), size.x()) : Eigen::Vector2d(size.x(), size.y());
}

Rect SceneObject::Footprint() const {
  Eigen::Vector2d s = FootprintSize();
  return {position.x() - s.x() / 2, position.y() - s.y() / 2, position.x() + s.x() / 2,
          position.y() + s.y() / 2};
}

Rect SceneSpec::Bounds() const {
  bool any = false;
  Rect b;
  auto grow = [&](double x, double y) {
    if (!any) b = {x, y, x, y};
    b.x0 = std::min(b.x0, x);
    b.y0 = std::min(b.y0, y);
    b.x1 = std::max(b.x1, x);
    b.y1 = std::max(b.y1, y);
    any = true;
  };
  for (const Room& r : rooms) {
    grow(r.rect.x0, r.rect.y0);
    grow(r.rect.x1, r.rect.y1);
  }
  for (const Wall& w : walls) {
    grow(w.a.x(), w.a.y());
    grow(w.b.x(), w.b.y());
  }
  for (const SceneObject& o : objects) {
    Rect f = o.Footprint();
    grow(f.x0, f.y0);
    grow(f.x1, f.y1);
  }
  return b;
}

Json SceneSpec::ToJson() const {
  Json j;
  j["format"] = "mjnav-scene";
  j["version"] = 1;
  j["name"] = name;
  j["kind"] = kind;
  j["seed"] = seed;
  j["catalog"] = catalog;
  // Written only when not flat, so scenes generated before styles existed keep their bytes.
  if (style != kStyleFlat) j["style"] = style;
  j["triangle_budget"] = triangle_budget;
  j["grid"] = grid.ToJson();
  j["wall_height"] = wall_height;
  j["rooms"] = Json::array();
  for (const Room& r : rooms)
    j["rooms"].push_back({{"id", r.id},
                          {"type", r.type},
                          {"rect", {r.rect.x0, r.rect.y0, r.rect.x1, r.rect.y1}},
                          {"floor_color", ColorJson(r.floor_color)},
                          {"wall_color", ColorJson(r.wall_color)}});
  j["walls"] = Json::array();
  for (const Wall& w : walls) {
    Json wall = {{"a", {w.a.x(), w.a.y()}},
                 {"b", {w.b.x(), w.b.y()}},
                 {"thickness", w.thickness},
                 {"height", w.height},
                 {"room", w.room},
                 {"color", ColorJson(w.color)}};
    if (w.base != 0) wall["base"] = w.base;
    j["walls"].push_back(wall);
  }
  j["doors"] = Json::array();
  for (const Door& d : doors)
    j["doors"].push_back({{"center", {d.center.x(), d.center.y()}},
                          {"along_x", d.along_x},
                          {"width", d.width},
                          {"height", d.height},
                          {"rooms", {d.rooms[0], d.rooms[1]}},
                          {"exterior", d.exterior}});
  if (!windows.empty()) {
    j["windows"] = Json::array();
    for (const Window& w : windows)
      j["windows"].push_back({{"center", {w.center.x(), w.center.y()}},
                              {"along_x", w.along_x},
                              {"width", w.width},
                              {"sill", w.sill},
                              {"top", w.top},
                              {"room", w.room},
                              {"outward", {w.outward.x(), w.outward.y()}}});
  }
  j["objects"] = Json::array();
  for (const SceneObject& o : objects)
    j["objects"].push_back({{"id", o.id},
                            {"category", o.category},
                            {"catalog_id", o.catalog_id},
                            {"name", o.name},
                            {"room", o.room},
                            {"position", {o.position.x(), o.position.y(), o.position.z()}},
                            {"yaw_deg", o.yaw_deg},
                            {"size", {o.size.x(), o.size.y(), o.size.z()}},
                            {"support", o.support},
                            {"creator", o.creator},
                            {"license", o.license}});
  if (has_import)
    j["import"] = {{"file", import.file},
                   {"up", import.up},
                   {"scale", import.scale},
                   {"floor_z", import.floor_z},
                   {"storey", import.storey},
                   {"exclude", import.exclude},
                   {"objects_file", import.objects_file}};
  return j;
}

SceneSpec SceneSpec::FromJson(const Json& doc, const std::string& file) {
  JsonField root(doc, file);
  root.AllowOnly({"format", "version", "name", "kind", "seed", "catalog", "style",
                  "triangle_budget", "grid", "wall_height", "rooms", "walls", "doors", "windows",
                  "objects", "import"});
  if (root["format"].String() != "mjnav-scene") root["format"].Fail("must be \"mjnav-scene\"");
  if (root["version"].Int() != 1) root["version"].Fail("unsupported version (this mjnav reads 1)");
  SceneSpec s;
  s.name = root["name"].String();
  CheckFileName(s.name, file + ": name");
  s.kind = root["kind"].String();
  if (s.kind != "house" && s.kind != "imported" && !IsRoomType(s.kind))
    root["kind"].Fail("unknown kind '" + s.kind + "'");
  s.seed = root["seed"].UInt64();
  s.catalog = root["catalog"].String();
  if (root.Has("style")) {
    s.style = root["style"].String();
    if (s.style != kStyleFlat && s.style != kStyleRealistic)
      root["style"].Fail("must be \"flat\" or \"realistic\"");
  }
  s.triangle_budget = root["triangle_budget"].Int(12, 1000000);
  s.grid = GridParams::FromJson(root["grid"]);
  s.wall_height = root["wall_height"].PositiveNumber();
  if (s.wall_height > 100) root["wall_height"].Fail("must be at most 100 m");

  JsonField rooms = root["rooms"];
  for (size_t k = 0; k < rooms.Size(); ++k) {
    JsonField f = rooms[k];
    f.AllowOnly({"id", "type", "rect", "floor_color", "wall_color"});
    Room r;
    r.id = f["id"].Int();
    if (r.id != static_cast<int>(k)) f["id"].Fail("must equal the room's index " + std::to_string(k));
    r.type = f["type"].String();
    if (!IsRoomType(r.type)) f["type"].Fail("unknown room type '" + r.type + "'");
    r.rect = ReadRect(f["rect"]);
    r.floor_color = ReadColor(f["floor_color"]);
    r.wall_color = ReadColor(f["wall_color"]);
    s.rooms.push_back(r);
  }
  const int num_rooms = static_cast<int>(s.rooms.size());
  auto check_room = [&](const JsonField& f, bool allow_outside) {
    int room = f.Int();
    if (room < (allow_outside ? -1 : 0) || room >= num_rooms)
      f.Fail("room " + std::to_string(room) + " does not exist");
    return room;
  };
  JsonField walls = root["walls"];
  for (size_t k = 0; k < walls.Size(); ++k) {
    JsonField f = walls[k];
    f.AllowOnly({"a", "b", "thickness", "height", "room", "color", "base"});
    Wall w;
    w.a = ReadVec2(f["a"]);
    w.b = ReadVec2(f["b"]);
    if ((w.a - w.b).norm() < 1e-6) f["b"].Fail("wall has zero length");
    w.thickness = f["thickness"].NumberIn(1e-3, kMaxModelSize);
    w.height = f["height"].NumberIn(1e-3, kMaxModelSize);
    w.room = check_room(f["room"], true);
    w.color = ReadColor(f["color"]);
    if (f.Has("base")) w.base = f["base"].NumberIn(0, kMaxModelSize);
    s.walls.push_back(w);
  }
  JsonField doors = root["doors"];
  for (size_t k = 0; k < doors.Size(); ++k) {
    JsonField f = doors[k];
    f.AllowOnly({"center", "along_x", "width", "height", "rooms", "exterior"});
    Door d;
    d.center = ReadVec2(f["center"]);
    d.along_x = f["along_x"].Bool();
    d.width = f["width"].NumberIn(1e-3, kMaxModelSize);
    d.height = f["height"].NumberIn(1e-3, kMaxModelSize);
    if (f["rooms"].Size() != 2) f["rooms"].Fail("must name 2 rooms");
    d.rooms[0] = check_room(f["rooms"][0], false);
    d.rooms[1] = check_room(f["rooms"][1], true);
    d.exterior = f["exterior"].Bool();
    s.doors.push_back(d);
  }
  if (root.Has("windows")) {
    JsonField windows = root["windows"];
    for (size_t k = 0; k < windows.Size(); ++k) {
      JsonField f = windows[k];
      f.AllowOnly({"center", "along_x", "width", "sill", "top", "room", "outward"});
      Window w;
      w.center = ReadVec2(f["center"]);
      w.along_x = f["along_x"].Bool();
      w.width = f["width"].NumberIn(1e-3, kMaxModelSize);
      w.sill = f["sill"].NumberIn(0, kMaxModelSize);
      w.top = f["top"].NumberIn(0, kMaxModelSize);
      if (w.top <= w.sill) f["top"].Fail("must be above the sill");
      w.room = check_room(f["room"], false);
      w.outward = ReadVec2(f["outward"]);
      if (std::fabs(w.outward.norm() - 1) > 1e-6) f["outward"].Fail("must be a unit vector");
      s.windows.push_back(w);
    }
  }
  JsonField objects = root["objects"];
  for (size_t k = 0; k < objects.Size(); ++k) {
    JsonField f = objects[k];
    f.AllowOnly({"id", "category", "catalog_id", "name", "room", "position", "yaw_deg", "size",
                 "support", "creator", "license"});
    SceneObject o;
    o.id = f["id"].Int();
    if (o.id != static_cast<int>(k)) f["id"].Fail("must equal the object's index " + std::to_string(k));
    o.category = f["category"].String();
    // Imported meshes hold objects of no known category too (an IFC treadmill).
    if (!IsCategory(o.category) && !(s.kind == "imported" && o.category.empty()))
      f["category"].Fail("unknown category '" + o.category + "'");
    o.catalog_id = f["catalog_id"].String();
    o.name = f["name"].String();
    o.room = check_room(f["room"], true);
    o.position = ReadVec3(f["position"]);
    o.yaw_deg = f["yaw_deg"].NumberIn(-3600, 3600);
    if (std::fabs(std::remainder(o.yaw_deg, 90.0)) > 1e-9) f["yaw_deg"].Fail("must be a multiple of 90");
    JsonField size = f["size"];
    if (size.Size() != 3) size.Fail("must be [width, depth, height]");
    o.size = {size[0].NumberIn(1e-3, kMaxModelSize), size[1].NumberIn(1e-3, kMaxModelSize),
              size[2].NumberIn(1e-3, kMaxModelSize)};
    o.support = f["support"].Int();
    if (o.support < -1 || o.support >= static_cast<int>(k))
      f["support"].Fail("must be -1 or an earlier object's id");
    o.creator = f["creator"].String();
    o.license = f["license"].String();
    s.objects.push_back(o);
  }
  if (root.Has("import")) {
    JsonField f = root["import"];
    f.AllowOnly({"file", "up", "scale", "floor_z", "storey", "exclude", "objects_file"});
    s.has_import = true;
    s.import.file = f["file"].String();
    s.import.up = f["up"].String();
    if (s.import.up != "y" && s.import.up != "z") f["up"].Fail("must be \"y\" or \"z\"");
    s.import.scale = f["scale"].NumberIn(1e-6, 1e6);
    s.import.floor_z = f["floor_z"].NumberIn(-kMaxSceneExtent, kMaxSceneExtent);
    // Written since floors are found by headroom; older scene.json files have none of them.
    if (f.Has("storey")) s.import.storey = f["storey"].Int(-1, 1000);
    if (f.Has("exclude")) s.import.exclude = f["exclude"].String();
    if (f.Has("objects_file")) s.import.objects_file = f["objects_file"].String();
  }
  return s;
}

SceneSpec ReadSceneSpec(const std::filesystem::path& file) {
  return SceneSpec::FromJson(ReadJsonFile(file), file.string());
}

}  // namespace mjnav::scenes
