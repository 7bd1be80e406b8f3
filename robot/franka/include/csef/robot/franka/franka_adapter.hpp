// The libfranka adapter (libfranka >= 0.9.1, < 0.10 for the Panda): franka::RobotState and
// franka::Model to PandaState, ControlOutput to franka::Torques, and the torque callback
// that runs a controller on a real Panda (docs/robot.md, "Running on a real Panda").
#pragma once

#include <franka/control_types.h>
#include <franka/duration.h>
#include <franka/model.h>
#include <franka/robot.h>
#include <franka/robot_state.h>

#include "csef/robot/cartesian_impedance.hpp"
#include "csef/robot/panda_state.hpp"

namespace csef::robot::franka_adapter {

/// The controller's input from the robot state and the model at the end-effector frame.
/// with_mass: also read franka::Model::mass (for the task-inertia damping and projector).
PandaState to_panda_state(const franka::RobotState& state, const franka::Model& model,
                          bool with_mass = true);

/// The commanded torques (Nm, without gravity: the robot adds it).
franka::Torques to_torques(const ControlOutput& out) noexcept;

/// Runs `controller` in libfranka's 1 kHz torque loop until `done(state, t)` returns true or
/// the robot reports an error (franka::Exception propagates to the caller, as in Franka's
/// examples). `update_target(state, t, controller)` may set a new target each tick.
/// libfranka's own rate limiter stays off: the controller limits the torque rate itself.
template <class Done, class UpdateTarget>
void run(franka::Robot& robot, CartesianImpedanceController& controller, Done&& done,
         UpdateTarget&& update_target, bool with_mass = true) {
  franka::Model model = robot.loadModel();
  controller.start(to_panda_state(robot.readOnce(), model, with_mass));
  double t = 0.0;
  robot.control(
      [&](const franka::RobotState& state, franka::Duration period) -> franka::Torques {
        t += period.toSec();
        update_target(state, t, controller);
        const ControlOutput out = controller.update(to_panda_state(state, model, with_mass));
        franka::Torques tau = to_torques(out);
        if (done(state, t)) return franka::MotionFinished(tau);
        return tau;
      },
      /*limit_rate=*/false);
}

}  // namespace csef::robot::franka_adapter
