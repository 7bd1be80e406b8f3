// The 4-DoF upper limb as a KDL chain. docs/simulation.md, section 2.
#include "csef/sim/human_arm.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include <Eigen/Cholesky>
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <kdl/rotationalinertia.hpp>
#include <kdl/segment.hpp>

#include "csef/fields/anthropometry.hpp"
#include "kdl_convert.hpp"

namespace csef::sim {

namespace {

// Winter's segment fractions (fields/anthropometry.hpp, docs/conventions.md section 3):
// segment mass / body mass, centre of mass from the proximal end / segment length, radius
// of gyration about the centre of mass / segment length; segment lengths / body height.
namespace winter = fields::anthropometry;
constexpr double kMassUpperArm = winter::kUpperArm.mass, kMassForearm = winter::kForearm.mass,
                 kMassHand = winter::kHand.mass;
constexpr double kComUpperArm = winter::kUpperArm.com, kComForearm = winter::kForearm.com,
                 kComHand = winter::kHand.com;
constexpr double kGyrUpperArm = winter::kUpperArm.gyration,
                 kGyrForearm = winter::kForearm.gyration, kGyrHand = winter::kHand.gyration;
constexpr double kLenForearm = winter::kForearm.length, kLenHand = winter::kHand.length,
                 kLenGrasp = winter::kGraspLength;  // of H
// Winter gives no axial radius of gyration; a slender segment's is small. Assumed.
constexpr double kGyrAxial = 0.1;

// Inertia of a slender segment about its centre of mass, axis along z (kg m^2).
KDL::RotationalInertia rod(double m, double length, double gyration) {
  const double t = m * std::pow(gyration * length, 2);
  const double a = m * std::pow(kGyrAxial * length, 2);
  return KDL::RotationalInertia(t, t, a, 0, 0, 0);
}

}  // namespace

struct HumanArm::Impl {
  HumanArmOptions options;
  fields::UpperLimb4 arm;
  KDL::Chain chain;
  std::unique_ptr<KDL::ChainDynParam> dyn;
  std::unique_ptr<KDL::ChainFkSolverPos_recursive> fk;
  std::unique_ptr<KDL::ChainJntToJacSolver> jac;
  std::array<double, 3> masses{};
  std::array<double, 3> com_from_elbow{};  // forearm and hand along the forearm (m); [0]: L1 frac
  KDL::JntArray q{4}, dq{4}, out{4};
  KDL::JntSpaceInertiaMatrix m{4};
  KDL::Jacobian j{4};
  std::vector<KDL::Frame> frames;  // every segment's tip frame, for hand_kinematics()

