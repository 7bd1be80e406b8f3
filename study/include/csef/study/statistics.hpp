// The statistics a study reports: the mean and sample standard deviation of a measure over
// trials ("mean +- sd", as the paper's Table II prints them), the median, and the 95 % Wilson
// score interval of a success rate (Table I's random cases).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "csef/study/number_text.hpp"

namespace csef::study {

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

/// The upper median (the element at n / 2 of the sorted values); 0 for none.
inline double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

/// The 95 % Wilson score interval of k successes in n trials (Wilson 1927); [0, 1] for n = 0.
inline std::pair<double, double> wilson(int k, int n) {
  if (n == 0) return {0.0, 1.0};
  const double z = 1.959963984540054, p = static_cast<double>(k) / n, z2n = z * z / n;
  const double centre = (p + z2n / 2) / (1 + z2n);
  const double half = z * std::sqrt(p * (1 - p) / n + z2n / (4.0 * n)) / (1 + z2n);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

}  // namespace csef::study
