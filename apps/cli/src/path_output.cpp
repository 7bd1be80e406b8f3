#include "csef/cli/path_output.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include <hdf5.h>
#include <hdf5_hl.h>

namespace csef::cli {

std::string path_csv_header(int dof, int task_dim) {
  std::string h = "t";
  for (int j = 0; j < dof; ++j) h += ",q" + std::to_string(j + 1);
  static const char* const axes[] = {"x", "y", "z"};
  for (int i = 0; i < task_dim; ++i) h += std::string(",") + axes[i];
  return h + ",f_e";
}

std::string path_csv_rows(const planner::Plan& plan, const std::string& prefix) {
  std::ostringstream o;
  o.precision(10);
  for (std::size_t k = 0; k < plan.size(); ++k) {
    o << prefix << (k < plan.time.size() ? plan.time[k] : 0.0);
    for (Eigen::Index j = 0; j < plan.q[k].size(); ++j) o << "," << plan.q[k][j];
    for (Eigen::Index i = 0; i < plan.hand[k].size(); ++i) o << "," << plan.hand[k][i];
    o << "," << plan.f_e[k] << "\n";
  }
  return o.str();
}

Result<void> write_text_to(const std::string& path, const std::string& text,
                           const std::string& what) {
  // O_EXCL semantics are not needed: a staged name is fresh, and a scratch name belongs to
  // this process (its pid is in the name).
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return make_error(what + ": cannot write: " + std::strerror(errno));
  const bool wrote = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const int err = errno;
  const bool closed = std::fclose(f) == 0;
  if (!wrote || !closed)
    return make_error(what + ": write failed: " + std::strerror(wrote ? errno : err));
  return {};
}

Result<void> write_text_file(metadata::ProductFiles& files, const std::string& path,
                             const std::string& text) {
  Result<std::string> staged = files.stage(path);
  if (!staged) return make_error(staged.error());
  return write_text_to(staged.value(), text, path);
}

Result<void> write_text_file(const std::string& path, const std::string& text) {
  metadata::ProductFiles files;
  if (Result<void> w = write_text_file(files, path, text); !w) return w;
  return files.commit();
}

Result<void> write_path_csv(metadata::ProductFiles& files, const std::string& path,
                            const planner::Plan& plan, int dof, int task_dim) {
  return write_text_file(files, path, path_csv_header(dof, task_dim) + "\n" + path_csv_rows(plan));
}

Result<void> write_path_hdf5(metadata::ProductFiles& files, const std::string& path,
                             const planner::Plan& plan, int dof, int task_dim) {
  Result<std::string> staged = files.stage(path);
  if (!staged) return make_error(staged.error());
  H5E_auto2_t old_func = nullptr;
  void* old_data = nullptr;
  H5Eget_auto2(H5E_DEFAULT, &old_func, &old_data);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors become messages, not stderr dumps
  // Built in memory (the core driver without a backing store) and written by csef: HDF5
  // never meets an I/O error (a full disk), which its shutdown does not survive.
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  bool ok = fapl >= 0 && H5Pset_fapl_core(fapl, 64 * 1024, 0) >= 0;
  const hid_t f = ok ? H5Fcreate(staged->c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl) : -1;
  if (fapl >= 0) H5Pclose(fapl);
  ok = ok && f >= 0;
  const auto n = static_cast<hsize_t>(plan.size());
  std::vector<double> t(plan.size(), 0.0), q(plan.size() * dof), hand(plan.size() * task_dim);
  for (std::size_t k = 0; k < plan.size(); ++k) {
    if (k < plan.time.size()) t[k] = plan.time[k];
    for (int j = 0; j < dof; ++j) q[k * dof + j] = plan.q[k][j];
    for (int i = 0; i < task_dim; ++i) hand[k * task_dim + i] = plan.hand[k][i];
  }
  auto dataset = [&](const char* name, const std::vector<double>& data, hsize_t cols,
                     const char* units, const char* long_name) {
    if (!ok) return;
    const hsize_t dims[2] = {n, cols};
    ok = H5LTmake_dataset_double(f, name, cols == 1 ? 1 : 2, dims, data.data()) >= 0 &&
         H5LTset_attribute_string(f, name, "units", units) >= 0 &&
         H5LTset_attribute_string(f, name, "long_name", long_name) >= 0;
  };
  dataset("time", t, 1, "s", "time stamp of the waypoint");
  dataset("q", q, static_cast<hsize_t>(dof), "rad", "joint path q_k");
  dataset("hand", hand, static_cast<hsize_t>(task_dim), "m", "hand path p0 + FK(q_k), task frame");
  dataset("f_e", plan.f_e, 1, "rad", "ergonomic field along the path (the planner's field)");
  if (ok) {
    std::vector<int> jumps = plan.branch_jumps;
    const hsize_t dims[1] = {static_cast<hsize_t>(jumps.size())};
    if (jumps.empty()) jumps.push_back(0);  // a valid pointer for an empty dataset
    ok = H5LTmake_dataset_int(f, "branch_jumps", 1, dims, jumps.data()) >= 0 &&
         H5LTset_attribute_string(f, "/", "planner", plan.planner.c_str()) >= 0 &&
         H5LTset_attribute_string(f, "/", "status", planner::to_string(plan.status)) >= 0 &&
         H5LTset_attribute_string(f, "/", "message", plan.message.c_str()) >= 0;
  }
  std::string image;
  if (ok && H5Fflush(f, H5F_SCOPE_GLOBAL) >= 0) {
    const ssize_t size = H5Fget_file_image(f, nullptr, 0);
    ok = size > 0;
    if (ok) {
      image.resize(static_cast<std::size_t>(size));
      ok = H5Fget_file_image(f, image.data(), image.size()) == size;
    }
  } else {
    ok = false;
  }
  if (f >= 0) ok = H5Fclose(f) >= 0 && ok;
  H5Eset_auto2(H5E_DEFAULT, old_func, old_data);
  if (!ok) return make_error(path + ": cannot build the HDF5 file");
  return write_text_to(staged.value(), image, path);
}

}  // namespace csef::cli
