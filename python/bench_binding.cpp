// mjnav.bench: Python policies scored by the harness `mjnav bench` runs (results/bench_run.h),
// writing the same results folder.

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "benchmark/episodes.h"
#include "benchmark/policy.h"
#include "core/error.h"
#include "core/json_io.h"
#include "dataset/native_format.h"
#include "dataset/view_gather.h"
#include "results/bench_run.h"
#include "python/bindings.h"

namespace py = pybind11;

namespace mjnav::python {
namespace {

/// An attribute of `policy`, or `fallback` when it has none.
template <typename T>
T AttributeOr(const py::object& policy, const char* name, T fallback) {
  return py::hasattr(policy, name) ? policy.attr(name).cast<T>() : fallback;
}

/// A Python object shared by C++ code that runs without the GIL: copying the pointer touches no
/// Python reference count, and the last owner takes the GIL to release the object.
using SharedObject = std::shared_ptr<py::object>;

SharedObject Share(py::object o) {
  return SharedObject(new py::object(std::move(o)), [](py::object* p) {
    py::gil_scoped_acquire gil;
    delete p;
  });
}

/// A Python callable as a bench policy: called with a batch of queries (a dict of int32 arrays),
/// it returns [B, 7] action probabilities or [B] actions. The bench runs without the GIL; every
/// call into Python takes it.
class PythonPolicy : public benchmark::Policy {
 public:
  /// `scenes`: the bench's scenes, whose views are read when the policy asks for observations.
  PythonPolicy(SharedObject policy, std::string label, const benchmark::SplitScenes& scenes)
      : policy_(std::move(policy)), label_(std::move(label)) {
    std::string observations;
    int views = 0;
    {
      py::gil_scoped_acquire gil;
      const py::object& p = *policy_;
      MJNAV_CHECK(PyCallable_Check(p.ptr()), "policy '" << label_ << "': is not callable");
      name_ = AttributeOr<std::string>(p, "name", label_);
      stochastic_ = AttributeOr<bool>(p, "stochastic", false);
      semantic_ = AttributeOr<bool>(p, "semantic_goals", false);
      view_ = AttributeOr<bool>(p, "view_goals", true);
      observations = AttributeOr<std::string>(p, "observations", "");
      views = AttributeOr<int>(p, "views", 0);
    }
    if (observations.empty()) return;
    const dataset::Modalities modalities =
        dataset::ObservationModalities(observations, "policy '" + label_ + "': observations");
    std::vector<std::string> files;
    for (const auto& f : scenes.files) {
      files.push_back(f.string());
      data_.push_back(dataset::ReadDataset(f, true));
    }
    std::vector<const dataset::Dataset*> pointers;
    for (const auto& d : data_) pointers.push_back(&d);
    gather_ = std::make_unique<dataset::ViewGather>(pointers, files, views > 0 ? views : data_.front().grid.views,
                                                    modalities);
  }

  std::string name() const override { return name_; }
  bool stochastic() const override { return stochastic_; }
  bool semantic_goals() const override { return semantic_; }
  bool view_goals() const override { return view_; }

