// Kinematics and dynamics against independent implementations: closed forms for the planar
// 2R arm, orocos KDL (built here straight from urdfdom, with every fixed segment, not from
// cstab's chain), finite differences of FK, and M as a sum over links.
#include "cstab/errors.hpp"
#include "cstab/model/algorithms.hpp"
#include "cstab/model/robot.hpp"
#include "cstab/numeric/interval.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <gmpxx.h>
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <unsupported/Eigen/AutoDiff>
#include <urdf_parser/urdf_parser.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

using namespace cstab;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

struct RobotCase {
  std::string urdf, base, tip;
  std::vector<std::string> task;
};
const std::vector<RobotCase> kRobots = {
    {"data/robots/planar2r.urdf", "base_link", "tool", {"x", "y"}},
    {"data/robots/elbow3.urdf", "base_link", "tool", {"x", "y", "z"}},
    {"data/robots/minnesota2.urdf", "base_link", "tool", {"x", "y"}},
    {"data/robots/puma560.urdf", "base_link", "flange", {"x", "y", "z", "rx", "ry", "rz"}},
    {"data/robots/panda.urdf", "panda_link1", "panda_link8", {"x", "y", "z", "rx", "ry", "rz"}},
    {"tests/data/scara3.urdf", "base_link", "tool", {"x", "y", "z"}},
};

RobotModel load(const RobotCase& c) {
  RobotModel m = loadUrdfChain(c.urdf, c.base, c.tip);
  m.task_rows = taskRows(c.task, m.dof(), c.urdf);
  return m;
}

KDL::Frame kdlFrame(const urdf::Pose& p) {
  return KDL::Frame(KDL::Rotation::Quaternion(p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w),
                    KDL::Vector(p.position.x, p.position.y, p.position.z));
}

// A KDL chain from urdfdom directly (as kdl_parser does): one segment per URDF joint.
KDL::Chain kdlChain(const RobotCase& c) {
  const auto model = urdf::parseURDFFile(c.urdf);
  std::vector<urdf::LinkConstSharedPtr> links;
  for (urdf::LinkConstSharedPtr l = model->getLink(c.tip); l->name != c.base; l = model->getLink(l->parent_joint->parent_link_name))
    links.push_back(l);
  std::reverse(links.begin(), links.end());
  KDL::Chain chain;
  for (const auto& l : links) {
    const auto& j = l->parent_joint;
    const KDL::Frame origin = kdlFrame(j->parent_to_joint_origin_transform);
    KDL::Joint kj(j->name, KDL::Joint::None);
    const KDL::Vector axis = origin.M * KDL::Vector(j->axis.x, j->axis.y, j->axis.z);
    if (j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::CONTINUOUS)
      kj = KDL::Joint(j->name, origin.p, axis, KDL::Joint::RotAxis);
    else if (j->type == urdf::Joint::PRISMATIC)
      kj = KDL::Joint(j->name, origin.p, axis, KDL::Joint::TransAxis);
    KDL::RigidBodyInertia I = KDL::RigidBodyInertia::Zero();
    if (l->inertial) {
      // COM at io.p in the link frame; the COM inertia is given in the inertial frame:
      // rotate it into the link frame, R Ic R^T
      const KDL::Frame io = kdlFrame(l->inertial->origin);
      const auto& in = *l->inertial;
      Eigen::Matrix3d Rm, Im;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) Rm(a, b) = io.M(a, b);
      Im << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      const Eigen::Matrix3d Il = Rm * Im * Rm.transpose();
      I = KDL::RigidBodyInertia(in.mass, io.p,
                                KDL::RotationalInertia(Il(0, 0), Il(1, 1), Il(2, 2), Il(0, 1), Il(0, 2), Il(1, 2)));
    }
    chain.addSegment(KDL::Segment(l->name, kj, origin, I));
  }
  return chain;
}

VectorXd randomQ(std::mt19937& rng, int n, double spread = 3.0) {
  std::uniform_real_distribution<double> u(-spread, spread);
  VectorXd q(n);
  for (int i = 0; i < n; ++i) q(i) = u(rng);
  return q;
}

double relErr(const MatrixXd& a, const MatrixXd& b) { return (a - b).norm() / std::max(1.0, b.norm()); }

}  // namespace

