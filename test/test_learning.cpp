// gtest (no master): the policy network and checkpoints.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "humanoid_skills/common/errors.h"
#include "humanoid_skills/learning/checkpoint.h"
#include "humanoid_skills/learning/checkpoint_policy.h"

using namespace humanoid_skills;
using namespace humanoid_skills::learning;

namespace {
control::ObservationLayout layoutOf(int rep) {
  std::vector<control::Component> c = {{"z_root", 0, 1}, {"chwsc", 1, rep}, {"q_joints", 1 + rep, 4}};
  return control::ObservationLayout::fromComponents(c);
}
/// The network's clipped mean action on z_root and q_joints taken by hand from `unified`
/// (envs x layoutOf(rep).size()): the plain reference of CheckpointPolicy's index selection.
torch::Tensor referenceActions(ActorCritic& m, const std::vector<float>& unified, int envs, int rep) {
  const int stride = 1 + rep + 4;
  auto obs = torch::empty({envs, 5});
  for (int e = 0; e < envs; ++e) {
    const float* u = unified.data() + e * stride;
    obs[e][0] = u[0];
    for (int k = 0; k < 4; ++k) obs[e][1 + k] = u[1 + rep + k];
  }
  torch::NoGradGuard ng;
  return torch::clamp(m->actionMean(obs), -1.0, 1.0);
}
}  // namespace

TEST(PolicyNetwork, ShapesAndNormalizer) {
  torch::manual_seed(1);
  PolicyConfig c{10, 3, {32, 16}, -0.5};
  ActorCritic m(c);
  const auto obs = torch::randn({8, 10});
  EXPECT_EQ(m->actionMean(obs).sizes(), (std::vector<int64_t>{8, 3}));
  EXPECT_EQ(m->value(obs).sizes(), (std::vector<int64_t>{8}));
  EXPECT_NEAR(m->log_std[0].item<double>(), -0.5, 1e-12);
  m->normalizer->update(obs * 3 + 2);
  EXPECT_NEAR(m->normalizer->mean.mean().item<double>(), (obs * 3 + 2).mean().item<double>(), 1e-3);
}

// Removes `line` from the file at `path` (a sidecar written before a key existed); false, with the
// file's text in the failure message, when the line is not there.
::testing::AssertionResult dropLine(const std::string& path, const std::string& line) {
  std::string text;
  {
    std::ifstream f(path);
    text.assign(std::istreambuf_iterator<char>(f), {});
  }
  const auto at = text.find(line);
  if (at == std::string::npos) return ::testing::AssertionFailure() << "'" << line << "' not in " << path << ":\n" << text;
  text.erase(at, line.size());
  std::ofstream(path) << text;
  return ::testing::AssertionSuccess();
}

// The action mode is in the sidecar (sidecars without one read as torque), and a checkpoint refuses
// to be run in the other mode.
TEST(Checkpoint, TheActionModeTravelsInTheSidecarAndAnotherModeIsRefused) {
  const auto layout = layoutOf(88);
  PolicyConfig c{layout.size(), 2, {8}, 0.0};
  ActorCritic m(c);
  const std::string dir = (std::filesystem::temp_directory_path() / "hs_test_ckpt_mode").string();
  std::filesystem::remove_all(dir);
  CheckpointMeta meta{layout, {"z_root", "q_joints"}, {"j0", "j1"}, c, "unit_test", 7, 3, "pd_target"};
  saveCheckpoint(dir + "/pd.pt", m, meta);
  const CheckpointMeta back = readCheckpointMeta(dir + "/pd.pt");
  EXPECT_EQ(back.action_mode, "pd_target");
  EXPECT_NO_THROW(checkActionMode(back, dir + "/pd.pt", "pd_target", "test"));
  try {
    checkActionMode(back, dir + "/pd.pt", "torque", "composition 'x'");
    FAIL() << "a pd_target checkpoint ran as torque";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("trained with action_mode pd_target, but composition 'x' runs it as torque"),
              std::string::npos) << e.what();
  }
  meta.action_mode = "torque";
  saveCheckpoint(dir + "/t.pt", m, meta);
  // An older sidecar without the key: torque.
  ASSERT_TRUE(dropLine(dir + "/t.pt.yaml", "action_mode: torque\n"));
  EXPECT_EQ(readCheckpointMeta(dir + "/t.pt").action_mode, "torque");
  EXPECT_THROW(checkActionMode(readCheckpointMeta(dir + "/t.pt"), dir + "/t.pt", "pd_range", "test"), CheckpointError);
}

