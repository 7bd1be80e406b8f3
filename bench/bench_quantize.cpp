// bench_quantize: file size of baked fields stored exactly and in the lossy mode
// (formats::WriteOptions::quantize_error), with the largest difference it makes to the stored
// values and to the interpolated field (Hermite where the file has gradients), side by side
// in one run. The inputs are left untouched; the copies are written to a temporary directory.
//
//   bench_quantize FILE.h5 [FILE.h5 ...] [--error E ...]   (default errors 1e-5 1e-4)
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "csef/formats/hdf5_io.hpp"

namespace {

namespace fs = std::filesystem;
using csef::formats::FieldFile;

double max_interpolated_difference(const FieldFile& a, const FieldFile& b) {
  auto ga = csef::formats::to_runtime_grid(a), gb = csef::formats::to_runtime_grid(b);
  if (!ga || !gb) return NAN;
  if (a.gradient) {
    if (!ga->set_interpolation(csef::runtime::Interpolation::CubicHermite) ||
        !gb->set_interpolation(csef::runtime::Interpolation::CubicHermite)) {
      return NAN;
    }
  }
  std::mt19937_64 rng(7);
  std::vector<double> q(a.axes.size());
  double worst = 0.0;
  for (int i = 0; i < 100000; ++i) {
    for (std::size_t k = 0; k < q.size(); ++k) {
      const auto& ax = a.axes[k].axis;
      q[k] = std::uniform_real_distribution<double>(ax.min, ax.max)(rng);
    }
    double va = 0.0, vb = 0.0;
    ga->sample(q.data(), &va, nullptr);
    gb->sample(q.data(), &vb, nullptr);
    worst = std::max(worst, std::fabs(va - vb));
  }
  return worst;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> files;
  std::vector<double> errors;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--error" && i + 1 < argc) {
      errors.push_back(std::atof(argv[++i]));
    } else {
      files.push_back(a);
    }
  }
  if (files.empty()) {
    std::fprintf(stderr, "usage: bench_quantize FILE.h5 [FILE.h5 ...] [--error E ...]\n");
    return 2;
  }
  if (errors.empty()) errors = {1e-5, 1e-4};
  const fs::path tmp = fs::temp_directory_path() / ("bench_quantize." + std::to_string(getpid()));
  fs::create_directories(tmp);
  std::printf(
      "| file | nodes | raw | lossless | quantize_error | lossy | lossy/lossless | "
      "max stored value change | max interpolated change |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  int status = 0;
  for (const std::string& file : files) {
    auto field = csef::formats::read_field(file);
    if (!field) {
      std::fprintf(stderr, "bench_quantize: %s\n", field.error().c_str());
      status = 1;
      continue;
    }
    const std::string exact = (tmp / "exact.h5").string();
    if (auto w = csef::formats::write_field(exact, field.value()); !w) {
      std::fprintf(stderr, "bench_quantize: %s\n", w.error().c_str());
      status = 1;
      continue;
    }
    auto sizes = csef::formats::file_sizes(exact);
    const double raw = sizes ? static_cast<double>(sizes->raw_bytes) : NAN;
    const double lossless = static_cast<double>(fs::file_size(exact));
    for (double e : errors) {
      csef::formats::WriteOptions options;
      options.quantize_error = e;
      const std::string lossy = (tmp / "lossy.h5").string();
      if (auto w = csef::formats::write_field(lossy, field.value(), options); !w) {
        std::fprintf(stderr, "bench_quantize: %s\n", w.error().c_str());
        status = 1;
        continue;
      }
      auto back = csef::formats::read_field(lossy);
      if (!back) {
        std::fprintf(stderr, "bench_quantize: %s\n", back.error().c_str());
        status = 1;
        continue;
      }
      double stored = 0.0;
      for (std::size_t i = 0; i < field->value.data.size(); ++i) {
        stored = std::max(stored, std::fabs(static_cast<double>(back->value.data[i]) -
                                            static_cast<double>(field->value.data[i])));
      }
      const double size = static_cast<double>(fs::file_size(lossy));
      std::printf(
          "| %s | %zu | %.2f MiB | %.2f MiB (%.2fx) | %g | %.2f MiB (%.2fx) | %.2f | %.2g | %.2g "
          "|\n",
          fs::path(file).filename().c_str(), field->node_count(), raw / 1048576.0,
          lossless / 1048576.0, raw / lossless, e, size / 1048576.0, raw / size, size / lossless,
          stored, max_interpolated_difference(field.value(), back.value()));
    }
  }
  fs::remove_all(tmp);
  return status;
}
