// Writes an untrained checkpoint (random weights, seeded) for one policy of a composition file, so
// that policy_node's checkpoint mode can be exercised before a trained policy exists.
// Usage: make_random_checkpoint OUT.pt POLICY [REPRESENTATION_SIZE=44] [HIDDEN=64,64] [SEED=1]
//        (run from the package root; robot: urdf/humanoid_full72.urdf)
#include <iostream>
#include <sstream>

#include "humanoid_skills/common/yaml_util.h"
#include "humanoid_skills/control/composer.h"
#include "humanoid_skills/control/observation_layout.h"
#include "humanoid_skills/learning/checkpoint.h"

using namespace humanoid_skills;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: make_random_checkpoint OUT.pt POLICY [REPRESENTATION_SIZE=44] [HIDDEN=64,64] [SEED=1]\n";
    return 2;
  }
  try {
    const int rep = argc > 3 ? std::stoi(argv[3]) : 44;
    std::vector<int> hidden = {64, 64};
    if (argc > 4) {
      hidden.clear();
      std::stringstream ss(argv[4]);
      std::string tok;
      while (std::getline(ss, tok, ',')) hidden.push_back(std::stoi(tok));
    }
    const std::uint64_t seed = argc > 5 ? std::stoull(argv[5]) : 1;
    const auto robot = model::RobotModel::load("urdf/humanoid_full72.urdf", "config/robots/humanoid.yaml");
    const auto comp = control::CompositionConfig::fromYaml(loadYamlFile("config/composition.yaml"), robot, "composition");
    const control::PolicyClaim* claim = nullptr;
    for (const auto& p : comp.policies) {
      if (p.name == argv[2]) claim = &p;
    }
    if (!claim) throw ConfigError(std::string("unknown policy '") + argv[2] + "' in config/composition.yaml");
    const auto layout = control::ObservationLayout::build(robot, rep);
    learning::CheckpointMeta meta;
    meta.layout = layout;
    for (const auto& c : layout.components()) meta.components.push_back(c.name);
    for (int s : claim->joints) meta.joints.push_back(robot.joints()[robot.actuatedJoints()[s]].name);
    meta.config = {layout.size(), static_cast<int>(claim->joints.size()), hidden, -1.0};
    meta.scenario = "untrained";
    meta.seed = seed;
    torch::manual_seed(seed);
    learning::ActorCritic model(meta.config);
    learning::saveCheckpoint(argv[1], model, meta);
    std::cout << "wrote " << argv[1] << " (+ .yaml): " << meta.config.obs_dim << " inputs, " << meta.config.act_dim
              << " actions, untrained\n";
  } catch (const std::exception& e) {
    std::cerr << "make_random_checkpoint: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
