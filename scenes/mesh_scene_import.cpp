#include "scenes/mesh_scene_import.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>

#include <Eigen/Geometry>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/limits.h"
#include "core/text_sinks.h"
#include "scenes/geom_names.h"
#include "scenes/imported_objects.h"
#include "scenes/mesh_import.h"
#include "scenes/mujoco_model.h"
#include "scenes/nav_grid.h"
#include "scenes/scene_folder.h"

namespace fs = std::filesystem;

namespace mjnav::scenes {

namespace {

std::string Lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

/// Objects grouped by node; triangles of no object stay structure.
struct SplitMesh {
  Mesh structure;
  std::vector<std::pair<std::string, Mesh>> objects;  ///< node, its parts
  std::vector<std::string> categories;                ///< per object
};

SplitMesh SplitObjects(Mesh mesh, const std::vector<ObjectRule>& rules) {
  SplitMesh out;
  std::map<std::string, size_t> object_of;
  for (MeshPart& part : mesh.parts) {
    PartClass c = ClassifyPart(part, rules);
    if (!c.object) {
      out.structure.parts.push_back(std::move(part));
      continue;
    }
    auto [it, fresh] = object_of.emplace(part.node, out.objects.size());
    if (fresh) {
      out.objects.push_back({part.node, Mesh{}});
      out.categories.push_back(c.category);
    }
    out.objects[it->second].second.parts.push_back(std::move(part));
  }
  return out;
}

/// Each geom's source: the node of a structure part or the name of an object.
std::string GeomSource(const std::string& geom, const Mesh& structure, const SceneSpec& spec) {
  const int object = ObjectIdOfGeom(geom);
  for (const auto& o : spec.objects)
    if (o.id == object) return o.name;
  for (size_t k = 0; k < structure.parts.size(); ++k)
    if (geom == StructureGeomName(int(k))) return structure.parts[k].node.empty() ? geom : structure.parts[k].node;
  return geom;
}

}  // namespace

std::string ResolveUpAxis(const std::string& up, const fs::path& mesh_file) {
  if (up != "auto") return up;
  const std::string ext = Lower(mesh_file.extension().string());
  return ext == ".gltf" || ext == ".glb" || ext == ".ifc" || ext == ".ifczip" ? "y" : "z";
}

std::string ScaleWarning(double side, double scale) {
  char text[256];
  if (side > 200) {
    std::snprintf(text, sizeof text,
                  "the model spans %.0f m after --scale %g: implausible for a building; if it is in centimetres "
                  "try --scale %g, in millimetres --scale %g", side, scale, scale * 0.01, scale * 0.001);
    return text;
  }
  if (side < 1.5) {
    std::snprintf(text, sizeof text,
                  "the model spans %.2f m after --scale %g: too small for a room; give --scale to turn its units "
                  "into metres", side, scale);
    return text;
  }
  return "";
}

MeshImportResult ImportMeshScene(const fs::path& mesh_file, const MeshImportParams& params, const fs::path& out_dir) {
  MJNAV_CHECK(params.up == "y" || params.up == "z" || params.up == "auto", "--up " << params.up << ": must be y, z or auto");
  MJNAV_CHECK(params.scale > 0 && std::isfinite(params.scale), "--scale " << params.scale << ": must be positive");
  MJNAV_CHECK(std::isnan(params.floor_z) || std::abs(params.floor_z) <= kMaxSceneExtent,
              "--floor-z " << params.floor_z << ": must be within " << kMaxSceneExtent << " m");
  params.grid.Validate();
  std::optional<UserPattern> exclude;
  if (!params.exclude.empty()) exclude.emplace(params.exclude, "--exclude");
  const std::vector<ObjectRule> rules =
      params.objects_file.empty() ? std::vector<ObjectRule>{} : ReadObjectRules(params.objects_file);

  MeshImportResult result;
  result.up = ResolveUpAxis(params.up, mesh_file);
  MeshLimits limits;
  limits.max_triangles = 20'000'000;
  Mesh mesh = LoadMeshFileByNode(mesh_file, limits);
  if (result.up == "y") {
    Eigen::Matrix3f y_to_z;
    y_to_z << 1, 0, 0, 0, 0, -1, 0, 1, 0;  // (x, y, z) -> (x, -z, y)
    mesh.Transform(y_to_z);
  }
  mesh.ScaleAndShift(Eigen::Vector3f::Zero(), Eigen::Vector3f::Constant(static_cast<float>(params.scale)),
                     Eigen::Vector3f::Zero());
  // Checked before anything is sized from the extent (a 1e30 scale overflows floats to inf).
  auto [lo, hi] = mesh.Bounds();
  const Eigen::Vector3f extent = hi - lo;
  MJNAV_CHECK(lo.allFinite() && hi.allFinite() && extent.maxCoeff() <= kMaxSceneExtent,
              mesh_file.string() << ": spans " << extent.x() << " x " << extent.y() << " x "
                                 << extent.z() << " m after --scale " << params.scale << "; at most "
                                 << kMaxSceneExtent << " m a side are imported");
  std::string scale_warning = ScaleWarning(extent.maxCoeff(), params.scale);
  if (!scale_warning.empty()) result.warnings.push_back(scale_warning);
  if (exclude) {
    std::vector<MeshPart> kept;
    for (MeshPart& p : mesh.parts) {
      if (exclude->Search(p.node) || exclude->Search(p.material)) ++result.excluded_parts;
      else kept.push_back(std::move(p));
    }
    mesh.parts = std::move(kept);
    MJNAV_CHECK(!mesh.parts.empty(), mesh_file.string() << ": --exclude " << PrintableText(params.exclude) << " drops every part");
  }

  SplitMesh split = SplitObjects(std::move(mesh), rules);
  // BIM models: door leaves (and their swing solids) shut the rooms they stand in, and the site's
  // terrain is floor too, often the largest piece of it.
  auto has_node = [&](const char* prefix) {
    auto in = [&](const Mesh& m) {
      return std::any_of(m.parts.begin(), m.parts.end(), [&](const MeshPart& p) { return p.node.rfind(prefix, 0) == 0; });
    };
    return in(split.structure) ||
           std::any_of(split.objects.begin(), split.objects.end(), [&](const auto& o) { return in(o.second); });
  };
  if (has_node("IfcDoor"))
    result.hints.push_back("IFC door leaves (IfcDoor_*) close the rooms they stand in: --exclude IfcDoor opens them");
  if (has_node("IfcSite"))
    result.hints.push_back("the site's terrain (IfcSite_*) is floor too: --exclude IfcSite keeps the building only");
  if (std::isnan(params.floor_z)) {
    // Floors are the structure's (furniture tops are not); a mesh of objects only uses them all.
    Mesh objects_only;
    if (split.structure.parts.empty())
      for (const auto& [node, m] : split.objects)
        objects_only.parts.insert(objects_only.parts.end(), m.parts.begin(), m.parts.end());
    const Mesh& floors_of = split.structure.parts.empty() ? objects_only : split.structure;
    result.floors = DetectFloorLevels(floors_of, params.grid.agent_height);
    result.floor_z = ChooseFloorLevel(result.floors, params.storey, mesh_file.string()).z;
  } else {
    result.floor_z = params.floor_z;
  }
  const float fz = static_cast<float>(result.floor_z);
  split.structure.ScaleAndShift(Eigen::Vector3f(0, 0, fz), Eigen::Vector3f::Ones(), Eigen::Vector3f::Zero());
  SimplifyMesh(split.structure, params.triangle_budget);

  SceneSpec spec;
  spec.name = out_dir.filename().empty() ? out_dir.parent_path().filename().string() : out_dir.filename().string();
  spec.kind = "imported";
  spec.catalog = "";
  spec.grid = params.grid;
  spec.triangle_budget = params.triangle_budget;
  spec.has_import = true;
  spec.import.file = mesh_file.string();
  spec.import.up = result.up;
  spec.import.scale = params.scale;
  spec.import.floor_z = result.floor_z;
  spec.import.storey = std::isnan(params.floor_z) ? params.storey : -1;
  spec.import.exclude = params.exclude;
  spec.import.objects_file = params.objects_file;

  // Objects of this storey (their base within a storey's height of the floor) get ids, models
  // and segmentation; those of other storeys stay structure, out of this storey's sight.
  std::map<std::string, PreparedModel> models;
  const int object_budget = std::max(200, params.triangle_budget / 10);
  for (size_t k = 0; k < split.objects.size(); ++k) {
    Mesh& m = split.objects[k].second;
    m.ScaleAndShift(Eigen::Vector3f(0, 0, fz), Eigen::Vector3f::Ones(), Eigen::Vector3f::Zero());
    auto [olo, ohi] = m.Bounds();
    if (olo.z() < -0.3f || olo.z() > 2.0f) {
      for (auto& p : m.parts) split.structure.parts.push_back(std::move(p));
      continue;
    }
    SimplifyMesh(m, object_budget);
    SceneObject o;
    o.id = int(spec.objects.size());
    o.category = split.categories[k];
    o.name = NodeDisplayName(split.objects[k].first);
    o.catalog_id = "imported:" + split.objects[k].first;
    const Eigen::Vector3f base((olo.x() + ohi.x()) / 2, (olo.y() + ohi.y()) / 2, olo.z());
    o.position = base.cast<double>();
    o.size = (ohi - olo).cast<double>().cwiseMax(1e-3);
    PreparedModel model;
    m.ScaleAndShift(base, Eigen::Vector3f::Ones(), Eigen::Vector3f::Zero());
    m.MakeMujocoCompatible();
    if (m.num_triangles() == 0) continue;
    model.mesh = std::move(m);
    model.size = o.size;
    model.slug = "object" + std::to_string(o.id);
    models.emplace(o.catalog_id, std::move(model));
    spec.objects.push_back(o);
    result.categorised += !o.category.empty();
  }
  result.objects = int(spec.objects.size());
  split.structure.MakeMujocoCompatible();
  MJNAV_CHECK(split.structure.num_triangles() > 0 || !spec.objects.empty(), mesh_file.string() << ": no usable triangles");

  std::optional<OutputDir> parent;
  if (out_dir.has_parent_path()) parent.emplace(out_dir.parent_path(), "--out");
  StagingDir staging(out_dir);
  try {
    result.graph = WriteSceneFiles(spec, models, split.structure, staging.path());
  } catch (const Error& e) {
    MJNAV_FAIL(mesh_file.string() << ": " << e.what() << " (floors found: "
                                  << (result.floors.empty() ? std::string("none, --floor-z given") : DescribeFloorLevels(result.floors))
                                  << "; floor used " << result.floor_z << " m)");
  }
  // What blocks floor the most: door leaves and swing solids of BIM models, for --exclude.
  ModelPtr model = LoadMjcf(staging.path() / kSceneXml);
  std::map<std::string, int> blocked;
  for (const auto& [geom, count] : CountBlockingGeoms(model.get(), params.grid)) {
    const char* name = mj_id2name(model.get(), mjOBJ_GEOM, geom);
    blocked[GeomSource(name ? name : "", split.structure, spec)] += count;
  }
  result.blockers.assign(blocked.begin(), blocked.end());
  std::stable_sort(result.blockers.begin(), result.blockers.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  staging.Commit();
  if (parent) parent->Keep();
  return result;
}

}  // namespace mjnav::scenes
