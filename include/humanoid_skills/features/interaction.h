#pragma once
/// The interaction representation (docs/method.md §3) and the hand-object interaction scores (docs/method.md §4) of
/// one env, from world-frame finger-segment points, normals and contact forces.
#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "humanoid_skills/features/cubic_harmonics.h"
#include "humanoid_skills/features/sdf.h"
#include "humanoid_skills/features/surface_sampling.h"
#include "humanoid_skills/model/object_spec.h"
#include "humanoid_skills/model/robot_model.h"

namespace humanoid_skills::features {

enum class Representation { Chwsc, Unconvoluted, None };
Representation parseRepresentation(const std::string& name, const std::string& where);
std::string representationName(Representation r);

/// Per-hand scores, in this order everywhere (BatchFeatures.scores, score_names).
enum Score : int {
  kHandObjectProximity = 0,
  kInteriorNormalAlignment,
  kFingerObjectProximity,
  kObjectFingerProximity,
  kEncapsulation,
  kContactFraction,
  kNumScores
};
const char* scoreName(int score);

struct FeatureConfig {
  Representation representation = Representation::Chwsc;
  int degree = 6;                       ///< CHWSC(l)
  double alpha = 20.0;                  ///< 1/m, ISDF I(p) = min(1, exp(-alpha S(p)))
  std::vector<std::pair<int, int>> excluded = defaultExcludedHarmonics();
  std::string harmonics_table = "config/features/cubic_harmonics.txt";  ///< relative to the package root
  SurfaceSamplingConfig sampling;       ///< K = 256 object surface samples
  double contact_threshold = 1.0;       ///< N, F_threshold of the contact fraction
  double sdf_cell = 0.0025;             ///< m, grid SDF cell (polyhedra)
  /// Grasp success: these three scores meet their passing scores for one hand (docs/method.md §4).
  double pass_finger_object = 0.7, pass_object_finger = 0.5, pass_encapsulation = 0.4;

  /// Missing keys keep the defaults; throws ConfigError naming `where.key`.
  static FeatureConfig fromYaml(const YAML::Node& node, const std::string& where);
  /// Every key fromYaml reads, with this config's values (config/features.yaml is checked against it).
  YAML::Node toYaml() const;
};

/// World-frame inputs of one hand.
struct HandInput {
  Eigen::Vector3d palm_point = Eigen::Vector3d::Zero();  ///< h
  std::vector<Eigen::Vector3d> points;    ///< f_j, one per segment of this hand
  std::vector<Eigen::Vector3d> normals;   ///< n_f, unit, inward
  std::vector<Eigen::Vector3d> forces;    ///< contact force of the object on each segment, N (contact fraction)
};

struct EnvFeatures {
  std::vector<double> representation;  ///< 2 x representationSize(), left hand first
  std::array<std::array<double, kNumScores>, 2> scores{};  ///< [hand][score]
  std::array<std::vector<double>, 2> segment_isdf;  ///< [hand][segment] I(f) of each finger segment point
  bool success = false;
  int grasping_hand = -1;  ///< 0 left, 1 right, -1 none
};

/// The robot's finger segments and palm points, split by hand, for extracting HandInput rows.
struct HandLayout {
  struct Hand {
    int palm_link = -1;
    Eigen::Vector3d palm_point;
    std::vector<int> segment_links, segment_index;  ///< link index and index into the 40 segments
    std::vector<Eigen::Vector3d> points, normals;   ///< link frame
  };
  std::array<Hand, 2> hands;
  static HandLayout fromModel(const model::RobotModel& robot);
  /// Fills the two HandInputs from one env's rows of BatchState arrays (link_pose: L x 7,
  /// finger_contact_force: F x 3).
  void extract(const float* link_pose, const float* finger_force, std::array<HandInput, 2>& out) const;
};

class InteractionFeatures {
 public:
  /// Builds the object's SDF, loads the harmonics and draws the surface samples (once).
  InteractionFeatures(const model::ObjectSpec& object, const FeatureConfig& config, const std::string& package_root);

  const FeatureConfig& config() const { return config_; }
  /// Entries per hand: N(l) for chwsc, 20 x 4 for unconvoluted, 0 for none.
  int representationSize() const;
  /// Names of the representation entries of one hand (e.g. "K_4^-1", "seg3_I").
  std::vector<std::string> representationNames() const;
  const Sdf& sdf() const { return *sdf_; }
  const CubicHarmonics& harmonics() const { return harmonics_; }
  const std::vector<Eigen::Vector3d>& surfaceSamples() const { return samples_; }
  /// The encapsulation centre c_obj (object frame).
  const Eigen::Vector3d& encapsulationCentre() const { return centre_; }
  double isdf(const Eigen::Vector3d& p_object) const;

  /// Computes representation, scores and success of one env. `object_pose`: object frame in world.
  void compute(const Eigen::Isometry3d& object_pose, const std::array<HandInput, 2>& hands, EnvFeatures& out) const;
  /// CHWSC of one hand from object-frame segment points (for tests): size representationSize().
  void chwsc(const std::vector<Eigen::Vector3d>& points_object, double* out) const;

 private:
  FeatureConfig config_;
  model::ObjectSpec object_;
  std::unique_ptr<Sdf> sdf_;
  CubicHarmonics harmonics_;
  std::vector<Eigen::Vector3d> samples_;
  Eigen::Matrix<float, Eigen::Dynamic, 3> samples_f_;  ///< K x 3 for the vectorized distance loop
  Eigen::Vector3d centre_;
};

}  // namespace humanoid_skills::features
