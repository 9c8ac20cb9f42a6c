// gtest (no master): observation layout, finger decoupling, ownership and the composer core.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "humanoid_skills/common/errors.h"
#include "humanoid_skills/common/yaml_util.h"
#include "humanoid_skills/control/composer.h"
#include "humanoid_skills/control/observation_builder.h"
#include "humanoid_skills/control/observation_layout.h"
#include "humanoid_skills/control/pose_policy.h"

using namespace humanoid_skills;
using namespace humanoid_skills::control;

namespace {
const std::string kRoot = HS_PACKAGE_ROOT;
const model::RobotModel& robot(const std::string& v) {
  static std::map<std::string, model::RobotModel> cache;
  auto it = cache.find(v);
  if (it == cache.end()) {
    it = cache.emplace(v, model::RobotModel::load(kRoot + "/urdf/humanoid_" + v + ".urdf",
                                                  kRoot + "/config/robots/humanoid.yaml")).first;
  }
  return it->second;
}
CompositionConfig composition() {
  return CompositionConfig::fromYaml(loadYamlFile(kRoot + "/config/composition.yaml"), robot("full72"), "composition");
}
}  // namespace

TEST(ObservationLayout, SizesForTheThreeVariants) {
  // Table "Observation vector components" scaled to our links (73 + object, 33 + object).
  const auto full = ObservationLayout::build(robot("full72"), 44);
  EXPECT_EQ(full.find("o_links")->size, 74 * 3);
  EXPECT_EQ(full.find("f_fingers")->size, 40 * 3);
  EXPECT_EQ(full.find("chwsc")->size, 88);
  EXPECT_EQ(full.find("a_proc")->size, 72);
  EXPECT_EQ(full.find("cpg")->size, 16);
  EXPECT_EQ(full.size(), 1 + 4 + 3 + 3 + 74 * 10 + 120 + 88 + 72 * 3 + 24 + 72 * 2 + 16 + 1 + 1);  // ... cpg, progress, strength
  const auto passive = ObservationLayout::build(robot("passive32"), 0);
  EXPECT_EQ(passive.find("q_joints")->size, 72);
  EXPECT_EQ(passive.find("a_proc")->size, 32);
  EXPECT_EQ(passive.find("chwsc"), nullptr);
  const auto nof = ObservationLayout::build(robot("nofingers32"), 0);
  EXPECT_EQ(nof.find("o_links")->size, 34 * 3);
  EXPECT_EQ(nof.find("q_joints")->size, 32);
  EXPECT_EQ(nof.find("f_fingers"), nullptr);
  EXPECT_EQ(full.difference(full), "");
  EXPECT_NE(full.difference(passive).find("chwsc"), std::string::npos);
  EXPECT_NE(ObservationLayout::build(robot("full72"), 0).difference(passive).find("a_proc"), std::string::npos);
  // Only the components a policy reads are compared: a policy of z_root and its own joints runs
  // beside CHWSC features, one that reads CHWSC does not run where there is none.
  const auto none = ObservationLayout::build(robot("full72"), 0);
  EXPECT_EQ(full.differenceIn(none, {"z_root", "q_joints:own", "progress"}), "");
  EXPECT_NE(none.differenceIn(full, {"z_root", "chwsc"}).find("chwsc"), std::string::npos);
  EXPECT_NE(full.differenceIn(none, {"chwsc"}).find("chwsc"), std::string::npos);
  EXPECT_NE(full.differenceIn(passive, {"a_proc:own"}).find("a_proc"), std::string::npos);
}

TEST(ObservationLayout, IndexSelectionRoundTrip) {
  const auto l = ObservationLayout::build(robot("full72"), 44);
  std::vector<float> unified(l.size());
  for (int i = 0; i < l.size(); ++i) unified[i] = static_cast<float>(i);
  const std::vector<std::string> names = {"chwsc", "z_root", "q_joints"};
  const auto idx = l.indices(names);
  std::vector<float> out(idx.size());
  ObservationLayout::select(unified.data(), idx, out.data());
  int k = 0;
  for (const auto& n : names) {
    const Component* c = l.find(n);
    for (int i = 0; i < c->size; ++i) EXPECT_EQ(out[k++], static_cast<float>(c->offset + i));
  }
  EXPECT_THROW(l.indices({"lidar"}), ConfigError);
  const auto back = ObservationLayout::fromComponents(l.components());
  EXPECT_EQ(back.difference(l), "");
}

