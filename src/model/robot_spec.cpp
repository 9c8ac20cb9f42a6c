#include "humanoid_skills/model/robot_spec.h"

#include <algorithm>
#include <set>

#include "humanoid_skills/common/errors.h"
#include "humanoid_skills/common/join.h"
#include "humanoid_skills/common/yaml_util.h"

namespace humanoid_skills::model {
namespace {

using Vec3 = Eigen::Vector3d;

// Mirror across the sagittal (x-z) plane: points and directions flip y; rotation axes
// (pseudovectors) flip x and z so that a joint angle means the mirrored motion.
Vec3 mirrorPoint(const Vec3& p) { return {p.x(), -p.y(), p.z()}; }
Vec3 mirrorAxis(const Vec3& a) { return {-a.x(), a.y(), -a.z()}; }

struct Defaults {
  double connector_mass = 0.2, connector_radius = 0.04, min_inertia = 0.0;
  double body_damping = 0.5, finger_damping = 0.005, passive_finger_damping = 0.005;
  double max_joint_acceleration = 0.0;  // rad/s^2; 0 = no armature
};

// Rotor inertia (armature) of a joint, added to its child link: a saturating torque then
// accelerates the link by at most max_joint_acceleration, which keeps one step at dt 0.005 from
// jumping far past a joint stop (ODE enforces stops only once they are passed).
void addArmature(MassProperties& mp, double effort, const Defaults& d) {
  if (d.max_joint_acceleration <= 0) return;
  mp.inertia.diagonal().array() += effort / d.max_joint_acceleration;
}

void floorInertia(MassProperties& mp, double min_inertia) {
  for (int i = 0; i < 3; ++i) mp.inertia(i, i) = std::max(mp.inertia(i, i), min_inertia);
}

Shape readShape(const YAML::Node& n, const std::string& where) {
  const auto type = yamlGet<std::string, ModelLoadError>(n, "shape", where);
  Shape s;
  if (type == "box") {
    s.type = Shape::Type::Box;
    s.size = yamlVec3<ModelLoadError>(n, "size", where);
    s.pose.translation() = yamlVec3<ModelLoadError>(n, "center", where);
  } else if (type == "sphere") {
    s.type = Shape::Type::Sphere;
    s.radius = yamlGet<double, ModelLoadError>(n, "radius", where);
    s.pose.translation() = yamlVec3<ModelLoadError>(n, "center", where);
  } else if (type == "capsule") {
    s = makeCapsule(yamlVec3<ModelLoadError>(n, "from", where),
                    yamlVec3<ModelLoadError>(n, "to", where),
                    yamlGet<double, ModelLoadError>(n, "radius", where));
  } else {
    throw ModelLoadError(where + ".shape: unknown shape '" + type +
                         "'; use box, sphere or capsule");
  }
  return s;
}

// Reads one joint entry {name, axis, lower, upper, effort}.
JointSpec readJoint(const YAML::Node& n, const std::string& where) {
  JointSpec j;
  j.name = yamlGet<std::string, ModelLoadError>(n, "name", where);
  j.axis = yamlVec3<ModelLoadError>(n, "axis", where + "." + j.name);
  if (j.axis.norm() < 1e-9) throw ModelLoadError(where + "." + j.name + ".axis: zero vector");
  j.axis.normalize();
  j.lower = yamlGet<double, ModelLoadError>(n, "lower", where + "." + j.name);
  j.upper = yamlGet<double, ModelLoadError>(n, "upper", where + "." + j.name);
  j.effort = yamlGet<double, ModelLoadError>(n, "effort", where + "." + j.name);
  if (!(j.lower < j.upper)) {
    throw ModelLoadError(where + "." + j.name + ": lower must be < upper");
  }
  if (!(j.effort > 0)) throw ModelLoadError(where + "." + j.name + ".effort: must be > 0");
  return j;
}

// The `pd:` section: gains per N m of each joint's torque limit (kp_per_effort 1/rad, kd_per_effort
// s/rad), the action scale (rad per action unit), and per-joint overrides {kp, kd, scale} by name.
void readPdGains(const YAML::Node& n, const std::string& w, std::vector<JointSpec>& joints) {
  double kp_e = 2.0, kd_e = 0.1, scale = 0.5;
  if (n) {
    kp_e = yamlGetOr<double, ModelLoadError>(n, "kp_per_effort", kp_e, w);
    kd_e = yamlGetOr<double, ModelLoadError>(n, "kd_per_effort", kd_e, w);
    scale = yamlGetOr<double, ModelLoadError>(n, "action_scale", scale, w);
  }
  if (!(kp_e > 0) || !(kd_e >= 0) || !(scale > 0)) {
    throw ModelLoadError(w + ": kp_per_effort > 0, kd_per_effort >= 0 and action_scale > 0 are required");
  }
  for (auto& j : joints) {
    j.kp = kp_e * j.effort;
    j.kd = kd_e * j.effort;
    j.pd_scale = scale;
  }
  const YAML::Node over = n ? n["joints"] : YAML::Node();
  if (!over) return;
  if (!over.IsMap()) throw ModelLoadError(w + ".joints: a map {joint name: {kp, kd, scale}}");
  for (const auto& kv : over) {
    const std::string name = kv.first.as<std::string>(), wj = w + ".joints." + name;
    auto it = std::find_if(joints.begin(), joints.end(), [&](const JointSpec& j) { return j.name == name; });
    if (it == joints.end()) throw ModelLoadError(wj + ": not a joint of this robot");
    it->kp = yamlGetOr<double, ModelLoadError>(kv.second, "kp", it->kp, wj);
    it->kd = yamlGetOr<double, ModelLoadError>(kv.second, "kd", it->kd, wj);
    it->pd_scale = yamlGetOr<double, ModelLoadError>(kv.second, "scale", it->pd_scale, wj);
    if (!(it->kp > 0) || !(it->kd >= 0) || !(it->pd_scale > 0)) {
      throw ModelLoadError(wj + ": kp > 0, kd >= 0 and scale > 0 are required");
    }
  }
}

}  // namespace

std::string sideName(Side side) {
  return side == Side::Left ? "left" : side == Side::Right ? "right" : "none";
}

std::string groupName(JointGroup g) {
  switch (g) {
    case JointGroup::Body: return "body";
    case JointGroup::LeftFingers: return "left_fingers";
    case JointGroup::RightFingers: return "right_fingers";
  }
  return "?";
}

namespace {
RobotSpec specFromNode(const YAML::Node& root, const std::string& path) {
  const std::string w = path;
  RobotSpec spec;
  spec.source = path;
  spec.name = yamlGet<std::string, ModelLoadError>(root, "name", w);
  spec.root_link = yamlGet<std::string, ModelLoadError>(root, "root_link", w);
  spec.head_link = yamlGet<std::string, ModelLoadError>(root, "head_link", w);
  spec.height = yamlGet<double, ModelLoadError>(root, "height", w);
  spec.hand_length = yamlGet<double, ModelLoadError>(root, "L_hand", w);
  spec.arm_length = yamlGet<double, ModelLoadError>(root, "L_arm", w);
  spec.standing_pelvis_height = yamlGet<double, ModelLoadError>(root, "standing_pelvis_height", w);

  Defaults d;
  if (const YAML::Node dn = root["defaults"]) {
    const std::string wd = w + ".defaults";
    d.connector_mass = yamlGetOr<double, ModelLoadError>(dn, "connector_mass", d.connector_mass, wd);
    d.connector_radius =
        yamlGetOr<double, ModelLoadError>(dn, "connector_radius", d.connector_radius, wd);
    d.min_inertia = yamlGetOr<double, ModelLoadError>(dn, "min_inertia", d.min_inertia, wd);
    d.body_damping = yamlGetOr<double, ModelLoadError>(dn, "body_damping", d.body_damping, wd);
    d.finger_damping = yamlGetOr<double, ModelLoadError>(dn, "finger_damping", d.finger_damping, wd);
    d.passive_finger_damping = yamlGetOr<double, ModelLoadError>(
        dn, "passive_finger_damping", d.passive_finger_damping, wd);
    d.max_joint_acceleration = yamlGetOr<double, ModelLoadError>(
        dn, "max_joint_acceleration", d.max_joint_acceleration, wd);
  }

  // Rigid body link templates.
  std::map<std::string, LinkSpec> templates;
  const YAML::Node links = root["links"];
  if (!links || !links.IsMap()) throw ModelLoadError(w + ": missing map 'links'");
  for (const auto& kv : links) {
    const std::string lname = kv.first.as<std::string>();
    const std::string wl = w + ".links." + lname;
    LinkSpec l;
    l.name = lname;
    l.shapes.push_back(readShape(kv.second, wl));
    l.mass = shapeMassProperties(l.shapes[0], yamlGet<double, ModelLoadError>(kv.second, "mass", wl));
    floorInertia(l.mass, d.min_inertia);
    templates[lname] = l;
  }
  if (!templates.count(spec.root_link)) {
    throw ModelLoadError(w + ".root_link: '" + spec.root_link + "' is not in 'links'");
  }

  auto connector = [&](const std::string& lname) {
    LinkSpec l;
    l.name = lname;
    l.connector = true;
    l.mass.mass = d.connector_mass;
    l.mass.inertia = Eigen::Matrix3d::Identity() * 0.4 * d.connector_mass * d.connector_radius *
                     d.connector_radius;
    floorInertia(l.mass, d.min_inertia);
    return l;
  };
  auto mirrored = [](LinkSpec l, const std::string& prefix) {
    l.name = prefix + l.name;
    for (auto& s : l.shapes) {
      // Mirror the shape pose: reflect translation, conjugate the rotation by the reflection.
      const Eigen::Matrix3d m = Eigen::Vector3d(1, -1, 1).asDiagonal();
      s.pose.translation() = mirrorPoint(s.pose.translation());
      Eigen::Matrix3d r = m * s.pose.linear() * m;
      // Reflection conjugation keeps a proper rotation.
      s.pose.linear() = r;
    }
    l.mass.com = mirrorPoint(l.mass.com);
    const Eigen::Matrix3d m = Eigen::Vector3d(1, -1, 1).asDiagonal();
    l.mass.inertia = m * l.mass.inertia * m;
    return l;
  };

  spec.links.push_back(templates[spec.root_link]);

  // Body chains: non-mirrored chains first, then the left side, then the right side.
  const YAML::Node chains = root["chains"];
  if (!chains || !chains.IsSequence()) throw ModelLoadError(w + ": missing list 'chains'");
  std::vector<JointSpec> body;
  for (int pass = 0; pass < 3; ++pass) {
    const Side side = pass == 0 ? Side::None : pass == 1 ? Side::Left : Side::Right;
    for (std::size_t c = 0; c < chains.size(); ++c) {
      const YAML::Node ch = chains[c];
      const std::string wc = w + ".chains[" + std::to_string(c) + "]";
      const bool mirror = yamlGet<bool, ModelLoadError>(ch, "mirror", wc);
      if ((side == Side::None) == mirror) continue;
      const std::string prefix = side == Side::Left ? "l_" : side == Side::Right ? "r_" : "";
      auto parent = yamlGet<std::string, ModelLoadError>(ch, "parent", wc);
      const auto child = yamlGet<std::string, ModelLoadError>(ch, "child", wc);
      if (!templates.count(parent) || !templates.count(child)) {
        throw ModelLoadError(wc + ": parent '" + parent + "' or child '" + child +
                             "' is not in 'links'");
      }
      // A parent that is itself mirrored carries the side prefix.
      if (!spec.findLink(parent)) parent = prefix + parent;
      if (!spec.findLink(parent)) {
        throw ModelLoadError(wc + ": parent '" + parent +
                             "' is defined by a later chain; list chains parent-first");
      }
      Vec3 origin = yamlVec3<ModelLoadError>(ch, "origin", wc);
      if (side == Side::Right) origin = mirrorPoint(origin);
      const YAML::Node js = ch["joints"];
      if (!js || !js.IsSequence() || js.size() == 0) throw ModelLoadError(wc + ": empty 'joints'");
      std::string prev = parent;
      for (std::size_t k = 0; k < js.size(); ++k) {
        JointSpec j = readJoint(js[k], wc + ".joints");
        j.name = prefix + j.name;
        if (side == Side::Right) j.axis = mirrorAxis(j.axis);
        j.parent = prev;
        j.origin = k == 0 ? origin : Vec3::Zero();
        j.damping = d.body_damping;
        j.group = JointGroup::Body;
        const bool last = k + 1 == js.size();
        LinkSpec l = last ? (side == Side::None ? templates[child] : templates[child])
                          : connector(j.name + "_link");
        if (last) {
          if (side == Side::Right) {
            l = mirrored(l, prefix);
          } else {
            l.name = prefix + l.name;
          }
        }
        addArmature(l.mass, j.effort, d);
        j.child = l.name;
        spec.links.push_back(l);
        body.push_back(j);
        prev = l.name;
      }
    }
  }

  // Hands: the left hand as written, the right one mirrored.
  const YAML::Node hand = root["hand"];
  if (!hand) throw ModelLoadError(w + ": missing map 'hand'");
  const std::string wh = w + ".hand";
  const auto palm = yamlGet<std::string, ModelLoadError>(hand, "link", wh);
  const Vec3 palm_point = yamlVec3<ModelLoadError>(hand, "palm_point", wh);
  const Vec3 palm_normal = yamlVec3<ModelLoadError>(hand, "palm_normal", wh).normalized();
  const double seg_radius = yamlGet<double, ModelLoadError>(hand, "segment_radius", wh);
  const double seg_mass = yamlGet<double, ModelLoadError>(hand, "segment_mass", wh);
  const YAML::Node fingers = hand["fingers"];
  if (!fingers || !fingers.IsSequence()) throw ModelLoadError(wh + ": missing list 'fingers'");
  std::vector<JointSpec> finger_joints;
  for (Side side : {Side::Left, Side::Right}) {
    const std::string prefix = side == Side::Left ? "l_" : "r_";
    const bool right = side == Side::Right;
    HandSpec h;
    h.side = side;
    h.link = prefix + palm;
    if (!spec.findLink(h.link)) {
      throw ModelLoadError(wh + ".link: '" + h.link + "' is not a link of the body chains");
    }
    h.point = right ? mirrorPoint(palm_point) : palm_point;
    h.normal = right ? mirrorPoint(palm_normal) : palm_normal;
    spec.hands.push_back(h);
    for (std::size_t f = 0; f < fingers.size(); ++f) {
      const YAML::Node fn = fingers[f];
      const std::string wf = wh + ".fingers[" + std::to_string(f) + "]";
      const auto fname = yamlGet<std::string, ModelLoadError>(fn, "name", wf);
      Vec3 base = yamlVec3<ModelLoadError>(fn, "base", wf);
      Vec3 dir = yamlVec3<ModelLoadError>(fn, "direction", wf).normalized();
      Vec3 normal = yamlVec3<ModelLoadError>(fn, "inward_normal", wf).normalized();
      if (right) {
        base = mirrorPoint(base);
        dir = mirrorPoint(dir);
        normal = mirrorPoint(normal);
      }
      const YAML::Node js = fn["joints"];
      if (!js || !js.IsSequence()) throw ModelLoadError(wf + ": missing list 'joints'");
      std::string prev = h.link;
      double prev_len = 0.0;
      for (std::size_t k = 0; k < js.size(); ++k) {
        JointSpec j = readJoint(js[k], wf + ".joints");
        const double len = yamlGet<double, ModelLoadError>(js[k], "length", wf + "." + j.name);
        j.name = prefix + fname + "_" + j.name;
        if (right) j.axis = mirrorAxis(j.axis);
        j.parent = prev;
        j.origin = k == 0 ? base : Vec3(dir * prev_len);
        j.damping = d.finger_damping;
        j.group = right ? JointGroup::RightFingers : JointGroup::LeftFingers;
        LinkSpec l;
        l.name = j.name + "_link";
        l.finger = true;
        l.shapes.push_back(makeCapsule(Vec3::Zero(), dir * len, seg_radius));
        l.mass = shapeMassProperties(l.shapes[0], seg_mass);
        floorInertia(l.mass, d.min_inertia);
        addArmature(l.mass, j.effort, d);
        j.child = l.name;
        FingerSegmentSpec seg;
        seg.link = l.name;
        seg.joint = j.name;
        seg.finger = fname;
        seg.side = side;
        seg.point = dir * (0.5 * len);
        seg.normal = normal;
        spec.links.push_back(l);
        spec.finger_segments.push_back(seg);
        finger_joints.push_back(j);
        prev = l.name;
        prev_len = len;
      }
    }
  }
  spec.joints = body;
  spec.joints.insert(spec.joints.end(), finger_joints.begin(), finger_joints.end());

  // Link order: root, then each joint's child in joint order.
  std::vector<LinkSpec> ordered{spec.links.front()};
  for (const auto& j : spec.joints) ordered.push_back(*spec.findLink(j.child));
  spec.links = ordered;

  std::set<std::string> names;
  for (const auto& l : spec.links) {
    if (!names.insert(l.name).second) throw ModelLoadError(w + ": duplicate link name " + l.name);
  }
  if (!spec.findLink(spec.head_link)) {
    throw ModelLoadError(w + ".head_link: '" + spec.head_link + "' is not a link");
  }

  const YAML::Node ft = root["ft_sensors"];
  if (!ft || !ft.IsSequence()) throw ModelLoadError(w + ": missing list 'ft_sensors'");
  for (const auto& n : ft) {
    const auto lname = n.as<std::string>();
    if (!spec.findLink(lname)) throw ModelLoadError(w + ".ft_sensors: unknown link '" + lname + "'");
    spec.ft_sensor_links.push_back(lname);
  }

  const YAML::Node variants = root["variants"];
  if (!variants || !variants.IsMap()) throw ModelLoadError(w + ": missing map 'variants'");
  for (const auto& kv : variants) {
    VariantSpec v;
    v.name = kv.first.as<std::string>();
    const std::string wv = w + ".variants." + v.name;
    const auto mode = yamlGet<std::string, ModelLoadError>(kv.second, "fingers", wv);
    if (mode == "actuated") {
      v.fingers = FingerMode::Actuated;
    } else if (mode == "passive") {
      v.fingers = FingerMode::Passive;
    } else if (mode == "absent") {
      v.fingers = FingerMode::Absent;
    } else {
      throw ModelLoadError(wv + ".fingers: '" + mode + "'; use actuated, passive or absent");
    }
    v.actuated_joints = yamlGet<int, ModelLoadError>(kv.second, "actuated_joints", wv);
    spec.variants[v.name] = v;
  }
  // The passive damping is stored on the spec so that forVariant can apply it.
  spec.variant.name = "";
  spec.variant.actuated_joints = static_cast<int>(spec.joints.size());
  for (auto& j : spec.joints) {
    if (j.group != JointGroup::Body) j.damping = d.finger_damping;
  }
  spec.passive_damping_ = d.passive_finger_damping;
  readPdGains(root["pd"], w + ".pd", spec.joints);
  return spec;
}
}  // namespace

RobotSpec RobotSpec::load(const std::string& path) {
  return specFromNode(loadYamlFile<ModelLoadError>(path), path);
}

RobotSpec RobotSpec::fromText(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ModelLoadError(source + ": not YAML (" + e.what() + ")");
  }
  return specFromNode(root, source);
}

