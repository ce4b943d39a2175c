#include "scenes/mesh_import.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <sstream>

#include <assimp/IOStream.hpp>
#include <assimp/IOSystem.hpp>
#include <assimp/Importer.hpp>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <meshoptimizer.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/isolated_run.h"
#include "core/limits.h"
#include "scenes/texture_decode.h"
#include "scenes/zip_archive.h"

namespace mjnav::scenes {
namespace {

// An assimp stream over bytes it owns.
class BytesStream : public Assimp::IOStream {
 public:
  explicit BytesStream(std::string bytes) : bytes_(std::move(bytes)) {}
  size_t Read(void* buffer, size_t size, size_t count) override {
    if (size == 0) return 0;
    size_t n = std::min(count, (bytes_.size() - pos_) / size);
    std::memcpy(buffer, bytes_.data() + pos_, n * size);
    pos_ += n * size;
    return n;
  }
  size_t Write(const void*, size_t, size_t) override { return 0; }
  aiReturn Seek(size_t offset, aiOrigin origin) override {
    size_t base = origin == aiOrigin_SET ? 0 : origin == aiOrigin_CUR ? pos_ : bytes_.size();
    size_t target = origin == aiOrigin_END ? base - offset : base + offset;
    if (target > bytes_.size()) return aiReturn_FAILURE;
    pos_ = target;
    return aiReturn_SUCCESS;
  }
  size_t Tell() const override { return pos_; }
  size_t FileSize() const override { return bytes_.size(); }
  void Flush() override {}

 private:
  std::string bytes_;
  size_t pos_ = 0;
};

// Lets assimp open the model's companion files (MTL) inside the same archive, and nothing
// outside it.
class ArchiveIoSystem : public Assimp::IOSystem {
 public:
  ArchiveIoSystem(const ZipArchive& zip, size_t max_bytes) : zip_(zip), max_bytes_(max_bytes) {}
  bool Exists(const char* file) const override {
    std::string entry = Resolve(file);
    return !entry.empty() && zip_.Has(entry);
  }
  char getOsSeparator() const override { return '/'; }
  Assimp::IOStream* Open(const char* file, const char* mode) override {
    if (std::strchr(mode, 'w') || std::strchr(mode, 'a')) return nullptr;
    std::string entry = Resolve(file);
    if (entry.empty() || !zip_.Has(entry)) return nullptr;
    return new BytesStream(zip_.Read(entry, max_bytes_));
  }
  void Close(Assimp::IOStream* stream) override { delete stream; }

