// Recording: recorded arm motion, whatever file it came from, as the humerus orientation in
// the thorax and the elbow flexion of each arm at each frame -- the common form the readers
// (bvh.hpp, opensim_storage.hpp) produce and model_joints.hpp maps to the 4-DoF model's q.
//
// Frames and axes (docs/motion.md, "The mapping"): the thorax frame is the model's body frame
// (docs/conventions.md section 2): origin at the shoulder centre, x forward, y left, z up. It is
// the ISB thorax frame of Wu et al. 2005 (X anterior, Y superior, Z to the right) with its axes
// renamed: model x = ISB X, model y = -ISB Z, model z = ISB Y. The humerus frame is the model's:
// its z axis runs from the elbow centre to the shoulder centre (ISB humerus Y), its x axis is
// the direction the forearm swings toward when the elbow flexes (perpendicular to the upper
// arm, in the plane of upper arm and forearm: ISB humerus X of the second option, built from
// the forearm), y = z cross x. A left arm is mirrored into the right arm's convention
// (y -> -y in both frames), as the model mirrors it (fields/side.hpp), so one mapping serves
// both arms.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "csef/fields/side.hpp"

namespace csef::motion {

/// The arm at one frame.
struct HumerusPose {
  /// The humerus frame in the thorax frame (right-arm convention, see above): for the model it
  /// is R_s = R_x(-q1) R_y(-q2) R_z(q3). Orthonormal, det +1.
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  /// Elbow flexion from full extension (rad): the model's theta_e = q4 + pi/2.
  double elbow_flexion = 1.5707963267948966;
  /// False when the recording does not fix the rotation about the upper arm at this frame
  /// (a straight elbow in a marker-based skeleton, where the forearm lies on the humerus
  /// axis): the first two columns of `rotation` are then arbitrary and model_joints.hpp holds
  /// the axial rotation of the nearest frame that has one.
  bool axial_defined = true;
};

/// One arm through the whole recording: one pose per frame of the recording.
struct ArmTrack {
  fields::Side side = fields::Side::Right;
  std::vector<HumerusPose> frames;
  /// Which parts of the file the arm came from, for reports: the BVH joints
  /// ("RightArm, RightForeArm, RightHand") or the OpenSim coordinates.
  std::string source;
};

struct Recording {
  std::string format;           ///< "bvh", "mot" or "sto"
  std::vector<double> time_s;   ///< time of each frame (s), strictly increasing
  std::vector<ArmTrack> arms;   ///< the arms the file has (right first), each time_s.size() poses
  std::vector<std::string> notes;  ///< what the reader assumed (a coordinate taken as 0, ...)

  std::size_t frame_count() const noexcept { return time_s.size(); }
  /// The arm of `side`, or nullptr when the recording has none.
  const ArmTrack* arm(fields::Side side) const noexcept {
    for (const ArmTrack& a : arms)
      if (a.side == side) return &a;
    return nullptr;
  }
};

/// Largest frame count a reader accepts (a day at 100 Hz is 8.64 M frames): a header that
/// declares more is refused before anything is allocated.
inline constexpr std::size_t kMaxFrames = 10'000'000;
/// Largest recording file read (bytes).
inline constexpr std::size_t kMaxRecordingBytes = std::size_t{1} << 30;

}  // namespace csef::motion
