// The readers take paths, so each input goes to a file first: one per process (the pid),
// rewritten for every input, under /tmp (or $TMPDIR).
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

namespace csef::fuzz {

inline std::string input_path(const char* suffix) {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir != nullptr ? dir : "/tmp") + "/csef-fuzz-" +
         std::to_string(static_cast<long>(::getpid())) + suffix;
}

inline const std::string& write_input(const std::string& path, const std::uint8_t* data,
                                      std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace csef::fuzz
