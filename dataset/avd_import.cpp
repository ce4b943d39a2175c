#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/hash.h"
#include "core/json_io.h"
#include "core/limits.h"
#include "core/path_name.h"
#include "dataset/avd_format.h"
#include "dataset/avd_layout.h"
#include "dataset/image_io.h"
#include "dataset/mat_file.h"

namespace mjnav::dataset {

namespace fs = std::filesystem;
using namespace avd;

namespace {

constexpr double kPi = 3.14159265358979323846;

/// "NAME ID" per line (blank lines skipped); errors name the file and the line.
std::map<int, std::string> ReadIdMap(const fs::path& file) {
  std::ifstream in(file);
  MJNAV_CHECK(in, file.string() << ": cannot read");
  std::map<int, std::string> names;
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    std::istringstream words(line);
    std::string name, rest;
    long long id = 0;
    if (!(words >> name)) continue;
    MJNAV_CHECK((words >> id) && !(words >> rest) && id >= 0 && id <= INT32_MAX,
                file.string() << ": line " << number << ": expected 'INSTANCE_NAME ID' with ID a non-negative integer");
    MJNAV_CHECK(!names.count(int(id)), file.string() << ": line " << number << ": id " << id << " is listed twice");
    names[int(id)] = name;
  }
  return names;
}

/// The scan's instance_id_map.txt, else the dataset root's (AVD keeps one for all scans).
fs::path IdMapFile(const fs::path& dir) {
  if (fs::is_regular_file(dir / kIdMap)) return dir / kIdMap;
  fs::path root = fs::absolute(dir).lexically_normal();
  if (!root.has_filename()) root = root.parent_path();
  return root.parent_path() / kIdMap;
}

/// Vertical field of view from COLMAP's cameras.txt (first camera: fy is the second parameter
/// of every model but SIMPLE_*, whose one focal length is the first); 0 when unknown.
double FovFromCameras(const fs::path& file) {
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string id, model;
    double width = 0, height = 0, p1 = 0, p2 = 0;
    MJNAV_CHECK((words >> id >> model >> width >> height >> p1) && height > 0 && p1 > 0,
                file.string() << ": expected 'CAMERA_ID MODEL WIDTH HEIGHT PARAMS...'");
    double fy = p1;
    if (model.rfind("SIMPLE_", 0) != 0 && (words >> p2) && p2 > 0) fy = p2;
    return 2.0 * std::atan(0.5 * height / fy) * 180.0 / kPi;
  }
  return 0;
}

/// The image files of a scan: every image of a modality, or none when its folder is absent.
struct ScanImages {
  std::vector<fs::path> rgb, depth;
  int width = 0, height = 0;  ///< of the first image; every other must match
};

ScanImages FindScanImages(const fs::path& dir, const std::vector<std::string>& names) {
  ScanImages im;
  // A folder that exists must hold every image: a scan half imported is a silent error.
  auto check_all = [&](const fs::path& folder, const std::vector<fs::path>& files) {
    size_t found = 0;
    const fs::path* missing = nullptr;
    for (const auto& f : files) {
      if (fs::is_regular_file(f)) ++found;
      else if (!missing) missing = &f;
    }
    MJNAV_CHECK(found == files.size(), folder.string() << ": " << found << " of " << files.size()
                                                       << " images found; missing " << missing->filename().string()
                                                       << (found == 0 ? " (named as annotations.json names them)" : ""));
  };
  if (fs::is_directory(dir / "jpg_rgb")) {
    for (const auto& n : names) {
      fs::path jpg = dir / "jpg_rgb" / (n + ".jpg"), png = dir / "jpg_rgb" / (n + ".png");
      im.rgb.push_back(fs::exists(png) && !fs::exists(jpg) ? png : jpg);
    }
    check_all(dir / "jpg_rgb", im.rgb);
  }
  if (fs::is_directory(dir / "high_res_depth")) {
    for (const auto& n : names) im.depth.push_back(dir / "high_res_depth" / (DepthName(n) + ".png"));
    check_all(dir / "high_res_depth", im.depth);
  }
  return im;
}

/// Every image of a scan has one size: the boxes and the stored views are scaled by it.
void CheckImageSize(ScanImages& im, const fs::path& file, int w, int h) {
  if (im.width == 0) {
    im.width = w, im.height = h;
    MJNAV_CHECK(h * 4 >= w && w * 4 >= h, file.string() << ": image is " << w << " x " << h
                                                        << " px; width and height must be within a factor 4 of each other");
  }
  MJNAV_CHECK(w == im.width && h == im.height, file.string() << ": image is " << w << " x " << h
                                                            << " px, the scan's others " << im.width << " x " << im.height);
}

