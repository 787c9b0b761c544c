// The Python module `kosei`: the core's loading, analysis and saving with numpy arrays in and
// out. Build it with the project (KOSEI_BUILD_PYTHON) and import it from build/python.
#include <pybind11/pybind11.h>

#include "python/bindings.h"

PYBIND11_MODULE(kosei, m) {
  m.doc() =
      "kosei: separate what several dancers share from what makes each one individual "
      "(Nakazawa, Nakaoka, Ikeuchi), and blend those individualities.";
  pybind11::register_exception<kosei::python::KoseiError>(m, "Error", PyExc_ValueError);
  kosei::python::bind_motion(m);
  kosei::python::bind_analysis(m);
  kosei::python::bind_synthesis(m);
}
