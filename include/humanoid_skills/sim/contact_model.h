#pragma once
/// Contact model pieces shared by the sim core, its nodes and benchmarks (ROS-free):
/// - the spring-damper -> ODE ERP/CFM mapping of soft contacts;
/// - the kinds of contact whose penetration the sim measures, and a fixed-bin summary of it.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace humanoid_skills::sim {

/// ODE's soft-contact parameters that make a contact row behave as a spring of `stiffness`
/// (N/m) and a damper of `damping` (N s/m) integrated implicitly over a step of `dt` s
/// (the ODE manual's mapping): ERP = dt kp / (dt kp + kd), CFM = 1 / (dt kp + kd).
struct ContactErpCfm {
  double erp = 0, cfm = 0;
};
ContactErpCfm contactErpCfm(double stiffness, double damping, double dt);
/// The ERP / CFM at a step of `h` s of the spring-damper that (erp, cfm) are at a step of `dt`
/// (the inverse mapping: kp = erp / (dt cfm), kd = (1 - erp) / cfm). With cfm 0 (a rigid
/// constraint, no spring) the correction rate is kept instead: erp h / dt.
ContactErpCfm rescaleErpCfm(double erp, double cfm, double dt, double h);

/// What touches what. The robot never collides with itself (docs/simulation.md).
enum class ContactKind : std::uint8_t {
  RobotObject = 0,   ///< any robot link against the object (fingers and palm in a grasp)
  RobotGround = 1,   ///< any robot link against the ground plane
  ObjectGround = 2,  ///< the object against the ground plane
};
constexpr int kNumContactKinds = 3;
/// "robot_object", "robot_ground", "object_ground": the keys of summaries and messages.
const std::array<std::string, kNumContactKinds>& contactKindNames();

/// Distribution of per-env-step deepest penetrations, one per kind, over the env-steps that had
/// at least one contact of that kind. Fixed bins of 0.05 mm up to 0.1 m (deeper: last bin; the
/// maximum is kept exactly), so quantiles are exact to the bin width and merging is a sum.
class PenetrationStats {
 public:
  static constexpr double kBin = 5e-5;   ///< m
  static constexpr int kBins = 2000;     ///< 0.1 m
  PenetrationStats();
  /// One env-step: `depth` m deepest overlap of `kind`, `contacts` its contact points (0: none,
  /// nothing recorded).
  void add(int kind, double depth, int contacts);
  /// The arrays of a BatchState: (N x kNumContactKinds) depths and contact counts.
  void addBatch(const float* depth, const std::uint16_t* contacts, int num_envs);
  void merge(const PenetrationStats& other);
  void clear();
  /// Env-steps with a contact of `kind`.
  std::uint64_t count(int kind) const { return count_[kind]; }
  /// The q-quantile (0..1) of `kind`'s depth, upper bin edge; 0 when no env-step had a contact.
  double quantile(int kind, double q) const;
  double max(int kind) const { return max_[kind]; }

 private:
  std::vector<std::uint64_t> bins_;  ///< kind-major
  std::array<std::uint64_t, kNumContactKinds> count_{};
  std::array<double, kNumContactKinds> max_{};
};

}  // namespace humanoid_skills::sim