  void set(const Vector4& v, KDL::JntArray& a) const noexcept {
    for (unsigned i = 0; i < 4; ++i) a(i) = v(static_cast<int>(i));
  }
  Vector4 get(const KDL::JntArray& a) const noexcept {
    Vector4 v;
    for (unsigned i = 0; i < 4; ++i) v(static_cast<int>(i)) = a(i);
    return v;
  }
  Eigen::Vector3d world(const Eigen::Vector3d& p_shoulder) const noexcept {
    return options.world_from_shoulder * p_shoulder;
  }
};

Result<HumanArm> HumanArm::create(const fields::UpperLimb4& arm, const HumanArmOptions& o) {
  if (!(o.body_mass > 0.0) || !std::isfinite(o.body_mass))
    return make_error("human arm: body_mass must be a positive number of kg");
  if (!(o.armature > 0.0) || !(o.stiffness >= 0.0) || !(o.damping >= 0.0) ||
      !std::isfinite(o.armature + o.stiffness + o.damping))
    return make_error("human arm: armature must be > 0, stiffness and damping >= 0");
  if (!o.world_from_shoulder.matrix().allFinite() || !o.gravity.allFinite())
    return make_error("human arm: world_from_shoulder and gravity must be finite");
  if (const auto v = arm.validate(); !v) return with_context("human arm", v);

  auto impl = std::make_unique<Impl>();
  impl->options = o;
  impl->arm = arm;
  const double l1 = arm.segments().upper_arm, l2 = arm.segments().forearm;
  // Forearm and hand lengths in Winter's proportions of the elbow-to-grasp length L2.
  const double lf = l2 * kLenForearm / kLenGrasp, lh = l2 * kLenHand / kLenGrasp;
  const double mu = kMassUpperArm * o.body_mass, mf = kMassForearm * o.body_mass,
               mh = kMassHand * o.body_mass;
  impl->masses = {mu, mf, mh};

  // R_s = R_x(-q1) R_y(-q2) R_z(q3); the elbow turns the forearm by R_y(-(q4 + pi/2)) from
  // hanging down (docs/conventions.md, upper-limb model). The left arm is the sagittal
  // mirror, S R S with S = diag(1, -1, 1): R_x and R_z change sign, R_y does not.
  const double mirror = arm.side() == fields::Side::Left ? -1.0 : 1.0;
  using KDL::Joint;
  using KDL::Segment;
  using KDL::Vector;
  auto& c = impl->chain;
  c.addSegment(Segment("abduction", Joint(Joint::RotX, -mirror), KDL::Frame::Identity()));
  c.addSegment(Segment("flexion", Joint(Joint::RotY, -1.0), KDL::Frame::Identity()));
  // Upper arm, tip at the elbow: its centre of mass 0.436 L1 below the shoulder.
  c.addSegment(Segment("rotation", Joint(Joint::RotZ, mirror), KDL::Frame(Vector(0, 0, -l1)),
                       KDL::RigidBodyInertia(mu, Vector(0, 0, (1.0 - kComUpperArm) * l1),
                                             rod(mu, l1, kGyrUpperArm))));
  // Forearm and hand, tip at the grasp point L2 from the elbow.
  const double df = kComForearm * lf, dh = lf + kComHand * lh;  // from the elbow
  const KDL::RigidBodyInertia forearm(mf, Vector(0, 0, l2 - df), rod(mf, lf, kGyrForearm));
  const KDL::RigidBodyInertia hand(mh, Vector(0, 0, l2 - dh), rod(mh, lh, kGyrHand));
  // KDL's Segment takes the tip frame *at q = 0* and strips the joint's pose(0) from it, so
  // with the elbow's offset the tip is given as pose(0) * TransZ(-L2).
  const Joint elbow(Joint::RotY, -1.0, -std::numbers::pi / 2);
  c.addSegment(
      Segment("elbow", elbow, elbow.pose(0.0) * KDL::Frame(Vector(0, 0, -l2)), forearm + hand));
  impl->com_from_elbow = {kComUpperArm * l1, df, dh};

  const Eigen::Vector3d g = o.world_from_shoulder.linear().transpose() * o.gravity;
  impl->dyn = std::make_unique<KDL::ChainDynParam>(impl->chain, Vector(g.x(), g.y(), g.z()));
  impl->fk = std::make_unique<KDL::ChainFkSolverPos_recursive>(impl->chain);
  impl->jac = std::make_unique<KDL::ChainJntToJacSolver>(impl->chain);
  impl->frames.resize(impl->chain.getNrOfSegments());
  return HumanArm(std::move(impl));
}

HumanArm::HumanArm(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
HumanArm::HumanArm(HumanArm&&) noexcept = default;
HumanArm& HumanArm::operator=(HumanArm&&) noexcept = default;
HumanArm::~HumanArm() = default;

const HumanArmOptions& HumanArm::options() const noexcept { return impl_->options; }
const fields::UpperLimb4& HumanArm::kinematics() const noexcept { return impl_->arm; }
std::array<double, 3> HumanArm::segment_masses() const noexcept { return impl_->masses; }

Matrix4 HumanArm::mass(const Vector4& q) const noexcept {
  impl_->set(q, impl_->q);
  impl_->dyn->JntToMass(impl_->q, impl_->m);
  Matrix4 m = impl_->m.data;
  m = 0.5 * (m + m.transpose());
  m.diagonal().array() += impl_->options.armature;
  return m;
}

Vector4 HumanArm::coriolis(const Vector4& q, const Vector4& dq) const noexcept {
  impl_->set(q, impl_->q);
  impl_->set(dq, impl_->dq);
  impl_->dyn->JntToCoriolis(impl_->q, impl_->dq, impl_->out);
  return impl_->get(impl_->out);
}

Vector4 HumanArm::gravity(const Vector4& q) const noexcept {
  impl_->set(q, impl_->q);
  impl_->dyn->JntToGravity(impl_->q, impl_->out);
  return impl_->get(impl_->out);
}

Eigen::Vector3d HumanArm::hand_position(const Vector4& q) const noexcept {
  impl_->set(q, impl_->q);
  KDL::Frame f;
  impl_->fk->JntToCart(impl_->q, f);
  return impl_->world(detail::to_eigen(f.p));
}

Eigen::Matrix<double, 3, 4> HumanArm::hand_jacobian(const Vector4& q) const noexcept {
  impl_->set(q, impl_->q);
  impl_->jac->JntToJac(impl_->q, impl_->j);
  return impl_->options.world_from_shoulder.linear() * impl_->j.data.topRows<3>();
}

void HumanArm::hand_kinematics(const Vector4& q, Eigen::Vector3d& hand,
                               Eigen::Matrix<double, 3, 4>& j) const noexcept {
  Impl& m = *impl_;
  m.set(q, m.q);
  m.fk->JntToCart(m.q, m.frames);
  const KDL::Vector p = m.frames.back().p;
  // Every segment has one joint, at its root (the previous tip): its unit twist (axis with
  // the joint's sign, through the root's origin) rotated to the shoulder frame and moved to
  // the hand point.
  for (unsigned i = 0; i < 4; ++i) {
    const KDL::Frame root = i == 0 ? KDL::Frame::Identity() : m.frames[i - 1];
    const KDL::Twist t = m.chain.getSegment(i).getJoint().twist(1.0);
    const KDL::Vector w = root.M * t.rot;
    const KDL::Vector v = root.M * t.vel + w * (p - root.p);
    j.col(static_cast<int>(i)) = detail::to_eigen(v);
  }
  j = m.options.world_from_shoulder.linear() * j;
  hand = m.world(detail::to_eigen(p));
}

std::array<Eigen::Vector3d, 3> HumanArm::centres_of_mass(const Vector4& q) const noexcept {
  const Eigen::Vector3d e = impl_->arm.elbow(q), h = impl_->arm.fk(q);
  const Eigen::Vector3d u = (h - e).normalized();
  const auto& d = impl_->com_from_elbow;
  const double l1 = impl_->arm.segments().upper_arm;
  return {impl_->world(e * (d[0] / l1)), impl_->world(e + d[1] * u), impl_->world(e + d[2] * u)};
}

double HumanArm::kinetic_energy(const Vector4& q, const Vector4& dq) const noexcept {
  return 0.5 * dq.dot(mass(q) * dq);
}

double HumanArm::potential_energy(const Vector4& q) const noexcept {
  const auto c = centres_of_mass(q);
  double v = 0.0;
  for (std::size_t i = 0; i < 3; ++i) v -= impl_->masses[i] * impl_->options.gravity.dot(c[i]);
  return v;
}

Vector4 HumanArm::muscle_torque(const Vector4& q, const Vector4& dq,
                                const Vector4& q_intent) const noexcept {
  const HumanArmOptions& o = impl_->options;
  return o.stiffness * (q_intent - q) - o.damping * dq + gravity(q);
}

Vector4 HumanArm::acceleration(const Vector4& q, const Vector4& dq, const Vector4& tau_muscle,
                               const Eigen::Vector3d& f_hand) const noexcept {
  const Vector4 rhs =
      tau_muscle + hand_jacobian(q).transpose() * f_hand - coriolis(q, dq) - gravity(q);
  return mass(q).llt().solve(rhs);
}

}  // namespace csef::sim