 private:
  // assimp joins the model's folder and the referenced name; collapse "./" and refuse escapes.
  std::string Resolve(const char* file) const {
    std::string p = file;
    while (p.rfind("./", 0) == 0) p.erase(0, 2);
    for (size_t at; (at = p.find("/./")) != std::string::npos;) p.erase(at, 2);
    try {
      return SafeArchivePath(p, zip_.path().string());
    } catch (const Error&) {
      return "";
    }
  }
  const ZipArchive& zip_;
  size_t max_bytes_;
};

/// A material's colour and opacity.
Rgba MaterialColor(const aiScene* scene, unsigned index, std::string* name) {
  Rgba color = {0.7f, 0.7f, 0.7f, 1.f};
  if (index >= scene->mNumMaterials) return color;
  const aiMaterial* mat = scene->mMaterials[index];
  aiString mat_name;
  if (mat->Get(AI_MATKEY_NAME, mat_name) == AI_SUCCESS) *name = mat_name.C_Str();
  aiColor4D diffuse;
  if (mat->Get(AI_MATKEY_COLOR_DIFFUSE, diffuse) == AI_SUCCESS) color = {diffuse.r, diffuse.g, diffuse.b, 1.f};
  float opacity = 1.f;
  if (mat->Get(AI_MATKEY_OPACITY, opacity) == AI_SUCCESS) color[3] = std::clamp(opacity, 0.05f, 1.f);
  return color;
}

// Reads a texture file a material names (relative to the model's folder); "" when missing.
using TextureReader = std::function<std::string(const std::string& path)>;

// The material's diffuse texture: embedded in the file (glTF, FBX: "*0") or read beside it.
TextureImage MaterialTexture(const aiScene* scene, unsigned index, const TextureReader& read) {
  if (index >= scene->mNumMaterials) return {};
  aiString path;
  if (scene->mMaterials[index]->GetTexture(aiTextureType_DIFFUSE, 0, &path) != AI_SUCCESS) return {};
  const std::string file = path.C_Str();
  if (file.empty()) return {};
  if (file[0] == '*') {
    const unsigned k = unsigned(std::atoi(file.c_str() + 1));
    if (k >= scene->mNumTextures) return {};
    const aiTexture* t = scene->mTextures[k];
    if (t->mHeight == 0)  // compressed (PNG, JPEG) of mWidth bytes
      return DecodeTexture(std::string(reinterpret_cast<const char*>(t->pcData), t->mWidth));
    TextureImage raw;
    raw.width = int(t->mWidth);
    raw.height = int(t->mHeight);
    for (unsigned i = 0; i < t->mWidth * t->mHeight; ++i)
      raw.rgb.insert(raw.rgb.end(), {t->pcData[i].r, t->pcData[i].g, t->pcData[i].b});
    return raw.width <= kMaxTextureSide && raw.height <= kMaxTextureSide ? raw : TextureImage{};
  }
  return read ? DecodeTexture(read(file)) : TextureImage{};
}

long long CountTriangles(const aiScene* scene) {
  long long triangles = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m)
    if (scene->mMeshes[m]->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) triangles += scene->mMeshes[m]->mNumFaces;
  return triangles;
}

Mesh ConvertScene(const aiScene* scene, const std::string& name, const MeshLimits& limits,
                  const TextureReader& read_texture) {
  // Group triangles by material, in material order.
  std::map<unsigned, MeshPart> by_material;
  const long long triangles = CountTriangles(scene);
  MJNAV_CHECK(triangles <= limits.max_triangles,
              name << ": " << triangles << " triangles, over the limit of "
                   << limits.max_triangles << "; refusing to load it");
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    MeshPart& part = by_material[mesh->mMaterialIndex];
    if (part.vertices.empty() && part.indices.empty() && mesh->mMaterialIndex < scene->mNumMaterials) {
      part.color = MaterialColor(scene, mesh->mMaterialIndex, &part.material);
      part.texture = MaterialTexture(scene, mesh->mMaterialIndex, read_texture);
    }
    uint32_t base = static_cast<uint32_t>(part.vertices.size());
    const aiVector3D* uv = mesh->HasTextureCoords(0) ? mesh->mTextureCoords[0] : nullptr;
    for (unsigned v = 0; v < mesh->mNumVertices; ++v)
    {
      const aiVector3D& p = mesh->mVertices[v];
      MJNAV_CHECK(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z),
                  name << ": vertex " << v << " is not finite");
      part.vertices.emplace_back(p.x, p.y, p.z);
      if (!part.texture.empty()) {
        const bool finite = uv && std::isfinite(uv[v].x) && std::isfinite(uv[v].y);
        part.uvs.emplace_back(finite ? uv[v].x : 0.f, finite ? uv[v].y : 0.f);
      }
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      part.indices.insert(part.indices.end(), {base + face.mIndices[0], base + face.mIndices[1],
                                               base + face.mIndices[2]});
    }
  }
  Mesh out;
  for (auto& [index, part] : by_material) out.parts.push_back(std::move(part));
  out.RemoveDegenerate();
  MJNAV_CHECK(out.num_triangles() > 0, name << ": has no triangles");
  return out;
}

