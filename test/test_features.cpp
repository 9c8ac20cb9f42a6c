// gtest (no master): cubic harmonics, SDFs, surface sampling, CHWSC and the interaction scores.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "humanoid_skills/common/errors.h"
#include "humanoid_skills/features/interaction.h"
#include "humanoid_skills/features/reference_harmonics.h"

using namespace humanoid_skills;
using namespace humanoid_skills::features;
using Vec3 = Eigen::Vector3d;

namespace {
const std::string kRoot = HS_PACKAGE_ROOT;
const std::string kTable = kRoot + "/config/features/cubic_harmonics.txt";
const model::ObjectCatalog& catalog() {
  static const auto c = model::ObjectCatalog::load(kRoot + "/config/objects.yaml");
  return c;
}
Vec3 randomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0, 1);
  Vec3 v(n(rng), n(rng), n(rng));
  return v.normalized();
}
}  // namespace

TEST(CubicHarmonics, CountsAndDefaultExclusions) {
  const auto h = CubicHarmonics::load(kTable, 6);
  EXPECT_EQ(h.size(), 44);
  const int cumulative[7] = {1, 4, 8, 15, 22, 33, 44};
  for (int l = 0; l <= 6; ++l) EXPECT_EQ(CubicHarmonics::load(kTable, l).size(), cumulative[l]) << l;
  EXPECT_EQ(CubicHarmonics::load(kTable, 6, {}).size(), 49);
  for (const auto& f : h.functions()) {
    for (const auto& e : defaultExcludedHarmonics()) EXPECT_FALSE(f.l == e.first && f.m == e.second) << f.name();
  }
  EXPECT_EQ(h.numMonomials(), 84);
  EXPECT_THROW(CubicHarmonics::load(kTable, 7), ConfigError);
  EXPECT_THROW(CubicHarmonics::load(kRoot + "/no_such_table.txt", 6), ConfigError);
}

