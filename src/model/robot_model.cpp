#include "humanoid_skills/model/robot_model.h"

#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "humanoid_skills/common/errors.h"
#include "humanoid_skills/model/urdf_writer.h"

namespace humanoid_skills::model {
namespace fs = std::filesystem;
namespace {

Eigen::Isometry3d toIso(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() << p.position.x, p.position.y, p.position.z;
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return t;
}

std::string readFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    throw ModelLoadError(path + ": cannot open the URDF; check the path (generate the robot files "
                         "with `generate_urdf config/robots/humanoid.yaml config/objects.yaml urdf`)");
  }
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// The package root of a URDF: the first ancestor directory that holds a package.xml.
std::string packageRootOf(const std::string& urdf_path) {
  fs::path p = fs::absolute(urdf_path).parent_path();
  while (!p.empty() && p != p.root_path()) {
    if (fs::exists(p / "package.xml")) return p.string();
    p = p.parent_path();
  }
  return fs::absolute(urdf_path).parent_path().string();
}

std::string resolveMesh(const std::string& filename, const std::string& package_root,
                        const std::string& source) {
  const std::string pkg = "package://";
  if (filename.rfind(pkg, 0) == 0) {
    const auto slash = filename.find('/', pkg.size());
    if (slash == std::string::npos) {
      throw ModelLoadError(source + ": mesh filename '" + filename + "' has no path after the package");
    }
    return (fs::path(package_root) / filename.substr(slash + 1)).string();
  }
  if (filename.rfind("file://", 0) == 0) return filename.substr(7);
  return (fs::path(package_root) / filename).string();
}

}  // namespace

