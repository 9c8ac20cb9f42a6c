// gtest (no master): the milestone expressions and the achievement-triggered reward graph.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <random>

#include "humanoid_skills/common/errors.h"
#include "humanoid_skills/reward/batch_scorer.h"
#include "humanoid_skills/reward/composed_episodes.h"
#include "humanoid_skills/reward/reward_graph.h"

using namespace humanoid_skills;
using reward::RewardGraph;

namespace {
const std::string kRoot = HS_PACKAGE_ROOT;

RewardGraph twoNodes(const std::string& type) {
  return RewardGraph::fromYaml(YAML::Load("w: 2\nmilestones:\n  - {name: head_up, passing_score: 0.5}\n"
                                          "  - {name: rolled_over, passing_score: 0.75}\n"
                                          "edges:\n  - {from: head_up, to: rolled_over, type: " + type + "}\n"),
                               "test");
}

template <class F>
void expectConfigError(F fn, const std::vector<std::string>& needles) {
  try {
    fn();
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    for (const auto& n : needles) EXPECT_NE(std::string(e.what()).find(n), std::string::npos) << e.what();
  }
}

// The model's standing pose, still: pelvis 0.88, head 1.32, torso 1.05, knees 0.44, ankles 0.06 m,
// every link upright.
reward::MilestoneInput standingStill() {
  reward::MilestoneInput in;
  in.root.translation() = Eigen::Vector3d(0, 0, 0.88);
  in.head.translation() = Eigen::Vector3d(0, 0, 1.32);
  in.torso.translation() = Eigen::Vector3d(0, 0, 1.05);
  in.knees = {Eigen::Vector3d(0, 0.09, 0.44), Eigen::Vector3d(0, -0.09, 0.44)};
  in.feet = {Eigen::Vector3d(0, 0.09, 0.06), Eigen::Vector3d(0, -0.09, 0.06)};
  return in;
}
}  // namespace

TEST(RewardGraph, HandComputedTotalsNonEnforcedKeepsReward) {
  const RewardGraph g = twoNodes("non_enforced");
  auto t = g.makeTracker();
  std::uint8_t pass[2], passed[2];
  // r_A = 0.8 (root, L=1), r_B = 0.6 (L=2): 1 * 0.8 + 2^2 * max(0, 0.8 - 0.5) * 0.6 = 1.52.
  double r[2] = {0.8, 0.6};
  EXPECT_NEAR(g.evaluate(r, t, true, pass, passed), 1.52, 1e-12);
  EXPECT_EQ(pass[0], 1);
  EXPECT_EQ(pass[1], 0);
  // The parent drops to 0.2: non-enforced uses the episode max 0.8: 0.2 + 4 * 0.3 * 0.6 = 0.92.
  r[0] = 0.2;
  EXPECT_NEAR(g.evaluate(r, t, false, pass, passed), 0.92, 1e-12);
  EXPECT_EQ(pass[0], 0);
  EXPECT_EQ(passed[0], 1);
  // A new episode forgets the max: 0.2 + 4 * max(0, 0.2 - 0.5) * 0.6 = 0.2.
  EXPECT_NEAR(g.evaluate(r, t, true, pass, passed), 0.2, 1e-12);
  EXPECT_EQ(passed[0], 0);
}

// Start credit: a child that passes in the episode's first state opens its own reward at once;
// without it the child earns nothing until its parent has passed. Later states change nothing.
TEST(RewardGraph, StartCreditCountsTheAncestorsOfAMilestonePassingAtTheStart) {
  RewardGraph g = twoNodes("non_enforced");
  EXPECT_FALSE(g.startCredit());
  double r[2] = {0.1, 0.9};  // the parent low, the child already passing (a start in a later posture)
  std::uint8_t passed[2];
  auto t = g.makeTracker();
  EXPECT_NEAR(g.evaluate(r, t, true, nullptr, passed), 0.1, 1e-12);  // 0.1 + 4 * max(0, 0.1 - 0.5) * 0.9
  EXPECT_EQ(passed[0], 0);
  g.setStartCredit(true);
  t = g.makeTracker();
  EXPECT_NEAR(g.evaluate(r, t, true, nullptr, passed), 0.1 + 4 * 0.5 * 0.9, 1e-12);  // the parent counts as 1
  EXPECT_EQ(passed[0], 1);
  // A child that passes only later earns no credit for its parent.
  double late[2] = {0.1, 0.2};
  t = g.makeTracker();
  EXPECT_NEAR(g.evaluate(late, t, true, nullptr, passed), 0.1, 1e-12);
  late[1] = 0.9;
  EXPECT_NEAR(g.evaluate(late, t, false, nullptr, passed), 0.1, 1e-12);
  EXPECT_EQ(passed[0], 0);
  // The graph key sets it too; the ancestors of a three-level chain are all credited.
  const RewardGraph chain = RewardGraph::fromYaml(
      YAML::Load("start_credit: true\nmilestones:\n  - {name: rolled_over, passing_score: 0.75}\n"
                 "  - {name: kneel, passing_score: 0.6}\n  - {name: stand, passing_score: 0.8}\n"
                 "edges:\n  - {from: rolled_over, to: kneel}\n  - {from: kneel, to: stand}\n"),
      "chain");
  EXPECT_TRUE(chain.startCredit());
  auto tc = chain.makeTracker();
  double standing[3] = {0.0, 0.0, 0.9};
  std::uint8_t p3[3];
  // rolled_over 0 (root); kneel 4 x (1 - 0.75) x 0; stand 9 x (1 - 0.6) x 0.9.
  EXPECT_NEAR(chain.evaluate(standing, tc, true, nullptr, p3), 9 * 0.4 * 0.9, 1e-12);
  EXPECT_EQ(p3[0], 1);
  EXPECT_EQ(p3[1], 1);
  EXPECT_EQ(p3[2], 1);
}

