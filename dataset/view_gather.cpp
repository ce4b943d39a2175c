#include "dataset/view_gather.h"

#include <cstring>
#include <tuple>

#include "core/error.h"
#include "dataset/node_views.h"

namespace mjnav::dataset {

Modalities ObservationModalities(const std::string& name, const std::string& flag) {
  return Modalities::Parse(name == "rgbd" ? "rgb,depth" : name, flag);
}

ViewGather::ViewGather(const std::vector<const Dataset*>& scenes, const std::vector<std::string>& files, int k,
                       const Modalities& modalities)
    : scenes_(scenes), k_(k), modalities_(modalities) {
  MJNAV_CHECK(files.size() == scenes.size(), "views: " << files.size() << " file names for " << scenes.size() << " scenes");
  MJNAV_CHECK(!scenes.empty(), "views: no scenes");
  for (size_t i = 0; i < scenes.size(); ++i) {
    const Dataset& d = *scenes[i];
    const Views& v = d.views;
    const std::string& where = files[i];
    MJNAV_CHECK(v.count == d.num_states(), where << ": holds no views (read with its views)");
    for (auto [wanted, held, name] : {std::tuple{modalities.rgb, !v.rgb.empty(), "rgb"},
                                      {modalities.depth, !v.depth.empty(), "depth"},
                                      {modalities.semantic, !v.semantic.empty(), "semantic"}})
      MJNAV_CHECK(!wanted || held, where << ": has no " << name << " views (it holds " << d.modalities.ToString() << ")");
    if (i == 0) width_ = v.width, height_ = v.height;
    MJNAV_CHECK(v.width == width_ && v.height == height_,
                where << ": views of " << v.width << "x" << v.height << ", the first scene's are " << width_ << "x"
                      << height_ << " (an observation holds one size)");
    CheckModelViews(d, k, where);
    std::vector<int> all;
    all.reserve(size_t(d.num_states()) * size_t(k));
    for (int s = 0; s < d.num_states(); ++s)
      for (int view : NodeViews(d, s, k)) all.push_back(view);
    node_views_.push_back(std::move(all));
  }
}

void ViewGather::One(int scene, int state, uint8_t* rgb, float* depth, int32_t* semantic) const {
  const Views& v = scenes_[size_t(scene)]->views;
  const size_t pixels = size_t(v.pixels()), at = size_t(state) * pixels;
  if (rgb && modalities_.rgb) std::memcpy(rgb, v.rgb.data() + at * 3, pixels * 3);
  if (depth && modalities_.depth) std::memcpy(depth, v.depth.data() + at, pixels * sizeof(float));
  if (semantic && modalities_.semantic) std::memcpy(semantic, v.semantic.data() + at, pixels * sizeof(int32_t));
}

void ViewGather::Node(int scene, int state, uint8_t* rgb, float* depth, int32_t* semantic) const {
  const size_t pixels = size_t(width_) * size_t(height_);
  const int* views = node_views_[size_t(scene)].data() + size_t(state) * size_t(k_);
  for (int i = 0; i < k_; ++i)
    One(scene, views[i], rgb ? rgb + size_t(i) * pixels * 3 : nullptr, depth ? depth + size_t(i) * pixels : nullptr,
        semantic ? semantic + size_t(i) * pixels : nullptr);
}

}  // namespace mjnav::dataset
