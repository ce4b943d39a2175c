#include "scenes/scene_mesh_export.h"

#include <cmath>
#include <cstdio>
#include <map>

#include <assimp/Exporter.hpp>
#include <assimp/scene.h>

#include "core/atomic_file.h"
#include "core/error.h"

namespace mjnav::scenes {

namespace {

constexpr double kPi = 3.14159265358979323846;

/// Unit shapes in the geom frame, scaled by its size: boxes, cylinders and capsules as
/// prisms of `kSides` sides, spheres and ellipsoids as UV spheres, planes as their extent.
constexpr int kSides = 16;

void AddTriangle(MeshPart& p, const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c) {
  uint32_t base = uint32_t(p.vertices.size());
  p.vertices.insert(p.vertices.end(), {a, b, c});
  p.indices.insert(p.indices.end(), {base, base + 1, base + 2});
}

void AddQuad(MeshPart& p, const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c,
             const Eigen::Vector3f& d) {
  AddTriangle(p, a, b, c);
  AddTriangle(p, a, c, d);
}

/// Local-frame triangles of geom `g`.
MeshPart GeomTriangles(const mjModel* m, int g) {
  MeshPart p;
  const mjtNum* s = m->geom_size + 3 * g;
  const float sx = float(s[0]), sy = float(s[1]), sz = float(s[2]);
  switch (m->geom_type[g]) {
    case mjGEOM_MESH: {
      const int id = m->geom_dataid[g];
      const float* v = m->mesh_vert + 3 * m->mesh_vertadr[id];
      const int* f = m->mesh_face + 3 * m->mesh_faceadr[id];
      for (int i = 0; i < m->mesh_vertnum[id]; ++i) p.vertices.emplace_back(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
      for (int i = 0; i < 3 * m->mesh_facenum[id]; ++i) p.indices.push_back(uint32_t(f[i]));
      break;
    }
    case mjGEOM_BOX:
    case mjGEOM_PLANE: {
      const float hx = sx > 0 ? sx : 50.f, hy = sy > 0 ? sy : 50.f, hz = m->geom_type[g] == mjGEOM_BOX ? sz : 0.f;
      Eigen::Vector3f c[8];
      for (int i = 0; i < 8; ++i) c[i] = {i & 1 ? hx : -hx, i & 2 ? hy : -hy, i & 4 ? hz : -hz};
      AddQuad(p, c[4], c[5], c[7], c[6]);  // top
      if (m->geom_type[g] == mjGEOM_PLANE) break;
      AddQuad(p, c[0], c[2], c[3], c[1]);  // bottom
      AddQuad(p, c[0], c[1], c[5], c[4]);
      AddQuad(p, c[2], c[6], c[7], c[3]);
      AddQuad(p, c[0], c[4], c[6], c[2]);
      AddQuad(p, c[1], c[3], c[7], c[5]);
      break;
    }
    case mjGEOM_CYLINDER:
    case mjGEOM_CAPSULE: {
      const float r = sx, h = m->geom_type[g] == mjGEOM_CAPSULE ? sy + sx : sy;
      for (int i = 0; i < kSides; ++i) {
        const double a0 = 2 * kPi * i / kSides, a1 = 2 * kPi * (i + 1) / kSides;
        Eigen::Vector3f b0(r * float(std::cos(a0)), r * float(std::sin(a0)), -h), b1(r * float(std::cos(a1)), r * float(std::sin(a1)), -h);
        Eigen::Vector3f t0 = b0 + Eigen::Vector3f(0, 0, 2 * h), t1 = b1 + Eigen::Vector3f(0, 0, 2 * h);
        AddQuad(p, b0, b1, t1, t0);
        AddTriangle(p, {0, 0, h}, t0, t1);
        AddTriangle(p, {0, 0, -h}, b1, b0);
      }
      break;
    }
    case mjGEOM_SPHERE:
    case mjGEOM_ELLIPSOID: {
      const Eigen::Vector3f radius = m->geom_type[g] == mjGEOM_SPHERE ? Eigen::Vector3f(sx, sx, sx) : Eigen::Vector3f(sx, sy, sz);
      auto at = [&](int i, int j) {
        const double th = kPi * i / (kSides / 2), ph = 2 * kPi * j / kSides;
        return Eigen::Vector3f(float(std::sin(th) * std::cos(ph)), float(std::sin(th) * std::sin(ph)), float(std::cos(th)))
            .cwiseProduct(radius);
      };
      for (int i = 0; i < kSides / 2; ++i)
        for (int j = 0; j < kSides; ++j) AddQuad(p, at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
      break;
    }
    default:
      break;  // height fields and the like do not occur in mjnav's scenes
  }
  return p;
}

}  // namespace

Mesh ModelMesh(const mjModel* m, const mjData* d) {
  std::map<std::array<float, 4>, MeshPart> by_colour;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_group[g] > 2) continue;  // MuJoCo's viewers hide groups 3..5 by default
    const int mat = m->geom_matid[g];
    const float* rgba = mat >= 0 ? m->mat_rgba + 4 * mat : m->geom_rgba + 4 * g;
    if (rgba[3] <= 0) continue;
    MeshPart local = GeomTriangles(m, g);
    Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> rot(d->geom_xmat + 9 * g);
    Eigen::Map<const Eigen::Matrix<mjtNum, 3, 1>> pos(d->geom_xpos + 3 * g);
    const Eigen::Matrix3f r = rot.cast<float>();
    const Eigen::Vector3f t = pos.cast<float>();
    MeshPart& part = by_colour[{rgba[0], rgba[1], rgba[2], rgba[3]}];
    const uint32_t base = uint32_t(part.vertices.size());
    for (const auto& v : local.vertices) part.vertices.push_back(r * v + t);
    for (uint32_t i : local.indices) part.indices.push_back(base + i);
  }
  Mesh mesh;
  int k = 0;
  for (auto& [rgba, part] : by_colour) {
    if (part.indices.empty()) continue;
    part.color = rgba;
    char name[32];
    std::snprintf(name, sizeof name, "colour_%03d", k++);
    part.material = name;
    mesh.parts.push_back(std::move(part));
  }
  return mesh;
}

void ExportMeshFile(const Mesh& mesh, const std::string& format, const std::filesystem::path& path) {
  MJNAV_CHECK(mesh.num_triangles() > 0, path.string() << ": the scene has no triangles to write");
  aiScene scene;
  scene.mRootNode = new aiNode("scene");
  const unsigned n = unsigned(mesh.parts.size());
  scene.mNumMaterials = scene.mNumMeshes = n;
  scene.mMaterials = new aiMaterial*[n];
  scene.mMeshes = new aiMesh*[n];
  scene.mRootNode->mNumMeshes = n;
  scene.mRootNode->mMeshes = new unsigned[n];
  for (unsigned i = 0; i < n; ++i) {
    const MeshPart& p = mesh.parts[i];
    auto* mat = new aiMaterial;
    aiString name(p.material);
    mat->AddProperty(&name, AI_MATKEY_NAME);
    aiColor4D colour(p.color[0], p.color[1], p.color[2], p.color[3]);
    mat->AddProperty(&colour, 1, AI_MATKEY_COLOR_DIFFUSE);
    mat->AddProperty(&colour, 1, AI_MATKEY_BASE_COLOR);
    scene.mMaterials[i] = mat;
    auto* out = new aiMesh;
    out->mMaterialIndex = i;
    out->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
    out->mNumVertices = unsigned(p.vertices.size());
    out->mVertices = new aiVector3D[out->mNumVertices];
    for (unsigned v = 0; v < out->mNumVertices; ++v) {
      const Eigen::Vector3f& x = p.vertices[v];
      out->mVertices[v] = aiVector3D(x.x(), x.z(), -x.y());  // z up -> glTF's y up
    }
    out->mNumFaces = unsigned(p.indices.size() / 3);
    out->mFaces = new aiFace[out->mNumFaces];
    for (unsigned f = 0; f < out->mNumFaces; ++f) {
      out->mFaces[f].mNumIndices = 3;
      out->mFaces[f].mIndices = new unsigned[3]{p.indices[3 * f], p.indices[3 * f + 1], p.indices[3 * f + 2]};
    }
    scene.mMeshes[i] = out;
    scene.mRootNode->mMeshes[i] = i;
  }
  Assimp::Exporter exporter;
  const aiExportDataBlob* blob = exporter.ExportToBlob(&scene, format);
  MJNAV_CHECK(blob != nullptr, path.string() << ": assimp cannot export " << format << ": " << exporter.GetErrorString());
  MJNAV_CHECK(blob->next == nullptr, path.string() << ": assimp's " << format << " export writes several files");
  WriteFileAtomic(path, std::string_view(static_cast<const char*>(blob->data), blob->size));
}

}  // namespace mjnav::scenes
