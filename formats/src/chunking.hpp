// Chunk shapes for the layer datasets.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace csef::formats::detail {

/// Target size of one chunk: large enough for deflate to work well and for few chunk-index
/// lookups on a full read, small enough that a partial read does not decompress much.
inline constexpr std::size_t kChunkTargetBytes = 256 * 1024;

/// A chunk shape for a dataset of shape `dims` and `element_bytes` per element: a row-major
/// slab (trailing dimensions whole, then a partial one, leading ones 1) of at most
/// kChunkTargetBytes, clamped to `dims`. Every entry is >= 1.
std::vector<std::uint64_t> chunk_shape(const std::vector<std::uint64_t>& dims,
                                       std::size_t element_bytes);

}  // namespace csef::formats::detail
