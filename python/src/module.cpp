// The extension module csef._csef; the package python/csef re-exports it (docs/python.md).
#include "bindings.hpp"
#include "convert.hpp"
#include "csef/runtime/version.hpp"

PYBIND11_MODULE(_csef, m) {
  namespace py = pybind11;
  using namespace csef::python;
  m.doc() = "csef: baked configuration-space ergonomic fields (load, sample, bake), RULA, planners";
  static py::exception<LibraryError> error(m, "Error", PyExc_RuntimeError);
  error.doc() = "A csef library error; the message is the one line the csef tool prints.";
  // Every message that may hold a path, decoded as os.fsdecode does (to_text): pybind11's
  // own translation would decode it as strict UTF-8 and lose the whole line for a path that
  // is not UTF-8.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const LibraryError& e) {
      PyErr_SetObject(error.ptr(), to_text(e.what()).ptr());
    } catch (const py::value_error& e) {
      PyErr_SetObject(PyExc_ValueError, to_text(e.what()).ptr());
    } catch (const py::type_error& e) {
      PyErr_SetObject(PyExc_TypeError, to_text(e.what()).ptr());
    } catch (const py::key_error& e) {
      PyErr_SetObject(PyExc_KeyError, to_text(e.what()).ptr());
    }
  });
  m.attr("__version__") = csef::kVersion;
  bind_field(m);
  bind_bake(m);
  bind_rula(m);
  bind_planner(m);
  bind_study(m);
  bind_assess(m);
}
