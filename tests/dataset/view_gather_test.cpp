// The K views at a state (dataset/node_views.h) and observations copied out of a dataset's
// views (dataset/view_gather.h): which views, in which order, and the refusals.

#include <catch2/catch.hpp>

#include "dataset/node_views.h"
#include "dataset/view_gather.h"
#include "support/lattice_dataset.h"

namespace mjnav::dataset {
namespace {

/// A 3 x 2 lattice (K = 4) whose views are stamped with their state: every depth pixel of view s
/// is s, every rgb byte s % 256, every semantic label -s.
Dataset Stamped(int width = 3, int height = 2, const Modalities& m = {}) {
  Dataset d = testing::LatticeDataset(3, 2);
  d.views = Views(d.num_states(), width, height, m);
  d.modalities = m;
  const size_t pixels = size_t(width * height);
  for (int s = 0; s < d.num_states(); ++s)
    for (size_t p = 0; p < pixels; ++p) {
      if (m.depth) d.views.depth[size_t(s) * pixels + p] = float(s);
      if (m.semantic) d.views.semantic[size_t(s) * pixels + p] = -s;
      if (m.rgb)
        for (int c = 0; c < 3; ++c) d.views.rgb[(size_t(s) * pixels + p) * 3 + size_t(c)] = uint8_t(s % 256);
    }
  return d;
}

TEST_CASE("NodeViews: counter-clockwise from the state's heading, every (views / k)-th") {
  const Dataset d = testing::LatticeDataset(3, 2);
  const int s = 4 * 2 + 3;  // node 2, heading 3
  CHECK(NodeViews(d, s, 4) == std::vector<int>{11, 8, 9, 10});
  CHECK(NodeViews(d, s, 2) == std::vector<int>{11, 9});
  CHECK(NodeViews(d, s, 1) == std::vector<int>{11});
  CHECK_THROWS_WITH(NodeViews(d, s, 3), Catch::Contains("4 views per node cannot feed a model of 3 views"));
}

TEST_CASE("ViewGather: a state's K views and one view, every modality, into the caller's buffers") {
  const Dataset d = Stamped();
  const ViewGather g({&d}, {"stamped.h5"}, 4, Modalities{});
  REQUIRE((g.k() == 4 && g.width() == 3 && g.height() == 2));
  std::vector<float> depth(4 * 6, -1.f);
  std::vector<uint8_t> rgb(4 * 6 * 3, 255);
  std::vector<int32_t> semantic(4 * 6, 99);
  g.Node(0, 11, rgb.data(), depth.data(), semantic.data());
  const std::vector<int> views = {11, 8, 9, 10};
  for (size_t v = 0; v < 4; ++v)
    for (size_t p = 0; p < 6; ++p) {
      CHECK(depth[v * 6 + p] == float(views[v]));
      CHECK(semantic[v * 6 + p] == -views[v]);
      CHECK(rgb[(v * 6 + p) * 3 + 2] == views[v]);
    }
  std::vector<float> one(6, -1.f);
  g.One(0, 5, nullptr, one.data(), nullptr);  // a null buffer is skipped
  CHECK(one == std::vector<float>(6, 5.f));
  const ViewGather depth_only({&d}, {"stamped.h5"}, 2, ObservationModalities("depth", "observations"));
  std::vector<uint8_t> untouched(2 * 6 * 3, 7);
  std::vector<float> two(2 * 6);
  depth_only.Node(0, 11, untouched.data(), two.data(), nullptr);  // rgb not gathered
  CHECK(untouched == std::vector<uint8_t>(2 * 6 * 3, 7));
  CHECK(two[6] == 9.f);
}

TEST_CASE("ViewGather: refuses a scene without views, a missing modality, another size, a bad K") {
  const Dataset a = Stamped(), small = Stamped(2, 2), bare = testing::LatticeDataset(3, 2);
  const Dataset no_rgb = Stamped(3, 2, Modalities{false, true, true});
  CHECK_THROWS_WITH(ViewGather({&bare}, {"bare.h5"}, 4, Modalities{}), Catch::Contains("bare.h5: holds no views"));
  CHECK_THROWS_WITH(ViewGather({&no_rgb}, {"d.h5"}, 4, ObservationModalities("rgbd", "observations")),
                    Catch::Contains("d.h5: has no rgb views (it holds depth,semantic)"));
  CHECK_THROWS_WITH(ViewGather({&a, &small}, {"a.h5", "small.h5"}, 4, Modalities{}),
                    Catch::Contains("small.h5: views of 2x2, the first scene's are 3x2"));
  CHECK_THROWS_WITH(ViewGather({&a}, {"a.h5"}, 3, Modalities{}), Catch::Contains("a.h5: 4 views per node"));
  CHECK_THROWS_WITH(ObservationModalities("sound", "observations"),
                    Catch::Contains("observations: unknown modality 'sound'"));
  CHECK(ObservationModalities("rgbd", "o") == Modalities{true, true, false});
}

}  // namespace
}  // namespace mjnav::dataset
