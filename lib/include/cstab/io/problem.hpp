// Problem files (DESIGN §6). Parsing is strict: an unknown key, a wrong type, a non-number,
// a non-positive gain or an unstable compensator is an InputError whose message reads
//   FILE:LINE:COLUMN: what is wrong; expected <the form>
#pragma once

#include "cstab/criteria/criteria.hpp"
#include "cstab/lti/pd_loop.hpp"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace cstab {

struct RobotSpec {
  std::string urdf;  //!< absolute path (resolved against the problem file)
  std::string base, tip;
  std::vector<std::string> task_space;
  std::array<double, 3> gravity{{0.0, 0.0, -9.81}};
};

struct WorkspaceSpec {
  std::vector<std::array<double, 2>> polygon;
  std::optional<std::array<double, 2>> height;
  std::vector<std::array<double, 2>> joint_limits;
  std::optional<double> max_joint_speed;
};

// The uncertainty set of DESIGN §6 as written (names are resolved against the URDF by
// UncertainModel). Ranges are [lo, hi]; an exact value is lo == hi.
struct Range {
  double lo = 0.0, hi = 0.0;
};
struct LinkUncertaintySpec {
  std::string link;
  int line = 0;
  std::optional<Range> mass;                    //!< kg (inertia and first moment scale with it)
  std::optional<std::array<Range, 3>> com_offset;  //!< m, added to the URDF COM, link frame
  std::optional<std::array<Range, 6>> inertia;  //!< ixx, iyy, izz, ixy, ixz, iyz about the COM (replaces scaling)
};
struct PayloadSpec {
  std::string link;
  int line = 0;
  Range mass;
  std::array<Range, 3> com{};                   //!< in the link frame
};
struct FrictionSpec {
  std::string joint;
  int line = 0;
  Range viscous, coulomb;                       //!< N m s/rad and N m
};
struct UncertaintySpec {
  std::vector<LinkUncertaintySpec> links;
  std::optional<PayloadSpec> payload;
  std::vector<FrictionSpec> friction;
};

struct ControllerSpec {
  PdGains gains;               //!< per joint; scalars are broadcast once n is known
  bool per_joint = false;      //!< Kp or Kv was given as a list
  std::optional<double> sample_time;
};

struct ComplianceSpec {
  std::optional<double> H0;    //!< m/N; absent: synthesis only
  double omega = 0.0;          //!< rad/s, > 0
  std::vector<std::string> directions;  //!< task coordinates H acts on (default: all)
};

struct Problem {
  std::string path;            //!< the file, as given
  std::optional<RobotSpec> robot;
  std::optional<WorkspaceSpec> workspace;
  bool has_uncertainty = false;
  UncertaintySpec uncertainty;
  ControllerSpec controller;
  bool has_controller = false;   //!< optional with a robot: (cstab-inspect needs none)
  bool has_environment = false;
  std::optional<ComplianceSpec> compliance;
  EnvironmentSpec environment;
  double rel_tol = 1e-4;       //!< certify.rel_tol
  double time_limit = 60.0;    //!< certify.time_limit, s
  LtiMode lti_mode = LtiMode::Exact;
  Quantities bounds;           //!< given bounds (source "given")
  int joints = 0;              //!< n
  std::vector<std::string> task_space;  //!< resolved (robot's, or the default for n)
  std::vector<int> compliance_directions;  //!< indices into task_space
};

// Reads and validates a problem file. Throws InputError.
Problem loadProblem(const std::string& path);

// Keys of DESIGN §3 accepted under bounds:.
const std::vector<std::string>& quantityKeys();

// Reads the quantities of a certification report (JSON, DESIGN §6) into `q` (overriding).
void mergeBoundsReport(const std::string& json_path, Quantities& q);

// Fills the defaults that the contract fixes: with no uncertainty set, alpha_M1 = alpha_dC = 0;
// for a spring environment, alpha_Kin = alpha_J when not given (DESIGN §3).
void applyQuantityDefaults(const Problem& p, Quantities& q);

}  // namespace cstab
