// Opening a file for reading, with the "what is wrong with it" diagnosis users need.
#pragma once

#include <filesystem>
#include <string>

#include "csef/runtime/result.hpp"
#include "hdf5_handle.hpp"

namespace csef::formats::detail {

/// Opens `path` read-only. Errors, each "<path>: <what>": no such file, is a directory, not
/// an HDF5 file, truncated file, or HDF5's own reason for refusing to open it. Call with an
/// ErrorSilencer alive.
Result<FileHandle> open_for_read(const std::string& path);

/// "is a FIFO, not a regular file" and the like, for a file type that is not regular.
std::string not_regular_phrase(std::filesystem::file_type type);

}  // namespace csef::formats::detail
