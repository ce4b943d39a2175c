#include "dataset/native_format.h"

#include <map>

#include "core/error.h"
#include "core/limits.h"
#include "core/json_io.h"
#include "dataset/h5_util.h"

namespace mjnav::dataset {

namespace fs = std::filesystem;

namespace {

constexpr const char* kActions =
    "move_forward,move_back,move_left,move_right,rotate_ccw,rotate_cw";

std::vector<hsize_t> ViewShape(int states, int width, int height, int channels) {
  std::vector<hsize_t> dims = {hsize_t(states), hsize_t(height), hsize_t(width)};
  if (channels > 1) dims.push_back(hsize_t(channels));
  return dims;
}

/// Creator and licence of every object, with how many objects carry each pair.
std::string LicenceSummary(const std::vector<ObjectRecord>& objects) {
  std::map<std::pair<std::string, std::string>, int> count;
  for (const auto& o : objects) ++count[{o.creator, o.license}];
  Json list = Json::array();
  for (const auto& [key, n] : count)
    list.push_back({{"creator", key.first}, {"license", key.second}, {"objects", n}});
  return list.dump();
}

template <typename T, typename F>
std::vector<T> Column(size_t n, F&& get) {
  std::vector<T> out;
  out.reserve(n);
  for (size_t i = 0; i < n; ++i) out.push_back(get(i));
  return out;
}

void WriteTables(H5::H5File& f, const Dataset& d) {
  const hsize_t s = d.position.size(), n = d.node_position.size(), o = d.objects.size(),
                v = d.visibility.size();
  for (const char* g : {"states", "graph", "nodes", "objects", "visibility"}) h5::CreateGroup(f, g);

  std::vector<double> pos;
  for (const auto& p : d.position) pos.insert(pos.end(), {p.x(), p.y(), p.z()});
  h5::WriteArray(f, "states/position", {s, 3}, pos.data());
  h5::WriteArray(f, "states/heading", {s}, d.heading_deg.data());
  std::vector<int32_t> node(d.node.begin(), d.node.end());
  h5::WriteArray(f, "states/node", {s}, node.data());
  h5::WriteStrings(f, "states/name", d.name);
  h5::WriteArray(f, "states/has_view", {s}, d.has_view.data());
  std::vector<int32_t> next;
  for (const auto& t : d.next) next.insert(next.end(), t.begin(), t.end());
  h5::WriteArray(f, "graph/next", {s, hsize_t(kNumMoves)}, next.data());

  std::vector<double> npos;
  for (const auto& p : d.node_position) npos.insert(npos.end(), {p.x(), p.y()});
  h5::WriteArray(f, "nodes/position", {n, 2}, npos.data());
  if (!d.node_lattice.empty()) {
    std::vector<int32_t> ij;
    for (const auto& l : d.node_lattice) ij.insert(ij.end(), {l[0], l[1]});
    h5::WriteArray(f, "nodes/lattice", {n, 2}, ij.data());
  }

  auto& obj = d.objects;
  auto id = Column<int32_t>(o, [&](size_t i) { return obj[i].id; });
  h5::WriteArray(f, "objects/id", {o}, id.data());
  h5::WriteStrings(f, "objects/category", Column<std::string>(o, [&](size_t i) { return obj[i].category; }));
  h5::WriteStrings(f, "objects/name", Column<std::string>(o, [&](size_t i) { return obj[i].name; }));
  h5::WriteStrings(f, "objects/catalog_id", Column<std::string>(o, [&](size_t i) { return obj[i].catalog_id; }));
  h5::WriteStrings(f, "objects/creator", Column<std::string>(o, [&](size_t i) { return obj[i].creator; }));
  h5::WriteStrings(f, "objects/license", Column<std::string>(o, [&](size_t i) { return obj[i].license; }));
  std::vector<double> opos, osize;
  for (const auto& x : obj) {
    opos.insert(opos.end(), {x.position.x(), x.position.y(), x.position.z()});
    osize.insert(osize.end(), {x.size.x(), x.size.y(), x.size.z()});
  }
  h5::WriteArray(f, "objects/position", {o, 3}, opos.data());
  h5::WriteArray(f, "objects/size", {o, 3}, osize.data());
  auto yaw = Column<double>(o, [&](size_t i) { return obj[i].yaw_deg; });
  h5::WriteArray(f, "objects/yaw_deg", {o}, yaw.data());

  auto& vis = d.visibility;
  auto vstate = Column<int32_t>(v, [&](size_t i) { return vis[i].state; });
  auto vobject = Column<int32_t>(v, [&](size_t i) { return vis[i].object; });
  auto vfraction = Column<float>(v, [&](size_t i) { return vis[i].fraction; });
  auto vdepth = Column<float>(v, [&](size_t i) { return vis[i].mean_depth; });
  auto vtarget = Column<uint8_t>(v, [&](size_t i) { return uint8_t(vis[i].target_candidate); });
  std::vector<int32_t> vbox;
  for (const auto& r : vis) vbox.insert(vbox.end(), r.box.begin(), r.box.end());
  h5::WriteArray(f, "visibility/state", {v}, vstate.data(), v > 0 ? 4 : 0);
  h5::WriteArray(f, "visibility/object", {v}, vobject.data(), v > 0 ? 4 : 0);
  h5::WriteArray(f, "visibility/fraction", {v}, vfraction.data());
  h5::WriteArray(f, "visibility/box", {v, 4}, vbox.data());
  h5::WriteArray(f, "visibility/mean_depth", {v}, vdepth.data());
  h5::WriteArray(f, "visibility/target_candidate", {v}, vtarget.data());

  h5::SetAttribute(f, "format", std::string(kDatasetFormat));
  h5::SetAttribute(f, "format_version", int64_t(kDatasetFormatVersion));
  h5::SetAttribute(f, "scene", d.scene);
  h5::SetAttribute(f, "scene_hash", d.scene_hash);
  h5::SetAttribute(f, "software_version", d.software_version);
  h5::SetAttribute(f, "source", d.source);
  h5::SetAttribute(f, "views", int64_t(d.grid.views));
  h5::SetAttribute(f, "cell", d.grid.cell);
  h5::SetAttribute(f, "fov_deg", d.grid.fov_deg);
  h5::SetAttribute(f, "camera_height", d.grid.camera_height);
  h5::SetAttribute(f, "agent_radius", d.grid.agent_radius);
  h5::SetAttribute(f, "agent_height", d.grid.agent_height);
  h5::SetAttribute(f, "step_height", d.grid.step_height);
  h5::SetAttribute(f, "width", int64_t(d.width));
  h5::SetAttribute(f, "height", int64_t(d.height));
  h5::SetAttribute(f, "size", int64_t(d.width));
  h5::SetAttribute(f, "modalities", d.modalities.ToString());
  h5::SetAttribute(f, "actions", std::string(kActions));
  h5::SetAttribute(f, "semantic_labels", std::string("object id >= 0; -1 walls, floors and structure; -2 no geometry"));
  h5::SetAttribute(f, "depth_units", std::string("m, planar (along the camera axis); 0 = no return"));
  h5::SetAttribute(f, "target_min_fraction", d.target_rule.min_fraction);
  h5::SetAttribute(f, "target_max_distance", d.target_rule.max_distance);
  h5::SetAttribute(f, "lattice_origin", std::vector<double>{d.lattice_origin.x(), d.lattice_origin.y()});
  h5::SetAttribute(f, "licenses", LicenceSummary(d.objects));
}

Dataset ReadTables(const h5::Reader& r) {
  const std::string& where = r.where();
  MJNAV_CHECK(r.HasAttribute("format") && r.StringAttribute("format") == kDatasetFormat,
              where << ": attribute 'format' is not '" << kDatasetFormat
                    << "' (not an mjnav dataset; THOR-h5 and other exports are not read back)");
  int version = r.IntAttribute("format_version", 0, 1000000);
  MJNAV_CHECK(version == kDatasetFormatVersion,
              where << ": attribute 'format_version': " << version << " (this mjnav reads "
                    << kDatasetFormatVersion << ")");
  Dataset d;
  d.scene = r.StringAttribute("scene");
  d.scene_hash = r.StringAttribute("scene_hash");
  d.software_version = r.StringAttribute("software_version");
  d.source = r.StringAttribute("source");
  d.grid.views = r.IntAttribute("views", 1, 360);
  d.grid.cell = r.NumberAttribute("cell");
  d.grid.fov_deg = r.NumberAttribute("fov_deg");
  d.grid.camera_height = r.NumberAttribute("camera_height");
  d.grid.agent_radius = r.NumberAttribute("agent_radius");
  d.grid.agent_height = r.NumberAttribute("agent_height");
  d.grid.step_height = r.NumberAttribute("step_height");
  d.width = r.IntAttribute("width", 0, kMaxImageSide);
  d.height = r.IntAttribute("height", 0, kMaxImageSide);
  std::string modalities = r.StringAttribute("modalities");
  d.modalities = modalities.empty() ? Modalities{false, false, false}
                                    : Modalities::Parse(modalities, where + ": attribute 'modalities'");
  d.target_rule.min_fraction = r.NumberAttribute("target_min_fraction");
  d.target_rule.max_distance = r.NumberAttribute("target_max_distance");
  std::vector<double> origin = r.NumbersAttribute("lattice_origin");
  MJNAV_CHECK(origin.size() == 2, where << ": attribute 'lattice_origin' is not 2 numbers");
  d.lattice_origin = {origin[0], origin[1]};

  const hsize_t s = r.Length("states/position");
  auto pos = r.Array<double>("states/position", {s, 3});
  for (hsize_t i = 0; i < s; ++i) d.position.emplace_back(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]);
  d.heading_deg = r.Array<double>("states/heading", {s});
  auto node = r.Array<int32_t>("states/node", {s});
  d.node.assign(node.begin(), node.end());
  d.name = r.Strings("states/name", s);
  d.has_view = r.Array<uint8_t>("states/has_view", {s});
  auto next = r.Array<int32_t>("graph/next", {s, hsize_t(kNumMoves)});
  for (hsize_t i = 0; i < s; ++i) {
    std::array<int, kNumMoves> t;
    for (int a = 0; a < kNumMoves; ++a) t[a] = next[i * kNumMoves + a];
    d.next.push_back(t);
  }