// ":own" keeps the entries of a policy's own joints (and, for link components, the links those
// joints move plus the object), checked against the robot model's own joint and link order.
TEST(ObservationLayout, OwnSelectionKeepsThePolicysJointsAndLinks) {
  const auto& r = robot("full72");
  const auto l = ObservationLayout::build(r, 0);
  const std::vector<std::string> arm = {"r_shoulder_x", "r_shoulder_y", "r_shoulder_z", "r_elbow",
                                        "r_wrist_x", "r_wrist_y", "r_wrist_z"};
  const auto q = l.indices({"q_joints:own"}, arm);
  ASSERT_EQ(q.size(), arm.size());
  const int q0 = l.find("q_joints")->offset;
  for (std::size_t k = 0; k < arm.size(); ++k) {
    EXPECT_EQ(r.joints()[r.movingJoints()[q[k] - q0]].name, arm[k]) << k;  // in the model's joint order
  }
  const auto a = l.indices({"a_proc:own"}, arm);
  ASSERT_EQ(a.size(), arm.size());
  for (int i : a) {
    const std::string& name = r.joints()[r.actuatedJoints()[i - l.find("a_proc")->offset]].name;
    EXPECT_NE(std::find(arm.begin(), arm.end(), name), arm.end()) << name;
  }
  // o_links: 3 values per link moved by an arm joint (7 links, the palm among them) and the object.
  const auto o = l.indices({"o_links:own"}, arm);
  ASSERT_EQ(o.size(), 3u * (arm.size() + 1));
  const int o0 = l.find("o_links")->offset;
  bool palm = false;
  for (std::size_t k = 0; k < o.size(); k += 3) {
    const int link = (o[k] - o0) / 3;
    EXPECT_EQ(o[k + 1], o[k] + 1);
    EXPECT_EQ(o[k + 2], o[k] + 2);
    if (link == static_cast<int>(r.links().size())) continue;  // the object entry
    ASSERT_LT(link, static_cast<int>(r.links().size()));
    const std::string& parent = r.joints()[r.links()[link].parent_joint].name;
    EXPECT_NE(std::find(arm.begin(), arm.end(), parent), arm.end()) << r.links()[link].name;
    palm = palm || r.links()[link].name == "r_palm";
  }
  EXPECT_TRUE(palm);
  EXPECT_EQ((o.back() - o0) / 3, static_cast<int>(r.links().size()));  // the object comes last
  // Mixed with whole components, in the given order.
  const auto mix = l.indices({"z_root", "q_joints:own"}, arm);
  ASSERT_EQ(mix.size(), 1 + arm.size());
  EXPECT_EQ(mix[0], l.find("z_root")->offset);
  // Errors: a selection other than own, own on a scalar component, own without joints, no match.
  EXPECT_THROW(l.indices({"q_joints:left"}, arm), ConfigError);
  EXPECT_THROW(l.indices({"z_root:own"}, arm), ConfigError);
  EXPECT_THROW(l.indices({"q_joints:own"}), ConfigError);
  EXPECT_THROW(l.indices({"q_joints:own"}, {"no_such_joint"}), ConfigError);
}

TEST(ObservationLayout, OwnSelectionOfFingerForcesKeepsTheOwnHand) {
  const auto& r = robot("full72");
  const auto l = ObservationLayout::build(r, 0);
  std::vector<std::string> right;
  for (int j : r.group(model::JointGroup::RightFingers)) right.push_back(r.joints()[j].name);
  ASSERT_EQ(right.size(), 20u);
  const auto f = l.indices({"f_fingers:own"}, right);
  ASSERT_EQ(f.size(), 3u * 20);  // the force of each of the right hand's 20 segments
  const int f0 = l.find("f_fingers")->offset;
  for (std::size_t k = 0; k < f.size(); k += 3) {
    const int seg = (f[k] - f0) / 3;
    ASSERT_LT(seg, static_cast<int>(r.fingerSegments().size()));
    EXPECT_EQ(r.fingerSegments()[seg].side, model::Side::Right) << seg;
    EXPECT_EQ(f[k + 2], f[k] + 2);
  }
  // An arm policy owns no finger segment: a clear error, not an empty component.
  EXPECT_THROW(l.indices({"f_fingers:own"}, {"r_elbow"}), ConfigError);
}

TEST(Decoupling, IndividualScheduleValues) {
  const auto cfg = DecouplingConfig::fromYaml(loadYamlFile(kRoot + "/config/decoupling.yaml"), "decoupling");
  const FingerDecoupling d(robot("full72"), cfg);
  EXPECT_EQ(d.endStep(), 2800);
  EXPECT_DOUBLE_EQ(d.lambda(0, 799), 0.0);
  EXPECT_DOUBLE_EQ(d.lambda(0, 850), 0.5);   // inside joint 0's window [800, 900]: linear
  EXPECT_DOUBLE_EQ(d.lambda(3, 1125), 0.25);  // joint 3: [1100, 1200]
  EXPECT_DOUBLE_EQ(d.lambda(19, 2800), 1.0);
  // Actions: every finger joint of the left hand a different value, the body 0.9.
  const int na = 72;
  std::vector<float> a(na, 0.9f);
  const auto& m = robot("full72");
  std::vector<int> left;
  for (int s = 0; s < na; ++s) {
    if (m.joints()[m.actuatedJoints()[s]].group == model::JointGroup::LeftFingers) left.push_back(s);
  }
  ASSERT_EQ(left.size(), 20u);
  double mean = 0;
  for (std::size_t i = 0; i < left.size(); ++i) {
    a[left[i]] = 0.05f * static_cast<float>(i);
    mean += a[left[i]];
  }
  mean /= 20;
  // t < 800: every left finger joint gets the mean; body untouched.
  std::vector<float> b = a;
  d.apply(b.data(), 100);
  for (int s : left) EXPECT_NEAR(b[s], mean, 1e-6);
  EXPECT_FLOAT_EQ(b[0], 0.9f);
  // After 2800: independent.
  b = a;
  d.apply(b.data(), 2900);
  for (int s : left) EXPECT_FLOAT_EQ(b[s], a[s]);
  // Group schedule: 4 windows of 500 steps from 800.
  DecouplingConfig g = cfg;
  g.schedule = DecouplingSchedule::Group;
  const FingerDecoupling dg(robot("full72"), g);
  EXPECT_EQ(dg.endStep(), 2800);
  EXPECT_DOUBLE_EQ(dg.lambda(0, 1050), 0.5);
  EXPECT_DOUBLE_EQ(dg.lambda(7, 1550), 0.5);   // a base flexion joint: [1300, 1800]
  g.schedule = DecouplingSchedule::None;
  EXPECT_DOUBLE_EQ(FingerDecoupling(robot("full72"), g).lambda(5, 0), 1.0);
}

