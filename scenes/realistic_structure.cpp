#include "scenes/realistic_structure.h"

#include <algorithm>
#include <map>

#include <Eigen/Geometry>

#include "core/error.h"
#include "scenes/geom_names.h"
#include "scenes/mjcf_text.h"
#include "scenes/surface_textures.h"

namespace fs = std::filesystem;

namespace mjnav::scenes {
namespace {

constexpr double kBackdropGap = 0.05;  // m between a wall's outer face and the backdrop
// Cameras look horizontally; a vertical field of view up to 120 degrees sees this far up or
// down per metre beyond a window.
constexpr double kMaxTanHalfFovY = 1.74;

// The material's colour brightened a little: the textures are light grey, and MuJoCo
// multiplies them by the material colour.
Rgba UnderTexture(const Rgba& c) {
  Rgba out = c;
  for (int k = 0; k < 3; ++k) out[k] = std::min(1.f, c[k] * 1.15f);
  return out;
}

// Appends a box (columns of `axes`: its unit local axes; `half`: half sizes) with texture
// coordinates from world positions, `tile` metres per texture: walls side by side continue
// one pattern, and vertical faces keep the texture upright.
void AppendBox(MeshPart& part, const Eigen::Vector3d& centre, const Eigen::Matrix3d& axes,
               const Eigen::Vector3d& half, double tile) {
  for (int k = 0; k < 3; ++k)
    for (int sign : {1, -1}) {
      const Eigen::Vector3d n = sign * axes.col(k);
      Eigen::Vector3d a = axes.col((k + 1) % 3) * half[(k + 1) % 3];
      Eigen::Vector3d b = axes.col((k + 2) % 3) * half[(k + 2) % 3];
      if (sign < 0) std::swap(a, b);  // keep a x b along n: counter-clockwise from outside
      const Eigen::Vector3d face = centre + n * half[k];
      const Eigen::Vector3d corners[4] = {face - a - b, face + a - b, face + a + b, face - a + b};
      const bool horizontal = std::abs(n.z()) > 0.5;
      const Eigen::Vector3d across = horizontal ? Eigen::Vector3d::UnitX()
                                                : Eigen::Vector3d::UnitZ().cross(n).normalized();
      const uint32_t first = static_cast<uint32_t>(part.vertices.size());
      for (const Eigen::Vector3d& p : corners) {
        part.vertices.push_back(p.cast<float>());
        const double u = p.dot(across), v = horizontal ? p.y() : p.z();
        part.uvs.push_back(Eigen::Vector2f(float(u / tile), float(v / tile)));
      }
      part.indices.insert(part.indices.end(), {first, first + 1, first + 2, first, first + 2, first + 3});
    }
}

void AppendWall(MeshPart& part, const Wall& w, double tile) {
  const Eigen::Vector2d d2 = (w.b - w.a).normalized();
  Eigen::Matrix3d axes;
  axes.col(0) = Eigen::Vector3d(d2.x(), d2.y(), 0);
  axes.col(1) = Eigen::Vector3d(-d2.y(), d2.x(), 0);
  axes.col(2) = Eigen::Vector3d::UnitZ();
  const Eigen::Vector2d mid = (w.a + w.b) / 2;
  AppendBox(part, Eigen::Vector3d(mid.x(), mid.y(), w.base + w.height / 2), axes,
            Eigen::Vector3d((w.b - w.a).norm() / 2, w.thickness / 2, w.height / 2), tile);
}

}  // namespace

std::vector<std::string> WriteSurfaceTextures(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir / "textures", ec);
  MJNAV_CHECK(!ec, (dir / "textures").string() << ": cannot create: " << ec.message());
  std::vector<std::string> written;
  for (const SurfaceTexture& t : SurfaceTextures()) {
    DrawSurfaceTexture(t.surface).WritePng(dir / "textures" / (t.name + ".png"));
    written.push_back("textures/" + t.name + ".png");
  }
  return written;
}

