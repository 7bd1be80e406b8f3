// file_sizes: what `csef inspect` prints, without reading any layer data.
#include <filesystem>
#include <system_error>

#include "csef/formats/hdf5_io.hpp"
#include "hdf5_error.hpp"
#include "hdf5_guard.hpp"
#include "hdf5_handle.hpp"
#include "open_file.hpp"
#include "schema_reader.hpp"

namespace csef::formats {

Result<FileSizes> file_sizes(const std::string& path) {
  return detail::hdf5_guarded(path, "reading", [&]() -> Result<FileSizes> {
    auto file = detail::open_for_read(path);
    if (!file) return make_error(file.error());
    auto header = detail::read_schema_header(file->get());
    if (!header) return make_error(path + ": " + header.error());

    FileSizes sizes;
    sizes.schema_version = header->version;
    std::error_code ec;
    sizes.file_bytes = std::filesystem::file_size(path, ec);
    if (ec) return make_error(path + ": cannot get the file size: " + ec.message());
    for (const std::string& name : header->layer_names) {
      const std::string what = "layer '" + name + "'";
      detail::DatasetHandle ds(H5Dopen2(file->get(), name.c_str(), H5P_DEFAULT));
      if (!ds) return detail::hdf5_error(path + ": " + what + " cannot be opened");
      detail::DataspaceHandle space(H5Dget_space(ds.get()));
      detail::DatatypeHandle type(H5Dget_type(ds.get()));
      const hssize_t points = space ? H5Sget_simple_extent_npoints(space.get()) : -1;
      const std::size_t bytes = type ? H5Tget_size(type.get()) : 0;
      if (points < 0 || bytes == 0) {
        return detail::hdf5_error(path + ": " + what + ": cannot read the shape");
      }
      sizes.raw_bytes += static_cast<std::uint64_t>(points) * bytes;
    }
    return sizes;
  });
}

}  // namespace csef::formats