void loadStl(const std::string& path, std::vector<Eigen::Vector3d>& vertices,
             std::vector<std::array<int, 3>>& triangles) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw ModelLoadError(path + ": cannot open the mesh file; regenerate the meshes with generate_urdf");
  std::string data((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  std::vector<Eigen::Vector3d> raw;
  if (data.rfind("solid", 0) == 0 && data.find("facet") != std::string::npos) {
    std::istringstream in(data);
    std::string tok;
    while (in >> tok) {
      if (tok == "vertex") {
        Eigen::Vector3d v;
        in >> v.x() >> v.y() >> v.z();
        raw.push_back(v);
      }
    }
  } else if (data.size() >= 84) {
    std::uint32_t n = 0;
    std::memcpy(&n, data.data() + 80, 4);
    if (data.size() < 84 + 50ull * n) throw ModelLoadError(path + ": truncated binary STL");
    for (std::uint32_t i = 0; i < n; ++i) {
      for (int k = 0; k < 3; ++k) {
        float xyz[3];
        std::memcpy(xyz, data.data() + 84 + 50 * i + 12 + 12 * k, 12);
        raw.emplace_back(xyz[0], xyz[1], xyz[2]);
      }
    }
  }
  if (raw.empty() || raw.size() % 3 != 0) throw ModelLoadError(path + ": not a valid STL mesh");
  vertices.clear();
  triangles.clear();
  for (std::size_t i = 0; i < raw.size(); i += 3) {
    std::array<int, 3> t{};
    for (int k = 0; k < 3; ++k) {
      int idx = -1;
      for (std::size_t j = 0; j < vertices.size(); ++j) {
        if ((vertices[j] - raw[i + k]).norm() < 1e-9) idx = static_cast<int>(j);
      }
      if (idx < 0) {
        idx = static_cast<int>(vertices.size());
        vertices.push_back(raw[i + k]);
      }
      t[k] = idx;
    }
    triangles.push_back(t);
  }
}

RobotModel RobotModel::loadUrdf(const std::string& urdf_path) {
  return fromUrdfString(readFile(urdf_path), urdf_path, packageRootOf(urdf_path));
}

RobotModel RobotModel::fromUrdfString(const std::string& xml, const std::string& source,
                                      const std::string& package_root) {
  // Document order of the joints (urdfdom keeps them in a map).
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str()) != tinyxml2::XML_SUCCESS) {
    throw ModelLoadError(source + ": malformed XML (" + std::string(doc.ErrorStr()) +
                         "); fix the file or regenerate it with generate_urdf");
  }
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw ModelLoadError(source + ": no <robot> element; this is not a URDF");
  std::vector<std::string> joint_order;
  for (auto* e = robot->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint")) {
    const char* type = e->Attribute("type");
    const char* name = e->Attribute("name");
    const std::string t = type ? type : "";
    if (t != "revolute" && t != "continuous" && t != "fixed") {
      throw ModelLoadError(source + ": <joint name=\"" + std::string(name ? name : "?") +
                           "\" type=\"" + t +
                           "\">: unsupported joint type; humanoid_skills simulates revolute, "
                           "continuous and fixed joints (model a floating base as a root link "
                           "without a parent joint)");
    }
    joint_order.push_back(name ? name : "");
  }

  urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(xml);
  if (!urdf) {
    throw ModelLoadError(source + ": urdfdom could not parse the URDF (see the console error above "
                         "for the element); check it with `check_urdf " + source + "`");
  }
  RobotModel m;
  m.source_ = source;
  m.urdf_text_ = xml;
  m.name_ = urdf->getName();
  const auto root = urdf->getRoot();
  if (!root) throw ModelLoadError(source + ": the URDF has no root link");
  m.fixed_base_ = root->name == "world";

  std::map<std::string, int> link_index;
  auto addLink = [&](const urdf::LinkConstSharedPtr& l) {
    Link out;
    out.name = l->name;
    if (l->inertial) {
      const auto& in = *l->inertial;
      out.mass.mass = in.mass;
      const Eigen::Isometry3d o = toIso(in.origin);
      Eigen::Matrix3d i;
      i << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      out.mass.com = o.translation();
      out.mass.inertia = o.linear() * i * o.linear().transpose();
    }
    if (!(out.mass.mass > 0) && !(l->name == "world" && !l->getParent())) {
      throw ModelLoadError(source + ": <link name=\"" + l->name +
                           "\">: missing or zero <inertial> mass; every simulated link needs a "
                           "positive mass and an inertia");
    }
    for (const auto& c : l->collision_array) {
      if (!c || !c->geometry) continue;
      Shape s;
      s.pose = toIso(c->origin);
      switch (c->geometry->type) {
        case urdf::Geometry::SPHERE:
          s.type = Shape::Type::Sphere;
          s.radius = std::static_pointer_cast<urdf::Sphere>(c->geometry)->radius;
          break;
        case urdf::Geometry::BOX: {
          s.type = Shape::Type::Box;
          const auto& d = std::static_pointer_cast<urdf::Box>(c->geometry)->dim;
          s.size << d.x, d.y, d.z;
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto cyl = std::static_pointer_cast<urdf::Cylinder>(c->geometry);
          s.type = c->name.rfind(kCapsulePrefix, 0) == 0 ? Shape::Type::Capsule : Shape::Type::Cylinder;
          s.radius = cyl->radius;
          s.length = cyl->length;
          break;
        }
        case urdf::Geometry::MESH: {
          const auto mesh = std::static_pointer_cast<urdf::Mesh>(c->geometry);
          s.type = Shape::Type::Convex;
          s.mesh_file = resolveMesh(mesh->filename, package_root, source);
          loadStl(s.mesh_file, s.vertices, s.triangles);
          for (auto& v : s.vertices) v = v.cwiseProduct(Eigen::Vector3d(mesh->scale.x, mesh->scale.y, mesh->scale.z));
          break;
        }
      }
      out.shapes.push_back(s);
    }
    link_index[l->name] = static_cast<int>(m.links_.size());
    m.links_.push_back(out);
  };
  addLink(root);

  // Joints in document order, re-ordered so that every parent link precedes its children.
  std::vector<urdf::JointConstSharedPtr> pending;
  for (const auto& n : joint_order) {
    auto j = urdf->getJoint(n);
    if (!j) throw ModelLoadError(source + ": joint '" + n + "' was not parsed by urdfdom");
    pending.push_back(j);
  }
  while (!pending.empty()) {
    bool progress = false;
    for (auto it = pending.begin(); it != pending.end();) {
      const auto& uj = *it;
      if (!link_index.count(uj->parent_link_name)) {
        ++it;
        continue;
      }
      Joint j;
      j.name = uj->name;
      j.type = uj->type == urdf::Joint::FIXED ? Joint::Type::Fixed : Joint::Type::Revolute;
      j.parent_link = link_index[uj->parent_link_name];
      j.origin = toIso(uj->parent_to_joint_origin_transform);
      j.axis = Eigen::Vector3d(uj->axis.x, uj->axis.y, uj->axis.z);
      if (j.type == Joint::Type::Revolute) {
        if (j.axis.norm() < 1e-9) throw ModelLoadError(source + ": <joint name=\"" + j.name + "\">: zero <axis>");
        j.axis.normalize();
        if (uj->type == urdf::Joint::REVOLUTE) {
          if (!uj->limits) throw ModelLoadError(source + ": <joint name=\"" + j.name + "\">: revolute joint without <limit>");
          j.lower = uj->limits->lower;
          j.upper = uj->limits->upper;
        }
        if (uj->limits) j.effort = uj->limits->effort;
        if (uj->dynamics) j.damping = uj->dynamics->damping;
      }
      const int joint_idx = static_cast<int>(m.joints_.size());
      addLink(urdf->getLink(uj->child_link_name));
      m.links_.back().parent_joint = joint_idx;
      m.links_.back().parent_link = j.parent_link;
      j.child_link = static_cast<int>(m.links_.size()) - 1;
      m.joints_.push_back(j);
      it = pending.erase(it);
      progress = true;
    }
    if (!progress) throw ModelLoadError(source + ": joints whose parent link is never reached");
  }
  for (std::size_t i = 0; i < m.joints_.size(); ++i) {
    if (m.joints_[i].type == Joint::Type::Revolute) {
      m.moving_.push_back(static_cast<int>(i));
      if (m.joints_[i].actuated()) m.actuated_.push_back(static_cast<int>(i));
    }
  }
  return m;
}

