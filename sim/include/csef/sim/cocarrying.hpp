// One simulated co-carrying trial (paper section V-B, bimanual collaborative carrying;
// docs/simulation.md, section 7): the subject holds a shared object with both hands, two
// Panda arms hold its far side. The human references come from the bimanual planner with
// the distance coupling (planner::plan_bimanual, one baked CSEF per arm) or from the PTP
// minimum-jerk baseline with the same start and the same hand targets; the two robot
// references from the object frame of section IV-C (robot::ObjectFrameReference); both
// Pandas run the Cartesian impedance controller at 1 kHz in the CocarryingPlant.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "csef/fields/tsef.hpp"
#include "csef/planner/bimanual.hpp"
#include "csef/sim/cocarrying_plant.hpp"
#include "csef/sim/trial.hpp"

namespace csef::sim {

/// Frames: the world is the robot's (its torso; z up). The torso frame is the subject's
/// (origin between the shoulders, x forward, y left, z up); each arm's shoulder sits at its
/// TSEF definition's p0 in it, so the planners' task frame is the torso frame.
struct CocarryingSpec {
  std::string name;                                                    ///< e.g. "S1_A_a"
  std::string subject = "S1";                                          ///< for the tables
  Eigen::Isometry3d world_from_torso = Eigen::Isometry3d::Identity();  ///< where the subject stands
  Vector4 q_start_left = Vector4::Zero(), q_start_right = Vector4::Zero();  ///< rad
  /// Hand targets (m, torso frame); their distance must be the start hands' (d_task).
  Eigen::Vector3d target_left = Eigen::Vector3d::Zero(), target_right = Eigen::Vector3d::Zero();
  /// The object's depth (m): the robot grasps are this far beyond the hands along the
  /// subject's forward axis, in the end effectors' start orientation.
  double object_depth = 0.4;
  /// Panda bases in the world; the IK seed (rad) whose end-effector orientation the grasps keep.
  Eigen::Isometry3d base_left = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d base_right = Eigen::Isometry3d::Identity();
  Vector7 robot_seed = Vector7::Zero();
  /// Both robots' arm: the Panda's built-in chain (empty urdf) or another 7-joint arm's URDF
  /// (panda_model.hpp, make_robot_model), the same on both sides.
  RobotDescription robot_model;
  HumanArmOptions human;              ///< gains and body mass (world_from_shoulder ignored)
  CocarryingPlantOptions plant;       ///< integration, friction, grasp, object, hand load
  robot::ImpedanceOptions impedance;  ///< both controllers
  planner::BimanualOptions bimanual;  ///< CSEF planner (d_task from the start)
  planner::PtpOptions ptp;            ///< PTP baseline (one duration for both hands)
  double start_delay = 0.6;           ///< s at rest before the references move
  double hold_time = 1.5;             ///< s the final references are held
  /// The plans' timing (one factor for both arms) and the assessor inputs of the reported
  /// score (trial_design.hpp); the scored window is the single-arm trial's (TrialSummary).
  TrialDesign design;
};

struct CocarryingResult {
  /// Per arm (0 left, 1 right): the measures, the log (robot = the Panda paired with that
  /// hand, in its own base frame for q/dq/tau; positions in the world) and the plan.
  std::array<TrialResult, 2> arm;
  std::vector<Eigen::Vector3d> object_force;  ///< object spring force on the left EE (N)
  std::vector<double> hand_distance;          ///< executed |p_r - p_l| per tick (m)
  double d_task = 0.0;                        ///< the grasp distance (m)
  double max_planned_coupling_error = 0.0;    ///< max | |p_r - p_l| - d_task | of the plan (m)
  double max_executed_coupling_error = 0.0;   ///< ... of the executed hands over the trial (m)
  double peak_object_force = 0.0;             ///< N
  std::string plan_status;
};

/// The start posture pair of an object held at `center` (m, torso frame) with the hands
/// `width` apart along the torso's y axis turned by `tilt` about x (rad; > 0 raises the left
/// hand) and `turn` about z (rad; > 0 brings the left hand forward): per arm the posture
/// closest to `hint` (rad; the same joints mirror on the left arm) that puts the hand there.
Result<std::array<Vector4, 2>> cocarrying_start(const fields::TsefSolver& left,
                                                const fields::TsefSolver& right,
                                                const Eigen::Vector3d& center, double width,
                                                double tilt, double turn, const Vector4& hint);

/// Plans with `method` (Csef: the bimanual planner; Ptp: the baseline) on the two baked
/// CSEFs and simulates. The solvers give each arm's model and shoulder (p0, torso frame) and
/// the planner's target postures. Errors (one line): a swapped or non-upper-limb solver,
/// the online method, a robot that cannot reach its grasp, a planner that fails outright.
Result<CocarryingResult> run_cocarrying_trial(const runtime::Grid<4>& left_field,
                                              const fields::TsefSolver& left_ik,
                                              const runtime::Grid<4>& right_field,
                                              const fields::TsefSolver& right_ik,
                                              const CocarryingSpec& spec, Method method);

}  // namespace csef::sim
