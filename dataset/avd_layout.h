#pragma once
// What the AVD export and import share: file and field names, the frame change, image names.

#include <string>

#include <Eigen/Core>

#include "core/nav_graph.h"

namespace mjnav::dataset::avd {

// annotations.json link keys, in our action order.
inline const char* const kLinks[kNumMoves] = {"forward", "backward", "left", "right", "rotate_ccw", "rotate_cw"};
inline const char* const kScanJson = "mjnav_scan.json";
inline const char* const kIdMap = "instance_id_map.txt";
inline const char* const kPresentNames = "present_instance_names.txt";
inline const char* const kCameras = "cameras.txt";

inline Eigen::Vector3d ToAvd(const Eigen::Vector3d& p) { return {p.x(), -p.z(), p.y()}; }
inline Eigen::Vector3d FromAvd(const Eigen::Vector3d& a) { return {a.x(), a.z(), -a.y()}; }

/// The depth image's name: the image type digits "01" become "03".
inline std::string DepthName(const std::string& name) { return name.substr(0, name.size() - 2) + "03"; }

/// An image name without its ".jpg" (AVD's keys, links and image_name carry it).
inline std::string WithoutJpg(const std::string& name) {
  return name.size() > 4 && name.compare(name.size() - 4, 4, ".jpg") == 0 ? name.substr(0, name.size() - 4) : name;
}

/// AVD's difficulty from box size: 1 large .. 4 tiny.
inline int Difficulty(float fraction) {
  if (fraction >= 0.05f) return 1;
  if (fraction >= 0.02f) return 2;
  if (fraction >= 0.005f) return 3;
  return 4;
}

}  // namespace mjnav::dataset::avd
