// Mean and sample standard deviation of a measure over trials, as the simulation's summaries
// print them ("mean +- sd", the paper's Table II).
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "number_text.hpp"

namespace csef::cli {

struct SampleStat {
  std::vector<double> v;
  double mean() const {
    double s = 0;
    for (double x : v) s += x;
    return v.empty() ? 0.0 : s / static_cast<double>(v.size());
  }
  /// With n - 1 (Bessel); 0 for fewer than two values.
  double sd() const {
    if (v.size() < 2) return 0.0;
    const double m = mean();
    double s = 0;
    for (double x : v) s += (x - m) * (x - m);
    return std::sqrt(s / static_cast<double>(v.size() - 1));
  }
  /// "mean +- sd" with `p` digits after the point.
  std::string pm(int p = 3) const { return num(mean(), p) + " +- " + num(sd(), p); }
};

}  // namespace csef::cli