// The control step travels in the sidecar (older sidecars: SPEC's 0.005 s) and says over how many
// states of a run one action is held; a step that is not a whole multiple is refused.
TEST(Checkpoint, TheControlStepTravelsInTheSidecarAndSetsHowManyStatesAnActionIsHeld) {
  const auto layout = layoutOf(88);
  PolicyConfig c{layout.size(), 2, {8}, 0.0};
  ActorCritic m(c);
  const std::string dir = (std::filesystem::temp_directory_path() / "hs_test_ckpt_dt").string();
  std::filesystem::remove_all(dir);
  CheckpointMeta meta{layout, {"z_root", "q_joints"}, {"j0", "j1"}, c, "unit_test", 7, 3, "pd_range", 0.02};
  saveCheckpoint(dir + "/p.pt", m, meta);
  const CheckpointMeta back = readCheckpointMeta(dir + "/p.pt");
  EXPECT_DOUBLE_EQ(back.control_dt, 0.02);
  EXPECT_EQ(controlEvery(back, 0.005, "test"), 4);
  EXPECT_EQ(controlEvery(back, static_cast<float>(0.005), "test"), 4);  // BatchState's float32 dt
  EXPECT_EQ(controlEvery(back, 0.02, "test"), 1);
  EXPECT_EQ(controlEvery(back, 0.01, "test"), 2);
  EXPECT_THROW(controlEvery(back, 0.008, "test"), CheckpointError);  // 2.5 states
  EXPECT_THROW(controlEvery(back, 0.03, "test"), CheckpointError);   // faster than the run's step
  try {
    controlEvery(back, 0.008, "the composed run");
    FAIL() << "a hold of 2.5 states was accepted";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("the composed run steps 0.008"), std::string::npos) << e.what();
  }
  ASSERT_TRUE(dropLine(dir + "/p.pt.yaml", "control_dt: 0.02\n"));
  EXPECT_DOUBLE_EQ(readCheckpointMeta(dir + "/p.pt").control_dt, 0.005);
  EXPECT_EQ(controlEvery(readCheckpointMeta(dir + "/p.pt"), 0.005, "test"), 1);
}

TEST(Checkpoint, SaveLoadRoundTripAndRefusalOnMismatch) {
  torch::manual_seed(3);
  const auto layout = layoutOf(88);
  PolicyConfig c{layout.size(), 2, {16, 8}, 0.0};
  ActorCritic m(c);
  m->normalizer->update(torch::randn({64, layout.size()}));
  CheckpointMeta meta{layout, {"z_root", "chwsc", "q_joints"}, {"j0", "j1"}, c, "unit_test", 7, 12};
  const std::string dir = (std::filesystem::temp_directory_path() / "hs_test_ckpt").string();
  std::filesystem::remove_all(dir);
  const std::string path = dir + "/policy.pt";
  saveCheckpoint(path, m, meta);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  CheckpointMeta back;
  ActorCritic l = loadCheckpoint(path, layout, {"j0", "j1"}, &back);
  const auto obs = torch::randn({5, layout.size()});
  EXPECT_TRUE(torch::allclose(m->actionMean(obs), l->actionMean(obs)));
  EXPECT_TRUE(torch::allclose(m->value(obs), l->value(obs)));
  EXPECT_EQ(back.scenario, "unit_test");
  EXPECT_EQ(back.iteration, 12);
  // Another layout (the unconvoluted-size representation): refused, naming the component.
  try {
    loadCheckpoint(path, layoutOf(160), {"j0", "j1"});
    FAIL() << "expected CheckpointError";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("chwsc"), std::string::npos) << e.what();
  }
  try {
    loadCheckpoint(path, layout, {"j0", "jX"});
    FAIL() << "expected CheckpointError";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("jX"), std::string::npos) << e.what();
  }
  EXPECT_THROW(loadCheckpoint(dir + "/missing.pt", layout, {"j0", "j1"}), CheckpointError);
  // A sidecar whose sizes are not the weights' (or not its components'), or a layout entry without
  // its offset: refused, naming the file.
  const std::string sidecar = [&] {
    std::ifstream in(path + ".yaml");
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }();
  auto expectRefusedWith = [&](const std::string& from, const std::string& to, const std::string& needle) {
    const std::size_t at = sidecar.find(from);
    ASSERT_NE(at, std::string::npos) << from << " not in the sidecar:\n" << sidecar;
    std::ofstream(path + ".yaml") << sidecar.substr(0, at) + to + sidecar.substr(at + from.size());
    try {
      loadCheckpoint(path, layout, {"j0", "j1"});
      ADD_FAILURE() << "a sidecar with '" << to << "' was accepted";
    } catch (const CheckpointError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("policy.pt"), std::string::npos) << e.what();
    }
  };
  expectRefusedWith("hidden: [16, 8]", "hidden: [16, 9]", "sizes");
  expectRefusedWith("obs_dim: " + std::to_string(layout.size()), "obs_dim: " + std::to_string(layout.size() + 3), "obs_dim");
  expectRefusedWith("offset: 0", "offst: 0", "offset");
  std::ofstream(path + ".yaml") << sidecar;
  // A write that dies midway leaves a .tmp behind but the previous checkpoint loadable.
  std::ofstream(path + ".tmp") << "half a checkpoint";
  EXPECT_NO_THROW(loadCheckpoint(path, layout, {"j0", "j1"}));
}

