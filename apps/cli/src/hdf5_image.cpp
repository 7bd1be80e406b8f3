#include "hdf5_image.hpp"

#include <hdf5_hl.h>

namespace csef::cli {

Result<std::string> build_hdf5_image(const std::function<bool(hid_t file)>& fill,
                                     const std::string& what) {
  H5E_auto2_t old_func = nullptr;
  void* old_data = nullptr;
  H5Eget_auto2(H5E_DEFAULT, &old_func, &old_data);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors become messages, not stderr dumps
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  bool ok = fapl >= 0 && H5Pset_fapl_core(fapl, 64 * 1024, 0) >= 0;
  // The name only identifies the in-memory file (no backing store: nothing is written there).
  const hid_t f = ok ? H5Fcreate(what.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl) : -1;
  if (fapl >= 0) H5Pclose(fapl);
  ok = ok && f >= 0 && fill(f);
  std::string image;
  if (ok && H5Fflush(f, H5F_SCOPE_GLOBAL) >= 0) {
    const ssize_t size = H5Fget_file_image(f, nullptr, 0);
    ok = size > 0;
    if (ok) {
      image.resize(static_cast<std::size_t>(size));
      ok = H5Fget_file_image(f, image.data(), image.size()) == size;
    }
  } else {
    ok = false;
  }
  if (f >= 0) ok = H5Fclose(f) >= 0 && ok;
  H5Eset_auto2(H5E_DEFAULT, old_func, old_data);
  if (!ok) return make_error(what + ": cannot build the HDF5 file");
  return image;
}

bool write_double_dataset(hid_t loc, const char* name, const double* data, hsize_t rows,
                          hsize_t cols, const char* units, const char* long_name) {
  const hsize_t dims[2] = {rows, cols};
  return H5LTmake_dataset_double(loc, name, cols == 1 ? 1 : 2, dims, data) >= 0 &&
         H5LTset_attribute_string(loc, name, "units", units) >= 0 &&
         H5LTset_attribute_string(loc, name, "long_name", long_name) >= 0;
}

}  // namespace csef::cli
