// libfranka's arrays are column-major (O_T_EE: 4x4, zeroJacobian: 6x7, mass: 7x7), as Eigen's
// default storage, so each is one Eigen::Map.
#include "csef/robot/franka/franka_adapter.hpp"

#include <array>

namespace csef::robot::franka_adapter {

PandaState to_panda_state(const franka::RobotState& state, const franka::Model& model,
                          bool with_mass) {
  PandaState s;
  s.q = Eigen::Map<const Vector7d>(state.q.data());
  s.dq = Eigen::Map<const Vector7d>(state.dq.data());
  s.O_T_EE = Eigen::Isometry3d(Eigen::Map<const Eigen::Matrix4d>(state.O_T_EE.data()));
  const std::array<double, 42> J = model.zeroJacobian(franka::Frame::kEndEffector, state);
  s.zero_jacobian = Eigen::Map<const Jacobian>(J.data());
  const std::array<double, 7> c = model.coriolis(state);
  s.coriolis = Eigen::Map<const Vector7d>(c.data());
  if (with_mass) {
    const std::array<double, 49> m = model.mass(state);
    s.mass = Eigen::Map<const Matrix7d>(m.data());
    s.has_mass = true;
  }
  s.external_wrench = Eigen::Map<const Vector6d>(state.O_F_ext_hat_K.data());
  s.has_external_wrench = true;
  return s;
}

franka::Torques to_torques(const ControlOutput& out) noexcept {
  std::array<double, 7> tau{};
  Eigen::Map<Vector7d>(tau.data()) = out.tau;
  return franka::Torques(tau);
}

}  // namespace csef::robot::franka_adapter
