// The Panda's inertial parameters (panda_inertia.hpp), as Gaz et al. 2019 print them.
#include "csef/robot/panda_inertia.hpp"

#include <array>
#include <cstddef>

namespace csef::robot {
namespace {

// Gaz et al. 2019, identified inertial parameters: mass (kg), centre of mass in link frame
// (m), inertia about the centre of mass (kg m^2) in their order xx, xy, xz, yy, yz, zz.
struct GazLink {
  double m;
  double cx, cy, cz;
  double xx, xy, xz, yy, yz, zz;
};
constexpr std::array<GazLink, kPandaInertialBodies> kGazLinks = {{
    {4.970684, 0.003875, 0.002081, -0.04762, 0.70337, -0.00013900, 0.0067720, 0.70661, 0.019169,
     0.0091170},
    {0.646926, -0.003141, -0.02872, 0.003495, 0.0079620, -0.0039250, 0.010254, 0.028110, 0.00070400,
     0.025995},
    {3.228604, 0.027518, 0.039252, -0.066502, 0.037242, -0.0047610, -0.011396, 0.036155, -0.012805,
     0.010830},
    {3.587895, -0.05317, 0.104419, 0.027454, 0.025853, 0.0077960, -0.0013320, 0.019552, 0.0086410,
     0.028323},
    {1.225946, -0.011953, 0.041065, -0.038437, 0.035549, -0.0021170, -0.0040370, 0.029474,
     0.00022900, 0.0086270},
    {1.666555, 0.060149, -0.014117, -0.010517, 0.0019640, 0.00010900, -0.0011580, 0.0043540,
     0.00034100, 0.0054330},
    {0.735522, 0.010517, -0.004252, 0.061597, 0.012516, -0.00042800, -0.0011960, 0.010027,
     -0.00074100, 0.0048150},
    // The Franka Hand in the flange frame (Franka's documented end-effector load).
    {0.73, -0.01, 0.0, 0.03, 0.001, 0.0, 0.0, 0.0025, 0.0, 0.0017},
}};

}  // namespace

PandaLinkInertia panda_link_inertia(int link) {
  const GazLink& g = kGazLinks.at(static_cast<std::size_t>(link - 1));
  PandaLinkInertia l{g.m, Eigen::Vector3d(g.cx, g.cy, g.cz), Eigen::Matrix3d::Zero()};
  l.inertia << g.xx, g.xy, g.xz, g.xy, g.yy, g.yz, g.xz, g.yz, g.zz;
  return l;
}

}  // namespace csef::robot
