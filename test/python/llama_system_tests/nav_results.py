"""Results of navigation runs: scenarios, per-run result files, the Tables III/IV summary
(markdown + CSV) and the Figs. 8/9 style plots.

ROS-free (yaml, json, matplotlib): the scripts of this package import it, and so do its tests.
A run is one (scenario, cost) pair; its result file is the JSON object the tracker writes when
the goal ends (see docs/navigation.md, "Results").
"""
import csv
import json
import math
import os

COSTS = ("energy", "distance")
# Colours of the paper's Figs. 8 and 9, also used by the rviz figure config
# (llama_description/rviz/figure_topdown.rviz): energy cyan, distance red.
COLOURS = {"energy": (0 / 255.0, 200 / 255.0, 220 / 255.0), "distance": (230 / 255.0, 40 / 255.0, 40 / 255.0)}
# Keys a result file must have (the tracker's contract) and the ones the table reads.
RESULT_KEYS = ("scenario", "cost", "outcome", "reason", "reached_goal", "collisions", "fell", "strides",
               "distance_m", "energy_J", "duration_s", "planning_time_ms", "predicted", "planned", "executed")
PREDICTED_KEYS = ("distance_m", "energy_J", "duration_s")


class ResultError(Exception):
    """A result or scenario file that cannot be used; the message names the file and the problem."""


def run_name(scenario, cost):
    """The name of a run in file names and messages: 'gap_energy'."""
    return "%s_%s" % (scenario, cost)


# --------------------------------------------------------------------------- scenarios

def scenario_file(name_or_path):
    """A scenario file: an existing path as given, else sbmpo_planner's scenarios/NAME.yaml."""
    if os.path.isfile(name_or_path):
        return os.path.abspath(name_or_path)
    if os.sep in name_or_path or name_or_path.endswith(".yaml"):
        raise ResultError("scenario file %s does not exist" % name_or_path)
    import rospkg
    try:
        share = rospkg.RosPack().get_path("sbmpo_planner")
    except rospkg.ResourceNotFound:
        raise ResultError("scenario '%s': package sbmpo_planner not found (source the workspace)" % name_or_path)
    path = os.path.join(share, "scenarios", name_or_path + ".yaml")
    if not os.path.isfile(path):
        raise ResultError("scenario '%s': no file %s" % (name_or_path, path))
    return path


def load_scenario(path):
    """The parts of a scenario file (DESIGN.md format) the figures need.

    Returns a dict with name, bounds (x_min, x_max, y_min, y_max), start (x, y, yaw), goal (x, y,
    tolerance), obstacles (list of dicts as in the file) and map (file name or None). The simulator
    validates scenarios fully; this only checks what it reads.
    """
    import yaml
    try:
        with open(path) as fh:
            doc = yaml.safe_load(fh)
    except (OSError, yaml.YAMLError) as e:
        raise ResultError("cannot read scenario %s: %s" % (path, e))
    if not isinstance(doc, dict):
        raise ResultError("scenario %s: expected a map" % path)
    for key in ("name", "start", "goal"):
        if key not in doc:
            raise ResultError("scenario %s: missing key '%s'" % (path, key))
    scenario = {"name": str(doc["name"]), "start": doc["start"], "goal": doc["goal"],
                "obstacles": list(doc.get("obstacles") or []), "map": doc.get("map"),
                "bounds": doc.get("bounds"), "path": os.path.abspath(path)}
    for i, o in enumerate(scenario["obstacles"]):
        if not isinstance(o, dict) or o.get("type") not in ("box", "cylinder"):
            raise ResultError("scenario %s: obstacles[%d]: type must be box or cylinder" % (path, i))
    return scenario


def figure_extent(scenario, runs, margin=2.5):
    """(x_min, x_max, y_min, y_max) [m] a figure shows: start, goal and the paths of the
    scenario's runs plus margin, within the scenario's bounds (obstacles farther away are cut)."""
    xs = [scenario["start"]["x"], scenario["goal"]["x"]]
    ys = [scenario["start"]["y"], scenario["goal"]["y"]]
    for cost in COSTS:
        r = runs.get((scenario["name"], cost), {}).get("result")
        for key in ("planned", "executed"):
            for p in (r or {}).get(key, []):
                xs.append(p[0])
                ys.append(p[1])
    x0, x1, y0, y1 = min(xs) - margin, max(xs) + margin, min(ys) - margin, max(ys) + margin
    b = scenario.get("bounds")
    if b:
        x0, x1, y0, y1 = max(x0, b["x_min"]), min(x1, b["x_max"]), max(y0, b["y_min"]), min(y1, b["y_max"])
    return x0, x1, y0, y1


