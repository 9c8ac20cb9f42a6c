#pragma once
/// Typed exceptions of humanoid_skills (docs/method.md §9, rule 6). Thrown at init for bad config or input and
/// caught once at the node boundary; nothing throws inside a step loop.
#include <stdexcept>
#include <string>

namespace humanoid_skills {

/// A robot or object description (URDF, robot YAML) that cannot be loaded. The message names the
/// file, the element and the fix.
class ModelLoadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A configuration value (YAML file or rosparam) that is missing or out of range. The message
/// names the key and the fix.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Two policies claim the same joint, or a switch would leave a joint without an owner.
class OwnershipConflict : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A checkpoint that is missing, unreadable or does not fit (layout, joints, sizes). The message
/// says which component or joint differs.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// ODE reported, through its debug or error handler, a state it cannot compute (a quaternion it
/// cannot normalize, ...); its default handler aborts the process. Thrown by that handler inside
/// one env's step and caught at once by EnvBatch::step, which rebuilds and resets that env: the one
/// exception that crosses a step (the handler must not return).
class PhysicsFault : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace humanoid_skills
