# PPO settings shared by every scenario (read by learning::PpoConfig::fromYaml). The defaults and
# what each key means live in learning::PpoConfig (include/humanoid_skills/learning/ppo.h); this file holds only what
# differs from them for the whole package (nothing today), and a scenario's trainer.ppo map is
# written over it. An unknown key is refused with the nearest known one named.
{}