  std::vector<benchmark::ActionProbabilities> Act(const std::vector<benchmark::PolicyQuery>& queries) override {
    py::gil_scoped_acquire gil;
    const py::ssize_t n = py::ssize_t(queries.size());
    py::array_t<int32_t> scene(n), state(n), target(n), prev(n), label(n), episode(n), step(n);
    for (py::ssize_t i = 0; i < n; ++i) {
      const benchmark::PolicyQuery& q = queries[size_t(i)];
      scene.mutable_at(i) = q.scene, state.mutable_at(i) = q.state, target.mutable_at(i) = q.target;
      prev.mutable_at(i) = q.prev_action, label.mutable_at(i) = q.goal_label;
      episode.mutable_at(i) = q.episode, step.mutable_at(i) = q.step;
    }
    py::dict batch(py::arg("scene") = scene, py::arg("state") = state, py::arg("target") = target,
                   py::arg("prev_action") = prev, py::arg("goal_label") = label, py::arg("episode") = episode,
                   py::arg("step") = step);
    if (gather_) AddObservations(queries, batch);
    py::array answer = py::array::ensure((*policy_)(batch));
    MJNAV_CHECK(answer, "policy '" << label_ << "': returned something that is not an array");
    std::vector<benchmark::ActionProbabilities> out(queries.size());
    const char kind = answer.dtype().kind();
    if (answer.ndim() == 1 && answer.shape(0) == n && (kind == 'i' || kind == 'u')) {
      auto actions = answer.cast<py::array_t<int64_t, py::array::c_style | py::array::forcecast>>();
      for (py::ssize_t i = 0; i < n; ++i) {
        const int64_t a = actions.at(i);
        MJNAV_CHECK(a >= 0 && a < kNumActions,
                    "policy '" << label_ << "': action " << a << " for query " << i << " is not in 0.." << kNumActions - 1);
        out[size_t(i)].fill(0.f);
        out[size_t(i)][size_t(a)] = 1.f;
      }
      return out;
    }
    MJNAV_CHECK(answer.ndim() == 2 && answer.shape(0) == n && answer.shape(1) == kNumActions,
                "policy '" << label_ << "': returned an array of shape " << ShapeText(answer) << " for " << n
                           << " queries; expected [" << n << ", 7] action probabilities or [" << n << "] actions");
    auto p = answer.cast<py::array_t<float, py::array::c_style | py::array::forcecast>>();
    for (py::ssize_t i = 0; i < n; ++i) {
      benchmark::CheckActionProbabilities(p.data(i, 0), "policy '" + label_ + "': ", "query " + std::to_string(i));
      std::copy(p.data(i, 0), p.data(i, 0) + kNumActions, out[size_t(i)].begin());
    }
    return out;
  }

 private:
  /// The views of every query as mjnav.VectorEnv observes them: rgb/depth/semantic [B, K, ...],
  /// and for view goals target_rgb/target_depth/target_semantic [B, ...].
  void AddObservations(const std::vector<benchmark::PolicyQuery>& queries, py::dict& batch) const {
    const dataset::ViewGather& g = *gather_;
    const py::ssize_t n = py::ssize_t(queries.size()), k = g.k(), h = g.height(), w = g.width();
    const dataset::Modalities& m = g.modalities();
    const bool targets = std::any_of(queries.begin(), queries.end(), [](const auto& q) { return q.goal_label < 0; });
    py::array_t<uint8_t> rgb, target_rgb;
    py::array_t<float> depth, target_depth;
    py::array_t<int32_t> semantic, target_semantic;
    if (m.rgb) rgb = py::array_t<uint8_t>({n, k, h, w, py::ssize_t(3)}), target_rgb = py::array_t<uint8_t>({n, h, w, py::ssize_t(3)});
    if (m.depth) depth = py::array_t<float>({n, k, h, w}), target_depth = py::array_t<float>({n, h, w});
    if (m.semantic) semantic = py::array_t<int32_t>({n, k, h, w}), target_semantic = py::array_t<int32_t>({n, h, w});
    const size_t pixels = size_t(h * w);
    for (size_t i = 0; i < queries.size(); ++i) {
      const benchmark::PolicyQuery& q = queries[i];
      g.Node(q.scene, q.state, m.rgb ? rgb.mutable_data() + i * k * pixels * 3 : nullptr,
             m.depth ? depth.mutable_data() + i * k * pixels : nullptr,
             m.semantic ? semantic.mutable_data() + i * k * pixels : nullptr);
      if (targets)
        g.One(q.scene, q.target, m.rgb ? target_rgb.mutable_data() + i * pixels * 3 : nullptr,
              m.depth ? target_depth.mutable_data() + i * pixels : nullptr,
              m.semantic ? target_semantic.mutable_data() + i * pixels : nullptr);
    }
    if (m.rgb) batch["rgb"] = rgb;
    if (m.depth) batch["depth"] = depth;
    if (m.semantic) batch["semantic"] = semantic;
    if (!targets) return;  // the semantic suite: goal_label is the goal
    if (m.rgb) batch["target_rgb"] = target_rgb;
    if (m.depth) batch["target_depth"] = target_depth;
    if (m.semantic) batch["target_semantic"] = target_semantic;
  }

  static std::string ShapeText(const py::array& a) {
    std::string s = "(";
    for (py::ssize_t d = 0; d < a.ndim(); ++d) s += (d ? ", " : "") + std::to_string(a.shape(d));
    return s + (a.ndim() == 1 ? ",)" : ")");
  }

