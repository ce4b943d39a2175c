#include "scenes/scene_folder.h"

#include <algorithm>
#include <cmath>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/hash.h"
#include "core/json_io.h"
#include "core/rng.h"
#include "scenes/mujoco_model.h"
#include "scenes/nav_grid.h"
#include "scenes/scene_map.h"

namespace fs = std::filesystem;

namespace mjnav::scenes {

NavGraph WriteSceneFiles(const SceneSpec& spec, const std::map<std::string, PreparedModel>& models,
                         const Mesh& structure, const fs::path& dir) {
  WriteMjcf(spec, models, structure, dir);
  ModelPtr model = LoadMjcf(dir / kSceneXml);
  NavGraph graph = ComputeNavGraph(model.get(), spec.grid, spec.name);
  WriteJsonFile(dir / kNavGraphJson, graph.ToJson());
  WriteJsonFile(dir / kSceneJson, spec.ToJson());
  DrawSceneMap(spec, graph, model.get()).WritePng(dir / kMapPng);
  return graph;
}

std::string CheckSceneOnGrid(const SceneSpec& spec, const NavGraph& graph, int min_nodes) {
  if (graph.num_nodes() < min_nodes)
    return std::to_string(graph.num_nodes()) + " navigable nodes, fewer than " + std::to_string(min_nodes);
  for (const Room& r : spec.rooms) {
    bool any = false;
    for (int n = 0; n < graph.num_nodes() && !any; ++n) {
      Eigen::Vector2d p = graph.NodePosition(n);
      any = r.rect.Contains(p.x(), p.y());
    }
    if (!any) return "room " + std::to_string(r.id) + " (" + r.type + ") has no navigable node";
  }
  for (const SceneObject& o : spec.objects) {
    Rect f = o.Footprint();
    bool near = false;
    for (int n = 0; n < graph.num_nodes() && !near; ++n) {
      near = f.Distance(graph.NodePosition(n)) <= 1.0;
    }
    if (!near) return "object " + std::to_string(o.id) + " (" + o.category + ") has no navigable node within 1 m";
  }
  return "";
}

GeneratedScene GenerateSceneFolder(const GeneratorParams& params, const Catalog& catalog,
                                   const ModelOptions& models, uint64_t seed,
                                   const std::string& name, const fs::path& out_dir) {
  constexpr int kMaxAttempts = 40;
  std::string last_problem = "no layout fitted";
  for (int attempt = 0; attempt < kMaxAttempts; ++attempt) {
    Rng rng = ChildRng(seed, static_cast<uint64_t>(attempt));
    GeneratedScene out;
    out.spec.name = name;
    out.spec.seed = seed;
    if (!GenerateLayout(params, catalog, rng, out.spec, &last_problem)) continue;
    StagingDir staging(out_dir / name);
    auto prepared = PrepareModels(out.spec, catalog, models);
    try {
      out.graph = WriteSceneFiles(out.spec, prepared, Mesh{}, staging.path());
    } catch (const WriteError&) {
      throw;  // a full disk is no reason to try another layout
    } catch (const Error& e) {
      last_problem = e.what();
      continue;
    }
    last_problem = CheckSceneOnGrid(out.spec, out.graph, params.MinNavigableNodes());
    if (!last_problem.empty()) continue;
    staging.Commit();
    out.attempts = attempt + 1;
    return out;
  }
  MJNAV_FAIL(name << ": no valid " << params.kind << " after " << kMaxAttempts
                  << " layouts (last problem: " << last_problem << ")");
}

LoadedScene LoadSceneFolder(const fs::path& dir) {
  MJNAV_CHECK(fs::is_directory(dir), dir.string() << ": not a scene folder");
  MJNAV_CHECK(fs::exists(dir / kSceneJson),
              dir.string() << ": not a scene folder (no " << kSceneJson
                           << "; mjnav scenes generate or scenes import make one)");
  LoadedScene s;
  s.spec = ReadSceneSpec(dir / kSceneJson);
  const fs::path graph_file = dir / kNavGraphJson;
  Json j = ReadJsonFile(graph_file);
  s.graph = NavGraph::FromJson(JsonField(j, graph_file.string()));
  return s;
}

std::string SceneFolderHash(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().filename() != kMapPng) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  ContentHash hash;
  for (const auto& file : files) {
    hash.Add(fs::relative(file, dir).generic_string());
    hash.Add(std::string(1, '\0'));
    hash.Add(ReadFile(file));
  }
  return hash.Hex();
}

}  // namespace mjnav::scenes