def box_corners(o):
    """Corners of a (yawed) box obstacle, counter-clockwise, as [(x, y), ...]."""
    c, s = math.cos(o.get("yaw", 0.0)), math.sin(o.get("yaw", 0.0))
    hx, hy = 0.5 * o["size_x"], 0.5 * o["size_y"]
    return [(o["x"] + c * px - s * py, o["y"] + s * px + c * py)
            for px, py in ((-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy))]


# --------------------------------------------------------------------------- tracking and room

TRUNK = (0.7, 0.4)  # LLAMA's trunk footprint [m] (length, width), the planner's footprint without inflation


def _segment_distance(p, a, b):
    dx, dy = b[0] - a[0], b[1] - a[1]
    n2 = dx * dx + dy * dy
    t = 0.0 if n2 == 0.0 else max(0.0, min(1.0, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / n2))
    return math.hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy)


def cross_track(result):
    """(95th percentile, maximum) distance [m] of the executed path's points to the planned path
    (the polyline through the plan's points); None without both paths."""
    plan, done = result.get("planned") or [], result.get("executed") or []
    if len(plan) < 2 or not done:
        return None
    d = sorted(min(_segment_distance(q, plan[i], plan[i + 1]) for i in range(len(plan) - 1)) for q in done)
    return d[min(len(d) - 1, int(0.95 * len(d)))], d[-1]


def _obstacle_distance(x, y, o):
    if o["type"] == "cylinder":
        return max(0.0, math.hypot(x - o["x"], y - o["y"]) - o["radius"])
    c, s = math.cos(o.get("yaw", 0.0)), math.sin(o.get("yaw", 0.0))
    lx, ly = c * (x - o["x"]) + s * (y - o["y"]), -s * (x - o["x"]) + c * (y - o["y"])
    return math.hypot(max(abs(lx) - 0.5 * o["size_x"], 0.0), max(abs(ly) - 0.5 * o["size_y"], 0.0))


def least_room(result, obstacles, footprint=TRUNK, samples=8):
    """Least distance [m] from the trunk's rectangle to an obstacle along the executed path (0 when
    they overlap): the rectangle at every executed point but the ends, heading along the path
    (from the neighbouring points), its outline sampled at samples + 1 points per side. None
    without obstacles or with fewer than 3 executed points."""
    done = result.get("executed") or []
    if not obstacles or len(done) < 3:
        return None
    hl, hw = 0.5 * footprint[0], 0.5 * footprint[1]
    outline = []
    for i in range(samples + 1):
        a, b = -hl + 2.0 * hl * i / samples, -hw + 2.0 * hw * i / samples
        outline += [(a, -hw), (a, hw), (-hl, b), (hl, b)]
    least = float("inf")
    for k in range(1, len(done) - 1):
        th = math.atan2(done[k + 1][1] - done[k - 1][1], done[k + 1][0] - done[k - 1][0])
        c, s = math.cos(th), math.sin(th)
        x, y = done[k][0], done[k][1]
        for a, b in outline:
            px, py = x + c * a - s * b, y + s * a + c * b
            least = min(least, min(_obstacle_distance(px, py, o) for o in obstacles))
    return least


# --------------------------------------------------------------------------- result files

def load_result(path):
    """A result file as a dict; raises ResultError naming the file and the first problem."""
    try:
        with open(path) as fh:
            result = json.load(fh)
    except OSError as e:
        raise ResultError("cannot read result %s: %s" % (path, e.strerror))
    except ValueError as e:
        raise ResultError("result %s is not valid JSON: %s" % (path, e))
    if not isinstance(result, dict):
        raise ResultError("result %s: expected a JSON object" % path)
    for key in RESULT_KEYS:
        if key not in result:
            raise ResultError("result %s: missing key '%s'" % (path, key))
    for key in PREDICTED_KEYS:
        if key not in result["predicted"]:
            raise ResultError("result %s: missing key 'predicted.%s'" % (path, key))
    for key in ("planned", "executed"):
        if not all(isinstance(p, list) and len(p) >= 2 for p in result[key]):
            raise ResultError("result %s: '%s' must be a list of [x, y] points" % (path, key))
    return result


def succeeded(result):
    """A run counts as a success when the goal ended succeeded, at the goal, upright, untouched."""
    return (result.get("outcome") == "succeeded" and bool(result.get("reached_goal"))
            and int(result.get("collisions", 1)) == 0 and not result.get("fell"))