TEST_CASE("planar 2R: FK, Jacobian, M and C against the closed forms", "[model][closed-form]") {
  const RobotModel m = load(kRobots[0]);
  REQUIRE(m.dof() == 2);
  const double l1 = 0.5, l2 = 0.4, m1 = 2.0, m2 = 1.5, c1 = 0.25, c2 = 0.2;
  const double I1 = m1 * l1 * l1 / 12, I2 = m2 * l2 * l2 / 12;
  std::mt19937 rng(3);
  for (int t = 0; t < 200; ++t) {
    const VectorXd q = randomQ(rng, 2), qd = randomQ(rng, 2, 2.0);
    const auto f = forwardKinematics<double>(m, q);
    const double s1 = std::sin(q(0)), k1 = std::cos(q(0)), s12 = std::sin(q(0) + q(1)), k12 = std::cos(q(0) + q(1));
    CHECK(f.p_tip(0) == Approx(l1 * k1 + l2 * k12).margin(1e-14));
    CHECK(f.p_tip(1) == Approx(l1 * s1 + l2 * s12).margin(1e-14));
    const MatrixXd J = taskJacobian(m, f);
    MatrixXd Jc(2, 2);
    Jc << -l1 * s1 - l2 * s12, -l2 * s12, l1 * k1 + l2 * k12, l2 * k12;
    CHECK(relErr(J, Jc) < 1e-14);
    const MatrixXd M = massMatrix(m, f);
    const double k2 = std::cos(q(1)), s2 = std::sin(q(1));
    MatrixXd Mc(2, 2);
    Mc(0, 0) = I1 + I2 + m1 * c1 * c1 + m2 * (l1 * l1 + c2 * c2 + 2 * l1 * c2 * k2);
    Mc(0, 1) = Mc(1, 0) = I2 + m2 * (c2 * c2 + l1 * c2 * k2);
    Mc(1, 1) = I2 + m2 * c2 * c2;
    CHECK(relErr(M, Mc) < 1e-13);
    const VectorXd C = biasForces(m, f, qd, m.gravity);  // gravity along -z: no torque about z
    const double h = m2 * l1 * c2 * s2;
    VectorXd Cc(2);
    Cc << -h * (2 * qd(0) * qd(1) + qd(1) * qd(1)), h * qd(0) * qd(0);
    CHECK(relErr(C, Cc) < 1e-13);
  }
}

TEST_CASE("every bundled robot agrees with KDL", "[model][kdl]") {
  for (const RobotCase& rc : kRobots) {
    const RobotModel m = load(rc);
    const KDL::Chain chain = kdlChain(rc);
    REQUIRE(static_cast<int>(chain.getNrOfJoints()) == m.dof());
    KDL::ChainFkSolverPos_recursive fk(chain);
    KDL::ChainJntToJacSolver jac(chain);
    KDL::ChainDynParam dyn(chain, KDL::Vector(m.gravity(0), m.gravity(1), m.gravity(2)));
    std::mt19937 rng(5);
    for (int t = 0; t < 100; ++t) {
      const int n = m.dof();
      const VectorXd q = randomQ(rng, n), qd = randomQ(rng, n, 2.0);
      KDL::JntArray kq(n), kqd(n), kc(n), kg(n);
      for (int i = 0; i < n; ++i) {
        kq(i) = q(i);
        kqd(i) = qd(i);
      }
      KDL::Frame F;
      KDL::Jacobian KJ(n);
      KDL::JntSpaceInertiaMatrix KM(n);
      REQUIRE(fk.JntToCart(kq, F) >= 0);
      REQUIRE(jac.JntToJac(kq, KJ) >= 0);
      REQUIRE(dyn.JntToMass(kq, KM) >= 0);
      REQUIRE(dyn.JntToCoriolis(kq, kqd, kc) >= 0);
      REQUIRE(dyn.JntToGravity(kq, kg) >= 0);
      const auto f = forwardKinematics<double>(m, q);
      INFO(rc.urdf << " trial " << t);
      CHECK((f.p_tip - Eigen::Vector3d(F.p.x(), F.p.y(), F.p.z())).norm() < 1e-12);
      const MatrixXd J = geometricJacobian(m, f);
      CHECK(relErr(J, KJ.data) < 1e-10);
      CHECK(relErr(massMatrix(m, f), KM.data) < 1e-10);
      const VectorXd C = biasForces(m, f, qd, m.gravity);
      CHECK(relErr(C, kc.data + kg.data) < 1e-10);
    }
  }
}

