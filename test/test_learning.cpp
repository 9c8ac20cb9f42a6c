// gtest (no master): the policy network and checkpoints.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/errors.h"
#include "learning/checkpoint.h"

using namespace humanoid_skills;
using namespace humanoid_skills::learning;

namespace {
control::ObservationLayout layoutOf(int rep) {
  std::vector<control::Component> c = {{"z_root", 0, 1}, {"chwsc", 1, rep}, {"q_joints", 1 + rep, 4}};
  return control::ObservationLayout::fromComponents(c);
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
  // A write that dies midway leaves a .tmp behind but the previous checkpoint loadable.
  std::ofstream(path + ".tmp") << "half a checkpoint";
  EXPECT_NO_THROW(loadCheckpoint(path, layout, {"j0", "j1"}));
}
