#pragma once
// Resource limits checked before allocating from what an input claims, so that no input can
// make mjnav run out of memory or run for hours: each names the limit in its error.

#include <cstdint>

namespace mjnav {

/// Lattice points of one navigation grid (a 1 km x 1 km floor at a 0.5 m cell).
constexpr int64_t kMaxLatticePoints = int64_t(2000) * 2000;
/// Largest extent of a scene, room or imported floor along x or y, metres.
constexpr double kMaxSceneExtent = 1000.0;
/// Largest size of one catalog model or object along any axis, metres.
constexpr double kMaxModelSize = 100.0;
/// Vertices and triangles of one mesh file.
constexpr int64_t kMaxMeshVertices = 20'000'000;
/// Width or height of one image read from an input, pixels.
constexpr int kMaxImageSide = 8192;

}  // namespace mjnav
