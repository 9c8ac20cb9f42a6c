#pragma once
/// ComposedEpisodes: the stages of one composed episode per env (grasp, then stand up and walk
/// while holding), as a person watching the video would count them. ROS-free; composed_eval_node
/// feeds it every state. An env's episode is its first one; it ends at the env's next episode start.
#include <cstdint>
#include <string>
#include <vector>

namespace humanoid_skills::reward {

struct ComposedCriteria {
  double held_height = 0.5;    ///< m, the object's centre at least this high at the last state
  double walk_distance = 1.0;  ///< m along the heading while standing that make a walk
  double heading_x = 1.0, heading_y = 0.0;  ///< unit walking direction (ground plane)
};

/// One env's episode.
struct ComposedRecord {
  int env = 0;
  long steps = 0;
  bool grasped = false;        ///< the grasp criterion held in some state
  long grasp_step = -1;        ///< its first state's episode step
  bool switched = false;       ///< the composer switched this env's owners (not at an episode start)
  long switch_step = -1;
  bool stood = false;          ///< the stand milestone passed in some state
  bool stood_at_end = false;   ///< ... and in the last state
  double walked = 0;           ///< m along the heading between consecutive standing states
  bool held_at_end = false;    ///< last state: grasp criterion, object off the ground, centre >= held_height
  long lost_step = -1;         ///< first episode step after the grasp with the criterion gone (-1: never)
  bool walkedEnough(double d) const { return walked >= d; }
  /// stood at the end, walked, and held at the end.
  bool success(const ComposedCriteria& c) const { return stood_at_end && walkedEnough(c.walk_distance) && held_at_end; }
};

/// Per env, one state: grasp (the grasp criterion now), stand (the stand milestone now), the root's
/// ground-plane position, the object's centre height, the object's contact points with the ground,
/// and episode_start.
struct ComposedTick {
  const std::uint8_t* grasp = nullptr;
  const std::uint8_t* stand = nullptr;
  const float* root_xy = nullptr;        ///< N x 2
  const float* object_z = nullptr;       ///< N (stride object_z_stride)
  int object_z_stride = 1;
  const std::uint16_t* object_ground_points = nullptr;  ///< N (stride object_ground_stride)
  int object_ground_stride = 1;
  const std::uint8_t* episode_start = nullptr;
  /// N: the state's steps since the env's reset (BatchState.episode_step), so that a state the
  /// evaluator did not see does not shift the steps after it; null: the states are counted.
  const std::uint32_t* episode_step = nullptr;
};

class ComposedEpisodes {
 public:
  ComposedEpisodes(int num_envs, ComposedCriteria criteria);
  /// The next state of every env (consecutive states; an env's first episode starts at its first
  /// state seen and ends at its next episode start).
  void add(const ComposedTick& t);
  /// The composer switched env's owners at this env's current episode step (ownership_switch).
  void switched(int env);
  /// Ends every env's episode still open at its last state (a run that stops before the resets).
  void finish();
  bool allDone() const;
  const std::vector<ComposedRecord>& records() const { return done_; }
  const ComposedCriteria& criteria() const { return c_; }
  /// Rates over the ended episodes: composition_success_rate, grasped_rate, switched_rate,
  /// stood_rate, stood_at_end_rate, walked_rate, held_at_end_rate (name, value).
  std::vector<std::pair<std::string, double>> rates() const;

 private:
  struct Open {
    ComposedRecord r;
    bool started = false, closed = false;
    bool last_stand = false, last_held = false;
    double x = 0, y = 0;
    long step = -1;  ///< episode step of the last state
  };
  void close(int e);
  int n_;
  ComposedCriteria c_;
  std::vector<Open> open_;
  std::vector<ComposedRecord> done_;
};

}  // namespace humanoid_skills::reward
