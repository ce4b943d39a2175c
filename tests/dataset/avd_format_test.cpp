// AVD export and import: the round trip gives the dataset back; AVD's names, keys and folders;
// scans as AVD ships them (no mjnav_scan.json); bad scans fail naming the file and field.
// THOR-h5: all-pairs action counts.

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include "core/atomic_file.h"
#include "core/json_io.h"
#include "dataset/avd_format.h"
#include "dataset/mat_file.h"
#include "dataset/thor_format.h"

namespace mjnav::dataset {
namespace {

namespace fs = std::filesystem;

fs::path FreshDir(const std::string& name) {
  auto dir = fs::temp_directory_path() / ("mjnav_avd_test_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// A 3 x 1 lattice, 6 views per node, with views and one boxed object.
Dataset LineDataset(int size) {
  Dataset d;
  d.scene = "line";
  d.scene_hash = "feed";
  d.grid.views = 6;
  d.grid.cell = 0.25;
  d.width = d.height = size;
  d.modalities = {true, true, false};
  const int k = 6;
  for (int n = 0; n < 3; ++n) {
    d.node_position.emplace_back(0.25 * n + 0.1, 0.3);
    d.node_lattice.push_back({n, 0});
    for (int h = 0; h < k; ++h) {
      int s = n * k + h;
      d.position.emplace_back(0.25 * n + 0.1, 0.3, 1.2);
      d.heading_deg.push_back(60.0 * h);
      d.node.push_back(n);
      d.name.push_back("s" + std::to_string(s));
      int fwd = h == 0 && n < 2 ? s + k : (h == 3 && n > 0 ? s - k : -1);
      int back = h == 3 && n < 2 ? s + k : (h == 0 && n > 0 ? s - k : -1);
      d.next.push_back({fwd, back, -1, -1, n * k + (h + 1) % k, n * k + (h + k - 1) % k});
      d.has_view.push_back(1);
    }
  }
  d.views = Views(d.num_states(), size, size, d.modalities);
  for (size_t i = 0; i < d.views.rgb.size(); ++i) d.views.rgb[i] = uint8_t(i % 251);
  for (size_t i = 0; i < d.views.depth.size(); ++i) d.views.depth[i] = 0.5f + 0.001f * (i % 1000);
  ObjectRecord o;
  o.id = 4;
  o.category = "Sink";
  o.name = "Washbasin";
  o.position = {0.3, 0.5, 0};
  d.objects.push_back(o);
  d.visibility.push_back({2, 4, 0.1f, {1, 2, 10, 12}, 1.0f, true});
  d.visibility.push_back({7, 4, 0.01f, {3, 3, 4, 4}, std::nanf(""), false});
  return d;
}

void Export(const Dataset& d, int home, const fs::path& dir) {
  AvdInstances instances({&d});
  ExportAvd(d, home, instances, dir);
  WriteFileAtomic(dir.parent_path() / "instance_id_map.txt", instances.IdMapText());
}

AvdImportOptions Width(int width) {
  AvdImportOptions o;
  o.width = width;
  return o;
}

TEST_CASE("AVD names: Home_HHH_S folders, 15-digit images from index 1, .jpg keys") {
  CHECK(AvdScanName(11, 1) == "Home_011_1");
  CHECK(AvdImageName(1, 1, 1) == "000110000010101");  // the first image of Home_001_1
  CHECK(AvdImageName(13, 2, 345) == "001320003450101");
  CHECK_THROWS_WITH(AvdScanName(1000, 1), Catch::Contains("homes 1..999"));
  auto dir = FreshDir("names");
  Export(LineDataset(16), 3, dir / "Home_003_1");
  Json ann = ReadJsonFile(dir / "Home_003_1" / "annotations.json");
  CHECK(ann.contains("000310000010101.jpg"));
  CHECK(ann["000310000010101.jpg"]["rotate_ccw"] == "000310000020101.jpg");
  CHECK(fs::is_regular_file(dir / "Home_003_1" / "jpg_rgb" / "000310000010101.jpg"));
  CHECK(fs::is_regular_file(dir / "Home_003_1" / "high_res_depth" / "000310000010103.png"));
  CHECK(ReadFile(dir / "instance_id_map.txt") == "sink_line_4 1\n");
  CHECK(ReadFile(dir / "Home_003_1" / "present_instance_names.txt") == "sink_line_4\n");
  CHECK(ReadFile(dir / "Home_003_1" / "cameras.txt").find("\n1 PINHOLE 16 16 8 8 8 8\n") != std::string::npos);
  CHECK(ann["000310000030101.jpg"]["bounding_boxes"][0] == Json({1, 2, 10, 12, 1, 1}));
}

TEST_CASE("AVD export then import gives the dataset back") {
  auto dir = FreshDir("roundtrip");
  Dataset d = LineDataset(32);
  Export(d, 3, dir / "Home_003_1");
  Dataset back = ImportAvd(dir / "Home_003_1", Width(32));
  CHECK(back.scene == "line");
  CHECK(back.scene_hash == "feed");
  CHECK(back.source == d.source);
  CHECK(back.name == d.name);
  CHECK(back.next == d.next);
  CHECK(back.position == d.position);
  CHECK(back.heading_deg == d.heading_deg);
  CHECK(back.node == d.node);
  CHECK(back.node_position == d.node_position);
  CHECK(back.node_lattice == d.node_lattice);
  CHECK(back.grid.ToJson() == d.grid.ToJson());
  // Depth goes through millimetres; RGB through JPEG.
  for (size_t i = 0; i < d.views.depth.size(); ++i)
    REQUIRE(back.views.depth[i] == Approx(d.views.depth[i]).margin(0.0006));
  double error = 0;
  for (size_t i = 0; i < d.views.rgb.size(); ++i) error += std::abs(int(back.views.rgb[i]) - int(d.views.rgb[i]));
  CHECK(error / d.views.rgb.size() < 40);  // JPEG of a noise pattern: lossy but close
  REQUIRE(back.visibility.size() == 2);
  for (int i = 0; i < 2; ++i) {
    CHECK(back.visibility[i].state == d.visibility[i].state);
    CHECK(back.visibility[i].object == 4);
    CHECK(back.visibility[i].box == d.visibility[i].box);
    CHECK(back.visibility[i].fraction == d.visibility[i].fraction);
    CHECK(back.visibility[i].target_candidate == d.visibility[i].target_candidate);
  }
  CHECK(back.visibility[0].mean_depth == 1.0f);
  CHECK(std::isnan(back.visibility[1].mean_depth));
  REQUIRE(back.objects.size() == 1);
  CHECK(back.objects[0].category == "Sink");
  CHECK(back.objects[0].name == "Washbasin");
  CHECK(back.objects[0].position == d.objects[0].position);
}

TEST_CASE("an AVD scan as AVD ships it: names without .jpg, instances from the root's map") {
  auto dir = FreshDir("shipped");
  Export(LineDataset(16), 1, dir / "Home_001_1");
  fs::remove(dir / "Home_001_1" / "mjnav_scan.json");
  Dataset back = ImportAvd(dir / "Home_001_1", Width(16));
  CHECK(back.scene == "Home_001_1");
  CHECK(back.source == "avd");
  CHECK(back.name[0] == "000110000010101");
  CHECK(back.grid.views == 6);
  CHECK(back.grid.fov_deg == Approx(90.0));  // from cameras.txt
  REQUIRE(back.objects.size() == 1);
  CHECK(back.objects[0].id == 1);  // AVD's id
  CHECK(back.objects[0].category == "sink_line_4");
  CHECK(back.visibility[0].object == 1);

  // present_instance_names.txt without the root's map cannot be read.
  fs::remove(dir / "instance_id_map.txt");
  CHECK_THROWS_WITH(ImportAvd(dir / "Home_001_1", Width(16)),
                    Catch::Contains("present_instance_names.txt: names instances, but neither"));
}

TEST_CASE("target images per category become target-view candidates") {
  auto dir = FreshDir("targets");
  Export(LineDataset(16), 1, dir / "Home_001_1");
  AvdImportOptions o = Width(16);
  o.target_images["Couch"] = {"000110000050101.jpg", "000110000060101"};
  o.target_images_file = "targets.json";
  Dataset back = ImportAvd(dir / "Home_001_1", o);
  REQUIRE(back.objects.size() == 2);
  CHECK(back.objects[1].category == "Couch");
  CHECK(CategoryViews(back, "Couch") == std::vector<int>{4, 5});
  o.target_images["Couch"] = {"000110000990101.jpg"};
  CHECK_THROWS_WITH(ImportAvd(dir / "Home_001_1", o),
                    Catch::Contains("targets.json: Couch: image '000110000990101.jpg' is not an image of"));
}

TEST_CASE("an AVD scan without images imports as a graph, a folder of images must be complete") {
  auto dir = FreshDir("noimages");
  Dataset d = LineDataset(16);
  Export(d, 1, dir / "Home_001_1");
  fs::copy(dir / "Home_001_1", dir / "partial", fs::copy_options::recursive);
  fs::remove_all(dir / "Home_001_1" / "jpg_rgb");
  fs::remove_all(dir / "Home_001_1" / "high_res_depth");
  Dataset back = ImportAvd(dir / "Home_001_1", Width(16));
  CHECK(back.views.count == 0);
  CHECK(back.width == 0);
  CHECK(back.next == d.next);
  for (uint8_t v : back.has_view) CHECK(v == 0);

  fs::remove(dir / "partial" / "jpg_rgb" / "000110000020101.jpg");
  CHECK_THROWS_WITH(ImportAvd(dir / "partial", Width(16)),
                    Catch::Contains("jpg_rgb: 17 of 18 images found; missing 000110000020101.jpg"));
}

TEST_CASE("square views: every image resized to SIZE x SIZE, boxes scaled per axis") {
  auto dir = FreshDir("square");
  Export(LineDataset(32), 1, dir / "Home_001_1");
  AvdImportOptions o = Width(16);
  o.square = true;
  Dataset back = ImportAvd(dir / "Home_001_1", o);
  CHECK(back.width == 16);
  CHECK(back.height == 16);
  CHECK(back.visibility[0].box == std::array<int, 4>{0, 1, 5, 6});
}

TEST_CASE("bad AVD scans fail naming the file and the field") {
  auto dir = FreshDir("bad");
  Export(LineDataset(16), 1, dir / "scan");
  CHECK_THROWS_WITH(ImportAvd(dir / "nothing", Width(16)), Catch::Contains("nothing: not an AVD scan folder"));
  fs::create_directories(dir / "empty");
  CHECK_THROWS_WITH(ImportAvd(dir / "empty", Width(16)), Catch::Contains("no annotations.json"));

  // A link to an image that does not exist.
  fs::copy(dir / "scan", dir / "badlink", fs::copy_options::recursive);
  Json ann = ReadJsonFile(dir / "badlink" / "annotations.json");
  ann["000110000010101.jpg"]["forward"] = "000119999990101.jpg";
  WriteJsonFile(dir / "badlink" / "annotations.json", ann);
  CHECK_THROWS_WITH(ImportAvd(dir / "badlink", Width(16)),
                    Catch::Contains("annotations.json: 000110000010101.jpg.forward: links to '000119999990101'"));

  // One image listed with and without .jpg.
  ann = ReadJsonFile(dir / "scan" / "annotations.json");
  ann["000110000010101"] = ann["000110000010101.jpg"];
  fs::copy(dir / "scan", dir / "twice", fs::copy_options::recursive);
  WriteJsonFile(dir / "twice" / "annotations.json", ann);
  CHECK_THROWS_WITH(ImportAvd(dir / "twice", Width(16)), Catch::Contains("listed twice"));

  // image_structs.mat without world_pos.
  fs::copy(dir / "scan", dir / "nofield", fs::copy_options::recursive);
  mat::StructArray s;
  s.fields = {"image_name", "direction"};
  for (int i = 0; i < 18; ++i)
    s.elements.push_back({mat::Value::Text(AvdImageName(1, 1, i + 1) + ".jpg"), mat::Value::Matrix(3, 1, {1, 0, 0})});
  mat::WriteMatFile(dir / "nofield" / "image_structs.mat", "image_structs", s, {});
  CHECK_THROWS_WITH(ImportAvd(dir / "nofield", Width(16)),
                    Catch::Contains("image_structs.mat: image_structs has no field 'world_pos'"));

  // An image of annotations.json missing from image_structs.mat.
  fs::copy(dir / "scan", dir / "short", fs::copy_options::recursive);
  s.fields = {"image_name", "world_pos", "direction"};
  s.elements.clear();
  for (int i = 0; i < 17; ++i)
    s.elements.push_back({mat::Value::Text(AvdImageName(1, 1, i + 1) + ".jpg"), mat::Value::Matrix(3, 1, {0, 0, 0}),
                          mat::Value::Matrix(3, 1, {1, 0, 0})});
  mat::WriteMatFile(dir / "short" / "image_structs.mat", "image_structs", s, {});
  CHECK_THROWS_WITH(ImportAvd(dir / "short", Width(16)),
                    Catch::Contains("image_structs has no entry for image '000110000180101'"));

  // A malformed line of the instance map.
  fs::copy(dir / "scan", dir / "badmap", fs::copy_options::recursive);
  fs::remove(dir / "badmap" / "mjnav_scan.json");
  WriteFileAtomic(dir / "badmap" / "instance_id_map.txt", "sink_line_4 one\n");
  CHECK_THROWS_WITH(ImportAvd(dir / "badmap", Width(16)),
                    Catch::Contains("instance_id_map.txt: line 1: expected 'INSTANCE_NAME ID'"));
}

TEST_CASE("AVD exports are byte-identical run to run") {
  auto dir = FreshDir("bytes");
  Export(LineDataset(16), 1, dir / "a" / "Home_001_1");
  Export(LineDataset(16), 1, dir / "b" / "Home_001_1");
  for (const char* f : {"annotations.json", "image_structs.mat", "present_instance_names.txt", "mjnav_scan.json"})
    CHECK(ReadFile(dir / "a" / "Home_001_1" / f) == ReadFile(dir / "b" / "Home_001_1" / f));
}

TEST_CASE("THOR-h5 shortest path distances count actions") {
  Dataset d = LineDataset(16);
  std::vector<int32_t> steps = AllPairsSteps(d, ThorActions("mjnav"));
  const size_t s = d.num_states();
  CHECK(steps[0 * s + 0] == 0);
  CHECK(steps[0 * s + 6] == 1);    // forward to the next node, same heading
  CHECK(steps[0 * s + 12] == 2);
  CHECK(steps[0 * s + 3] == 3);    // half a turn of 6 views
  CHECK(steps[12 * s + 0] == 2);   // back twice
  CHECK(steps[15 * s + 0] == 5);   // from heading 180: forward twice, turn round (3)
  auto dir = FreshDir("thor");
  ExportThorH5(d, dir / "line.h5");
  CHECK(fs::file_size(dir / "line.h5") > 0);
}

}  // namespace
}  // namespace mjnav::dataset