TEST(CubicHarmonics, OrthonormalByQuadrature) {
  const auto h = CubicHarmonics::load(kTable, 6, {});  // all 49
  const SphereQuadrature q(16, 32);                      // exact for degree <= 12
  std::vector<std::vector<double>> vals(q.points.size(), std::vector<double>(h.size()));
  for (std::size_t k = 0; k < q.points.size(); ++k) h.evaluate(q.points[k], vals[k].data());
  double worst = 0;
  for (int a = 0; a < h.size(); ++a) {
    for (int b = a; b < h.size(); ++b) {
      double s = 0;
      for (std::size_t k = 0; k < q.points.size(); ++k) s += q.weights[k] * vals[k][a] * vals[k][b];
      worst = std::max(worst, std::abs(s - (a == b ? 1.0 : 0.0)));
    }
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(CubicHarmonics, RlKIsHarmonic) {
  const auto h = CubicHarmonics::load(kTable, 6, {});
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  const double step = 1e-3;
  for (int i = 0; i < h.size(); ++i) {
    const Polynomial& p = h.polynomial(i);
    for (int t = 0; t < 10; ++t) {
      const Vec3 x(u(rng), u(rng), u(rng));
      double lap = 0;
      for (int a = 0; a < 3; ++a) {
        Vec3 e = Vec3::Zero();
        e[a] = step;
        lap += (p.evaluate(x.x() + e.x(), x.y() + e.y(), x.z() + e.z()) - 2 * p.evaluate(x.x(), x.y(), x.z()) +
                p.evaluate(x.x() - e.x(), x.y() - e.y(), x.z() - e.z())) /
               (step * step);
      }
      EXPECT_NEAR(lap, 0.0, 1e-4) << h.functions()[i].name();
    }
  }
}

TEST(CubicHarmonics, OnePassAgreesWithTesseralReference) {
  const auto h = CubicHarmonics::load(kTable, 6);
  const ReferenceHarmonics ref(h);
  std::mt19937_64 rng(5);
  std::vector<double> out(h.size());
  double worst = 0;
  for (int t = 0; t < 300; ++t) {
    const Vec3 d = randomUnit(rng);
    h.evaluate(d, out.data());
    for (int i = 0; i < h.size(); ++i) {
      worst = std::max(worst, std::abs(out[i] - ref.evaluate(i, d)));
      EXPECT_NEAR(out[i], h.polynomial(i).evaluate(d.x(), d.y(), d.z()), 1e-12);
    }
  }
  EXPECT_LT(worst, 1e-10);
  // The table's own check: K_0 = 1 / (2 sqrt(pi)), K_1 (z) = sqrt(3) z / (2 sqrt(pi)).
  h.evaluate(Vec3::UnitZ(), out.data());
  EXPECT_NEAR(out[0], 0.5 / std::sqrt(M_PI), 1e-15);
  EXPECT_NEAR(out[3], std::sqrt(3.0) / (2 * std::sqrt(M_PI)), 1e-15);
}

TEST(Polynomial, ParserErrorsNameThePosition) {
  EXPECT_NO_THROW(parsePolynomial("-sqrt(5)*(x**2 + y**2 - 2*z**2)/(4*sqrt(pi))", "t"));
  EXPECT_THROW(parsePolynomial("x +* y", "t"), ConfigError);
  EXPECT_THROW(parsePolynomial("x / y", "t"), ConfigError);
  const Polynomial p = parsePolynomial("(x - y)*(x + y)", "t");
  EXPECT_NEAR(p.evaluate(2, 1, 0), 3.0, 1e-15);
}

class SdfPerObject : public ::testing::TestWithParam<std::string> {};

TEST_P(SdfPerObject, AnalyticMatchesFineTessellation) {
  const auto& o = catalog().get(GetParam());
  const auto sdf = makeAnalyticSdf(o);
  std::vector<Vec3> v;
  std::vector<std::array<int, 3>> t;
  model::surfaceMesh(o, 400, v, t);
  const MeshSdf mesh(v, t);
  std::mt19937_64 rng(11);
  const Vec3 lo = sdf->boundsMin() - Vec3::Constant(0.05), hi = sdf->boundsMax() + Vec3::Constant(0.05);
  int inside = 0, outside = 0;
  for (int k = 0; k < 150; ++k) {
    // Every other point from the inner half of the bounds, so that many fall inside.
    const double shrink = k % 2 ? 1.0 : 0.4;
    Vec3 p;
    for (int a = 0; a < 3; ++a) p[a] = shrink * std::uniform_real_distribution<double>(lo[a], hi[a])(rng);
    const SdfResult r = sdf->query(p);
    EXPECT_NEAR(std::abs(r.distance), mesh.unsignedDistance(p), 1e-3) << GetParam() << " at " << p.transpose();
    EXPECT_NEAR(r.distance, sdf->distance(p), 1e-12);
    if (std::abs(r.distance) > 2e-3) {
      EXPECT_EQ(r.distance < 0, mesh.windingNumber(p) > 0.5) << GetParam() << " sign at " << p.transpose();
    }
    (r.distance < 0 ? inside : outside)++;
    // Unit outward normal: stepping out along it increases the distance.
    EXPECT_NEAR(r.normal.norm(), 1.0, 1e-9);
    EXPECT_GT(sdf->distance(r.closest + 1e-3 * r.normal), sdf->distance(r.closest - 1e-3 * r.normal));
    EXPECT_NEAR(sdf->distance(r.closest), 0.0, 1e-9);
  }
  EXPECT_GT(inside, 10) << GetParam();
  EXPECT_GT(outside, 30) << GetParam();
}

TEST_P(SdfPerObject, GridMatchesAnalyticWithinItsCell) {
  const auto& o = catalog().get(GetParam());
  const auto exact = makeAnalyticSdf(o);
  const double cell = 0.004;
  const auto grid = makeObjectSdf(o, cell, /*force_grid=*/true);
  std::mt19937_64 rng(13);
  const Vec3 lo = exact->boundsMin() - Vec3::Constant(0.03), hi = exact->boundsMax() + Vec3::Constant(0.03);
  for (int k = 0; k < 300; ++k) {
    Vec3 p;
    for (int a = 0; a < 3; ++a) p[a] = std::uniform_real_distribution<double>(lo[a], hi[a])(rng);
    EXPECT_NEAR(grid->distance(p), exact->distance(p), cell) << GetParam() << " at " << p.transpose();
    const SdfResult g = grid->query(p);
    EXPECT_NEAR(g.normal.norm(), 1.0, 1e-9);
    if (exact->distance(p) > 2 * cell) EXPECT_GT(g.normal.dot(exact->query(p).normal), 0.9) << GetParam();
  }
  // Far outside the grid: still a distance (clamped value plus the gap).
  EXPECT_NEAR(grid->distance(Vec3(1.0, 0, 0)), exact->distance(Vec3(1.0, 0, 0)), 0.02);
}

INSTANTIATE_TEST_SUITE_P(AllObjects, SdfPerObject,
                         ::testing::Values("cube", "sphere", "cuboid", "cylinder", "tetrahedron", "octahedron",
                                           "icosahedron", "torus"));

TEST(SurfaceSampling, DeterministicOnTheSurfaceAndCurvatureMatched) {
  SurfaceSamplingConfig c;
  c.seed = 4;
  for (const auto& name : {"cube", "cylinder", "torus"}) {
    const auto& o = catalog().get(name);
    const auto a = sampleSurface(o, c), b = sampleSurface(o, c);
    ASSERT_EQ(a.size(), 256u);
    const auto sdf = makeAnalyticSdf(o);
    for (std::size_t k = 0; k < a.size(); ++k) {
      EXPECT_EQ(a[k], b[k]);
      EXPECT_NEAR(sdf->distance(a[k]), 0.0, 1e-9) << name;
    }
  }
  // Cylinder: side weight exp(-((2r - L)/L)^2) = 0.89 vs caps 0.05, side area 2x the caps: the side
  // should take ~97 % of the samples.
  const auto s = sampleSurface(catalog().get("cylinder"), c);
  int side = 0;
  for (const auto& p : s) side += std::abs(std::abs(p.z()) - 0.06) > 1e-9 ? 1 : 0;
  EXPECT_GT(side, 0.9 * s.size());
  EXPECT_DOUBLE_EQ(curvatureWeight(0.0, c), 0.05);
  EXPECT_NEAR(curvatureWeight(1.0 / 0.18, c), 1.0, 1e-12);
}

namespace {
// The full pipeline on the cube with a given hand.
InteractionFeatures cubeFeatures(Representation r = Representation::Chwsc) {
  FeatureConfig c;
  c.representation = r;
  return InteractionFeatures(catalog().get("cube"), c, kRoot);
}

// 20 segment points wrapped around the cube: on its four side faces and top, 8 mm off the surface,
// normals pointing in.
HandInput wrappedHand(const Eigen::Isometry3d& pose) {
  HandInput h;
  const double off = 0.06 + 0.008;
  const Vec3 face[5] = {Vec3::UnitX(), -Vec3::UnitX(), Vec3::UnitY(), -Vec3::UnitY(), Vec3::UnitZ()};
  for (int j = 0; j < 20; ++j) {
    const Vec3 n = face[j % 5];
    const double a = ((j / 5) - 1.5) * 0.025;
    Vec3 t = n.unitOrthogonal();
    const Vec3 p = off * n + a * t;
    h.points.push_back(pose * p);
    h.normals.push_back(pose.linear() * -n);
    h.forces.push_back(pose.linear() * (-2.0 * n));
  }
  h.palm_point = pose * Vec3(0, 0, off + 0.01);
  return h;
}
HandInput farHand(const Eigen::Isometry3d& pose) {
  HandInput h = wrappedHand(Eigen::Isometry3d::Identity());
  for (auto& p : h.points) p = pose * (p + Vec3(0.5, 0, 0));
  for (auto& n : h.normals) n = pose.linear() * n;
  for (auto& f : h.forces) f.setZero();
  h.palm_point = pose * (h.palm_point + Vec3(0.5, 0, 0));
  return h;
}
}  // namespace

TEST(Chwsc, SingleSegmentOnPlusZGivesTableTimesIsdf) {
  const auto f = cubeFeatures();
  std::vector<double> out(f.representationSize()), k(f.representationSize());
  const Vec3 p(0, 0, 0.1);
  f.chwsc({p}, out.data());
  f.harmonics().evaluate(Vec3::UnitZ(), k.data());
  const double i = std::exp(-20.0 * 0.04);
  for (int m = 0; m < f.representationSize(); ++m) EXPECT_NEAR(out[m], k[m] * i, 1e-12);
}

TEST(Chwsc, InvariantToPermutingSegments) {
  const auto f = cubeFeatures();
  std::mt19937_64 rng(2);
  std::vector<Vec3> pts;
  for (int j = 0; j < 20; ++j) pts.push_back(0.1 * randomUnit(rng));
  std::vector<double> a(f.representationSize()), b(f.representationSize());
  f.chwsc(pts, a.data());
  std::shuffle(pts.begin(), pts.end(), rng);
  f.chwsc(pts, b.data());
  for (int m = 0; m < f.representationSize(); ++m) EXPECT_NEAR(a[m], b[m], 1e-12);
}

TEST(Chwsc, InvariantToMovingRobotAndObjectTogether) {
  for (Representation r : {Representation::Chwsc, Representation::Unconvoluted}) {
    const auto f = cubeFeatures(r);
    Eigen::Isometry3d obj = Eigen::Isometry3d::Identity();
    obj.translation() << 0.3, -0.2, 0.06;
    obj.linear() = Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()).toRotationMatrix();
    std::array<HandInput, 2> hands = {wrappedHand(obj), farHand(obj)};
    EnvFeatures a, b;
    f.compute(obj, hands, a);
    // A rigid motion of the whole scene.
    Eigen::Isometry3d g = Eigen::Isometry3d::Identity();
    g.translation() << -1.0, 2.0, 0.5;
    g.linear() = Eigen::AngleAxisd(2.1, Vec3(-1, 0.3, 0.2).normalized()).toRotationMatrix();
    for (auto& h : hands) {
      h.palm_point = g * h.palm_point;
      for (auto& p : h.points) p = g * p;
      for (auto& n : h.normals) n = g.linear() * n;
      for (auto& x : h.forces) x = g.linear() * x;
    }
    f.compute(g * obj, hands, b);
    ASSERT_EQ(a.representation.size(), b.representation.size());
    for (std::size_t m = 0; m < a.representation.size(); ++m) EXPECT_NEAR(a.representation[m], b.representation[m], 1e-9);
    for (int s = 0; s < 2; ++s) {
      for (int k = 0; k < kNumScores; ++k) EXPECT_NEAR(a.scores[s][k], b.scores[s][k], 1e-6) << scoreName(k);
    }
  }
}

TEST(Scores, WrappedHandScoresHighFarHandNearZero) {
  const auto f = cubeFeatures();
  Eigen::Isometry3d obj = Eigen::Isometry3d::Identity();
  obj.translation() << 0.7, 0.1, 0.06;
  std::array<HandInput, 2> hands = {wrappedHand(obj), farHand(obj)};
  EnvFeatures e;
  f.compute(obj, hands, e);
  const auto& near = e.scores[0];
  const auto& far = e.scores[1];
  EXPECT_GT(near[kHandObjectProximity], 0.6);
  EXPECT_NEAR(near[kInteriorNormalAlignment], 1.0, 1e-9);  // normals exactly anti-parallel to the faces
  EXPECT_NEAR(near[kFingerObjectProximity], std::exp(-20 * 0.008), 1e-6);
  EXPECT_GT(near[kObjectFingerProximity], 0.5);
  EXPECT_GT(near[kEncapsulation], 0.6);
  EXPECT_NEAR(near[kContactFraction], 1.0, 1e-12);
  EXPECT_TRUE(e.success);
  EXPECT_EQ(e.grasping_hand, 0);
  EXPECT_LT(far[kHandObjectProximity], 1e-3);
  EXPECT_LT(far[kFingerObjectProximity], 1e-3);
  EXPECT_LT(far[kObjectFingerProximity], 1e-3);
  EXPECT_LT(far[kEncapsulation], 1e-3);
  EXPECT_EQ(far[kContactFraction], 0.0);
  // Per-segment I(f) (RViz finger markers): each the ISDF at that point, their mean the proximity score.
  for (int h = 0; h < 2; ++h) {
    ASSERT_EQ(e.segment_isdf[h].size(), hands[h].points.size());
    double sum = 0;
    for (std::size_t j = 0; j < hands[h].points.size(); ++j) {
      EXPECT_NEAR(e.segment_isdf[h][j], f.isdf(obj.inverse() * hands[h].points[j]), 1e-9);
      sum += e.segment_isdf[h][j];
    }
    EXPECT_NEAR(sum / hands[h].points.size(), e.scores[h][kFingerObjectProximity], 1e-9);
  }
}

TEST(Scores, RangesOnRandomHands) {
  for (const auto& name : {"cube", "sphere", "torus", "icosahedron"}) {
    FeatureConfig c;
    const InteractionFeatures f(catalog().get(name), c, kRoot);
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> u(-0.2, 0.2);
    for (int t = 0; t < 50; ++t) {
      std::array<HandInput, 2> hands;
      for (auto& h : hands) {
        h.palm_point = Vec3(u(rng), u(rng), u(rng));
        for (int j = 0; j < 20; ++j) {
          h.points.push_back(Vec3(u(rng), u(rng), u(rng)));
          h.normals.push_back(randomUnit(rng));
          h.forces.push_back(3 * u(rng) * randomUnit(rng));
        }
      }
      EnvFeatures e;
      f.compute(Eigen::Isometry3d::Identity(), hands, e);
      for (const auto& s : e.scores) {
        for (int k = 0; k < kNumScores; ++k) {
          const double lo = k == kInteriorNormalAlignment ? -1.0 : 0.0;
          EXPECT_GE(s[k], lo) << name << " " << scoreName(k);
          EXPECT_LE(s[k], 1.0 + 1e-12) << name << " " << scoreName(k);
        }
      }
    }
  }
}

TEST(Scores, TorusCentreIsInsideTheTube) {
  FeatureConfig c;
  const InteractionFeatures f(catalog().get("torus"), c, kRoot);
  const Vec3& centre = f.encapsulationCentre();
  // The hull centre (origin) is in the hole: the farthest interior point is on the core circle.
  EXPECT_LT(f.sdf().distance(centre), -0.019);
  EXPECT_NEAR(std::hypot(centre.x(), centre.y()), 0.045, 0.002);
  const InteractionFeatures cube = cubeFeatures();
  EXPECT_LT(cube.encapsulationCentre().norm(), 1e-12);
}

TEST(Scores, NoneRepresentationAndNoFingers) {
  const auto f = cubeFeatures(Representation::None);
  EXPECT_EQ(f.representationSize(), 0);
  std::array<HandInput, 2> hands;  // no segments (nofingers32)
  hands[0].palm_point = Vec3(0, 0, 0.07);
  hands[1].palm_point = Vec3(0, 0, 1.0);
  EnvFeatures e;
  f.compute(Eigen::Isometry3d::Identity(), hands, e);
  EXPECT_GT(e.scores[0][kHandObjectProximity], 0.8);
  EXPECT_EQ(e.scores[0][kFingerObjectProximity], 0.0);
  EXPECT_FALSE(e.success);
}

TEST(FeatureConfig, BadValuesNameTheKey) {
  EXPECT_THROW(FeatureConfig::fromYaml(YAML::Load("representation: pca"), "features"), ConfigError);
  EXPECT_THROW(FeatureConfig::fromYaml(YAML::Load("degree: 9"), "features"), ConfigError);
  EXPECT_THROW(FeatureConfig::fromYaml(YAML::Load("alpha: -1"), "features"), ConfigError);
  const auto c = FeatureConfig::fromYaml(YAML::Load("representation: unconvoluted\ndegree: 3\nexcluded_harmonics: []"), "f");
  EXPECT_EQ(c.representation, Representation::Unconvoluted);
  EXPECT_TRUE(c.excluded.empty());
}
