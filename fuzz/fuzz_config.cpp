// The bake-config parser: load_bake_config on arbitrary text (it resolves the model and the
// limits, but bakes nothing).
#include <cstdint>

#include "csef/config/bake_config.hpp"
#include "fuzz_input_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = csef::fuzz::input_path(".ini");
  (void)csef::config::load_bake_config(csef::fuzz::write_input(path, data, size));
  return 0;
}
