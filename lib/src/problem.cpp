#include "cstab/io/problem.hpp"

#include "cstab/errors.hpp"

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

namespace cstab {

namespace {

const std::vector<std::string> kTaskNames = {"x", "y", "z", "rx", "ry", "rz"};

struct Ctx {
  std::string file;

  [[noreturn]] void fail(const YAML::Mark& m, const std::string& what, const std::string& expected = "") const {
    std::ostringstream os;
    os << file;
    if (m.line >= 0) os << ":" << m.line + 1 << ":" << m.column + 1;
    os << ": " << what;
    if (!expected.empty()) os << "; expected " << expected;
    throw InputError(os.str());
  }
  [[noreturn]] void fail(const YAML::Node& n, const std::string& what, const std::string& expected = "") const {
    fail(n.Mark(), what, expected);
  }

  void keys(const YAML::Node& n, const std::string& section, const std::vector<std::string>& allowed) const {
    if (!n.IsMap()) fail(n, section + " must be a mapping", "keys " + join(allowed));
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string k = it->first.Scalar();
      if (std::find(allowed.begin(), allowed.end(), k) == allowed.end())
        fail(it->first, "unknown key '" + k + "' in " + section, "one of " + join(allowed));
    }
  }
  static std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
    return s;
  }

  double number(const YAML::Node& n, const std::string& what, const std::string& expected = "a number") const {
    if (!n.IsScalar()) fail(n, what + " must be a number", expected);
    const std::string& s = n.Scalar();
    double v = 0.0;
    try {
      size_t pos = 0;
      v = std::stod(s, &pos);
      if (pos != s.size()) throw std::invalid_argument(s);
    } catch (const std::exception&) {
      fail(n, what + " is '" + s + "', not a number", expected);
    }
    if (!std::isfinite(v)) fail(n, what + " is not a finite number", expected);
    return v;
  }
  double positive(const YAML::Node& n, const std::string& what, const std::string& unit) const {
    const double v = number(n, what, "a positive number (" + unit + ")");
    if (!(v > 0.0)) fail(n, what + " must be positive, got " + n.Scalar(), "a positive number (" + unit + ")");
    return v;
  }
  std::string string(const YAML::Node& n, const std::string& what) const {
    if (!n.IsScalar() || n.Scalar().empty()) fail(n, what + " must be a non-empty string", "a string");
    return n.Scalar();
  }
  std::array<double, 2> pair(const YAML::Node& n, const std::string& what, bool ordered) const {
    if (!n.IsSequence() || n.size() != 2) fail(n, what + " must be a pair", "[lower, upper]");
    std::array<double, 2> p{{number(n[0], what + " lower end"), number(n[1], what + " upper end")}};
    if (ordered && !(p[0] <= p[1])) fail(n, what + " has lower > upper", "[lower, upper] with lower <= upper");
    return p;
  }
  YAML::Node require(const YAML::Node& parent, const std::string& key, const std::string& section,
                     const std::string& expected) const {
    const YAML::Node n = parent[key];
    if (!n) fail(parent, section + " needs '" + key + "'", expected);
    return n;
  }
};

// Per-joint gain: a number (broadcast) or a list of numbers.
std::vector<double> gainList(const Ctx& c, const YAML::Node& n, const std::string& what, bool& is_list) {
  const std::string form = "a positive number or a list of positive numbers, one per joint";
  std::vector<double> v;
  if (n.IsSequence()) {
    is_list = true;
    if (n.size() == 0) c.fail(n, what + " is an empty list", form);
    for (size_t i = 0; i < n.size(); ++i) v.push_back(c.positive(n[i], what + "[" + std::to_string(i) + "]", form));
  } else {
    is_list = false;
    v.push_back(c.positive(n, what, form));
  }
  return v;
}

}  // namespace

const std::vector<std::string>& quantityKeys() {
  static const std::vector<std::string> k = {"alpha_M",  "alpha_JI", "alpha_J",  "alpha_Kin", "beta_Kin",
                                             "alpha_M1", "alpha_M2", "alpha_dC", "alpha_xi"};
  return k;
}

