#pragma once
// The pictures of one `mjnav bench` run, written into its results folder: the success curves
// (curve_steps.svg/.csv, curve_threshold.svg/.csv) and the trajectory maps (maps/task_N.svg).

#include <filesystem>
#include <string>
#include <vector>

#include "benchmark/episodes.h"
#include "dataset/dataset.h"
#include "results/trajectory_map.h"

namespace mjnav::results {

/// What one agent's runs gave: per run (training seed), the suite's episodes and the
/// full-budget ones (stop off, no early end) of the threshold curve.
struct AgentEpisodes {
  std::string agent;
  std::vector<std::string> runs;
  std::vector<std::vector<benchmark::EpisodeResult>> episodes, full_budget;
};

struct CurveSettings {
  int max_steps = 100;        ///< budgets 1..max_steps
  int threshold_steps = 40;   ///< the full-budget episodes' length, for the title
  double angle_deg = 90;      ///< heading tolerance of the distance thresholds
  benchmark::HeadingTest heading_test = benchmark::HeadingTest::kStrict;
  std::string title;          ///< e.g. "Cross-scene, stop on"
};

/// The step-budget curve of every agent, and the distance-threshold curve of those that have
/// full-budget episodes (none: no threshold files).
void WriteCurves(const std::filesystem::path& out, const std::vector<const dataset::Dataset*>& scenes,
                 const std::vector<AgentEpisodes>& agents, const CurveSettings& settings);

/// Maps of the first task of each group (at most `count`) with every agent's first run; maps
/// of an earlier run into the same folder are removed first. `walls` (optional, per scene):
/// the scenes' real walls, drawn instead of the lattice's blocked moves.
void WriteMaps(const std::filesystem::path& out, const std::vector<const dataset::Dataset*>& scenes,
               const std::vector<std::string>& scene_names, const std::vector<benchmark::Task>& tasks,
               const std::vector<AgentEpisodes>& agents, int count, double goal_radius,
               const std::vector<WallPolygons>* walls = nullptr);

}  // namespace mjnav::results