// initFromCheckpoint: a new network takes the checkpoint's weights and normaliser (the same
// actions and values), and a checkpoint of other sizes, components, action mode or control step
// is refused with the network left as it was.
TEST(Checkpoint, InitFromCheckpointCopiesTheWeightsAndRefusesAnotherRun) {
  torch::manual_seed(4);
  const auto layout = layoutOf(88);
  PolicyConfig c{layout.size(), 2, {16, 8}, 0.0};
  ActorCritic trained(c);
  trained->normalizer->update(torch::randn({64, layout.size()}) * 2 + 1);
  CheckpointMeta meta{layout, {"z_root", "chwsc", "q_joints"}, {"j0", "j1"}, c, "unit_test", 7, 12};
  const std::string dir = (std::filesystem::temp_directory_path() / "hs_test_init").string();
  std::filesystem::remove_all(dir);
  saveCheckpoint(dir + "/p.pt", trained, meta);
  ActorCritic fresh(c);
  const auto obs = torch::randn({5, layout.size()});
  ASSERT_FALSE(torch::allclose(trained->actionMean(obs), fresh->actionMean(obs)));
  const CheckpointMeta from = initFromCheckpoint(fresh, dir + "/p.pt", meta);
  EXPECT_EQ(from.iteration, 12);
  EXPECT_TRUE(torch::equal(trained->actionMean(obs), fresh->actionMean(obs)));
  EXPECT_TRUE(torch::equal(trained->value(obs), fresh->value(obs)));
  auto refused = [&](CheckpointMeta run) {
    ActorCritic other(run.config);
    const auto before = other->actionMean(obs);
    EXPECT_THROW(initFromCheckpoint(other, dir + "/p.pt", run), CheckpointError);
    EXPECT_TRUE(torch::equal(before, other->actionMean(obs))) << "unchanged";
  };
  CheckpointMeta sizes = meta;
  sizes.config.hidden = {32, 8};
  refused(sizes);
  CheckpointMeta mode = meta;
  mode.action_mode = "pd_range";
  refused(mode);
  CheckpointMeta step = meta;
  step.control_dt = 0.02;
  refused(step);
}

TEST(CheckpointPolicy, SelectsItsComponentsAndMatchesTheNetwork) {
  torch::manual_seed(5);
  const auto layout = layoutOf(88);  // 1 + 88 + 4
  // A policy that reads only z_root and q_joints.
  PolicyConfig c{5, 2, {8}, -1.0};
  ActorCritic m(c);
  CheckpointMeta meta{layout, {"z_root", "q_joints"}, {"j0", "j1"}, c, "unit_test", 1, 1};
  const std::string path = (std::filesystem::temp_directory_path() / "hs_test_ckpt_policy" / "p.pt").string();
  saveCheckpoint(path, m, meta);
  CheckpointPolicy p(path, layout, {"j0", "j1"}, 3, 9);
  std::vector<float> unified(3 * layout.size());
  for (std::size_t i = 0; i < unified.size(); ++i) unified[i] = 0.01f * static_cast<float>(i % 97);
  std::vector<float> out(3 * 2);
  p.act(unified.data(), 3, false, out.data());
  // The same from the network directly on the selected inputs.
  const auto ref = referenceActions(m, unified, 3, 88);
  torch::NoGradGuard ng;
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(out[i], ref.view(-1)[i].item<float>(), 1e-6);
  // Exploration samples around the mean (std = e^-1) and is seeded.
  std::vector<float> s1(6), s2(6);
  CheckpointPolicy q1(path, layout, {"j0", "j1"}, 3, 4), q2(path, layout, {"j0", "j1"}, 3, 4);
  q1.act(unified.data(), 3, true, s1.data());
  q2.act(unified.data(), 3, true, s2.data());
  EXPECT_EQ(s1, s2);
  EXPECT_NE(s1, out);
}

