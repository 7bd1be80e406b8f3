// The in-memory HDF5 files that the commands write (hdf5_image.hpp: path files, trial logs):
// what is written reads back, an empty dataset included, and the same content gives the same
// bytes a second later, because no object records the time it was written.
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <hdf5.h>
#include <hdf5_hl.h>

#include "cli_harness.hpp"
#include "hdf5_image.hpp"

using namespace csef;

namespace {

// A file with every kind of object the commands write: datasets of doubles (1-D, 2-D) and
// ints (one empty), a group holding a dataset, string attributes.
bool fill(hid_t f) {
  const std::vector<double> x = {1.0, 2.5, -3.0, 4.0, 5.0, 6.0};
  const std::vector<int> n = {3, 0, 7};
  bool ok = study::write_double_dataset(f, "x", x.data(), 3, 2, "m", "a 3 x 2 table") &&
            study::write_double_dataset(f, "t", x.data(), 6, 1, "s", "a column") &&
            study::write_int_dataset(f, "n", n.data(), 3) &&
            study::write_int_dataset(f, "empty", nullptr, 0) &&
            H5LTset_attribute_string(f, "/", "status", "reached") >= 0;
  const hid_t g = study::create_group(f, "left");
  ok = ok && g >= 0 && study::write_double_dataset(g, "f_e", x.data(), 2, 1, "rad", "two values");
  if (g >= 0) ok = H5Gclose(g) >= 0 && ok;
  return ok;
}

}  // namespace

TEST_CASE("in-memory HDF5 outputs read back and repeat byte for byte", "[cli][hdf5]") {
  Result<std::string> a = study::build_hdf5_image(fill, "a.h5");
  REQUIRE(a.ok());
  // Past the next whole second: HDF5 object times have a resolution of one second.
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  Result<std::string> b = study::build_hdf5_image(fill, "a.h5");
  REQUIRE(b.ok());
  CHECK(a.value() == b.value());

  const auto dir = test::scratch_dir("hdf5_image");
  const std::string path = (dir / "a.h5").string();
  {
    std::ofstream out(path, std::ios::binary);
    out << a.value();
  }
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(f >= 0);
  hsize_t dims[2] = {9, 9};
  REQUIRE(H5LTget_dataset_info(f, "x", dims, nullptr, nullptr) >= 0);
  CHECK((dims[0] == 3 && dims[1] == 2));
  std::vector<double> x(6);
  REQUIRE(H5LTread_dataset_double(f, "x", x.data()) >= 0);
  CHECK(x == std::vector<double>{1.0, 2.5, -3.0, 4.0, 5.0, 6.0});
  std::vector<int> n(3);
  REQUIRE(H5LTread_dataset_int(f, "n", n.data()) >= 0);
  CHECK(n == std::vector<int>{3, 0, 7});
  REQUIRE(H5LTget_dataset_info(f, "empty", dims, nullptr, nullptr) >= 0);
  CHECK(dims[0] == 0);
  std::vector<double> fe(2);
  REQUIRE(H5LTread_dataset_double(f, "left/f_e", fe.data()) >= 0);
  CHECK(fe == std::vector<double>{1.0, 2.5});
  char units[8] = {};
  REQUIRE(H5LTget_attribute_string(f, "t", "units", units) >= 0);
  CHECK(std::string(units) == "s");
  H5Fclose(f);
}
