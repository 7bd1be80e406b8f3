// FNV-1a 64 (Fowler-Noll-Vo, variant 1a, 64-bit): tiny, dependency-free and ample for
// detecting data modified or corrupted after writing. It is not a cryptographic hash and
// does not try to be one: it protects against accidents, not adversaries.
#include "csef/formats/checksum.hpp"

#include <bit>
#include <cstdio>

namespace csef::formats {
namespace {
constexpr std::uint64_t kOffsetBasis = 0xcbf29ce484222325ULL;
constexpr std::uint64_t kPrime = 0x100000001b3ULL;
}  // namespace

std::uint64_t fnv1a64_floats(const float* data, std::size_t n) noexcept {
  std::uint64_t h = kOffsetBasis;
  for (std::size_t i = 0; i < n; ++i) {
    // Bytes in little-endian order regardless of the host, so files hash the same everywhere.
    const auto bits = std::bit_cast<std::uint32_t>(data[i]);
    for (int b = 0; b < 4; ++b) {
      h ^= (bits >> (8 * b)) & 0xffU;
      h *= kPrime;
    }
  }
  return h;
}

std::string layer_checksum(const std::vector<float>& data) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx",
                static_cast<unsigned long long>(fnv1a64_floats(data.data(), data.size())));
  return std::string("fnv1a64:") + hex;
}

}  // namespace csef::formats
