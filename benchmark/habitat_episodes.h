#pragma once
// Tasks as Habitat episodes (`{split}.json.gz`, read by habitat-lab's PointNavDatasetV1 and
// ObjectNavDatasetV1). View goals: PointNav episodes (episode_id, scene_id, start_position,
// start_rotation as quaternion x, y, z, w, goals [{position, radius}], info.geodesic_distance:
// the shortest collision-free path in the plane, as Habitat's navmesh measures it
// (FreeSpaceGeodesicTo), with the lattice moves' length in info.grid_geodesic_distance; the goal
// view's rotation in info.goal_rotation). Semantic goals: ObjectNav episodes
// (object_category, goals [] filled by Habitat from goals_by_category["SCENE_CATEGORY"]: every
// object of the category with its goal views as view_points). Habitat's frame is y up with -z
// forward: our (x, y, z) is its (x, z, -y) and a heading h is a turn of h - 90 degrees about its y.

#include <filesystem>
#include <string>
#include <vector>

#include "benchmark/episodes.h"
#include "core/json_io.h"
#include "dataset/dataset.h"

namespace mjnav::benchmark {

/// `scene_ids[k]` names scene k in the episodes (e.g. its scene.xml path).
Json HabitatEpisodes(const std::vector<const dataset::Dataset*>& scenes, const std::vector<std::string>& scene_ids,
                     const std::vector<Task>& tasks, double goal_radius);

/// Writes `j` gzip-compressed, atomically.
void WriteJsonGz(const std::filesystem::path& path, const Json& j);

}  // namespace mjnav::benchmark
