// write_field: validate, then write into a temporary and rename it over the target.
#include <cmath>
#include <optional>

#include "atomic_file.hpp"
#include "csef/formats/hdf5_io.hpp"
#include "hdf5_guard.hpp"
#include "quantize.hpp"
#include "schema_writer.hpp"

namespace csef::formats {

Result<void> write_field(const std::string& path, const FieldFile& field,
                         const WriteOptions& options) {
  return detail::hdf5_guarded(path, "writing", [&]() -> Result<void> {
    if (auto r = validate_field(field); !r) return make_error(path + ": " + r.error());
    if (options.deflate_level < 0 || options.deflate_level > 9) {
      return make_error(path + ": deflate_level " + std::to_string(options.deflate_level) +
                        " is outside 0..9");
    }
    if (!(std::isfinite(options.quantize_error) && options.quantize_error >= 0.0)) {
      return make_error(path + ": quantize_error must be a finite number >= 0");
    }
    // The lossy mode writes a quantised copy (quantize.cpp); 0 writes the field as given.
    std::optional<FieldFile> quantized;
    if (options.quantize_error > 0.0) {
      Result<FieldFile> q = detail::quantize_field(field, options.quantize_error);
      if (!q) return make_error(path + ": " + q.error());
      quantized = std::move(q).value();
    }
    const FieldFile& stored = quantized ? *quantized : field;
    auto atomic = detail::AtomicFile::prepare(path);
    if (!atomic) return make_error(atomic.error());
    // On failure `atomic` goes out of scope and removes the partial temporary file.
    if (auto r = detail::write_schema_file(atomic->temp_path(), stored, options); !r) {
      return make_error(path + ": " + r.error());
    }
    return atomic->commit();
  });
}

}  // namespace csef::formats
