#include "benchmark/habitat_episodes.h"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "benchmark/free_space_geodesic.h"
#include "benchmark/scene_graph.h"
#include "benchmark/task_sampler.h"
#include "core/atomic_file.h"
#include "core/error.h"

namespace mjnav::benchmark {

namespace {

constexpr double kPi = 3.14159265358979323846;

Json HabitatPosition(const Eigen::Vector3d& p, double floor_z) { return {p.x(), floor_z, -p.y()}; }

/// Habitat's agent rotation for our heading: a turn of h - 90 degrees about its y axis.
Json HabitatRotation(double heading_deg) {
  const double theta = (heading_deg - 90.0) * kPi / 180.0;
  return {0.0, std::sin(theta / 2), 0.0, std::cos(theta / 2)};
}

std::string Basename(const std::string& path) {
  size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

/// goals_by_category["SCENE_CATEGORY"]: the category's objects, each with its goal views.
Json ObjectGoals(const dataset::Dataset& d, const std::string& category, double goal_radius) {
  std::map<int, const dataset::ObjectRecord*> object;
  for (const auto& o : d.objects) object[o.id] = &o;
  std::map<int, std::vector<int>> views;
  for (const auto& r : d.visibility) {
    auto it = object.find(r.object);
    if (r.target_candidate && it != object.end() && it->second->category == category) views[r.object].push_back(r.state);
  }
  Json goals = Json::array();
  for (auto& [id, states] : views) {
    std::sort(states.begin(), states.end());
    states.erase(std::unique(states.begin(), states.end()), states.end());
    const dataset::ObjectRecord& o = *object[id];
    Json points = Json::array();
    for (int s : states)
      points.push_back({{"agent_state", {{"position", HabitatPosition(d.position[s], 0.0)},
                                         {"rotation", HabitatRotation(d.heading_deg[s])}}},
                        {"iou", 1.0}});
    goals.push_back({{"position", {o.position.x(), o.position.z() + 0.5 * o.size.z(), -o.position.y()}},
                     {"radius", goal_radius},
                     {"object_id", id},
                     {"object_name", o.name},
                     {"object_category", category},
                     {"view_points", points}});
  }
  return goals;
}

}  // namespace

Json HabitatEpisodes(const std::vector<const dataset::Dataset*>& scenes, const std::vector<std::string>& scene_ids,
                     const std::vector<Task>& tasks, double goal_radius) {
  Json episodes = Json::array(), goals_by_category = Json::object(), category_ids = Json::object();
  // Per goal (scene, label, target or -1): the free-space and the lattice geodesics, per node.
  std::map<std::tuple<int, int, int>, std::pair<std::vector<double>, std::vector<double>>> geodesics;
  for (size_t i = 0; i < tasks.size(); ++i) {
    const Task& t = tasks[i];
    const dataset::Dataset& d = *scenes[t.scene];
    const auto key = std::make_tuple(t.scene, t.goal_label, t.goal_label >= 0 ? -1 : t.target);
    auto g = geodesics.find(key);
    if (g == geodesics.end()) {
      // To the target's location; for ObjectNav to the nearest view point (Habitat's measure).
      std::vector<int> nodes = {d.node[t.target]};
      if (t.goal_label >= 0) {
        nodes.clear();
        for (int v : dataset::CategoryViews(d, SemanticCategories()[size_t(t.goal_label)])) nodes.push_back(d.node[v]);
      }
      g = geodesics.emplace(key, std::make_pair(FreeSpaceGeodesicTo(d, nodes), GeodesicToAny(d, nodes))).first;
    }
    // Habitat's SPL reads geodesic_distance as the navmesh's shortest path: any angle in the
    // free plane. The length of the lattice moves is kept apart.
    const double geodesic = g->second.first[d.node[t.start]], grid = g->second.second[d.node[t.start]];
    // Positions on the floor (Habitat places the agent's base there), heights in its y.
    Json e = {{"episode_id", std::to_string(i)}, {"scene_id", scene_ids[t.scene]},
              {"start_position", HabitatPosition(d.position[t.start], 0.0)},
              {"start_rotation", HabitatRotation(d.heading_deg[t.start])}};
    if (t.goal_label < 0) {
      e["goals"] = {{{"position", HabitatPosition(d.position[t.target], 0.0)}, {"radius", goal_radius}}};
      e["info"] = {{"geodesic_distance", geodesic}, {"grid_geodesic_distance", grid}, {"group", t.group}, {"target_heading_deg", d.heading_deg[t.target]},
                   {"goal_rotation", HabitatRotation(d.heading_deg[t.target])}};
    } else {
      const std::string& category = SemanticCategories()[size_t(t.goal_label)];
      const std::string key = Basename(scene_ids[t.scene]) + "_" + category;
      if (!goals_by_category.contains(key)) goals_by_category[key] = ObjectGoals(d, category, goal_radius);
      category_ids[category] = t.goal_label;
      // The goal object seen from the task's target view (a candidate of the category there).
      const std::map<int, std::string> category_of = d.ObjectCategories();
      int closest = -1;
      for (const auto& r : d.visibility) {
        auto it = category_of.find(r.object);
        if (r.state == t.target && r.target_candidate && it != category_of.end() && it->second == category)
          closest = r.object;
      }
      e["goals"] = Json::array();
      e["object_category"] = category;
      e["start_room"] = nullptr;
      e["shortest_paths"] = nullptr;
      e["info"] = {{"geodesic_distance", geodesic}, {"grid_geodesic_distance", grid},
                   {"euclidean_distance", (d.position[t.target] - d.position[t.start]).head<2>().norm()},
                   {"closest_goal_object_id", closest}};
    }
    episodes.push_back(e);
  }
  Json out = {{"episodes", episodes}};
  if (!goals_by_category.empty()) {
    out["goals_by_category"] = goals_by_category;
    out["category_to_task_category_id"] = category_ids;
    out["category_to_scene_annotation_category_id"] = category_ids;
  }
  return out;
}

void WriteJsonGz(const std::filesystem::path& path, const Json& j) {
  const std::string text = j.dump();
  z_stream z{};
  // windowBits 15 + 16: a gzip header, with no file name or time in it (same input, same bytes).
  MJNAV_CHECK(deflateInit2(&z, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) == Z_OK, path.string() << ": zlib init failed");
  std::string out(deflateBound(&z, uLong(text.size())) + 64, '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(text.data()));
  z.avail_in = uInt(text.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = uInt(out.size());
  int rc = deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  MJNAV_CHECK(rc == Z_STREAM_END, path.string() << ": gzip compression failed");
  WriteFileAtomic(path, out);
}

}  // namespace mjnav::benchmark
