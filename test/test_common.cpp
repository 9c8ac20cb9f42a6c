// Common utilities: malloc tuning of tensor-heavy processes; scenario files.
#include <gtest/gtest.h>
#include <malloc.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "common/errors.h"
#include "common/malloc_tuning.h"
#include "common/scenario_file.h"

using namespace humanoid_skills;

TEST(MallocTuning, LargeBlocksComeFromTheHeapAndStayThere) {
  ASSERT_TRUE(keepLargeBlocksInHeap());
  constexpr std::size_t kBlock = 16u << 20;  // a weight-gradient-sized block (paper MLP: ~9 MB)
  const struct mallinfo2 before = mallinfo2();
  char* volatile p = static_cast<char*>(std::malloc(kBlock));
  ASSERT_NE(p, nullptr);
  std::memset(p, 1, kBlock);
  const struct mallinfo2 during = mallinfo2();
  // glibc's default (128 KB threshold) would serve it from a fresh mmap: hblkhd would grow by 16 MB.
  EXPECT_LT(during.hblkhd - before.hblkhd, std::size_t{1} << 20);
  EXPECT_GE(during.arena - before.arena + (before.fordblks - during.fordblks), kBlock / 2);
  std::free(p);
  const struct mallinfo2 after = mallinfo2();
  EXPECT_GE(after.arena, during.arena);            // not trimmed back to the kernel
  EXPECT_GE(after.fordblks, during.fordblks + kBlock / 2);  // the block is free in the heap, for reuse
}

// Scenario files: base: chains and the resolved copy a run directory keeps.
namespace {
const std::string kRoot = HS_PACKAGE_ROOT;

// Structural equality, scalars compared as written.
bool sameYaml(const YAML::Node& a, const YAML::Node& b) {
  if (a.Type() != b.Type()) return false;
  if (a.IsScalar()) return a.Scalar() == b.Scalar();
  if (a.IsSequence()) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (!sameYaml(a[i], b[i])) return false;
    return true;
  }
  if (a.IsMap()) {
    if (a.size() != b.size()) return false;
    for (const auto& kv : a) {
      const YAML::Node other = b[kv.first.as<std::string>()];
      if (!other || !sameYaml(kv.second, other)) return false;
    }
    return true;
  }
  return true;  // null
}

// Two resolved scenarios describe the same run: equal but for their names. Writes b's name into
// a (a YAML::Node shares its tree, so the caller's node changes too).
bool sameRun(YAML::Node a, const YAML::Node& b) {
  a["name"] = b["name"].as<std::string>();
  return sameYaml(a, b);
}

