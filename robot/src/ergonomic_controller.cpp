// ErgonomicController is a header template; instantiating it for every registered human
// model here compiles every member once, in the library (as the planner's online mode).
#include "csef/robot/ergonomic_controller.hpp"

#include "csef/fields/models/planar2/planar_arm2.hpp"
#include "csef/fields/models/upper_limb4/upper_limb4.hpp"

namespace csef::robot {

template class ErgonomicController<fields::PlanarArm2>;
template class ErgonomicController<fields::UpperLimb4>;

}  // namespace csef::robot