TEST_CASE("Jacobian against finite differences, M against the sum over links", "[model]") {
  for (const RobotCase& rc : kRobots) {
    const RobotModel m = load(rc);
    const int n = m.dof();
    std::mt19937 rng(8);
    for (int t = 0; t < 50; ++t) {
      const VectorXd q = randomQ(rng, n);
      const auto f = forwardKinematics<double>(m, q);
      const MatrixXd J = geometricJacobian(m, f);
      const double h = 1e-6;
      for (int i = 0; i < n; ++i) {
        VectorXd qp = q, qm = q;
        qp(i) += h;
        qm(i) -= h;
        const Eigen::Vector3d d =
            (forwardKinematics<double>(m, qp).p_tip - forwardKinematics<double>(m, qm).p_tip) / (2 * h);
        CHECK((d - J.col(i).head<3>()).norm() < 1e-8);
      }
      // M = sum_k m_k Jv_k^T Jv_k + Jw_k^T R_k I_k R_k^T Jw_k, Jacobians at each COM
      MatrixXd Ms = MatrixXd::Zero(n, n);
      for (int k = 0; k < n; ++k) {
        const RigidInertia& b = m.joints[k].body;
        const Eigen::Vector3d c = f.p[k] + f.R[k] * b.com;
        MatrixXd Jv = MatrixXd::Zero(3, n), Jw = MatrixXd::Zero(3, n);
        for (int i = 0; i <= k; ++i) {
          if (m.joints[i].kind == JointKind::Revolute) {
            Jv.col(i) = f.z[i].cross(c - f.p[i]);
            Jw.col(i) = f.z[i];
          } else {
            Jv.col(i) = f.z[i];
          }
        }
        Ms += b.mass * Jv.transpose() * Jv + Jw.transpose() * f.R[k] * b.inertia * f.R[k].transpose() * Jw;
      }
      CHECK(relErr(massMatrix(m, f), Ms) < 1e-12);
    }
  }
}

