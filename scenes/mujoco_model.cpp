#include "scenes/mujoco_model.h"

#include "core/error.h"

namespace mjnav::scenes {

ModelPtr LoadMjcf(const std::filesystem::path& xml) {
  char error[1024] = "";
  mjModel* m = mj_loadXML(xml.c_str(), nullptr, error, sizeof error);
  MJNAV_CHECK(m != nullptr, xml.string() << ": MuJoCo cannot compile it: " << error);
  return ModelPtr(m);
}

DataPtr MakeData(const mjModel* model) {
  DataPtr d(mj_makeData(model));
  MJNAV_CHECK(d != nullptr, "MuJoCo: cannot allocate mjData");
  mj_kinematics(model, d.get());
  return d;
}

}  // namespace mjnav::scenes