TEST(RewardGraph, HandComputedTotalsEnforcedParentDropsRewardFalls) {
  const RewardGraph g = twoNodes("enforced");
  auto t = g.makeTracker();
  double r[2] = {0.8, 0.6};
  EXPECT_NEAR(g.evaluate(r, t, true, nullptr, nullptr), 1.52, 1e-12);
  r[0] = 0.2;  // enforced: A = 0.2 - 0.5 < 0: the child's reward is gone
  EXPECT_NEAR(g.evaluate(r, t, false, nullptr, nullptr), 0.2, 1e-12);
}

TEST(RewardGraph, LevelsByLongestPathAndSeveralParents) {
  const RewardGraph g = RewardGraph::fromYaml(
      YAML::Load("w: 2\nmilestones:\n"
                 "  - {name: head_up, passing_score: 0.5}\n"          // A
                 "  - {name: rolled_over, passing_score: 0.5}\n"      // B
                 "  - {name: encapsulation, passing_score: 0.4}\n"    // C
                 "edges:\n  - {from: head_up, to: rolled_over}\n"
                 "  - {from: rolled_over, to: encapsulation}\n"
                 "  - {from: head_up, to: encapsulation, passing_score: 0.6}\n"),
      "test");
  ASSERT_EQ(g.levels(), (std::vector<int>{1, 2, 3}));
  auto t = g.makeTracker();
  // A = 0.9, B = 0.7, C = 0.5: 0.9 + 4 (0.4) 0.7 + 9 ((0.7 - 0.5) + (0.9 - 0.6)) 0.5.
  const double r[3] = {0.9, 0.7, 0.5};
  EXPECT_NEAR(g.evaluate(r, t, true, nullptr, nullptr), 0.9 + 4 * 0.4 * 0.7 + 9 * (0.2 + 0.3) * 0.5, 1e-12);
}

TEST(RewardGraph, GraspGraphHasThePapersLevels) {
  const RewardGraph g = RewardGraph::load(kRoot + "/config/reward/grasp.yaml");
  ASSERT_EQ(g.size(), 11);
  const std::vector<int> expected = {1, 2, 3, 4, 5, 6, 7, 8, 8, 8, 9};
  EXPECT_EQ(g.levels(), expected);
  int enforced = 0;
  for (const auto& e : g.edges()) enforced += e.enforced ? 1 : 0;
  EXPECT_EQ(enforced, 6);
  // Multipliers L^w of the paper's table: 1, 4, 9, ..., 81.
  EXPECT_DOUBLE_EQ(std::pow(g.levels().back(), g.w()), 81.0);
  const RewardGraph s = RewardGraph::load(kRoot + "/config/reward/standup.yaml");
  EXPECT_EQ(s.levels(), (std::vector<int>{1, 2, 3, 4}));
}

