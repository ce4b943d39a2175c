#include "scenes/model_library.h"

#include <cstdlib>
#include <cstring>

#include "core/atomic_file.h"
#include "core/error.h"
#include "scenes/texture_decode.h"

namespace fs = std::filesystem;

namespace mjnav::scenes {
namespace {

constexpr char kMagic[8] = {'M', 'J', 'N', 'M', 'E', 'S', 'H', '2'};
constexpr int kProcessingVersion = 3;  // bump when LoadModel's output changes

uint64_t Fnv1a(const std::string& s) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::string CacheKey(const Catalog& catalog, const CatalogEntry& entry, const std::string& what,
                     int budget, bool textured = false) {
  std::string key = what + "|" + std::to_string(kProcessingVersion) + "|" +
                    catalog.Fingerprint(entry) + "|" + entry.id + "|" + entry.model + "|" +
                    std::to_string(budget);
  for (int k = 0; k < 3; ++k) key += "|" + std::to_string(entry.size[k]);
  for (int k = 0; k < 9; ++k) key += "|" + std::to_string(entry.model_rotation(k / 3, k % 3));
  key += entry.y_up ? "|y" : "|z";
  if (textured) key += "|textured" + std::to_string(kMaxTextureSide);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(Fnv1a(key)));
  return hex;
}

template <typename T>
void Put(std::string& out, const T& value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof(T));
}

std::string Serialize(const Mesh& mesh) {
  std::string out(kMagic, sizeof kMagic);
  Put(out, static_cast<uint32_t>(mesh.parts.size()));
  for (const MeshPart& p : mesh.parts) {
    Put(out, static_cast<uint32_t>(p.material.size()));
    out += p.material;
    for (float c : p.color) Put(out, c);
    Put(out, static_cast<uint32_t>(p.vertices.size()));
    out.append(reinterpret_cast<const char*>(p.vertices.data()), p.vertices.size() * 12);
    Put(out, static_cast<uint32_t>(p.indices.size()));
    out.append(reinterpret_cast<const char*>(p.indices.data()), p.indices.size() * 4);
    Put(out, static_cast<uint32_t>(p.uvs.size()));
    out.append(reinterpret_cast<const char*>(p.uvs.data()), p.uvs.size() * 8);
    Put(out, static_cast<uint32_t>(p.texture.width));
    Put(out, static_cast<uint32_t>(p.texture.height));
    out.append(reinterpret_cast<const char*>(p.texture.rgb.data()), p.texture.rgb.size());
  }
  return out;
}

// Returns false on anything unexpected; a bad cache file is rebuilt, never trusted.
bool Deserialize(const std::string& bytes, Mesh& mesh) {
  size_t pos = 0;
  auto take = [&](void* dst, size_t n) {
    if (pos + n > bytes.size()) return false;
    if (n == 0) return true;  // an empty vector's data() may be null, which memcpy must not get
    std::memcpy(dst, bytes.data() + pos, n);
    pos += n;
    return true;
  };
  char magic[8];
  if (!take(magic, 8) || std::memcmp(magic, kMagic, 8) != 0) return false;
  uint32_t parts = 0;
  if (!take(&parts, 4) || parts > 100000) return false;
  mesh.parts.resize(parts);
  for (MeshPart& p : mesh.parts) {
    uint32_t n = 0;
    if (!take(&n, 4) || n > 4096) return false;
    p.material.resize(n);
    if (!take(p.material.data(), n) || !take(p.color.data(), 16)) return false;
    if (!take(&n, 4) || n > (1u << 26)) return false;
    p.vertices.resize(n);
    if (!take(p.vertices.data(), size_t(n) * 12)) return false;
    if (!take(&n, 4) || n > (1u << 28) || n % 3) return false;
    p.indices.resize(n);
    if (!take(p.indices.data(), size_t(n) * 4)) return false;
    for (uint32_t i : p.indices)
      if (i >= p.vertices.size()) return false;
    if (!take(&n, 4) || (n != 0 && n != p.vertices.size())) return false;
    p.uvs.resize(n);
    if (!take(p.uvs.data(), size_t(n) * 8)) return false;
    uint32_t w = 0, h = 0;
    if (!take(&w, 4) || !take(&h, 4) || w > 4096 || h > 4096) return false;
    p.texture.width = int(w);
    p.texture.height = int(h);
    p.texture.rgb.resize(size_t(w) * h * 3);
    if (!take(p.texture.rgb.data(), p.texture.rgb.size())) return false;
  }
  return pos == bytes.size();
}

