// One simulated trial's per-tick log (sim::TrialLog) as HDF5 datasets with units, shared by
// every scenario of `csef simulate` (docs/simulation.md, sections 5 and 7): the single-Panda
// scenarios write it at the file's root, co-carrying once per arm in groups left/ and right/.
#pragma once

#include <hdf5.h>

#include "csef/sim/trial.hpp"

namespace csef::cli {

/// The frame of a log's positions and forces (reference, ee, hand, interaction_force).
enum class LogFrame {
  RobotBase,  ///< the Panda's base frame (guidance, drilling: one robot, its base the world)
  World,      ///< the world frame shared by the two Pandas of co-carrying
};

/// The name written to the log's "frame" attribute: "robot base" or "world".
const char* to_string(LogFrame frame) noexcept;

/// Writes `log` as datasets of the open file or group `group` (time, robot_q, robot_dq,
/// robot_tau, reference, ee, hand, human_q, human_q_planned, rula, rula_surrogate, f_e,
/// interaction_force; each with "units" and "long_name") and the string attribute "frame"
/// on `group` naming `frame`. False when HDF5 refuses any of it.
bool write_trial_log(hid_t group, const sim::TrialLog& log, LogFrame frame);

}  // namespace csef::cli
