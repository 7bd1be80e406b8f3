// The one copy of the exception handling around a formats/ entry point that works through
// HDF5 (read_field, write_field, file_sizes): HDF5's own error printing silenced, and any
// exception turned into the entry point's one-line error instead of crossing the library
// boundary (docs/architecture.md, "Result<T> instead of exceptions").
#pragma once

#include <exception>
#include <new>
#include <string>

#include "csef/runtime/result.hpp"
#include "hdf5_handle.hpp"

namespace csef::formats::detail {

/// Runs `body` (a callable returning a Result) with HDF5's error printing off
/// (ErrorSilencer). Returns body's result, or, when it throws, an error naming `path`:
/// "<path>: out of memory while <doing>" for std::bad_alloc, "<path>: <what()>" for another
/// std::exception, "<path>: unexpected error while <doing>" for anything else. `doing` is the
/// activity, e.g. "reading" or "writing".
template <class Body>
auto hdf5_guarded(const std::string& path, const char* doing, Body&& body) -> decltype(body()) {
  try {
    ErrorSilencer silence;
    return body();
  } catch (const std::bad_alloc&) {
    return make_error(path + ": out of memory while " + doing);
  } catch (const std::exception& e) {
    return make_error(path + ": " + e.what());
  } catch (...) {
    return make_error(path + ": unexpected error while " + doing);
  }
}

}  // namespace csef::formats::detail
