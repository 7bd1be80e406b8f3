// The Panda's inertial parameters: links 1-7 as identified by Gaz et al. 2019 and the Franka
// Hand's documented load (docs/simulation.md, section 1, "Dynamics"). The one copy: the
// simulation's rigid-body model (csef::sim::PandaModel) builds its KDL chain from these.
#pragma once

#include <Eigen/Core>

namespace csef::robot {

/// The inertial parameters of one body in its link frame.
struct PandaLinkInertia {
  double mass;              ///< kg
  Eigen::Vector3d com;      ///< centre of mass in the link frame, m
  Eigen::Matrix3d inertia;  ///< about the centre of mass, link-frame axes, kg m^2
};

/// Number of bodies panda_link_inertia() knows: links 1..7 and the Franka Hand (8).
inline constexpr int kPandaInertialBodies = 8;

/// The identified parameters of link i = 1..7 (Gaz et al. 2019, table of inertial
/// parameters, Craig frame i), and the Franka Hand (i = 8, in the flange frame: 0.73 kg,
/// Franka's documented end-effector load). Throws std::out_of_range for any other i.
PandaLinkInertia panda_link_inertia(int link);

}  // namespace csef::robot