/// Parts per (node, material, colour) of every node's meshes, in world coordinates.
Mesh ConvertSceneByNode(const aiScene* scene, const std::string& name, const MeshLimits& limits) {
  // Instanced meshes count once per use.
  long long triangles = 0;
  struct Visit {
    const aiNode* node;
    aiMatrix4x4 transform;
    std::string name;  ///< its own name, or its nearest named ancestor's
  };
  // Helper nodes without a name of their own take their parent's: IFC's mapped items (the
  // geometry of doors, windows and furniture types) and relation nodes.
  auto own_name = [](const aiNode* node, const std::string& parent) {
    std::string n = node->mName.C_Str();
    return n.empty() || n[0] == '$' || n.rfind("IfcMappedItem", 0) == 0 ? parent : n;
  };
  std::vector<Visit> stack = {{scene->mRootNode, scene->mRootNode->mTransformation, own_name(scene->mRootNode, "")}};
  std::vector<Visit> nodes;
  while (!stack.empty()) {
    Visit v = stack.back();
    stack.pop_back();
    for (unsigned m = 0; m < v.node->mNumMeshes; ++m) triangles += scene->mMeshes[v.node->mMeshes[m]]->mNumFaces;
    MJNAV_CHECK(triangles <= limits.max_triangles, name << ": more than " << limits.max_triangles
                                                        << " triangles (with instances); refusing to load it");
    for (unsigned c = v.node->mNumChildren; c-- > 0;) {
      const aiNode* child = v.node->mChildren[c];
      stack.push_back({child, v.transform * child->mTransformation, own_name(child, v.name)});
    }
    nodes.push_back(std::move(v));
  }
  std::map<std::tuple<size_t, unsigned, int>, MeshPart> parts;  // (node order, material, colour)
  for (size_t k = 0; k < nodes.size(); ++k) {
    const aiNode* node = nodes[k].node;
    const aiMatrix4x4& transform = nodes[k].transform;
    for (unsigned m = 0; m < node->mNumMeshes; ++m) {
      const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
      if (!(mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
      const aiColor4D* colors = mesh->mColors[0];
      std::vector<Eigen::Vector3f> world(mesh->mNumVertices);
      for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
        aiVector3D p = transform * mesh->mVertices[v];
        MJNAV_CHECK(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z),
                    name << ": vertex " << v << " of node '" << nodes[k].name << "' is not finite");
        world[v] = {p.x, p.y, p.z};
      }
      for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
        const aiFace& face = mesh->mFaces[f];
        if (face.mNumIndices != 3) continue;
        int colour = -1;
        Eigen::Vector3f mean = Eigen::Vector3f::Zero();
        if (colors) {
          for (int i = 0; i < 3; ++i) {
            const aiColor4D& c = colors[face.mIndices[i]];
            mean += Eigen::Vector3f(std::clamp(c.r, 0.f, 1.f), std::clamp(c.g, 0.f, 1.f), std::clamp(c.b, 0.f, 1.f)) / 3;
          }
          colour = (int(mean.x() * 7.999f) << 6) | (int(mean.y() * 7.999f) << 3) | int(mean.z() * 7.999f);
        }
        MeshPart& part = parts[{k, mesh->mMaterialIndex, colour}];
        if (part.vertices.empty()) {
          part.color = MaterialColor(scene, mesh->mMaterialIndex, &part.material);
          part.node = nodes[k].name;
          if (colour >= 0) part.color = {0, 0, 0, part.color[3]};  // the faces' mean, below
        }
        if (colour >= 0)
          for (int i = 0; i < 3; ++i) part.color[i] += mean[i];  // summed; divided by faces below
        const uint32_t base = uint32_t(part.vertices.size());
        for (int i = 0; i < 3; ++i) part.vertices.push_back(world[face.mIndices[i]]);
        part.indices.insert(part.indices.end(), {base, base + 1, base + 2});
      }
    }
  }
  Mesh out;
  for (auto& [key, part] : parts) {
    if (std::get<2>(key) >= 0)
      for (int i = 0; i < 3; ++i) part.color[i] /= float(part.num_triangles());
    out.parts.push_back(std::move(part));
  }
  out.RemoveDegenerate();
  MJNAV_CHECK(out.num_triangles() > 0, name << ": has no triangles");
  return out;
}

// What a user's mesh file may cost assimp in the probe below.
constexpr double kProbeSeconds = 600;
constexpr size_t kProbeMemoryBytes = size_t(16) << 30;

