// verify_file: the one entry point that checks a baked file with the verifier its kind and
// region call for (what `csef verify` runs): a tsef file against the brute-force TSEF, a csef
// file with an assessor's region against the brute-force distance to that region, any other
// csef file against the analytic CSEF rebuilt from its metadata.
#pragma once

#include <cstdint>

#include "csef/formats/field_file.hpp"
#include "csef/runtime/result.hpp"
#include "csef/verify/csef_verify.hpp"
#include "csef/verify/region_verify.hpp"
#include "csef/verify/tsef_verify.hpp"

namespace csef::verify {

/// What a file's check may be given, whichever verifier runs.
struct FileVerifyOptions {
  /// Points checked: the analytic check's random points (and as many cell midpoints); the
  /// assessor check's nodes, at most 2000.
  std::uint64_t samples = 20000;
  /// The TSEF check's random reachable voxels, each against an independent brute-force
  /// ergonomic IK (milliseconds per voxel, so fewer than `samples`; `csef verify -n` sets both).
  std::uint64_t tsef_voxels = 60;
  std::uint64_t seed = 1;
  /// Max |value error| (rad); < 0: each verifier's default (the analytic check's derived
  /// bound, the assessor check's derived bounds, the TSEF check's 1e-3 rad).
  double tolerance = -1.0;
};

/// Which verifier verify_file chose.
enum class FileVerifier {
  Csef,      ///< verify_csef: the analytic CSEF from the file's metadata
  Assessor,  ///< verify_assessor_field: the brute-force distance to the assessor's region
  Tsef,      ///< verify_tsef: the brute-force TSEF
};

/// The chosen verifier, the options it ran with and its report (only the chosen one's
/// options and report are filled in).
struct FileVerifyReport {
  FileVerifier verifier = FileVerifier::Csef;
  /// The file's root attribute quantize_error (field units; 0 when lossless, NaN when it is
  /// not a number, which no check passes), handed to the chosen verifier.
  double quantize_error = 0.0;
  VerifyOptions csef_options;
  VerifyReport csef;
  RegionVerifyOptions assessor_options;
  RegionVerifyReport assessor;
  TsefVerifyOptions tsef_options;
  TsefVerifyReport tsef;
  bool passed = false;  ///< the chosen verifier passed
};

/// Verifies `file` with the verifier its kind ("tsef" or "csef") and region ("assessor" or
/// another) call for. Fails (one line, without the file's path) when the kind is neither,
/// when the file's metadata does not rebuild its field, or when the chosen verifier cannot
/// run; a check that runs and fails is a report with passed false, not an error.
Result<FileVerifyReport> verify_file(const formats::FieldFile& file,
                                     const FileVerifyOptions& options);

}  // namespace csef::verify
