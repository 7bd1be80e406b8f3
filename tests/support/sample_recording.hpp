// The shipped sample recording (recordings/sample_reach.bvh): both arms of the default subject
// (height 1.75 m; BVH lengths in cm) reaching forward, up to a high shelf, placing and coming
// back, key postures joined by minimum-jerk segments of 1 s, 30 frames per second, written as
// an exporter writes (6 significant digits, ZXY channels, a slightly moving trunk). The test
// that compares the shipped file with this text regenerates it when CSEF_WRITE_SAMPLE names
// a path (test_assess_cli.cpp).
#pragma once

#include <string>
#include <vector>

#include "csef/fields/subject.hpp"
#include "synthetic_bvh.hpp"

namespace csef::test {

inline std::string sample_recording_text() {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  // (q1 abduction, q2 flexion, q3 internal rotation, q4 = elbow flexion - 90) in degrees.
  const std::vector<Eigen::Vector4d> right = {
      {5, 5, 0, -60}, {10, 60, 10, -40}, {30, 120, 0, -20}, {40, 100, 20, 0}, {5, 10, 0, -50}};
  const std::vector<Eigen::Vector4d> left = {
      {10, 20, 30, 0}, {15, 45, 40, 10}, {20, 70, 30, 20}, {10, 40, 20, 0}, {5, 5, 0, -60}};
  const int per_segment = 30;
  std::vector<Eigen::Vector4d> qr, ql;
  for (std::size_t k = 0; k + 1 < right.size(); ++k)
    for (int i = 0; i < per_segment + (k + 2 == right.size() ? 1 : 0); ++i) {
      const double s = static_cast<double>(i) / per_segment;
      const double m = s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);  // minimum jerk
      qr.push_back((right[k] + m * (right[k + 1] - right[k])) * kDeg);
      ql.push_back((left[k] + m * (left[k + 1] - left[k])) * kDeg);
    }
  const fields::ArmSegments arm = fields::ArmSegments::from_height(1.75);
  SyntheticBvhStyle style;
  style.frame_time = 1.0 / 30.0;
  style.digits = 6;
  style.body_turn = 0.05;
  style.seed = 2026;
  // Winter's forearm (0.146 H, elbow to wrist): only the segments' directions matter.
  return synthetic_bvh(qr, ql, 100.0 * arm.upper_arm, 100.0 * 0.146 * 1.75, style);
}

}  // namespace csef::test
