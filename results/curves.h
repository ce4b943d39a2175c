#pragma once
// The paper's curves (section 4, figure "nav"): success rate over the step budget, and success
// rate over the distance-to-goal threshold (stop disabled, 40 steps), per agent with mean and
// standard deviation over training seeds. CSV for tools, SVG for people.

#include <string>
#include <vector>

#include "benchmark/episodes.h"
#include "dataset/dataset.h"

namespace mjnav::results {

/// One agent's curve: y (mean and std over runs) at each x.
struct Curve {
  std::string agent;
  std::vector<double> x, mean, std;
};

/// Success rate (%) of `episodes` within budgets 1..max_steps: success taken in at most t actions.
std::vector<double> SuccessByBudget(const std::vector<benchmark::EpisodeResult>& episodes, int max_steps);

/// Success rate (%) for each distance threshold (m): an episode succeeds at a threshold when a
/// state of its path (the start included) lies within it of the target position and within
/// `angle_deg` of its heading (under `test`). The episodes should have run their whole budget with stop off.
std::vector<double> SuccessByThreshold(const std::vector<const dataset::Dataset*>& scenes,
                                       const std::vector<benchmark::EpisodeResult>& episodes,
                                       const std::vector<double>& thresholds, double angle_deg,
                                       benchmark::HeadingTest test = benchmark::HeadingTest::kStrict);

/// Mean and sample standard deviation over the runs (one y vector per run) at each x.
Curve CurveOverRuns(const std::string& agent, const std::vector<double>& x, const std::vector<std::vector<double>>& runs);

/// agent,<x_name>,mean,std rows.
std::string CurvesCsv(const std::vector<Curve>& curves, const std::string& x_name);

}  // namespace mjnav::results
