#include "csef/fields/models/upper_limb4/ik_swivel.hpp"
#include "csef/fields/numbers.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Geometry>

#include "ik_line_search.hpp"

namespace csef::fields {
namespace {

// Returned by the arc objective outside the limits: Brent then simply avoids the point.
constexpr double kInfeasible = 1e300;
// Swivel-angle tolerances (rad): arc ends to 1e-12, so an end minimum is within ~1e-12 of
// exact; interior minima to 1e-8 (f_e is quadratic there: value error ~1e-16).
constexpr double kEndTol = 1e-12;
constexpr double kMinTol = 1e-8;
// Tolerance (weighted rad) of comparisons between sampled f_e values.
constexpr double kSampleTol = 1e-4;

// The representation of a revolute angle x (mod 2 pi) for limits [lo, hi] (hi - lo <= 2 pi):
// x is moved by a multiple of 2 pi into [lo - g, hi + g) with g = (2 pi - (hi - lo)) / 2,
// which puts the representation's 2 pi jump in the middle of the infeasible gap, as far
// from the limits as possible: q stays continuous along and just beyond every feasible arc.
double wrap_into(double x, double lo, double hi) noexcept {
  const double start = lo - 0.5 * (kTwoPi - (hi - lo));
  // Inputs are atan2 results shifted by at most pi: a couple of conditional steps beat
  // floor() here (the sweep calls this six times per sample).
  double y = x;
  while (y < start) y += kTwoPi;
  while (y >= start + kTwoPi) y -= kTwoPi;
  return y;
}

// Signed violation of a wrapped angle against [lo, hi]: continuous on the circle (both
// sides of the cut give g), <= 0 exactly inside.
double signed_violation(double x, double lo, double hi) noexcept {
  if (x < lo) return lo - x;
  if (x > hi) return x - hi;
  return -std::min(x - lo, hi - x);
}

Eigen::Vector3d local_hand(const ArmSegments& s, double q4) noexcept {
  const double th = q4 + kPi / 2.0;
  return {s.forearm * std::sin(th), 0.0, -s.upper_arm - s.forearm * std::cos(th)};
}

}  // namespace

SwivelSweep::SwivelSweep(int n, double max_joint_step)
    : max_joint_step_(std::max(max_joint_step, 0.01)) {
  n = std::clamp(n, kMinSwivelSamples, kMaxSwivelSamples);
  cos_.resize(static_cast<std::size_t>(n));
  sin_.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    cos_[static_cast<std::size_t>(i)] = std::cos(phi(i));
    sin_[static_cast<std::size_t>(i)] = std::sin(phi(i));
  }
}

double SwivelSweep::phi(int i) const noexcept {
  return kTwoPi * static_cast<double>(i) / static_cast<double>(cos_.size());
}

SwivelFamily::SwivelFamily(const UpperLimb4& arm, const Eigen::Vector3d& target,
                           double tol) noexcept {
  const ModelInfo& info = arm.info();
  lower_ = info.lower.head<3>();
  upper_ = info.upper.head<3>();
  Eigen::Vector3d t = target;
  if (arm.side() == Side::Left) t.y() = -t.y();  // solve the mirrored right arm
  const ArmSegments& seg = arm.segments();
  const double l1 = seg.upper_arm, l2 = seg.forearm;
  // |v| decreases with the flexion th = q4 + pi/2 on [0, pi]: the elbow limits give a shell.
  const double r_max = local_hand(seg, info.lower[3]).norm();
  const double r_min = local_hand(seg, info.upper[3]).norm();
  const double r = t.norm();
  if (!std::isfinite(r) || r < 1e-12 || r > r_max + tol || r < r_min - tol) return;
  const double rc = std::clamp(r, r_min, r_max);
  radial_error_ = r - rc;
  const double c = std::clamp((rc * rc - l1 * l1 - l2 * l2) / (2.0 * l1 * l2), -1.0, 1.0);
  q4_ = std::clamp(std::acos(c) - kPi / 2.0, info.lower[3], info.upper[3]);
  const Eigen::Vector3d v = local_hand(seg, q4_);
  const Eigen::Vector3d th = t / r;
  const Eigen::Matrix3d r0 =
      Eigen::Quaterniond::FromTwoVectors(v / v.norm(), th).normalized().toRotationMatrix();
  // Rodrigues: Rot(k, phi) R_0 = k k^T R_0 + cos(phi) (R_0 - k k^T R_0) + sin(phi) [k]x R_0.
  c_ = th * (th.transpose() * r0);
  d_ = r0 - c_;
  for (int j = 0; j < 3; ++j) b_.col(j) = th.cross(r0.col(j));
  reachable_ = true;
}

