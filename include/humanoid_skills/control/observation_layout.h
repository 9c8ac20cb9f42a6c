#pragma once
/// The unified observation vector (docs/method.md §7; paper Table "Observation vector components") as named
/// components with offsets and sizes, scaled to the robot model and the feature config; and index
/// selection of the components a policy reads.
#include <string>
#include <utility>
#include <vector>

#include "humanoid_skills/model/robot_model.h"

namespace humanoid_skills::control {

struct Component {
  Component(std::string n = "", int o = 0, int s = 0, std::vector<std::string> e = {})
      : name(std::move(n)), offset(o), size(s), elements(std::move(e)) {}
  std::string name;
  int offset = 0, size = 0;
  /// Per entry (size / elements.size() values each), for ":own" selection: the joint of each entry
  /// of a joint component, the parent joint of each link of a link component ("" for the root,
  /// "object" for the object). Empty for the other components and for layouts read back from files.
  std::vector<std::string> elements;
};

class ObservationLayout {
 public:
  /// Components of docs/method.md §7 for `robot` with `representation_size` entries per hand
  /// (0: no CHWSC component). `representation_name` names that component ("chwsc", "unconvoluted").
  static ObservationLayout build(const model::RobotModel& robot, int representation_size,
                                 const std::string& representation_name = "chwsc");
  /// A layout from explicit components (read back from a checkpoint sidecar); offsets must tile.
  static ObservationLayout fromComponents(const std::vector<Component>& components);

  const std::vector<Component>& components() const { return components_; }
  int size() const { return size_; }
  const Component* find(const std::string& name) const;
  /// Indices into the unified vector of the named components, in the given order. A name
  /// "COMPONENT:own" keeps only the entries of `own_joints` (a policy's joints): for q_joints,
  /// qd_joints, f_joints, a_proc, a_proc_tau the entries of those joints; for o_links, q_links,
  /// v_links the links those joints move and the object. Throws ConfigError naming an unknown
  /// component (listing the known ones) or a selection that does not apply.
  std::vector<int> indices(const std::vector<std::string>& names, const std::vector<std::string>& own_joints = {}) const;
  /// out[i] = unified[indices[i]].
  static void select(const float* unified, const std::vector<int>& indices, float* out);
  /// First difference between two layouts ("" when equal), for checkpoint refusal messages.
  std::string difference(const ObservationLayout& other) const;
  /// First difference in the components a policy reads (names as in its observation list, ':own'
  /// allowed): a component missing here, of another size, or listing other entries. The rest of
  /// the layouts may differ: a stand-up policy trained without CHWSC runs beside features that
  /// publish it, its inputs found by name.
  std::string differenceIn(const ObservationLayout& other, const std::vector<std::string>& components) const;

 private:
  std::vector<Component> components_;
  int size_ = 0;
};

}  // namespace humanoid_skills::control
