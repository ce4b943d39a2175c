// The C++ core of mjnav.VectorEnv and mjnav.Env (python/mjnav/env.py): a suite's tasks stepped
// by benchmark::NavEnv, the observations gathered by dataset::ViewGather, every array of a step
// written by StepColumns into NumPy arrays it allocates.

#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "benchmark/nav_env.h"
#include "benchmark/task_sampler.h"
#include "core/error.h"
#include "core/json_io.h"
#include "dataset/view_gather.h"
#include "python/bindings.h"
#include "python/env_columns.h"
#include "results/bench_run.h"

namespace py = pybind11;

namespace mjnav::python {
namespace {

/// The reward terms from a dict of numbers (unknown keys and non-finite values refused).
benchmark::RewardTerms ReadRewardTerms(const py::dict& terms) {
  Json j = Json::object();
  for (auto [key, value] : terms) {
    const double v = value.cast<double>();
    MJNAV_CHECK(std::isfinite(v), "reward: " << std::string(py::str(key)) << ": must be a finite number, got " << v);
    j[std::string(py::str(key))] = v;
  }
  const JsonField f(j, "reward");
  f.AllowOnly({"progress", "step", "collision", "success"});
  benchmark::RewardTerms r;
  if (f.Has("progress")) r.progress = f["progress"].NumberIn(-1e6, 1e6);
  if (f.Has("step")) r.step = f["step"].NumberIn(-1e6, 1e6);
  if (f.Has("collision")) r.collision = f["collision"].NumberIn(-1e6, 1e6);
  if (f.Has("success")) r.success = f["success"].NumberIn(-1e6, 1e6);
  return r;
}

/// A dict of str, int and float values as a JSON object, for the typed readers of records.
Json ToJson(const py::dict& values) {
  Json j = Json::object();
  for (auto [key, value] : values) {
    const std::string name = py::str(key);
    if (py::isinstance<py::bool_>(value)) j[name] = value.cast<bool>();
    else if (py::isinstance<py::int_>(value) && value.cast<py::int_>() >= py::int_(0)) j[name] = value.cast<uint64_t>();
    else if (py::isinstance<py::int_>(value)) j[name] = value.cast<int64_t>();
    else if (py::isinstance<py::float_>(value)) j[name] = value.cast<double>();
    else if (py::isinstance<py::str>(value)) j[name] = value.cast<std::string>();
    else MJNAV_FAIL(name << ": expected a number or a string, got " << std::string(py::str(value.get_type())));
  }
  return j;
}

class NavEnvCore {
 public:
  NavEnvCore(const py::dict& settings, bool suite_given, int num_envs, const std::string& observations, int views,
             const py::dict& reward, bool shuffle, bool stochastic, bool single, bool copy)
      : single_(single), copy_(copy), stochastic_(stochastic) {
    MJNAV_CHECK(!single || num_envs == 1, "Env: one environment, not " << num_envs);
    const Json record = ToJson(settings);
    s_ = results::ReadBenchSettings(JsonField(record, "mjnav.VectorEnv"));
    const benchmark::NavEnvSettings env_settings{s_.episodes, ReadRewardTerms(reward), shuffle};
    const dataset::Modalities modalities = dataset::ObservationModalities(observations, "observations");
    {
      py::gil_scoped_release unlocked;
      results::BenchSuite suite = results::LoadBenchSuite(s_, suite_given, true);
      names_ = suite.scenes.names;
      for (const auto& f : suite.scenes.files) files_.push_back(f.string());
      data_ = std::move(suite.scenes.data);  // the tasks name scenes by index, not by pointer
      std::vector<const dataset::Dataset*> scenes;
      for (const auto& d : data_) scenes.push_back(&d);
      const int k = views > 0 ? views : data_.front().grid.views;
      gather_ = std::make_unique<dataset::ViewGather>(scenes, files_, k, modalities);
      env_ = std::make_unique<benchmark::NavEnv>(scenes, suite.tasks, env_settings, num_envs);
    }
    columns_ = std::make_unique<StepColumns>(*gather_, label_goals());
    for (const Column& c : columns_->all()) {  // made once: a step makes ~25 arrays
      dtypes_.push_back(py::dtype(std::string(1, c.dtype)));
      keys_.push_back(py::str(c.name));
      std::vector<py::ssize_t> shape;
      if (!single_) shape.push_back(num_envs);
      shape.insert(shape.end(), c.row_shape.begin(), c.row_shape.end());
      shapes_.push_back(shape);
    }
    pools_.resize(columns_->all().size());
  }

