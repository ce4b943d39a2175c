#include "scenes/mesh_scene_import.h"

#include <cmath>
#include <map>
#include <optional>

#include <Eigen/Geometry>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/limits.h"
#include "scenes/mesh_import.h"
#include "scenes/scene_folder.h"

namespace fs = std::filesystem;

namespace mjnav::scenes {

double DetectFloorHeight(const Mesh& mesh) {
  constexpr double kBin = 0.02;
  std::map<long, double> area_at;
  for (const MeshPart& p : mesh.parts)
    for (size_t t = 0; t + 2 < p.indices.size(); t += 3) {
      Eigen::Vector3d a = p.vertices[p.indices[t]].cast<double>();
      Eigen::Vector3d b = p.vertices[p.indices[t + 1]].cast<double>();
      Eigen::Vector3d c = p.vertices[p.indices[t + 2]].cast<double>();
      Eigen::Vector3d n = (b - a).cross(c - a);
      double area = n.norm() / 2;
      if (area <= 0 || std::fabs(n.z()) < 0.95 * n.norm()) continue;
      area_at[std::lround((a.z() + b.z() + c.z()) / 3 / kBin)] += area;
    }
  MJNAV_CHECK(!area_at.empty(), "mesh has no horizontal surface to stand on");
  double best = 0;
  for (const auto& [bin, area] : area_at) best = std::max(best, area);
  for (const auto& [bin, area] : area_at)
    if (area >= 0.3 * best) return bin * kBin;
  return 0;  // unreachable: the largest bin qualifies
}

NavGraph ImportMeshScene(const fs::path& mesh_file, const MeshImportParams& params,
                         const fs::path& out_dir) {
  MJNAV_CHECK(params.up == "y" || params.up == "z", "--up " << params.up << ": must be y or z");
  MJNAV_CHECK(params.scale > 0 && std::isfinite(params.scale),
              "--scale " << params.scale << ": must be positive");
  params.grid.Validate();
  MeshLimits limits;
  limits.max_triangles = 20'000'000;
  Mesh mesh = LoadMeshFile(mesh_file, limits);
  if (params.up == "y") {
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
  SimplifyMesh(mesh, params.triangle_budget);
  double floor_z = 0;
  try {
    floor_z = DetectFloorHeight(mesh);
  } catch (const Error& e) {
    MJNAV_FAIL(mesh_file.string() << ": " << e.what());
  }
  mesh.ScaleAndShift(Eigen::Vector3f(0, 0, static_cast<float>(floor_z)), Eigen::Vector3f::Ones(),
                     Eigen::Vector3f::Zero());
  mesh.MakeMujocoCompatible();
  MJNAV_CHECK(mesh.num_triangles() > 0, mesh_file.string() << ": no usable triangles");

  SceneSpec spec;
  spec.name = out_dir.filename().empty() ? out_dir.parent_path().filename().string()
                                         : out_dir.filename().string();
  spec.kind = "imported";
  spec.catalog = "";
  spec.grid = params.grid;
  spec.triangle_budget = params.triangle_budget;
  spec.has_import = true;
  spec.import.file = mesh_file.string();
  spec.import.up = params.up;
  spec.import.scale = params.scale;
  spec.import.floor_z = floor_z;

  std::optional<OutputDir> parent;
  if (out_dir.has_parent_path()) parent.emplace(out_dir.parent_path(), "--out");
  StagingDir staging(out_dir);
  NavGraph graph;
  try {
    graph = WriteSceneFiles(spec, {}, mesh, staging.path());
  } catch (const Error& e) {
    MJNAV_FAIL(mesh_file.string() << ": " << e.what());
  }
  staging.Commit();
  if (parent) parent->Keep();
  return graph;
}

}  // namespace mjnav::scenes