bool ReadCache(const fs::path& file, Mesh& mesh) {
  std::error_code ec;
  if (file.empty() || !fs::exists(file, ec)) return false;
  try {
    return Deserialize(ReadFile(file), mesh);
  } catch (const Error&) {
    return false;
  }
}

void WriteCache(const fs::path& file, const std::string& bytes) {
  if (file.empty()) return;
  try {
    std::error_code ec;
    fs::create_directories(file.parent_path(), ec);
    WriteFileAtomic(file, bytes);
  } catch (const Error&) {
    // A read-only cache only costs time.
  }
}

fs::path CacheFile(const ModelOptions& options, const std::string& key) {
  return options.cache_dir.empty() ? fs::path() : options.cache_dir / "models" / (key + ".mesh");
}

}  // namespace

fs::path DefaultCacheDir() {
  if (const char* dir = std::getenv("MJNAV_CACHE_DIR"); dir && *dir) return dir;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return fs::path(xdg) / "mjnav";
  if (const char* home = std::getenv("HOME"); home && *home) return fs::path(home) / ".cache" / "mjnav";
  return fs::temp_directory_path() / "mjnav-cache";
}

void FitToBox(Mesh& mesh, const CatalogEntry& entry, const Eigen::Vector3d& size) {
  mesh.Transform(entry.model_rotation.cast<float>());
  if (entry.y_up) mesh.Transform(YUpToZUp());
  auto [lo, hi] = mesh.Bounds();
  Eigen::Vector3f extent = (hi - lo).cwiseMax(Eigen::Vector3f::Constant(1e-6f));
  Eigen::Vector3f scale = size.cast<float>().cwiseQuotient(extent);
  Eigen::Vector3f center((lo.x() + hi.x()) / 2, (lo.y() + hi.y()) / 2, lo.z());
  mesh.ScaleAndShift(center, scale, Eigen::Vector3f::Zero());
}

Mesh LoadModel(const Catalog& catalog, const CatalogEntry& entry, const ModelOptions& options) {
  const fs::path file = CacheFile(
      options, CacheKey(catalog, entry, "model", options.triangle_budget, options.textured));
  Mesh mesh;
  if (ReadCache(file, mesh)) return mesh;
  mesh = catalog.LoadRaw(entry);
  for (MeshPart& part : mesh.parts) {
    if (options.textured && !part.texture.empty()) continue;
    part.uvs.clear();
    part.texture = {};
  }
  SimplifyMesh(mesh, options.triangle_budget);
  FitToBox(mesh, entry, entry.size);
  mesh.RemoveDegenerate();
  mesh.MakeMujocoCompatible();
  MJNAV_CHECK(mesh.num_triangles() > 0, catalog.name() << ": model '" << entry.id
                                                       << "' has no triangles left");
  WriteCache(file, Serialize(mesh));
  return mesh;
}

int RawTriangleCount(const Catalog& catalog, const CatalogEntry& entry,
                     const ModelOptions& options) {
  const fs::path file = CacheFile(options, CacheKey(catalog, entry, "count", 0));
  std::error_code ec;
  if (!file.empty() && fs::exists(file, ec)) {
    try {
      return std::stoi(ReadFile(file));
    } catch (...) {
    }
  }
  int count = catalog.LoadRaw(entry).num_triangles();
  WriteCache(file, std::to_string(count));
  return count;
}

}  // namespace mjnav::scenes