  bool label_goals() const { return s_.suite == "semantic"; }
  const benchmark::NavEnv& env() const {
    MJNAV_CHECK(env_, "the environment is closed");
    return *env_;
  }
  const dataset::ViewGather& gather() const {
    env();
    return *gather_;
  }
  const results::BenchSettings& settings() const { return s_; }
  const std::vector<std::string>& scene_names() const { return names_; }

  /// (name, dtype, row shape, part) of every array a step returns.
  py::list Columns() const {
    py::list out;
    for (const Column& c : columns_->all())
      out.append(py::make_tuple(c.name, std::string(1, c.dtype), c.row_shape,
                                c.part == Part::kObservation ? "obs" : c.part == Part::kStep ? "step" : "info"));
    return out;
  }

  py::dict Task(int i) const {
    const auto& tasks = env().tasks();
    MJNAV_CHECK(i >= 0 && i < int(tasks.size()), "task " << i << " out of range (" << tasks.size() << " tasks)");
    const benchmark::Task& t = tasks[size_t(i)];
    const dataset::Dataset& d = data_[size_t(t.scene)];
    return py::dict(py::arg("scene") = names_[size_t(t.scene)], py::arg("scene_index") = t.scene,
                    py::arg("start") = t.start, py::arg("start_name") = d.name[size_t(t.start)],
                    py::arg("target") = t.target, py::arg("target_name") = d.name[size_t(t.target)],
                    py::arg("group") = t.group, py::arg("goal_label") = t.goal_label);
  }

  py::tuple Reset(std::optional<uint64_t> seed, const py::object& options) {
    MJNAV_CHECK(options.is_none() || (py::isinstance<py::dict>(options) && py::len(options) == 0),
                "reset: options: none are taken (got " << std::string(py::str(options)) << ")");
    env();
    if (seed) {
      env_->Reset(*seed);
    } else if (started_) {
      env_->BeginAll();  // the next tasks of the current order; the first reset keeps the first ones
    }
    started_ = true;
    return Output(false);
  }

  py::tuple Step(const py::object& actions) {
    env();
    MJNAV_CHECK(started_, "step: call reset() first");
    const py::array a = py::array::ensure(actions);
    MJNAV_CHECK(a, "step: actions: not an array of integers");
    const bool preferences = a.ndim() == (single_ ? 1 : 2) && a.shape(a.ndim() - 1) == kNumActions &&
                             (single_ || a.shape(0) == env_->size()) && a.dtype().kind() == 'f';
    const std::vector<int64_t> chosen = preferences ? std::vector<int64_t>() : Actions(a);
    if (single_) MJNAV_CHECK(!env_->slot(0).ended(), "step: the episode has ended; call reset()");
    if (preferences) {
      const auto p = a.cast<py::array_t<float, py::array::c_style | py::array::forcecast>>();
      env_->StepPreferences(p.data(), stochastic_);
    } else {
      env_->Step(chosen.data());
    }
    return Output(true);
  }