TEST(RewardGraph, EveryShippedGraphLoads) {
  int n = 0;
  for (const auto& f : std::filesystem::directory_iterator(kRoot + "/config/reward")) {
    if (f.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(RewardGraph::load(f.path().string())) << f.path();
    ++n;
  }
  EXPECT_GE(n, 4);
}

TEST(RewardGraph, AlignGraphOpensTheGraspScoresBelowAlignmentsPassingScore) {
  // Fixture (a trial graph of 2026-12-18): the alignment -> grasp-score edges pass at 0.2, the milestone at 0.5.
  const RewardGraph plain = RewardGraph::load(kRoot + "/config/reward/grasp_hand.yaml");
  const RewardGraph align = RewardGraph::load(kRoot + "/test/fixtures/reward/grasp_edge_below_milestone.yaml");
  ASSERT_EQ(align.names(), plain.names());
  EXPECT_EQ(align.levels(), (std::vector<int>{1, 2, 3, 3, 3, 4}));
  EXPECT_EQ(align.passingScores(), plain.passingScores());
  // A closed grasp: palm near, alignment 0.4 (below 0.5), the three grasp scores passing, no contact.
  // hand, alignment, finger-object, object-finger, encapsulation, contact fraction:
  const double r[6] = {0.9, 0.4, 0.8, 0.6, 0.5, 0.0};
  auto tp = plain.makeTracker();
  auto ta = align.makeTracker();
  std::uint8_t pass[6];
  // plain: 0.9 + 4 (0.9 - 0.85) 0.4 + 9 * 0 (alignment 0.4 < 0.5 shuts the grasp scores).
  EXPECT_NEAR(plain.evaluate(r, tp, true, pass, nullptr), 0.9 + 4 * 0.05 * 0.4, 1e-12);
  // align: + 9 (0.4 - 0.2) (0.8 + 0.6 + 0.5).
  EXPECT_NEAR(align.evaluate(r, ta, true, pass, nullptr), 0.9 + 4 * 0.05 * 0.4 + 9 * 0.2 * 1.9, 1e-12);
  EXPECT_EQ(pass[1], 0);  // the milestone itself still passes at 0.5
}

TEST(RewardGraph, PalmGateShutsTheGraspScoresWhileThePalmIsFar) {
  // Fixture (a trial graph of 2026-12-18): the grasp scores hang from hand-object proximity alone (enforced, 0.4).
  const RewardGraph plain = RewardGraph::load(kRoot + "/config/reward/grasp_hand.yaml");
  const RewardGraph gate = RewardGraph::load(kRoot + "/test/fixtures/reward/grasp_palm_gate.yaml");
  ASSERT_EQ(gate.names(), plain.names());
  EXPECT_EQ(gate.levels(), (std::vector<int>{1, 2, 2, 2, 2, 3}));
  EXPECT_EQ(gate.passingScores(), plain.passingScores());
  std::uint8_t pass[6];
  // Fingers reaching with the palm far (I(h) 0.3), alignment 0.9, no contact.
  // hand, alignment, finger-object, object-finger, encapsulation, contact fraction:
  const double far[6] = {0.3, 0.9, 0.8, 0.6, 0.5, 0.0};
  auto tp = plain.makeTracker();
  auto tg = gate.makeTracker();
  // plain: 0.3 + 4 * 0 (the palm never reached 0.85) + 9 (0.9 - 0.5) (0.8 + 0.6 + 0.5).
  EXPECT_NEAR(plain.evaluate(far, tp, true, pass, nullptr), 0.3 + 9 * 0.4 * 1.9, 1e-12);
  // palm gate: the palm's root reward alone.
  EXPECT_NEAR(gate.evaluate(far, tg, true, pass, nullptr), 0.3, 1e-12);
  // The palm near (0.9) with alignment 0.4: 0.9 + 4 (0.9 - 0.85) 0.4 + 4 (0.9 - 0.4) 1.9.
  const double near[6] = {0.9, 0.4, 0.8, 0.6, 0.5, 0.0};
  auto tn = gate.makeTracker();
  EXPECT_NEAR(gate.evaluate(near, tn, true, pass, nullptr), 0.9 + 4 * 0.05 * 0.4 + 4 * 0.5 * 1.9, 1e-12);
}

TEST(RewardGraph, InvalidFilesRaiseNamedErrors) {
  const std::string d = kRoot + "/test/fixtures/reward/";
  expectConfigError([&] { RewardGraph::load(d + "cycle_invalid.yaml"); }, {"cycle", "head_up", "rolled_over"});
  expectConfigError([&] { RewardGraph::load(d + "unknown_milestone_invalid.yaml"); }, {"unknown milestone", "juggle"});
  expectConfigError([&] { RewardGraph::load(d + "passing_out_of_range_invalid.yaml"); },
                    {"passing score", "encapsulation", "outside its range"});
  expectConfigError([&] { RewardGraph::load(d + "dangling_edge_invalid.yaml"); }, {"dangling edge", "contact_fraction"});
  expectConfigError([&] { RewardGraph::load(d + "missing.yaml"); }, {"missing.yaml"});
}

TEST(Milestones, ExpressionsOnHandBuiltPoses) {
  const RewardGraph g = RewardGraph::load(kRoot + "/config/reward/grasp.yaml");
  reward::MilestoneInput in;
  features::EnvFeatures f;
  f.scores[0].fill(0.3);
  f.scores[1].fill(0.6);
  in.features = &f;
  // Supine (anterior axis up): roll-over halfway 0, rolled over -1.
  in.root.linear() = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  // Head upright, looking along +x at the object 0.55 m away at head height.
  in.head.translation() << 0, 0, 0.3;
  in.object_position << 0.55, 0, 0.3;
  std::vector<double> r(g.size());
  g.milestoneRewards(in, r.data());
  EXPECT_NEAR(r[0], 0.0, 1e-12);   // roll_over_halfway
  EXPECT_NEAR(r[1], -1.0, 1e-12);  // rolled_over
  EXPECT_NEAR(r[2], 1.0, 1e-12);   // head_up
  EXPECT_NEAR(r[3], 1.0, 1e-12);   // head_object_alignment
  EXPECT_NEAR(r[4], 1.0, 1e-12);   // head_object_proximity at exactly L_arm
  for (int k = 5; k < 11; ++k) EXPECT_NEAR(r[k], 0.6, 1e-12) << g.names()[k];  // best hand
  // Prone: rolled over = 1; a quarter roll: halfway = 1.
  in.root.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  g.milestoneRewards(in, r.data());
  EXPECT_NEAR(r[1], 1.0, 1e-12);
  in.root.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  g.milestoneRewards(in, r.data());
  EXPECT_NEAR(r[0], 1.0, 1e-12);
}

TEST(Milestones, StandNeedsBothFeetDownAndTheKneesUpAndWalkOnlyCountsWhileStanding) {
  const RewardGraph g = RewardGraph::load(kRoot + "/config/reward/standup.yaml");
  ASSERT_EQ(g.names(), (std::vector<std::string>{"rolled_over", "kneel", "stand", "walk"}));
  const double pass = g.passingScores()[2];
  std::vector<double> r(g.size());
  auto at = [](double x, double y, double z) { return Eigen::Vector3d(x, y, z); };
  // Standing, walking toward the heading (+x) at the target 0.5 m/s.
  reward::MilestoneInput in = standingStill();
  in.root_velocity = at(0.5, 0, 0);
  g.milestoneRewards(in, r.data());
  EXPECT_NEAR(r[2], 1.0, 1e-9);  // stand
  EXPECT_NEAR(r[3], 1.0, 1e-9);  // walk
  // A step: the swing ankle 8 cm up still stands; a foot lifted 34 cm does not.
  in.feet[1] = at(0.1, -0.09, 0.14);
  g.milestoneRewards(in, r.data());
  EXPECT_GE(r[2], pass);
  in.feet[1] = at(0.1, -0.09, 0.40);
  g.milestoneRewards(in, r.data());
  EXPECT_LT(r[2], pass);
  EXPECT_NEAR(r[3], r[2], 1e-12) << "walk carries the stand factor";
  // The head's height alone: feet down, knees up, torso upright, the head at 0.86 x standing height
  // passes and at 0.84 x does not (a deep squat with its head at 0.75 x scored 0.88 before the head
  // factor reached 0.8 only at 0.85 x).
  in.feet[1] = at(0, -0.09, 0.06);
  for (const auto& [frac, passes] : {std::pair{0.86, true}, std::pair{0.84, false}, std::pair{0.75, false}}) {
    in.head.translation() = at(0, 0, frac * 1.32);
    g.milestoneRewards(in, r.data());
    EXPECT_EQ(r[2] >= pass, passes) << "head at " << frac << " x standing height: stand " << r[2];
  }
  in.head.translation() = at(0, 0, 1.32);
  // Kneeling upright: head at 0.89 m, torso upright, knees and feet on the ground: no stand, no walk.
  in.root.translation() = at(0, 0, 0.45);
  in.head.translation() = at(0, 0, 0.89);
  in.knees = {at(0, 0.09, 0.06), at(0, -0.09, 0.06)};
  in.feet = {at(-0.35, 0.09, 0.05), at(-0.35, -0.09, 0.05)};
  g.milestoneRewards(in, r.data());
  EXPECT_NEAR(r[2], 0.0, 1e-12);
  EXPECT_NEAR(r[3], 0.0, 1e-12);
  EXPECT_GE(r[1], g.passingScores()[1]) << "but it kneels";
  // Lying prone and sliding forward at the target speed: walk 0.
  in.root.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  in.torso.linear() = in.root.linear();
  in.root.translation() = at(0, 0, 0.12);
  in.head.translation() = at(0.5, 0, 0.12);
  in.knees = {at(-0.4, 0.09, 0.06), at(-0.4, -0.09, 0.06)};
  in.feet = {at(-0.8, 0.09, 0.06), at(-0.8, -0.09, 0.06)};
  g.milestoneRewards(in, r.data());
  EXPECT_NEAR(r[3], 0.0, 1e-12);
  EXPECT_GE(r[0], g.passingScores()[0]) << "rolled over";
}

// Kneeling upright on both knees: the pelvis 0.45 m up, the knees 0.39 m straight below it (9 cm
// to each side), the shins and feet on the ground behind, the torso upright.
static reward::MilestoneInput kneelingUpright() {
  reward::MilestoneInput in;
  in.root.translation() = Eigen::Vector3d(0, 0, 0.45);
  in.head.translation() = Eigen::Vector3d(0, 0, 0.89);
  in.torso.translation() = Eigen::Vector3d(0, 0, 0.65);
  in.knees = {Eigen::Vector3d(0, 0.09, 0.06), Eigen::Vector3d(0, -0.09, 0.06)};
  in.feet = {Eigen::Vector3d(-0.35, 0.09, 0.05), Eigen::Vector3d(-0.35, -0.09, 0.05)};
  return in;
}

// kneel_upright: the kneel milestone also needs the torso upright, so a body on all fours (pelvis
// and knees where kneeling puts them, the torso horizontal) no longer kneels; without the key it does.
TEST(Milestones, KneelUprightRefusesAllFours) {
  YAML::Node y = YAML::LoadFile(kRoot + "/config/reward/standup.yaml");
  const RewardGraph plain = RewardGraph::fromYaml(y, "standup.yaml");
  y["kneel_upright"] = true;
  const RewardGraph upright = RewardGraph::fromYaml(y, "standup.yaml+kneel_upright");
  reward::MilestoneInput in = kneelingUpright();
  std::vector<double> r(plain.size()), u(upright.size());
  // Upright on both knees: the same kneel score either way.
  plain.milestoneRewards(in, r.data());
  upright.milestoneRewards(in, u.data());
  EXPECT_GE(r[1], plain.passingScores()[1]);
  EXPECT_NEAR(u[1], r[1], 1e-12);
  // On all fours: the torso's z axis horizontal (pitched forward 90 deg).
  in.torso.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  plain.milestoneRewards(in, r.data());
  upright.milestoneRewards(in, u.data());
  EXPECT_GE(r[1], plain.passingScores()[1]) << "the plain kneel passes on all fours";
  EXPECT_NEAR(u[1], 0.0, 1e-9);
  // Leaning 45 deg: cos 45 of the upright score.
  in.torso.linear() = Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitY()).toRotationMatrix();
  plain.milestoneRewards(in, r.data());
  upright.milestoneRewards(in, u.data());
  EXPECT_NEAR(u[1], r[1] * std::cos(M_PI / 4), 1e-9);
}

