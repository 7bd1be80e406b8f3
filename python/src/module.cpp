// The extension module csef._csef; the package python/csef re-exports it (docs/python.md).
#include "bindings.hpp"
#include "csef/runtime/version.hpp"

PYBIND11_MODULE(_csef, m) {
  namespace py = pybind11;
  using namespace csef::python;
  m.doc() = "csef: baked configuration-space ergonomic fields (load, sample, bake), RULA, planners";
  static py::exception<LibraryError> error(m, "Error", PyExc_RuntimeError);
  error.doc() = "A csef library error; the message is the one line the csef tool prints.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const LibraryError& e) {
      error(e.what());
    }
  });
  m.attr("__version__") = csef::kVersion;
  bind_field(m);
  bind_bake(m);
  bind_rula(m);
  bind_planner(m);
  bind_study(m);
}