  /// Seconds for `actions.shape[0]` steps of the same work as Step, into arrays reused without
  /// Python (the baseline of bench/python_env.py).
  double TimeSteps(const py::array_t<int64_t, py::array::c_style | py::array::forcecast>& actions) {
    env();
    MJNAV_CHECK(actions.ndim() == 2 && actions.shape(1) == env_->size(),
                "actions: expected [T, " << env_->size() << "], got " << actions.ndim() << " dimensions");
    std::vector<std::vector<uint8_t>> memory;
    for (Column& c : columns_->all()) {
      memory.emplace_back(size_t(env_->size()) * size_t(c.RowElements()) * c.ItemBytes());
      c.data = memory.back().data();
    }
    py::gil_scoped_release unlocked;
    const auto t0 = std::chrono::steady_clock::now();
    for (py::ssize_t t = 0; t < actions.shape(0); ++t) {
      env_->Step(actions.data(t, 0));
      columns_->Fill(*env_, *gather_);
    }
    for (Column& c : columns_->all()) c.data = nullptr;
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  void Close() {
    env_.reset();
    gather_.reset();
    data_.clear();
    data_.shrink_to_fit();
    cached_.clear();
    pools_.clear();
  }
  bool closed() const { return !env_; }

 private:
  /// One action per environment: integers, or floats holding integers.
  std::vector<int64_t> Actions(const py::array& a) const {
    const int n = env_->size();
    if (single_) {
      MJNAV_CHECK(a.ndim() == 0 || (a.ndim() == 1 && a.shape(0) == 1),
                  "step: action: expected one integer in 0.." << kNumActions - 1 << ", got an array of " << a.size()
                                                              << " values");
    } else {
      MJNAV_CHECK(a.ndim() == 1 && a.shape(0) == n,
                  "step: actions: expected an array of shape (" << n << ",), got " << a.ndim() << " dimensions of "
                                                                << a.size() << " values");
    }
    const char kind = a.dtype().kind();
    MJNAV_CHECK(kind == 'i' || kind == 'u' || kind == 'f',
                "step: actions: expected integers, got dtype " << std::string(py::str(a.dtype())));
    std::vector<int64_t> out(static_cast<size_t>(n));
    if (kind == 'f') {
      auto f = a.cast<py::array_t<double, py::array::c_style | py::array::forcecast>>();
      for (int e = 0; e < n; ++e) {
        const double v = f.data()[e];
        MJNAV_CHECK(std::isfinite(v) && v == std::floor(v),
                    "step: action " << v << " for environment " << e << " is not an integer in 0.." << kNumActions - 1);
        out[size_t(e)] = std::isfinite(v) && std::fabs(v) < 1e9 ? int64_t(v) : -1;
      }
    } else {
      auto i = a.cast<py::array_t<int64_t, py::array::c_style | py::array::forcecast>>();
      std::copy(i.data(), i.data() + n, out.begin());
    }
    return out;
  }

  /// A new array for column `i`, or one of its earlier ones that nobody holds any more (only the
  /// pool refers to it: no name, no view, no tensor), so its memory is written again instead of
  /// allocated and faulted in. What a caller was given and still holds is never rewritten.
  py::array Fresh(size_t i) {
    std::vector<py::array>& pool = pools_[i];
    const py::ssize_t bytes = py::ssize_t(columns_->all()[i].ItemBytes()) *
                              std::accumulate(shapes_[i].begin(), shapes_[i].end(), py::ssize_t(1), std::multiplies<>());
    for (const py::array& a : pool)
      if (a.ref_count() == 1 && a.writeable() && a.nbytes() == bytes) return a;
    py::array a(dtypes_[i], shapes_[i]);
    if (pool.size() < 3) pool.push_back(a);
    return a;
  }

  /// (obs, info) after a reset, (obs, reward, terminated, truncated, info) after a step.
  py::tuple Output(bool step) {
    std::vector<py::array> arrays;
    const bool reuse = !copy_ && !cached_.empty();
    for (size_t i = 0; i < columns_->all().size(); ++i) {
      Column& c = columns_->all()[i];
      const bool keep = !copy_ && c.part == Part::kObservation;
      arrays.push_back(reuse && keep ? cached_[i] : Fresh(i));
      c.data = arrays.back().mutable_data();
    }
    columns_->Fill(*env_, *gather_);
    if (!copy_) cached_ = arrays;
    py::dict obs, info;
    py::object reward, terminated, truncated;
    for (size_t i = 0; i < arrays.size(); ++i) {
      Column& c = columns_->all()[i];
      c.data = nullptr;
      // One environment: its scalars as Python scalars, as gymnasium.Env returns them.
      py::object value = single_ && c.row_shape.empty() ? arrays[i].attr("item")() : py::object(arrays[i]);
      if (c.part == Part::kObservation) obs[keys_[i]] = value;
      else if (c.part == Part::kInfo) info[keys_[i]] = value;
      else if (c.name == "reward") reward = value;
      else if (c.name == "terminated") terminated = value;
      else truncated = value;
    }
    if (!step) return py::make_tuple(obs, info);
    return py::make_tuple(obs, reward, terminated, truncated, info);
  }

  results::BenchSettings s_;
  std::vector<std::string> names_, files_;
  std::vector<dataset::Dataset> data_;
  std::unique_ptr<dataset::ViewGather> gather_;
  std::unique_ptr<benchmark::NavEnv> env_;
  std::unique_ptr<StepColumns> columns_;
  std::vector<py::array> cached_;  ///< copy=False: the observation arrays every step rewrites
  std::vector<std::vector<py::array>> pools_;  ///< per column: arrays handed out before (Fresh)
  std::vector<py::dtype> dtypes_;  ///< per column
  std::vector<py::str> keys_;
  std::vector<std::vector<py::ssize_t>> shapes_;
  bool single_ = false, copy_ = true, stochastic_ = false, started_ = false;
};

}  // namespace

void BindEnv(py::module_& m) {
  py::class_<NavEnvCore>(m, "_NavEnvCore", "the C++ core of mjnav.VectorEnv and mjnav.Env (python/mjnav/env.py)")
      .def(py::init<const py::dict&, bool, int, const std::string&, int, const py::dict&, bool, bool, bool, bool>(),
           py::arg("settings"), py::arg("suite_given"), py::arg("num_envs"), py::arg("observations"), py::arg("views"),
           py::arg("reward"), py::arg("shuffle"), py::arg("stochastic"), py::arg("single"), py::arg("copy"))
      .def("reset", &NavEnvCore::Reset, py::arg("seed") = py::none(), py::arg("options") = py::none())
      .def("step", &NavEnvCore::Step, py::arg("actions"))
      .def("time_steps", &NavEnvCore::TimeSteps, py::arg("actions"))
      .def("close", &NavEnvCore::Close)
      .def("task", &NavEnvCore::Task, py::arg("index"))
      .def("columns", &NavEnvCore::Columns)
      .def_property_readonly("closed", &NavEnvCore::closed)
      .def_property_readonly("num_envs", [](const NavEnvCore& c) { return c.env().size(); })
      .def_property_readonly("num_tasks", [](const NavEnvCore& c) { return c.env().tasks().size(); })
      .def_property_readonly("views", [](const NavEnvCore& c) { return c.gather().k(); })
      .def_property_readonly("width", [](const NavEnvCore& c) { return c.gather().width(); })
      .def_property_readonly("height", [](const NavEnvCore& c) { return c.gather().height(); })
      .def_property_readonly("suite", [](const NavEnvCore& c) { return c.settings().suite; })
      .def_property_readonly("stop", [](const NavEnvCore& c) { return c.settings().episodes.stop; })
      .def_property_readonly("max_steps", [](const NavEnvCore& c) { return c.settings().episodes.max_steps; })
      .def_property_readonly("label_goals", &NavEnvCore::label_goals)
      .def_property_readonly("scene_names", &NavEnvCore::scene_names)
      .def_property_readonly_static("goal_labels", [](py::object) { return benchmark::SemanticCategories(); });
}

}  // namespace mjnav::python