const aiScene* ReadScene(Assimp::Importer& importer, const std::string& path, const std::string& name,
                         unsigned extra_flags, bool probe_first = false) {
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const unsigned flags = aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_JoinIdenticalVertices | extra_flags;
  if (probe_first) {
    // assimp dies with SIGSEGV on some malformed files (an IFC file cut inside an entity, or
    // whose entities name ids that do not exist): the same read runs in a child process first,
    // and its death becomes this error instead of ours.
    const std::string problem = RunIsolated(
        [&] {
          importer.ReadFile(path, flags);
          return 0;
        },
        kProbeSeconds, kProbeMemoryBytes);
    MJNAV_CHECK(problem.empty(), name << ": assimp " << problem << " reading it; the file is malformed (or not a format assimp reads)");
  }
  const aiScene* scene = importer.ReadFile(path, flags);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    std::string why = importer.GetErrorString();
    // Files with only lines or points end up with no meshes at all.
    if (why.find("mesh") != std::string::npos || why.find("primitive") != std::string::npos)
      MJNAV_FAIL(name << ": has no triangles (" << why << ")");
    MJNAV_FAIL(name << ": cannot be loaded: " << why);
  }
  return scene;
}

Mesh ReadWithAssimp(Assimp::Importer& importer, const std::string& path, const std::string& name,
                    const MeshLimits& limits, const TextureReader& read_texture, bool probe_first = false) {
  return ConvertScene(ReadScene(importer, path, name, aiProcess_PreTransformVertices, probe_first), name, limits,
                      read_texture);
}

// assimp's PLY reader sizes its buffers from the header's element counts and then loops over
// them: a 200-byte file claiming 1e9 vertices runs for minutes. Each element takes at least one
// byte of the file, so counts beyond the file's size (or kMaxMeshVertices) are refused first.
void CheckPlyHeader(const std::filesystem::path& path, uintmax_t file_bytes) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if (!std::getline(in, line) || line.rfind("ply", 0) != 0) return;
  for (int lines = 0; std::getline(in, line) && lines < 10000; ++lines) {
    if (line.rfind("end_header", 0) == 0) return;
    std::istringstream words(line);
    std::string keyword, element;
    double count = 0;
    if (!(words >> keyword) || keyword != "element") continue;
    MJNAV_CHECK(words >> element >> count && count >= 0,
                path.string() << ": PLY header: '" << line.substr(0, 60) << "' has no element count");
    MJNAV_CHECK(count <= double(kMaxMeshVertices) && count <= double(file_bytes),
                path.string() << ": PLY header: element " << element << " claims " << count
                              << " entries, more than the file's " << file_bytes
                              << " bytes can hold (or the limit of " << kMaxMeshVertices << ")");
  }
}

void CheckMeshFile(const std::filesystem::path& path, const MeshLimits& limits) {
  std::error_code ec;
  auto size = std::filesystem::file_size(path, ec);
  MJNAV_CHECK(!ec, path.string() << ": cannot read mesh: " << ec.message());
  MJNAV_CHECK(size <= limits.max_file_bytes, path.string() << ": " << size
                                                       << " bytes, over the limit of "
                                                       << limits.max_file_bytes);
  CheckPlyHeader(path, size);
}

}  // namespace

Mesh LoadMeshFile(const std::filesystem::path& path, const MeshLimits& limits) {
  CheckMeshFile(path, limits);
  Assimp::Importer importer;
  const std::filesystem::path folder = path.parent_path();
  auto read_texture = [&](const std::string& file) -> std::string {
    std::string relative = file;
    std::replace(relative.begin(), relative.end(), '\\', '/');
    const std::filesystem::path texture = folder / relative;
    std::error_code ec;
    // A material names its texture beside the model: an absolute path, "../" or a link out
    // of the model's folder is not read (the part keeps its material colour).
    if (std::filesystem::path(relative).is_absolute() || !IsSameOrInside(texture, folder.empty() ? "." : folder) ||
        !std::filesystem::is_regular_file(texture, ec) ||
        std::filesystem::file_size(texture, ec) > limits.max_file_bytes)
      return "";
    try {
      return ReadFile(texture);
    } catch (const Error&) {
      return "";
    }
  };
  return ReadWithAssimp(importer, path.string(), path.string(), limits, read_texture, true);
}

Mesh LoadMeshFileByNode(const std::filesystem::path& path, const MeshLimits& limits) {
  CheckMeshFile(path, limits);
  Assimp::Importer importer;
  const aiScene* scene = ReadScene(importer, path.string(), path.string(), 0, true);
  return ConvertSceneByNode(scene, path.string(), limits);
}