  SharedObject policy_;
  std::vector<dataset::Dataset> data_;  ///< with views, when the policy takes observations
  std::unique_ptr<dataset::ViewGather> gather_;
  std::string label_, name_;
  bool stochastic_ = false, semantic_ = false, view_ = true;
};

}  // namespace

void BindBench(py::module_& m) {
  m.def(
      "bench",
      [](py::dict agents, const std::string& data, const std::string& split, const std::string& out,
         const std::string& suite, const std::string& stop, uint64_t seed, int tasks_per_group, int novel_targets,
         int max_steps, double success_distance, double success_angle_deg, const std::string& goal_heading,
         int semantic_steps, int threshold_steps, int maps, const std::string& scene_dir, const std::string& tasks,
         bool force) {
        MJNAV_CHECK(!agents.empty(), "agents: give at least one, as {\"label\": policy}");
        // The settings as a bench record holds them, read and range-checked by the reader of
        // records (results/bench_folder.h): the ranges of bench's flags, in one place.
        const Json record = {{"data", data}, {"split", split}, {"suite", suite}, {"stop", stop}, {"tasks_file", tasks},
                             {"scene_dir", scene_dir}, {"tasks_per_group", tasks_per_group},
                             {"novel_targets", novel_targets}, {"max_steps", max_steps},
                             {"success_distance", success_distance}, {"success_angle_deg", success_angle_deg},
                             {"goal_heading", goal_heading}, {"semantic_steps", semantic_steps},
                             {"threshold_steps", threshold_steps}, {"maps", maps}, {"seed", seed}};
        results::BenchRunOptions o;
        o.s = results::ReadBenchSettings(JsonField(record, "mjnav.bench"));
        o.out = out;
        o.command = "mjnav.bench (Python)";
        o.suite_given = true;
        o.force = force;
        std::vector<results::BenchAgentSource> sources;
        for (auto [key, value] : agents) {
          const std::string label = py::str(key);
          const SharedObject policy = Share(py::reinterpret_borrow<py::object>(value));
          sources.push_back({label, {""}, [policy, label](const std::string&, const benchmark::SplitScenes& scenes) {
                               return std::unique_ptr<benchmark::Policy>(new PythonPolicy(policy, label, scenes));
                             }});
        }
        {
          py::gil_scoped_release unlocked;
          results::RunBench(o, sources);
        }
        return out;
      },
      py::arg("agents"), py::arg("data"), py::arg("split"), py::arg("out"), py::arg("suite") = "cross-scene",
      py::arg("stop") = "on", py::arg("seed") = 0, py::arg("tasks_per_group") = 1000, py::arg("novel_targets") = 40,
      py::arg("max_steps") = 100, py::arg("success_distance") = 1.0, py::arg("success_angle_deg") = 90.0,
      py::arg("goal_heading") = "strict", py::arg("semantic_steps") = 5, py::arg("threshold_steps") = 40,
      py::arg("maps") = 5, py::arg("scene_dir") = "", py::arg("tasks") = "", py::arg("force") = false,
      R"doc(
Scores Python policies as `mjnav bench` scores its agents, and writes the same results folder
(results.json with every episode, scores.json, table.md/.csv/.html/.tex, curves, maps).

agents: {label: policy}. A policy is a callable taking a batch of queries, a dict of int32 arrays
of one length B: scene (index into the split's scenes of the suite, in its order), state, target
(the target view's state), prev_action (-1 at an episode start), goal_label (semantic goals;
-1 for a target view), episode and step; it returns [B, 7] action probabilities or [B] actions.
Optional attributes: name (shown in the tables; default the label), stochastic (draw the action
from the probabilities with the bench's seeded generator instead of taking the most probable),
semantic_goals, view_goals, observations ("depth", "rgb", "rgbd", "semantic": the batch also holds
the views as mjnav.VectorEnv observes them, depth [B, K, H, W], target_depth [B, H, W], ...) and
views (K; default the data's views per node). The other arguments are `mjnav bench`'s flags, with their defaults and
ranges (success_angle_deg is --success-angle); a bad one raises mjnav.Error naming it.)doc");
}

}  // namespace mjnav::python
