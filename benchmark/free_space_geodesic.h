#pragma once
// The shortest collision-free path in the floor plane, at any angle, as Habitat's navmesh
// geodesic measures it (its SPL reads `info.geodesic_distance` as that), instead of the length
// of the lattice moves (up to several times longer: moves go 4 or 8 ways only).

#include <vector>

#include "dataset/dataset.h"

namespace mjnav::benchmark {

/// Metres from every node to the nearest of `target_nodes` along a collision-free polyline in
/// the plane, infinity where unreachable. The free region of a lattice: the squares whose four
/// corners are navigable nodes with the four moves between them, and the moves themselves (a
/// corridor one node wide). The search is Theta* (Nash et al. 2007): Dijkstra over the moves,
/// where a node takes its neighbour's parent when it sees that parent in a straight line; an
/// open room gives the straight-line distance. Scans without a lattice have no free region
/// beyond their moves: their geodesic along the moves (GeodesicTo).
std::vector<double> FreeSpaceGeodesicTo(const dataset::Dataset& data, const std::vector<int>& target_nodes);

}  // namespace mjnav::benchmark