  const hsize_t n = r.Length("nodes/position");
  auto npos = r.Array<double>("nodes/position", {n, 2});
  for (hsize_t i = 0; i < n; ++i) d.node_position.emplace_back(npos[2 * i], npos[2 * i + 1]);
  if (r.Has("nodes/lattice")) {
    auto ij = r.Array<int32_t>("nodes/lattice", {n, 2});
    for (hsize_t i = 0; i < n; ++i) d.node_lattice.push_back({ij[2 * i], ij[2 * i + 1]});
  }

  const hsize_t o = r.Length("objects/id");
  auto id = r.Array<int32_t>("objects/id", {o});
  auto category = r.Strings("objects/category", o);
  auto name = r.Strings("objects/name", o);
  auto catalog_id = r.Strings("objects/catalog_id", o);
  auto creator = r.Strings("objects/creator", o);
  auto license = r.Strings("objects/license", o);
  auto opos = r.Array<double>("objects/position", {o, 3});
  auto osize = r.Array<double>("objects/size", {o, 3});
  auto yaw = r.Array<double>("objects/yaw_deg", {o});
  for (hsize_t i = 0; i < o; ++i) {
    ObjectRecord x;
    x.id = id[i];
    x.category = category[i];
    x.name = name[i];
    x.catalog_id = catalog_id[i];
    x.creator = creator[i];
    x.license = license[i];
    x.position = {opos[3 * i], opos[3 * i + 1], opos[3 * i + 2]};
    x.size = {osize[3 * i], osize[3 * i + 1], osize[3 * i + 2]};
    x.yaw_deg = yaw[i];
    d.objects.push_back(x);
  }

