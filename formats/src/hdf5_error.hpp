// Turning HDF5's error stack into one line of text.
#pragma once

#include <string>

#include "csef/runtime/result.hpp"

namespace csef::formats::detail {

/// The current thread's HDF5 error stack as one short line: the innermost (most specific)
/// description, e.g. "truncated file: eof = 2048, sblock->base_addr = 0, stored_eof = 9000".
/// Empty when the stack is empty. Clears the stack.
std::string hdf5_error_detail();

/// `what` plus ": " + hdf5_error_detail() when HDF5 recorded an error.
Error hdf5_error(const std::string& what);

}  // namespace csef::formats::detail
