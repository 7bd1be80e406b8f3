// A recording file read whole and handed to its reader by extension: .bvh (bvh.hpp), .mot
// and .sto (opensim_storage.hpp), any case.
#pragma once

#include <string>

#include "csef/motion/bvh.hpp"
#include "csef/motion/recording.hpp"
#include "csef/runtime/result.hpp"

namespace csef::motion {

/// The recording in the file `path`. Errors, one line "<path>: <what>": not a regular file
/// (a FIFO, a device, a folder), no such file, cannot be read, larger than
/// kMaxRecordingBytes, not valid text (a NUL byte), an extension other than .bvh, .mot,
/// .sto, and every error of the format's reader.
Result<Recording> read_recording(const std::string& path, const BvhJointNames& joints = {});

}  // namespace csef::motion
