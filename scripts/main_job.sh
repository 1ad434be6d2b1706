#!/usr/bin/env bash
# The main job: through the launched stack (roslaunch llama_experiments navigate.launch), LLAMA runs
# the gap and scattered scenarios with the energy and the distance cost; then the results are
# written to results/: results.md + results.csv (the paper's Tables III/IV), fig_gap.png and
# fig_scattered.png (Figs. 8/9, matplotlib) and fig_gap_rviz.png (rendered by rviz, headless).
# Every run is reported; a failed run is named and makes the exit code 1.
# Environment: LLAMA_RUN_TIMEOUT (wall seconds per run, default 120),
# LLAMA_NAV_ARGS (more navigate.launch arguments, default "real_time_factor:=0").
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
llama_source_ws
out="$WS/results"
runs="$out/runs"
mkdir -p "$runs"
rm -f "$out"/results.md "$out"/results.csv "$out"/fig_*.png
timeout="${LLAMA_RUN_TIMEOUT:-120}"
read -r -a nav_args <<<"${LLAMA_NAV_ARGS:-real_time_factor:=0}"
start=$(date +%s)
failed=()
n=0
for scenario in gap scattered; do
  for cost in energy distance; do
    n=$((n + 1))
    echo "main_job: [$n/4] $scenario with the $cost cost"
    if ! rosrun llama_system_tests navigation_run.py --scenario "$scenario" --cost "$cost" \
        --out-dir "$runs" --timeout "$timeout" "${nav_args[@]}"; then
      failed+=("$scenario/$cost")
    fi
  done
done

echo "main_job: writing the tables and the matplotlib figures"
rosrun llama_system_tests results_report.py --runs "$runs" --out "$out" || true

echo "main_job: rendering the gap figure with rviz (headless)"
if view=$(rosrun llama_system_tests figure_bag.py --scenario gap --runs "$runs" \
    --out "$runs/gap_figure.bag" --top-down-for 1200x900); then
  rosrun llama_description rviz_export.py --config "$(rospack find llama_description)/rviz/figure_topdown.rviz" \
    --bag "$runs/gap_figure.bag" --top-down "$view" --size 1200x900 --out "$out/fig_gap_rviz.png" >/dev/null \
    || failed+=("rviz figure")
else
  failed+=("rviz figure")
fi

echo
cat "$out/results.md" 2>/dev/null || true
echo
echo "main_job: $(( $(date +%s) - start )) s; results in $out:"
ls "$out" | sed 's/^/  /'
if [ "${#failed[@]}" -gt 0 ]; then
  echo "main_job: FAILED: ${failed[*]} (see the lines above and $runs/*.failed)" >&2
  exit 1
fi
echo "main_job: all 4 runs reached the goal without collision or fall"
