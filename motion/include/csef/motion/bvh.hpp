// BVH (Biovision Hierarchy), the format Xsens MVN, OptiTrack Motive and the CMU motion-capture
// database export: HIERARCHY (ROOT/JOINT blocks with OFFSET and CHANNELS, End Site), then
// MOTION (Frames, Frame Time, one line of channel values per frame, rotations in degrees).
// A joint's local rotation is the product of its channel rotations in the declared order;
// the skeleton's forward kinematics gives every joint's position, from which the thorax frame
// and each arm's humerus orientation and elbow flexion follow (docs/motion.md, "BVH").
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "csef/motion/recording.hpp"
#include "csef/runtime/result.hpp"

namespace csef::motion {

/// Which joints of the skeleton are the upper arm (the shoulder joint), the forearm (the
/// elbow) and the hand (the wrist) of each arm. An empty name is looked up among the names
/// exporters use (the table in docs/motion.md, "BVH"), matched ignoring case, '_', '-',
/// ' ' and ':' prefixes ("mixamorig:RightArm").
struct BvhJointNames {
  std::string right_upper_arm, right_forearm, right_hand;
  std::string left_upper_arm, left_forearm, left_hand;
};

/// Sets one name of `names` from "key=NAME", key one of right_upper_arm, right_forearm,
/// right_hand, left_upper_arm, left_forearm, left_hand. Error (one line): no '=', an unknown
/// key (listing the keys), an empty name.
Result<void> set_joint_name(BvhJointNames& names, std::string_view assignment);

/// The recording in `text`, a BVH file's whole content. `name` names the input in errors.
/// Both arms must be found: the thorax frame needs both shoulders (its left axis runs from the
/// right shoulder to the left). Errors are one line "<name>: <what>" ("line N: ..." where a
/// line is at fault): a missing HIERARCHY or MOTION, unbalanced braces, an unknown channel
/// name, a frame line with the wrong number of values (the file's count and the line's),
/// a value that is not a finite number, Frames absent, negative or above kMaxFrames, fewer
/// frame lines than Frames (truncated), a Frame Time that is not positive, an arm joint not
/// found (naming the names tried), joints that are not a chain (hand under forearm under
/// upper arm), or coincident joints.
Result<Recording> read_bvh(std::string_view text, const std::string& name,
                           const BvhJointNames& joints = {});

}  // namespace csef::motion