Problem loadProblem(const std::string& path) {
  Ctx c{path};
  Problem p;
  p.path = path;
  {
    std::ifstream f(path);
    if (!f) throw InputError(path + ": cannot open the problem file; expected a readable YAML file");
  }
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::ParserException& e) {
    c.fail(e.mark, "malformed YAML: " + e.msg, "a YAML mapping (see DESIGN §6)");
  } catch (const YAML::Exception& e) {
    throw InputError(path + ": cannot read YAML: " + e.what());
  }
  if (!root || root.IsNull()) throw InputError(path + ": the problem file is empty; expected a YAML mapping");
  c.keys(root, "the problem file",
         {"robot", "workspace", "uncertainty", "controller", "compliance", "environment", "certify", "analysis", "bounds"});
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();

  if (const YAML::Node r = root["robot"]) {
    c.keys(r, "robot", {"urdf", "base", "tip", "task_space", "gravity"});
    RobotSpec rs;
    rs.urdf = (dir / c.string(c.require(r, "urdf", "robot", "urdf: path/to/robot.urdf"), "robot.urdf")).string();
    rs.base = c.string(c.require(r, "base", "robot", "base: <link name>"), "robot.base");
    rs.tip = c.string(c.require(r, "tip", "robot", "tip: <link name>"), "robot.tip");
    const YAML::Node ts = c.require(r, "task_space", "robot", "task_space: [x, y]");
    if (!ts.IsSequence() || ts.size() == 0) c.fail(ts, "robot.task_space must be a non-empty list", "a list of x, y, z, rx, ry, rz");
    for (size_t i = 0; i < ts.size(); ++i) {
      const std::string s = c.string(ts[i], "robot.task_space entry");
      if (std::find(kTaskNames.begin(), kTaskNames.end(), s) == kTaskNames.end())
        c.fail(ts[i], "unknown task coordinate '" + s + "'", "one of x, y, z, rx, ry, rz");
      if (std::find(rs.task_space.begin(), rs.task_space.end(), s) != rs.task_space.end())
        c.fail(ts[i], "task coordinate '" + s + "' appears twice", "each coordinate at most once");
      rs.task_space.push_back(s);
    }
    if (const YAML::Node g = r["gravity"]) {
      if (!g.IsSequence() || g.size() != 3) c.fail(g, "robot.gravity must have 3 components", "[gx, gy, gz] in m/s^2");
      for (int i = 0; i < 3; ++i) rs.gravity[i] = c.number(g[i], "robot.gravity component");
    }
    p.robot = rs;
  }
  if (const YAML::Node w = root["workspace"]) {
    c.keys(w, "workspace", {"polygon", "height", "joint_limits", "max_joint_speed"});
    WorkspaceSpec ws;
    if (const YAML::Node poly = w["polygon"]) {
      if (!poly.IsSequence()) c.fail(poly, "workspace.polygon must be a list of points", "[[x1, y1], [x2, y2], [x3, y3], ...]");
      for (size_t i = 0; i < poly.size(); ++i) ws.polygon.push_back(c.pair(poly[i], "polygon vertex", false));
      if (ws.polygon.size() < 3)
        c.fail(poly, "workspace.polygon has " + std::to_string(ws.polygon.size()) + " vertices", "at least 3 vertices");
    }
    if (const YAML::Node h = w["height"]) ws.height = c.pair(h, "workspace.height", true);
    if (const YAML::Node jl = w["joint_limits"]) {
      if (!jl.IsSequence()) c.fail(jl, "workspace.joint_limits must be a list", "[[lo1, hi1], [lo2, hi2], ...]");
      for (size_t i = 0; i < jl.size(); ++i) ws.joint_limits.push_back(c.pair(jl[i], "joint limit", true));
    }
    if (const YAML::Node s = w["max_joint_speed"]) ws.max_joint_speed = c.positive(s, "workspace.max_joint_speed", "rad/s");
    p.workspace = ws;
  }
  if (const YAML::Node u = root["uncertainty"]) {
    c.keys(u, "uncertainty", {"links", "payload", "friction"});
    p.has_uncertainty = true;
    auto range = [&](const YAML::Node& n, const std::string& what, bool nonneg) {
      Range r;
      if (n.IsSequence()) {
        const auto pr = c.pair(n, what, true);
        r = {pr[0], pr[1]};
      } else {
        const double v = c.number(n, what, "a number or [lower, upper]");
        r = {v, v};
      }
      if (nonneg && r.lo < 0.0) c.fail(n, what + " is negative", "a non-negative number or [lower, upper]");
      return r;
    };
    auto triple = [&](const YAML::Node& n, const std::string& what) {
      if (!n.IsSequence() || n.size() != 3) c.fail(n, what + " must have 3 components", "[x, y, z], each a number or [lower, upper]");
      std::array<Range, 3> t;
      for (int i = 0; i < 3; ++i) t[i] = range(n[i], what, false);
      return t;
    };
    if (const YAML::Node links = u["links"]) {
      if (!links.IsMap()) c.fail(links, "uncertainty.links must be a mapping", "link_name: {mass: [lo, hi]}");
      for (auto it = links.begin(); it != links.end(); ++it) {
        const std::string name = it->first.Scalar();
        const YAML::Node v = it->second;
        c.keys(v, "uncertainty.links." + name, {"mass", "com_offset", "inertia"});
        LinkUncertaintySpec l;
        l.link = name;
        l.line = it->first.Mark().line + 1;
        if (const YAML::Node m = v["mass"]) {
          l.mass = range(m, "uncertainty.links." + name + ".mass", true);
          if (!(l.mass->hi > 0.0)) c.fail(m, "uncertainty.links." + name + ".mass is zero", "a positive mass range (kg)");
        }
        if (const YAML::Node co = v["com_offset"]) l.com_offset = triple(co, "uncertainty.links." + name + ".com_offset");
        if (const YAML::Node in = v["inertia"]) {
          c.keys(in, "uncertainty.links." + name + ".inertia", {"ixx", "iyy", "izz", "ixy", "ixz", "iyz"});
          std::array<Range, 6> t;
          const char* keys[6] = {"ixx", "iyy", "izz", "ixy", "ixz", "iyz"};
          for (int i = 0; i < 6; ++i) {
            const YAML::Node e = in[keys[i]];
            if (!e) c.fail(in, "uncertainty.links." + name + ".inertia needs " + keys[i], "all of ixx, iyy, izz, ixy, ixz, iyz");
            t[i] = range(e, std::string("inertia ") + keys[i], i < 3);
          }
          l.inertia = t;
        }
        p.uncertainty.links.push_back(l);
      }
    }
    if (const YAML::Node pl = u["payload"]) {
      c.keys(pl, "uncertainty.payload", {"link", "mass", "com"});
      PayloadSpec ps;
      ps.link = c.string(c.require(pl, "link", "uncertainty.payload", "link: <link name>"), "uncertainty.payload.link");
      ps.line = pl.Mark().line + 1;
      ps.mass = range(c.require(pl, "mass", "uncertainty.payload", "mass: [0.0, 0.5]"), "uncertainty.payload.mass", true);
      if (const YAML::Node com = pl["com"]) ps.com = triple(com, "uncertainty.payload.com");
      p.uncertainty.payload = ps;
    }
    if (const YAML::Node fr = u["friction"]) {
      if (!fr.IsMap()) c.fail(fr, "uncertainty.friction must be a mapping", "joint_name: {viscous: [lo, hi], coulomb: [lo, hi]}");
      for (auto it = fr.begin(); it != fr.end(); ++it) {
        const std::string name = it->first.Scalar();
        c.keys(it->second, "uncertainty.friction." + name, {"viscous", "coulomb"});
        FrictionSpec f;
        f.joint = name;
        f.line = it->first.Mark().line + 1;
        if (const YAML::Node v = it->second["viscous"]) f.viscous = range(v, "friction viscous", true);
        if (const YAML::Node v = it->second["coulomb"]) f.coulomb = range(v, "friction coulomb", true);
        p.uncertainty.friction.push_back(f);
      }
    }
  }

  // controller: required for a file without robot: (synthesis only)
  const YAML::Node ctl = p.robot ? root["controller"] : c.require(root, "controller", "the problem file", "controller: {Kp: 100, Kv: 10}");
  bool kp_list = false, kv_list = false;
  std::vector<double> kp, kv;
  int n = 0;
  if (ctl) {
    c.keys(ctl, "controller", {"Kp", "Kv", "sample_time"});
    kp = gainList(c, c.require(ctl, "Kp", "controller", "Kp: 100"), "controller.Kp", kp_list);
    kv = gainList(c, c.require(ctl, "Kv", "controller", "Kv: 10"), "controller.Kv", kv_list);
    if (const YAML::Node st = ctl["sample_time"]) p.controller.sample_time = c.positive(st, "controller.sample_time", "s");
    if (kp_list && kv_list && kp.size() != kv.size())
      c.fail(ctl, "controller.Kp has " + std::to_string(kp.size()) + " entries but Kv has " + std::to_string(kv.size()),
             "lists of equal length, one entry per joint");
    if (kp_list) n = static_cast<int>(kp.size());
    if (kv_list) n = static_cast<int>(kv.size());
  }
  p.has_controller = static_cast<bool>(ctl);
  if (p.robot) {
    const int nr = static_cast<int>(p.robot->task_space.size());
    if (n != 0 && n != nr)
      c.fail(ctl, "controller gains have " + std::to_string(n) + " entries but robot.task_space has " + std::to_string(nr),
             "one gain per joint (J is square, so joints = task coordinates)");
    n = nr;
  }
  if (n == 0)
    c.fail(ctl, "the number of joints is unknown",
           "Kp and Kv as per-joint lists (e.g. Kp: [100, 100]) or a robot: section");
  p.joints = n;
  p.controller.per_joint = kp_list || kv_list;
  if (ctl) {
    p.controller.gains.Kp.resize(n);
    p.controller.gains.Kv.resize(n);
    for (int i = 0; i < n; ++i) {
      p.controller.gains.Kp(i) = kp_list ? kp[i] : kp[0];
      p.controller.gains.Kv(i) = kv_list ? kv[i] : kv[0];
    }
  }
  if (p.robot) p.task_space = p.robot->task_space;
  else if (n == 2) p.task_space = {"x", "y"};
  else if (n == 3) p.task_space = {"x", "y", "z"};
  else if (n == 6) p.task_space = kTaskNames;
  else c.fail(ctl, "no default task space for " + std::to_string(n) + " joints", "a robot: section with task_space");

  if (const YAML::Node cm = root["compliance"]) {
    c.keys(cm, "compliance", {"H0", "omega", "directions"});
    ComplianceSpec cs;
    if (const YAML::Node h = cm["H0"]) cs.H0 = c.positive(h, "compliance.H0", "m/N");
    const YAML::Node om = c.require(cm, "omega", "compliance", "omega: 20 (rad/s), the filter H0/(s/omega + 1) of (45)");
    const double w = c.number(om, "compliance.omega", "a positive number (rad/s)");
    if (!(w > 0.0))
      c.fail(om, "compliance.omega = " + om.Scalar() + " makes H = H0/(s/omega + 1) unstable (its pole is at -omega)",
             "a positive number (rad/s)");
    cs.omega = w;
    if (const YAML::Node d = cm["directions"]) {
      if (!d.IsSequence() || d.size() == 0) c.fail(d, "compliance.directions must be a non-empty list", "a list of task coordinates, e.g. [y]");
      for (size_t i = 0; i < d.size(); ++i) {
        const std::string s = c.string(d[i], "compliance direction");
        auto it = std::find(p.task_space.begin(), p.task_space.end(), s);
        if (it == p.task_space.end())
          c.fail(d[i], "compliance direction '" + s + "' is not a task coordinate", "one of " + Ctx::join(p.task_space));
        const int idx = static_cast<int>(it - p.task_space.begin());
        if (std::find(p.compliance_directions.begin(), p.compliance_directions.end(), idx) != p.compliance_directions.end())
          c.fail(d[i], "compliance direction '" + s + "' appears twice", "each direction at most once");
        p.compliance_directions.push_back(idx);
        cs.directions.push_back(s);
      }
    } else {
      cs.directions = p.task_space;
      for (int i = 0; i < static_cast<int>(p.task_space.size()); ++i) p.compliance_directions.push_back(i);
    }
    p.compliance = cs;
  }

  const YAML::Node env =
      p.robot ? root["environment"] : c.require(root, "environment", "the problem file", "environment: {model: spring, stiffness: rigid}");
  p.has_environment = static_cast<bool>(env);
  if (env) {
  c.keys(env, "environment", {"model", "stiffness", "damping"});
  if (const YAML::Node m = env["model"]) {
    const std::string s = c.string(m, "environment.model");
    if (s == "spring") p.environment.model = EnvironmentModel::Spring;
    else if (s == "spring_damper") p.environment.model = EnvironmentModel::SpringDamper;
    else c.fail(m, "unknown environment.model '" + s + "'", "spring or spring_damper");
  }
  const YAML::Node st = c.require(env, "stiffness", "environment", "stiffness: rigid, or a positive number in N/m");
  if (st.IsScalar() && st.Scalar() == "rigid") {
    p.environment.rigid = true;
  } else {
    p.environment.rigid = false;
    p.environment.stiffness = c.number(st, "environment.stiffness", "rigid, or a positive number in N/m");
    if (!(p.environment.stiffness > 0.0))
      c.fail(st, "environment.stiffness must be positive", "rigid, or a positive number in N/m");
  }
  if (const YAML::Node d = env["damping"]) {
    if (p.environment.model != EnvironmentModel::SpringDamper)
      c.fail(d, "environment.damping applies to model: spring_damper only", "no damping with model: spring");
    p.environment.damping = c.number(d, "environment.damping", "a non-negative number (N s/m)");
    if (p.environment.damping < 0.0) c.fail(d, "environment.damping is negative", "a non-negative number (N s/m)");
  }
  }

  if (const YAML::Node ce = root["certify"]) {
    c.keys(ce, "certify", {"rel_tol", "time_limit"});
    if (const YAML::Node r = ce["rel_tol"]) {
      p.rel_tol = c.number(r, "certify.rel_tol", "a number in (0, 1)");
      if (!(p.rel_tol > 0.0 && p.rel_tol < 1.0)) c.fail(r, "certify.rel_tol out of range", "a number in (0, 1)");
    }
    if (const YAML::Node t = ce["time_limit"]) p.time_limit = c.positive(t, "certify.time_limit", "s");
  }
  if (const YAML::Node an = root["analysis"]) {
    c.keys(an, "analysis", {"lti"});
    if (const YAML::Node l = an["lti"]) {
      const std::string s = c.string(l, "analysis.lti");
      if (s == "exact") p.lti_mode = LtiMode::Exact;
      else if (s == "paper") p.lti_mode = LtiMode::Paper;
      else c.fail(l, "unknown analysis.lti '" + s + "'", "exact or paper");
    }
  }
  if (const YAML::Node b = root["bounds"]) {
    c.keys(b, "bounds", quantityKeys());
    for (auto it = b.begin(); it != b.end(); ++it) {
      const std::string k = it->first.Scalar();
      const YAML::Node v = it->second;
      const std::string form = "a non-negative number or a bracket [lower, upper]";
      Bracket br;
      if (v.IsSequence()) {
        const auto pr = c.pair(v, "bounds." + k, true);
        br = {pr[0], pr[1]};
      } else {
        const double x = c.number(v, "bounds." + k, form);
        br = Bracket::exact(x);
      }
      if (br.lower < 0.0) c.fail(v, "bounds." + k + " is negative (it bounds a norm)", form);
      p.bounds[k] = QuantityBracket{br, "given"};
    }
  }
  return p;
}

