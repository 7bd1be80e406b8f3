// The trial-log writer shared by every `csef simulate` scenario (trial_log_file.hpp): a
// hand-made three-tick log read back with raw HDF5 calls, value for value, and the frame
// attribute (the scenarios' own logs: test_simulate_cli.cpp, test_cocarrying_cli.cpp).
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include <hdf5.h>
#include <hdf5_hl.h>

#include "cli_harness.hpp"
#include "hdf5_attribute.hpp"
#include "trial_log_file.hpp"

using namespace csef;

namespace {

std::vector<double> trial_log_doubles(hid_t loc, const char* name) {
  int rank = 0;
  if (H5LTget_dataset_ndims(loc, name, &rank) < 0) return {};
  hsize_t dims[2] = {1, 1};
  H5LTget_dataset_info(loc, name, dims, nullptr, nullptr);
  std::vector<double> v(static_cast<std::size_t>(dims[0] * (rank == 2 ? dims[1] : 1)));
  H5LTread_dataset_double(loc, name, v.data());
  return v;
}

}  // namespace

TEST_CASE("write_trial_log stores every tick with units and the frame", "[sim][cli]") {
  sim::TrialLog log;
  for (int k = 0; k < 3; ++k) {
    log.time.push_back(0.001 * k);
    log.q.push_back(sim::Vector7::Constant(k + 0.5));
    log.dq.push_back(sim::Vector7::Constant(-k));
    log.tau.push_back(sim::Vector7::LinSpaced(1.0, 7.0) * k);
    log.reference.emplace_back(k, 10.0 + k, 20.0 + k);
    log.ee.emplace_back(-k, 0.0, 1.0);
    log.hand.emplace_back(0.1 * k, 0.2 * k, 0.3 * k);
    log.q_human.push_back(sim::Vector4(1, 2, 3, 4) * k);
    log.q_planned.push_back(sim::Vector4::Constant(7.0 - k));
    log.rula.push_back(3 + k);
    log.surrogate.push_back(2.5 + k);
    log.f_e.push_back(0.25 * k);
    log.force.emplace_back(k, -k, 2.0 * k);
  }
  const auto dir = test::scratch_dir("trial_log");
  const std::string path = (dir / "log.h5").string();
  const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  REQUIRE(f >= 0);
  const hid_t g = H5Gcreate2(f, "left", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  REQUIRE(g >= 0);
  CHECK(study::write_trial_log(g, log, study::LogFrame::World, Eigen::Isometry3d::Identity()));
  H5Gclose(g);
  H5Fclose(f);

  CHECK(test::hdf5_string_attribute(path, "left", "frame") == "world");
  CHECK(test::hdf5_string_attribute(path, "left/hand", "units") == "m");
  CHECK(test::hdf5_string_attribute(path, "left/hand", "long_name") ==
        "human hand position, world frame");
  CHECK(test::hdf5_string_attribute(path, "left/robot_dq", "units") == "rad/s");
  const hid_t r = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(r >= 0);
  CHECK(trial_log_doubles(r, "left/time") == std::vector<double>{0.0, 0.001, 0.002});
  const std::vector<double> tau = trial_log_doubles(r, "left/robot_tau");
  REQUIRE(tau.size() == 21);
  CHECK(tau[7 * 2 + 6] == 14.0);  // tick 2, joint 7: 7 * 2
  const std::vector<double> reference = trial_log_doubles(r, "left/reference");
  CHECK(reference == std::vector<double>{0, 10, 20, 1, 11, 21, 2, 12, 22});
  CHECK(trial_log_doubles(r, "left/human_q")[4 * 1 + 2] == 3.0);
  CHECK(trial_log_doubles(r, "left/rula") == std::vector<double>{3, 4, 5});
  CHECK(trial_log_doubles(r, "left/interaction_force") ==
        std::vector<double>{0, 0, 0, 1, -1, 2, 2, -2, 4});
  H5Fclose(r);
}