Eigen::Matrix3d SwivelFamily::rotation(double phi) const noexcept {
  return c_ + std::cos(phi) * d_ + std::sin(phi) * b_;
}

namespace {

// atan2 to ~1e-5 rad (a degree-9 odd minimax polynomial on [0, 1] plus octant folding),
// about 5x cheaper than std::atan2. Used only for the sweep's samples: every arc end and
// minimiser is recomputed with the exact decomposition and checked against the limits.
double atan2_approx(double y, double x) noexcept {
  const double ax = std::abs(x), ay = std::abs(y);
  const double mx = std::max(ax, ay), mn = std::min(ax, ay);
  if (mx == 0.0) return 0.0;
  const double t = mn / mx, t2 = t * t;
  double r =
      t * (0.9998660 + t2 * (-0.3302995 + t2 * (0.1801410 + t2 * (-0.0851330 + t2 * 0.0208351))));
  if (ay > ax) r = 0.5 * kPi - r;
  if (x < 0.0) r = kPi - r;
  return y < 0.0 ? -r : r;
}

}  // namespace

template <bool Approximate>
void SwivelFamily::decompose(double c, double s, Joints& q0, Joints& q1) const noexcept {
  // Only the entries the decomposition reads. R = R_x(a) R_y(b) R_z(c) has
  // R02 = sin b, R12 = -sin a cos b, R22 = cos a cos b; with a known, R_x(a)^T R =
  // R_y(b) R_z(c) gives sin c, cos c from its row 1 and cos b from its (2,2) entry. This
  // order stays accurate near the gimbal lock (cos b -> 0), unlike reading c from row 0.
  auto e = [&](int i, int j) { return c_(i, j) + c * d_(i, j) + s * b_(i, j); };
  auto at2 = [](double y, double x) { return Approximate ? atan2_approx(y, x) : std::atan2(y, x); };
  const double r02 = e(0, 2), r12 = e(1, 2), r22 = e(2, 2);
  const double r10 = e(1, 0), r11 = e(1, 1), r20 = e(2, 0), r21 = e(2, 1);
  const double n = std::sqrt(r12 * r12 + r22 * r22);
  double sa = 0.0, ca = 1.0, a = 0.0;
  if (n > 1e-300) {
    sa = -r12 / n;
    ca = r22 / n;
    a = at2(-r12, r22);
  }
  const double b = at2(r02, n);
  const double cc = at2(ca * r10 + sa * r20, ca * r11 + sa * r21);
  // Branch 0: (a, b, c); branch 1: (a + pi, pi - b, c + pi). q = (-a, -b, c).
  q0 << wrap_into(-a, lower_[0], upper_[0]), wrap_into(-b, lower_[1], upper_[1]),
      wrap_into(cc, lower_[2], upper_[2]), q4_;
  q1 << wrap_into(-a - kPi, lower_[0], upper_[0]), wrap_into(b - kPi, lower_[1], upper_[1]),
      wrap_into(cc + kPi, lower_[2], upper_[2]), q4_;
}

void SwivelFamily::joints_both(double c, double s, Joints& q0, Joints& q1,
                               bool approximate) const noexcept {
  if (approximate)
    decompose<true>(c, s, q0, q1);
  else
    decompose<false>(c, s, q0, q1);
}

SwivelFamily::Joints SwivelFamily::joints(int branch, double phi) const noexcept {
  Joints q0, q1;
  joints_both(std::cos(phi), std::sin(phi), q0, q1);
  return branch == 0 ? q0 : q1;
}

double SwivelFamily::margin(const Joints& q) const noexcept {
  double m = -kInf;
  for (int j = 0; j < 3; ++j) m = std::max(m, signed_violation(q[j], lower_[j], upper_[j]));
  return m;
}

int SwivelFamily::binding_joint(const Joints& q) const noexcept {
  int best = 0;
  double m = -kInf;
  for (int j = 0; j < 3; ++j) {
    const double v = signed_violation(q[j], lower_[j], upper_[j]);
    if (v > m) {
      m = v;
      best = j;
    }
  }
  return best;
}

namespace {

constexpr int kMaxRefinedSamples = 2 * kMaxSwivelSamples;

// The per-target working state of solve_swivel: the swivel samples (the uniform sweep plus
// refinements, increasing in [0, 2 pi)) with the margins and costs of both branches. On the
// stack: no allocation per target.
struct SweepSamples {
  int n = 0;
  std::array<double, kMaxRefinedSamples> phi;
  std::array<double, kMaxRefinedSamples> m[2];
  std::array<double, kMaxRefinedSamples> f[2];
  std::array<double, kMaxRefinedSamples> dq;  // joint step to the next sample (rad)

