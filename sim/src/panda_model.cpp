// The Panda as a KDL chain. docs/simulation.md, section 1, explains the segment layout.
#include "csef/sim/panda_model.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include <Eigen/Cholesky>
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <kdl/rotationalinertia.hpp>
#include <kdl/segment.hpp>

#include "kdl_convert.hpp"

namespace csef::sim {

using detail::to_eigen;
using detail::to_kdl;

namespace {

constexpr double kPi = std::numbers::pi;

// Franka's modified (Craig) DH table: a (m), d (m), alpha (rad) of joints 1..7 and the
// flange (docs/simulation.md, section 1).
struct Dh {
  double a, d, alpha;
};
constexpr std::array<Dh, 8> kDh = {{{0.0, 0.333, 0.0},
                                    {0.0, 0.0, -kPi / 2},
                                    {0.0, 0.316, kPi / 2},
                                    {0.0825, 0.0, kPi / 2},
                                    {-0.0825, 0.384, -kPi / 2},
                                    {0.0, 0.0, kPi / 2},
                                    {0.088, 0.0, kPi / 2},
                                    {0.0, 0.107, 0.0}}};

// Gaz et al. 2019, identified inertial parameters: mass (kg), centre of mass in link frame
// (m), inertia about the centre of mass (kg m^2) in their order xx, xy, xz, yy, yz, zz.
struct GazLink {
  double m;
  double cx, cy, cz;
  double xx, xy, xz, yy, yz, zz;
};
constexpr std::array<GazLink, 8> kGaz = {{
    {4.970684, 0.003875, 0.002081, -0.04762, 0.70337, -0.00013900, 0.0067720, 0.70661, 0.019169,
     0.0091170},
    {0.646926, -0.003141, -0.02872, 0.003495, 0.0079620, -0.0039250, 0.010254, 0.028110, 0.00070400,
     0.025995},
    {3.228604, 0.027518, 0.039252, -0.066502, 0.037242, -0.0047610, -0.011396, 0.036155, -0.012805,
     0.010830},
    {3.587895, -0.05317, 0.104419, 0.027454, 0.025853, 0.0077960, -0.0013320, 0.019552, 0.0086410,
     0.028323},
    {1.225946, -0.011953, 0.041065, -0.038437, 0.035549, -0.0021170, -0.0040370, 0.029474,
     0.00022900, 0.0086270},
    {1.666555, 0.060149, -0.014117, -0.010517, 0.0019640, 0.00010900, -0.0011580, 0.0043540,
     0.00034100, 0.0054330},
    {0.735522, 0.010517, -0.004252, 0.061597, 0.012516, -0.00042800, -0.0011960, 0.010027,
     -0.00074100, 0.0048150},
    // The Franka Hand in the flange frame (Franka's documented end-effector load).
    {0.73, -0.01, 0.0, 0.03, 0.001, 0.0, 0.0, 0.0025, 0.0, 0.0017},
}};

// Gaz et al. 2019, friction parameters per joint.
constexpr std::array<double, 7> kPhi1 = {0.54615, 0.87224, 0.64068, 1.2794,
                                         0.83904, 0.30301, 0.56489};
constexpr std::array<double, 7> kPhi2 = {5.1181, 9.0657, 10.136, 5.5903, 8.3469, 17.133, 10.336};
constexpr std::array<double, 7> kPhi3 = {0.039533, 0.025882,  -0.04607, 0.036194,
                                         0.026226, -0.021047, 0.0035526};

KDL::RigidBodyInertia kdl_inertia(const LinkInertia& l) {
  const Eigen::Matrix3d& i = l.inertia;
  // KDL's argument order is (Ixx, Iyy, Izz, Ixy, Ixz, Iyz), not Gaz's.
  return KDL::RigidBodyInertia(
      l.mass, KDL::Vector(l.com.x(), l.com.y(), l.com.z()),
      KDL::RotationalInertia(i(0, 0), i(1, 1), i(2, 2), i(0, 1), i(0, 2), i(1, 2)));
}

}  // namespace

Eigen::Isometry3d PandaModelOptions::default_flange_to_ee() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(-kPi / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() = Eigen::Vector3d(0.0, 0.0, 0.1034);
  return t;
}

LinkInertia panda_link_inertia(int link) {
  const GazLink& g = kGaz.at(static_cast<std::size_t>(link - 1));
  LinkInertia l{g.m, Eigen::Vector3d(g.cx, g.cy, g.cz), Eigen::Matrix3d::Zero()};
  l.inertia << g.xx, g.xy, g.xz, g.xy, g.yy, g.yz, g.xz, g.yz, g.zz;
  return l;
}

Vector7 panda_friction(const Vector7& dq) noexcept {
  Vector7 tau;
  for (int i = 0; i < 7; ++i) {
    const auto k = static_cast<std::size_t>(i);
    tau(i) = kPhi1[k] / (1.0 + std::exp(-kPhi2[k] * (dq(i) + kPhi3[k]))) -
             kPhi1[k] / (1.0 + std::exp(-kPhi2[k] * kPhi3[k]));
  }
  return tau;
}

// Segment layout. KDL applies a segment's joint at the segment's root, then its tip frame;
// Craig's T_{i-1,i} = RotX(alpha_i) TransX(a_i) RotZ(theta_i) TransZ(d_i) has the joint in
// the middle. So: segment 0 is fixed with tip DH_1 (theta = 0); segment i = 1..6 turns
// about z (joint i, arriving at Craig frame i) and has tip DH_{i+1}; segment 7 turns about
// z (joint 7) with tip the flange TransZ(0.107); segment 8 is the fixed flange-to-EE
// transform. Link i's inertia is given in frame i, KDL wants it in segment i's tip frame:
// I_tip = tip_i^-1 * I_i.
struct PandaModel::Impl {
  PandaModelOptions options;
  KDL::Chain chain;
  std::array<KDL::Frame, 8> tip{};  // tip frame of segment i relative to Craig frame i
  std::array<LinkInertia, 8> links{};
  std::unique_ptr<KDL::ChainDynParam> dyn;
  std::unique_ptr<KDL::ChainFkSolverPos_recursive> fk;
  std::unique_ptr<KDL::ChainJntToJacSolver> jac;
  // Scratch, sized once.
  KDL::JntArray q{7}, dq{7}, out{7};
  KDL::JntSpaceInertiaMatrix m{7};
  KDL::Jacobian j{7};
  std::vector<KDL::Frame> frames;  // every segment's tip frame, for ee_kinematics()

