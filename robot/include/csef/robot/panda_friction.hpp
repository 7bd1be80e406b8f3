// The Panda's joint friction as identified by Gaz et al. 2019 (docs/simulation.md,
// section 1): the model and its parameters, one copy, which the simulated plants apply.
#pragma once

#include "csef/robot/panda.hpp"

namespace csef::robot {

/// Gaz et al. 2019's friction model (Nm), per joint, for joint velocities dq (rad/s):
/// tau_f = phi1 / (1 + exp(-phi2 (dq + phi3))) - phi1 / (1 + exp(-phi2 phi3)),
/// so tau_f(0) = 0; it opposes motion and is subtracted from the applied torque. Never
/// fails; a non-finite dq gives a non-finite entry.
Vector7d panda_friction(const Vector7d& dq) noexcept;

}  // namespace csef::robot