// kneel_thighs_upright: the kneel milestone also needs the thighs near vertical, so a body sitting
// upright with its knees forward on the ground (pelvis low, torso upright) no longer kneels.
TEST(Milestones, KneelThighsUprightRefusesSitting) {
  YAML::Node y = YAML::LoadFile(kRoot + "/config/reward/standup.yaml");
  y["kneel_upright"] = true;
  const RewardGraph upright = RewardGraph::fromYaml(y, "standup.yaml+kneel_upright");
  y["kneel_thighs_upright"] = true;
  const RewardGraph thighs = RewardGraph::fromYaml(y, "standup.yaml+kneel_upright+kneel_thighs_upright");
  auto at = [](double x, double y, double z) { return Eigen::Vector3d(x, y, z); };
  std::vector<double> r(upright.size()), u(thighs.size());
  reward::MilestoneInput in = kneelingUpright();
  upright.milestoneRewards(in, r.data());
  thighs.milestoneRewards(in, u.data());
  EXPECT_NEAR(u[1], r[1], 1e-9) << "the knees' 9 cm to the side (the hips' width) do not count";
  EXPECT_GE(u[1], thighs.passingScores()[1]);
  // Sitting upright, the knees 0.35 m in front of the pelvis: the torso-upright kneel passes, this one does not.
  in.root.translation() = at(0, 0, 0.33);
  in.head.translation() = at(0, 0, 0.77);
  in.knees = {at(0.35, 0.09, 0.06), at(0.35, -0.09, 0.06)};
  in.feet = {at(0.7, 0.09, 0.05), at(0.7, -0.09, 0.05)};
  upright.milestoneRewards(in, r.data());
  thighs.milestoneRewards(in, u.data());
  EXPECT_GE(r[1], upright.passingScores()[1]) << "the torso-upright kneel passes sitting";
  EXPECT_LT(u[1], 0.5 * thighs.passingScores()[1]);
  // A thigh 30 deg back from vertical scores cos^4 30 of the torso-upright kneel.
  in.root.translation() = at(0, 0, 0.45);
  const double d = 0.39;
  in.knees = {at(-d * std::sin(M_PI / 6), 0, 0.45 - d * std::cos(M_PI / 6)), at(-d * std::sin(M_PI / 6), 0, 0.45 - d * std::cos(M_PI / 6))};
  thighs.milestoneRewards(in, u.data());
  upright.milestoneRewards(in, r.data());
  EXPECT_NEAR(u[1], r[1] * std::pow(std::cos(M_PI / 6), 4), 1e-9);
}

