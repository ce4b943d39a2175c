// The `mjnav._mjnav` extension: mjnav's libraries for Python (docs/PYTHON.md).

#include "python/bindings.h"

PYBIND11_MODULE(_mjnav, m) {
  m.doc() = "mjnav: headless target-driven visual navigation (datasets, splits, the bench; docs/PYTHON.md)";
  m.attr("__version__") = MJNAV_VERSION;
  mjnav::python::BindErrors(m);
  mjnav::python::BindDataset(m);
  mjnav::python::BindSplit(m);
  mjnav::python::BindBench(m);
  mjnav::python::BindEnv(m);
}
