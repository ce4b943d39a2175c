#include "scenes/mesh.h"

#include <cstdio>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

namespace mjnav::scenes {

int Mesh::num_triangles() const {
  int n = 0;
  for (const MeshPart& p : parts) n += p.num_triangles();
  return n;
}

std::pair<Eigen::Vector3f, Eigen::Vector3f> Mesh::Bounds() const {
  bool any = false;
  Eigen::Vector3f lo = Eigen::Vector3f::Zero(), hi = Eigen::Vector3f::Zero();
  for (const MeshPart& p : parts)
    for (const Eigen::Vector3f& v : p.vertices) {
      lo = any ? lo.cwiseMin(v) : v;
      hi = any ? hi.cwiseMax(v) : v;
      any = true;
    }
  return {lo, hi};
}

void Mesh::Transform(const Eigen::Matrix3f& rotation) {
  for (MeshPart& p : parts)
    for (Eigen::Vector3f& v : p.vertices) v = rotation * v;
}

void Mesh::ScaleAndShift(const Eigen::Vector3f& center, const Eigen::Vector3f& scale,
                         const Eigen::Vector3f& offset) {
  for (MeshPart& p : parts)
    for (Eigen::Vector3f& v : p.vertices) v = (v - center).cwiseProduct(scale) + offset;
}

void Mesh::RemoveDegenerate() {
  std::vector<MeshPart> kept;
  for (MeshPart& p : parts) {
    std::vector<uint32_t> indices;
    for (size_t t = 0; t + 2 < p.indices.size(); t += 3) {
      const auto& a = p.vertices[p.indices[t]];
      const auto& b = p.vertices[p.indices[t + 1]];
      const auto& c = p.vertices[p.indices[t + 2]];
      if ((b - a).cross(c - a).norm() > 1e-10f)
        indices.insert(indices.end(), {p.indices[t], p.indices[t + 1], p.indices[t + 2]});
    }
    if (indices.empty()) continue;
    std::vector<int64_t> remap(p.vertices.size(), -1);
    std::vector<Eigen::Vector3f> vertices;
    std::vector<Eigen::Vector2f> uvs;
    for (uint32_t& i : indices) {
      if (remap[i] < 0) {
        remap[i] = static_cast<int64_t>(vertices.size());
        vertices.push_back(p.vertices[i]);
        if (!p.uvs.empty()) uvs.push_back(p.uvs[i]);
      }
      i = static_cast<uint32_t>(remap[i]);
    }
    p.vertices = std::move(vertices);
    p.uvs = std::move(uvs);
    p.indices = std::move(indices);
    kept.push_back(std::move(p));
  }
  parts = std::move(kept);
}

namespace {

// MuJoCo 2.2's legacy mesh inertia (absolute pyramid volumes from the area-weighted face
// centroid) and its validity checks, so a part it would refuse is caught before writing.
bool MujocoAcceptsPart(const MeshPart& part) {
  const double kMinVal = 1e-10;  // well above MuJoCo's mjMINVAL, for float round-off
  double area = 0;
  Eigen::Vector3d facecen = Eigen::Vector3d::Zero();
  auto tri = [&](size_t t, Eigen::Vector3d& n, Eigen::Vector3d& c) {
    Eigen::Vector3d a = part.vertices[part.indices[t]].cast<double>();
    Eigen::Vector3d b = part.vertices[part.indices[t + 1]].cast<double>();
    Eigen::Vector3d d = part.vertices[part.indices[t + 2]].cast<double>();
    n = (b - a).cross(d - a);
    double len = n.norm();
    c = (a + b + d) / 3;
    if (len < 1e-15) return 0.0;
    n /= len;
    return len / 2;
  };
  Eigen::Vector3d n, c;
  for (size_t t = 0; t + 2 < part.indices.size(); t += 3) {
    double a = tri(t, n, c);
    facecen += a * c;
    area += a;
  }
  if (area < kMinVal) return false;
  facecen /= area;
  double volume = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  for (size_t t = 0; t + 2 < part.indices.size(); t += 3) {
    double a = tri(t, n, c);
    double vol = std::fabs((c - facecen).dot(n) * a / 3);
    volume += vol;
    com += vol * (c * 0.75 + facecen * 0.25);
  }
  if (volume < kMinVal) return false;
  com /= volume;
  Eigen::Matrix3d products = Eigen::Matrix3d::Zero();
  for (size_t t = 0; t + 2 < part.indices.size(); t += 3) {
    Eigen::Vector3d D = part.vertices[part.indices[t]].cast<double>() - com;
    Eigen::Vector3d E = part.vertices[part.indices[t + 1]].cast<double>() - com;
    Eigen::Vector3d F = part.vertices[part.indices[t + 2]].cast<double>() - com;
    Eigen::Vector3d nn = (E - D).cross(F - D);
    double len = nn.norm();
    if (len < 1e-15) continue;
    double vol = std::fabs(((D + E + F) / 3).dot(nn / len) * (len / 2) / 3);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        products(i, j) += vol / 20 *
                          (2 * (D[i] * D[j] + E[i] * E[j] + F[i] * F[j]) + D[i] * E[j] + D[j] * E[i] +
                           D[i] * F[j] + D[j] * F[i] + E[i] * F[j] + E[j] * F[i]);
  }
  Eigen::Matrix3d inertia = -products;
  inertia(0, 0) = products(1, 1) + products(2, 2);
  inertia(1, 1) = products(0, 0) + products(2, 2);
  inertia(2, 2) = products(0, 0) + products(1, 1);
  Eigen::Vector3d eig = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inertia).eigenvalues();
  double tol = 1e-6 * eig.cwiseAbs().maxCoeff();
  return eig.minCoeff() > 0 && eig[0] + eig[1] >= eig[2] - tol && eig[0] + eig[2] >= eig[1] - tol &&
         eig[1] + eig[2] >= eig[0] - tol;
}

// Adds a copy of every triangle 1 mm behind it, facing the other way.
void Thicken(MeshPart& part) {
  const size_t triangles = part.indices.size() / 3;
  for (size_t t = 0; t < triangles; ++t) {
    Eigen::Vector3f a = part.vertices[part.indices[3 * t]];
    Eigen::Vector3f b = part.vertices[part.indices[3 * t + 1]];
    Eigen::Vector3f c = part.vertices[part.indices[3 * t + 2]];
    Eigen::Vector3f n = (b - a).cross(c - a).normalized() * 0.001f;
    uint32_t base = static_cast<uint32_t>(part.vertices.size());
    part.vertices.insert(part.vertices.end(), {a - n, c - n, b - n});
    if (!part.uvs.empty()) {
      const Eigen::Vector2f ua = part.uvs[part.indices[3 * t]], ub = part.uvs[part.indices[3 * t + 1]],
                            uc = part.uvs[part.indices[3 * t + 2]];
      part.uvs.insert(part.uvs.end(), {ua, uc, ub});
    }
    part.indices.insert(part.indices.end(), {base, base + 1, base + 2});
  }
}

}  // namespace

