#!/usr/bin/env bash
# Installs the Debian packages and builds the workspace (Release). Idempotent:
# a second run only rebuilds what changed.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
"$WS/scripts/install_deps.sh"
cd "$WS"
echo "setup: building the workspace in $WS (colcon, Release, $JOBS jobs)"
MAKEFLAGS="-j$JOBS" colcon build \
  --parallel-workers "$JOBS" \
  --event-handlers console_cohesion+ \
  --cmake-args -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=/usr/bin/python3 \
  -DCATKIN_ENABLE_TESTING=ON
echo "setup: done; use 'source $WS/install/setup.bash'"