// The bodies that certification uses are the exact sums of the URDF links' doubles, moved into
// each body's frame: computed here in exact rational arithmetic (GMP) and required inside
// nominalBodies<Interval>'s enclosures. The chain's lumped double bodies (ChainJoint::body) are
// rounded, and on the PUMA they miss the exact sum: enclosing those instead fails this test.
TEST_CASE("nominal bodies enclose the exact sum of the URDF links, which the lumped doubles miss", "[model][interval]") {
  using Q = mpq_class;
  int lumped_misses = 0, entries = 0;
  for (const RobotCase& rc : kRobots) {
    const RobotModel m = load(rc);
    const std::vector<BodyParams<Interval>> nb = nominalBodies<Interval>(m);
    REQUIRE(nb.size() == m.joints.size());
    for (size_t j = 0; j < m.joints.size(); ++j) {
      Q mass = 0;
      Q h[3] = {0, 0, 0}, I[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
      for (const LinkPart& part : m.joints[j].parts) {
        // centre of mass in the body frame c' = R c + p, central inertia R Ic R^T, then
        // I_O = R Ic R^T + m (|c'|^2 1 - c' c'^T), h = m c'
        Q c[3];
        for (int r = 0; r < 3; ++r) {
          c[r] = Q(part.p(r));
          for (int k = 0; k < 3; ++k) c[r] += Q(part.R(r, k)) * Q(part.nominal.com(k));
        }
        const Q mp(part.nominal.mass);
        const Q c2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
        mass += mp;
        for (int r = 0; r < 3; ++r) {
          h[r] += mp * c[r];
          for (int k = 0; k < 3; ++k) {
            Q rot = 0;
            for (int a = 0; a < 3; ++a)
              for (int b = 0; b < 3; ++b) rot += Q(part.R(r, a)) * Q(part.nominal.inertia(a, b)) * Q(part.R(k, b));
            I[r][k] += rot + mp * ((r == k ? c2 : Q(0)) - c[r] * c[k]);
          }
        }
      }
      auto inside = [](const Interval& x, const Q& q) { return Q(x.lo()) <= q && q <= Q(x.hi()); };
      const BodyParams<double> lumped = toParams<double>(m.joints[j].body);
      auto count = [&](double v, const Q& q) {
        ++entries;
        if (Q(v) != q) ++lumped_misses;
      };
      INFO(rc.urdf << " body " << j);
      CHECK(inside(nb[j].m, mass));
      count(lumped.m, mass);
      for (int r = 0; r < 3; ++r) {
        CHECK(inside(nb[j].h(r), h[r]));
        count(lumped.h(r), h[r]);
        for (int k = 0; k < 3; ++k) {
          CHECK(inside(nb[j].I_O(r, k), I[r][k]));
          count(lumped.I_O(r, k), I[r][k]);
        }
      }
    }
  }
  INFO(lumped_misses << " of " << entries << " lumped double parameters differ from the exact sums");
  CHECK(lumped_misses > 0);
}

TEST_CASE("interval enclosures of M, J and C contain the values at 10^4 random points of each box",
          "[model][interval]") {
  for (const RobotCase& rc : kRobots) {
    const RobotModel m = load(rc);
    const int n = m.dof();
    std::mt19937 rng(21);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int box = 0; box < 4; ++box) {
      const VectorXd c = randomQ(rng, n), cd = randomQ(rng, n, 2.0);
      const double w = std::pow(10.0, -3.0 * u(rng));  // widths from 1e-3 to 1 rad
      VecX<Interval> Q(n), Qd(n);
      for (int i = 0; i < n; ++i) {
        Q(i) = Interval(c(i) - w / 2, c(i) + w / 2);
        Qd(i) = Interval(cd(i) - w / 2, cd(i) + w / 2);
      }
      const auto F = forwardKinematics<Interval>(m, Q);
      const MatX<Interval> JI = geometricJacobian(m, F), MI = massMatrix(m, F);
      const VecX<Interval> CI = biasForces(m, F, Qd, m.gravity);
      long misses = 0;
      for (int s = 0; s < 10000; ++s) {
        VectorXd q(n), qd(n);
        for (int i = 0; i < n; ++i) {
          q(i) = Q(i).lo() + u(rng) * (Q(i).hi() - Q(i).lo());
          qd(i) = Qd(i).lo() + u(rng) * (Qd(i).hi() - Qd(i).lo());
        }
        const auto f = forwardKinematics<double>(m, q);
        const MatrixXd J = geometricJacobian(m, f), M = massMatrix(m, f);
        const VectorXd C = biasForces(m, f, qd, m.gravity);
        for (int r = 0; r < 6; ++r)
          for (int k = 0; k < n; ++k) misses += !JI(r, k).contains(J(r, k));
        for (int r = 0; r < n; ++r) {
          misses += !CI(r).contains(C(r));
          for (int k = 0; k < n; ++k) misses += !MI(r, k).contains(M(r, k));
        }
      }
      INFO(rc.urdf << " box " << box << " width " << w);
      CHECK(misses == 0);
    }
  }
}

TEST_CASE("a deliberately shrunk enclosure is caught by the same sampling check", "[model][interval][broken]") {
  const RobotModel m = load(kRobots[0]);
  VecX<Interval> Q(2);
  Q(0) = Interval(0.2, 0.4);
  Q(1) = Interval(1.0, 1.3);
  const MatX<Interval> MI = massMatrix(m, forwardKinematics<Interval>(m, Q));
  // cut M(0,0)'s upper end down to its value at the box centre: a broken enclosure that the
  // sampling check must catch (M(0,0) varies with q2 across the box)
  VectorXd qc(2);
  qc << 0.3, 1.15;
  const Interval broken(MI(0, 0).lo(), massMatrix(m, forwardKinematics<double>(m, qc))(0, 0));
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  long misses = 0;
  for (int s = 0; s < 10000; ++s) {
    VectorXd q(2);
    q << 0.2 + 0.2 * u(rng), 1.0 + 0.3 * u(rng);
    misses += !broken.contains(massMatrix(m, forwardKinematics<double>(m, q))(0, 0));
  }
  CHECK(misses > 0);
}