TEST(Ownership, ConflictCheckOnOverlappingClaims) {
  const auto c = composition();
  std::vector<bool> active = {true, true, false};  // grasp_all + grasp_fingers share the fingers
  const Conflicts x = findConflicts(c.policies, active, 72);
  EXPECT_EQ(x.shared.size(), 40u);
  EXPECT_TRUE(x.unowned.empty());
  const Conflicts y = findConflicts(c.policies, {false, true, false}, 72);
  EXPECT_EQ(y.unowned.size(), 32u);
  EXPECT_TRUE(findConflicts(c.policies, {false, true, true}, 72).empty());
}

TEST(Ownership, StrictRefusesWholeBestEffortAppliesTheValidPart) {
  const auto c = composition();
  const std::vector<bool> active = {true, false, false};
  SwitchRequest bad{{"grasp_fingers", "standup_body", "dance"}, {"grasp_all"}, Strictness::Strict};
  const SwitchPlan strict = planSwitch(c.policies, active, bad, 72);
  EXPECT_FALSE(strict.ok);
  EXPECT_EQ(strict.active_after, active);
  EXPECT_NE(strict.message.find("dance"), std::string::npos);
  bad.strictness = Strictness::BestEffort;
  const SwitchPlan best = planSwitch(c.policies, active, bad, 72);
  EXPECT_TRUE(best.ok);
  EXPECT_EQ(best.active_after, (std::vector<bool>{false, true, true}));
  // A start that would share joints with a policy that keeps running is dropped by BEST_EFFORT.
  SwitchRequest overlap{{"grasp_fingers"}, {}, Strictness::BestEffort};
  const SwitchPlan o = planSwitch(c.policies, active, overlap, 72);
  EXPECT_FALSE(o.ok);
  EXPECT_EQ(o.active_after, active);
}

// A switch over every env: STRICT is all or nothing (one env's refusal changes none), BEST_EFFORT
// applies the envs whose plan holds and says how many; an env below -1, one out of range and an
// empty request are refused; a BEST_EFFORT that applies nothing is not ok.
TEST(Composer, StrictOverEveryEnvIsAllOrNothing) {
  Composer comp(composition(), 4, 72);
  const int grasp_all = comp.policyIndex("grasp_all"), standup = comp.policyIndex("standup_body");
  const SwitchRequest to_standup{{"grasp_fingers", "standup_body"}, {"grasp_all"}, Strictness::Strict};
  ASSERT_TRUE(comp.requestSwitch(0, to_standup).ok);
  comp.boundary(1, {0, 0, 0, 0}, nullptr);
  ASSERT_EQ(comp.owners(0)[0], standup);
  // Env 0 already runs standup_body: STRICT for every env is refused and changes no env.
  const SwitchPlan strict = comp.requestSwitch(-1, to_standup);
  EXPECT_FALSE(strict.ok);
  EXPECT_NE(strict.message.find("env 0"), std::string::npos) << strict.message;
  EXPECT_NE(strict.message.find("no env changed"), std::string::npos) << strict.message;
  comp.boundary(2, {0, 0, 0, 0}, nullptr);
  for (int e = 1; e < 4; ++e) EXPECT_EQ(comp.owners(e)[0], grasp_all) << "env " << e << " switched by a refused STRICT request";
  // BEST_EFFORT: envs 1-3 switch, env 0 is named.
  SwitchRequest best = to_standup;
  best.strictness = Strictness::BestEffort;
  const SwitchPlan part = comp.requestSwitch(-1, best);
  EXPECT_TRUE(part.ok) << part.message;
  EXPECT_NE(part.message.find("3 of 4 envs"), std::string::npos) << part.message;
  comp.boundary(3, {0, 0, 0, 0}, nullptr);
  for (int e = 0; e < 4; ++e) EXPECT_EQ(comp.owners(e)[0], standup) << "env " << e;
  // Nothing left to apply: not ok, and it says so.
  const SwitchPlan none = comp.requestSwitch(-1, best);
  EXPECT_FALSE(none.ok);
  EXPECT_NE(none.message.find("no env changed"), std::string::npos) << none.message;
  const SwitchPlan one = comp.requestSwitch(2, best);
  EXPECT_FALSE(one.ok);
  EXPECT_NE(one.message.find("applied nothing"), std::string::npos) << one.message;
  EXPECT_FALSE(comp.requestSwitch(-7, to_standup).ok);
  EXPECT_FALSE(comp.requestSwitch(4, to_standup).ok);
  const SwitchPlan empty = comp.requestSwitch(-1, {{}, {}, Strictness::Strict});
  EXPECT_FALSE(empty.ok);
  EXPECT_NE(empty.message.find("empty"), std::string::npos) << empty.message;
}

