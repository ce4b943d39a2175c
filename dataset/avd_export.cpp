#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include <Eigen/Geometry>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_io.h"
#include "dataset/avd_format.h"
#include "dataset/avd_layout.h"
#include "dataset/image_io.h"
#include "dataset/mat_file.h"

namespace mjnav::dataset {

namespace fs = std::filesystem;
using namespace avd;

namespace {

constexpr double kPi = 3.14159265358979323846;

/// AVD's instance names are lower case words joined by '_'.
std::string InstanceName(const std::string& scene, const ObjectRecord& o) {
  std::string name = (o.category.empty() ? std::string("object") : o.category) + "_" + scene + "_" + std::to_string(o.id);
  for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? char(std::tolower(static_cast<unsigned char>(c))) : '_';
  return name;
}

/// COLMAP's camera list, one pinhole camera with square pixels from the vertical field of view.
std::string CamerasText(const Dataset& d) {
  const double f = 0.5 * d.height / std::tan(0.5 * d.grid.fov_deg * kPi / 180.0);
  char line[256];
  std::snprintf(line, sizeof line, "1 PINHOLE %d %d %.10g %.10g %.10g %.10g\n", d.width, d.height, f, f,
                0.5 * d.width, 0.5 * d.height);
  return std::string("# Camera list with one line of data per camera:\n"
                     "#   CAMERA_ID, MODEL, WIDTH, HEIGHT, PARAMS[]\n"
                     "# Number of cameras: 1\n") + line;
}

}  // namespace

std::string AvdScanName(int home, int scan) {
  MJNAV_CHECK(home >= 1 && home <= 999 && scan >= 1 && scan <= 9,
              "AVD names: home " << home << " scan " << scan << " (AVD has homes 1..999, scans 1..9)");
  char name[32];
  std::snprintf(name, sizeof name, "Home_%03d_%d", home, scan);
  return name;
}

std::string AvdImageName(int home, int scan, int index) {
  AvdScanName(home, scan);  // the same ranges
  MJNAV_CHECK(index >= 1 && index <= 999999, "AVD names: image index " << index << " (6 digits, from 1)");
  char name[32];
  std::snprintf(name, sizeof name, "0%03d%d%06d0101", home, scan, index);
  return name;
}

AvdInstances::AvdInstances(const std::vector<const Dataset*>& datasets) {
  std::map<std::string, std::pair<std::string, int>> by_name;
  for (const Dataset* d : datasets)
    for (const auto& o : d->objects) {
      std::string name = InstanceName(d->scene, o);
      MJNAV_CHECK(!by_name.count(name), d->scene << ": object " << o.id << ": its AVD instance name '" << name
                                                 << "' is taken (two scenes or objects with one name)");
      by_name[name] = {d->scene, o.id};
    }
  int id = 1;
  for (const auto& [name, key] : by_name) {
    of_[key] = {name, id++};
    names_.push_back(name);
  }
}

const std::string& AvdInstances::Name(const std::string& scene, int object) const {
  auto it = of_.find({scene, object});
  MJNAV_CHECK(it != of_.end(), scene << ": object " << object << " has no AVD instance (not in the object table)");
  return it->second.first;
}

int AvdInstances::Id(const std::string& scene, int object) const {
  Name(scene, object);
  return of_.at({scene, object}).second;
}

std::string AvdInstances::IdMapText() const {
  std::string text;
  for (size_t i = 0; i < names_.size(); ++i) text += names_[i] + " " + std::to_string(i + 1) + "\n";
  return text;
}

void ExportAvd(const Dataset& d, int home, const AvdInstances& instances, const fs::path& dir) {
  StagingDir staging(dir);
  const fs::path& out = staging.path();
  const int s = d.num_states();
  MJNAV_CHECK(s <= 999999, d.scene << ": " << s << " states; AVD image names hold at most 999999 per scan");
  std::vector<std::string> names, jpg;
  for (int i = 0; i < s; ++i) {
    names.push_back(AvdImageName(home, 1, i + 1));
    jpg.push_back(names.back() + ".jpg");
  }
  const bool images = d.views.count == s && d.modalities.rgb;
  const bool depth = d.views.count == s && d.modalities.depth;
  const size_t n = size_t(d.width) * d.height;
  if (images) fs::create_directories(out / "jpg_rgb");
  if (depth) fs::create_directories(out / "high_res_depth");

  // Boxes per image, in state order: the order the import reads them back in.
  std::vector<std::vector<const VisibilityRecord*>> boxes(s);
  for (const auto& r : d.visibility) boxes[r.state].push_back(&r);
  Json annotations = Json::object(), extras = Json::array();
  mat::StructArray structs;
  structs.fields = {"image_name", "t", "R", "world_pos", "direction", "quat", "scaled_world_pos", "image_id",
                    "camera_id", "cluster_id", "rotate_ccw", "rotate_cw", "translate_forward",
                    "translate_backward", "translate_left", "translate_right"};
  const double scale = 1000;  // world_pos in metres, scaled_world_pos in mm
  std::vector<uint16_t> mm(n);
  for (int i = 0; i < s; ++i) {
    Json a;
    a["bounding_boxes"] = Json::array();
    for (const auto* r : boxes[i]) {
      a["bounding_boxes"].push_back({r->box[0], r->box[1], r->box[2], r->box[3], instances.Id(d.scene, r->object),
                                     Difficulty(r->fraction)});
      extras.push_back({r->object, r->fraction, std::isnan(r->mean_depth) ? Json() : Json(r->mean_depth),
                        r->target_candidate});
    }
    auto link = [&](int action) { return d.next[i][action] >= 0 ? jpg[d.next[i][action]] : std::string(); };
    for (int k = 0; k < kNumMoves; ++k) a[kLinks[k]] = link(k);
    annotations[jpg[i]] = a;

    const double h = d.heading_deg[i] * kPi / 180.0;
    Eigen::Vector3d world = ToAvd(d.position[i]);
    Eigen::Vector3d forward = ToAvd({std::cos(h), std::sin(h), 0});
    Eigen::Vector3d down(0, 1, 0);
    Eigen::Vector3d right = down.cross(forward);
    Eigen::Matrix3d rot;  // world to camera (COLMAP): rows are the camera's x (right), y (down), z
    rot.row(0) = right;
    rot.row(1) = down;
    rot.row(2) = forward;
    Eigen::Vector3d t = -rot * world;
    Eigen::Quaterniond q(rot);
    std::vector<double> rot_cm(rot.data(), rot.data() + 9);  // Eigen is column-major, as MATLAB
    std::vector<mat::Value> e = {
        mat::Value::Text(jpg[i]), mat::Value::Matrix(3, 1, {t.x(), t.y(), t.z()}), mat::Value::Matrix(3, 3, rot_cm),
        mat::Value::Matrix(3, 1, {world.x(), world.y(), world.z()}),
        mat::Value::Matrix(3, 1, {forward.x(), forward.y(), forward.z()}),
        mat::Value::Matrix(4, 1, {q.w(), q.x(), q.y(), q.z()}),
        mat::Value::Matrix(3, 1, {world.x() * scale, world.y() * scale, world.z() * scale}),
        mat::Value::Scalar(i + 1), mat::Value::Scalar(1), mat::Value::Scalar(d.node[i] + 1)};
    for (int k : {kRotateCcw, kRotateCw, kMoveForward, kMoveBack, kMoveLeft, kMoveRight})
      e.push_back(mat::Value::Text(link(k)));
    structs.elements.push_back(std::move(e));

    if (images) WriteRgbJpeg(out / "jpg_rgb" / jpg[i], d.width, d.height, &d.views.rgb[3 * n * i]);
    if (depth) {
      for (size_t p = 0; p < n; ++p)
        mm[p] = uint16_t(std::clamp(std::lround(d.views.depth[n * i + p] * 1000.0), 0l, 65535l));
      WriteGray16Png(out / "high_res_depth" / (DepthName(names[i]) + ".png"), d.width, d.height, mm.data());
    }
  }
  WriteJsonFile(out / "annotations.json", annotations);
  mat::WriteMatFile(out / "image_structs.mat", "image_structs", structs, {{"scale", scale}});
  if (d.width > 0) WriteFileAtomic(out / kCameras, CamerasText(d));
  std::vector<std::string> present;
  for (const auto& o : d.objects) present.push_back(instances.Name(d.scene, o.id));
  std::sort(present.begin(), present.end());
  std::string present_text;
  for (const auto& p : present) present_text += p + "\n";
  WriteFileAtomic(out / kPresentNames, present_text);

  // What AVD's files cannot hold, so that the import gives back this dataset.
  Json objects = Json::array();
  for (const auto& o : d.objects)
    objects.push_back({{"id", o.id}, {"avd_id", instances.Id(d.scene, o.id)}, {"category", o.category},
                       {"name", o.name}, {"catalog_id", o.catalog_id}, {"creator", o.creator},
                       {"license", o.license}, {"position", {o.position.x(), o.position.y(), o.position.z()}},
                       {"yaw_deg", o.yaw_deg}, {"size", {o.size.x(), o.size.y(), o.size.z()}}});
  Json scan = {{"format", "mjnav-avd-scan"},
               {"scene", d.scene},
               {"scene_hash", d.scene_hash},
               {"source", d.source},
               {"grid", d.grid.ToJson()},
               {"target_rule", {d.target_rule.min_fraction, d.target_rule.max_distance}},
               {"names", d.name},
               {"lattice", d.node_lattice},
               {"lattice_origin", {d.lattice_origin.x(), d.lattice_origin.y()}},
               {"objects", objects},
               {"boxes", extras}};
  WriteJsonFile(out / kScanJson, scan);
  staging.Commit();
}

}  // namespace mjnav::dataset