TEST_CASE("the same code runs on automatic-differentiation scalars", "[model][autodiff]") {
  using AD = Eigen::AutoDiffScalar<Eigen::VectorXd>;
  const RobotModel m = load(kRobots[1]);
  const int n = m.dof();
  VectorXd q(n);
  q << 0.3, -0.7, 1.1;
  VecX<AD> qa(n);
  for (int i = 0; i < n; ++i) qa(i) = AD(q(i), n, i);
  const auto fa = forwardKinematics<AD>(m, qa);
  const MatrixXd J = geometricJacobian(m, forwardKinematics<double>(m, q));
  for (int r = 0; r < 3; ++r)
    for (int i = 0; i < n; ++i) CHECK(fa.p_tip(r).derivatives()(i) == Approx(J(r, i)).margin(1e-13));
}

TEST_CASE("URDF errors name the file", "[model][bad]") {
  CHECK_THROWS_AS(loadUrdfChain("data/robots/none.urdf", "base_link", "tool"), InputError);
  try {
    loadUrdfChain("data/robots/planar2r.urdf", "base_link", "hand");
    FAIL("no exception");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("'hand'") != std::string::npos);
    CHECK(std::string(e.what()).find("planar2r.urdf") != std::string::npos);
  }
  CHECK_THROWS_AS(loadUrdfChain("data/robots/planar2r.urdf", "tool", "base_link"), InputError);
  CHECK_THROWS_AS(taskRows({"x", "y", "z"}, 2, "p.yaml"), InputError);

  // numbers urdfdom would log and replace by a default (a "nan" mass became 0), or accept (a
  // negative mass): refused with the line of the element
  std::string text;
  {
    std::ifstream f("data/robots/planar2r.urdf");
    std::stringstream ss;
    ss << f.rdbuf();
    text = ss.str();
  }
  const std::string dir = (std::filesystem::temp_directory_path() / "cstab_urdf_bad").string();
  std::filesystem::create_directories(dir);
  auto loadWith = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    const size_t at = t.find(from);
    REQUIRE(at != std::string::npos);
    t.replace(at, from.size(), to);
    const std::string path = dir + "/bad.urdf";
    std::ofstream(path) << t;
    try {
      loadUrdfChain(path, "base_link", "tool");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  for (const char* mass : {"nan", "-1.5", "inf", "0x10", "2 3"}) {
    const std::string e = loadWith("<mass value=\"2.0\"/>", std::string("<mass value=\"") + mass + "\"/>");
    INFO(mass << ": " << e);
    CHECK(e.find("bad.urdf:10:") != std::string::npos);
    CHECK(e.find("link1") != std::string::npos);
  }
  CHECK(loadWith("ixx=\"0.0001\"", "ixx=\"nan\"").find("bad.urdf:11:") != std::string::npos);
  CHECK(loadWith("<origin xyz=\"0.5 0 0\"", "<origin xyz=\"0.5 nan 0\"").find("joint 'elbow'") != std::string::npos);
  CHECK(loadWith("lower=\"-3.0\"", "lower=\"nan\"").find("bad.urdf:34:") != std::string::npos);
  CHECK(loadWith("<mass value=\"2.0\"/>", "<mass value=\"2.5\"/>") == "no error");
  // not well-formed: file:row:column from TinyXML; the element left open is on line 10, so the
  // fault is found there or after it
  const std::string broken = loadWith("<mass value=\"2.0\"/>", "<mass value=\"2.0\">");
  INFO(broken);
  CHECK(broken.find("not well-formed XML") != std::string::npos);
  const std::string file_colon = "bad.urdf:";
  const size_t at = broken.find(file_colon);
  REQUIRE(at != std::string::npos);
  CHECK(std::atoi(broken.c_str() + at + file_colon.size()) >= 10);
  // and a file with CRLF line ends gives the same lines
  std::string crlf;
  for (char c : text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  text = crlf;
  CHECK(loadWith("<mass value=\"2.0\"/>", "<mass value=\"2.5\"/>") == "no error");
  CHECK(loadWith("ixx=\"0.0001\"", "ixx=\"nan\"").find("bad.urdf:11:") != std::string::npos);
}

#include "cstab/model/uncertainty.hpp"

namespace {
UncertaintySpec spec2r(double mlo, double mhi, double plo, double phi) {
  UncertaintySpec u;
  LinkUncertaintySpec l;
  l.link = "link2";
  l.mass = Range{mlo, mhi};
  u.links.push_back(l);
  PayloadSpec p;
  p.link = "tool";
  p.mass = Range{plo, phi};
  p.com = {Range{0, 0}, Range{0, 0}, Range{0, 0}};
  u.payload = p;
  FrictionSpec f;
  f.joint = "elbow";
  f.viscous = Range{0.0, 0.1};
  f.coulomb = Range{0.0, 0.5};
  u.friction.push_back(f);
  return u;
}
}  // namespace

TEST_CASE("uncertainty: nominal point, mass scaling and a payload against closed forms", "[model][uncertainty]") {
  const RobotModel m = load(kRobots[0]);
  const UncertainModel um(m, spec2r(1.2, 1.8, 0.0, 0.5), "p.yaml");
  REQUIRE(um.dim() == 1 + 4 + 2);
  std::mt19937 rng(13);
  for (int t = 0; t < 50; ++t) {
    const VectorXd q = randomQ(rng, 2), qd = randomQ(rng, 2, 2.0);
    const auto f = forwardKinematics<double>(m, q);
    const MatrixXd Mbar = massMatrix(m, f);
    // the URDF parameters reproduce M-bar (nominal link2 mass is 1.5; no payload, no friction)
    VectorXd pi = um.nominalPoint();
    CHECK(relErr(massMatrix(m, f, um.bodies<double>(m, pi)), Mbar) < 1e-14);
    // link2 mass 1.5 -> 1.8 scales link2's whole contribution by 1.2; a 0.4 kg point mass at the tool
    // adds 0.4 J^T J
    pi(0) = 1.8;
    pi(1) = 0.4;
    const MatrixXd Mpi = massMatrix(m, f, um.bodies<double>(m, pi));
    RobotModel only1 = m;
    only1.joints[1].body = RigidInertia{};  // link1 alone
    for (auto& part : only1.joints[1].parts) part.nominal = RigidInertia{};
    const MatrixXd M1 = massMatrix(only1, f);
    const MatrixXd J = taskJacobian(m, f);
    CHECK(relErr(Mpi, M1 + 1.2 * (Mbar - M1) + 0.4 * J.transpose() * J) < 1e-13);
    // friction enters C as b qd + fc sign(qd) on the elbow
    pi(5) = 0.07;
    pi(6) = 0.3;
    const VectorXd tf = um.frictionTorque<double>(pi, qd);
    CHECK(tf(0) == 0.0);
    CHECK(tf(1) == Approx(0.07 * qd(1) + 0.3 * (qd(1) > 0 ? 1.0 : -1.0)));
  }
}

TEST_CASE("uncertainty: a link of URDF mass 0 keeps its inertia", "[model][uncertainty]") {
  // The planar 2R with link2's mass set to 0 (its inertia izz = 0.02 stays) and to 0.3 kg.
  std::ifstream in("data/robots/planar2r.urdf");
  std::stringstream text;
  text << in.rdbuf();
  const std::string urdf = text.str(), mass = "<mass value=\"1.5\"/>";
  REQUIRE(urdf.find(mass) != std::string::npos);
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  auto withMass = [&](const std::string& value, const std::string& name) {
    std::string t = urdf;
    t.replace(t.find(mass), mass.size(), "<mass value=\"" + value + "\"/>");
    std::ofstream((dir / name).string()) << t;
    return loadUrdfChain((dir / name).string(), "base_link", "tool");
  };
  const RobotModel m0 = withMass("0", "cstab-test-2r-mass0.urdf");
  const RobotModel m3 = withMass("0.3", "cstab-test-2r-mass03.urdf");
  // only a centre-of-mass offset: the nominal point must give the URDF model, inertia included
  UncertaintySpec com;
  LinkUncertaintySpec lc;
  lc.link = "link2";
  lc.com_offset = std::array<Range, 3>{Range{-0.01, 0.01}, Range{0, 0}, Range{0, 0}};
  com.links.push_back(lc);
  const UncertainModel uc(m0, com, "p.yaml");
  // a mass range: a point mass at the centre of mass on top of the URDF's inertia, i.e. the
  // same link with a URDF mass of 0.3 kg and the same inertia
  UncertaintySpec ms;
  LinkUncertaintySpec lm;
  lm.link = "link2";
  lm.mass = Range{0.0, 0.5};
  ms.links.push_back(lm);
  const UncertainModel um(m0, ms, "p.yaml");
  REQUIRE(um.nominalPoint()(0) == 0.0);
  std::mt19937 rng(29);
  for (int t = 0; t < 20; ++t) {
    const VectorXd q = randomQ(rng, 2);
    const auto f0 = forwardKinematics<double>(m0, q);
    const MatrixXd M0 = massMatrix(m0, f0);
    REQUIRE(M0(1, 1) > 0.019);  // izz of link2 is in the URDF model
    CHECK(relErr(massMatrix(m0, f0, uc.bodies<double>(m0, uc.nominalPoint())), M0) < 1e-14);
    CHECK(relErr(massMatrix(m0, f0, um.bodies<double>(m0, um.nominalPoint())), M0) < 1e-14);
    VectorXd pi(1);
    pi(0) = 0.3;
    const MatrixXd M3 = massMatrix(m3, forwardKinematics<double>(m3, q));
    CHECK(relErr(massMatrix(m0, f0, um.bodies<double>(m0, pi)), M3) < 1e-14);
  }
}

TEST_CASE("uncertainty: interval boxes of (theta, pi) enclose M_pi and C_pi", "[model][uncertainty][interval]") {
  const RobotModel m = load(kRobots[0]);
  const UncertainModel um(m, spec2r(1.2, 1.8, 0.0, 0.5), "p.yaml");
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int box = 0; box < 20; ++box) {
    VecX<Interval> Q(2), Qd(2);
    for (int i = 0; i < 2; ++i) {
      const double c = -3 + 6 * u(rng), cd = -2 + 4 * u(rng), w = 0.2 * u(rng);
      Q(i) = Interval(c - w, c + w);
      Qd(i) = Interval(cd - w, cd + w);
    }
    const VecX<Interval> P = um.box();
    const auto F = forwardKinematics<Interval>(m, Q);
    const auto B = um.bodies<Interval>(m, P);
    const MatX<Interval> MI = massMatrix(m, F, B);
    const VecX<Interval> CI = VecX<Interval>(biasForces(m, F, Qd, m.gravity, B) + um.frictionTorque<Interval>(P, Qd));
    for (int s = 0; s < 300; ++s) {
      VectorXd q(2), qd(2), pi(um.dim());
      for (int i = 0; i < 2; ++i) {
        q(i) = Q(i).lo() + u(rng) * (Q(i).hi() - Q(i).lo());
        qd(i) = Qd(i).lo() + u(rng) * (Qd(i).hi() - Qd(i).lo());
      }
      for (int i = 0; i < um.dim(); ++i) pi(i) = P(i).lo() + u(rng) * (P(i).hi() - P(i).lo());
      const auto f = forwardKinematics<double>(m, q);
      const auto b = um.bodies<double>(m, pi);
      const MatrixXd M = massMatrix(m, f, b);
      const VectorXd C = biasForces(m, f, qd, m.gravity, b) + um.frictionTorque<double>(pi, qd);
      for (int r = 0; r < 2; ++r) {
        REQUIRE(CI(r).contains(C(r)));
        for (int k = 0; k < 2; ++k) REQUIRE(MI(r, k).contains(M(r, k)));
      }
    }
  }
}

TEST_CASE("uncertainty entries that do not fit the chain are errors", "[model][uncertainty][bad]") {
  const RobotModel m = load(kRobots[0]);
  UncertaintySpec u;
  LinkUncertaintySpec l;
  l.link = "link9";
  l.line = 12;
  l.mass = Range{1, 2};
  u.links.push_back(l);
  try {
    UncertainModel(m, u, "p.yaml");
    FAIL("no exception");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("p.yaml:12") != std::string::npos);
  }
  UncertaintySpec f;
  FrictionSpec fs;
  fs.joint = "wrist";
  f.friction.push_back(fs);
  CHECK_THROWS_AS(UncertainModel(m, f, "p.yaml"), InputError);
}
