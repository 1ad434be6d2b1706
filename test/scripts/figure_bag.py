#!/usr/bin/env python3
"""Build the "figure bag" of one scenario for llama_description/rviz/figure_topdown.rviz.

    figure_bag.py --scenario gap --runs results/runs --out results/runs/gap_figure.bag

From the scenario's runs (RUNS/<scenario>_<cost>.json and, when present, the recorded
RUNS/<scenario>_<cost>.bag for /map and /llama/obstacles) it writes the /figure/* topics the
config shows (llama_system_tests.figures), each latched.
Render it with rviz_export.py --config figure_topdown.rviz --bag FIGURE.bag.
"""
import argparse
import os
import sys

from llama_system_tests import figures
from llama_system_tests import nav_results as nr


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[1])
    ap.add_argument("--scenario", required=True, help="scenario name (in sbmpo_planner/scenarios) or file")
    ap.add_argument("--runs", required=True, help="directory with <scenario>_<cost>.json (and .bag)")
    ap.add_argument("--out", required=True, help="figure bag to write")
    ap.add_argument("--top-down-for", metavar="WxH",
                    help="print the rviz_export.py --top-down X,Y,SCALE that fits the figure into a "
                         "WxH window (instead of the bag's path)")
    args = ap.parse_args()
    size = None
    if args.top_down_for:
        try:
            size = tuple(int(v) for v in args.top_down_for.lower().split("x"))
            assert len(size) == 2 and min(size) > 100
        except (ValueError, AssertionError):
            sys.stderr.write("figure_bag: error: --top-down-for must be WxH (> 100 px), got '%s'\n"
                             % args.top_down_for)
            return 2
    try:
        scenario = nr.load_scenario(nr.scenario_file(args.scenario))
    except nr.ResultError as e:
        sys.stderr.write("figure_bag: error: %s\n" % e)
        return 2
    runs = nr.load_runs(args.runs, [scenario["name"]])
    if all(runs[(scenario["name"], c)]["result"] is None for c in nr.COSTS):
        sys.stderr.write("figure_bag: error: no usable result of scenario %s in %s (%s)\n"
                         % (scenario["name"], args.runs, runs[(scenario["name"], "energy")]["error"]))
        return 1
    bags = [os.path.join(args.runs, nr.run_name(scenario["name"], c) + ".bag") for c in nr.COSTS]
    written = figures.build(scenario, runs, [b for b in bags if os.path.isfile(b)], args.out)
    sys.stderr.write("figure_bag: wrote %s (%s)\n" % (args.out, " ".join(written)))
    if size is None:
        print(args.out)
    else:
        print(figures.top_down_view(nr.figure_extent(scenario, runs), size))
    return 0


if __name__ == "__main__":
    sys.exit(main())