  const hsize_t v = r.Length("visibility/state");
  auto vstate = r.Array<int32_t>("visibility/state", {v});
  auto vobject = r.Array<int32_t>("visibility/object", {v});
  auto vfraction = r.Array<float>("visibility/fraction", {v});
  auto vbox = r.Array<int32_t>("visibility/box", {v, 4});
  auto vdepth = r.Array<float>("visibility/mean_depth", {v});
  auto vtarget = r.Array<uint8_t>("visibility/target_candidate", {v});
  for (hsize_t i = 0; i < v; ++i) {
    VisibilityRecord x;
    x.state = vstate[i];
    x.object = vobject[i];
    x.fraction = vfraction[i];
    x.box = {vbox[4 * i], vbox[4 * i + 1], vbox[4 * i + 2], vbox[4 * i + 3]};
    x.mean_depth = vdepth[i];
    x.target_candidate = vtarget[i] != 0;
    d.visibility.push_back(x);
  }

  const int sn = int(s);
  auto check_views = [&](const char* name, int channels) {
    std::vector<hsize_t> shape = r.Shape(name);
    std::vector<hsize_t> expected = ViewShape(sn, d.width, d.height, channels);
    MJNAV_CHECK(shape == expected, where << ": dataset '" << name << "' has the wrong shape for "
                                         << sn << " states of " << d.width << "x" << d.height);
  };
  if (d.modalities.rgb) check_views("views/rgb", 3);
  if (d.modalities.depth) check_views("views/depth", 1);
  if (d.modalities.semantic) check_views("views/semantic", 1);
  d.Validate(where);
  return d;
}

}  // namespace

