// M(theta), J(theta) and C(theta, theta_dot) in double for the 6-DOF PUMA 560 and the 7-DOF
// Panda, beside orocos KDL in the same run, and the interval versions over a small box.
// Issue target: double M for 7 DOF at most 1.5 x KDL's time. Run: bash bench/run_model.sh
#include "cstab/model/algorithms.hpp"
#include "cstab/model/robot.hpp"
#include "cstab/numeric/interval.hpp"

#include <benchmark/benchmark.h>
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <urdf_parser/urdf_parser.h>

#include <random>

using namespace cstab;

namespace {
struct Case {
  const char* urdf;
  const char* base;
  const char* tip;
};
const Case kPuma{"data/robots/puma560.urdf", "base_link", "flange"};
const Case kPanda{"data/robots/panda.urdf", "panda_link0", "panda_link8"};

KDL::Frame frame(const urdf::Pose& p) {
  return KDL::Frame(KDL::Rotation::Quaternion(p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w),
                    KDL::Vector(p.position.x, p.position.y, p.position.z));
}
KDL::Chain kdlChain(const Case& c) {  // one segment per URDF joint, as kdl_parser builds it
  const auto model = urdf::parseURDFFile(c.urdf);
  std::vector<urdf::LinkConstSharedPtr> links;
  for (auto l = model->getLink(c.tip); l->name != c.base; l = model->getLink(l->parent_joint->parent_link_name)) links.push_back(l);
  std::reverse(links.begin(), links.end());
  KDL::Chain chain;
  for (const auto& l : links) {
    const auto& j = l->parent_joint;
    const KDL::Frame o = frame(j->parent_to_joint_origin_transform);
    KDL::Joint kj(j->name, KDL::Joint::None);
    if (j->type != urdf::Joint::FIXED) kj = KDL::Joint(j->name, o.p, o.M * KDL::Vector(j->axis.x, j->axis.y, j->axis.z), KDL::Joint::RotAxis);
    KDL::RigidBodyInertia I = KDL::RigidBodyInertia::Zero();
    if (l->inertial) {
      const auto& in = *l->inertial;
      I = KDL::RigidBodyInertia(in.mass, frame(in.origin).p, KDL::RotationalInertia(in.ixx, in.iyy, in.izz, in.ixy, in.ixz, in.iyz));
    }
    chain.addSegment(KDL::Segment(l->name, kj, o, I));
  }
  return chain;
}
struct Fixture {
  RobotModel m;
  KDL::Chain chain;
  Eigen::VectorXd q, qd;
  explicit Fixture(const Case& c) : m(loadUrdfChain(c.urdf, c.base, c.tip)), chain(kdlChain(c)) {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    q.resize(m.dof());
    qd.resize(m.dof());
    for (int i = 0; i < m.dof(); ++i) {
      q(i) = u(rng);
      qd(i) = u(rng);
    }
  }
};
Fixture& puma() { static Fixture f(kPuma); return f; }
Fixture& panda() { static Fixture f(kPanda); return f; }

void cstabM(benchmark::State& s, Fixture& f) {
  for (auto _ : s) {
    const auto fr = forwardKinematics<double>(f.m, f.q);
    benchmark::DoNotOptimize(massMatrix(f.m, fr));
  }
}
void kdlM(benchmark::State& s, Fixture& f) {
  KDL::ChainDynParam dyn(f.chain, KDL::Vector(0, 0, -9.81));
  KDL::JntArray q(f.m.dof());
  q.data = f.q;
  KDL::JntSpaceInertiaMatrix M(f.m.dof());
  for (auto _ : s) {
    dyn.JntToMass(q, M);
    benchmark::DoNotOptimize(M.data);
  }
}
void cstabJ(benchmark::State& s, Fixture& f) {
  for (auto _ : s) {
    const auto fr = forwardKinematics<double>(f.m, f.q);
    benchmark::DoNotOptimize(geometricJacobian(f.m, fr));
  }
}
void kdlJ(benchmark::State& s, Fixture& f) {
  KDL::ChainJntToJacSolver jac(f.chain);
  KDL::JntArray q(f.m.dof());
  q.data = f.q;
  KDL::Jacobian J(f.m.dof());
  for (auto _ : s) {
    jac.JntToJac(q, J);
    benchmark::DoNotOptimize(J.data);
  }
}
void cstabC(benchmark::State& s, Fixture& f) {
  for (auto _ : s) {
    const auto fr = forwardKinematics<double>(f.m, f.q);
    benchmark::DoNotOptimize(biasForces(f.m, fr, f.qd, f.m.gravity));
  }
}
void kdlC(benchmark::State& s, Fixture& f) {  // Coriolis + gravity: two KDL calls
  KDL::ChainDynParam dyn(f.chain, KDL::Vector(0, 0, -9.81));
  KDL::JntArray q(f.m.dof()), qd(f.m.dof()), c(f.m.dof()), g(f.m.dof());
  q.data = f.q;
  qd.data = f.qd;
  for (auto _ : s) {
    dyn.JntToCoriolis(q, qd, c);
    dyn.JntToGravity(q, g);
    benchmark::DoNotOptimize(c.data);
    benchmark::DoNotOptimize(g.data);
  }
}
void intervalMJC(benchmark::State& s, Fixture& f) {  // enclosures over a 0.01 rad box
  const int n = f.m.dof();
  VecX<Interval> Q(n), Qd(n);
  for (int i = 0; i < n; ++i) {
    Q(i) = Interval(f.q(i) - 0.005, f.q(i) + 0.005);
    Qd(i) = Interval(f.qd(i) - 0.005, f.qd(i) + 0.005);
  }
  for (auto _ : s) {
    const auto fr = forwardKinematics<Interval>(f.m, Q);
    benchmark::DoNotOptimize(massMatrix(f.m, fr));
    benchmark::DoNotOptimize(geometricJacobian(f.m, fr));
    benchmark::DoNotOptimize(biasForces(f.m, fr, Qd, f.m.gravity));
  }
}
}  // namespace

BENCHMARK_CAPTURE(cstabM, puma6, puma());
BENCHMARK_CAPTURE(kdlM, puma6, puma());
BENCHMARK_CAPTURE(cstabM, panda7, panda());
BENCHMARK_CAPTURE(kdlM, panda7, panda());
BENCHMARK_CAPTURE(cstabJ, puma6, puma());
BENCHMARK_CAPTURE(kdlJ, puma6, puma());
BENCHMARK_CAPTURE(cstabJ, panda7, panda());
BENCHMARK_CAPTURE(kdlJ, panda7, panda());
BENCHMARK_CAPTURE(cstabC, puma6, puma());
BENCHMARK_CAPTURE(kdlC, puma6, puma());
BENCHMARK_CAPTURE(cstabC, panda7, panda());
BENCHMARK_CAPTURE(kdlC, panda7, panda());
BENCHMARK_CAPTURE(intervalMJC, puma6, puma());
BENCHMARK_CAPTURE(intervalMJC, panda7, panda());
BENCHMARK_MAIN();
