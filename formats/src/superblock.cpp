// lookup3 after Bob Jenkins' lookup3.c (hashlittle, byte-at-a-time variant, which is what
// HDF5's H5_checksum_lookup3 implements), and the superblock layout of the HDF5 file format
// specification, section II.A "Disk Format: Level 0A - Format Signature and Superblock"
// (version 2 and 3: signature, version, size of offsets, size of lengths, flags, four
// addresses, checksum).
#include "superblock.hpp"

#include <cstring>

namespace csef::formats::detail {
namespace {

constexpr std::uint32_t rot(std::uint32_t x, int k) noexcept { return (x << k) | (x >> (32 - k)); }

void mix(std::uint32_t& a, std::uint32_t& b, std::uint32_t& c) noexcept {
  a -= c;
  a ^= rot(c, 4);
  c += b;
  b -= a;
  b ^= rot(a, 6);
  a += c;
  c -= b;
  c ^= rot(b, 8);
  b += a;
  a -= c;
  a ^= rot(c, 16);
  c += b;
  b -= a;
  b ^= rot(a, 19);
  a += c;
  c -= b;
  c ^= rot(b, 4);
  b += a;
}

void final_mix(std::uint32_t& a, std::uint32_t& b, std::uint32_t& c) noexcept {
  c ^= b;
  c -= rot(b, 14);
  a ^= c;
  a -= rot(c, 11);
  b ^= a;
  b -= rot(a, 25);
  c ^= b;
  c -= rot(b, 16);
  a ^= c;
  a -= rot(c, 4);
  b ^= a;
  b -= rot(a, 14);
  c ^= b;
  c -= rot(b, 24);
}

constexpr unsigned char kSignature[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};

}  // namespace

std::uint32_t lookup3(const unsigned char* k, std::size_t length, std::uint32_t initval) noexcept {
  std::uint32_t a = 0xdeadbeef + static_cast<std::uint32_t>(length) + initval;
  std::uint32_t b = a;
  std::uint32_t c = a;
  auto word = [&](std::size_t i) {
    return static_cast<std::uint32_t>(k[i]) | static_cast<std::uint32_t>(k[i + 1]) << 8 |
           static_cast<std::uint32_t>(k[i + 2]) << 16 | static_cast<std::uint32_t>(k[i + 3]) << 24;
  };
  while (length > 12) {
    a += word(0);
    b += word(4);
    c += word(8);
    mix(a, b, c);
    length -= 12;
    k += 12;
  }
  if (length == 0) return c;
  unsigned char tail[12] = {};
  std::memcpy(tail, k, length);
  k = tail;
  a += word(0);
  b += word(4);
  c += word(8);
  final_mix(a, b, c);
  return c;
}

Result<void> reseal_superblock(std::vector<char>& image) {
  if (image.size() < 12 || std::memcmp(image.data(), kSignature, 8) != 0) {
    return make_error("the file image has no HDF5 superblock at offset 0");
  }
  const auto version = static_cast<unsigned char>(image[8]);
  if (version < 2) return {};
  const auto offsets = static_cast<std::size_t>(static_cast<unsigned char>(image[9]));
  const std::size_t body = 12 + 4 * offsets;
  if (offsets == 0 || image.size() < body + 4) return make_error("the file image is truncated");
  const std::uint32_t sum = lookup3(reinterpret_cast<const unsigned char*>(image.data()), body, 0);
  for (int i = 0; i < 4; ++i)
    image[body + static_cast<std::size_t>(i)] = static_cast<char>(sum >> (8 * i));
  return {};
}

}  // namespace csef::formats::detail