struct DatasetWriter::File {
  StagingFile staging;  // removed after h5 is closed or abandoned
  h5::FileWriter h5;
  int states, width, height;
  Modalities modalities;
  H5::DataSet *rgb = nullptr, *depth = nullptr, *semantic = nullptr;  // held by h5
  explicit File(const fs::path& path) : staging(path), h5(staging.path(), path.string()) {}
};

DatasetWriter::DatasetWriter(const fs::path& path, int num_states, int width, int height,
                             const Modalities& modalities, int compression)
    : file_(std::make_unique<File>(path)) {
  File& f = *file_;
  f.states = num_states;
  f.width = width;
  f.height = height;
  f.modalities = modalities;
  f.h5.Guard([&] {
    h5::CreateGroup(f.h5.file(), "views");
    auto row_array = [&](auto type, const char* name, int channels) {
      using T = decltype(type);
      return &f.h5.Hold(h5::CreateRowArray<T>(f.h5.file(), name, ViewShape(num_states, width, height, channels),
                                              compression));
    };
    if (modalities.rgb) f.rgb = row_array(uint8_t{}, "views/rgb", 3);
    if (modalities.depth) f.depth = row_array(float{}, "views/depth", 1);
    if (modalities.semantic) f.semantic = row_array(int32_t{}, "views/semantic", 1);
  });
}

DatasetWriter::~DatasetWriter() = default;

void DatasetWriter::WriteViews(int begin, const Views& views) {
  File& f = *file_;
  MJNAV_CHECK(views.width == f.width && views.height == f.height && begin >= 0 &&
                  begin + views.count <= f.states,
              f.staging.final_path().string() << ": views do not fit the dataset being written");
  f.h5.Guard([&] {
    if (f.rgb) h5::WriteRows(*f.rgb, begin, views.count, views.rgb.data());
    if (f.depth) h5::WriteRows(*f.depth, begin, views.count, views.depth.data());
    if (f.semantic) h5::WriteRows(*f.semantic, begin, views.count, views.semantic.data());
  });
}

void DatasetWriter::Commit(const Dataset& data) {
  File& f = *file_;
  data.Validate(f.staging.final_path().string());
  MJNAV_CHECK(data.num_states() == f.states && data.width == f.width && data.height == f.height &&
                  data.modalities == f.modalities,
              f.staging.final_path().string() << ": tables do not match the views written");
  f.h5.Guard([&] { WriteTables(f.h5.file(), data); });
  f.h5.Close();
  f.staging.Commit();
}

void WriteDatasetFile(const fs::path& path, const Dataset& data, int compression) {
  DatasetWriter writer(path, data.num_states(), data.width, data.height, data.modalities,
                       compression);
  if (data.views.count > 0) writer.WriteViews(0, data.views);
  writer.Commit(data);
}

struct DatasetReader::File {
  h5::Reader reader;
  explicit File(const fs::path& path) : reader(path) {}
};

DatasetReader::DatasetReader(const fs::path& path) : file_(std::make_unique<File>(path)) {
  meta_ = ReadTables(file_->reader);
}

DatasetReader::~DatasetReader() = default;

Views DatasetReader::ReadViews(int begin, int count) const {
  MJNAV_CHECK(begin >= 0 && count >= 0 && begin + count <= meta_.num_states(),
              file_->reader.where() << ": views " << begin << ".." << begin + count
                                    << " out of range (" << meta_.num_states() << " states)");
  Views v;
  v.count = count;
  v.width = meta_.width;
  v.height = meta_.height;
  const h5::Reader& r = file_->reader;
  if (meta_.modalities.rgb) v.rgb = r.Rows<uint8_t>("views/rgb", begin, count);
  if (meta_.modalities.depth) v.depth = r.Rows<float>("views/depth", begin, count);
  if (meta_.modalities.semantic) v.semantic = r.Rows<int32_t>("views/semantic", begin, count);
  return v;
}

Dataset ReadDataset(const fs::path& path, bool with_views) {
  DatasetReader reader(path);
  Dataset d = reader.meta();
  if (with_views && (d.modalities.rgb || d.modalities.depth || d.modalities.semantic))
    d.views = reader.ReadViews(0, d.num_states());
  return d;
}

}  // namespace mjnav::dataset
