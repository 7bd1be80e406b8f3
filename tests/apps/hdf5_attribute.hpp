// Reading back what the commands write into HDF5, with raw HDF5 calls (independent of the
// writers): a string or double attribute of an object in a file.
#pragma once

#include <string>

#include <hdf5.h>
#include <hdf5_hl.h>

namespace csef::test {

/// The string attribute `name` of `object` ("/" for the root) in the HDF5 file `path`;
/// "<missing>" when the file, the object or the attribute is not there.
inline std::string hdf5_string_attribute(const std::string& path, const char* object,
                                         const char* name) {
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return "<missing>";
  char text[256] = {};
  const bool ok = H5Aexists_by_name(f, object, name, H5P_DEFAULT) > 0 &&
                  H5LTget_attribute_string(f, object, name, text) >= 0;
  H5Fclose(f);
  return ok ? std::string(text) : "<missing>";
}

/// The double attribute `name` of `object` in the HDF5 file `path`; false when it is not there.
inline bool hdf5_double_attribute(const std::string& path, const char* object, const char* name,
                                  double& value) {
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) return false;
  const bool ok = H5Aexists_by_name(f, object, name, H5P_DEFAULT) > 0 &&
                  H5LTget_attribute_double(f, object, name, &value) >= 0;
  H5Fclose(f);
  return ok;
}

}  // namespace csef::test