TEST(Composer, RuleSwitchesExactlyOncePerEnvWhenItPasses) {
  Composer comp(composition(), 3, 72);
  const int grasp_all = comp.policyIndex("grasp_all"), fingers = comp.policyIndex("grasp_fingers"),
            body = comp.policyIndex("standup_body");
  std::vector<SwitchEvent> all;
  for (std::uint64_t step = 1; step <= 200; ++step) {
    // Env 1's contact-fraction milestone passes from step 60 on; envs 0 and 2 stay below.
    std::vector<float> v = {0.1f, step >= 60 ? 0.5f : 0.0f, 0.19f};
    const auto ev = comp.boundary(step, v, nullptr);
    all.insert(all.end(), ev.begin(), ev.end());
  }
  ASSERT_EQ(all.size(), 1u);
  const auto& e = all[0];
  EXPECT_EQ(e.env, 1);
  EXPECT_EQ(e.step, 64u);  // 5 consecutive passing steps (hysteresis) after min_dwell 50
  EXPECT_EQ(e.trigger, "grasp_to_standup");
  EXPECT_EQ(e.joints.size(), 72u);
  for (int j = 0; j < 72; ++j) EXPECT_EQ(comp.owners(0)[j], grasp_all);
  for (int j = 0; j < 32; ++j) EXPECT_EQ(comp.owners(1)[j], body);
  for (int j = 32; j < 72; ++j) EXPECT_EQ(comp.owners(1)[j], fingers);
  // A new episode gives env 1 back to grasp_all.
  std::vector<std::uint8_t> start = {0, 1, 0};
  const auto ev = comp.boundary(201, {0, 0, 0}, start.data());
  ASSERT_EQ(ev.size(), 1u);
  EXPECT_EQ(comp.owners(1)[0], grasp_all);
}

// Drop recovery (a rule with `below: true`): after env 1 switched to the stand-up set, its grasp
// milestone below the threshold for 10 steps hands every joint back to the grasp policy; env 0,
// which never switched, is never touched by the drop rule (its stop set is not running there).
TEST(Composer, ADropRuleHandsTheJointsBackWhenTheGraspIsLost) {
  const auto cfg = CompositionConfig::fromYaml(YAML::Load(R"(
policies:
  grasp_all:     {claims: [all]}
  grasp_fingers: {claims: [fingers]}
  standup_body:  {claims: [body]}
initial: [grasp_all]
blend_steps: 0
rules:
  - {name: to_standup, milestone: m, threshold: 0.2, hold_steps: 2, min_dwell: 5,
     stop: [grasp_all], start: [grasp_fingers, standup_body]}
  - {name: object_lost, milestone: m, threshold: 0.2, below: true, hold_steps: 10,
     stop: [grasp_fingers, standup_body], start: [grasp_all]}
)"), robot("full72"), "drop");
  ASSERT_EQ(cfg.rules.size(), 2u);
  EXPECT_FALSE(cfg.rules[0].below);
  EXPECT_TRUE(cfg.rules[1].below);
  Composer comp(cfg, 2, 72);
  const int grasp_all = comp.policyIndex("grasp_all"), body = comp.policyIndex("standup_body");
  std::vector<SwitchEvent> all;
  for (std::uint64_t step = 1; step <= 60; ++step) {
    const float env1 = step >= 10 && step < 20 ? 0.5f : 0.0f;  // passes for steps 10-19, then lost
    const auto ev = comp.boundary(step, {0.f, 0.f, env1, env1}, nullptr);  // env-major: 2 rules per env
    all.insert(all.end(), ev.begin(), ev.end());
    if (step == 25) EXPECT_EQ(comp.owners(1)[0], body) << "still standing up 6 steps after the loss";
  }
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[0].env, 1);
  EXPECT_EQ(all[0].trigger, "to_standup");
  EXPECT_EQ(all[0].step, 11u);
  EXPECT_EQ(all[1].env, 1);
  EXPECT_EQ(all[1].trigger, "object_lost");
  EXPECT_EQ(all[1].step, 29u);  // below from step 20: the 10th consecutive step
  for (int j = 0; j < 72; ++j) {
    EXPECT_EQ(comp.owners(1)[j], grasp_all);
    EXPECT_EQ(comp.owners(0)[j], grasp_all);
  }
}