/// Gives back what mjnav's export wrote beside AVD's files (the scan's own hash, grid, lattice,
/// state names and objects); box object ids turn from AVD's back into the dataset's.
void ApplyScanJson(const fs::path& file, Dataset& d) {
  Json j = ReadJsonFile(file);
  JsonField root(j, file.string());
  if (!root.Has("format")) {  // older exports held the grid only
    d.grid = GridParams::FromJson(root["grid"]);
    return;
  }
  if (root["format"].String() != "mjnav-avd-scan") root["format"].Fail("expected \"mjnav-avd-scan\"");
  d.scene = root["scene"].String();
  d.scene_hash = root["scene_hash"].String();
  d.source = root["source"].String();
  const int views = d.grid.views;
  d.grid = GridParams::FromJson(root["grid"]);
  if (d.grid.views != views) root["grid"]["views"].Fail("the scan has " + std::to_string(views) + " views per location");
  d.target_rule.min_fraction = root["target_rule"][0].Number();
  d.target_rule.max_distance = root["target_rule"][1].Number();
  JsonField names = root["names"];
  if (names.Size() != size_t(d.num_states()))
    names.Fail(std::to_string(names.Size()) + " names for " + std::to_string(d.num_states()) + " images");
  for (size_t i = 0; i < names.Size(); ++i) d.name[i] = names[i].String();
  JsonField lattice = root["lattice"];
  if (lattice.Size() != 0 && lattice.Size() != size_t(d.num_nodes()))
    lattice.Fail(std::to_string(lattice.Size()) + " lattice points for " + std::to_string(d.num_nodes()) + " locations");
  d.node_lattice.clear();
  for (size_t i = 0; i < lattice.Size(); ++i) d.node_lattice.push_back({lattice[i][0].Int(), lattice[i][1].Int()});
  d.lattice_origin = {root["lattice_origin"][0].Number(), root["lattice_origin"][1].Number()};
  std::map<int, int> id_of_avd;
  d.objects.clear();
  JsonField objects = root["objects"];
  for (size_t i = 0; i < objects.Size(); ++i) {
    JsonField o = objects[i];
    ObjectRecord r;
    r.id = o["id"].Int(0);
    id_of_avd[o["avd_id"].Int(0)] = r.id;
    r.category = o["category"].String();
    r.name = o["name"].String();
    r.catalog_id = o["catalog_id"].String();
    r.creator = o["creator"].String();
    r.license = o["license"].String();
    r.position = {o["position"][0].Number(), o["position"][1].Number(), o["position"][2].Number()};
    r.yaw_deg = o["yaw_deg"].Number();
    r.size = {o["size"][0].Number(), o["size"][1].Number(), o["size"][2].Number()};
    d.objects.push_back(r);
  }
  JsonField boxes = root["boxes"];
  if (boxes.Size() != d.visibility.size())
    boxes.Fail(std::to_string(boxes.Size()) + " entries for the " + std::to_string(d.visibility.size()) +
               " boxes of annotations.json");
  for (size_t i = 0; i < boxes.Size(); ++i) {
    VisibilityRecord& r = d.visibility[i];
    JsonField b = boxes[i];
    auto it = id_of_avd.find(r.object);
    if (it == id_of_avd.end() || it->second != b[0].Int())
      b.Fail("box of annotations.json instance " + std::to_string(r.object) + " is not object " +
             std::to_string(b[0].Int()));
    r.object = it->second;
    r.fraction = float(b[1].NumberIn(0, 1));
    r.mean_depth = b[2].raw().is_null() ? std::nanf("") : float(b[2].NonNegativeNumber());
    r.target_candidate = b[3].Bool();
  }
}

}  // namespace

