#pragma once
/// Surface samples Omega_k by curvature matching (docs/method.md §4): density proportional to
/// max(floor, exp(-((1/kappa - L_hand) / L_hand)^2)), kappa the mean curvature; flat faces
/// (1/kappa = inf) get the floor. Deterministic per seed; computed once per object.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "humanoid_skills/model/object_spec.h"

namespace humanoid_skills::features {

struct SurfaceSamplingConfig {
  int samples = 256;            ///< K
  double hand_length = 0.18;    ///< L_hand, m
  double weight_floor = 0.05;   ///< weight of flat (and badly matched) surface
  int candidates = 20000;       ///< uniform candidates the K samples are drawn from
  std::uint64_t seed = 1;
};

/// Mean curvature magnitude (1/m) of the object's exact surface at a surface point (0 on flat faces).
double meanCurvature(const model::ObjectSpec& object, const Eigen::Vector3d& surface_point);
/// Curvature-matching weight of a mean curvature kappa.
double curvatureWeight(double kappa, const SurfaceSamplingConfig& config);
/// K samples on the object's surface (object frame).
std::vector<Eigen::Vector3d> sampleSurface(const model::ObjectSpec& object, const SurfaceSamplingConfig& config);

}  // namespace humanoid_skills::features
