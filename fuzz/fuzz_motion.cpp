// The recording readers (csef::motion: BVH, OpenSim .mot/.sto) and the mapping of what they
// read to the upper limb's joints: any bytes give a recording or a one-line error, never a
// crash, a hang or an allocation the input's size does not bound.
#include <cstdint>
#include <string>
#include <string_view>

#include "csef/motion/bvh.hpp"
#include "csef/motion/model_joints.hpp"
#include "csef/motion/opensim_storage.hpp"

namespace {
void map_arms(const csef::motion::Recording& rec) {
  for (const csef::motion::ArmTrack& arm : rec.arms) {
    const csef::fields::UpperLimb4 model(csef::fields::ArmSegments::from_height(1.75), arm.side);
    (void)csef::motion::model_joints(arm, model);
  }
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  if (auto rec = csef::motion::read_bvh(text, "fuzz.bvh")) map_arms(*rec);
  for (const char* format : {"mot", "sto"})
    if (auto rec = csef::motion::read_opensim_storage(text, format, "fuzz.mot")) map_arms(*rec);
  csef::motion::BvhJointNames names;
  (void)csef::motion::set_joint_name(names, text);
  return 0;
}