Dataset ImportAvd(const fs::path& dir, const AvdImportOptions& opt) {
  MJNAV_CHECK(fs::is_directory(dir), dir.string() << ": not an AVD scan folder");
  const fs::path ann_file = dir / "annotations.json", mat_file = dir / "image_structs.mat";
  MJNAV_CHECK(fs::is_regular_file(ann_file), dir.string() << ": no annotations.json (not an AVD scan)");
  MJNAV_CHECK(fs::is_regular_file(mat_file), dir.string() << ": no image_structs.mat (not an AVD scan)");
  Json ann = ReadJsonFile(ann_file);
  JsonField root(ann, ann_file.string());
  MJNAV_CHECK(ann.is_object() && !ann.empty(), ann_file.string() << ": expected an object of images");
  // State names are the image names without ".jpg"; `key` is how annotations.json spells each.
  std::map<std::string, std::string> key_of;
  for (auto it = ann.begin(); it != ann.end(); ++it) {
    std::string name = WithoutJpg(it.key());
    // Image names become file names under jpg_rgb/ and high_res_depth/.
    CheckFileName(name, ann_file.string() + ": image name");
    MJNAV_CHECK(name.size() >= 3, ann_file.string() << ": image name '" << it.key() << "' is too short for AVD's type digits");
    MJNAV_CHECK(key_of.emplace(name, it.key()).second,
                ann_file.string() << ": image '" << name << "' is listed twice (with and without .jpg)");
  }
  std::vector<std::string> names;
  std::map<std::string, int> index;
  for (const auto& [name, key] : key_of) {
    index[name] = int(names.size());
    names.push_back(name);
  }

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
    JsonField entry = root[key_of[names[i]]];
    for (int k = 0; k < kNumMoves; ++k) {
      if (!entry.Has(kLinks[k])) continue;
      std::string target = WithoutJpg(entry[kLinks[k]].String());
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
    auto it = index.find(WithoutJpg(m.Text("image_structs", "image_name", e)));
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
    } else {
      auto key = std::make_pair(d.position[i].x(), std::make_pair(d.position[i].y(), d.position[i].z()));
      auto [it, fresh] = node_of_place.emplace(key, int(d.node_position.size()));
      node = it->second;
    }
    if (node == d.num_nodes()) d.node_position.emplace_back(0, 0);
    d.node[i] = node;
  }
  // A location's position: the mean of its images' (AVD's images of one location lie up to
  // 12 cm apart), so that metric lengths are measured between locations.
  std::vector<int> per_node(d.num_nodes(), 0), first(d.num_nodes(), -1);
  std::vector<char> one_place(d.num_nodes(), 1);
  for (int i = 0; i < s; ++i) {
    const int n = d.node[i];
    d.node_position[n] += d.position[i].head<2>();
    ++per_node[n];
    if (first[n] < 0) first[n] = i;
    one_place[n] = one_place[n] && d.position[i].head<2>() == d.position[first[n]].head<2>();
  }
  for (int n = 0; n < d.num_nodes(); ++n)
    d.node_position[n] = one_place[n] ? d.position[first[n]].head<2>() : Eigen::Vector2d(d.node_position[n] / per_node[n]);
  d.grid.views = *std::max_element(per_node.begin(), per_node.end());
  if (fs::is_regular_file(dir / kCameras)) {
    double fov = FovFromCameras(dir / kCameras);
    if (fov > 0) d.grid.fov_deg = fov;
  }

  // Views, `width` wide with the images' aspect or square; one image in memory at a time (a
  // real scan holds a thousand and more of 1920 x 1080).
  ScanImages im = FindScanImages(dir, names);
  const bool any_rgb = !im.rgb.empty(), any_depth = !im.depth.empty();
  d.has_view.assign(s, 0);
  d.modalities = {any_rgb, any_depth, false};
  if (any_rgb || any_depth) {
    d.width = opt.width;
    size_t n = 0;
    // The stored size follows the first image read (every other must match it).
    auto fit = [&](const fs::path& file, int w, int h) {
      CheckImageSize(im, file, w, h);
      if (n > 0) return;
      d.height = opt.square ? opt.width : std::max(1, int(std::lround(double(opt.width) * im.height / im.width)));
      d.views = Views(s, d.width, d.height, d.modalities);
      n = size_t(d.width) * d.height;
    };
    for (int i = 0; i < s; ++i) {
      if (any_rgb) {
        Image8 rgb = ReadRgb(im.rgb[i]);
        fit(im.rgb[i], rgb.width, rgb.height);
        auto r = ResizeNearest(rgb.rgb, im.width, im.height, 3, d.width, d.height);
        std::copy(r.begin(), r.end(), d.views.rgb.begin() + 3 * n * i);
      }
      if (any_depth) {
        Image16 depth = ReadGray16(im.depth[i]);
        fit(im.depth[i], depth.width, depth.height);
        auto z = ResizeNearest(depth.values, im.width, im.height, 1, d.width, d.height);
        for (size_t p = 0; p < n; ++p) d.views.depth[n * i + p] = z[p] / 1000.0f;
      }
      d.has_view[i] = 1;
    }
  }
  auto mean_depth = [&](int state, const std::array<int, 4>& box) {
    if (!any_depth) return std::nanf("");
    double sum = 0;
    int k = 0;
    for (int y = std::max(0, box[1]); y <= std::min(d.height - 1, box[3]); ++y)
      for (int x = std::max(0, box[0]); x <= std::min(d.width - 1, box[2]); ++x) {
        float z = d.views.depth[size_t(state) * d.width * d.height + size_t(y) * d.width + x];
        if (z > 0) sum += z, ++k;
      }
    return k > 0 ? float(sum / k) : std::nanf("");
  };

  // Boxes as visibility, scaled to the stored size; objects from the instance ids.
  const fs::path id_map_file = IdMapFile(dir);
  std::map<int, std::string> instance;
  if (fs::is_regular_file(id_map_file)) instance = ReadIdMap(id_map_file);
  std::set<int> present;
  const bool sidecar = fs::is_regular_file(dir / kScanJson);  // mjnav's export: it lists the objects
  MJNAV_CHECK(sidecar || fs::is_regular_file(id_map_file) || !fs::is_regular_file(dir / kPresentNames),
              (dir / kPresentNames).string() << ": names instances, but neither the scan nor its parent folder has "
                                             << kIdMap << " (AVD keeps it at the dataset root)");
  if (!sidecar && fs::is_regular_file(dir / kPresentNames)) {
    std::map<std::string, int> id_of;
    for (const auto& [id, name] : instance) id_of[name] = id;
    std::ifstream in(dir / kPresentNames);
    int number = 0;
    for (std::string line; std::getline(in, line);) {
      ++number;
      std::istringstream words(line);
      std::string name;
      if (!(words >> name)) continue;
      MJNAV_CHECK(id_of.count(name), (dir / kPresentNames).string() << ": line " << number << ": instance '" << name
                                                                    << "' is not in " << id_map_file.string());
      present.insert(id_of[name]);
    }
  }
  const double sx = im.width > 0 ? double(d.width) / im.width : 1.0, sy = im.height > 0 ? double(d.height) / im.height : 1.0;
  for (int i = 0; i < s; ++i) {
    JsonField entry = root[key_of[names[i]]];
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
      r.fraction = im.width > 0 ? float(std::min(1.0, area / (double(im.width) * im.height))) : 0.0f;
      r.mean_depth = mean_depth(i, r.box);
      r.target_candidate = d.target_rule.Accepts(r.fraction, r.mean_depth);
      d.visibility.push_back(r);
      present.insert(r.object);
    }
  }
  // An AVD instance is its own category: its name (coca_cola_glass_bottle, ...).
  for (int id : present) {
    ObjectRecord o;
    o.id = id;
    o.name = instance.count(id) ? instance[id] : "instance " + std::to_string(id);
    o.category = instance.count(id) ? instance[id] : "";
    d.objects.push_back(o);
  }
  if (sidecar) ApplyScanJson(dir / kScanJson, d);

  // Target images named by the user: each category an object seen whole in its images.
  int64_t last_id = 0;
  for (const auto& o : d.objects) last_id = std::max<int64_t>(last_id, o.id);
  MJNAV_CHECK(opt.target_images.empty() || last_id + int64_t(opt.target_images.size()) <= INT32_MAX,
              ann_file.string() << ": instance ids reach " << last_id << ": no ids left for the target images' objects");
  int64_t next_id = last_id + 1;
  for (const auto& [category, images] : opt.target_images) {
    ObjectRecord o;
    o.id = int(next_id++);
    o.category = category;
    o.name = category + " (target images)";
    d.objects.push_back(o);
    for (const auto& image : images) {
      auto it = index.find(WithoutJpg(image));
      MJNAV_CHECK(it != index.end(), opt.target_images_file << ": " << category << ": image '" << image
                                                            << "' is not an image of " << dir.string());
      VisibilityRecord r;
      r.state = it->second;
      r.object = o.id;
      r.fraction = 1;
      r.box = {0, 0, std::max(0, d.width - 1), std::max(0, d.height - 1)};
      r.mean_depth = mean_depth(r.state, r.box);
      r.target_candidate = true;
      d.visibility.push_back(r);
    }
  }
  d.Validate(dir.string());
  return d;
}

}  // namespace mjnav::dataset
