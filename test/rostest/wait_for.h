#pragma once
// Bounded polling for rostests: true as soon as pred() holds (checked under `m`), false after `seconds`.
#include <ros/ros.h>

#include <mutex>

namespace humanoid_skills::test_util {

template <class F>
bool waitFor(std::mutex& m, F pred, double seconds, double poll = 0.005) {
  const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(seconds);
  while (ros::WallTime::now() < until) {
    {
      std::lock_guard<std::mutex> l(m);
      if (pred()) return true;
    }
    ros::WallDuration(poll).sleep();
  }
  std::lock_guard<std::mutex> l(m);
  return pred();
}

}  // namespace humanoid_skills::test_util
