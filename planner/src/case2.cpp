#include "csef/planner/case2.hpp"

namespace csef::planner {

Result<fields::JointVector> target_posture(const fields::TsefSolver&, const fields::TaskVector&,
                                           const BakedQStar<2>*) {
  return make_error("target_posture: not implemented yet");
}
Result<fields::JointVector> target_posture(const fields::TsefSolver&, const fields::TaskVector&,
                                           const BakedQStar<3>*) {
  return make_error("target_posture: not implemented yet");
}
Plan plan_case2(const runtime::Grid<2>&, const fields::TsefSolver&, const fields::JointVector&,
                const fields::TaskVector&, const Case2Options&, const BakedQStar<2>*) {
  return {};
}
Plan plan_case2(const runtime::Grid<4>&, const fields::TsefSolver&, const fields::JointVector&,
                const fields::TaskVector&, const Case2Options&, const BakedQStar<3>*) {
  return {};
}
Plan plan_to_posture(const runtime::Grid<2>&, const fields::PlanarArm2&, const fields::TaskVector&,
                     const fields::JointVector&, const fields::JointVector&, const Case2Options&) {
  return {};
}
Plan plan_to_posture(const runtime::Grid<4>&, const fields::UpperLimb4&, const fields::TaskVector&,
                     const fields::JointVector&, const fields::JointVector&, const Case2Options&) {
  return {};
}

}  // namespace csef::planner