  std::size_t idx(int i) const noexcept {
    if (i >= 0 && i < n) return static_cast<std::size_t>(i);  // the common case: no division
    return static_cast<std::size_t>(((i % n) + n) % n);
  }
  /// phi of sample i for any integer i, unwrapped: phi(i + n) = phi(i) + 2 pi.
  double phi_at(int i) const noexcept {
    const int wraps = (i >= 0) ? i / n : -((-i + n - 1) / n);
    return phi[idx(i)] + kTwoPi * wraps;
  }
};

double circular_step(const SwivelFamily::Joints& a, const SwivelFamily::Joints& b) noexcept {
  double d = 0.0;
  // Both angles lie in one window of width 2 pi, so |a - b| < 2 pi: fold once (cheaper
  // than std::remainder, which dominated the sweep's profile).
  for (int j = 0; j < 3; ++j) {
    const double x = std::abs(a[j] - b[j]);
    d = std::max(d, x > kPi ? kTwoPi - x : x);
  }
  return d;
}

class ArcSolver {
 public:
  // The sweep's angles come in with the samples (SweepSamples::phi_at), so it needs no sweep.
  ArcSolver(const SwivelFamily& fam, const CsefDefinition* cost, const SweepSamples& s,
            SwivelSolution& out) noexcept
      : fam_(fam), cost_(cost), s_(s), out_(out), n_(s.n) {
    if (cost != nullptr) lipschitz_ = cost->weights.head(3).norm();
  }

  void branch(int b) noexcept {
    b_ = b;
    const auto& m = s_.m[b];
    int feasible = 0;
    for (int i = 0; i < n_; ++i) feasible += m[idx(i)] <= 0.0;
    if (feasible == n_) {
      add_arc(0.0, kTwoPi, true, 0, n_ - 1);
      return;
    }
    if (feasible > 0) {
      int start = 0;  // a feasible sample whose predecessor is infeasible
      while (start < n_ && !(m[idx(start)] <= 0.0 && m[idx(start - 1)] > 0.0)) ++start;
      for (int k = start; k < start + n_;) {
        if (!(m[idx(k)] <= 0.0)) {
          ++k;
          continue;
        }
        const int i0 = k;
        while (k + 1 < start + n_ && m[idx(k + 1)] <= 0.0) ++k;
        const int i1 = k;
        ++k;
        const double begin = illinois_boundary([this](double x) { return margin_at(x); },
                                               s_.phi_at(i0), s_.phi_at(i0 - 1), kEndTol);
        const double end = illinois_boundary([this](double x) { return margin_at(x); },
                                             s_.phi_at(i1), s_.phi_at(i1 + 1), kEndTol);
        add_arc(begin, end, false, i0, i1);
      }
    }
    // Narrow arcs between two infeasible samples: a local minimum of the sampled margin
    // that is positive but small against the margin's change to its neighbours may dip
    // below zero in between; minimise the margin there to find out.
    for (int i = 0; i < n_; ++i) {
      const double mi = m[idx(i)], ml = m[idx(i - 1)], mr = m[idx(i + 1)];
      if (!(mi > 0.0 && ml > 0.0 && mr > 0.0 && mi < ml && mi <= mr)) continue;
      // The margin is 1-Lipschitz in q (max-norm) and q moves at most ~the joint step
      // between samples, so only a margin below the neighbouring steps can hide an arc.
      const double reach = std::max(s_.dq[idx(i - 1)], s_.dq[idx(i)]);
      if (!(mi < 1.5 * reach + 1e-3)) continue;
      const auto [phi, mv] = brent_minimize([this](double x) { return margin_at(x); },
                                            s_.phi_at(i - 1), s_.phi_at(i + 1), 1e-12);
      if (!(mv <= 0.0)) continue;
      const double begin = illinois_boundary([this](double x) { return margin_at(x); }, phi,
                                             s_.phi_at(i - 1), kEndTol);
      const double end = illinois_boundary([this](double x) { return margin_at(x); }, phi,
                                           s_.phi_at(i + 1), kEndTol);
      add_arc(begin, end, false, 1, 0);  // no samples inside
    }
  }

 private:
  std::size_t idx(int i) const noexcept { return s_.idx(i); }

  double margin_at(double phi) const noexcept { return fam_.margin(fam_.joints(b_, phi)); }
  auto margin_fn() const noexcept {
    return [this](double phi) { return margin_at(phi); };
  }

