// A simulated trial's per-tick log (sim::TrialLog) as HDF5, the one log writer of every
// scenario of `csef simulate` (docs/simulation.md, sections 5 and 7): the single-Panda
// scenarios write it at the file's root, co-carrying once per arm in groups left/ and right/.
// Every vector dataset names its frame, and every log group records where its robot's base
// is in that frame, so that FK(robot_q) can be checked against the logged end effector.
#pragma once

#include <string>

#include <Eigen/Geometry>
#include <hdf5.h>

#include "csef/runtime/result.hpp"
#include "csef/sim/cocarrying.hpp"
#include "csef/sim/trial.hpp"

namespace csef::study {

/// The frame of a log's positions and forces (reference, ee, hand, interaction_force).
enum class LogFrame {
  RobotBase,  ///< the Panda's base frame (guidance, drilling: one robot, its base the world)
  World,      ///< the world frame shared by the two Pandas of co-carrying
};

/// The name written to the log's "frame" attribute: "robot base" or "world".
const char* to_string(LogFrame frame) noexcept;

/// Writes `log` as datasets of the open file or group `group` (time, robot_q, robot_dq,
/// robot_tau, reference, ee, hand, human_q, human_q_planned, rula, rula_surrogate, f_e,
/// interaction_force; each with "units", "long_name" and "frame": the LogFrame for positions
/// and forces, "joint space" for joints, torques and scores), and on `group` the string
/// attribute "frame" and the robot's base pose in that frame: "base_position" (m, x y z) and
/// "base_orientation" (unit quaternion w x y z). False when HDF5 refuses any of it.
bool write_trial_log(hid_t group, const sim::TrialLog& log, LogFrame frame,
                     const Eigen::Isometry3d& frame_from_base);

/// A guidance or drilling trial's log file at `path` (the robot's base frame; attributes
/// trial, method, plan_status), written in one piece. Errors are one line naming `path`.
Result<void> write_single_arm_log(const std::string& path, const sim::TrialResult& r);

/// A co-carrying trial's log file at `path`: left/ and right/ (world frame, each with its
/// robot's base pose `bases[0]`, `bases[1]`), hand_distance, object_force and the attributes
/// trial, method, plan_status, d_task_m. Errors are one line naming `path`.
Result<void> write_cocarrying_log(const std::string& path, const sim::CocarryingResult& r,
                                  const std::string& trial, const char* method,
                                  const Eigen::Isometry3d (&bases)[2]);

}  // namespace csef::study