  void set(const Vector7& v, KDL::JntArray& a) const noexcept {
    for (int i = 0; i < 7; ++i) a(static_cast<unsigned>(i)) = v(i);
  }
  Vector7 get(const KDL::JntArray& a) const noexcept {
    Vector7 v;
    for (int i = 0; i < 7; ++i) v(i) = a(static_cast<unsigned>(i));
    return v;
  }
};

Result<PandaModel> PandaModel::create(const PandaModelOptions& options) {
  if (!options.gravity.allFinite() || !options.flange_to_ee.matrix().allFinite())
    return make_error("panda model: gravity and flange_to_ee must be finite");
  auto impl = std::make_unique<Impl>();
  impl->options = options;
  for (int i = 0; i < 8; ++i) impl->links[static_cast<std::size_t>(i)] = panda_link_inertia(i + 1);

  auto dh = [](std::size_t i) {
    return KDL::Frame::DH_Craig1989(kDh[i].a, kDh[i].alpha, kDh[i].d, 0.0);
  };
  impl->chain.addSegment(KDL::Segment("base", KDL::Joint(KDL::Joint::Fixed), dh(0)));
  for (std::size_t i = 1; i <= 7; ++i) {
    const KDL::Frame tip = dh(i);  // i = 7: the flange, DH row 8
    impl->tip[i] = tip;
    KDL::RigidBodyInertia inertia = tip.Inverse() * kdl_inertia(impl->links[i - 1]);
    if (i == 7 && options.with_hand) inertia = inertia + kdl_inertia(impl->links[7]);
    impl->chain.addSegment(
        KDL::Segment("link" + std::to_string(i), KDL::Joint(KDL::Joint::RotZ), tip, inertia));
  }
  impl->chain.addSegment(
      KDL::Segment("ee", KDL::Joint(KDL::Joint::Fixed), to_kdl(options.flange_to_ee)));
  const KDL::Vector g(options.gravity.x(), options.gravity.y(), options.gravity.z());
  impl->dyn = std::make_unique<KDL::ChainDynParam>(impl->chain, g);
  impl->fk = std::make_unique<KDL::ChainFkSolverPos_recursive>(impl->chain);
  impl->jac = std::make_unique<KDL::ChainJntToJacSolver>(impl->chain);
  impl->frames.resize(impl->chain.getNrOfSegments());
  return PandaModel(std::move(impl));
}

PandaModel::PandaModel(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
PandaModel::PandaModel(PandaModel&&) noexcept = default;
PandaModel& PandaModel::operator=(PandaModel&&) noexcept = default;
PandaModel::~PandaModel() = default;

const PandaModelOptions& PandaModel::options() const noexcept { return impl_->options; }

Matrix7 PandaModel::mass(const Vector7& q) const noexcept {
  impl_->set(q, impl_->q);
  impl_->dyn->JntToMass(impl_->q, impl_->m);
  Matrix7 m = impl_->m.data;
  return 0.5 * (m + m.transpose());  // exact symmetry for the Cholesky factorisation
}

Vector7 PandaModel::coriolis(const Vector7& q, const Vector7& dq) const noexcept {
  impl_->set(q, impl_->q);
  impl_->set(dq, impl_->dq);
  impl_->dyn->JntToCoriolis(impl_->q, impl_->dq, impl_->out);
  return impl_->get(impl_->out);
}

Vector7 PandaModel::gravity(const Vector7& q) const noexcept {
  impl_->set(q, impl_->q);
  impl_->dyn->JntToGravity(impl_->q, impl_->out);
  return impl_->get(impl_->out);
}

Eigen::Isometry3d PandaModel::flange_pose(const Vector7& q) const noexcept {
  impl_->set(q, impl_->q);
  KDL::Frame f;
  impl_->fk->JntToCart(impl_->q, f, 8);  // base + 7 links: the tip of segment 7
  return to_eigen(f);
}

Eigen::Isometry3d PandaModel::ee_pose(const Vector7& q) const noexcept {
  impl_->set(q, impl_->q);
  KDL::Frame f;
  impl_->fk->JntToCart(impl_->q, f);
  return to_eigen(f);
}

Eigen::Isometry3d PandaModel::link_pose(const Vector7& q, int link) const noexcept {
  impl_->set(q, impl_->q);
  KDL::Frame f;
  impl_->fk->JntToCart(impl_->q, f, link + 1);
  return to_eigen(f * impl_->tip[static_cast<std::size_t>(link)].Inverse());
}

Jacobian6x7 PandaModel::zero_jacobian(const Vector7& q) const noexcept {
  impl_->set(q, impl_->q);
  impl_->jac->JntToJac(impl_->q, impl_->j);
  return impl_->j.data;
}

void PandaModel::ee_kinematics(const Vector7& q, Eigen::Isometry3d& ee,
                               Jacobian6x7& j) const noexcept {
  Impl& m = *impl_;
  m.set(q, m.q);
  m.fk->JntToCart(m.q, m.frames);
  ee = to_eigen(m.frames.back());
  const KDL::Vector p_ee = m.frames.back().p;
  // Joint i turns segment i (1..7) about z of its root frame, the tip frame of segment i-1.
  for (std::size_t i = 1; i <= 7; ++i) {
    const KDL::Frame& root = m.frames[i - 1];
    const KDL::Vector z = root.M.UnitZ();
    const KDL::Vector v = z * (p_ee - root.p);
    const int c = static_cast<int>(i - 1);
    j.col(c) << v.x(), v.y(), v.z(), z.x(), z.y(), z.z();
  }
}

double PandaModel::kinetic_energy(const Vector7& q, const Vector7& dq) const noexcept {
  return 0.5 * dq.dot(mass(q) * dq);
}

double PandaModel::potential_energy(const Vector7& q) const noexcept {
  double v = 0.0;
  for (int i = 1; i <= 7; ++i) {
    const LinkInertia& l = impl_->links[static_cast<std::size_t>(i - 1)];
    v -= l.mass * impl_->options.gravity.dot(link_pose(q, i) * l.com);
  }
  if (impl_->options.with_hand) {
    const LinkInertia& h = impl_->links[7];
    v -= h.mass * impl_->options.gravity.dot(flange_pose(q) * h.com);
  }
  return v;
}

Vector7 PandaModel::acceleration(const Vector7& q, const Vector7& dq,
                                 const Vector7& tau) const noexcept {
  const Vector7 rhs = tau - coriolis(q, dq) - gravity(q);
  return mass(q).llt().solve(rhs);
}

}  // namespace csef::sim
