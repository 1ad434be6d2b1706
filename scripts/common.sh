# Sourced by the project's scripts: one place for the workspace paths and the
# environment catkin needs (Debian's python, whatever python3 is first on PATH).
set -euo pipefail
WS="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export PATH="/usr/bin:/bin:/usr/sbin:/sbin:${PATH}"
export PYTHONNOUSERSITE=1
unset PYTHONPATH PYTHONHOME VIRTUAL_ENV || true
JOBS="${LLAMA_JOBS:-$(nproc)}"

llama_source_ws() {
  set +u
  # shellcheck disable=SC1091
  source "$WS/install/setup.bash"
  set -u
}
