// The pieces of the csef Python module (module.cpp assembles them), and the one error
// rule every binding follows: a library Result error becomes csef.Error with the library's
// one-line message unchanged; a bad argument becomes ValueError (shape, value, closed
// field) or TypeError (dtype), also one line naming the argument.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <stdexcept>
#include <string>

#include "csef/runtime/result.hpp"

namespace csef::python {
namespace py = pybind11;

/// Raised as csef.Error (a RuntimeError) by the translator module.cpp registers.
struct LibraryError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The value of `r`, or LibraryError with its message.
template <class T>
T take(Result<T> r) {
  if (!r) throw LibraryError(r.error());
  return std::move(r).value();
}
/// Nothing, or LibraryError with the message of `r`.
inline void check(const Result<void>& r) {
  if (!r) throw LibraryError(r.error());
}

void bind_field(py::module_& m);
void bind_bake(py::module_& m);
void bind_rula(py::module_& m);
void bind_planner(py::module_& m);
void bind_study(py::module_& m);
void bind_assess(py::module_& m);

}  // namespace csef::python
