#pragma once
// The Active Vision Dataset layout (Ammirato et al. 2017), as AVD ships it and as the NeoNav
// authors' code and AVD's own loaders read it. The dataset root holds
//   instance_id_map.txt         "INSTANCE_NAME ID" per instance, ids 1.. in name order
// and one folder per scan, Home_HHH_S (home HHH, scan S), with
//   jpg_rgb/NAME.jpg            RGB images
//   high_res_depth/NAME'.png    uint16 depth in mm (NAME with its type digits "01" -> "03")
//   annotations.json            "NAME.jpg" -> bounding_boxes [[xmin,ymin,xmax,ymax,id,difficulty]]
//                               and the links forward, backward, left, right, rotate_ccw,
//                               rotate_cw ("OTHER.jpg" or "")
//   image_structs.mat           MATLAB v5: struct array image_structs with the fields image_name
//                               ("NAME.jpg"), t, R, world_pos, direction, quat, scaled_world_pos,
//                               image_id, camera_id, cluster_id, then the links; a top-level scale
//                               (world_pos * scale = mm)
//   cameras.txt                 COLMAP camera list: "ID MODEL WIDTH HEIGHT fx fy cx cy ..."
//   present_instance_names.txt  the instances seen in the scan, one name per line
// NAME is 15 digits: scene type (0 home), home (3), scan (1), image index (6, from 1), camera (2),
// image type (2: 01 RGB, 03 depth). AVD's world frame has y pointing down: ours (x, y, z) is
// AVD's (x, -z, y). mjnav's export adds mjnav_scan.json, which the import reads to give back
// the exported dataset (scene name, hash, grid, lattice, state names, objects).

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "dataset/dataset.h"

namespace mjnav::dataset {

/// AVD's folder name of scan `scan` of home `home`: Home_011_1.
std::string AvdScanName(int home, int scan);
/// AVD image name, without ".jpg", of image `index` (1-based) of a scan, camera 1, RGB.
std::string AvdImageName(int home, int scan, int index);

/// Instance names and AVD ids of the objects of several datasets, numbered as AVD numbers its
/// instances: 1.. in the order of the names. Names are "category_scene_id", lower case.
class AvdInstances {
 public:
  /// The instances of `datasets` (their objects; views are not needed).
  explicit AvdInstances(const std::vector<const Dataset*>& datasets);
  const std::string& Name(const std::string& scene, int object) const;
  int Id(const std::string& scene, int object) const;
  /// instance_id_map.txt: "NAME ID" per line, in id order.
  std::string IdMapText() const;

 private:
  std::map<std::pair<std::string, int>, std::pair<std::string, int>> of_;
  std::vector<std::string> names_;
};

/// Writes `data` (with its views, when it has them) as the scan folder `dir` (which appears only
/// when complete), its image names those of home `home`, scan 1, instance ids from `instances`.
/// The caller writes instances.IdMapText() to the root's instance_id_map.txt.
void ExportAvd(const Dataset& data, int home, const AvdInstances& instances, const std::filesystem::path& dir);

struct AvdImportOptions {
  int width = 64;       ///< views are resized to this width
  bool square = false;  ///< height = width (as the NeoNav authors' code resizes), else the aspect
  /// Target images per category ("Couch" -> image names, with or without ".jpg"): each becomes
  /// a target-view candidate of an object of that category.
  std::map<std::string, std::vector<std::string>> target_images;
  std::string target_images_file;  ///< named in errors about target_images
};

/// Reads an AVD scan folder: the graph, positions and headings from annotations.json and
/// image_structs.mat, boxes as visibility, instances from present_instance_names.txt and the
/// root's instance_id_map.txt, the field of view from cameras.txt, and views where jpg_rgb/ or
/// high_res_depth/ exist (then every image of the scan must be there). Errors name the file and
/// the field.
Dataset ImportAvd(const std::filesystem::path& dir, const AvdImportOptions& options);

}  // namespace mjnav::dataset
