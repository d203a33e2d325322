// cstab-inspect PROBLEM.yaml --theta a,b,... [--theta-dot a,b,...] [--json OUT]
// Prints the nominal model at one configuration (DESIGN §7): x (selected task coordinates
// of the tip), J (task Jacobian), M, C (at theta_dot, gravity included) and in_workspace,
// so that a user can check a model before trusting its bounds.
// Exit codes: 0 done, 2 bad input, 3 numerical failure.
#include "cstab/domain/workspace.hpp"
#include "cstab/errors.hpp"
#include "cstab/io/command.hpp"
#include "cstab/io/problem.hpp"
#include "cstab/io/report.hpp"
#include "cstab/model/algorithms.hpp"
#include "cstab/model/model_problem.hpp"
#include "cstab/model/uncertainty.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

namespace {
Eigen::VectorXd parseList(const std::string& text, const std::string& what, int n) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      size_t pos = 0;
      const double x = std::stod(item, &pos);
      if (pos != item.size() || !std::isfinite(x)) throw std::invalid_argument(item);
      v.push_back(x);
    } catch (const std::exception&) {
      throw cstab::InputError(what + ": '" + item + "' is not a number; expected " + std::to_string(n) +
                              " comma-separated numbers, e.g. --theta 0.1,0.2");
    }
  }
  if (static_cast<int>(v.size()) != n)
    throw cstab::InputError(what + " has " + std::to_string(v.size()) + " values; expected " + std::to_string(n) +
                            " (one per joint), comma-separated");
  return Eigen::Map<Eigen::VectorXd>(v.data(), n);
}
nlohmann::json rows(const Eigen::MatrixXd& M) {
  nlohmann::json j = nlohmann::json::array();
  for (int r = 0; r < M.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (int c = 0; c < M.cols(); ++c) row.push_back(M(r, c));
    j.push_back(row);
  }
  return j;
}
std::string text(const Eigen::MatrixXd& M) {
  std::ostringstream os;
  for (int r = 0; r < M.rows(); ++r) {
    os << "    [";
    for (int c = 0; c < M.cols(); ++c) os << (c ? ", " : "") << cstab::formatValue(M(r, c), 10);
    os << "]\n";
  }
  return os.str();
}
}  // namespace

int main(int argc, char** argv) {
  using namespace cstab;
  CLI::App app{"cstab-inspect: the nominal robot model of a problem at one configuration (x, J, M, C, in_workspace)"};
  std::string problem_path, theta_s, theta_dot_s, json_path;
  app.add_option("problem", problem_path, "problem file (YAML, DESIGN §6) with a robot: section")->required();
  app.add_option("--theta", theta_s, "joint positions, comma-separated (rad or m)")->required();
  app.add_option("--theta-dot", theta_dot_s, "joint velocities, comma-separated (default: zeros)");
  app.add_option("--json", json_path, "write the values to this JSON file");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  return runCommand("cstab-inspect", [&]() -> int {
    const Problem p = loadProblem(problem_path);
    const RobotModel m = loadProblemRobot(p);
    const UncertainModel um(m, p.uncertainty, p.path);  // validates the uncertainty set against the chain
    const int n = m.dof();
    const Eigen::VectorXd q = parseList(theta_s, "--theta", n);
    const Eigen::VectorXd qd = theta_dot_s.empty() ? Eigen::VectorXd::Zero(n) : parseList(theta_dot_s, "--theta-dot", n);
    const auto f = forwardKinematics<double>(m, q);
    const Eigen::MatrixXd J = taskJacobian(m, f), M = massMatrix(m, f);
    const Eigen::VectorXd C = biasForces(m, f, qd, m.gravity);
    // task coordinates: positions, and for rx, ry, rz the roll-pitch-yaw angles of the tip
    const Eigen::Vector3d ypr = f.R_tip.eulerAngles(2, 1, 0);
    Eigen::VectorXd x(m.task_rows.size());
    for (size_t r = 0; r < m.task_rows.size(); ++r) {
      const int row = m.task_rows[r];
      x(r) = row < 3 ? f.p_tip(row) : ypr(5 - row);  // rx = roll = ypr(2), ry = pitch, rz = yaw
    }
    bool in_ws = true;
    if (p.workspace) {
      const Workspace w(m, *p.workspace, p.path);
      w.seeds(1);  // a workspace that no configuration within the limits reaches is an error
      in_ws = w.contains(q);
    }
    else {
      for (int i = 0; i < n; ++i)
        if (m.joints[i].limited && (q(i) < m.joints[i].lower || q(i) > m.joints[i].upper)) in_ws = false;
    }
    std::cout << "cstab-inspect: " << problem_path << " (" << m.name << ", " << n << " joints, base " << m.base << ", tip "
              << m.tip << ")\n";
    std::cout << "  x = " << text(x.transpose()).substr(4);
    std::cout << "  J =\n" << text(J) << "  M =\n" << text(M) << "  C =\n" << text(C) << "  in_workspace = "
              << (in_ws ? "true" : "false") << "\n";
    for (const std::string& note : m.notes) std::cout << "  note: " << note << "\n";
    for (int row : m.task_rows)
      if (row >= 3) {
        std::cout << "  note: rx, ry, rz in x are the roll, pitch and yaw (Z-Y-X Euler angles) of the tip frame\n";
        break;
      }
    if (!json_path.empty()) {
      nlohmann::json j;
      j["theta"] = std::vector<double>(q.data(), q.data() + n);
      j["theta_dot"] = std::vector<double>(qd.data(), qd.data() + n);
      j["x"] = std::vector<double>(x.data(), x.data() + x.size());
      j["J"] = rows(J);
      j["M"] = rows(M);
      j["C"] = std::vector<double>(C.data(), C.data() + n);
      j["in_workspace"] = in_ws;
      j["gravity"] = {m.gravity(0), m.gravity(1), m.gravity(2)};
      std::ofstream out(json_path);
      if (!out) throw InputError(json_path + ": cannot write the JSON file");
      out << j.dump(2) << "\n";
    }
    return 0;
  });
}