int Mesh::MakeMujocoCompatible() {
  int dropped = 0;
  std::vector<MeshPart> kept;
  for (MeshPart& p : parts) {
    if (!MujocoAcceptsPart(p)) Thicken(p);
    if (!MujocoAcceptsPart(p)) {
      ++dropped;
      continue;
    }
    kept.push_back(std::move(p));
  }
  parts = std::move(kept);
  return dropped;
}

Eigen::Matrix3f YUpToZUp() {
  Eigen::Matrix3f r;
  r << -1, 0, 0, 0, 0, 1, 0, 1, 0;
  return r;
}

std::string PartToObj(const MeshPart& part) {
  // Every triangle gets its own vertex lines: MuJoCo 2.2 rejects an OBJ in which two faces
  // use the same directed edge ("inconsistent orientation"), which real catalog models do;
  // it merges the repeated vertices again itself after that check.
  std::string out;
  out.reserve(part.indices.size() * 40);
  out += "# written by mjnav\no part\n";
  char line[128];
  for (uint32_t i : part.indices) {
    const Eigen::Vector3f& v = part.vertices[i];
    std::snprintf(line, sizeof line, "v %.6g %.6g %.6g\n", v.x(), v.y(), v.z());
    out += line;
  }
  const bool textured = !part.uvs.empty();
  if (textured) {
    for (uint32_t i : part.indices) {
      std::snprintf(line, sizeof line, "vt %.6g %.6g\n", part.uvs[i].x(), part.uvs[i].y());
      out += line;
    }
  }
  for (size_t t = 0; t + 2 < part.indices.size(); t += 3) {
    if (textured)
      std::snprintf(line, sizeof line, "f %zu/%zu %zu/%zu %zu/%zu\n", t + 1, t + 1, t + 2, t + 2,
                    t + 3, t + 3);
    else
      std::snprintf(line, sizeof line, "f %zu %zu %zu\n", t + 1, t + 2, t + 3);
    out += line;
  }
  return out;
}

}  // namespace mjnav::scenes
