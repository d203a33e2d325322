// URDF -> RobotModel. urdfdom reads the model; TinyXML (which urdfdom itself uses) is
// asked first so that XML that is not well formed is reported with its line.
#include "cstab/errors.hpp"
#include "cstab/model/robot.hpp"

#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <locale>
#include <set>
#include <sstream>

namespace cstab {

Eigen::Matrix3d rpyToMatrix(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

RigidInertia combine(const RigidInertia& a, const RigidInertia& b) {
  RigidInertia r;
  r.mass = a.mass + b.mass;
  if (r.mass <= 0.0) {  // massless parts may still carry rotational inertia (PUMA link 1 in AKB)
    r.inertia = a.inertia + b.inertia;
    return r;
  }
  r.com = (a.mass * a.com + b.mass * b.com) / r.mass;
  auto shift = [&](const RigidInertia& x) {
    const Eigen::Vector3d d = x.com - r.com;
    return Eigen::Matrix3d(x.inertia + x.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  r.inertia = shift(a) + shift(b);
  return r;
}

RigidInertia transformed(const RigidInertia& b, const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
  RigidInertia r;
  r.mass = b.mass;
  r.com = R * b.com + p;
  r.inertia = R * b.inertia * R.transpose();
  return r;
}

std::vector<int> taskRows(const std::vector<std::string>& names, int dof, const std::string& where) {
  static const std::vector<std::string> all = {"x", "y", "z", "rx", "ry", "rz"};
  std::vector<int> rows;
  for (const std::string& s : names) {
    auto it = std::find(all.begin(), all.end(), s);
    if (it == all.end()) throw InputError(where + ": unknown task coordinate '" + s + "'; expected x, y, z, rx, ry, rz");
    rows.push_back(static_cast<int>(it - all.begin()));
  }
  if (static_cast<int>(rows.size()) != dof) {
    std::ostringstream os;
    os << where << ": robot.task_space has " << rows.size() << " coordinates but the chain has " << dof
       << " moving joints; expected one task coordinate per joint (J must be square, section II)";
    throw InputError(os.str());
  }
  return rows;
}

namespace {

struct Pose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Pose operator*(const Pose& o) const { return {R * o.R, R * o.p + p}; }
};

Pose toPose(const urdf::Pose& u) {
  Pose q;
  q.R = Eigen::Quaterniond(u.rotation.w, u.rotation.x, u.rotation.y, u.rotation.z).normalized().toRotationMatrix();
  q.p = Eigen::Vector3d(u.position.x, u.position.y, u.position.z);
  return q;
}

RigidInertia linkInertia(const urdf::LinkConstSharedPtr& l) {
  RigidInertia r;
  if (!l->inertial) return r;
  const urdf::Inertial& in = *l->inertial;
  const Pose o = toPose(in.origin);
  Eigen::Matrix3d I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  r.mass = in.mass;
  r.com = o.p;
  r.inertia = o.R * I * o.R.transpose();
  return r;
}

// Lumps `link` and every link below it through fixed joints that are not on the chain.
void lumpFixed(const urdf::ModelInterface& model, const urdf::LinkConstSharedPtr& link, const Pose& body_to_link,
               const std::set<std::string>& chain_links, ChainJoint& body, std::vector<std::string>& notes) {
  const RigidInertia li = linkInertia(link);
  body.body = combine(body.body, transformed(li, body_to_link.R, body_to_link.p));
  body.parts.push_back(LinkPart{link->name, li, body_to_link.R, body_to_link.p});
  for (const auto& j : link->child_joints) {
    if (chain_links.count(j->child_link_name)) continue;
    if (j->type == urdf::Joint::FIXED)
      lumpFixed(model, model.getLink(j->child_link_name), body_to_link * toPose(j->parent_to_joint_origin_transform),
                chain_links, body, notes);
    else
      notes.push_back("side branch at joint '" + j->name + "' is not on the base-tip chain and is ignored");
  }
}

// Every link's inertial data must be finite with a mass >= 0, and every joint's pose, axis and
// limits finite: a negative mass has no centre of mass to lump a body at, and the bounds'
// physical arguments (kinetic energy >= 0) fail for it. An inertia that is not positive
// semidefinite is accepted as given (the bounds that need it check it themselves).
void checkValues(const TiXmlDocument& doc, const std::string& path) {
  // urdfdom logs an <inertial> number it cannot read (a mass of "nan", say) and goes on with a
  // default (mass 0) in its place: a different robot. The numbers are read again here.
  auto numbers = [](const char* text, int count) {  // `count` finite numbers, nothing else
    if (!text) return false;
    std::istringstream is(text);
    is.imbue(std::locale::classic());
    std::string tok;
    int k = 0;
    while (is >> tok) {
      char* end = nullptr;
      const double v = std::strtod(tok.c_str(), &end);
      if (end == tok.c_str() || *end != '\0' || !std::isfinite(v) || tok.find_first_of("xX") != std::string::npos)
        return false;  // (no hexadecimal: urdfdom would read it otherwise)
      ++k;
    }
    return k == count;
  };
  for (const TiXmlElement* e = doc.RootElement()->FirstChildElement("link"); e; e = e->NextSiblingElement("link")) {
    const char* name = e->Attribute("name");
    for (const TiXmlElement* in = e->FirstChildElement("inertial"); in; in = in->NextSiblingElement("inertial")) {
      auto bad = [&](const TiXmlElement* at, const std::string& what) {
        std::ostringstream os;
        os << path << ":" << at->Row() << ": link '" << (name ? name : "") << "': " << what;
        throw InputError(os.str());
      };
      const TiXmlElement* mass = in->FirstChildElement("mass");
      if (!mass || !numbers(mass->Attribute("value"), 1) || std::strtod(mass->Attribute("value"), nullptr) < 0.0)
        bad(mass ? mass : in, "expected <mass value=\"m\"/>, m a finite number >= 0 (kg)");
      if (const TiXmlElement* I = in->FirstChildElement("inertia"))
        for (const char* key : {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"})
          if (I->Attribute(key) && !numbers(I->Attribute(key), 1))
            bad(I, std::string("expected <inertia ") + key + "=\"...\"> a finite number (kg m^2)");
      if (const TiXmlElement* o = in->FirstChildElement("origin"))
        for (const char* key : {"xyz", "rpy"})
          if (o->Attribute(key) && !numbers(o->Attribute(key), 3))
            bad(o, std::string("expected <origin ") + key + "=\"a b c\"> with three finite numbers");
    }
  }
  for (const TiXmlElement* e = doc.RootElement()->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint")) {
    const char* name = e->Attribute("name");
    auto check = [&](const char* child, const char* key, int count, const char* expected) {
      for (const TiXmlElement* c = e->FirstChildElement(child); c; c = c->NextSiblingElement(child))
        if (c->Attribute(key) && !numbers(c->Attribute(key), count)) {
          std::ostringstream os;
          os << path << ":" << c->Row() << ": joint '" << (name ? name : "") << "': expected " << expected;
          throw InputError(os.str());
        }
    };
    check("origin", "xyz", 3, "<origin xyz=\"a b c\"> with three finite numbers");
    check("origin", "rpy", 3, "<origin rpy=\"a b c\"> with three finite numbers");
    check("axis", "xyz", 3, "<axis xyz=\"a b c\"> with three finite numbers");
    check("limit", "lower", 1, "<limit lower=\"...\"> a finite number");
    check("limit", "upper", 1, "<limit upper=\"...\"> a finite number");
  }
}

}  // namespace

RobotModel loadUrdfChain(const std::string& path, const std::string& base, const std::string& tip) {
  // the file is read once: TinyXML checks it and gives the lines, urdfdom builds from the same text
  std::string text;
  {
    std::ifstream f(path, std::ios::binary);
    if (!f) throw InputError(path + ": cannot open the URDF file; expected a readable URDF (robot.urdf)");
    std::ostringstream ss;
    ss << f.rdbuf();
    text = ss.str();
  }
  TiXmlDocument doc;
  {
    doc.Parse(text.c_str(), nullptr, TIXML_ENCODING_UNKNOWN);
    if (doc.Error()) {
      std::ostringstream os;
      os << path << ":" << doc.ErrorRow() << ":" << doc.ErrorCol() << ": not well-formed XML (" << doc.ErrorDesc()
         << "); expected a URDF document";
      throw InputError(os.str());
    }
    if (!doc.RootElement() || std::string(doc.RootElement()->Value()) != "robot")
      throw InputError(path + ": the root element is not <robot>; expected a URDF document");
  }
  checkValues(doc, path);  // before urdfdom, which reads some bad numbers as defaults
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text);
  if (!model) throw InputError(path + ": urdfdom could not build a model from this URDF (see its message above)");
  std::ostringstream names;
  {
    std::vector<urdf::LinkSharedPtr> links;
    model->getLinks(links);
    for (size_t i = 0; i < links.size(); ++i) names << (i ? ", " : "") << links[i]->name;
  }
  const urdf::LinkConstSharedPtr lb = model->getLink(base), lt = model->getLink(tip);
  if (!lb) throw InputError(path + ": link '" + base + "' (robot.base) is not in the URDF; links: " + names.str());
  if (!lt) throw InputError(path + ": link '" + tip + "' (robot.tip) is not in the URDF; links: " + names.str());

  // the joints from base down to tip
  std::vector<urdf::JointConstSharedPtr> chain;
  std::set<std::string> chain_links{tip};
  for (urdf::LinkConstSharedPtr l = lt; l->name != base;) {
    if (!l->parent_joint)
      throw InputError(path + ": link '" + tip + "' is not below link '" + base + "'; expected robot.tip below robot.base");
    chain.push_back(l->parent_joint);
    l = model->getLink(l->parent_joint->parent_link_name);
    chain_links.insert(l->name);
  }
  std::reverse(chain.begin(), chain.end());

  RobotModel m;
  m.name = model->getName();
  m.base = base;
  m.tip = tip;
  Pose body_to_link;  // from the current moving body (or the base) to the current link
  bool have_body = false;
  for (const auto& j : chain) {
    const Pose o = toPose(j->parent_to_joint_origin_transform);
    const urdf::LinkConstSharedPtr child = model->getLink(j->child_link_name);
    if (j->type == urdf::Joint::FIXED) {
      body_to_link = body_to_link * o;
      if (have_body) lumpFixed(*model, child, body_to_link, chain_links, m.joints.back(), m.notes);
      continue;
    }
    ChainJoint cj;
    cj.name = j->name;
    cj.child_link = child->name;
    if (j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::CONTINUOUS) cj.kind = JointKind::Revolute;
    else if (j->type == urdf::Joint::PRISMATIC) cj.kind = JointKind::Prismatic;
    else
      throw InputError(path + ": joint '" + j->name +
                       "' is floating or planar; expected revolute, continuous, prismatic or fixed joints");
    const Pose origin = body_to_link * o;
    cj.R_origin = origin.R;
    cj.p_origin = origin.p;
    Eigen::Vector3d axis(j->axis.x, j->axis.y, j->axis.z);
    if (!(axis.norm() > 0.0)) throw InputError(path + ": joint '" + j->name + "' has a zero axis; expected a non-zero <axis xyz>");
    cj.axis = axis.normalized();
    if (j->type != urdf::Joint::CONTINUOUS && j->limits) {
      cj.lower = j->limits->lower;
      cj.upper = j->limits->upper;
      cj.limited = cj.lower < cj.upper;
    }
    m.joints.push_back(cj);
    have_body = true;
    body_to_link = Pose{};
    lumpFixed(*model, child, body_to_link, chain_links, m.joints.back(), m.notes);
  }
  if (m.joints.empty())
    throw InputError(path + ": no moving joint between '" + base + "' and '" + tip + "'; expected a chain with joints");
  m.R_tip = body_to_link.R;
  m.p_tip = body_to_link.p;
  return m;
}

}  // namespace cstab
