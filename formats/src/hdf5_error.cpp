// HDF5 keeps a stack of errors from the API call down to the function that detected the
// fault. The innermost entry names the actual cause ("truncated file", "addr overflow"), the
// outer ones mostly repeat "unable to open file"; one line with the cause is what a user of
// `csef inspect` can act on.
#include "hdf5_error.hpp"

#include "csef/formats/hdf5_io.hpp"

#include <hdf5.h>

namespace csef::formats::detail {
namespace {

herr_t take_innermost(unsigned n, const H5E_error2_t* err, void* out) {
  // Walking upward, entry 0 is the innermost one.
  if (n == 0 && err != nullptr && err->desc != nullptr) {
    *static_cast<std::string*>(out) = err->desc;
  }
  return 0;
}

// The POSIX drivers report e.g. "file write failed: time = ..., filename = '...', file
// descriptor = 3, errno = 27, error message = 'File too large', buf = 0x..., ...": keep the
// operation and the system's reason, drop the pointers and offsets.
std::string shorten_io_error(const std::string& line) {
  static const std::string kKey = "error message = '";
  const std::size_t key = line.find(kKey);
  const std::size_t colon = line.find(':');
  if (key == std::string::npos || colon == std::string::npos || colon > key) return line;
  const std::size_t begin = key + kKey.size();
  const std::size_t end = line.find('\'', begin);
  if (end == std::string::npos) return line;
  return line.substr(0, colon) + ": " + line.substr(begin, end - begin);
}

}  // namespace

std::string hdf5_error_detail() {
  std::string detail;
  // H5Eget_current_stack copies the stack and clears it, so walking does not disturb it.
  const hid_t stack = H5Eget_current_stack();
  if (stack < 0) return detail;
  H5Ewalk2(stack, H5E_WALK_UPWARD, take_innermost, &detail);
  H5Eclose_stack(stack);
  // Some descriptions embed ctime() output and so a newline; errors are one line.
  std::string line;
  for (char c : detail) {
    const bool space = c == '\n' || c == '\r' || c == '\t' || c == ' ';
    if (space && (line.empty() || line.back() == ' ')) continue;
    line.push_back(space ? ' ' : c);
  }
  while (!line.empty() && line.back() == ' ') line.pop_back();
  return shorten_io_error(line);
}

Error hdf5_error(const std::string& what) {
  const std::string detail = hdf5_error_detail();
  return make_error(detail.empty() ? what : what + " (HDF5: " + detail + ")");
}

}  // namespace csef::formats::detail

namespace csef::formats {

bool skip_hdf5_shutdown_at_exit() noexcept { return H5dont_atexit() >= 0; }

}  // namespace csef::formats
