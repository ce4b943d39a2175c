#pragma once
// The pieces of the `mjnav` Python extension (pybind11), one file each: errors, datasets,
// splits, the bench, the environments. The module itself is python/mjnav_module.cpp; the package around it python/mjnav/.

#include <pybind11/pybind11.h>

namespace mjnav::python {

/// mjnav.Error (a RuntimeError) for mjnav's one-line errors.
void BindErrors(pybind11::module_& m);
/// mjnav.Dataset: a scene's dataset file, its graph and its views as NumPy arrays.
void BindDataset(pybind11::module_& m);
/// mjnav.Split: a split.json, its scenes and target views.
void BindSplit(pybind11::module_& m);
/// mjnav.bench: Python policies scored by `mjnav bench`'s harness, into its results folder.
void BindBench(pybind11::module_& m);
/// The C++ core of mjnav.VectorEnv and mjnav.Env: a suite's episodes stepped in C++.
void BindEnv(pybind11::module_& m);

}  // namespace mjnav::python
