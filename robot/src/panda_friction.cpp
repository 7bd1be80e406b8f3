// Gaz et al. 2019's joint friction model of the Panda (panda_friction.hpp).
#include "csef/robot/panda_friction.hpp"

#include <array>
#include <cmath>
#include <cstddef>

namespace csef::robot {
namespace {

// Gaz et al. 2019, friction parameters per joint.
constexpr std::array<double, 7> kFrictionPhi1 = {0.54615, 0.87224, 0.64068, 1.2794,
                                                 0.83904, 0.30301, 0.56489};
constexpr std::array<double, 7> kFrictionPhi2 = {5.1181, 9.0657, 10.136, 5.5903,
                                                 8.3469, 17.133, 10.336};
constexpr std::array<double, 7> kFrictionPhi3 = {0.039533, 0.025882,  -0.04607, 0.036194,
                                                 0.026226, -0.021047, 0.0035526};

}  // namespace

Vector7d panda_friction(const Vector7d& dq) noexcept {
  Vector7d tau;
  for (int i = 0; i < 7; ++i) {
    const auto k = static_cast<std::size_t>(i);
    tau(i) = kFrictionPhi1[k] / (1.0 + std::exp(-kFrictionPhi2[k] * (dq(i) + kFrictionPhi3[k]))) -
             kFrictionPhi1[k] / (1.0 + std::exp(-kFrictionPhi2[k] * kFrictionPhi3[k]));
  }
  return tau;
}

}  // namespace csef::robot
