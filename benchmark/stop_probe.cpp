#include "benchmark/stop_probe.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

#include "core/error.h"
#include "core/rng.h"

namespace mjnav::benchmark {

StopProbeResult ProbeStop(Policy& policy, const std::vector<const dataset::Dataset*>& datasets,
                          const std::vector<StopProbeGoal>& goals, const StopProbeOptions& options) {
  MJNAV_CHECK(options.batch >= 1, "stop probe: batch " << options.batch << " is not positive");
  StopProbeResult r;
  std::vector<float> scores;
  std::vector<uint8_t> labels;
  std::vector<PolicyQuery> batch;
  auto flush = [&] {
    if (batch.empty()) return;
    const std::vector<ActionProbabilities> p = policy.Act(batch);
    const std::vector<float> s = policy.StopScores(batch);
    MJNAV_CHECK(p.size() == batch.size() && s.size() == batch.size(),
                policy.name() << ": answered " << p.size() << " of " << batch.size() << " queries");
    for (size_t i = 0; i < batch.size(); ++i) {
      const bool inside = labels[labels.size() - batch.size() + i];
      const bool stop = std::max_element(p[i].begin(), p[i].end()) - p[i].begin() == kStop;
      r.stops += stop;
      r.stops_inside += stop && inside;
      MJNAV_CHECK(std::isfinite(s[i]), policy.name() << ": a stop score that is not finite (" << s[i] << ")");
      scores.push_back(s[i]);
    }
    batch.clear();
  };
  for (const StopProbeGoal& g : goals) {
    MJNAV_CHECK(g.scene >= 0 && g.scene < int(datasets.size()), "stop probe: scene " << g.scene << " out of range");
    const dataset::Dataset& d = *datasets[size_t(g.scene)];
    MJNAV_CHECK(g.target >= 0 && g.target < d.num_states(), d.scene << ": target state " << g.target << " out of range");
    const std::vector<int> steps = ActionsTo(d, g.target);
    for (int s = 0; s < d.num_states(); ++s) {
      if (steps[s] < 0 || (options.max_actions > 0 && steps[s] > options.max_actions)) continue;
      const bool inside = options.region.Contains(d, s, g.target);
      PolicyQuery q;
      q.scene = g.scene;
      q.state = s;
      q.target = g.target;
      q.episode = int(batch.size());
      batch.push_back(q);
      labels.push_back(inside);
      ++r.states;
      r.in_region += inside;
      if (int(batch.size()) == options.batch) flush();
    }
  }
  flush();
  r.auc = RocAuc(scores, labels);
  return r;
}

double RocAuc(const std::vector<float>& scores, const std::vector<uint8_t>& labels) {
  MJNAV_CHECK(scores.size() == labels.size(), "RocAuc: " << scores.size() << " scores, " << labels.size() << " labels");
  std::vector<size_t> order(scores.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return scores[a] < scores[b]; });
  // Mann-Whitney: the positives' mean rank among all, ties given their mean rank.
  double positive_ranks = 0;
  int64_t positives = 0;
  for (size_t i = 0; i < order.size();) {
    size_t j = i;
    while (j < order.size() && scores[order[j]] == scores[order[i]]) ++j;
    const double rank = 0.5 * double(i + 1 + j);  // mean of ranks i+1 .. j
    for (size_t t = i; t < j; ++t)
      if (labels[order[t]]) {
        positive_ranks += rank;
        ++positives;
      }
    i = j;
  }
  const int64_t negatives = int64_t(order.size()) - positives;
  if (positives == 0 || negatives == 0) return 0.5;
  return (positive_ranks - 0.5 * double(positives) * double(positives + 1)) / (double(positives) * double(negatives));
}

std::vector<StopProbeGoal> ProbeGoals(const Split& split, const std::string& split_file, const SplitScenes& scenes,
                                      const std::string& targets, int per_scene, uint64_t seed) {
  std::vector<StopProbeGoal> goals;
  for (size_t i = 0; i < scenes.names.size(); ++i) {
    std::set<int> trained;
    if (auto it = split.targets.find(scenes.names[i]); it != split.targets.end())
      for (const auto& t : it->second) trained.insert(t.state);
    if (targets == "trained") {
      for (int s : trained) goals.push_back({int(i), s});
      continue;
    }
    Rng rng = ChildRng(seed, 777000 + i);
    const auto views = PickTargetViews(scenes.data[i], per_scene + int(trained.size()), rng);
    int taken = 0;
    for (const auto& v : views)
      if (taken < per_scene && !trained.count(v.state)) {
        goals.push_back({int(i), v.state});
        ++taken;
      }
  }
  MJNAV_CHECK(!goals.empty(), split_file << ": no " << targets << " targets to probe");
  return goals;
}

}  // namespace mjnav::benchmark