def failure_text(result):
    """One line saying why a run that produced a result is not a success."""
    why = []
    if result.get("outcome") != "succeeded":
        why.append("%s: %s" % (result.get("outcome"), result.get("reason") or "no reason given"))
    if not result.get("reached_goal"):
        why.append("goal not reached")
    if int(result.get("collisions", 0)) > 0:
        why.append("%d collision(s)" % int(result["collisions"]))
    if result.get("fell"):
        why.append("fell")
    return "; ".join(why) or "ok"


def load_runs(runs_dir, scenarios):
    """For each scenario and cost, the result dict or a failure description.

    Returns {(scenario, cost): {"result": dict or None, "error": str or None}}. A run whose result
    file is missing is reported with the launch log's last lines when there is one.
    """
    runs = {}
    for scenario in scenarios:
        for cost in COSTS:
            name = run_name(scenario, cost)
            path = os.path.join(runs_dir, name + ".json")
            entry = {"result": None, "error": None}
            if not os.path.exists(path):
                entry["error"] = "no result file %s" % path
                failure = os.path.join(runs_dir, name + ".failed")
                if os.path.exists(failure):
                    with open(failure) as fh:
                        entry["error"] = fh.read().strip() or entry["error"]
            else:
                try:
                    entry["result"] = load_result(path)
                except ResultError as e:
                    entry["error"] = str(e)
            runs[(scenario, cost)] = entry
    return runs


# --------------------------------------------------------------------------- the tables

# A run that travels this much farther than its plan left the plan (a loop back after passing the
# goal region, say): the report says so beside its saving (docs/navigation.md).
DETOUR_PCT = 10.0


def detour_text(scenario, row):
    """One line when a successful run travelled more than DETOUR_PCT beyond its plan (as the table
    rounds it, to 0.1 %), else None."""
    err = row.get("distance_error_pct")
    if row.get("status") != "ok" or err is None or not round(err, 1) > DETOUR_PCT:
        return None
    return ("%s/%s travelled %.2f m for a plan of %.2f m (%+.1f %%, %s re-plan(s)): it left its plan, so "
            "its energy compares with the other plan's only loosely"
            % (scenario, row["cost"], row["simulated_distance_m"], row["predicted_distance_m"], err,
               _fmt(row.get("replans"))))


def percent_error(simulated, predicted):
    """(simulated - predicted) / predicted in percent; None without a positive prediction."""
    if predicted is None or simulated is None or predicted <= 0.0:
        return None
    return 100.0 * (simulated - predicted) / predicted


def energy_saving(runs, scenario):
    """Simulated energy the energy plan saves over the distance plan: (kJ, percent), negative when
    it spends more; None unless both runs succeeded."""
    e = runs.get((scenario, "energy"), {}).get("result")
    d = runs.get((scenario, "distance"), {}).get("result")
    if not e or not d or not succeeded(e) or not succeeded(d) or d["energy_J"] <= 0.0:
        return None
    saved = d["energy_J"] - e["energy_J"]
    return saved / 1000.0, 100.0 * saved / d["energy_J"]


CSV_COLUMNS = ("scenario", "cost", "status", "outcome", "reason", "reached_goal", "collisions", "fell",
               "strides", "replans", "corrections", "planning_time_ms",
               "predicted_distance_m", "simulated_distance_m", "distance_error_pct",
               "predicted_energy_kJ", "simulated_energy_kJ", "energy_error_pct",
               "predicted_duration_s", "simulated_duration_s", "energy_saving_kJ", "energy_saving_pct",
               "cross_track_p95_m", "cross_track_max_m", "least_room_m")


def _num(value, scale=1.0):
    return None if value is None else float(value) * scale


