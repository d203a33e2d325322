// Problem files: the bundled ones load; every class of bad input is an InputError that
// names the file, the line and the expected form.
#include "cstab/io/problem.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <regex>

using namespace cstab;

namespace {
std::string writeTemp(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "cstab-test-problem";
  std::filesystem::create_directories(dir);
  const auto p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}
const char* kGood = R"(controller: {Kp: [100, 100], Kv: [10, 10]}
compliance: {H0: 1.9e-5, omega: 20, directions: [y]}
environment: {model: spring, stiffness: rigid}
bounds: {alpha_M: 2.86, alpha_JI: [13.0, 13.82]}
)";
// Loads `text` and returns the error message (empty if it loaded).
std::string errorOf(const std::string& name, const std::string& text) {
  const std::string path = writeTemp(name, text);
  try {
    loadProblem(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
void expectError(const std::string& name, const std::string& text, int line, const std::string& needle) {
  const std::string msg = errorOf(name, text);
  INFO("message: " << msg);
  REQUIRE_FALSE(msg.empty());
  CHECK(msg.find(name + ":" + std::to_string(line) + ":") != std::string::npos);
  CHECK(msg.find(needle) != std::string::npos);
  CHECK(msg.find("expected") != std::string::npos);
}
}  // namespace

TEST_CASE("the bundled section VII problem loads", "[problem]") {
  const Problem p = loadProblem("data/paper/section7.yaml");
  CHECK(p.joints == 2);
  CHECK(p.environment.rigid);
  CHECK(p.compliance->H0.value() == 1.9e-5);
  CHECK(p.compliance_directions == std::vector<int>{1});
  CHECK(p.bounds.at("alpha_M").value.upper == 2.86);
  CHECK(p.controller.sample_time.value() == 0.00797);
}

TEST_CASE("a good inline problem loads, with brackets", "[problem]") {
  const Problem p = loadProblem(writeTemp("good.yaml", kGood));
  CHECK(p.bounds.at("alpha_JI").value.lower == 13.0);
  CHECK(p.task_space == std::vector<std::string>{"x", "y"});
}

TEST_CASE("unknown keys (typos) are errors at their line", "[problem][bad]") {
  expectError("typo.yaml",
              "controller: {Kp: [100, 100], Kv: [10, 10]}\nenvironment:\n  model: spring\n  stifness: rigid\n", 4,
              "unknown key 'stifness'");
  expectError("typo2.yaml", std::string(kGood) + "bound: {}\n", 5, "unknown key 'bound'");
  expectError("typo3.yaml", std::string(kGood) + "analysis: {lti: exakt}\n", 5, "exakt");
}

TEST_CASE("wrong types and non-numbers", "[problem][bad]") {
  expectError("type1.yaml", "controller: {Kp: [100, 100], Kv: {a: 1}}\nenvironment: {stiffness: rigid}\n", 1, "Kv");
  expectError("nan1.yaml", "controller:\n  Kp: [100, abc]\n  Kv: [10, 10]\nenvironment: {stiffness: rigid}\n", 2,
              "not a number");
  expectError("nan2.yaml", "controller: {Kp: [100, 100], Kv: [10, 10]}\nenvironment: {stiffness: .nan}\n", 2,
              "environment.stiffness");
  expectError("type2.yaml", std::string(kGood) + "certify: {rel_tol: [1]}\n", 5, "rel_tol");
}

TEST_CASE("negative or zero gains", "[problem][bad]") {
  expectError("neg.yaml", "controller:\n  Kp: [100, -100]\n  Kv: [10, 10]\nenvironment: {stiffness: rigid}\n", 2,
              "must be positive");
  expectError("zero.yaml", "controller:\n  Kp: [100, 100]\n  Kv: 0\nenvironment: {stiffness: rigid}\n", 3,
              "must be positive");
  expectError("stiff.yaml", "controller: {Kp: [1, 1], Kv: [1, 1]}\nenvironment:\n  stiffness: -5\n", 3,
              "must be positive");
  expectError("h0.yaml",
              "controller: {Kp: [1, 1], Kv: [1, 1]}\nenvironment: {stiffness: rigid}\ncompliance: {H0: 0, omega: 20}\n", 3,
              "compliance.H0");
}

TEST_CASE("a compensator that is not stable", "[problem][bad]") {
  expectError("unstable.yaml",
              "controller: {Kp: [1, 1], Kv: [1, 1]}\nenvironment: {stiffness: rigid}\ncompliance:\n  omega: -20\n", 4,
              "unstable");
}

TEST_CASE("malformed YAML", "[problem][bad]") {
  expectError("bad.yaml", "controller: {Kp: [100, 100], Kv: [10, 10]\nenvironment: {stiffness: rigid}\n", 2,
              "malformed YAML");
  const std::string msg = errorOf("missing.yaml", "");
  CHECK(msg.find("empty") != std::string::npos);
  try {
    loadProblem("/nonexistent/dir/p.yaml");
    FAIL("no exception");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("/nonexistent/dir/p.yaml") != std::string::npos);
  }
}

TEST_CASE("structural errors: brackets, joints, directions, sections", "[problem][bad]") {
  expectError("br.yaml", "controller: {Kp: [1, 1], Kv: [1, 1]}\nenvironment: {stiffness: rigid}\nbounds:\n  alpha_M: [3, 2]\n",
              4, "lower > upper");
  expectError("joints.yaml", "controller: {Kp: 100, Kv: 10}\nenvironment: {stiffness: rigid}\n", 1,
              "number of joints");
  expectError("len.yaml", "controller: {Kp: [1, 1, 1], Kv: [1, 1]}\nenvironment: {stiffness: rigid}\n", 1, "entries");
  expectError("dir.yaml",
              "controller: {Kp: [1, 1], Kv: [1, 1]}\nenvironment: {stiffness: rigid}\ncompliance: {omega: 1, directions: [z]}\n",
              3, "'z'");
  expectError("noenv.yaml", "controller: {Kp: [1, 1], Kv: [1, 1]}\n", 1, "environment");
  expectError("poly.yaml",
              "controller: {Kp: [1, 1], Kv: [1, 1]}\nenvironment: {stiffness: rigid}\nworkspace:\n  polygon: [[0, 0], [1, 0]]\n",
              4, "at least 3 vertices");
  expectError("damp.yaml", "controller: {Kp: [1, 1], Kv: [1, 1]}\nenvironment: {stiffness: 10, damping: 2}\n", 2,
              "spring_damper");
}

TEST_CASE("uncertainty sets parse, and bad entries point at their line", "[problem][uncertainty]") {
  const std::string base = "robot: {urdf: r.urdf, base: b, tip: t, task_space: [x, y]}\n";
  const Problem p = loadProblem(writeTemp("unc.yaml", base +
                                                          "uncertainty:\n"
                                                          "  links:\n"
                                                          "    link2: {mass: [1.8, 2.2], com_offset: [[-0.01, 0.01], 0, 0]}\n"
                                                          "  payload: {link: tool, mass: [0.0, 0.5], com: [0, 0, 0]}\n"
                                                          "  friction: {shoulder: {viscous: [0, 0.1], coulomb: [0, 0.5]}}\n"));
  REQUIRE(p.uncertainty.links.size() == 1);
  CHECK(p.uncertainty.links[0].mass->hi == 2.2);
  CHECK(p.uncertainty.links[0].com_offset->at(0).lo == -0.01);
  CHECK(p.uncertainty.links[0].line == 4);
  CHECK(p.uncertainty.payload->mass.hi == 0.5);
  CHECK(p.uncertainty.friction[0].coulomb.hi == 0.5);
  CHECK_FALSE(p.has_controller);
  expectError("unc1.yaml", base + "uncertainty:\n  links:\n    link2: {mass: [-1, 2]}\n", 4, "negative");
  expectError("unc2.yaml", base + "uncertainty:\n  links:\n    link2: {mas: [1, 2]}\n", 4, "unknown key 'mas'");
  expectError("unc3.yaml", base + "uncertainty:\n  friction:\n    j1: {viscous: [0.2, 0.1]}\n", 4, "lower > upper");
}
