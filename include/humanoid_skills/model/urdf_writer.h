#pragma once
/// Writes the generated URDF (and STL) text of the robot variants and the objects.
#include <string>

#include "humanoid_skills/model/object_spec.h"
#include "humanoid_skills/model/robot_spec.h"

namespace humanoid_skills::model {

/// Collision elements named with this prefix hold a URDF <cylinder> that stands for a capsule of
/// the same radius and cylindrical length (URDF has no capsule; the ODE builder reads it back).
inline const char* kCapsulePrefix = "capsule";

/// URDF of one robot variant (RobotSpec::forVariant).
std::string writeRobotUrdf(const RobotSpec& variant_spec, const std::string& generator_note);
/// URDF of one object; meshes are referred to as package://humanoid_skills/urdf/meshes/<file>.
std::string writeObjectUrdf(const ObjectSpec& object, const std::string& generator_note);
/// ASCII STL of the object's surface mesh.
std::string writeStl(const ObjectSpec& object);

}  // namespace humanoid_skills::model
