#!/usr/bin/env bash
# Regenerates the PROVISIONAL default model from the synthetic stride relation
# (SyntheticRelation, include/stride_model/synthetic_source.h) until the model trained on
# simulated strides replaces it. From the repository root, with the workspace sourced:
#   rosrun llama_experiments make_provisional_model.sh src/stride_model/models/default.json [PLOT_DIR]
set -euo pipefail
export PATH=/usr/bin:$PATH
if [ $# -lt 1 ]; then
  echo "usage: make_provisional_model.sh OUT_MODEL.json [PLOT_DIR]" >&2
  exit 2
fi
out="$1"
work="$(mktemp -d /tmp/stride_model_provisional.XXXXXX)"
trap 'rm -rf "$work"' EXIT
plots="${2:-$work/plots}"
rosrun llama_experiments collect --source synthetic --jobs 2 --out "$work/synthetic.bag"
rosrun stride_model train --bag "$work/synthetic.bag" --out "$out" --seed 1 --plot-dir "$plots"
echo "make_provisional_model: wrote $out" >&2
