// The checks run from cheapest and most common to most specific, so the message names the
// first thing a user would have to fix: a typo in the path before a corrupt file.
#include "open_file.hpp"

#include <filesystem>
#include <system_error>

#include "hdf5_error.hpp"

namespace csef::formats::detail {

std::string not_regular_phrase(std::filesystem::file_type type) {
  namespace fs = std::filesystem;
  switch (type) {
    case fs::file_type::directory:
      return "is a directory, not a regular file";
    case fs::file_type::fifo:
      return "is a FIFO, not a regular file";
    case fs::file_type::character:
    case fs::file_type::block:
      return "is a device, not a regular file";
    case fs::file_type::socket:
      return "is a socket, not a regular file";
    default:
      return "is not a regular file";
  }
}

Result<FileHandle> open_for_read(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec && ec != std::errc::no_such_file_or_directory) {
    return make_error(path + ": cannot access: " + ec.message());  // e.g. permission denied
  }
  if (!fs::exists(st)) return make_error(path + ": no such file");
  if (fs::is_directory(st)) return make_error(path + ": is a directory, not a file");
  // A FIFO would block the reader forever and a device would feed it endless bytes.
  if (!fs::is_regular_file(st)) return make_error(path + ": " + not_regular_phrase(st.type()));

  // H5Fis_hdf5 looks for the superblock signature only, so it is cheap and tells a text or
  // NumPy file apart from a damaged HDF5 file.
  const htri_t is_hdf5 = H5Fis_hdf5(path.c_str());
  if (is_hdf5 < 0) {
    return hdf5_error(path + ": cannot read the file");
  }
  if (is_hdf5 == 0) return make_error(path + ": not an HDF5 file");

  // Strong close: closing the file closes whatever an error path may have left open in it.
  PlistHandle fapl(H5Pcreate(H5P_FILE_ACCESS));
  if (!fapl || H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_STRONG) < 0) {
    return hdf5_error(path + ": cannot create file access properties");
  }
  FileHandle f(H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.get()));
  if (!f) {
    const std::string detail = hdf5_error_detail();
    // HDF5 compares the end-of-file address recorded in the superblock with the real size.
    if (detail.find("truncated file") != std::string::npos) {
      return make_error(path + ": truncated file (HDF5: " + detail + ")");
    }
    return make_error(path + ": cannot open the HDF5 file" +
                      (detail.empty() ? std::string() : " (HDF5: " + detail + ")"));
  }
  return f;
}

}  // namespace csef::formats::detail