  double cost_of(const SwivelFamily::Joints& q) const noexcept {
    if (cost_ == nullptr) return 0.0;
    const JointVector qv = q;
    return evaluate(*cost_, qv).value;
  }

  double cost_at(double phi) const noexcept {
    const SwivelFamily::Joints q = fam_.joints(b_, phi);
    return fam_.margin(q) > 0.0 ? kInfeasible : cost_of(q);
  }
  auto cost_fn() const noexcept {
    return [this](double phi) { return cost_at(phi); };
  }

  // A candidate minimiser; kept when feasible and strictly better.
  void consider(SwivelArc& arc, double phi, bool at_end) const noexcept {
    const SwivelFamily::Joints q = fam_.joints(b_, phi);
    if (fam_.margin(q) > 0.0) return;
    const double v = cost_of(q);
    if (v < arc.value) {
      arc.value = v;
      arc.phi = phi;
      arc.q = q;
      arc.active_joint = at_end ? fam_.binding_joint(q) : -1;
    }
  }

  // Samples i0..i1 (unwrapped indices; none when i0 > i1) lie inside [begin, end].
  void add_arc(double begin, double end, bool full, int i0, int i1) noexcept {
    if (out_.count >= kMaxSwivelArcs) {
      out_.overflow = true;
      return;
    }
    SwivelArc arc;
    arc.branch = b_;
    arc.begin = begin;
    arc.end = end;
    arc.full_circle = full;
    arc.value = kInf;
    double f_begin = kInf, f_end = kInf;  // the arc ends are the edge samples' neighbours
    if (!full) {
      f_begin = cost_fn()(begin);
      f_end = cost_fn()(end);
      consider(arc, begin, true);
      consider(arc, end, true);
    }
    if (cost_ != nullptr) {
      const auto& f = s_.f[b_];
      // Candidate brackets for Brent: every local minimum of the sampled sequence (arc
      // ends included as members of the sequence), each with a lower bound on f inside
      // it: f_e is L-Lipschitz in the max-norm of q (L = |w| over the shoulder joints)
      // and q moves at most ~dq between samples. Brackets are refined best bound first and
      // skipped once their bound cannot beat the arc's minimum so far (safety factor 1.5).
      struct Bracket {
        double lo, hi, bound;
      };
      std::array<Bracket, 32> br;
      int nb = 0;
      auto push = [&](double lo, double hi, double fmin, double dq) {
        const Bracket c{lo, hi, fmin - 1.5 * lipschitz_ * dq};
        if (nb < static_cast<int>(br.size())) {
          br[static_cast<std::size_t>(nb++)] = c;
        } else if (c.bound < arc.value) {  // full: refine at once, unpruned
          consider(arc, brent_minimize(cost_fn(), lo, hi, kMinTol).first, false);
        }
      };
      int best_k = i0;
      for (int k = i0; k <= i1; ++k) {
        const double fk = f[idx(k)];
        if (fk < f[idx(best_k)]) best_k = k;
        const double left = (k == i0 && !full) ? f_begin : f[idx(k - 1)];
        const double right = (k == i1 && !full) ? f_end : f[idx(k + 1)];
        // Compared with a tolerance: sampled values carry the approximate atan2's error
        // (~2e-5), and a minimum must not slip out of its bracket because of it.
        if (!(fk <= left + kSampleTol && fk <= right + kSampleTol)) continue;
        const double lo = (k == i0 && !full) ? begin : s_.phi_at(k - 1);
        const double hi = (k == i1 && !full) ? end : s_.phi_at(k + 1);
        push(lo, hi, fk, std::max(s_.dq[idx(k - 1)], s_.dq[idx(k)]));
      }
      // An arc end below its neighbouring sample: the true minimum may lie just inside
      // the end (Brent returns the end itself when f keeps decreasing up to it).
      if (!full && i0 <= i1) {
        if (f_begin < f[idx(i0)] + kSampleTol)
          push(begin, i0 < i1 ? s_.phi_at(i0 + 1) : end, f_begin, s_.dq[idx(i0 - 1)]);
        if (f_end < f[idx(i1)] + kSampleTol)
          push(i0 < i1 ? s_.phi_at(i1 - 1) : begin, end, f_end, s_.dq[idx(i1)]);
      }
      if (i0 <= i1) {
        consider(arc, s_.phi_at(best_k), false);
      } else {  // a narrow arc between two samples
        push(begin, end, std::min(f_begin, f_end), s_.dq[idx(i0)]);
      }
      std::sort(br.begin(), br.begin() + nb,
                [](const Bracket& x, const Bracket& y) { return x.bound < y.bound; });
      for (int i = 0; i < nb; ++i) {
        const Bracket& c = br[static_cast<std::size_t>(i)];
        if (!(c.bound < arc.value)) break;
        if (!cost_->signed_inside && arc.value <= 0.0) break;  // unsigned f_e >= 0: optimal
        consider(arc, brent_minimize(cost_fn(), c.lo, c.hi, kMinTol).first, false);
      }
    } else if (i0 <= i1) {
      consider(arc, s_.phi_at(i0), false);
    }
    if (!(arc.value < kInf)) return;  // rounding left no feasible point: not an arc
    out_.arcs[static_cast<std::size_t>(out_.count++)] = arc;
  }

