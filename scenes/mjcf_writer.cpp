#include "scenes/mjcf_writer.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <set>

#include "core/atomic_file.h"
#include "core/error.h"
#include "scenes/geom_names.h"
#include "scenes/mjcf_text.h"
#include "scenes/realistic_structure.h"
#include "scenes/texture_decode.h"

namespace fs = std::filesystem;

namespace mjnav::scenes {
namespace {

std::string Slug(const std::string& id) {
  std::string s;
  for (char c : id) {
    unsigned char u = static_cast<unsigned char>(c);
    s += std::isalnum(u) ? static_cast<char>(std::tolower(u)) : '_';
  }
  return s;
}

std::string EscapeXml(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

std::map<std::string, PreparedModel> PrepareModels(const SceneSpec& spec, const Catalog& catalog,
                                                   const ModelOptions& model_options) {
  ModelOptions options = model_options;
  options.textured = spec.realistic();
  std::map<std::string, PreparedModel> models;
  std::set<std::string> slugs;
  for (const SceneObject& o : spec.objects) {
    if (models.count(o.catalog_id)) continue;
    const CatalogEntry& entry = catalog.Find(o.catalog_id);
    PreparedModel p;
    p.mesh = LoadModel(catalog, entry, options);
    p.size = entry.size;
    p.slug = Slug(entry.id);
    for (int k = 2; slugs.count(p.slug); ++k) p.slug = Slug(entry.id) + "_" + std::to_string(k);
    slugs.insert(p.slug);
    models.emplace(o.catalog_id, std::move(p));
  }
  return models;
}

std::vector<std::string> WriteMjcf(const SceneSpec& spec,
                                   const std::map<std::string, PreparedModel>& models,
                                   const Mesh& structure, const fs::path& dir) {
  std::vector<std::string> written;
  std::error_code ec;
  fs::create_directories(dir / "meshes", ec);
  MJNAV_CHECK(!ec, (dir / "meshes").string() << ": cannot create: " << ec.message());

  std::string assets, bodies;
  auto write_part = [&](const std::string& file, const MeshPart& part) {
    WriteFileAtomic(dir / "meshes" / file, PartToObj(part));
    written.push_back("meshes/" + file);
  };
  const bool realistic = spec.realistic() && structure.parts.empty();
  RealisticStructure parts;
  if (realistic) {
    parts = BuildRealisticStructure(spec);
    for (const auto& [name, part] : parts.meshes) write_part(name + ".obj", part);
    for (const std::string& file : WriteSurfaceTextures(dir)) written.push_back(file);
  }
  // Catalog models: one mesh file and material per part, shared by every object using it;
  // textured parts (realistic style) with their image in textures/.
  for (const auto& [id, model] : models) {
    for (size_t k = 0; k < model.mesh.parts.size(); ++k) {
      const MeshPart& part = model.mesh.parts[k];
      const std::string name = model.slug + "_p" + std::to_string(k);
      write_part(name + ".obj", part);
      std::string texture;
      if (realistic && !part.texture.empty() && !part.uvs.empty()) {
        WriteTexturePng(part.texture, dir / "textures" / (name + ".png"));
        written.push_back("textures/" + name + ".png");
        assets += "    <texture name=\"" + name + "\" type=\"2d\" file=\"" + name + ".png\"/>\n";
        texture = " texture=\"" + name + "\"";
      }
      assets += "    <material name=\"" + name + "\"" + texture + " rgba=\"" + ColorAttr(part.color) + "\"/>\n";
      assets += "    <mesh name=\"" + name + "\" file=\"" + name + ".obj\"/>\n";
    }
  }
  // Objects scaled away from their catalog size (doors fitted to their opening) get their
  // own scaled mesh assets over the same files.
  for (const SceneObject& o : spec.objects) {
    const PreparedModel& model = models.at(o.catalog_id);
    Eigen::Vector3d scale = o.size.cwiseQuotient(model.size);
    bool scaled = (scale - Eigen::Vector3d::Ones()).cwiseAbs().maxCoeff() > 1e-9;
    std::string body = "    <body name=\"obj" + std::to_string(o.id) + "\" pos=\"" +
                       Vec({o.position.x(), o.position.y(), o.position.z()}) + "\" euler=\"0 0 " +
                       Num(o.yaw_deg) + "\">\n";
    for (size_t k = 0; k < model.mesh.parts.size(); ++k) {
      std::string mesh = model.slug + "_p" + std::to_string(k);
      if (scaled) {
        std::string scaled_name = mesh + "_obj" + std::to_string(o.id);
        assets += "    <mesh name=\"" + scaled_name + "\" file=\"" + mesh + ".obj\" scale=\"" +
                  Vec({scale.x(), scale.y(), scale.z()}) + "\"/>\n";
        mesh = scaled_name;
      }
      body += "      <geom name=\"" + ObjectGeomName(o.id, o.category, static_cast<int>(k)) +
              "\" type=\"mesh\" mesh=\"" + mesh + "\" material=\"" + model.slug + "_p" +
              std::to_string(k) + "\"/>\n";
    }
    bodies += body + "    </body>\n";
  }
  std::string structure_geoms;
  for (size_t k = 0; k < structure.parts.size(); ++k) {
    const std::string name = StructureGeomName(static_cast<int>(k));
    write_part(name + ".obj", structure.parts[k]);
    assets += "    <material name=\"" + name + "\" rgba=\"" + ColorAttr(structure.parts[k].color) + "\"/>\n";
    assets += "    <mesh name=\"" + name + "\" file=\"" + name + ".obj\"/>\n";
    structure_geoms += "    <geom name=\"" + name + "\" type=\"mesh\" mesh=\"" + name +
                       "\" material=\"" + name + "\"/>\n";
  }

  // near/far scale with the model's extent; fix the extent so near is 2 cm and far 50 m.
  Rect b = spec.Bounds();
  if (!structure.parts.empty()) {
    auto [lo, hi] = structure.Bounds();
    b = {lo.x(), lo.y(), hi.x(), hi.y()};
  }
  const double extent = std::max(1.0, 0.5 * std::hypot(b.width(), b.depth()));
  std::string xml;
  xml += "<!-- Written by mjnav " MJNAV_VERSION ". Open with MuJoCo's simulate. -->\n";
  xml += "<mujoco model=\"" + EscapeXml(spec.name) + "\">\n";
  xml += std::string("  <compiler angle=\"degree\" meshdir=\"meshes\"") +
         (realistic ? " texturedir=\"textures\"" : "") + " convexhull=\"false\"/>\n";
  xml += "  <statistic extent=\"" + Num(extent) + "\" center=\"" +
         Vec({(b.x0 + b.x1) / 2, (b.y0 + b.y1) / 2, 1.0}) + "\"/>\n";
  // Realistic houses are lit by their ceiling lamps; the headlight only fills in.
  xml += "  <visual>\n    <map znear=\"" + Num(0.02 / extent) + "\" zfar=\"" + Num(50.0 / extent) +
         "\"/>\n    <headlight " +
         (realistic ? "ambient=\"0.3 0.3 0.3\" diffuse=\"0.25 0.25 0.25\""
                    : "ambient=\"0.35 0.35 0.35\" diffuse=\"0.4 0.4 0.4\"") +
         "/>\n  </visual>\n";
  xml += "  <asset>\n" + parts.assets + assets + "  </asset>\n";
  xml += "  <worldbody>\n";
  if (realistic) {
    xml += parts.lights + parts.geoms;
  } else {
    xml += "    <light name=\"sun\" directional=\"true\" pos=\"" + Vec({(b.x0 + b.x1) / 2, (b.y0 + b.y1) / 2, 6}) +
           "\" dir=\"0.3 0.2 -1\" diffuse=\"0.5 0.5 0.5\" castshadow=\"false\"/>\n";
    for (const Room& r : spec.rooms) {
      xml += "    <geom name=\"" + FloorGeomName(r.id) + "\" type=\"box\" pos=\"" +
             Vec({(r.rect.x0 + r.rect.x1) / 2, (r.rect.y0 + r.rect.y1) / 2, -0.01}) + "\" size=\"" +
             Vec({r.rect.width() / 2, r.rect.depth() / 2, 0.01}) + "\" rgba=\"" +
             ColorAttr(r.floor_color) + "\"/>\n";
    }
    for (size_t k = 0; k < spec.walls.size(); ++k) {
      const Wall& w = spec.walls[k];
      Eigen::Vector2d mid = (w.a + w.b) / 2, d = w.b - w.a;
      double len = d.norm(), yaw = std::atan2(d.y(), d.x()) * 180.0 / M_PI;
      xml += "    <geom name=\"" + WallGeomName(static_cast<int>(k)) + "\" type=\"box\" pos=\"" +
             Vec({mid.x(), mid.y(), w.base + w.height / 2}) + "\" euler=\"0 0 " + Num(yaw) + "\" size=\"" +
             Vec({len / 2, w.thickness / 2, w.height / 2}) + "\" rgba=\"" + ColorAttr(w.color) + "\"/>\n";
    }
  }
  xml += structure_geoms + bodies;
  xml += "  </worldbody>\n</mujoco>\n";
  WriteFileAtomic(dir / "scene.xml", xml);
  written.push_back("scene.xml");
  return written;
}

}  // namespace mjnav::scenes
