// The OctoMap reader: octree_stats and read_ergo_octree on arbitrary bytes.
#include <cstdint>

#include "csef/formats/octomap_io.hpp"
#include "fuzz_input_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = csef::fuzz::input_path(".ot");
  csef::fuzz::write_input(path, data, size);
  (void)csef::formats::octree_stats(path);
  // A small voxel cap: the fuzzer must not spend its time filling legitimate huge boxes.
  (void)csef::formats::read_ergo_octree(path, 5.0f, std::uint64_t{1} << 16);
  return 0;
}
