// The HDF5 field loader: read_field and the metadata check on arbitrary bytes. Any result is
// fine; a crash, a sanitizer report or a leak is a finding.
#include <cstdint>

#include "csef/formats/hdf5_io.hpp"
#include "fuzz_input_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = csef::fuzz::input_path(".h5");
  auto r = csef::formats::read_field(csef::fuzz::write_input(path, data, size));
  if (r.ok()) (void)csef::formats::to_runtime_grid(r.value());
  return 0;
}
