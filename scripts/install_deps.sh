#!/usr/bin/env bash
# Installs every Debian package the LLAMA stack needs (one list, one place).
# Idempotent: apt-get skips what is already installed.
set -euo pipefail
PACKAGES=(
  # build
  build-essential cmake colcon python3-colcon-ros python3-colcon-cmake python3-colcon-package-selection
  python3-colcon-parallel-executor python3-colcon-output python3-colcon-test-result
  python3-colcon-bash python3-colcon-library-path python3-colcon-recursive-crawl
  python3-colcon-metadata python3-colcon-defaults python3-colcon-package-information catkin python3-catkin-pkg
  clang-format
  # ROS 1 (Debian's own packages)
  ros-core-dev ros-message-generation ros-robot-state-publisher rosbash
  librosbag-dev python3-rosbag librostest-dev python3-rostest python3-rostopic
  libtf2-ros-dev libtf2-geometry-msgs-dev python3-tf2-ros pluginlib-dev libactionlib-dev
  libmove-base-msgs-dev libnav-msgs-dev libvisualization-msgs-dev libsensor-msgs-dev
  libgeometry-msgs-dev libstd-srvs-dev librobot-state-publisher-dev liburdf-dev rviz
  # core libraries
  libbullet-dev libbullet-extras-dev liburdfdom-dev libeigen3-dev libnlopt-cxx-dev
  libyaml-cpp-dev libgtest-dev libbenchmark-dev nlohmann-json3-dev libcli11-dev libompl-dev
  # plots, headless rendering
  python3-matplotlib python3-yaml python3-numpy xvfb x11-apps imagemagick
  python3-nav-msgs python3-geometry-msgs python3-visualization-msgs python3-sensor-msgs
  python3-move-base-msgs python3-actionlib-msgs python3-actionlib
)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#PACKAGES[@]} Debian packages present"
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
echo "install_deps: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
