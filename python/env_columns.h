#pragma once
// One step of the Python environment as columns: the observation arrays, the reward and end
// flags, and info's arrays, each num_envs rows wide, filled in C++ from a benchmark::NavEnv and
// a dataset::ViewGather. The memory comes from the caller (NumPy arrays for Python, vectors
// reused for the timing of the same work without Python, bench/python_env.py).

#include <cstdint>
#include <string>
#include <vector>

#include "benchmark/nav_env.h"
#include "dataset/view_gather.h"

namespace mjnav::python {

/// Which dictionary a column belongs to.
enum class Part { kObservation, kStep, kInfo };

struct Column {
  std::string name;
  char dtype = 'd';                ///< NumPy's kind: '?' bool, 'B' uint8, 'i' int32, 'q' int64, 'f' float32, 'd' float64
  std::vector<int64_t> row_shape;  ///< the shape of one environment's entry ({} for a scalar)
  Part part = Part::kInfo;
  void* data = nullptr;            ///< num_envs rows, C-contiguous; set by the caller before Fill

  int64_t RowElements() const;
  size_t ItemBytes() const;
};

class StepColumns {
 public:
  /// The columns of `gather`'s modalities; target images for view goals, goal_label for labels.
  StepColumns(const dataset::ViewGather& gather, bool label_goals);

  std::vector<Column>& all() { return columns_; }
  /// Writes every environment's row of every column (all `data` set).
  void Fill(const benchmark::NavEnv& env, const dataset::ViewGather& gather);

 private:
  /// Index of each column in columns_, -1 when absent.
  struct Index {
    int rgb = -1, depth = -1, semantic = -1, target_rgb = -1, target_depth = -1, target_semantic = -1;
    int goal_label = -1, prev_action = -1, reward = -1, terminated = -1, truncated = -1;
    int success = -1, collision = -1, stopped = -1, episode_start = -1, geodesic_m = -1, shortest_m = -1,
        path_m = -1, spl = -1, spl_actions = -1, scene = -1, state = -1, target = -1, task = -1, step = -1,
        shortest_actions = -1, collisions = -1, optimal_actions = -1, action_mask = -1;
  };
  int Add(const std::string& name, char dtype, std::vector<int64_t> row_shape, Part part);
  template <typename T>
  T* Row(int column, size_t env) {
    Column& c = columns_[size_t(column)];
    return static_cast<T*>(c.data) + env * size_t(c.RowElements());
  }
  template <typename T>
  T* RowOrNull(int column, size_t env) {
    return column < 0 ? nullptr : Row<T>(column, env);
  }

  std::vector<Column> columns_;
  Index at_;
};

}  // namespace mjnav::python
