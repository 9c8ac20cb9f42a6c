# Sourced by the scripts: the ROS environment of the build tree (Debian's ROS 1 has no /opt/ros).
BUILD=${BUILD:-build}
export ROS_HOSTNAME=${ROS_HOSTNAME:-localhost}
export ROS_HOME=${ROS_HOME:-$PWD/$BUILD/ros_home}
mkdir -p "$ROS_HOME"
# catkin's setup scripts read unset variables: relax `set -u` while sourcing.
_hs_nounset=$([[ $- == *u* ]] && echo 1 || true)
set +u
# shellcheck disable=SC1090
source "$BUILD/devel/setup.bash"
if [ -n "$_hs_nounset" ]; then set -u; fi

# hs_free_port: a master port of its own for each script run side by side.
# shellcheck disable=SC1091
source "$(dirname "${BASH_SOURCE[0]}")/free_port.sh"
