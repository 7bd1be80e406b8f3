#include "csef/fields/rula_optimum.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "csef/fields/rula_surrogate.hpp"

namespace csef::fields {
namespace {

using Joints = UpperLimb4::Joints;

struct Candidate {
  Joints q = Joints::Zero();
  double value = 0.0;  // surrogate
  double dist = 0.0;   // to the neutral posture, rad
};

class Search {
 public:
  Search(const UpperLimb4& model, const RulaOptions& options, const RulaOptimumSearch& s)
      : model_(model), options_(options), s_(s) {}

  Candidate eval(const Joints& q) const {
    Candidate c;
    c.q = q;
    // Inputs were validated up front, so this cannot fail; a failure would still be ranked
    // last rather than read.
    auto r = rula_surrogate(model_, q, options_);
    c.value = r ? r->value : HUGE_VAL;
    c.dist = (q - s_.neutral).norm();
    return c;
  }

  // Strictly lower, or a tie (within tolerance of the lowest value seen) closer to neutral.
  bool better(const Candidate& a, const Candidate& b, double lowest) const {
    if (a.value < b.value - s_.tie_tolerance) return true;
    return a.value <= lowest + s_.tie_tolerance && a.value <= b.value + s_.tie_tolerance &&
           a.dist < b.dist;
  }

  Candidate refine(Candidate cur, const Joints& lower, const Joints& upper) const {
    Joints step = (upper - lower) / static_cast<double>(s_.samples_per_axis - 1);
    double lowest = cur.value;
    while (step.maxCoeff() > s_.step_tolerance) {
      Candidate best = cur;
      bool moved = false;
      for (int i = 0; i < 4; ++i) {
        for (double sign : {-1.0, 1.0}) {
          Joints q = cur.q;
          q[i] = std::clamp(q[i] + sign * step[i], lower[i], upper[i]);
          if (q[i] == cur.q[i]) continue;
          const Candidate c = eval(q);
          if (better(c, best, lowest)) {
            best = c;
            moved = true;
          }
        }
      }
      if (moved) {
        cur = best;
        lowest = std::min(lowest, cur.value);
      } else {
        step *= 0.5;
      }
    }
    return cur;
  }

 private:
  const UpperLimb4& model_;
  const RulaOptions& options_;
  const RulaOptimumSearch& s_;
};

}  // namespace

Result<JointVector> assessor_optimum(const UpperLimb4& model, const JointVector& lower,
                                     const JointVector& upper, const RulaOptions& options,
                                     const RulaOptimumSearch& search) {
  if (lower.size() != 4 || upper.size() != 4)
    return make_error("assessor_optimum: the upper limb has 4 joints; limits must have 4 entries");
  if (!lower.allFinite() || !upper.allFinite())
    return make_error("assessor_optimum: joint limits must be finite");
  for (int i = 0; i < 4; ++i) {
    if (!(lower[i] <= upper[i]))
      return make_error("assessor_optimum: lower limit above upper limit for q" +
                        std::to_string(i + 1));
  }
  if (auto v = validate(options); !v) return make_error(v.error());
  if (search.samples_per_axis < 2 || search.seeds < 1 || !(search.tie_tolerance >= 0.0) ||
      !(search.step_tolerance > 0.0) || !search.neutral.allFinite())
    return make_error(
        "assessor_optimum: search needs samples_per_axis >= 2, seeds >= 1, tie_tolerance >= 0, "
        "step_tolerance > 0 and a finite neutral posture");

  const Joints lo = lower, hi = upper;
  const Search s(model, options, search);

  // Dense sampling.
  const int n = search.samples_per_axis;
  std::vector<Candidate> grid;
  grid.reserve(static_cast<std::size_t>(n) * n * n * n);
  Joints q;
  auto at = [&](int i, int k) {
    return lo[i] + (hi[i] - lo[i]) * static_cast<double>(k) / static_cast<double>(n - 1);
  };
  for (int a = 0; a < n; ++a) {
    q[0] = at(0, a);
    for (int b = 0; b < n; ++b) {
      q[1] = at(1, b);
      for (int c = 0; c < n; ++c) {
        q[2] = at(2, c);
        for (int d = 0; d < n; ++d) {
          q[3] = at(3, d);
          grid.push_back(s.eval(q));
        }
      }
    }
  }
  auto rank = [](const Candidate& x, const Candidate& y) {
    return x.value < y.value || (x.value == y.value && x.dist < y.dist);
  };
  const std::size_t k = std::min(grid.size(), static_cast<std::size_t>(search.seeds));
  std::partial_sort(grid.begin(), grid.begin() + static_cast<std::ptrdiff_t>(k), grid.end(), rank);
  grid.resize(k);
  grid.push_back(s.eval(search.neutral.cwiseMax(lo).cwiseMin(hi)));

  // Local refinement of every seed; the best refined candidate wins.
  Candidate best;
  bool have = false;
  for (const Candidate& seed : grid) {
    const Candidate c = s.refine(seed, lo, hi);
    if (!have || s.better(c, best, std::min(best.value, c.value))) {
      best = c;
      have = true;
    }
  }
  JointVector out(4);
  out = best.q;
  return out;
}

}  // namespace csef::fields
