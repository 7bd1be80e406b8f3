// ErgonomicController is a header template; instantiating it for every registered human
// model here compiles every member once, in the library (as the planner's online mode).
#include "csef/robot/ergonomic_controller.hpp"

#include "csef/fields/model_registry.hpp"

namespace csef::robot {

#define CSEF_ROBOT_INSTANTIATE_CONTROLLER(M) template class ErgonomicController<M>;
CSEF_FIELDS_REGISTERED_MODELS(CSEF_ROBOT_INSTANTIATE_CONTROLLER)
#undef CSEF_ROBOT_INSTANTIATE_CONTROLLER

}  // namespace csef::robot
