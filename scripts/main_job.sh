#!/usr/bin/env bash
# The main job on the bundled robot: launches the robot description headless
# (robot_state_publisher + standing pose) and prints what is up.
# (The navigation demo on the bundled scenarios replaces this in issue 7.)
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
llama_source_ws
export ROS_MASTER_URI="http://localhost:${LLAMA_MASTER_PORT:-11411}"
mkdir -p "$WS/results"
log="$WS/results/view_robot.log"
echo "main_job: roslaunch llama_description view_robot.launch rviz:=false (log: $log)"
roslaunch -p "${ROS_MASTER_URI##*:}" llama_description view_robot.launch rviz:=false >"$log" 2>&1 &
launch_pid=$!
trap 'kill -INT $launch_pid 2>/dev/null; wait $launch_pid 2>/dev/null || true' EXIT
for _ in $(seq 1 100); do
  rostopic list >/dev/null 2>&1 && break
  sleep 0.2
done
/usr/bin/python3 "$WS/scripts/robot_status.py" | tee "$WS/results/robot_status.txt"