RobotModel RobotModel::load(const std::string& urdf_path, const std::string& robot_yaml,
                            const std::string& variant) {
  RobotModel m = loadUrdf(urdf_path);
  const RobotSpec spec = RobotSpec::load(robot_yaml);
  std::string v = variant;
  if (v.empty()) {
    const std::string prefix = spec.name + "_";
    if (m.name_.rfind(prefix, 0) != 0) {
      throw ModelLoadError(urdf_path + ": <robot name=\"" + m.name_ + "\"> does not name a variant of '" +
                           spec.name + "' (" + robot_yaml + "); pass the variant explicitly");
    }
    v = m.name_.substr(prefix.size());
  }
  m.applySpec(spec.forVariant(v));
  m.spec_text_ = readFile(robot_yaml);
  return m;
}

RobotModel RobotModel::fromDescription(const std::string& urdf_xml, const std::string& spec_yaml,
                                       const std::string& variant, const std::string& source,
                                       const std::string& package_root) {
  RobotModel m = fromUrdfString(urdf_xml, source + " (robot_description)", package_root);
  if (spec_yaml.empty()) return m;
  const RobotSpec spec = RobotSpec::fromText(spec_yaml, source + " (robot_spec)");
  if (variant.empty()) throw ModelLoadError(source + ": a robot_spec without a variant");
  m.applySpec(spec.forVariant(variant));
  m.spec_text_ = spec_yaml;
  return m;
}