  const SwivelFamily& fam_;
  const CsefDefinition* cost_;
  const SweepSamples& s_;
  SwivelSolution& out_;
  int n_;
  int b_ = 0;
  double lipschitz_ = 0.0;  // of f_e along the swivel, per rad of shoulder-joint motion
};

}  // namespace

void solve_swivel(const SwivelFamily& family, const SwivelSweep& sweep, const CsefDefinition* cost,
                  SwivelSolution& out) noexcept {
  out.reachable = false;
  out.count = 0;
  out.overflow = false;
  out.q4 = family.q4();
  if (!family.reachable()) return;
  SweepSamples s;
  const int n = sweep.size();
  SwivelFamily::Joints first = SwivelFamily::Joints::Zero(), last = first;
  auto push = [&](double phi, const SwivelFamily::Joints* qa) {
    // Samples are decomposed with the approximate atan2 (~1e-5 rad); within 1e-4 rad of a
    // limit they are redone exactly, so that every sample's feasibility is exact and the
    // arc-end searches start from a true sign change.
    SwivelFamily::Joints exact[2];
    const SwivelFamily::Joints* qs = qa;
    double mb[2] = {family.margin(qa[0]), family.margin(qa[1])};
    if (std::abs(mb[0]) < 1e-4 || std::abs(mb[1]) < 1e-4) {
      family.joints_both(std::cos(phi), std::sin(phi), exact[0], exact[1]);
      qs = exact;
      mb[0] = family.margin(exact[0]);
      mb[1] = family.margin(exact[1]);
    }
    const std::size_t k = static_cast<std::size_t>(s.n++);
    if (k == 0)
      first = qs[0];
    else
      s.dq[k - 1] = circular_step(last, qs[0]);
    last = qs[0];
    s.phi[k] = phi;
    for (int b = 0; b < 2; ++b) {
      const double m = mb[b];
      s.m[b][k] = m;
      double f = kInf;
      if (cost != nullptr && m <= 0.0) {
        const JointVector qv = qs[b];
        f = evaluate(*cost, qv).value;
      }
      s.f[b][k] = f;
    }
  };
  int reserve = n;  // uniform samples still to push: refinement never takes their room
  // Bisects (pa, pb) while the joint step exceeds the sweep's resolution, pushing the midpoints in
  // increasing order. Both branches share the step: branch 1 is branch 0 turned by pi in
  // q1 and q3 and reflected in q2.
  auto refine = [&](auto&& self, double pa, const SwivelFamily::Joints& qa, double pb,
                    const SwivelFamily::Joints& qb, int depth) -> void {
    if (depth >= 24 || s.n + reserve >= kMaxRefinedSamples ||
        circular_step(qa, qb) <= sweep.max_joint_step())
      return;
    const double pm = 0.5 * (pa + pb);
    SwivelFamily::Joints qm[2];
    family.joints_both(std::cos(pm), std::sin(pm), qm[0], qm[1], true);
    self(self, pa, qa, pm, qm[0], depth + 1);
    push(pm, qm);
    self(self, pm, qm[0], pb, qb, depth + 1);
  };
  SwivelFamily::Joints q[2], next[2];
  family.joints_both(sweep.cos(0), sweep.sin(0), q[0], q[1], true);
  for (int i = 0; i < n; ++i) {
    push(sweep.phi(i), q);
    --reserve;
    const int j = (i + 1) % n;
    family.joints_both(sweep.cos(j), sweep.sin(j), next[0], next[1], true);
    refine(refine, sweep.phi(i), q[0], sweep.phi(i + 1), next[0], 0);
    q[0] = next[0];
    q[1] = next[1];
  }
  s.dq[static_cast<std::size_t>(s.n - 1)] = circular_step(last, first);
  ArcSolver solver(family, cost, s, out);
  solver.branch(0);
  solver.branch(1);
  out.reachable = out.count > 0;
}

}  // namespace csef::fields
