#!/usr/bin/env bash
# Installs every Debian package humanoid_skills needs. Idempotent: re-running only checks.
# Usage: scripts/setup.sh            (as root, or with sudo available)
set -euo pipefail

# The one list of Debian packages the project uses (build, run, test, bench, plots).
PACKAGES=(
  # toolchain
  build-essential cmake git pkg-config
  # ROS 1 from Debian (catkin, roscpp, rosbag, roslaunch, rostest, message generation)
  ros-core-dev catkin python3-catkin-pkg python3-rospy python3-rostopic python3-rosnode
  python3-roslaunch python3-rostest python3-rosbag rosbash
  python3-std-msgs python3-sensor-msgs python3-geometry-msgs python3-tf2-msgs
  libtf2-dev libtf2-ros-dev libtf2-msgs-dev libtf2-eigen-dev
  libsensor-msgs-dev libgeometry-msgs-dev libstd-msgs-dev libstd-srvs-dev libvisualization-msgs-dev
  libnodeletlib-dev libnodeletlib-tools libnodelet-dev pluginlib-dev
  # robot description
  liburdfdom-dev liburdfdom-headers-dev liburdfdom-tools
  # physics, maths, config
  libode-dev libeigen3-dev libyaml-cpp-dev
  # rendering
  libopencv-dev
  # learning (libtorch needs OpenBLAS or it falls back to a 20x slower reference BLAS)
  libtorch-dev libopenblas0-openmp python3-torch
  # tests and benchmarks (MuJoCo only as a side-by-side baseline in bench/)
  libgtest-dev googletest libbenchmark-dev libmujoco-dev
  # plots and reports
  python3-matplotlib python3-numpy python3-yaml python3-pytest
  # RViz view (launch/view.launch)
  rviz
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup.sh: all ${#PACKAGES[@]} packages already installed"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "setup.sh: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "setup.sh: done"