// tall_kneel is the kneel with the torso and the thighs upright, whatever the graph's keys: in one
// graph with the plain kneel, a body kneeling tall passes both, on all fours only the plain one,
// and sitting upright neither.
TEST(Milestones, TallKneelIsTheKneelWithTheTorsoAndThighsUpright) {
  const RewardGraph g = RewardGraph::fromYaml(YAML::Load("milestones:\n"
                                                         "  - {name: kneel, passing_score: 0.6}\n"
                                                         "  - {name: tall_kneel, passing_score: 0.6}\n"
                                                         "edges:\n  - {from: kneel, to: tall_kneel}\n"),
                                              "test");
  YAML::Node y = YAML::LoadFile(kRoot + "/config/reward/standup.yaml");
  y["kneel_upright"] = true;
  y["kneel_thighs_upright"] = true;
  const RewardGraph strict = RewardGraph::fromYaml(y, "standup.yaml+both keys");
  std::vector<double> r(g.size()), s(strict.size());
  reward::MilestoneInput in = kneelingUpright();
  g.milestoneRewards(in, r.data());
  strict.milestoneRewards(in, s.data());
  EXPECT_GE(r[0], 0.6);
  EXPECT_NEAR(r[1], s[1], 1e-12) << "kneeling tall: the strict kneel's score";
  EXPECT_GE(r[1], 0.6);
  in.torso.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();  // all fours
  g.milestoneRewards(in, r.data());
  EXPECT_GE(r[0], 0.6) << "the plain kneel passes on all fours";
  EXPECT_NEAR(r[1], 0.0, 1e-9);
  in = kneelingUpright();  // sitting upright, the knees 0.35 m in front of the pelvis
  in.root.translation() = Eigen::Vector3d(0, 0, 0.33);
  in.knees = {Eigen::Vector3d(0.35, 0.09, 0.06), Eigen::Vector3d(0.35, -0.09, 0.06)};
  g.milestoneRewards(in, r.data());
  EXPECT_LT(r[1], 0.3);
}

