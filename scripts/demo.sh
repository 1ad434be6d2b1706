#!/usr/bin/env bash
# Sets everything up (Debian packages, build) and runs the main job.
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
"$WS/scripts/setup.sh"
exec "$WS/scripts/main_job.sh" "$@"
