#include "humanoid_skills/features/interaction.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "humanoid_skills/common/errors.h"
#include "humanoid_skills/common/pose_array.h"
#include "humanoid_skills/common/yaml_util.h"

namespace humanoid_skills::features {

using Vec3 = Eigen::Vector3d;

namespace {
// best[k] = min_j |f_j - s_k|^2 over n points f (xyz interleaved), K samples in SoA (sx, sy, sz).
// Cloned for AVX2 and the baseline ISA; the loader picks the one the CPU runs.
__attribute__((target_clones("avx2", "default"))) void nearestSquaredDistance(
    const float* __restrict sx, const float* __restrict sy, const float* __restrict sz, int num_samples,
    const float* __restrict f, int n, float* __restrict best) {
  for (int k = 0; k < num_samples; ++k) best[k] = std::numeric_limits<float>::infinity();
  for (int j = 0; j < n; ++j) {
    const float fx = f[3 * j], fy = f[3 * j + 1], fz = f[3 * j + 2];
    for (int k = 0; k < num_samples; ++k) {
      const float dx = sx[k] - fx, dy = sy[k] - fy, dz = sz[k] - fz;
      const float d2 = dx * dx + dy * dy + dz * dz;
      best[k] = std::min(best[k], d2);
    }
  }
}
}  // namespace

Representation parseRepresentation(const std::string& n, const std::string& where) {
  if (n == "chwsc") return Representation::Chwsc;
  if (n == "unconvoluted") return Representation::Unconvoluted;
  if (n == "none") return Representation::None;
  throw ConfigError(where + ": representation '" + n + "'; use chwsc, unconvoluted or none");
}

std::string representationName(Representation r) {
  switch (r) {
    case Representation::Chwsc: return "chwsc";
    case Representation::Unconvoluted: return "unconvoluted";
    case Representation::None: return "none";
  }
  return "?";
}

const char* scoreName(int s) {
  static const char* names[kNumScores] = {"hand_object_proximity", "interior_normal_alignment",
                                          "finger_object_proximity", "object_finger_proximity",
                                          "encapsulation", "contact_fraction"};
  return s >= 0 && s < kNumScores ? names[s] : "?";
}

FeatureConfig FeatureConfig::fromYaml(const YAML::Node& n, const std::string& w) {
  FeatureConfig c;
  if (!n) return c;
  if (n["representation"]) c.representation = parseRepresentation(yamlGet<std::string>(n, "representation", w), w + ".representation");
  c.degree = yamlGetOr<int>(n, "degree", c.degree, w);
  c.alpha = yamlGetOr<double>(n, "alpha", c.alpha, w);
  c.harmonics_table = yamlGetOr<std::string>(n, "harmonics_table", c.harmonics_table, w);
  c.contact_threshold = yamlGetOr<double>(n, "contact_threshold", c.contact_threshold, w);
  c.sdf_cell = yamlGetOr<double>(n, "sdf_cell", c.sdf_cell, w);
  c.sampling.samples = yamlGetOr<int>(n, "samples", c.sampling.samples, w);
  c.sampling.hand_length = yamlGetOr<double>(n, "hand_length", c.sampling.hand_length, w);
  c.sampling.weight_floor = yamlGetOr<double>(n, "sample_weight_floor", c.sampling.weight_floor, w);
  c.sampling.candidates = yamlGetOr<int>(n, "sample_candidates", c.sampling.candidates, w);
  c.sampling.seed = yamlGetOr<std::uint64_t>(n, "sample_seed", c.sampling.seed, w);
  c.pass_finger_object = yamlGetOr<double>(n, "pass_finger_object", c.pass_finger_object, w);
  c.pass_object_finger = yamlGetOr<double>(n, "pass_object_finger", c.pass_object_finger, w);
  c.pass_encapsulation = yamlGetOr<double>(n, "pass_encapsulation", c.pass_encapsulation, w);
  if (const YAML::Node ex = n["excluded_harmonics"]) {
    if (!ex.IsSequence()) throw ConfigError(w + ".excluded_harmonics: expected a list of [l, m] pairs");
    c.excluded.clear();
    for (const auto& e : ex) {
      if (!e.IsSequence() || e.size() != 2) throw ConfigError(w + ".excluded_harmonics: each entry is [l, m]");
      c.excluded.emplace_back(e[0].as<int>(), e[1].as<int>());
    }
  }
  if (c.degree < 0 || c.degree > 6) throw ConfigError(w + ".degree: must be in 0..6 (the table's range)");
  if (!(c.alpha > 0)) throw ConfigError(w + ".alpha: must be > 0 (1/m)");
  if (c.contact_threshold < 0) throw ConfigError(w + ".contact_threshold: must be >= 0 (N)");
  if (!(c.sdf_cell > 0)) throw ConfigError(w + ".sdf_cell: must be > 0 (m)");
  if (c.sampling.samples < 1) throw ConfigError(w + ".samples: must be >= 1");
  return c;
}

YAML::Node FeatureConfig::toYaml() const {
  YAML::Node n;
  n["representation"] = representationName(representation);
  n["degree"] = degree;
  n["alpha"] = alpha;
  n["harmonics_table"] = harmonics_table;
  YAML::Node ex(YAML::NodeType::Sequence);
  for (const auto& [l, m] : excluded) {
    YAML::Node e(YAML::NodeType::Sequence);
    e.push_back(l);
    e.push_back(m);
    ex.push_back(e);
  }
  n["excluded_harmonics"] = ex;
  n["samples"] = sampling.samples;
  n["hand_length"] = sampling.hand_length;
  n["sample_weight_floor"] = sampling.weight_floor;
  n["sample_candidates"] = sampling.candidates;
  n["sample_seed"] = sampling.seed;
  n["contact_threshold"] = contact_threshold;
  n["sdf_cell"] = sdf_cell;
  n["pass_finger_object"] = pass_finger_object;
  n["pass_object_finger"] = pass_object_finger;
  n["pass_encapsulation"] = pass_encapsulation;
  return n;
}

HandLayout HandLayout::fromModel(const model::RobotModel& robot) {
  HandLayout h;
  for (const auto& hp : robot.hands()) {
    const int s = hp.side == model::Side::Left ? 0 : 1;
    h.hands[s].palm_link = hp.link;
    h.hands[s].palm_point = hp.point;
  }
  const auto& segs = robot.fingerSegments();
  for (std::size_t i = 0; i < segs.size(); ++i) {
    auto& hand = h.hands[segs[i].side == model::Side::Left ? 0 : 1];
    hand.segment_links.push_back(segs[i].link);
    hand.segment_index.push_back(static_cast<int>(i));
    hand.points.push_back(segs[i].point);
    hand.normals.push_back(segs[i].normal);
  }
  return h;
}

void HandLayout::extract(const float* lp, const float* ff, std::array<HandInput, 2>& out) const {
  auto frame = [&](int link) { return poseFromArray(lp + 7 * link); };
  for (int s = 0; s < 2; ++s) {
    const Hand& h = hands[s];
    HandInput& in = out[s];
    in.palm_point = h.palm_link >= 0 ? Vec3(frame(h.palm_link) * h.palm_point) : Vec3::Zero();
    const std::size_t n = h.segment_links.size();
    in.points.resize(n);
    in.normals.resize(n);
    in.forces.resize(n);
    for (std::size_t j = 0; j < n; ++j) {
      const Eigen::Isometry3d t = frame(h.segment_links[j]);
      in.points[j] = t * h.points[j];
      in.normals[j] = t.linear() * h.normals[j];
      const float* f = ff + 3 * h.segment_index[j];
      in.forces[j] = Vec3(f[0], f[1], f[2]);
    }
  }
}

InteractionFeatures::InteractionFeatures(const model::ObjectSpec& object, const FeatureConfig& config,
                                         const std::string& package_root)
    : config_(config),
      object_(object),
      sdf_(makeObjectSdf(object, config.sdf_cell)),
      harmonics_(CubicHarmonics::load(
          std::filesystem::path(config.harmonics_table).is_absolute()
              ? config.harmonics_table
              : (std::filesystem::path(package_root) / config.harmonics_table).string(),
          config.degree, config.excluded)) {
  samples_ = sampleSurface(object, config.sampling);
  samples_f_.resize(static_cast<Eigen::Index>(samples_.size()), 3);
  for (std::size_t k = 0; k < samples_.size(); ++k) samples_f_.row(k) = samples_[k].cast<float>().transpose();
  // c_obj: centre of the object's convex hull. All eight objects are symmetric about their frame
  // origin (the torus's hull is a solid of revolution, symmetric in z), so the hull centre is the
  // origin; for a convex mesh it is the solid centroid.
  centre_ = Vec3::Zero();
  if (object.kind != model::ObjectSpec::Kind::Torus) {
    model::Shape solid;
    solid.type = model::Shape::Type::Convex;
    solid.vertices = object.mesh_vertices;
    solid.triangles = object.mesh_triangles;
    centre_ = model::shapeMassProperties(solid, 1.0).com;
  }
  // Centre outside the object (torus): the interior point farthest from the surface, the one
  // nearest the hull centre among ties, by a grid search.
  if (sdf_->distance(centre_) > 0) {
    const Vec3 lo = sdf_->boundsMin(), hi = sdf_->boundsMax();
    const double step = 0.001;
    double best = 0, best_dist = 1e9;
    Vec3 best_p = centre_;
    for (double x = lo.x(); x <= hi.x(); x += step) {
      for (double y = lo.y(); y <= hi.y(); y += step) {
        for (double z = lo.z(); z <= hi.z(); z += step) {
          const Vec3 p(x, y, z);
          const double d = -sdf_->distance(p);
          const double dc = (p - centre_).norm();
          if (d > best + 1e-9 || (d > best - 1e-9 && d > 0 && dc < best_dist - 1e-12)) {
            best = std::max(best, d);
            best_dist = dc;
            best_p = p;
          }
        }
      }
    }
    centre_ = best_p;
  }
}

int InteractionFeatures::representationSize() const {
  switch (config_.representation) {
    case Representation::Chwsc: return harmonics_.size();
    case Representation::Unconvoluted: return 20 * 4;
    case Representation::None: return 0;
  }
  return 0;
}

std::vector<std::string> InteractionFeatures::representationNames() const {
  std::vector<std::string> n;
  if (config_.representation == Representation::Chwsc) {
    for (const auto& f : harmonics_.functions()) n.push_back(f.name());
  } else if (config_.representation == Representation::Unconvoluted) {
    for (int j = 0; j < 20; ++j) {
      for (const char* c : {"_I", "_ux", "_uy", "_uz"}) n.push_back("seg" + std::to_string(j) + c);
    }
  }
  return n;
}

double InteractionFeatures::isdf(const Vec3& p) const {
  return std::min(1.0, std::exp(-config_.alpha * sdf_->distance(p)));
}

void InteractionFeatures::chwsc(const std::vector<Vec3>& pts, double* out) const {
  // Sum over segments first, on the shared monomials: sum_j I_j mono(u_j); then one product.
  double acc[84] = {0};
  double ux[64], uy[64], uz[64], w[64];
  for (std::size_t start = 0; start < pts.size(); start += 64) {
    const int n = static_cast<int>(std::min<std::size_t>(64, pts.size() - start));
    for (int j = 0; j < n; ++j) {
      const Vec3& f = pts[start + j];
      const double r = f.norm();
      const Vec3 u = r > 1e-12 ? Vec3(f / r) : Vec3::UnitZ();
      ux[j] = u.x();
      uy[j] = u.y();
      uz[j] = u.z();
      w[j] = isdf(f);
    }
    harmonics_.accumulateMonomials(ux, uy, uz, w, n, acc);
  }
  harmonics_.fromMonomials(acc, out);
}

void InteractionFeatures::compute(const Eigen::Isometry3d& object_pose, const std::array<HandInput, 2>& hands,
                                  EnvFeatures& out) const {
  const int d = representationSize();
  out.representation.assign(2 * d, 0.0);
  out.success = false;
  out.grasping_hand = -1;
  const Eigen::Isometry3d inv = object_pose.inverse();
  const Eigen::Matrix3d rinv = inv.linear();
  const float alpha = static_cast<float>(config_.alpha);
  std::vector<Vec3> f;
  double best_margin = -1e9;
  for (int s = 0; s < 2; ++s) {
    const HandInput& h = hands[s];
    auto& sc = out.scores[s];
    sc.fill(0.0);
    sc[kHandObjectProximity] = isdf(inv * h.palm_point);
    const std::size_t n = h.points.size();
    out.segment_isdf[s].resize(n);
    if (n == 0) continue;  // a robot without fingers: finger scores stay 0
    f.resize(n);
    double align = 0, prox = 0;
    Vec3 centroid = Vec3::Zero();
    int contacts = 0;
    for (std::size_t j = 0; j < n; ++j) {
      f[j] = inv * h.points[j];
      const SdfResult q = sdf_->query(f[j]);
      const double i_f = std::min(1.0, std::exp(-config_.alpha * q.distance));
      prox += i_f;
      out.segment_isdf[s][j] = i_f;
      align += -(rinv * h.normals[j]).dot(q.normal);
      centroid += f[j];
      contacts += h.forces[j].norm() > config_.contact_threshold ? 1 : 0;
    }
    centroid /= static_cast<double>(n);
    sc[kInteriorNormalAlignment] = align / n;
    sc[kFingerObjectProximity] = prox / n;
    sc[kEncapsulation] = std::exp(-config_.alpha * (centre_ - centroid).norm());
    sc[kContactFraction] = static_cast<double>(contacts) / n;
    // Object-finger proximity: for each surface sample the nearest segment (vectorized over samples).
    const int ns = static_cast<int>(samples_f_.rows());
    float fxyz[3 * 64];
    const int nf = static_cast<int>(std::min<std::size_t>(n, 64));
    for (int j = 0; j < nf; ++j) {
      for (int a = 0; a < 3; ++a) fxyz[3 * j + a] = static_cast<float>(f[j][a]);
    }
    Eigen::ArrayXf best(ns);
    nearestSquaredDistance(samples_f_.col(0).data(), samples_f_.col(1).data(), samples_f_.col(2).data(), ns, fxyz, nf,
                           best.data());
    sc[kObjectFingerProximity] = static_cast<double>((-alpha * best.sqrt()).exp().mean());
    // Representation of this hand.
    double* rep = out.representation.data() + s * d;
    if (config_.representation == Representation::Chwsc) {
      chwsc(f, rep);
    } else if (config_.representation == Representation::Unconvoluted) {
      for (std::size_t j = 0; j < n && j < 20; ++j) {
        const double r = f[j].norm();
        const Vec3 u = r > 1e-12 ? Vec3(f[j] / r) : Vec3::UnitZ();
        rep[4 * j] = isdf(f[j]);
        rep[4 * j + 1] = u.x();
        rep[4 * j + 2] = u.y();
        rep[4 * j + 3] = u.z();
      }
    }
    // Grasp success (docs/method.md §4) for this hand.
    const bool ok = sc[kFingerObjectProximity] >= config_.pass_finger_object &&
                    sc[kObjectFingerProximity] >= config_.pass_object_finger &&
                    sc[kEncapsulation] >= config_.pass_encapsulation;
    const double margin = std::min({sc[kFingerObjectProximity] - config_.pass_finger_object,
                                    sc[kObjectFingerProximity] - config_.pass_object_finger,
                                    sc[kEncapsulation] - config_.pass_encapsulation});
    if (ok && margin > best_margin) {
      best_margin = margin;
      out.success = true;
      out.grasping_hand = s;
    }
  }
}

}  // namespace humanoid_skills::features