TEST(CheckpointPolicy, RunsBesideARepresentationItDoesNotRead) {
  // Saved with CHWSC(6) in the layout but reading only z_root and q_joints: it loads where the
  // features publish another representation size, and finds its inputs at their new offsets.
  torch::manual_seed(6);
  PolicyConfig c{5, 2, {8}, -1.0};
  ActorCritic m(c);
  CheckpointMeta meta{layoutOf(88), {"z_root", "q_joints"}, {"j0", "j1"}, c, "unit_test", 1, 1};
  const std::string path = (std::filesystem::temp_directory_path() / "hs_test_ckpt_beside" / "p.pt").string();
  saveCheckpoint(path, m, meta);
  const auto running = layoutOf(160);
  CheckpointPolicy p(path, running, {"j0", "j1"}, 2, 1);
  std::vector<float> unified(2 * running.size());
  for (std::size_t i = 0; i < unified.size(); ++i) unified[i] = 0.02f * static_cast<float>(i % 53);
  std::vector<float> out(2 * 2);
  p.act(unified.data(), 2, false, out.data());
  const auto ref = referenceActions(m, unified, 2, 160);
  torch::NoGradGuard ng;
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(out[i], ref.view(-1)[i].item<float>(), 1e-6);
  // A layout whose q_joints has another size (another robot) is still refused, naming it.
  std::vector<control::Component> other = {{"z_root", 0, 1}, {"chwsc", 1, 88}, {"q_joints", 89, 6}};
  try {
    CheckpointPolicy bad(path, control::ObservationLayout::fromComponents(other), {"j0", "j1"}, 2, 1);
    FAIL() << "expected CheckpointError";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("q_joints"), std::string::npos) << e.what();
  }
}

TEST(CheckpointPolicy, GivesASubsetOfItsJoints) {
  // Trained on j0..j2; claimed for j2 and j0 only (the grasp policy that keeps the fingers): the
  // network reads its own inputs and gives those two columns of its actions, in the claimed order.
  torch::manual_seed(7);
  const auto layout = layoutOf(88);
  PolicyConfig c{5, 3, {8}, -1.0};
  ActorCritic m(c);
  CheckpointMeta meta{layout, {"z_root", "q_joints"}, {"j0", "j1", "j2"}, c, "unit_test", 1, 1};
  const std::string path = (std::filesystem::temp_directory_path() / "hs_test_ckpt_subset" / "p.pt").string();
  saveCheckpoint(path, m, meta);
  CheckpointPolicy p(path, layout, {"j2", "j0"}, 2, 1);
  EXPECT_EQ(p.numActions(), 2);
  std::vector<float> unified(2 * layout.size());
  for (std::size_t i = 0; i < unified.size(); ++i) unified[i] = 0.03f * static_cast<float>(i % 41);
  std::vector<float> out(2 * 2);
  p.act(unified.data(), 2, false, out.data());
  const auto ref = referenceActions(m, unified, 2, 88);  // 2 x 3
  torch::NoGradGuard ng;
  for (int e = 0; e < 2; ++e) {
    EXPECT_NEAR(out[e * 2 + 0], ref[e][2].item<float>(), 1e-6);
    EXPECT_NEAR(out[e * 2 + 1], ref[e][0].item<float>(), 1e-6);
  }
  // A joint the checkpoint does not command is refused, naming it.
  try {
    CheckpointPolicy bad(path, layout, {"j0", "jX"}, 2, 1);
    FAIL() << "expected CheckpointError";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("jX"), std::string::npos) << e.what();
  }
}
