// Where a scenario's start puts the object relative to the right arm: over many resets, the
// distance from the right shoulder to the object's nearest point against the arm's reach (shoulder
// to palm point with the arm straight). Not a benchmark of speed: a check of a task's geometry.
// usage: reach_targets SCENARIO.yaml [resets]
#include <cstdio>
#include <cstdlib>

#include "humanoid_skills/common/scenario_file.h"
#include "humanoid_skills/sim/env_batch.h"

using namespace humanoid_skills;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: reach_targets SCENARIO.yaml [resets]\n");
    return 2;
  }
  const int resets = argc > 2 ? std::atoi(argv[2]) : 20;
  const YAML::Node y = loadScenario(argv[1], HS_PACKAGE_ROOT);  // with its base: chain
  sim::SimConfig c = sim::SimConfig::fromYaml(y["sim"], std::string(argv[1]) + ".sim", sim::SimConfig::runnerKeys());
  c.num_envs = 64;
  c.num_threads = 2;
  auto b = sim::EnvBatch::create(c, HS_PACKAGE_ROOT);
  const auto& robot = b->robot();
  const int shoulder = robot.linkIndex("r_shoulder_x_link"), palm = robot.linkIndex("r_palm");
  // Reach: shoulder origin to the palm point with every joint at 0 (the arm straight).
  const auto frames = robot.forwardKinematics(std::vector<double>(robot.movingJoints().size(), 0.0));
  Eigen::Vector3d palm_point = Eigen::Vector3d::Zero();
  for (const auto& h : robot.hands()) {
    if (h.link == palm) palm_point = h.point;
  }
  const double reach = ((frames[palm] * palm_point) - frames[shoulder].translation()).norm();
  long n = 0, beyond = 0, beyond_90 = 0;
  double sum = 0;
  for (int r = 0; r < resets; ++r) {
    std::vector<int> all(c.num_envs);
    for (int e = 0; e < c.num_envs; ++e) all[e] = e;
    b->reset(all);
    b->step();
    const auto& s = b->state();
    for (int e = 0; e < s.num_envs; ++e) {
      const Eigen::Vector3d o(s.object_pose[e * 7], s.object_pose[e * 7 + 1], s.object_pose[e * 7 + 2]);
      const double d = (o - b->env(e).linkPose(shoulder).translation()).norm() - 0.06;  // the cube's half size (0.12 m cube)
      sum += d;
      ++n;
      beyond += d > reach;
      beyond_90 += d > 0.9 * reach;
    }
  }
  std::printf("%s: arm reach %.3f m; object nearest point from the shoulder: mean %.3f m; beyond reach %.1f %%, "
              "beyond 90 %% of reach %.1f %% (%ld starts)\n",
              argv[1], reach, sum / n, 100.0 * beyond / n, 100.0 * beyond_90 / n, n);
  return 0;
}
