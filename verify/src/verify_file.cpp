// verify_file: choosing the verifier from the file's kind and region (verify_file.hpp).
#include "csef/verify/verify_file.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <variant>

#include "csef/fields/region.hpp"
#include "csef/formats/hdf5_io.hpp"
#include "csef/formats/schema.hpp"
#include "csef/metadata/attribute_names.hpp"
#include "csef/metadata/attributes.hpp"
#include "csef/metadata/csef_file.hpp"

namespace csef::verify {

Result<FileVerifyReport> verify_file(const formats::FieldFile& file,
                                     const FileVerifyOptions& options) {
  FileVerifyReport out;
  // A lossy file (docs/formats.md, "Lossy mode") states its bound on |stored - baked|; the
  // checks of every kind allow it on the stored values.
  if (const formats::Attribute* q = file.find_attribute(formats::schema::kQuantizeErrorAttr)) {
    const double* e = std::get_if<double>(&q->value);
    out.quantize_error = e ? *e : NAN;
  }
  if (file.kind == "tsef") {
    out.verifier = FileVerifier::Tsef;
    TsefVerifyOptions& to = out.tsef_options;
    to.voxels = options.tsef_voxels;
    to.seed = options.seed;
    if (options.tolerance >= 0) to.tolerance = options.tolerance;
    to.quantize_error = out.quantize_error;
    Result<TsefVerifyReport> r = verify_tsef(file, to);
    if (!r) return make_error(r.error());
    out.tsef = r.value();
    out.passed = out.tsef.passed;
    return out;
  }
  if (file.kind != "csef")
    return make_error("kind '" + file.kind + "' is not verified by this version (expected csef)");
  if (Result<std::string> region = metadata::string_attribute(file, metadata::kRegion);
      region && fields::region_kind_from_string(region.value()) == fields::RegionKind::LevelSet) {
    out.verifier = FileVerifier::Assessor;
    RegionVerifyOptions& ro = out.assessor_options;
    ro.nodes = std::min<std::uint64_t>(options.samples, 2000);
    ro.seed = options.seed;
    ro.tolerance = options.tolerance;
    ro.quantize_error = out.quantize_error;
    Result<RegionVerifyReport> r = verify_assessor_field(file, ro);
    if (!r) return make_error(r.error());
    out.assessor = r.value();
    out.passed = out.assessor.passed;
    return out;
  }
  out.verifier = FileVerifier::Csef;
  Result<fields::CsefDefinition> field = metadata::csef_from_file(file);
  if (!field) return make_error(field.error());
  Result<runtime::AnyGrid> grid = formats::to_runtime_grid(file);
  if (!grid) return make_error(grid.error());
  VerifyOptions& co = out.csef_options;
  co.samples = options.samples;
  co.seed = options.seed;
  co.tolerance = options.tolerance;
  co.quantize_error = out.quantize_error;
  out.csef = verify_csef(field.value(), grid.value(), co);
  out.passed = out.csef.passed;
  return out;
}

}  // namespace csef::verify