RealisticStructure BuildRealisticStructure(const SceneSpec& spec) {
  RealisticStructure out;
  for (const SurfaceTexture& t : SurfaceTextures())
    out.assets += "    <texture name=\"" + t.name + "\" type=\"2d\" file=\"" + t.name + ".png\"/>\n";
  // Boxes map a 2d texture onto their local x-y faces (texuniform: in metres); meshes use
  // their own coordinates.
  auto material = [&](const std::string& name, Surface surface, const Rgba& color,
                      const std::string& extra = "") {
    const SurfaceTexture& t = SurfaceTextureOf(surface);
    out.assets += "    <material name=\"" + name + "\" texture=\"" + t.name + "\" texuniform=\"" +
                  (surface == Surface::kOutside ? "false" : "true") + "\" texrepeat=\"" +
                  Vec({1 / t.metres, 1 / t.metres}) + "\" rgba=\"" + ColorAttr(color) + "\"" +
                  extra + "/>\n";
  };
  auto add_mesh = [&](const std::string& name, MeshPart part, const std::string& material_name) {
    out.assets += "    <mesh name=\"" + name + "\" file=\"" + name + ".obj\"/>\n";
    out.geoms += "    <geom name=\"" + name + "\" type=\"mesh\" mesh=\"" + name + "\" material=\"" +
                 material_name + "\"/>\n";
    out.meshes.emplace_back(name, std::move(part));
  };

  const double h = spec.wall_height;
  const double plaster = SurfaceTextureOf(Surface::kPlaster).metres;
  for (const Room& r : spec.rooms) {
    const std::string id = std::to_string(r.id);
    const bool tiled = r.type == "kitchen" || r.type == "bathroom";
    material("floor" + id, tiled ? Surface::kTiles : Surface::kWood, UnderTexture(r.floor_color));
    material("walls" + id, Surface::kPlaster, UnderTexture(r.wall_color));
    const double cx = (r.rect.x0 + r.rect.x1) / 2, cy = (r.rect.y0 + r.rect.y1) / 2;
    const std::string half = Vec({r.rect.width() / 2, r.rect.depth() / 2, 0.01});
    out.geoms += "    <geom name=\"" + FloorGeomName(r.id) + "\" type=\"box\" pos=\"" +
                 Vec({cx, cy, -0.01}) + "\" size=\"" + half + "\" material=\"floor" + id + "\"/>\n";
    // A ceiling reaches no higher than 1 cm above the walls, so the renderer's room portals
    // still treat it as hidden behind them.
    out.geoms += "    <geom name=\"ceiling" + id + "\" type=\"box\" group=\"3\" pos=\"" +
                 Vec({cx, cy, h + 0.005}) + "\" size=\"" +
                 Vec({r.rect.width() / 2, r.rect.depth() / 2, 0.005}) + "\" material=\"ceiling\"/>\n";
    // A square panel: MuJoCo draws a cylinder with hundreds of triangles.
    out.geoms += "    <geom name=\"lamp" + id + "\" type=\"box\" group=\"3\" pos=\"" +
                 Vec({cx, cy, h - 0.01}) + "\" size=\"0.2 0.2 0.01\" material=\"lamp\"/>\n";
    out.lights += "    <light name=\"lamp" + id + "\" pos=\"" + Vec({cx, cy, h - 0.05}) +
                  "\" dir=\"0 0 -1\" cutoff=\"85\" exponent=\"1\" attenuation=\"1 0 0.03\" "
                  "diffuse=\"0.55 0.53 0.5\" specular=\"0.05 0.05 0.05\" castshadow=\"false\"/>\n";
    MeshPart walls;
    for (const Wall& w : spec.walls)
      if (w.room == r.id) AppendWall(walls, w, plaster);
    if (!walls.indices.empty()) add_mesh("room" + id + "_walls", std::move(walls), "walls" + id);
  }
  MeshPart outer;
  Rgba outside_color = {0.82f, 0.8f, 0.76f, 1.f};
  double thickness = 0.01;
  for (const Wall& w : spec.walls) {
    thickness = std::max(thickness, 2 * w.thickness);
    if (w.room >= 0) continue;
    AppendWall(outer, w, plaster);
    outside_color = w.color;
  }
  if (!outer.indices.empty()) {
    material("outer_walls", Surface::kPlaster, UnderTexture(outside_color));
    add_mesh("outer_walls", std::move(outer), "outer_walls");
  }
  // Lamps light downwards only: a little emission keeps ceilings from looking black.
  material("ceiling", Surface::kPlaster, {0.97f, 0.96f, 0.93f, 1.f}, " emission=\"0.25\"");
  out.assets += "    <material name=\"lamp\" rgba=\"1 0.97 0.9 1\" emission=\"1\"/>\n";
  material("outside", Surface::kOutside, {1.f, 1.f, 1.f, 1.f}, " emission=\"1\"");

  // Behind every opening onto the outside (windows, and the gaps around the exit door), a
  // bright backdrop close to the wall, wide enough that even a grazing line of sight through
  // the opening lands on it: depth has a return everywhere inside the house. It stays below
  // the top of the walls, so room portals cull it like anything else outside the room.
  const Rect house = spec.Bounds();
  const Eigen::Vector2d centre((house.x0 + house.x1) / 2, (house.y0 + house.y1) / 2);
  auto backdrop = [&](const std::string& name, const Eigen::Vector2d& at, bool along_x,
                      const Eigen::Vector2d& outward, double width, double z0, double z1) {
    const double reach = kBackdropGap + thickness;  // from the inner face to the backdrop
    const Eigen::Vector2d c = at + outward * (thickness / 2 + kBackdropGap);
    const Eigen::Vector2d wall_dir = along_x ? Eigen::Vector2d(1, 0) : Eigen::Vector2d(0, 1);
    const double half_width = width / 2 * (1 + 2 * reach / thickness) + 0.05;
    // Not below the floor: the scene's mesh export (and habitat-sim) keep the house's floor
    // its lowest surface.
    const double bottom = std::max(z0 - reach * kMaxTanHalfFovY - 0.05, -0.02);
    const double top = std::min(z1 + reach * kMaxTanHalfFovY + 0.05, spec.wall_height);
    out.geoms += "    <geom name=\"" + name + "\" type=\"box\" pos=\"" +
                 Vec({c.x(), c.y(), (bottom + top) / 2}) + "\" xyaxes=\"" +
                 Vec({wall_dir.x(), wall_dir.y(), 0, 0, 0, 1}) + "\" size=\"" +
                 Vec({half_width, (top - bottom) / 2, 0.01}) + "\" material=\"outside\"/>\n";
  };
  for (size_t k = 0; k < spec.windows.size(); ++k) {
    const Window& w = spec.windows[k];
    backdrop(WindowBackdropGeomName(int(k)), w.center, w.along_x, w.outward, w.width,
             w.sill, w.top);
  }
  for (size_t k = 0; k < spec.doors.size(); ++k) {
    const Door& d = spec.doors[k];
    if (!d.exterior) continue;
    Eigen::Vector2d outward = Eigen::Vector2d::Zero();
    const int axis = d.along_x ? 1 : 0;
    outward[axis] = d.center[axis] >= centre[axis] ? 1 : -1;
    backdrop(DoorBackdropGeomName(int(k)), d.center, d.along_x, outward, d.width, 0,
             d.height);
  }
  return out;
}

}  // namespace mjnav::scenes