TEST(Composer, MergeTakesEachJointFromItsOwnerAndHoldsSilentOwners) {
  Composer comp(composition(), 2, 72);
  std::vector<double> tau(72, 10.0);
  std::vector<float> qd(2 * 72, 1.0f), effort(2 * 72);
  // Switch env 0 by service: body to standup_body, fingers to grasp_fingers.
  const SwitchPlan p = comp.requestSwitch(0, {{"grasp_fingers", "standup_body"}, {"grasp_all"}, Strictness::Strict});
  ASSERT_TRUE(p.ok) << p.message;
  EXPECT_EQ(comp.owners(0)[0], comp.policyIndex("grasp_all"));  // not before the boundary
  comp.boundary(1, {0, 0}, nullptr);
  EXPECT_EQ(comp.owners(0)[0], comp.policyIndex("standup_body"));
  std::vector<float> all(2 * 72, 0.5f), fingers(2 * 40, -0.5f), body(2 * 32, 0.25f);
  for (std::uint64_t step = 1; step <= 30; ++step) {
    comp.setActions(comp.policyIndex("grasp_all"), step, all.data(), all.size());
    comp.setActions(comp.policyIndex("grasp_fingers"), step, fingers.data(), fingers.size());
    comp.setActions(comp.policyIndex("standup_body"), step, body.data(), body.size());
    comp.merge(step, qd.data(), tau, nullptr, nullptr, effort.data());
  }
  // After the blend: env 0 body from standup (0.25 x 10), fingers from grasp_fingers; env 1 all 5.
  EXPECT_FLOAT_EQ(effort[0], 2.5f);
  EXPECT_FLOAT_EQ(effort[40], -5.0f);
  EXPECT_FLOAT_EQ(effort[72 + 3], 5.0f);
  // The stand-up policy goes silent: after watchdog_steps its joints hold with damping.
  for (std::uint64_t step = 31; step <= 60; ++step) {
    comp.setActions(comp.policyIndex("grasp_all"), step, all.data(), all.size());
    comp.setActions(comp.policyIndex("grasp_fingers"), step, fingers.data(), fingers.size());
    comp.merge(step, qd.data(), tau, nullptr, nullptr, effort.data());
    if (step == 31 + 3) {  // late, within watchdog_steps: its previous action (of step 30) is merged
      EXPECT_FALSE(comp.silent()[comp.policyIndex("standup_body")]);
      EXPECT_EQ(comp.actionSteps()[comp.policyIndex("standup_body")], 30u);
      EXPECT_FLOAT_EQ(effort[0], 2.5f);
    }
  }
  EXPECT_TRUE(comp.silent()[comp.policyIndex("standup_body")]);
  EXPECT_FALSE(comp.silent()[comp.policyIndex("grasp_all")]);
  EXPECT_EQ(comp.actionSteps()[comp.policyIndex("standup_body")], 30u);  // what BatchCommand.action_step reports
  EXPECT_EQ(comp.actionSteps()[comp.policyIndex("grasp_all")], 60u);
  EXPECT_FLOAT_EQ(effort[0], static_cast<float>(-2.0 * 10.0 / 100.0 * 1.0));  // -hold_damping tau/100 qd
  EXPECT_FLOAT_EQ(effort[40], -5.0f);
  EXPECT_GT(comp.heldJointSteps(), 0u);
}

TEST(Composer, SwitchStartsFromThePreviousCommand) {
  Composer comp(composition(), 1, 72);
  std::vector<double> tau(72, 10.0);
  std::vector<float> qd(72, 0.f), effort(72), all(72, 1.0f), fingers(40, -1.0f), body(32, -1.0f);
  comp.setActions(0, 1, all.data(), all.size());
  comp.merge(1, qd.data(), tau, nullptr, nullptr, effort.data());
  EXPECT_FLOAT_EQ(effort[0], 10.f);
  comp.requestSwitch(0, {{"grasp_fingers", "standup_body"}, {"grasp_all"}, Strictness::Strict});
  comp.boundary(2, {0}, nullptr);
  comp.setActions(comp.policyIndex("standup_body"), 2, body.data(), body.size());
  comp.setActions(comp.policyIndex("grasp_fingers"), 2, fingers.data(), fingers.size());
  comp.merge(2, qd.data(), tau, nullptr, nullptr, effort.data());
  // First command after the switch: close to the previous 10 N m, not the new owner's -10.
  EXPECT_GT(effort[0], 5.f);
}

