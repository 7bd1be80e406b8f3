#include "trial_log_file.hpp"

#include <string>
#include <type_traits>
#include <vector>

#include <hdf5_hl.h>

#include "hdf5_image.hpp"

namespace csef::cli {

const char* to_string(LogFrame frame) noexcept {
  return frame == LogFrame::World ? "world" : "robot base";
}

bool write_trial_log(hid_t group, const sim::TrialLog& log, LogFrame frame) {
  const std::string in = std::string(", ") + to_string(frame) + " frame";
  bool ok = group >= 0 && H5LTset_attribute_string(group, ".", "frame", to_string(frame)) >= 0;
  const hsize_t n = log.ticks();
  // Per tick a scalar or an Eigen vector of `cols` values, stored as n x cols row-major.
  auto dataset = [&](const char* name, const auto& rows, int cols, const char* units,
                     const std::string& what) {
    if (!ok) return;
    std::vector<double> data(n * static_cast<hsize_t>(cols));
    for (hsize_t k = 0; k < n; ++k) {
      if constexpr (std::is_same_v<std::decay_t<decltype(rows[0])>, double>) {
        data[k] = rows[k];
      } else {
        for (int j = 0; j < cols; ++j) data[k * static_cast<hsize_t>(cols) + j] = rows[k](j);
      }
    }
    ok = write_double_dataset(group, name, data.data(), n, static_cast<hsize_t>(cols), units,
                              what.c_str());
  };
  dataset("time", log.time, 1, "s", "control tick time");
  dataset("robot_q", log.q, 7, "rad", "Panda joint positions");
  dataset("robot_dq", log.dq, 7, "rad/s", "Panda joint velocities");
  dataset("robot_tau", log.tau, 7, "Nm", "commanded torques without gravity");
  dataset("reference", log.reference, 3, "m", "end-effector target position" + in);
  dataset("ee", log.ee, 3, "m", "end-effector position" + in);
  dataset("hand", log.hand, 3, "m", "human hand position" + in);
  dataset("human_q", log.q_human, 4, "rad", "executed human joints");
  dataset("human_q_planned", log.q_planned, 4, "rad", "planned human joints");
  dataset("rula", log.rula, 1, "1", "RULA grand score of the executed posture");
  dataset("rula_surrogate", log.surrogate, 1, "1", "continuous RULA surrogate");
  dataset("f_e", log.f_e, 1, "rad", "baked CSEF at the executed posture (weighted rad)");
  dataset("interaction_force", log.force, 3, "N", "grasp force on the robot handle" + in);
  return ok;
}

}  // namespace csef::cli