RobotSpec RobotSpec::forVariant(const std::string& vname) const {
  auto it = variants.find(vname);
  if (it == variants.end()) {
    std::vector<std::string> names;
    for (const auto& kv : variants) names.push_back(kv.first);
    const std::string known = joinNames(names);
    throw ModelLoadError(source + ": unknown robot variant '" + vname + "'; known: " + known);
  }
  RobotSpec out = *this;
  out.variant = it->second;
  if (out.variant.fingers == FingerMode::Absent) {
    out.links.erase(std::remove_if(out.links.begin(), out.links.end(),
                                   [](const LinkSpec& l) { return l.finger; }),
                    out.links.end());
    out.joints.erase(std::remove_if(out.joints.begin(), out.joints.end(),
                                    [](const JointSpec& j) { return j.group != JointGroup::Body; }),
                     out.joints.end());
    out.finger_segments.clear();
  } else if (out.variant.fingers == FingerMode::Passive) {
    for (auto& j : out.joints) {
      if (j.group != JointGroup::Body) {
        j.effort = 0.0;
        j.damping = passive_damping_;
      }
    }
  }
  int actuated = 0;
  for (const auto& j : out.joints) actuated += j.effort > 0 ? 1 : 0;
  if (actuated != out.variant.actuated_joints) {
    throw ModelLoadError(source + ".variants." + vname + ".actuated_joints: says " +
                         std::to_string(out.variant.actuated_joints) + " but the description has " +
                         std::to_string(actuated) + "; fix the count or the chains");
  }
  return out;
}

const LinkSpec* RobotSpec::findLink(const std::string& n) const {
  for (const auto& l : links) {
    if (l.name == n) return &l;
  }
  return nullptr;
}

const JointSpec* RobotSpec::findJoint(const std::string& n) const {
  for (const auto& j : joints) {
    if (j.name == n) return &j;
  }
  return nullptr;
}

}  // namespace humanoid_skills::model
