#include "humanoid_skills/model/urdf_writer.h"

#include <cstdio>
#include <sstream>

namespace humanoid_skills::model {
namespace {

std::string num(double x) {
  char buf[32];
  if (std::abs(x) < 5e-10) x = 0.0;  // no "-0"
  std::snprintf(buf, sizeof(buf), "%.9g", x);
  return buf;
}
std::string vec(const Eigen::Vector3d& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }

std::string originTag(const Eigen::Isometry3d& pose) {
  return "<origin xyz=\"" + vec(pose.translation()) + "\" rpy=\"" + vec(rotationToRpy(pose.linear())) +
         "\"/>";
}

void writeInertial(std::ostringstream& out, const MassProperties& m) {
  const Eigen::Matrix3d& i = m.inertia;
  out << "    <inertial>\n      <origin xyz=\"" << vec(m.com) << "\" rpy=\"0 0 0\"/>\n"
      << "      <mass value=\"" << num(m.mass) << "\"/>\n"
      << "      <inertia ixx=\"" << num(i(0, 0)) << "\" ixy=\"" << num(i(0, 1)) << "\" ixz=\""
      << num(i(0, 2)) << "\" iyy=\"" << num(i(1, 1)) << "\" iyz=\"" << num(i(1, 2)) << "\" izz=\""
      << num(i(2, 2)) << "\"/>\n    </inertial>\n";
}

// One shape as a visual (capsule: cylinder + 2 spheres) and one collision element.
void writeShape(std::ostringstream& out, const Shape& s, int index, const std::string& material) {
  auto geom = [&](const Shape& g) {
    switch (g.type) {
      case Shape::Type::Box:
        return "<box size=\"" + vec(g.size) + "\"/>";
      case Shape::Type::Sphere:
        return "<sphere radius=\"" + num(g.radius) + "\"/>";
      case Shape::Type::Capsule:
      case Shape::Type::Cylinder:
        return "<cylinder radius=\"" + num(g.radius) + "\" length=\"" + num(g.length) + "\"/>";
      case Shape::Type::Convex:
        return "<mesh filename=\"package://humanoid_skills/urdf/meshes/" + g.mesh_file + "\"/>";
    }
    return std::string();
  };
  const std::string mat = "<material name=\"" + material + "\"/>";
  out << "    <visual>\n      " << originTag(s.pose) << "\n      <geometry>" << geom(s)
      << "</geometry>\n      " << mat << "\n    </visual>\n";
  if (s.type == Shape::Type::Capsule) {
    for (double end : {-0.5, 0.5}) {
      Eigen::Isometry3d p = s.pose;
      p.translation() += s.pose.linear() * Eigen::Vector3d(0, 0, end * s.length);
      out << "    <visual>\n      <origin xyz=\"" << vec(p.translation())
          << "\" rpy=\"0 0 0\"/>\n      <geometry><sphere radius=\"" << num(s.radius)
          << "\"/></geometry>\n      " << mat << "\n    </visual>\n";
    }
  }
  const std::string cname =
      (s.type == Shape::Type::Capsule ? std::string(kCapsulePrefix) : std::string("shape")) + "_" +
      std::to_string(index);
  out << "    <collision name=\"" << cname << "\">\n      " << originTag(s.pose)
      << "\n      <geometry>" << geom(s) << "</geometry>\n    </collision>\n";
}

const char* kMaterials =
    "  <material name=\"body\"><color rgba=\"0.75 0.75 0.8 1\"/></material>\n"
    "  <material name=\"finger\"><color rgba=\"0.9 0.6 0.45 1\"/></material>\n"
    "  <material name=\"object\"><color rgba=\"0.2 0.5 0.9 1\"/></material>\n";

}  // namespace

std::string writeRobotUrdf(const RobotSpec& spec, const std::string& note) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n<!-- " << note << " -->\n"
      << "<!-- Variant " << spec.variant.name << ": " << spec.joints.size() << " joints, "
      << spec.variant.actuated_joints << " actuated, " << spec.links.size() << " links. -->\n"
      << "<robot name=\"" << spec.name << "_" << spec.variant.name << "\">\n"
      << kMaterials;
  for (const auto& l : spec.links) {
    out << "  <link name=\"" << l.name << "\">\n";
    writeInertial(out, l.mass);
    for (std::size_t i = 0; i < l.shapes.size(); ++i) {
      writeShape(out, l.shapes[i], static_cast<int>(i), l.finger ? "finger" : "body");
    }
    out << "  </link>\n";
  }
  for (const auto& j : spec.joints) {
    out << "  <joint name=\"" << j.name << "\" type=\"revolute\">\n"
        << "    <parent link=\"" << j.parent << "\"/>\n    <child link=\"" << j.child << "\"/>\n"
        << "    <origin xyz=\"" << vec(j.origin) << "\" rpy=\"0 0 0\"/>\n"
        << "    <axis xyz=\"" << vec(j.axis) << "\"/>\n"
        << "    <limit lower=\"" << num(j.lower) << "\" upper=\"" << num(j.upper) << "\" effort=\""
        << num(j.effort) << "\" velocity=\"" << (j.group == JointGroup::Body ? "20" : "40")
        << "\"/>\n    <dynamics damping=\"" << num(j.damping) << "\" friction=\"0\"/>\n  </joint>\n";
  }
  out << "</robot>\n";
  return out.str();
}

std::string writeObjectUrdf(const ObjectSpec& o, const std::string& note) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n<!-- " << note << " -->\n<robot name=\"object_" << o.name
      << "\">\n" << kMaterials << "  <link name=\"" << o.name << "\">\n";
  writeInertial(out, o.mass);
  if (o.kind == ObjectSpec::Kind::Torus) {
    // Visual: the exact torus mesh; collision: the ring of capsules.
    out << "    <visual>\n      <origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>\n      <geometry><mesh "
           "filename=\"package://humanoid_skills/urdf/meshes/"
        << o.name << ".stl\"/></geometry>\n      <material name=\"object\"/>\n    </visual>\n";
    for (std::size_t i = 0; i < o.collision.size(); ++i) {
      const Shape& s = o.collision[i];
      out << "    <collision name=\"" << kCapsulePrefix << "_" << i << "\">\n      "
          << originTag(s.pose) << "\n      <geometry><cylinder radius=\"" << num(s.radius)
          << "\" length=\"" << num(s.length) << "\"/></geometry>\n    </collision>\n";
    }
  } else {
    for (std::size_t i = 0; i < o.collision.size(); ++i) {
      writeShape(out, o.collision[i], static_cast<int>(i), "object");
    }
  }
  out << "  </link>\n</robot>\n";
  return out.str();
}

std::string writeStl(const ObjectSpec& o) {
  std::ostringstream out;
  out << "solid " << o.name << "\n";
  for (const auto& t : o.mesh_triangles) {
    const auto& a = o.mesh_vertices[t[0]];
    const auto& b = o.mesh_vertices[t[1]];
    const auto& c = o.mesh_vertices[t[2]];
    out << "  facet normal " << vec((b - a).cross(c - a).normalized()) << "\n    outer loop\n"
        << "      vertex " << vec(a) << "\n      vertex " << vec(b) << "\n      vertex " << vec(c)
        << "\n    endloop\n  endfacet\n";
  }
  out << "endsolid " << o.name << "\n";
  return out.str();
}

}  // namespace humanoid_skills::model
