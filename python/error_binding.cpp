// mjnav's errors as Python exceptions: the same one-line message the CLI prints after
// "mjnav: error: ".

#include <new>

#include "core/error.h"
#include "python/bindings.h"

namespace mjnav::python {

void BindErrors(pybind11::module_& m) {
  static pybind11::exception<Error> error(m, "Error", PyExc_RuntimeError);
  pybind11::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Error& e) {
      error(e.what());
    }
  });
}

}  // namespace mjnav::python