def table_rows(runs, scenarios, obstacles=None):
    """One dict per run with the CSV_COLUMNS (numbers as floats, None when unknown); @p obstacles
    maps a scenario name to its obstacle list (for least_room_m)."""
    rows = []
    for scenario in scenarios:
        saving = energy_saving(runs, scenario)
        for cost in COSTS:
            entry = runs[(scenario, cost)]
            row = dict.fromkeys(CSV_COLUMNS)
            row.update(scenario=scenario, cost=cost)
            r = entry["result"]
            if r is None:
                row.update(status="failed", reason=entry["error"])
                rows.append(row)
                continue
            p = dict(r["predicted"]) if r["planned"] else dict.fromkeys(PREDICTED_KEYS)
            if int(r["strides"]) == 0:
                r = dict(r, distance_m=None, energy_J=None, duration_s=None)
            row.update(
                status="ok" if succeeded(r) else "failed", outcome=r["outcome"], reason=r.get("reason", ""),
                reached_goal=bool(r["reached_goal"]), collisions=int(r["collisions"]), fell=bool(r["fell"]),
                strides=int(r["strides"]), replans=r.get("replans"), corrections=r.get("corrections"),
                planning_time_ms=float(r["planning_time_ms"]) if r["planned"] else None,
                predicted_distance_m=_num(p["distance_m"]), simulated_distance_m=_num(r["distance_m"]),
                distance_error_pct=percent_error(r["distance_m"], p["distance_m"]),
                predicted_energy_kJ=_num(p["energy_J"], 1e-3), simulated_energy_kJ=_num(r["energy_J"], 1e-3),
                energy_error_pct=percent_error(r["energy_J"], p["energy_J"]),
                predicted_duration_s=_num(p["duration_s"]), simulated_duration_s=_num(r["duration_s"]),
                least_room_m=least_room(r, (obstacles or {}).get(scenario)))
            track = cross_track(r)
            if track:
                row.update(cross_track_p95_m=track[0], cross_track_max_m=track[1])
            if cost == "energy" and saving is not None:
                row.update(energy_saving_kJ=saving[0], energy_saving_pct=saving[1])
            rows.append(row)
    return rows


def _fmt(value, digits=2, signed=False):
    if value is None:
        return "–"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, int):
        return str(value)
    return ("%+.*f" if signed else "%.*f") % (digits, value)


def write_csv(rows, path):
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=CSV_COLUMNS)
        w.writeheader()
        for row in rows:
            w.writerow({k: ("" if v is None else (round(v, 6) if isinstance(v, float) else v))
                        for k, v in row.items()})


TABLE_TITLES = {"gap": "Gap scenario (the paper's Table III, Fig. 8)",
                "scattered": "Scattered scenario (the paper's Table IV, Fig. 9)"}


def markdown(rows, runs, scenarios, figures=None):
    """The results as markdown: per scenario one table in the shape of Tables III/IV."""
    by_run = {(r["scenario"], r["cost"]): r for r in rows}
    lines = ["# Navigation results", "",
             "SBMPO's prediction (plan) against the simulated execution through the launched stack "
             "(`navigate.launch`, SBMPC tracker, Bullet simulator). Errors are (simulated − predicted) "
             "/ predicted.", ""]
    for scenario in scenarios:
        e, d = by_run[(scenario, "energy")], by_run[(scenario, "distance")]
        lines += ["## " + TABLE_TITLES.get(scenario, scenario + " scenario"), "",
                  "| cost function | energy: SBMPO | energy: simulated | distance: SBMPO | distance: simulated |",
                  "|---|---:|---:|---:|---:|"]

        def pair(pred_key, sim_key, digits):
            return [_fmt(e[pred_key], digits), _fmt(e[sim_key], digits),
                    _fmt(d[pred_key], digits), _fmt(d[sim_key], digits)]
        table = [("Distance [m]", pair("predicted_distance_m", "simulated_distance_m", 2)),
                 ("Energy [kJ]", pair("predicted_energy_kJ", "simulated_energy_kJ", 2)),
                 ("Duration [s]", pair("predicted_duration_s", "simulated_duration_s", 1)),
                 ("Planning time [ms]", [_fmt(e["planning_time_ms"], 1), "", _fmt(d["planning_time_ms"], 1), ""]),
                 ("Distance error [%]", ["", _fmt(e["distance_error_pct"], 1, True),
                                         "", _fmt(d["distance_error_pct"], 1, True)]),
                 ("Energy error [%]", ["", _fmt(e["energy_error_pct"], 1, True),
                                       "", _fmt(d["energy_error_pct"], 1, True)]),
                 ("Reached goal", ["", _fmt(e["reached_goal"]), "", _fmt(d["reached_goal"])]),
                 ("Collisions", ["", _fmt(e["collisions"]), "", _fmt(d["collisions"])]),
                 ("Fell", ["", _fmt(e["fell"]), "", _fmt(d["fell"])]),
                 ("Cross-track error p95 / max [m]",
                  ["", "%s / %s" % (_fmt(e["cross_track_p95_m"]), _fmt(e["cross_track_max_m"])),
                   "", "%s / %s" % (_fmt(d["cross_track_p95_m"]), _fmt(d["cross_track_max_m"]))]),
                 ("Least room to obstacles [m]", ["", _fmt(e["least_room_m"]), "", _fmt(d["least_room_m"])]),
                 ("Strides / replans / corrections",
                  ["", "%s / %s / %s" % (_fmt(e["strides"]), _fmt(e["replans"]), _fmt(e["corrections"])),
                   "", "%s / %s / %s" % (_fmt(d["strides"]), _fmt(d["replans"]), _fmt(d["corrections"]))])]
        for label, cells in table:
            lines.append("| %s | %s |" % (label, " | ".join(cells)))
        lines.append("")
        saving = energy_saving(runs, scenario)
        if saving is None:
            lines.append("Simulated energy saving of the energy plan: not available (a run failed).")
        elif saving[0] >= 0.0:
            lines.append("Simulated energy saved by the energy plan over the distance plan: **%.2f kJ (%.1f %%)**."
                         % saving)
        else:
            lines.append("The energy plan spent **%.2f kJ (%.1f %%) more** simulated energy than the distance plan."
                         % (-saving[0], -saving[1]))
        for row in (e, d):
            note = detour_text(scenario, row)
            if note:
                lines += ["", "Note: " + note + "."]
        for row in (e, d):
            if row["status"] != "ok":
                run = runs[(scenario, row["cost"])]
                why = run["error"] if run["result"] is None else failure_text(run["result"])
                lines.append("")
                lines.append("**FAILED: %s/%s**: %s" % (scenario, row["cost"], why))
        if figures and scenario in figures:
            lines += ["", "![%s: planned strides (dots) and executed paths (lines)](%s)"
                      % (scenario, figures[scenario])]
        lines.append("")
    return "\n".join(lines)


