#include "dataset/avd_format.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include <Eigen/Geometry>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/hash.h"
#include "core/json_io.h"
#include "core/limits.h"
#include "core/path_name.h"
#include "dataset/image_io.h"
#include "dataset/mat_file.h"

namespace mjnav::dataset {

namespace fs = std::filesystem;

namespace {

constexpr double kPi = 3.14159265358979323846;
// annotations.json link keys, in our action order.
const char* const kLinks[kNumMoves] = {"forward", "backward", "left", "right", "rotate_ccw", "rotate_cw"};
// image_structs.mat link fields, in our action order.
const char* const kStructLinks[kNumMoves] = {"translate_forward", "translate_backward", "translate_left",
                                             "translate_right", "rotate_ccw", "rotate_cw"};
const char* const kScanJson = "mjnav_scan.json";

Eigen::Vector3d ToAvd(const Eigen::Vector3d& p) { return {p.x(), -p.z(), p.y()}; }
Eigen::Vector3d FromAvd(const Eigen::Vector3d& a) { return {a.x(), a.z(), -a.y()}; }

std::string DepthName(const std::string& name) { return name.substr(0, name.size() - 2) + "03"; }

/// AVD's difficulty from box size: 1 large .. 4 tiny.
int Difficulty(float fraction) {
  if (fraction >= 0.05f) return 1;
  if (fraction >= 0.02f) return 2;
  if (fraction >= 0.005f) return 3;
  return 4;
}

}  // namespace

std::string AvdImageName(int home, int state) {
  char name[32];
  std::snprintf(name, sizeof name, "%04d1%07d101", home % 10000, (state + 1) % 10000000);
  return name;
}

void ExportAvd(const Dataset& d, int home, const fs::path& dir) {
  StagingDir staging(dir);
  const fs::path& out = staging.path();
  const int s = d.num_states();
  std::vector<std::string> names;
  for (int i = 0; i < s; ++i) names.push_back(AvdImageName(home, i));
  const bool images = d.views.count == s && d.modalities.rgb;
  const bool depth = d.views.count == s && d.modalities.depth;
  const size_t n = size_t(d.width) * d.height;
  if (images) fs::create_directories(out / "jpg_rgb");
  if (depth) fs::create_directories(out / "high_res_depth");

  std::vector<std::vector<const VisibilityRecord*>> boxes(s);
  for (const auto& r : d.visibility) boxes[r.state].push_back(&r);
  Json annotations = Json::object();
  mat::StructArray structs;
  structs.fields = {"image_name", "world_pos", "direction", "scaled_world_pos", "R", "t", "quat",
                    "camera_id", "cluster_id", "rotate_cw", "rotate_ccw", "translate_forward",
                    "translate_backward", "translate_left", "translate_right"};
  const double scale = 1000;  // world_pos in metres, scaled_world_pos in mm
  std::vector<uint16_t> mm(n);
  for (int i = 0; i < s; ++i) {
    Json a;
    a["bounding_boxes"] = Json::array();
    for (const auto* r : boxes[i])
      a["bounding_boxes"].push_back({r->box[0], r->box[1], r->box[2], r->box[3], r->object, Difficulty(r->fraction)});
    auto link = [&](int action) { return d.next[i][action] >= 0 ? names[d.next[i][action]] : std::string(); };
    for (int k = 0; k < kNumMoves; ++k) a[kLinks[k]] = link(k);
    annotations[names[i]] = a;

    const double h = d.heading_deg[i] * kPi / 180.0;
    Eigen::Vector3d world = ToAvd(d.position[i]);
    Eigen::Vector3d forward = ToAvd({std::cos(h), std::sin(h), 0});
    Eigen::Vector3d down(0, 1, 0);
    Eigen::Vector3d right = down.cross(forward);
    Eigen::Matrix3d rot;  // rows: the camera's x (right), y (down), z (forward) in AVD's frame
    rot.row(0) = right;
    rot.row(1) = down;
    rot.row(2) = forward;
    Eigen::Vector3d t = -rot * world;
    Eigen::Quaterniond q(rot);
    std::vector<double> rot_cm(rot.data(), rot.data() + 9);  // Eigen is column-major, as MATLAB
    structs.elements.push_back({
        mat::Value::Text(names[i]), mat::Value::Matrix(3, 1, {world.x(), world.y(), world.z()}),
        mat::Value::Matrix(3, 1, {forward.x(), forward.y(), forward.z()}),
        mat::Value::Matrix(3, 1, {world.x() * scale, world.y() * scale, world.z() * scale}),
        mat::Value::Matrix(3, 3, rot_cm), mat::Value::Matrix(3, 1, {t.x(), t.y(), t.z()}),
        mat::Value::Matrix(4, 1, {q.w(), q.x(), q.y(), q.z()}), mat::Value::Scalar(1),
        mat::Value::Scalar(d.node[i] + 1), mat::Value::Text(link(kRotateCw)),
        mat::Value::Text(link(kRotateCcw)), mat::Value::Text(link(kMoveForward)),
        mat::Value::Text(link(kMoveBack)), mat::Value::Text(link(kMoveLeft)),
        mat::Value::Text(link(kMoveRight))});

    if (images) WriteRgbJpeg(out / "jpg_rgb" / (names[i] + ".jpg"), d.width, d.height, &d.views.rgb[3 * n * i]);
    if (depth) {
      for (size_t p = 0; p < n; ++p)
        mm[p] = uint16_t(std::clamp(std::lround(d.views.depth[n * i + p] * 1000.0), 0l, 65535l));
      WriteGray16Png(out / "high_res_depth" / (DepthName(names[i]) + ".png"), d.width, d.height, mm.data());
    }
  }
  WriteJsonFile(out / "annotations.json", annotations);
  mat::WriteMatFile(out / "image_structs.mat", "image_structs", structs, {{"scale", scale}});
  std::string map;
  for (const auto& o : d.objects)
    map += (o.category.empty() ? std::string("object") : o.category) + "_" + std::to_string(o.id) + " " + std::to_string(o.id) + "\n";
  WriteFileAtomic(out / "instance_id_map.txt", map);
  Json scan = {{"scene", d.scene}, {"scene_hash", d.scene_hash}, {"grid", d.grid.ToJson()}};
  WriteJsonFile(out / kScanJson, scan);
  staging.Commit();
}

Dataset ImportAvd(const fs::path& dir, int width) {
  MJNAV_CHECK(fs::is_directory(dir), dir.string() << ": not an AVD scan folder");
  const fs::path ann_file = dir / "annotations.json", mat_file = dir / "image_structs.mat";
  MJNAV_CHECK(fs::is_regular_file(ann_file), dir.string() << ": no annotations.json (not an AVD scan)");
  MJNAV_CHECK(fs::is_regular_file(mat_file), dir.string() << ": no image_structs.mat (not an AVD scan)");
  Json ann = ReadJsonFile(ann_file);
  JsonField root(ann, ann_file.string());
  MJNAV_CHECK(ann.is_object() && !ann.empty(), ann_file.string() << ": expected an object of images");
  std::vector<std::string> names;
  for (auto it = ann.begin(); it != ann.end(); ++it) {
    // Image names become file names under jpg_rgb/ and high_res_depth/.
    CheckFileName(it.key(), ann_file.string() + ": image name");
    names.push_back(it.key());
  }
  std::sort(names.begin(), names.end());
  std::map<std::string, int> index;
  for (size_t i = 0; i < names.size(); ++i) index[names[i]] = int(i);

  Dataset d;
  d.scene = dir.filename().empty() ? dir.parent_path().filename().string() : dir.filename().string();
  d.source = "avd";
  d.software_version = MJNAV_VERSION;
  ContentHash hash;
  hash.Add(ReadFile(ann_file));
  hash.Add(ReadFile(mat_file));
  d.scene_hash = hash.Hex();
  const int s = int(names.size());
  d.name = names;
  d.next.assign(s, {-1, -1, -1, -1, -1, -1});
  for (int i = 0; i < s; ++i) {
    JsonField entry = root[names[i]];
    for (int k = 0; k < kNumMoves; ++k) {
      if (!entry.Has(kLinks[k])) continue;
      std::string target = entry[kLinks[k]].String();
      if (target.empty()) continue;
      if (!index.count(target))
        entry[kLinks[k]].Fail("links to '" + target + "', which is not an image of this scan");
      d.next[i][k] = index[target];
    }
  }

  // Poses from image_structs.mat.
  mat::MatReader m(mat_file);
  const size_t count = m.StructSize("image_structs");
  for (const char* field : {"image_name", "world_pos", "direction"})
    MJNAV_CHECK(m.HasField("image_structs", field),
                mat_file.string() << ": image_structs has no field '" << field << "'");
  const bool clusters = m.HasField("image_structs", "cluster_id");
  const double scale = m.Scalar("scale", 1000.0);
  MJNAV_CHECK(std::isfinite(scale) && scale > 0,
              mat_file.string() << ": scale: must be a positive finite number, got " << scale);
  const double to_metres = scale / 1000.0;
  std::vector<int> found(s, -1);
  for (size_t e = 0; e < count; ++e) {
    std::string name = m.Text("image_structs", "image_name", e);
    auto it = index.find(name);
    if (it != index.end()) found[it->second] = int(e);
  }
  d.position.resize(s);
  d.heading_deg.resize(s);
  d.node.resize(s);
  std::map<std::pair<double, std::pair<double, double>>, int> node_of_place;
  std::map<int, int> node_of_cluster;
  for (int i = 0; i < s; ++i) {
    MJNAV_CHECK(found[i] >= 0, mat_file.string() << ": image_structs has no entry for image '"
                                                 << names[i] << "' of annotations.json");
    auto w = m.Numbers("image_structs", "world_pos", found[i]);
    auto dir3 = m.Numbers("image_structs", "direction", found[i]);
    MJNAV_CHECK(w.size() == 3 && dir3.size() == 3,
                mat_file.string() << ": image_structs(" << found[i] + 1 << "): world_pos and direction must be 3 x 1");
    for (const auto& [field, values] : {std::pair{"world_pos", &w}, std::pair{"direction", &dir3}})
      for (double v : *values)
        MJNAV_CHECK(std::isfinite(v), mat_file.string() << ": image_structs(" << found[i] + 1 << ")."
                                                       << field << ": must be finite");
    MJNAV_CHECK(dir3[0] != 0 || dir3[1] != 0 || dir3[2] != 0,
                mat_file.string() << ": image_structs(" << found[i] + 1 << ").direction: is zero");
    Eigen::Vector3d p = FromAvd({w[0], w[1], w[2]});
    d.position[i] = to_metres == 1.0 ? p : Eigen::Vector3d(p * to_metres);
    Eigen::Vector3d f = FromAvd({dir3[0], dir3[1], dir3[2]});
    double deg = std::atan2(f.y(), f.x()) * 180.0 / kPi;
    if (deg < 0) deg += 360.0;
    deg = std::round(deg * 1e9) / 1e9;  // exact degrees survive the trip through cos and sin
    d.heading_deg[i] = deg >= 360.0 ? 0.0 : deg;
    int node;
    if (clusters) {
      auto c = m.Numbers("image_structs", "cluster_id", found[i]);
      MJNAV_CHECK(c.size() == 1 && std::isfinite(c[0]) && c[0] == std::floor(c[0]) &&
                      std::abs(c[0]) < 1e9,
                  mat_file.string() << ": image_structs(" << found[i] + 1
                                    << ").cluster_id: must be one integer");
      auto [it, fresh] = node_of_cluster.emplace(int(c[0]), int(d.node_position.size()));
      node = it->second;
      if (fresh) d.node_position.emplace_back(d.position[i].x(), d.position[i].y());
    } else {
      auto key = std::make_pair(d.position[i].x(), std::make_pair(d.position[i].y(), d.position[i].z()));
      auto [it, fresh] = node_of_place.emplace(key, int(d.node_position.size()));
      node = it->second;
      if (fresh) d.node_position.emplace_back(d.position[i].x(), d.position[i].y());
    }
    d.node[i] = node;
  }
  std::vector<int> per_node(d.num_nodes(), 0);
  for (int n : d.node) ++per_node[n];
  d.grid.views = *std::max_element(per_node.begin(), per_node.end());
  if (fs::is_regular_file(dir / kScanJson)) {  // written by mjnav's export: the grid it had
    Json scan = ReadJsonFile(dir / kScanJson);
    d.grid = GridParams::FromJson(JsonField(scan, (dir / kScanJson).string())["grid"]);
  }

  // Views where images exist, `width` wide with the images' aspect.
  d.has_view.assign(s, 0);
  std::vector<Image8> rgb(s);
  std::vector<Image16> depth(s);
  int src_w = 0, src_h = 0;
  bool any_rgb = false, any_depth = false;
  for (int i = 0; i < s; ++i) {
    fs::path jpg = dir / "jpg_rgb" / (names[i] + ".jpg"), png = dir / "jpg_rgb" / (names[i] + ".png");
    fs::path dpng = dir / "high_res_depth" / (DepthName(names[i]) + ".png");
    // Every image of a scan has one size: the boxes and the stored views are scaled by it.
    auto same_size = [&](const fs::path& file, int w, int h) {
      if (src_w == 0) src_w = w, src_h = h;
      MJNAV_CHECK(w == src_w && h == src_h, file.string() << ": image is " << w << " x " << h
                                                          << " px, the scan's others " << src_w
                                                          << " x " << src_h);
    };
    if (fs::exists(jpg) || fs::exists(png)) {
      rgb[i] = ReadRgb(fs::exists(jpg) ? jpg : png);
      any_rgb = true;
      same_size(fs::exists(jpg) ? jpg : png, rgb[i].width, rgb[i].height);
    }
    if (fs::exists(dpng)) {
      depth[i] = ReadGray16(dpng);
      any_depth = true;
      same_size(dpng, depth[i].width, depth[i].height);
    }
  }
  MJNAV_CHECK(src_w == 0 || (src_h * 4 >= src_w && src_w * 4 >= src_h),
              dir.string() << ": images are " << src_w << " x " << src_h
                           << " px; width and height must be within a factor 4 of each other");
  d.modalities = {any_rgb, any_depth, false};
  if (any_rgb || any_depth) {
    d.width = width;
    d.height = std::max(1, int(std::lround(double(width) * src_h / src_w)));
    d.views = Views(s, d.width, d.height, d.modalities);
    const size_t n = size_t(d.width) * d.height;
    for (int i = 0; i < s; ++i) {
      bool has = true;
      if (any_rgb) {
        has = has && !rgb[i].rgb.empty();
        if (!rgb[i].rgb.empty()) {
          auto r = ResizeNearest(rgb[i].rgb, rgb[i].width, rgb[i].height, 3, d.width, d.height);
          std::copy(r.begin(), r.end(), d.views.rgb.begin() + 3 * n * i);
        }
      }
      if (any_depth) {
        has = has && !depth[i].values.empty();
        if (!depth[i].values.empty()) {
          auto z = ResizeNearest(depth[i].values, depth[i].width, depth[i].height, 1, d.width, d.height);
          for (size_t p = 0; p < n; ++p) d.views.depth[n * i + p] = z[p] / 1000.0f;
        }
      }
      d.has_view[i] = has;
    }
  }

  // Boxes as visibility, scaled to the stored size; objects from the instance ids.
  std::map<int, std::string> category;
  std::ifstream map_in(dir / "instance_id_map.txt");
  for (std::string line; std::getline(map_in, line);) {
    std::istringstream in(line);
    std::string name;
    int id;
    if (in >> name >> id) {
      size_t us = name.rfind('_');
      category[id] = us == std::string::npos ? name : name.substr(0, us);
    }
  }
  std::map<int, bool> objects;
  const double sx = src_w > 0 ? double(d.width) / src_w : 1.0, sy = src_h > 0 ? double(d.height) / src_h : 1.0;
  for (int i = 0; i < s; ++i) {
    JsonField entry = root[names[i]];
    if (!entry.Has("bounding_boxes")) continue;
    JsonField list = entry["bounding_boxes"];
    for (size_t b = 0; b < list.Size(); ++b) {
      JsonField box = list[b];
      if (box.Size() < 5) box.Fail("expected [xmin, ymin, xmax, ymax, instance_id, difficulty]");
      VisibilityRecord r;
      r.state = i;
      r.object = box[4].Int(0, INT32_MAX);
      // Pixel coordinates of images at most kMaxImageSide wide: the area cannot overflow.
      std::array<int, 4> px = {box[0].Int(0, kMaxImageSide), box[1].Int(0, kMaxImageSide),
                               box[2].Int(0, kMaxImageSide), box[3].Int(0, kMaxImageSide)};
      if (px[2] < px[0] || px[3] < px[1]) box.Fail("xmax < xmin or ymax < ymin");
      r.box = {int(px[0] * sx), int(px[1] * sy), int(px[2] * sx), int(px[3] * sy)};
      double area = double(px[2] - px[0] + 1) * (px[3] - px[1] + 1);
      r.fraction = src_w > 0 ? float(area / (double(src_w) * src_h)) : 0.0f;
      r.mean_depth = std::nanf("");
      if (d.modalities.depth && d.has_view[i]) {
        double sum = 0;
        int k = 0;
        for (int y = std::max(0, r.box[1]); y <= std::min(d.height - 1, r.box[3]); ++y)
          for (int x = std::max(0, r.box[0]); x <= std::min(d.width - 1, r.box[2]); ++x) {
            float z = d.views.depth[size_t(i) * d.width * d.height + size_t(y) * d.width + x];
            if (z > 0) sum += z, ++k;
          }
        if (k > 0) r.mean_depth = float(sum / k);
      }
      r.target_candidate = d.target_rule.Accepts(r.fraction, r.mean_depth);
      d.visibility.push_back(r);
      objects[r.object] = true;
    }
  }
  for (const auto& [id, unused] : objects) {
    ObjectRecord o;
    o.id = id;
    o.category = category.count(id) ? category[id] : "";
    o.name = o.category.empty() ? "instance " + std::to_string(id) : category[id] + " " + std::to_string(id);
    d.objects.push_back(o);
  }
  d.Validate(dir.string());
  return d;
}

}  // namespace mjnav::dataset