TEST(Composer, PdOwnersSendTargetsAndTorqueOwnersTorques) {
  // The body in pd_target mode, the fingers in torque mode: one command carries both.
  const model::RobotModel& r = robot("full72");
  const auto cfg = CompositionConfig::fromYaml(YAML::Load(R"(
policies:
  body_pd: {claims: [body], action_mode: pd_target}
  hands:   {claims: [fingers]}
  range:   {claims: [body], action_mode: pd_range}
initial: [body_pd, hands]
blend_steps: 3
)"), r, "pd");
  ASSERT_EQ(cfg.pd.size(), 72u);
  EXPECT_EQ(cfg.policies[0].mode, ActionMode::PdTarget);
  EXPECT_EQ(cfg.policies[1].mode, ActionMode::Torque);
  EXPECT_EQ(cfg.policies[2].mode, ActionMode::PdRange);
  const JointPd& g = cfg.pd[0];
  const double tau0 = r.joints()[r.actuatedJoints()[0]].effort;
  EXPECT_DOUBLE_EQ(g.kp, 5.0 * tau0);  // config/robots/humanoid.yaml pd: kp_per_effort 5, kd_per_effort 0.2
  EXPECT_DOUBLE_EQ(g.kd, 0.2 * tau0);
  EXPECT_DOUBLE_EQ(g.scale, 0.5);
  Composer comp(cfg, 1, 72);
  ASSERT_TRUE(comp.hasPdPolicy());
  std::vector<double> tau(72);
  for (int s = 0; s < 72; ++s) tau[s] = r.joints()[r.actuatedJoints()[s]].effort;
  std::vector<float> q(72, 0.1f), qd(72, 0.2f), effort(72), target(72, -9.f), body(32, 0.3f), fingers(40, -0.5f);
  std::vector<std::uint8_t> mask(72, 7);
  comp.setActions(0, 1, body.data(), body.size());
  comp.setActions(1, 1, fingers.data(), fingers.size());
  comp.merge(1, q.data(), qd.data(), tau, nullptr, nullptr, effort.data(), target.data(), mask.data());
  for (int s = 0; s < 32; ++s) {
    const JointPd& p = cfg.pd[s];
    const double t = 0.1 + p.scale * 0.3;  // q + scale a
    EXPECT_EQ(mask[s], 1);
    EXPECT_NEAR(target[s], t, 1e-6);
    EXPECT_NEAR(effort[s], std::clamp(p.kp * (t - 0.1) - p.kd * 0.2, -tau[s], tau[s]), 1e-4);
  }
  for (int s = 32; s < 72; ++s) {
    EXPECT_EQ(mask[s], 0);
    EXPECT_FLOAT_EQ(target[s], 0.f);
    EXPECT_FLOAT_EQ(effort[s], static_cast<float>(-0.5 * tau[s]));
  }
  // pd_range: a = 1 is the joint's upper limit, -1 its lower, 0 the middle of its range.
  EXPECT_DOUBLE_EQ(Composer::pdTarget(ActionMode::PdRange, g, 5.0, 1.0), g.upper);
  EXPECT_DOUBLE_EQ(Composer::pdTarget(ActionMode::PdRange, g, 5.0, -1.0), g.lower);
  EXPECT_DOUBLE_EQ(Composer::pdTarget(ActionMode::PdRange, g, 5.0, 0.0), 0.5 * (g.lower + g.upper));
  // pd_pose: a = 0 is the neutral (standing) angle, +-1 the limits, linear on each side of it; a knee
  // whose lower limit is its neutral angle stays straight for every a <= 0.
  for (int s = 0; s < 32; ++s) {
    const JointPd& p = cfg.pd[s];
    const double n = std::clamp(0.0, p.lower, p.upper);
    EXPECT_DOUBLE_EQ(Composer::pdTarget(ActionMode::PdPose, p, 5.0, 0.0), n) << s;
    EXPECT_NEAR(Composer::pdTarget(ActionMode::PdPose, p, 5.0, 1.0), p.upper, 1e-12) << s;
    EXPECT_NEAR(Composer::pdTarget(ActionMode::PdPose, p, 5.0, -1.0), p.lower, 1e-12) << s;
    EXPECT_NEAR(Composer::pdTarget(ActionMode::PdPose, p, 5.0, 0.5), n + 0.5 * (p.upper - n), 1e-12) << s;
    EXPECT_NEAR(Composer::pdTarget(ActionMode::PdPose, p, 5.0, -0.25), n - 0.25 * (n - p.lower), 1e-12) << s;
  }
  const int knee = [&] {
    for (int s = 0; s < 32; ++s) if (r.joints()[r.actuatedJoints()[s]].name == "l_knee") return s;
    return -1;
  }();
  ASSERT_GE(knee, 0);
  EXPECT_DOUBLE_EQ(Composer::pdTarget(ActionMode::PdPose, cfg.pd[knee], 1.0, -0.7), 0.0);
  EXPECT_DOUBLE_EQ(Composer::pdTarget(ActionMode::PdPose, cfg.pd[knee], 1.0, 0.5), 0.5 * cfg.pd[knee].upper);
  // A switch to the pd_range owner blends in torque for blend_steps steps (mask 0), then sends targets.
  ASSERT_TRUE(comp.requestSwitch(0, {{"range"}, {"body_pd"}, Strictness::Strict}).ok);
  comp.boundary(2, {}, nullptr);
  for (std::uint64_t step = 2; step <= 5; ++step) {
    comp.setActions(2, step, body.data(), body.size());
    comp.setActions(1, step, fingers.data(), fingers.size());
    comp.merge(step, q.data(), qd.data(), tau, nullptr, nullptr, effort.data(), target.data(), mask.data());
    EXPECT_EQ(mask[0], step <= 4 ? 0 : 1) << "step " << step;
  }
  EXPECT_NEAR(target[0], 0.5 * (g.lower + g.upper) + 0.3 * 0.5 * (g.upper - g.lower), 1e-6);
  // Without the PD outputs a composition with a PD policy cannot merge.
  EXPECT_THROW(comp.merge(6, qd.data(), tau, nullptr, nullptr, effort.data()), std::logic_error);
}

TEST(Composition, AnUnknownActionModeIsRefused) {
  try {
    CompositionConfig::fromYaml(YAML::Load("{policies: {a: {claims: [all], action_mode: position}}, initial: [a]}"),
                                robot("full72"), "bad");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("use torque, pd_target, pd_range or pd_pose"), std::string::npos) << e.what();
  }
}