# --------------------------------------------------------------------------- figures

def plot_scenario(scenario, runs, out, occupancy=None):
    """A Figs. 8/9 style PNG: obstacles, planned strides as dots and executed paths as lines, the
    energy plan cyan and the distance plan red, start and goal.

    occupancy: optional (data rows bottom-up as a 2-D list/array 0..100, resolution, origin_x,
    origin_y) drawn under the obstacles, for scenarios given as a map.
    """
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Circle, Polygon

    x0, x1, y0, y1 = figure_extent(scenario, runs)
    # 9 in wide, as tall as the extent needs (plus title, labels), within 4..9 in.
    fig, ax = plt.subplots(figsize=(9.0, min(9.0, max(4.0, 8.0 * (y1 - y0) / (x1 - x0) + 1.2))), dpi=120)
    if occupancy is not None:
        import numpy as np
        data, res, ox, oy = occupancy
        grid = np.asarray(data, dtype=float)
        ax.imshow(np.where(grid > 50, 1.0, 0.0), cmap="Greys", origin="lower", vmin=0.0, vmax=1.6,
                  extent=(ox, ox + grid.shape[1] * res, oy, oy + grid.shape[0] * res), zorder=0)
    for o in scenario["obstacles"]:
        if o["type"] == "cylinder":
            ax.add_patch(Circle((o["x"], o["y"]), o["radius"], color="0.35", zorder=1))
        else:
            ax.add_patch(Polygon(box_corners(o), closed=True, color="0.35", zorder=1))
    start, goal = scenario["start"], scenario["goal"]
    ax.add_patch(Circle((goal["x"], goal["y"]), goal.get("tolerance", 0.5), fill=False, ls="--",
                        color="black", zorder=2))
    ax.plot([start["x"]], [start["y"]], marker="^", color="black", ms=8, ls="none", zorder=5, label="start")
    ax.plot([goal["x"]], [goal["y"]], marker="*", color="black", ms=11, ls="none", zorder=5, label="goal")
    name = scenario["name"]
    for cost in COSTS:
        entry = runs.get((name, cost), {})
        r = entry.get("result")
        if r is None:
            continue
        colour = COLOURS[cost]
        if r["planned"]:
            px, py = zip(*[(p[0], p[1]) for p in r["planned"]])
            ax.plot(px, py, ls="none", marker="o", ms=3.0, color=colour, zorder=3,
                    label="%s plan (SBMPO strides)" % cost)
        if r["executed"]:
            ex, ey = zip(*[(p[0], p[1]) for p in r["executed"]])
            ax.plot(ex, ey, lw=1.8, color=colour, zorder=4,
                    label="%s executed: %.2f m, %.1f kJ" % (cost, r["distance_m"], r["energy_J"] / 1000.0))
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.grid(True, lw=0.3, color="0.85")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title("%s: distance-based (red) and energy-based (cyan) trajectories" % name)
    ax.legend(loc="upper left", fontsize=7, framealpha=0.9)
    fig.tight_layout()
    fig.savefig(out)
    plt.close(fig)
    return out
