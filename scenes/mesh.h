#pragma once
// Triangle meshes split per material, as MuJoCo 2.2 wants them (one material per geom).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace mjnav::scenes {

using Rgba = std::array<float, 4>;

/// A texture image, 8-bit RGB, rows top first.
struct TextureImage {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgb;  ///< width * height * 3
  bool empty() const { return rgb.empty(); }
};

/// One material's triangles.
struct MeshPart {
  std::string material;                 ///< name from the source file
  std::string node;                     ///< the file's scene node it came from (LoadMeshFileByNode)
  Rgba color = {0.7f, 0.7f, 0.7f, 1.f};  ///< diffuse colour (alpha = opacity)
  std::vector<Eigen::Vector3f> vertices;
  std::vector<uint32_t> indices;  ///< 3 per triangle
  /// Texture coordinates, one per vertex, or none. MuJoCo maps a 2d texture with them as
  /// they are (a material's texrepeat does not apply to meshes).
  std::vector<Eigen::Vector2f> uvs;
  TextureImage texture;  ///< the diffuse texture, or empty (then uvs may still be there)

  int num_triangles() const { return static_cast<int>(indices.size() / 3); }
};

struct Mesh {
  std::vector<MeshPart> parts;

  int num_triangles() const;
  /// Axis-aligned bounds over all parts; (min, max). Empty mesh: both zero.
  std::pair<Eigen::Vector3f, Eigen::Vector3f> Bounds() const;
  /// Applies v -> rotation * v to every vertex.
  void Transform(const Eigen::Matrix3f& rotation);
  /// Applies v -> (v - center) * scale + offset componentwise.
  void ScaleAndShift(const Eigen::Vector3f& center, const Eigen::Vector3f& scale,
                     const Eigen::Vector3f& offset);
  /// Drops zero-area triangles, unused vertices and empty parts.
  void RemoveDegenerate();
  /// MuJoCo 2.2 computes an inertia for every mesh and refuses flat or needle-like ones
  /// ("mesh volume is too small"): flat parts get a 1 mm thick back face (invisible at any
  /// render size); parts still refused after that are dropped. Returns the parts dropped.
  int MakeMujocoCompatible();
};

/// Sweet Home 3D and most interchange files are y-up; mjnav is z-up. This maps model
/// (x, y, z) to (-x, z, y) (a proper rotation), so a model's front (+z) faces +y.
Eigen::Matrix3f YUpToZUp();

/// Writes one part as a single-shape OBJ (MuJoCo 2.2's reader keeps only the first shape),
/// with deterministic number formatting, and its texture coordinates when it has them.
std::string PartToObj(const MeshPart& part);

}  // namespace mjnav::scenes