Mesh LoadMeshFromArchive(const ZipArchive& zip, const std::string& entry,
                         const MeshLimits& limits) {
  std::string name = zip.path().string() + ": " + entry;
  long long size = zip.EntrySize(entry);
  MJNAV_CHECK(size >= 0, name << ": no such entry in the archive");
  MJNAV_CHECK(static_cast<size_t>(size) <= limits.max_file_bytes,
              name << ": " << size << " bytes, over the limit of " << limits.max_file_bytes);
  Assimp::Importer importer;
  importer.SetIOHandler(new ArchiveIoSystem(zip, limits.max_file_bytes));  // importer owns it
  const std::string folder = entry.substr(0, entry.rfind('/') + 1);
  auto read_texture = [&](std::string file) -> std::string {
    std::replace(file.begin(), file.end(), '\\', '/');
    while (file.rfind("./", 0) == 0) file.erase(0, 2);
    try {
      std::string inside = SafeArchivePath(folder + file, zip.path().string());
      return zip.Has(inside) ? zip.Read(inside, limits.max_file_bytes) : "";
    } catch (const Error&) {
      return "";  // a texture that cannot be read leaves the part in its material colour
    }
  };
  return ReadWithAssimp(importer, entry, name, limits, read_texture);
}

void SimplifyMesh(Mesh& mesh, int triangle_budget) {
  const int total = mesh.num_triangles();
  if (total <= triangle_budget) return;
  for (MeshPart& part : mesh.parts) {
    const size_t target_triangles =
        std::max<size_t>(4, static_cast<size_t>(1.0 * triangle_budget * part.num_triangles() / total));
    if (static_cast<size_t>(part.num_triangles()) <= target_triangles) continue;
    // Weld by position only, so normal seams do not lock the simplifier; textured parts keep
    // their UV seams (meshoptimizer simplifies along them without tearing the texture).
    std::vector<unsigned> remap(part.vertices.size());
    const bool textured = !part.uvs.empty();
    size_t unique = 0;
    if (textured) {
      const meshopt_Stream streams[] = {{part.vertices.data(), sizeof(Eigen::Vector3f), sizeof(Eigen::Vector3f)},
                                        {part.uvs.data(), sizeof(Eigen::Vector2f), sizeof(Eigen::Vector2f)}};
      unique = meshopt_generateVertexRemapMulti(remap.data(), part.indices.data(), part.indices.size(),
                                                part.vertices.size(), streams, 2);
    } else {
      unique = meshopt_generateVertexRemap(remap.data(), part.indices.data(), part.indices.size(),
                                           part.vertices.data(), part.vertices.size(),
                                           sizeof(Eigen::Vector3f));
    }
    std::vector<Eigen::Vector3f> vertices(unique);
    meshopt_remapVertexBuffer(vertices.data(), part.vertices.data(), part.vertices.size(),
                              sizeof(Eigen::Vector3f), remap.data());
    std::vector<Eigen::Vector2f> uvs(textured ? unique : 0);
    if (textured)
      meshopt_remapVertexBuffer(uvs.data(), part.uvs.data(), part.uvs.size(), sizeof(Eigen::Vector2f),
                                remap.data());
    std::vector<uint32_t> indices(part.indices.size());
    meshopt_remapIndexBuffer(indices.data(), part.indices.data(), part.indices.size(), remap.data());

    const size_t target_index_count = target_triangles * 3;
    std::vector<uint32_t> simplified(indices.size());
    size_t count = meshopt_simplify(simplified.data(), indices.data(), indices.size(),
                                    &vertices[0].x(), vertices.size(), sizeof(Eigen::Vector3f),
                                    target_index_count, 0.02f, 0, nullptr);
    if (count > target_index_count * 3 / 2) {
      count = meshopt_simplifySloppy(simplified.data(), indices.data(), indices.size(),
                                     &vertices[0].x(), vertices.size(), sizeof(Eigen::Vector3f),
                                     target_index_count, 0.05f, nullptr);
    }
    if (count == 0) continue;  // keep the original rather than lose the part
    simplified.resize(count);
    part.vertices = std::move(vertices);
    part.uvs = std::move(uvs);
    part.indices = std::move(simplified);
  }
  mesh.RemoveDegenerate();
}

}  // namespace mjnav::scenes