void RobotModel::applySpec(const RobotSpec& spec) {
  const std::string where = source_ + " (variant " + spec.variant.name + " of " + spec.source + ")";
  const std::string fix = "; regenerate the URDF with `generate_urdf config/robots/humanoid.yaml "
                          "config/objects.yaml urdf` or pick the matching variant";
  variant_ = spec.variant.name;
  // Same joints, in the spec's order.
  if (joints_.size() != spec.joints.size()) {
    throw ModelLoadError(where + ": the URDF has " + std::to_string(joints_.size()) +
                         " joints but the variant has " + std::to_string(spec.joints.size()) + fix);
  }
  std::vector<Joint> ordered;
  for (const auto& js : spec.joints) {
    const int i = jointIndex(js.name);
    if (i < 0) throw ModelLoadError(where + ": <joint name=\"" + js.name + "\"> is missing" + fix);
    Joint j = joints_[i];
    if (j.type != Joint::Type::Revolute) {
      throw ModelLoadError(where + ": <joint name=\"" + js.name + "\"> must be revolute" + fix);
    }
    if (links_[j.parent_link].name != js.parent || links_[j.child_link].name != js.child) {
      throw ModelLoadError(where + ": <joint name=\"" + js.name + "\"> connects " +
                           links_[j.parent_link].name + " -> " + links_[j.child_link].name +
                           ", the YAML says " + js.parent + " -> " + js.child + fix);
    }
    if ((j.effort > 0) != (js.effort > 0)) {
      throw ModelLoadError(where + ": <joint name=\"" + js.name + "\"> has effort " +
                           std::to_string(j.effort) + " but the variant " +
                           (js.effort > 0 ? "actuates it" : "leaves it unactuated (passive)") + fix);
    }
    j.group = js.group;
    j.kp = js.kp;
    j.kd = js.kd;
    j.pd_scale = js.pd_scale;
    ordered.push_back(j);
  }
  // Re-index links in the new joint order: root, then each joint's child.
  std::vector<Link> links{links_[0]};
  std::map<int, int> remap{{0, 0}};
  for (auto& j : ordered) {
    remap[j.child_link] = static_cast<int>(links.size());
    links.push_back(links_[j.child_link]);
  }
  for (std::size_t k = 0; k < ordered.size(); ++k) {
    auto& j = ordered[k];
    j.parent_link = remap.at(j.parent_link);
    j.child_link = remap.at(j.child_link);
    links[j.child_link].parent_joint = static_cast<int>(k);
    links[j.child_link].parent_link = j.parent_link;
  }
  links_ = links;
  joints_ = ordered;
  moving_.clear();
  actuated_.clear();
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    moving_.push_back(static_cast<int>(i));
    if (joints_[i].actuated()) {
      if (actuated_.size() != i) {
        throw ModelLoadError(where + ": actuated joints must come before unactuated ones" + fix);
      }
      actuated_.push_back(static_cast<int>(i));
    }
  }
  if (static_cast<int>(actuated_.size()) != spec.variant.actuated_joints) {
    throw ModelLoadError(where + ": " + std::to_string(actuated_.size()) + " actuated joints, the variant says " +
                         std::to_string(spec.variant.actuated_joints) + fix);
  }
  for (const auto& s : spec.finger_segments) {
    FingerSegment f;
    f.link = linkIndex(s.link);
    f.joint = jointIndex(s.joint);
    if (f.link < 0) throw ModelLoadError(where + ": finger segment link '" + s.link + "' is missing" + fix);
    f.side = s.side;
    f.point = s.point;
    f.normal = s.normal;
    segments_.push_back(f);
  }
  for (const auto& h : spec.hands) {
    HandPoint p;
    p.link = linkIndex(h.link);
    if (p.link < 0) throw ModelLoadError(where + ": palm link '" + h.link + "' is missing" + fix);
    p.side = h.side;
    p.point = h.point;
    p.normal = h.normal;
    hands_.push_back(p);
  }
  for (const auto& l : spec.ft_sensor_links) {
    const int i = linkIndex(l);
    if (i < 0) throw ModelLoadError(where + ": force-torque sensor link '" + l + "' is missing" + fix);
    ft_links_.push_back(i);
  }
  head_link_ = linkIndex(spec.head_link);
  if (links_[0].name != spec.root_link) {
    throw ModelLoadError(where + ": root link is '" + links_[0].name + "', the YAML says '" +
                         spec.root_link + "'" + fix);
  }
  hand_length_ = spec.hand_length;
  arm_length_ = spec.arm_length;
}

bool isJointGroupClaim(const std::string& c) {
  return c == "all" || c == "body" || c == "fingers" || c == "left_fingers" || c == "right_fingers";
}

bool claimCovers(const std::string& c, const Joint& j) {
  const bool finger = j.group != JointGroup::Body;
  return c == "all" || (c == "body" && !finger) || (c == "fingers" && finger) ||
         (c == "left_fingers" && j.group == JointGroup::LeftFingers) ||
         (c == "right_fingers" && j.group == JointGroup::RightFingers) || c == j.name;
}

std::vector<int> RobotModel::group(JointGroup g) const {
  std::vector<int> out;
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    if (joints_[i].type == Joint::Type::Revolute && joints_[i].group == g) out.push_back(static_cast<int>(i));
  }
  return out;
}

int RobotModel::linkIndex(const std::string& n) const {
  for (std::size_t i = 0; i < links_.size(); ++i) {
    if (links_[i].name == n) return static_cast<int>(i);
  }
  return -1;
}

int RobotModel::jointIndex(const std::string& n) const {
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    if (joints_[i].name == n) return static_cast<int>(i);
  }
  return -1;
}

double RobotModel::totalMass() const {
  double m = 0;
  for (const auto& l : links_) m += l.mass.mass;
  return m;
}

std::vector<Eigen::Isometry3d> RobotModel::forwardKinematics(const std::vector<double>& q) const {
  std::vector<Eigen::Isometry3d> t(links_.size(), Eigen::Isometry3d::Identity());
  std::vector<double> qj(joints_.size(), 0.0);
  for (std::size_t k = 0; k < moving_.size() && k < q.size(); ++k) qj[moving_[k]] = q[k];
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    const Joint& j = joints_[i];
    t[j.child_link] = t[j.parent_link] * j.origin * Eigen::AngleAxisd(qj[i], j.axis);
  }
  return t;
}

}  // namespace humanoid_skills::model