void mergeBoundsReport(const std::string& json_path, Quantities& q) {
  std::ifstream f(json_path);
  if (!f) throw InputError(json_path + ": cannot open the bounds report; expected a JSON file from cstab-certify");
  nlohmann::json j;
  try {
    f >> j;
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(json_path + ": malformed JSON at byte " + std::to_string(e.byte) + "; expected a cstab-certify report");
  }
  if (!j.is_object() || !j.contains("quantities") || !j["quantities"].is_object())
    throw InputError(json_path + ": no 'quantities' object; expected a cstab-certify report (DESIGN §6)");
  for (auto it = j["quantities"].begin(); it != j["quantities"].end(); ++it) {
    const std::string& k = it.key();
    if (std::find(quantityKeys().begin(), quantityKeys().end(), k) == quantityKeys().end())
      throw InputError(json_path + ": unknown quantity '" + k + "'; expected keys of DESIGN §3");
    const nlohmann::json& v = it.value();
    const std::string status = v.value("status", "");
    Bracket b;
    if (status != "unbounded") {
      if (!v.contains("lower") || !v["lower"].is_number())
        throw InputError(json_path + ": quantities." + k + ".lower is missing or not a number");
      b.lower = v["lower"].get<double>();
    }
    if (status == "unbounded") {
      b.lower = std::numeric_limits<double>::infinity();
      b.upper = std::numeric_limits<double>::infinity();
    } else if (status == "time_limit" && v.contains("upper") && v["upper"].is_null()) {
      b.upper = std::numeric_limits<double>::infinity();  // no finite bound was reached
    } else {
      if (!v.contains("upper") || !v["upper"].is_number())
        throw InputError(json_path + ": quantities." + k + ".upper is missing or not a number");
      b.upper = v["upper"].get<double>();
    }
    if (!(b.lower >= 0.0) || !(b.lower <= b.upper))
      throw InputError(json_path + ": quantities." + k + " is not a bracket 0 <= lower <= upper");
    q[k] = QuantityBracket{b, status.empty() ? "report" : "report (" + status + ")"};
  }
}

void applyQuantityDefaults(const Problem& p, Quantities& q) {
  if (!p.has_uncertainty) {
    if (!q.count("alpha_M1")) q["alpha_M1"] = {Bracket::exact(0.0), "default: no uncertainty set, M = M-bar"};
    if (!q.count("alpha_dC")) q["alpha_dC"] = {Bracket::exact(0.0), "default: no uncertainty set, C = C-bar"};
  }
  if (p.environment.model == EnvironmentModel::Spring && !q.count("alpha_Kin") && q.count("alpha_J")) {
    QuantityBracket k = q.at("alpha_J");
    k.source = "default: alpha_J (spring environment, DESIGN §3)";
    q["alpha_Kin"] = k;
  }
}

}  // namespace cstab
