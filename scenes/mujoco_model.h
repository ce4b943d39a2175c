#pragma once
// Owning handles for MuJoCo's model and data, and loading MJCF with errors that name the file.

#include <filesystem>
#include <memory>

#include <mujoco/mujoco.h>

namespace mjnav::scenes {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

/// Compiles an MJCF file with MuJoCo's own compiler.
ModelPtr LoadMjcf(const std::filesystem::path& xml);

/// Data with kinematics computed (geom poses valid for mj_ray).
DataPtr MakeData(const mjModel* model);

}  // namespace mjnav::scenes