// The stand-up graph of the trainable scenarios pays a rise that never kneels tall: an episode that
// starts in a crouch (feet down, knees up, head upright at 0.75 m; no kneel, no tall kneel) and then
// stands earns the stand reward through head_up -> stand. Without that edge (the graph before
// 2026-12-22) its stand term is gated to 0 however well it stands; only the walk term pays it.
TEST(RewardGraph, TheStandUpGraphPaysARiseFromACrouchThatNeverKneelsTall) {
  const YAML::Node y = YAML::LoadFile(kRoot + "/config/reward/standup_rise.yaml");
  // The graph before: no head_up milestone, no head_up -> stand edge.
  YAML::Node old = YAML::Clone(y);
  YAML::Node milestones(YAML::NodeType::Sequence), edges(YAML::NodeType::Sequence);
  for (const auto& m : y["milestones"]) {
    if (m["name"].as<std::string>() != "head_up") milestones.push_back(YAML::Clone(m));
  }
  for (const auto& e : y["edges"]) {
    if (e["from"].as<std::string>() != "head_up") edges.push_back(YAML::Clone(e));
  }
  old["milestones"] = milestones;
  old["edges"] = edges;
  const RewardGraph g = RewardGraph::fromYaml(y, "standup_rise.yaml");
  const RewardGraph before = RewardGraph::fromYaml(old, "standup_rise.yaml without head_up");
  auto index = [](const RewardGraph& graph, const std::string& name) {
    const auto& n = graph.names();
    return static_cast<int>(std::find(n.begin(), n.end(), name) - n.begin());
  };
  ASSERT_LT(index(g, "head_up"), g.size());
  ASSERT_EQ(index(before, "head_up"), before.size());
  ASSERT_EQ(g.levels()[index(g, "stand")], 4) << "the second way in does not lower the stand's level";
  auto at = [](double x, double y, double z) { return Eigen::Vector3d(x, y, z); };
  reward::MilestoneInput crouch;
  crouch.root.translation() = at(0, 0, 0.45);
  crouch.head.translation() = at(0.1, 0, 0.75);
  crouch.torso.translation() = at(0.05, 0, 0.6);
  crouch.knees = {at(0.3, 0.09, 0.45), at(0.3, -0.09, 0.45)};
  crouch.feet = {at(0.05, 0.09, 0.06), at(0.05, -0.09, 0.06)};
  const reward::MilestoneInput standing = standingStill();
  double totals[2] = {0.0, 0.0};
  for (int k = 0; k < 2; ++k) {
    const RewardGraph& graph = k == 0 ? g : before;
    const int stand = index(graph, "stand"), tall = index(graph, "tall_kneel");
    std::vector<double> r(graph.size());
    std::vector<std::uint8_t> pass(graph.size()), passed(graph.size());
    auto tracker = graph.makeTracker();
    graph.milestoneRewards(crouch, r.data());
    graph.evaluate(r.data(), tracker, true, pass.data(), passed.data());
    EXPECT_LT(r[tall], 0.3) << "a crouch does not kneel tall";
    EXPECT_EQ(pass[stand], 0) << "nor stand";
    for (int t = 0; t < 10; ++t) {
      graph.milestoneRewards(standing, r.data());
      totals[k] = graph.evaluate(r.data(), tracker, false, pass.data(), passed.data());
    }
    EXPECT_NEAR(r[stand], 1.0, 1e-9);
    EXPECT_EQ(passed[stand], 1);
  }
  // Both pay the walk term standing still: 5^3 x (stand - 0.8) x exp(-4 x 0.5^2) (the enforced
  // stand -> walk edge reads the stand score now, not the stand's own gate).
  const double walk = 125.0 * (1.0 - 0.8) * std::exp(-1.0);
  EXPECT_NEAR(totals[1], walk, 1e-9) << "before: the stand term gated shut after a crouch start";
  // Now also head_up (a root, 1 a step upright) and 4^3 x (max head_up - 0.6) x stand.
  EXPECT_NEAR(totals[0], walk + 1.0 + 64.0 * (1.0 - 0.6) * 1.0, 1e-6);
}

