// The layer checksum of the csef HDF5 schema: FNV-1a 64 over the float32 data (docs/formats.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace csef::formats {

/// FNV-1a 64 over the IEEE-754 binary32 bit patterns of data[0..n), each value fed as its
/// 4 bytes in little-endian order (so the hash is the same on every host).
std::uint64_t fnv1a64_floats(const float* data, std::size_t n) noexcept;

/// The "checksum" attribute value of a layer: "fnv1a64:" + 16 lowercase hex digits.
std::string layer_checksum(const std::vector<float>& data);

struct FieldFile;

/// The "csef_definition_checksum" root attribute (schema version 2): FNV-1a 64 over a
/// canonical byte string of everything that defines the field besides the layer data, which
/// the layer checksums cover: kind, every axis (name, units, long_name, min, max, count),
/// every layer (name, units, long_name, components, its layer checksum) and every user
/// attribute (name, type, value), attributes in name order so that the order a tool lists
/// them in does not matter. "fnv1a64:" + 16 lowercase hex digits; the byte string is
/// specified in docs/formats.md, "Definition checksum".
std::string definition_checksum(const FieldFile& field);

}  // namespace csef::formats
