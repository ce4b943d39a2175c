// mjnav's errors as Python exceptions: the same one-line message the CLI prints after
// "mjnav: error: " (std::bad_alloc is pybind11's MemoryError).

#include "core/error.h"
#include "python/bindings.h"

namespace mjnav::python {

void BindErrors(pybind11::module_& m) { pybind11::register_exception<Error>(m, "Error", PyExc_RuntimeError); }

}  // namespace mjnav::python