// BatchScorer split over threads gives the same features, rewards and tracker results, to the bit,
// as on one thread, over several steps (trackers carry state) of envs in different poses.
// config/features.yaml documents the feature keys with their defaults: it must state exactly
// FeatureConfig's defaults (the one place they live).
TEST(FeatureConfig, TheShippedFeaturesYamlStatesExactlyTheDefaults) {
  const auto from_file = features::FeatureConfig::fromYaml(YAML::LoadFile(kRoot + "/config/features.yaml"), "features.yaml");
  const YAML::Node a = from_file.toYaml(), b = features::FeatureConfig{}.toYaml();
  for (const auto& kv : b) {
    const std::string key = kv.first.as<std::string>();
    EXPECT_EQ(YAML::Dump(a[key]), YAML::Dump(kv.second)) << "config/features.yaml " << key << " differs from FeatureConfig's default";
  }
  EXPECT_EQ(YAML::Dump(features::FeatureConfig::fromYaml(b, "toYaml").toYaml()), YAML::Dump(b));
}

TEST(BatchScorer, ThreadsGiveTheSameResultAsOneThread) {
  const auto robot = model::RobotModel::load(kRoot + "/urdf/humanoid_full72.urdf", kRoot + "/config/robots/humanoid.yaml");
  const auto catalog = model::ObjectCatalog::load(kRoot + "/config/objects.yaml");
  const YAML::Node fy = YAML::LoadFile(kRoot + "/config/features.yaml");
  const auto cfg = features::FeatureConfig::fromYaml(fy, "features.yaml");
  auto make = [&] {
    return reward::BatchScorer(robot, catalog.get("cube"), cfg, RewardGraph::load(kRoot + "/config/reward/grasp.yaml"), kRoot);
  };
  reward::BatchScorer one = make(), two = make();
  two.setThreads(2, 0);
  const int N = 9, L = static_cast<int>(robot.links().size()), F = static_cast<int>(robot.fingerSegments().size());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int step = 0; step < 4; ++step) {
    std::vector<float> pose, twist(N * L * 6, 0.f), force(N * F * 3, 0.f), object;
    std::vector<std::uint8_t> start(N, step == 0 ? 1 : 0);
    for (int e = 0; e < N; ++e) {
      std::vector<double> q(robot.movingJoints().size());
      for (auto& x : q) x = 0.5 * u(rng);
      const auto frames = robot.forwardKinematics(q);
      Eigen::Isometry3d root = Eigen::Isometry3d::Identity();
      root.translation() << 0.1 * e, 0.05 * step, 0.3;
      for (const auto& f : frames) {
        const Eigen::Isometry3d w = root * f;
        const Eigen::Quaterniond qq(w.linear());
        for (double v : {w.translation().x(), w.translation().y(), w.translation().z(), qq.w(), qq.x(), qq.y(), qq.z()}) {
          pose.push_back(static_cast<float>(v));
        }
      }
      // The object near the right palm, so the scores are not all zero.
      const Eigen::Vector3d palm = (root * frames[robot.linkIndex("r_palm")]).translation();
      for (double v : {palm.x() + 0.05 * u(rng), palm.y() + 0.05 * u(rng), palm.z() + 0.05 * u(rng), 1.0, 0.0, 0.0, 0.0}) {
        object.push_back(static_cast<float>(v));
      }
      for (int k = 0; k < F * 3; ++k) force[e * F * 3 + k] = static_cast<float>(2.0 * u(rng));
    }
    reward::StateView v;
    v.step = step;
    v.num_envs = N;
    v.num_links = L;
    v.num_finger_segments = F;
    v.link_pose = pose.data();
    v.link_twist = twist.data();
    v.finger_contact_force = force.data();
    v.object_pose = object.data();
    v.episode_start = start.data();
    ASSERT_EQ(one.check(v), "");
    reward::BatchFeaturesData a, b;
    one.compute(v, a);
    two.compute(v, b);
    EXPECT_EQ(a.representation, b.representation) << step;
    EXPECT_EQ(a.scores, b.scores) << step;
    EXPECT_EQ(a.finger_isdf, b.finger_isdf) << step;
    EXPECT_EQ(a.milestone_reward, b.milestone_reward) << step;
    EXPECT_EQ(a.milestone_pass, b.milestone_pass) << step;
    EXPECT_EQ(a.milestone_passed, b.milestone_passed) << step;
    EXPECT_EQ(a.reward, b.reward) << step;
    EXPECT_EQ(a.success, b.success) << step;
    double sum = 0;
    for (float x : a.scores) sum += x;
    EXPECT_GT(sum, 0.0) << "the test states should give non-zero scores";
    EXPECT_EQ(reward::BatchScorer::outputError(a), "");
    // Finite but absurd inputs are refused by check(), naming the env and the link: a position of
    // 1e30 m (it made NaN scores) and an all-zero quaternion.
    std::vector<float> far = pose;
    far[(2 * L + 3) * 7 + 0] = 1e30f;
    v.link_pose = far.data();
    EXPECT_NE(one.check(v).find("env 2 link " + robot.links()[3].name + " position"), std::string::npos) << one.check(v);
    std::vector<float> zero_q = pose;
    for (int k = 3; k < 7; ++k) zero_q[(1 * L + 0) * 7 + k] = 0.f;
    v.link_pose = zero_q.data();
    EXPECT_NE(one.check(v).find("env 1 link " + robot.links()[0].name + " quaternion"), std::string::npos) << one.check(v);
    std::vector<float> obj = object;
    obj[4 * 7 + 2] = -1e9f;
    v.link_pose = pose.data();
    v.object_pose = obj.data();
    EXPECT_NE(one.check(v).find("env 4 object position"), std::string::npos) << one.check(v);
    v.object_pose = object.data();
    // An output with a non-finite entry is named and not published.
    reward::BatchFeaturesData bad = a;
    bad.reward[3] = std::nanf("");
    EXPECT_EQ(reward::BatchScorer::outputError(bad), "non-finite reward");
    bad = a;
    bad.scores[0] = INFINITY;
    EXPECT_EQ(reward::BatchScorer::outputError(bad), "non-finite scores");
  }
}

