// The Panda as a KDL chain. docs/simulation.md, section 1, explains the segment layout.
#include "csef/sim/panda_model.hpp"

#include <array>
#include <cmath>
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

#include "csef/robot/panda_dh.hpp"
#include "kdl_convert.hpp"

namespace csef::sim {

using detail::to_eigen;
using detail::to_kdl;

namespace {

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
  t.linear() =
      Eigen::AngleAxisd(robot::kPandaHandTcpYaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() = Eigen::Vector3d(0.0, 0.0, robot::kPandaHandTcpOffset);
  return t;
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

  // Rows 0..6 the joints' (csef::robot's table), row 7 the flange.
  auto dh = [](std::size_t i) {
    const robot::PandaDhRow& r =
        i < robot::kPandaDh.size() ? robot::kPandaDh[i] : robot::kPandaFlangeDh;
    return KDL::Frame::DH_Craig1989(r.a, r.alpha, r.d, 0.0);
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
