#include "humanoid_skills/learning/training_state.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "humanoid_skills/common/errors.h"
#include "humanoid_skills/learning/atomic_file.h"

namespace humanoid_skills::learning {
namespace fs = std::filesystem;

void saveTrainingState(const std::string& path, Ppo& ppo, const TrainCounters& c) {
  writeAtomically(path, [&](const std::string& tmp) {
    torch::serialize::OutputArchive a, model;
    ppo.model()->save(model);
    a.write("model", model);
    ppo.saveState(a);
    a.write("counters", torch::tensor({static_cast<double>(c.iteration), static_cast<double>(c.env_steps),
                                       c.elapsed_s, c.best_score, c.assist, c.strength, c.assist_start,
                                       c.assist_milestone, c.strength_start, c.strength_milestone, c.calm,
                                       c.calm_start, c.calm_milestone},
                                      torch::kDouble));
    const StartStates& st = c.start_states;
    if (!st.empty()) {
      a.write("start_num_joints", torch::tensor({static_cast<std::int64_t>(st.num_joints)}, torch::kInt64));
      a.write("start_count", torch::tensor(std::vector<std::int64_t>(st.count.begin(), st.count.end()), torch::kInt64));
      a.write("start_joint_position", torch::tensor(st.joint_position, torch::kDouble));
      a.write("start_root_pose", torch::tensor(st.root_pose, torch::kDouble));
    }
    a.save_to(tmp);
  });
}

TrainCounters loadTrainingState(const std::string& path, Ppo& ppo) {
  if (!fs::exists(path)) throw CheckpointError(path + ": no training state here; is this a run directory?");
  TrainCounters c;
  try {
    torch::serialize::InputArchive a, model;
    a.load_from(path);
    a.read("model", model);
    // Module::load replaces tensors whatever their sizes: compare them against this network's.
    std::vector<std::pair<std::string, std::vector<int64_t>>> before;
    for (const auto& p : ppo.model()->named_parameters()) before.emplace_back(p.key(), p.value().sizes().vec());
    ppo.model()->load(model);
    for (const auto& [name, sizes] : before) {
      const auto now = ppo.model()->named_parameters()[name].sizes().vec();
      if (now != sizes) {
        throw CheckpointError(path + ": '" + name + "' has other sizes than this network's; the scenario's network "
                              "sizes must match the run's (resume with the scenario the run was started with)");
      }
    }
    ppo.loadState(a);
    torch::Tensor t;
    a.read("counters", t);
    c.iteration = static_cast<long>(t[0].item<double>());
    c.env_steps = static_cast<std::int64_t>(t[1].item<double>());
    c.elapsed_s = t[2].item<double>();
    c.best_score = t[3].item<double>();
    if (t.numel() > 4) c.assist = t[4].item<double>();  // states saved before the assist curriculum have 4
    if (t.numel() > 5) c.strength = t[5].item<double>();  // ... before the strength curriculum 5
    if (t.numel() > 9) {  // ... before the aids' start and milestone were kept 6
      c.assist_start = t[6].item<double>();
      c.assist_milestone = t[7].item<double>();
      c.strength_start = t[8].item<double>();
      c.strength_milestone = t[9].item<double>();
    }
    if (t.numel() > 12) {  // ... before the calm curriculum 10
      c.calm = t[10].item<double>();
      c.calm_start = t[11].item<double>();
      c.calm_milestone = t[12].item<double>();
    }
    torch::Tensor nj, count, q, root;
    if (a.try_read("start_num_joints", nj) && a.try_read("start_count", count) &&
        a.try_read("start_joint_position", q) && a.try_read("start_root_pose", root)) {  // states before them have none
      StartStates& st = c.start_states;
      st.num_joints = static_cast<int>(nj[0].item<std::int64_t>());
      const auto cn = count.contiguous();
      const auto qn = q.to(torch::kDouble).contiguous();
      const auto rn = root.to(torch::kDouble).contiguous();
      st.count.assign(cn.data_ptr<std::int64_t>(), cn.data_ptr<std::int64_t>() + cn.numel());
      st.joint_position.assign(qn.data_ptr<double>(), qn.data_ptr<double>() + qn.numel());
      st.root_pose.assign(rn.data_ptr<double>(), rn.data_ptr<double>() + rn.numel());
      std::size_t total = 0;
      for (auto k : st.count) total += k;
      if (st.root_pose.size() != 7 * total || st.joint_position.size() != total * static_cast<std::size_t>(st.num_joints)) {
        throw CheckpointError(path + ": its start states do not add up (" + std::to_string(total) + " states, " +
                              std::to_string(st.joint_position.size()) + " angles, " + std::to_string(st.root_pose.size()) +
                              " pose entries)");
      }
    }
  } catch (const CheckpointError&) {
    throw;
  } catch (const std::exception& e) {
    throw CheckpointError(path + ": cannot restore the training state (" + std::string(e.what()).substr(0, 200) +
                          "); the scenario's network sizes must match the run's");
  }
  return c;
}

RunDirectory::RunDirectory(std::string dir, int keep_last) : dir_(std::move(dir)), keep_last_(std::max(1, keep_last)) {}

std::string RunDirectory::iterationPath(long iteration) const {
  char name[64];
  std::snprintf(name, sizeof(name), "/checkpoints/iter_%06ld.pt", iteration);
  return dir_ + name;
}

bool RunDirectory::hasState() const { return fs::exists(statePath()); }

void RunDirectory::save(Ppo& ppo, const CheckpointMeta& meta, const TrainCounters& c, bool best) {
  saveCheckpoint(iterationPath(c.iteration), ppo.model(), meta);
  if (best) saveCheckpoint(bestPath(), ppo.model(), meta);
  saveTrainingState(statePath(), ppo, c);
  std::vector<fs::path> old;
  for (const auto& e : fs::directory_iterator(dir_ + "/checkpoints")) {
    const std::string n = e.path().filename().string();
    if (n.rfind("iter_", 0) == 0 && e.path().extension() == ".pt") old.push_back(e.path());
  }
  std::sort(old.begin(), old.end());
  for (std::size_t i = 0; i + keep_last_ < old.size(); ++i) {
    std::error_code ec;
    fs::remove(old[i], ec);
    fs::remove(old[i].string() + ".yaml", ec);
  }
}

}  // namespace humanoid_skills::learning