std::string writeTemp(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "hs_test_scenarios";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

template <class F>
std::string configError(F fn) {
  try {
    fn();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ScenarioFile, MergeReplacesKeysAndMergesGroupsOneLevel) {
  const YAML::Node base = YAML::Load(
      "name: a\nsim: {num_envs: 32, start: {supine: true, fix_root: true}}\n"
      "trainer: {seed: 1, ppo: {num_steps: 32, ent_coef: 0.0}, observation: [z_root, q_root]}\n");
  const YAML::Node over = YAML::Load(
      "name: b\nbase: a.yaml\ntrainer: {ppo: {ent_coef: 1.0e-3}, observation: [z_root]}\nfeatures: {degree: 6}\n");
  const YAML::Node m = mergeScenario(base, over, "test");
  const YAML::Node expected = YAML::Load(
      "name: b\nsim: {num_envs: 32, start: {supine: true, fix_root: true}}\n"
      "trainer: {seed: 1, ppo: {num_steps: 32, ent_coef: 1.0e-3}, observation: [z_root]}\nfeatures: {degree: 6}\n");
  EXPECT_TRUE(sameYaml(m, expected)) << YAML::Dump(m);
  EXPECT_EQ(base["trainer"]["ppo"]["ent_coef"].as<std::string>(), "0.0");  // inputs untouched
  EXPECT_FALSE(m["base"]);
}

TEST(ScenarioFile, ChainsResolveAndBadChainsNameTheProblem) {
  const std::string a = writeTemp("a.yaml", "name: a\ntrainer: {seed: 1, ppo: {num_steps: 32, update_epochs: 3}}\n");
  const std::string b = writeTemp("b.yaml", "name: b\nbase: " + a + "\ntrainer: {ppo: {update_epochs: 5}}\n");
  const std::string c = writeTemp("c.yaml", "name: c\nbase: " + b + "\ntrainer: {seed: 2}\n");
  const YAML::Node y = loadScenario(c, kRoot);
  EXPECT_EQ(y["name"].as<std::string>(), "c");
  EXPECT_EQ(y["trainer"]["seed"].as<int>(), 2);
  EXPECT_EQ(y["trainer"]["ppo"]["num_steps"].as<int>(), 32);
  EXPECT_EQ(y["trainer"]["ppo"]["update_epochs"].as<int>(), 5);
  EXPECT_FALSE(y["base"]);

  const std::string x = writeTemp("x.yaml", "name: x\nbase: " + writeTemp("y.yaml", "") + "\n");
  writeTemp("y.yaml", "name: y\nbase: " + x + "\n");
  const std::string cycle = configError([&] { loadScenario(x, kRoot); });
  EXPECT_NE(cycle.find("cycle"), std::string::npos) << cycle;
  const std::string missing = configError([&] {
    loadScenario(writeTemp("m.yaml", "name: m\nbase: config/scenarios/no_such_file.yaml\n"), kRoot);
  });
  EXPECT_NE(missing.find("no_such_file.yaml"), std::string::npos) << missing;
  EXPECT_NE(missing.find("package root"), std::string::npos) << missing;
  const std::string not_map = configError([&] { loadScenario(writeTemp("n.yaml", "name: n\ntrainer: 3\n"), kRoot); });
  EXPECT_NE(not_map.find("trainer"), std::string::npos) << not_map;
}

TEST(ScenarioFile, NamelessFileIsRefused) {
  const std::string e = configError([&] { loadScenario(writeTemp("u.yaml", "sim: {num_envs: 2}\n"), kRoot); });
  EXPECT_NE(e.find("'name'"), std::string::npos) << e;
}

TEST(ScenarioFile, EveryShippedScenarioResolvesAndItsDumpReadsBackTheSame) {
  int n = 0, derived = 0;
  for (const auto& f : std::filesystem::directory_iterator(kRoot + "/config/scenarios")) {
    if (f.path().extension() != ".yaml") continue;
    SCOPED_TRACE(f.path().string());
    const YAML::Node y = loadScenario(f.path().string(), kRoot);
    EXPECT_EQ(y["name"].as<std::string>(), f.path().stem().string());
    ASSERT_TRUE(y["trainer"]) << "every scenario trains a policy";
    EXPECT_TRUE(sameYaml(YAML::Load(dumpScenario(y, f.path().string())), y));
    derived += YAML::LoadFile(f.path().string())["base"] ? 1 : 0;
    ++n;
  }
  EXPECT_GE(n, 20);
  EXPECT_GE(derived, 1);
}

TEST(ScenarioFile, DerivedTrialDiffersFromItsBaseOnlyWhereItSays) {
  // grasp_hand_quick_ent: grasp_hand_quick_v6 + trainer.ppo.ent_coef (and its own name).
  const YAML::Node base = loadScenario(kRoot + "/config/scenarios/grasp_hand_quick_v6.yaml", kRoot);
  YAML::Node ent = loadScenario(kRoot + "/config/scenarios/grasp_hand_quick_ent.yaml", kRoot);
  EXPECT_EQ(ent["trainer"]["ppo"]["ent_coef"].as<double>(), 1.0e-3);
  EXPECT_EQ(ent["trainer"]["ppo"]["num_steps"].as<int>(), base["trainer"]["ppo"]["num_steps"].as<int>());
  YAML::Node ppo = ent["trainer"]["ppo"];
  ppo.remove("ent_coef");
  EXPECT_TRUE(sameRun(ent, base)) << YAML::Dump(ent);
}

TEST(ScenarioFile, PromotedTrialAndTheKeptVersionResolveAsDocumented) {
  // grasp_hand_quick (v17) is v13 with 64 envs per tick: grasp_hand_quick_v4ppo (v6 + v13's two PPO
  // settings, v6's 32 envs) differs from it in the env count alone, grasp_hand_quick_v6 in those
  // two settings and the env count, and the v17 trial file resolves to it.
  const YAML::Node quick = loadScenario(kRoot + "/config/scenarios/grasp_hand_quick.yaml", kRoot);
  YAML::Node v13 = loadScenario(kRoot + "/config/scenarios/grasp_hand_quick_v4ppo.yaml", kRoot);
  YAML::Node v6 = loadScenario(kRoot + "/config/scenarios/grasp_hand_quick_v6.yaml", kRoot);
  YAML::Node v17 = loadScenario(kRoot + "/config/scenarios/grasp_hand_quick_envs64.yaml", kRoot);
  auto setEnvs = [](YAML::Node s, int n) {
    s["sim"]["num_envs"] = n;
    s["composer"]["num_envs"] = n;
  };
  EXPECT_EQ(quick["sim"]["num_envs"].as<int>(), 64);
  EXPECT_EQ(quick["composer"]["num_envs"].as<int>(), 64);
  EXPECT_EQ(v13["sim"]["num_envs"].as<int>(), 32);
  EXPECT_EQ(quick["trainer"]["ppo"]["update_epochs"].as<int>(), 5);
  EXPECT_EQ(quick["trainer"]["ppo"]["log_std_learning_rate"].as<double>(), 0.0);
  EXPECT_EQ(v6["trainer"]["ppo"]["update_epochs"].as<int>(), 3);
  EXPECT_EQ(v6["trainer"]["ppo"]["log_std_learning_rate"].as<double>(), 3.0e-4);
  EXPECT_TRUE(sameRun(v17, quick)) << YAML::Dump(v17);
  EXPECT_FALSE(sameRun(v13, quick));
  setEnvs(v13, 64);
  EXPECT_TRUE(sameRun(v13, quick)) << YAML::Dump(v13);
  v6["trainer"]["ppo"]["update_epochs"] = 5;
  v6["trainer"]["ppo"]["log_std_learning_rate"] = 0;
  EXPECT_FALSE(sameRun(v6, quick));
  setEnvs(v6, 64);
  EXPECT_TRUE(sameRun(v6, quick)) << YAML::Dump(v6);
  // The v13-based trials keep v13's 32 envs.
  for (const char* f : {"grasp_hand_quick_std078", "grasp_hand_quick_std037", "grasp_hand_quick_v13palmgate"}) {
    EXPECT_EQ(loadScenario(kRoot + "/config/scenarios/" + f + ".yaml", kRoot)["sim"]["num_envs"].as<int>(), 32) << f;
  }
  // The none arms: grasp_hand_quick_none (v17's) and grasp_hand_quick_v4ppo_none (v13's) differ in the env count alone.
  const YAML::Node none = loadScenario(kRoot + "/config/scenarios/grasp_hand_quick_none.yaml", kRoot);
  YAML::Node none13 = loadScenario(kRoot + "/config/scenarios/grasp_hand_quick_v4ppo_none.yaml", kRoot);
  EXPECT_EQ(none["features"]["representation"].as<std::string>(), "none");
  EXPECT_FALSE(sameRun(none13, none));
  setEnvs(none13, 64);
  EXPECT_TRUE(sameRun(none13, none)) << YAML::Dump(none13);
}

TEST(ScenarioFile, ChainOfTwoBasesCarriesEveryLinksOverride) {
  // grasp_hand_quick_palmgate_ent -> grasp_hand_quick_palmgate -> grasp_hand_quick_v6 (->
  // grasp_hand_quick): the middle file's reward graph and the top file's entropy bonus both hold,
  // the rest is v6's.
  const YAML::Node root = loadScenario(kRoot + "/config/scenarios/grasp_hand_quick_v6.yaml", kRoot);
  YAML::Node top = loadScenario(kRoot + "/config/scenarios/grasp_hand_quick_palmgate_ent.yaml", kRoot);
  EXPECT_EQ(top["features"]["reward_graph"].as<std::string>(), "config/reward/grasp_hand_palmgate.yaml");
  EXPECT_EQ(top["trainer"]["ppo"]["ent_coef"].as<double>(), 1.0e-3);
  EXPECT_FALSE(top["base"]) << "base: is resolved away";
  top["features"]["reward_graph"] = root["features"]["reward_graph"].as<std::string>();
  YAML::Node ppo = top["trainer"]["ppo"];
  ppo.remove("ent_coef");
  EXPECT_TRUE(sameRun(top, root)) << YAML::Dump(top);
}
