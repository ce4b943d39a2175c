// mjnav.Split: a split.json (benchmark/split.h) for Python.

#include <pybind11/stl.h>

#include "benchmark/split.h"
#include "python/bindings.h"

namespace py = pybind11;

namespace mjnav::python {

void BindSplit(py::module_& m) {
  using benchmark::Split;
  using benchmark::TargetView;
  py::class_<TargetView>(m, "TargetView", "a target view of a training scene: its state, object and category")
      .def_readonly("state", &TargetView::state)
      .def_readonly("object", &TargetView::object)
      .def_readonly("category", &TargetView::category)
      .def_readonly("name", &TargetView::name, "the state's name in the dataset")
      .def("__repr__", [](const TargetView& t) {
        return "<mjnav.TargetView state " + std::to_string(t.state) + ", " + t.category + " " +
               std::to_string(t.object) + ">";
      });
  py::class_<Split>(m, "Split", R"doc(
A split file (split.json, as `mjnav split make` writes it): the training and test scenes, the
training scenes' target views, and each scene's dataset hash. Split(path) raises mjnav.Error
naming the file and the field when it is not one.)doc")
      .def(py::init([](const std::string& path) { return benchmark::ReadSplit(path); }), py::arg("path"))
      .def_readonly("seed", &Split::seed)
      .def_readonly("train", &Split::train)
      .def_readonly("test", &Split::test)
      .def_readonly("targets", &Split::targets, "per training scene, its target views")
      .def_readonly("scene_hash", &Split::scene_hash)
      .def("__repr__", [](const Split& s) {
        return "<mjnav.Split " + std::to_string(s.train.size()) + " training scenes, " + std::to_string(s.test.size()) +
               " test scenes>";
      });
}

}  // namespace mjnav::python