TEST(Composition, InvalidConfigNamesTheProblem) {
  YAML::Node n = loadYamlFile(kRoot + "/config/composition.yaml");
  YAML::Node bad = YAML::Clone(n);
  bad["initial"] = std::vector<std::string>{"grasp_all", "grasp_fingers"};
  EXPECT_THROW(CompositionConfig::fromYaml(bad, robot("full72"), "c"), ConfigError);
  bad = YAML::Clone(n);
  bad["policies"]["grasp_all"]["claims"] = std::vector<std::string>{"tentacles"};
  EXPECT_THROW(CompositionConfig::fromYaml(bad, robot("full72"), "c"), ConfigError);
  bad = YAML::Clone(n);
  bad["rules"][0]["start"] = std::vector<std::string>{"fly"};
  EXPECT_THROW(CompositionConfig::fromYaml(bad, robot("full72"), "c"), ConfigError);
}

TEST(ObservationBuilder, FillsComponentsFromTheBatchArrays) {
  const auto& m = robot("full72");
  const auto layout = ObservationLayout::build(m, 44);
  const ObservationBuilder b(m, layout, 0.005, 3000);
  const int n = 2, L = 73, J = 72, A = 72;
  std::vector<float> lp(n * L * 7, 0.f), lt(n * L * 6, 0.f), q(n * J), qd(n * J, 0.f), ef(n * J, 0.f),
      ff(n * 40 * 3, 0.f), ft(n * 24), op(n * 7, 0.f), ot(n * 6, 0.f), rep(n * 88), pa(n * A, 0.25f), pt(n * A, 1.5f);
  for (int e = 0; e < n; ++e) {
    lp[e * L * 7 + 0] = 1.0f + e;  // root at (1 + e, 2, 0.3)
    lp[e * L * 7 + 1] = 2.0f;
    lp[e * L * 7 + 2] = 0.3f;
    op[e * 7 + 0] = 1.5f + e;
    op[e * 7 + 1] = 2.0f;
  }
  for (std::size_t i = 0; i < q.size(); ++i) q[i] = 0.001f * i;
  for (std::size_t i = 0; i < ft.size(); ++i) ft[i] = static_cast<float>(i);
  for (std::size_t i = 0; i < rep.size(); ++i) rep[i] = -static_cast<float>(i);
  std::vector<std::uint32_t> steps = {0, 1500};
  ObservationInputs in;
  in.num_envs = n;
  in.link_pose = lp.data();
  in.link_twist = lt.data();
  in.joint_position = q.data();
  in.joint_velocity = qd.data();
  in.joint_effort = ef.data();
  in.finger_force = ff.data();
  in.ft_sensor = ft.data();
  in.object_pose = op.data();
  in.object_twist = ot.data();
  in.episode_step = steps.data();
  in.representation = rep.data();
  in.prev_action = pa.data();
  in.prev_torque = pt.data();
  in.strength = 1.25f;
  std::vector<float> out(n * layout.size());
  b.build(in, out.data());
  const float* o1 = out.data() + layout.size();
  EXPECT_FLOAT_EQ(o1[layout.find("z_root")->offset], 0.3f);
  // Object position relative to the root's ground projection: (0.5, 0, 0).
  const int obj = layout.find("o_links")->offset + 3 * L;
  EXPECT_FLOAT_EQ(o1[obj], 0.5f);
  EXPECT_FLOAT_EQ(o1[obj + 1], 0.0f);
  EXPECT_FLOAT_EQ(o1[layout.find("q_joints")->offset + 5], q[J + 5]);
  EXPECT_FLOAT_EQ(o1[layout.find("tau_upper_arm")->offset], ft[24 + 12]);
  EXPECT_FLOAT_EQ(o1[layout.find("chwsc")->offset + 3], rep[88 + 3]);
  EXPECT_FLOAT_EQ(o1[layout.find("a_proc_tau")->offset], 1.5f);
  EXPECT_FLOAT_EQ(o1[layout.find("progress")->offset], 0.5f);
  ASSERT_NE(layout.find("strength"), nullptr);
  EXPECT_EQ(layout.find("strength")->offset, layout.size() - 1) << "added last: earlier components keep their offsets";
  EXPECT_FLOAT_EQ(o1[layout.find("strength")->offset], 1.25f);
  // CPG at t = 7.5 s: sin(0.5 pi 7.5 f), f_0 = 0.25 Hz.
  EXPECT_NEAR(o1[layout.find("cpg")->offset], std::sin(0.5 * M_PI * 7.5 * 0.25), 1e-6);
  EXPECT_FLOAT_EQ(out[layout.find("cpg")->offset], 0.0f);  // env 0 at t = 0
}

