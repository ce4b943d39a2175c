// mjnav.Dataset: one scene's dataset file (dataset/native_format.h) for Python. The arrays are
// NumPy views of the C++ dataset (no copy), read-only, kept alive by the Dataset object.

#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "dataset/dataset.h"
#include "dataset/native_format.h"
#include "python/bindings.h"

namespace py = pybind11;

namespace mjnav::python {
namespace {

/// A read-only array over `data` with `shape` and byte `strides`, owned by `owner`.
template <typename T>
py::array View(const T* data, std::vector<py::ssize_t> shape, std::vector<py::ssize_t> strides, py::handle owner) {
  py::array a(py::dtype::of<T>(), std::move(shape), std::move(strides), data, owner);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

/// C-contiguous strides of `shape` for elements of `item` bytes.
std::vector<py::ssize_t> Contiguous(const std::vector<py::ssize_t>& shape, py::ssize_t item) {
  std::vector<py::ssize_t> s(shape.size());
  py::ssize_t step = item;
  for (size_t i = shape.size(); i-- > 0;) {
    s[i] = step;
    step *= shape[i];
  }
  return s;
}

template <typename T>
py::object Images(const std::vector<T>& v, std::vector<py::ssize_t> shape, py::handle owner) {
  if (v.empty()) return py::none();
  std::vector<py::ssize_t> strides = Contiguous(shape, py::ssize_t(sizeof(T)));
  return View(v.data(), std::move(shape), std::move(strides), owner);
}

}  // namespace

void BindDataset(py::module_& m) {
  using dataset::Dataset;
  py::class_<Dataset>(m, "Dataset", R"doc(
A scene's dataset file (.h5, as `mjnav render` writes it): the states of the navigation grid
(state = node * K + heading), their transitions, the objects and what each view sees, and the
views as read-only NumPy arrays (rgb [S, H, W, 3] uint8, depth [S, H, W] float32 metres with 0 =
no return, semantic [S, H, W] int32 object ids; None when the file has none).

Dataset(path, views=True): views=False reads the metadata only. A missing, foreign or truncated
file raises mjnav.Error with the message `mjnav` prints.)doc")
      .def(py::init([](const std::string& path, bool views) {
             py::gil_scoped_release unlocked;
             return dataset::ReadDataset(path, views);
           }),
           py::arg("path"), py::arg("views") = true)
      .def_readonly("scene", &Dataset::scene)
      .def_readonly("scene_hash", &Dataset::scene_hash)
      .def_readonly("source", &Dataset::source, "\"render\" or \"avd\"")
      .def_readonly("software_version", &Dataset::software_version)
      .def_property_readonly("num_states", &Dataset::num_states)
      .def_property_readonly("num_nodes", &Dataset::num_nodes)
      .def_property_readonly("views_per_node", [](const Dataset& d) { return d.grid.views; }, "K: headings per node")
      .def_property_readonly("cell", [](const Dataset& d) { return d.grid.cell; }, "lattice pitch, m")
      .def_property_readonly("camera_height", [](const Dataset& d) { return d.grid.camera_height; })
      .def_property_readonly("fov_deg", [](const Dataset& d) { return d.grid.fov_deg; })
      .def_readonly("width", &Dataset::width)
      .def_readonly("height", &Dataset::height)
      .def_property_readonly("modalities",
                             [](const Dataset& d) {  // "rgb,depth,semantic" as a list
                               const std::string names = d.modalities.ToString();
                               return names.empty() ? py::list() : py::list(py::str(names).attr("split")(","));
                             })
      .def_property_readonly("positions",
                             [](py::object self) {
                               const Dataset& d = self.cast<const Dataset&>();
                               return View(d.position.empty() ? nullptr : d.position[0].data(),
                                           {py::ssize_t(d.num_states()), 3},
                                           {py::ssize_t(sizeof(Eigen::Vector3d)), py::ssize_t(sizeof(double))}, self);
                             },
                             "[S, 3] camera positions, m")
      .def_property_readonly("headings",
                             [](py::object self) {
                               const Dataset& d = self.cast<const Dataset&>();
                               return View(d.heading_deg.data(), {py::ssize_t(d.num_states())},
                                           {py::ssize_t(sizeof(double))}, self);
                             },
                             "[S] azimuth in degrees, 0 = +x, counter-clockwise")
      .def_property_readonly("nodes",
                             [](py::object self) {
                               const Dataset& d = self.cast<const Dataset&>();
                               return View(d.node.data(), {py::ssize_t(d.num_states())}, {py::ssize_t(sizeof(int))},
                                           self);
                             },
                             "[S] the node of each state")
      .def_property_readonly("next",
                             [](py::object self) {
                               const Dataset& d = self.cast<const Dataset&>();
                               return View(d.next.empty() ? nullptr : d.next[0].data(),
                                           {py::ssize_t(d.num_states()), py::ssize_t(kNumMoves)},
                                           {py::ssize_t(sizeof(d.next[0])), py::ssize_t(sizeof(int))}, self);
                             },
                             "[S, 6] the state each motion action (actions 0..5) leads to; -1: it collides")
      .def_property_readonly("has_view",
                             [](py::object self) {
                               const Dataset& d = self.cast<const Dataset&>();
                               return View(d.has_view.data(), {py::ssize_t(d.has_view.size())}, {1}, self);
                             },
                             "[S] uint8, 1 where the state has views")
      .def_property_readonly("node_positions",
                             [](py::object self) {
                               const Dataset& d = self.cast<const Dataset&>();
                               return View(d.node_position.empty() ? nullptr : d.node_position[0].data(),
                                           {py::ssize_t(d.num_nodes()), 2},
                                           {py::ssize_t(sizeof(Eigen::Vector2d)), py::ssize_t(sizeof(double))}, self);
                             },
                             "[N, 2] floor positions of the nodes, m")
      .def_readonly("names", &Dataset::name, "each state's name")
      .def_property_readonly("rgb",
                             [](py::object self) {
                               const Dataset& d = self.cast<const Dataset&>();
                               const auto& v = d.views;
                               return Images(v.rgb, {v.count, v.height, v.width, 3}, self);
                             })
      .def_property_readonly("depth",
                             [](py::object self) {
                               const Dataset& d = self.cast<const Dataset&>();
                               const auto& v = d.views;
                               return Images(v.depth, {v.count, v.height, v.width}, self);
                             })
      .def_property_readonly("semantic",
                             [](py::object self) {
                               const Dataset& d = self.cast<const Dataset&>();
                               const auto& v = d.views;
                               return Images(v.semantic, {v.count, v.height, v.width}, self);
                             })
      .def_property_readonly("objects",
                             [](const Dataset& d) {
                               py::list out;
                               for (const auto& o : d.objects)
                                 out.append(py::dict(
                                     py::arg("id") = o.id, py::arg("category") = o.category, py::arg("name") = o.name,
                                     py::arg("position") = std::vector<double>{o.position.x(), o.position.y(), o.position.z()},
                                     py::arg("yaw_deg") = o.yaw_deg,
                                     py::arg("size") = std::vector<double>{o.size.x(), o.size.y(), o.size.z()},
                                     py::arg("catalog_id") = o.catalog_id, py::arg("creator") = o.creator,
                                     py::arg("license") = o.license));
                               return out;
                             },
                             "a dict per object: id, category, name, position, yaw_deg, size, catalog_id, creator, license")
      .def_property_readonly("visibility",
                             [](const Dataset& d) {
                               const py::ssize_t n = py::ssize_t(d.visibility.size());
                               py::array_t<int32_t> state(n), object(n), box(std::vector<py::ssize_t>{n, 4});
                               py::array_t<float> fraction(n), mean_depth(n);
                               py::array_t<bool> candidate(n);
                               for (py::ssize_t i = 0; i < n; ++i) {
                                 const auto& r = d.visibility[size_t(i)];
                                 state.mutable_at(i) = r.state;
                                 object.mutable_at(i) = r.object;
                                 for (py::ssize_t k = 0; k < 4; ++k) box.mutable_at(i, k) = r.box[size_t(k)];
                                 fraction.mutable_at(i) = r.fraction;
                                 mean_depth.mutable_at(i) = r.mean_depth;
                                 candidate.mutable_at(i) = r.target_candidate;
                               }
                               return py::dict(py::arg("state") = state, py::arg("object") = object,
                                               py::arg("fraction") = fraction, py::arg("box") = box,
                                               py::arg("mean_depth") = mean_depth,
                                               py::arg("target_candidate") = candidate);
                             },
                             "how much of each object each view sees: a dict of equal-length arrays (state, object, "
                             "fraction of the image, box [xmin, ymin, xmax, ymax], mean_depth, target_candidate)")
      .def("category_views", &dataset::CategoryViews, py::arg("category"),
           "the target-view candidates of objects of `category`, sorted")
      .def("__repr__", [](const Dataset& d) {
        return "<mjnav.Dataset " + d.scene + ": " + std::to_string(d.num_states()) + " states, " +
               std::to_string(d.num_nodes()) + " nodes, K=" + std::to_string(d.grid.views) + ", " +
               std::to_string(d.width) + "x" + std::to_string(d.height) + ">";
      });
}

}  // namespace mjnav::python
