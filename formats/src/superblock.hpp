// The file image of the core driver needs one repair before it is written: HDF5 1.10 clears
// the "file open for writing" flags of a version 2/3 superblock in the image it returns
// (H5Fget_file_image) without recomputing the superblock's checksum, so the image as
// returned fails to open ("incorrect metadata checksum").
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "csef/runtime/result.hpp"

namespace csef::formats::detail {

/// Bob Jenkins' lookup3 hashlittle(), the checksum HDF5 puts on its metadata
/// (H5_checksum_metadata, initial value 0 there). Public domain algorithm, May 2006.
std::uint32_t lookup3(const unsigned char* data, std::size_t length,
                      std::uint32_t initval) noexcept;

/// Recomputes the checksum of the version 2 or 3 superblock at the start of `image`; other
/// superblock versions carry no checksum and are left alone. Fails on a malformed image.
Result<void> reseal_superblock(std::vector<char>& image);

}  // namespace csef::formats::detail
