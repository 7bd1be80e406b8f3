// The semantic check every command runs on a field file after formats::read_field: the HDF5
// layer guarantees the file is intact and well formed; this guarantees that what it says
// makes sense (docs/hardening.md, "Metadata validation").
#pragma once

#include "csef/formats/field_file.hpp"
#include "csef/runtime/result.hpp"

namespace csef::metadata {

/// Ok when the file's metadata is coherent: kind "csef" or "tsef"; a known model and region
/// when named; weights finite and > 0, one per joint; epsilon >= 0, tau in [1, 7], penalty
/// finite and >= 0; the definitions the attributes describe (CSEF, RULA options, TSEF)
/// rebuild and validate; values >= 0 for an unsigned field; TSEF layers in range
/// (reachable and branch_switch in {0, 1}, branch_count a whole number >= 0). Attributes a
/// file does not carry are not required (files from other tools, version 1 files), except
/// what the kind needs. The error is one line naming the attribute or layer.
Result<void> check_file(const formats::FieldFile& file);

}  // namespace csef::metadata
