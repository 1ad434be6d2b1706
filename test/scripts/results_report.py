#!/usr/bin/env python3
"""Write the navigation results: tables in the shape of the paper's Tables III/IV and
Figs. 8/9 style plots.

    results_report.py --runs results/runs --out results [--scenario gap --scenario scattered]

Reads RUNS/<scenario>_<cost>.json (the tracker's result files; RUNS/<run>.failed holds the reason
of a run that wrote none) and writes OUT/results.md, OUT/results.csv and OUT/fig_<scenario>.png.
Every run is reported; a failed one is named on stderr ("FAILED: gap/distance: ...") and makes the
exit code 1. Exit code 2: bad arguments.
"""
import argparse
import os
import sys

from llama_system_tests import nav_results as nr


def occupancy_of(scenario, runs_dir):
    """The recorded /map of a run of a map-file scenario, as nav_results.plot_scenario wants it."""
    if not scenario["map"]:
        return None
    from llama_system_tests import figures
    for cost in nr.COSTS:
        bag = os.path.join(runs_dir, nr.run_name(scenario["name"], cost) + ".bag")
        if os.path.isfile(bag):
            grid = figures.read_first(bag, "/map")
            if grid is not None:
                w, h = grid.info.width, grid.info.height
                rows = [list(grid.data[i * w:(i + 1) * w]) for i in range(h)]
                return rows, grid.info.resolution, grid.info.origin.position.x, grid.info.origin.position.y
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[1])
    ap.add_argument("--runs", required=True, help="directory of the run result files")
    ap.add_argument("--out", required=True, help="directory to write results.md, results.csv, figures")
    ap.add_argument("--scenario", action="append", help="scenario name or file (default: gap, scattered)")
    args = ap.parse_args()
    if not os.path.isdir(args.runs):
        sys.stderr.write("results_report: error: runs directory %s does not exist\n" % args.runs)
        return 2
    try:
        scenarios = [nr.load_scenario(nr.scenario_file(s)) for s in (args.scenario or ["gap", "scattered"])]
    except nr.ResultError as e:
        sys.stderr.write("results_report: error: %s\n" % e)
        return 2
    os.makedirs(args.out, exist_ok=True)
    names = [s["name"] for s in scenarios]
    runs = nr.load_runs(args.runs, names)
    rows = nr.table_rows(runs, names, {s["name"]: s["obstacles"] for s in scenarios})
    figures = {}
    for scenario in scenarios:
        if all(runs[(scenario["name"], c)]["result"] is None for c in nr.COSTS):
            continue
        fig = "fig_%s.png" % scenario["name"]
        nr.plot_scenario(scenario, runs, os.path.join(args.out, fig), occupancy_of(scenario, args.runs))
        figures[scenario["name"]] = fig
    nr.write_csv(rows, os.path.join(args.out, "results.csv"))
    with open(os.path.join(args.out, "results.md"), "w") as fh:
        fh.write(nr.markdown(rows, runs, names, figures))
    for row in rows:
        note = nr.detour_text(row["scenario"], row)
        if note:
            sys.stderr.write("results_report: note: %s\n" % note)
    failed = 0
    for row in rows:
        run = runs[(row["scenario"], row["cost"])]
        if row["status"] == "ok":
            continue
        failed += 1
        why = run["error"] if run["result"] is None else nr.failure_text(run["result"])
        sys.stderr.write("results_report: FAILED: %s/%s: %s\n" % (row["scenario"], row["cost"], why))
    sys.stderr.write("results_report: wrote %s (results.md, results.csv, %s); %d of %d runs ok\n"
                     % (args.out, ", ".join(figures.values()) or "no figures", len(rows) - failed, len(rows)))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
