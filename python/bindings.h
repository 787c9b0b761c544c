// Shared helpers of the Python module: core errors become kosei.Error (a ValueError) carrying
// the core's own "FILE:LINE: message", so a bad file never crashes the interpreter.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <stdexcept>
#include <string>
#include <utility>

#include "core/base/result.h"

namespace kosei::python {

// Raised as kosei.Error in Python (registered by the module).
struct KoseiError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

[[noreturn]] inline void throw_error(const std::string& message) {
  throw KoseiError(message);
}

inline void check(const Status& s) {
  if (!s) throw_error(s.error().what());
}

template <typename T>
T value(Result<T>&& r) {
  if (!r) throw_error(r.error().what());
  return std::move(r.value());
}

// "(2, 3)" for an array of that shape.
inline std::string shape_text(const pybind11::array& a) {
  std::string out = "(";
  for (pybind11::ssize_t d = 0; d < a.ndim(); ++d)
    out += (d > 0 ? ", " : "") + std::to_string(a.shape(d));
  return out + (a.ndim() == 1 ? ",)" : ")");
}

// `a`, no longer writeable from Python: the views of kosei's arrays are read-only, so that a
// Motion or an Analysis cannot be changed behind the core's invariants.
inline pybind11::array read_only(pybind11::array a) {
  a.attr("setflags")(pybind11::arg("write") = false);
  return a;
}

void bind_motion(pybind11::module_& m);
void bind_analysis(pybind11::module_& m);
void bind_synthesis(pybind11::module_& m);

}  // namespace kosei::python
