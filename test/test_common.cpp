// Common utilities: malloc tuning of tensor-heavy processes; scenario files.
#include <gtest/gtest.h>
#include <malloc.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "humanoid_skills/common/errors.h"
#include "humanoid_skills/common/malloc_tuning.h"
#include "humanoid_skills/common/scenario_file.h"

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

TEST(ScenarioFile, AMisspeltSectionIsRefusedAndAPolicysOwnSectionIsKept) {
  const std::string e = configError([&] { loadScenario(writeTemp("s.yaml", "name: s\nsimm: {num_envs: 2}\n"), kRoot); });
  EXPECT_NE(e.find("'simm'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'sim'"), std::string::npos) << e;
  const std::string t = configError([&] { loadScenario(writeTemp("t.yaml", "name: t\ntrainr: {seed: 2}\n"), kRoot); });
  EXPECT_NE(t.find("did you mean 'trainer'"), std::string::npos) << t;
  // A section of a policy node's own (pipeline.launch trained:=true reads grasp_hand, standup_body, ...).
  const YAML::Node y = loadScenario(writeTemp("p.yaml", "name: p\nstandup_body: {policy: standup_body}\n"), kRoot);
  EXPECT_EQ(y["standup_body"]["policy"].as<std::string>(), "standup_body");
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

TEST(ScenarioFile, DerivedScenarioDiffersFromItsBaseOnlyWhereItSays) {
  // grasp_hand_shapes: grasp_hand_quick with 22 envs per worker and three worker objects.
  const YAML::Node base = loadScenario(kRoot + "/config/scenarios/grasp_hand_quick.yaml", kRoot);
  YAML::Node shapes = loadScenario(kRoot + "/config/scenarios/grasp_hand_shapes.yaml", kRoot);
  EXPECT_EQ(shapes["sim"]["num_envs"].as<int>(), 22);
  EXPECT_EQ(shapes["trainer"]["worker_objects"].as<std::vector<std::string>>(),
            (std::vector<std::string>{"cube_small", "sphere", "torus"}));
  EXPECT_EQ(shapes["trainer"]["ppo"]["num_steps"].as<int>(), base["trainer"]["ppo"]["num_steps"].as<int>());
  shapes["sim"]["num_envs"] = base["sim"]["num_envs"].as<int>();
  YAML::Node trainer = shapes["trainer"];
  trainer.remove("worker_objects");
  EXPECT_TRUE(sameRun(shapes, base)) << YAML::Dump(shapes);
}

TEST(ScenarioFile, ChainOfTwoBasesCarriesEveryLinksOverride) {
  // grasp_hand_shapes_none -> grasp_hand_shapes -> grasp_hand_quick: the middle file's worker
  // objects and the top file's representation both hold, the rest is grasp_hand_quick's.
  const YAML::Node root = loadScenario(kRoot + "/config/scenarios/grasp_hand_quick.yaml", kRoot);
  YAML::Node top = loadScenario(kRoot + "/config/scenarios/grasp_hand_shapes_none.yaml", kRoot);
  EXPECT_EQ(top["features"]["representation"].as<std::string>(), "none");
  EXPECT_EQ(top["trainer"]["worker_objects"].size(), 3u);
  EXPECT_EQ(top["sim"]["num_envs"].as<int>(), 22);
  EXPECT_FALSE(top["base"]) << "base: is resolved away";
  top["features"]["representation"] = root["features"]["representation"].as<std::string>();
  top["trainer"]["observation"] = root["trainer"]["observation"];
  top["sim"]["num_envs"] = root["sim"]["num_envs"].as<int>();
  YAML::Node trainer = top["trainer"];
  trainer.remove("worker_objects");
  EXPECT_TRUE(sameRun(top, root)) << YAML::Dump(top);
}
