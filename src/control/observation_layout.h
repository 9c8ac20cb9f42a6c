#pragma once
/// The unified observation vector (SPEC §7; paper Table "Observation vector components") as named
/// components with offsets and sizes, scaled to the robot model and the feature config; and index
/// selection of the components a policy reads.
#include <string>
#include <vector>

#include "model/robot_model.h"

namespace humanoid_skills::control {

struct Component {
  std::string name;
  int offset = 0, size = 0;
};

class ObservationLayout {
 public:
  /// Components of SPEC §7 for `robot` with `representation_size` entries per hand
  /// (0: no CHWSC component). `representation_name` names that component ("chwsc", "unconvoluted").
  static ObservationLayout build(const model::RobotModel& robot, int representation_size,
                                 const std::string& representation_name = "chwsc");
  /// A layout from explicit components (read back from a checkpoint sidecar); offsets must tile.
  static ObservationLayout fromComponents(const std::vector<Component>& components);

  const std::vector<Component>& components() const { return components_; }
  int size() const { return size_; }
  const Component* find(const std::string& name) const;
  /// Indices into the unified vector of the named components, in the given order. Throws
  /// ConfigError naming an unknown component and listing the known ones.
  std::vector<int> indices(const std::vector<std::string>& names) const;
  /// out[i] = unified[indices[i]].
  static void select(const float* unified, const std::vector<int>& indices, float* out);
  /// First difference between two layouts ("" when equal), for checkpoint refusal messages.
  std::string difference(const ObservationLayout& other) const;

 private:
  std::vector<Component> components_;
  int size_ = 0;
};

}  // namespace humanoid_skills::control