TEST(Composition, OthersClaimsEveryJointNoOtherPolicyClaims) {
  for (const char* file : {"train_right_arm", "train_right_hand", "train_grasp_all", "train_standup"}) {
    const auto c = CompositionConfig::fromYaml(loadYamlFile(kRoot + "/config/compositions/" + file + ".yaml"),
                                               robot("full72"), file);
    ASSERT_EQ(c.policies.size(), 2u) << file;
    const auto& trained = c.policies[0].joints;
    const auto& rest = c.policies[1].joints;
    EXPECT_EQ(c.policies[1].name, "rest");
    EXPECT_EQ(trained.size() + rest.size(), 72u) << file << ": every joint has exactly one owner";
    for (int s : rest) EXPECT_EQ(std::count(trained.begin(), trained.end(), s), 0) << file;
    EXPECT_TRUE(findConflicts(c.policies, {true, true}, 72).empty()) << file;
  }
  const auto arm = CompositionConfig::fromYaml(loadYamlFile(kRoot + "/config/compositions/train_right_arm.yaml"),
                                               robot("full72"), "arm");
  EXPECT_EQ(arm.policies[0].joints.size(), 7u);
  // "-NAME" takes a group or joint out: the composed run's grasp_rest owns what grasp_hand does not.
  const auto comp = CompositionConfig::fromYaml(loadYamlFile(kRoot + "/config/compositions/composed_trained.yaml"),
                                                robot("full72"), "composed_trained");
  ASSERT_EQ(comp.policies.size(), 5u);
  EXPECT_EQ(comp.policies[0].joints.size(), 27u);
  EXPECT_EQ(comp.policies[1].joints.size(), 45u);
  for (int s : comp.policies[1].joints) EXPECT_EQ(std::count(comp.policies[0].joints.begin(), comp.policies[0].joints.end(), s), 0);
  EXPECT_TRUE(findConflicts(comp.policies, {true, true, false, false, false}, 72).empty());
  EXPECT_TRUE(findConflicts(comp.policies, {false, false, true, true, true}, 72).empty());
  EXPECT_THROW(CompositionConfig::fromYaml(YAML::Load("{policies: {a: {claims: [all, -nope]}}, initial: [a]}"),
                                           robot("full72"), "c"),
               ConfigError);
  YAML::Node two = YAML::Load("{policies: {a: {claims: [others]}, b: {claims: [others]}}, initial: [a]}");
  EXPECT_THROW(CompositionConfig::fromYaml(two, robot("full72"), "c"), ConfigError);
}

// The rest pose (config/policies/pose.yaml, finger targets) serves every variant: on full72 the
// finger joints get their targets, on nofingers32 (no finger joints) the pose policy of the body
// is built all the same; a name that is a joint of no variant is refused on both.
TEST(PosePolicy, FingerTargetsAreSkippedOnAVariantWithoutFingersAndMisspeltJointsRefused) {
  const YAML::Node pose = loadYamlFile(kRoot + "/config/policies/pose.yaml");
  auto slotOf = [](const model::RobotModel& r, const std::string& name) {
    const auto& act = r.actuatedJoints();
    for (std::size_t s = 0; s < act.size(); ++s) {
      if (r.joints()[act[s]].name == name) return static_cast<int>(s);
    }
    return -1;
  };
  const auto& full = robot("full72");
  const int finger = slotOf(full, "r_index_mcp_flex"), knee = slotOf(full, "l_knee");
  ASSERT_GE(finger, 0);
  ASSERT_GE(knee, 0);
  const PosePolicy f = PosePolicy::fromYaml(full, {knee, finger}, pose, "pose");
  // At q = 0 the action is kp x target: 0 for the knee, kp x 0.8 (clamped to 1) for the finger.
  const int nj = static_cast<int>(full.movingJoints().size());
  std::vector<float> q(nj, 0.f), qd(nj, 0.f), out(2, 0.f);
  f.compute(1, nj, q.data(), qd.data(), out.data());
  EXPECT_FLOAT_EQ(out[0], 0.f);
  EXPECT_NEAR(out[1], std::min(1.0, pose["kp"].as<double>() * 0.8), 1e-6);
  const auto& nof = robot("nofingers32");
  EXPECT_EQ(slotOf(nof, "r_index_mcp_flex"), -1);
  const PosePolicy n = PosePolicy::fromYaml(nof, {slotOf(nof, "l_knee")}, pose, "pose");
  EXPECT_EQ(n.slots().size(), 1u);
  YAML::Node typo = YAML::Clone(pose);
  typo["targets"]["r_index_mpc_flex"] = 0.5;
  EXPECT_THROW(PosePolicy::fromYaml(full, {knee}, typo, "pose"), ConfigError);
  EXPECT_THROW(PosePolicy::fromYaml(nof, {slotOf(nof, "l_knee")}, typo, "pose"), ConfigError);
}