// The composed episode's stages, on hand-made states: env 0 grasps, is switched, stands and walks
// 1.2 m holding the object high: a success; env 1 grasps, loses it at step 6 and never stands.
TEST(ComposedEpisodes, CountsEachStageAndTheStepTheObjectWasLost) {
  reward::ComposedCriteria c;
  reward::ComposedEpisodes ep(2, c);
  for (int step = 0; step <= 10; ++step) {
    std::uint8_t grasp[2] = {static_cast<std::uint8_t>(step >= 2), static_cast<std::uint8_t>(step >= 2 && step < 6)};
    std::uint8_t stand[2] = {static_cast<std::uint8_t>(step >= 5), 0};
    float xy[4] = {step >= 5 ? 0.3f * (step - 5) : 0.f, 0.f, 0.f, 0.f};
    float z[2] = {step >= 5 ? 0.9f : 0.03f, 0.03f};
    std::uint16_t ground[2] = {static_cast<std::uint16_t>(step >= 5 ? 0 : 4), 4};
    std::uint8_t start[2] = {static_cast<std::uint8_t>(step == 0 || step == 10), static_cast<std::uint8_t>(step == 0 || step == 10)};
    reward::ComposedTick t;
    t.grasp = grasp;
    t.stand = stand;
    t.root_xy = xy;
    t.object_z = z;
    t.object_ground_points = ground;
    t.episode_start = start;
    ep.add(t);
    if (step == 3) ep.switched(0);
    EXPECT_EQ(ep.allDone(), step == 10);
  }
  ASSERT_EQ(ep.records().size(), 2u);
  const auto& a = ep.records()[0].env == 0 ? ep.records()[0] : ep.records()[1];
  const auto& b = ep.records()[0].env == 0 ? ep.records()[1] : ep.records()[0];
  EXPECT_TRUE(a.grasped);
  EXPECT_EQ(a.grasp_step, 2);
  EXPECT_TRUE(a.switched);
  EXPECT_EQ(a.switch_step, 3);
  EXPECT_TRUE(a.stood_at_end);
  EXPECT_NEAR(a.walked, 1.2, 1e-6);
  EXPECT_TRUE(a.held_at_end);
  EXPECT_EQ(a.lost_step, -1);
  EXPECT_TRUE(a.success(c));
  EXPECT_EQ(a.steps, 10);
  EXPECT_TRUE(b.grasped);
  EXPECT_FALSE(b.switched);
  EXPECT_EQ(b.lost_step, 6);
  EXPECT_FALSE(b.stood);
  EXPECT_FALSE(b.held_at_end);
  EXPECT_FALSE(b.success(c));
  std::map<std::string, double> r;
  for (const auto& [k, v] : ep.rates()) r[k] = v;
  EXPECT_DOUBLE_EQ(r["composition_success_rate"], 0.5);
  EXPECT_DOUBLE_EQ(r["grasped_rate"], 1.0);
  EXPECT_DOUBLE_EQ(r["switched_rate"], 0.5);
  EXPECT_DOUBLE_EQ(r["stood_rate"], 0.5);
  EXPECT_DOUBLE_EQ(r["walked_rate"], 0.5);
  EXPECT_DOUBLE_EQ(r["held_at_end_rate"], 0.5);
  // With the states' episode steps, a state the evaluator missed (step 4) shifts nothing after it.
  reward::ComposedEpisodes skip(1, c);
  for (std::uint32_t step = 0; step <= 9; ++step) {
    if (step == 4) continue;
    const std::uint8_t grasp = step >= 2 && step < 6, stand = 0, start = step == 0;
    const float xy[2] = {0.f, 0.f}, z = 0.03f;
    const std::uint16_t ground = 4;
    reward::ComposedTick t;
    t.grasp = &grasp;
    t.stand = &stand;
    t.root_xy = xy;
    t.object_z = &z;
    t.object_ground_points = &ground;
    t.episode_start = &start;
    t.episode_step = &step;
    skip.add(t);
    if (step == 5) skip.switched(0);
  }
  skip.finish();
  ASSERT_EQ(skip.records().size(), 1u);
  EXPECT_EQ(skip.records()[0].steps, 9) << "states seen";
  EXPECT_EQ(skip.records()[0].grasp_step, 2);
  EXPECT_EQ(skip.records()[0].switch_step, 5);
  EXPECT_EQ(skip.records()[0].lost_step, 6) << "the state's own step, not the 6th state seen (step 7)";
}
