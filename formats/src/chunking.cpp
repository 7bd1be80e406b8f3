// Why a row-major slab: csef readers load whole layers, in storage order, so a chunk that is
// contiguous in the row-major layout decompresses straight into place and the shuffle+deflate
// filters see the smoothly varying fastest axis (the best case for compression). The trailing
// components dimension is part of the slab, so a node's components never straddle chunks.
#include "chunking.hpp"

#include <algorithm>

namespace csef::formats::detail {

std::vector<std::uint64_t> chunk_shape(const std::vector<std::uint64_t>& dims,
                                       std::size_t element_bytes) {
  std::vector<std::uint64_t> chunk(dims.size(), 1);
  const std::uint64_t budget =
      std::max<std::uint64_t>(1, kChunkTargetBytes / std::max<std::size_t>(1, element_bytes));
  std::uint64_t elements = 1;
  for (std::size_t k = dims.size(); k-- > 0;) {
    const std::uint64_t d = std::max<std::uint64_t>(1, dims[k]);
    const std::uint64_t room = std::max<std::uint64_t>(1, budget / elements);
    if (d <= room) {
      chunk[k] = d;  // this dimension fits whole; continue with the next slower one
      elements *= d;
    } else {
      chunk[k] = room;  // partial; every slower dimension stays 1
      break;
    }
  }
  return chunk;
}

}  // namespace csef::formats::detail
