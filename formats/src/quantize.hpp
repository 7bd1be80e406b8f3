// Float quantisation of a field's value and gradient layers to a stated absolute error (the
// lossy mode of write_field, WriteOptions::quantize_error; see quantize.cpp).
#pragma once

#include "csef/formats/field_file.hpp"
#include "csef/formats/schema.hpp"
#include "csef/runtime/result.hpp"

namespace csef::formats::detail {

/// A copy of `field` with every value within `error` of the given one and gradient component k
/// within error / h_k, recording `error` in the root attribute schema::kQuantizeErrorAttr. Extra
/// layers stay exact. Fails (one line) unless error is finite and > 0.
Result<FieldFile> quantize_field(const FieldFile& field, double error);

}  // namespace csef::formats::detail
