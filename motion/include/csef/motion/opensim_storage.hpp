// OpenSim's joint-angle files (.mot motion, .sto storage): a header ending in `endheader`
// (keys such as inDegrees=yes, nRows, nColumns), a tab-separated column-name line starting
// with `time`, then one row per frame. A column is named by its coordinate (`arm_flex_r`, as
// inverse kinematics writes) or, in OpenSim 4's states files, by the coordinate's state path
// (`/jointset/acromial_r/arm_flex_r/value`; the `/speed` and other state columns are not used).
// The shoulder and elbow coordinates of a known OpenSim
// arm model (docs/motion.md, "OpenSim coordinates") become each arm's humerus orientation and
// elbow flexion (recording.hpp) through that model's own joint axes.
#pragma once

#include <string>
#include <string_view>

#include "csef/motion/recording.hpp"
#include "csef/runtime/result.hpp"

namespace csef::motion {

/// The recording in `text`, a .mot or .sto file's whole content; `format` is "mot" or "sto"
/// (recorded in Recording::format). `name` names the input in errors (a path). Angles are in
/// degrees when the header says inDegrees=yes, in radians when it says no or says nothing
/// (OpenSim's default; Recording::notes then says so). Fields are separated by tabs or spaces.
/// Errors are one line "<name>: <what>" (with "line N" where a line is at fault): empty input,
/// no `endheader`, no column-name line or a first column that is not `time`, a row with the
/// wrong number of values, a value that is not a finite number, time not strictly increasing,
/// nRows/nColumns that are not counts, disagree with the table or exceed kMaxFrames, inDegrees
/// neither yes nor no, no coordinate set of a known arm model (naming the sets' columns), a
/// coordinate of a set in use found in two columns (a plain name and a state path, say), a
/// format other than mot or sto, a text above kMaxRecordingBytes.
Result<Recording> read_opensim_storage(std::string_view text, std::string_view format,
                                       const std::string& name);

}  // namespace csef::motion
