#!/usr/bin/env python3
"""Fits the energy of command changes that the steady-stride model does not see.

    fit_transients.py --bag strides.bag [--bag ...] [--model MODEL.json] [--settling] [--json]
    fit_transients.py --bag gaits.bag --gaits [--settle 5] [--json]

A new (f, DY) takes effect at a stride boundary and the gait needs about two strides to settle:
those strides spend more (or less) than the model predicts for their control. Over every
change of command inside a run (start-up strides excluded), this regresses the excess energy of
the two strides after the change, E - P_model(f, DY) * t summed, on |df| and |dDY| (least
squares through the origin: no change, no excess), and reports the start-up excess (the flagged
start-up strides of each run against the model). The planner's transition_energy_per_hz
(sbmpo_planner config/sbmpo.yaml) is the |df| coefficient. Strides of one run follow each other in
the bag (collect's order); a run begins where the stride index does not increase. With --settling
it also prints how the power of the strides after a change settles: the mean and RMS of
(measured - model) mean power by StrideReport.strides_since_change (0, 1, ..., 5 and more),
start-up strides apart; train's settle_strides leaves out the first ones.

With --gaits it prices the switches between gaits instead (collect_gaits.yaml's random runs): for
every switch of gait inside a run, the excess energy of the --settle strides that follow (fewer when
the next command comes sooner), each stride against the installed model of its own gait, averaged
per ordered pair of gaits (docs/gaits.md "Switching costs").
"""
import argparse
import json
import sys

import numpy as np
import rosbag
import rospkg


class Mlp(object):
    """The model file's network (stride_model/mlp format 1): logistic hidden layers, linear output."""

    def __init__(self, path):
        with open(path) as fh:
            m = json.load(fh)
        if m.get("format") != "stride_model/mlp" or m.get("outputs") != ["omega", "vx", "vy", "power"]:
            raise ValueError("%s: not a stride_model/mlp model with outputs omega, vx, vy, power" % path)
        self.layers = [(np.array(l["W"], dtype=float), np.array(l["b"], dtype=float)) for l in m["weights"]]
        self.x_off = np.array(m["input_normalization"]["offset"])
        self.x_scale = np.array(m["input_normalization"]["scale"])
        self.y_off = np.array(m["output_normalization"]["offset"])
        self.y_scale = np.array(m["output_normalization"]["scale"])
        d = m["domain"]
        self.gait = d.get("gait", "trot")
        p = m["inputs"][1]  # the gait's parameter: dy, yaw or lateral
        self.lo = np.array([d["f_min"], d[p + "_min"]])
        self.hi = np.array([d["f_max"], d[p + "_max"]])

    def power(self, f, dy):
        x = (np.clip([f, dy], self.lo, self.hi) - self.x_off) / self.x_scale
        for i, (w, b) in enumerate(self.layers):
            x = w.dot(x) + b
            if i + 1 < len(self.layers):
                x = 1.0 / (1.0 + np.exp(-x))
        return float(x[3] * self.y_scale[3] + self.y_off[3])


def read_runs(bags):
    runs = []
    for path in bags:
        previous = None
        try:
            with rosbag.Bag(path) as bag:
                for _, msg, _ in bag.read_messages(topics=["/llama/stride"]):
                    if previous is None or msg.index <= previous:
                        runs.append([])
                    runs[-1].append(msg)
                    previous = msg.index
        except (rosbag.ROSBagException, OSError) as e:
            raise ValueError("cannot read bag %s: %s" % (path, e))
    return runs


GAITS = ["trot", "turn", "sidestep"]  # llama_msgs/GaitCommand's TROT, TURN, SIDESTEP
PARAMETER = ["dy", "yaw", "lateral"]


def gait_switches(runs, settle):
    """Excess energy [J] of the strides after each switch of gait, per (from, to) pair."""
    share = rospkg.RosPack().get_path("stride_model") + "/models/"
    models = [Mlp(share + name) for name in ("default.json", "turn.json", "sidestep.json")]
    pairs = {}
    for run in runs:
        def excess(st):
            return st.energy - models[st.gait].power(st.f, getattr(st, PARAMETER[st.gait])) * st.duration
        for i in range(1, len(run)):
            a, b = run[i - 1], run[i]
            if b.startup or a.gait == b.gait or b.gait >= len(GAITS) or a.gait >= len(GAITS):
                continue
            window = [run[i]]
            for st in run[i + 1:i + settle]:
                if st.strides_since_change == 0:
                    break  # the next command: its own change
                window.append(st)
            pairs.setdefault((GAITS[a.gait], GAITS[b.gait]), []).append(sum(excess(st) for st in window))
    return [{"from": f, "to": t, "switches": len(v), "mean_excess_J": float(np.mean(v)), "sd_J": float(np.std(v))}
            for (f, t), v in sorted(pairs.items())]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[1])
    ap.add_argument("--bag", action="append", required=True, help="stride bag (repeatable)")
    ap.add_argument("--model", help="stride model (default: the installed default model)")
    ap.add_argument("--settling", action="store_true", help="power residual by strides since the last change")
    ap.add_argument("--gaits", action="store_true", help="the energy of switching between gaits, per pair of gaits")
    ap.add_argument("--settle", type=int, default=5, help="with --gaits: strides after a switch counted (default 5)")
    ap.add_argument("--json", action="store_true", help="print the result as JSON")
    args = ap.parse_args()
    if args.gaits:
        if args.settle < 1:
            sys.stderr.write("fit_transients: error: --settle must be at least 1\n")
            return 1
        try:
            switches = gait_switches(read_runs(args.bag), args.settle)
        except (ValueError, OSError, KeyError) as e:
            sys.stderr.write("fit_transients: error: %s\n" % e)
            return 1
        if not switches:
            sys.stderr.write("fit_transients: error: no switch of gait in %s (collect_gaits.yaml's random runs have them)\n"
                             % ", ".join(args.bag))
            return 1
        if args.json:
            print(json.dumps({"settle_strides": args.settle, "gait_switches": switches}, indent=1))
        else:
            for p in switches:
                print("fit_transients: %-8s -> %-8s %4d switches: %+7.1f J over the model (sd %.1f J)"
                      % (p["from"], p["to"], p["switches"], p["mean_excess_J"], p["sd_J"]))
        return 0
    model_path = args.model or rospkg.RosPack().get_path("stride_model") + "/models/default.json"
    try:
        model = Mlp(model_path)
        runs = read_runs(args.bag)
    except (ValueError, OSError, KeyError) as e:
        sys.stderr.write("fit_transients: error: %s\n" % e)
        return 1
    changes, excess, startup, start_f, start_excess = [], [], [], [], []
    for run in runs:
        ex = [s.energy - model.power(s.f, s.dy) * s.duration for s in run]
        if any(s.startup for s in run):
            startup.append(sum(e for e, s in zip(ex, run) if s.startup))
            # The start from a stand as a plan sees it: the two strides after the flagged ones.
            first = max(i for i, s in enumerate(run) if s.startup) + 1
            if first + 1 < len(run):
                start_f.append(run[first].f)
                start_excess.append(ex[first] + ex[first + 1])
        for i in range(1, len(run) - 1):
            a, b = run[i - 1], run[i]
            if b.startup or (a.f == b.f and a.dy == b.dy):
                continue
            changes.append((abs(b.f - a.f), abs(b.dy - a.dy)))
            excess.append(ex[i] + ex[i + 1])
    if len(changes) < 10:
        sys.stderr.write("fit_transients: error: only %d command changes in %s; need 10 or more (collect's random runs)\n"
                         % (len(changes), ", ".join(args.bag)))
        return 1
    # Least squares through the origin: a start to f costs start_energy_per_hz * f beyond the model.
    start_per_hz = float(np.dot(start_f, start_excess) / np.dot(start_f, start_f)) if start_f else None
    x, y = np.array(changes), np.array(excess)
    coef = np.linalg.lstsq(x, y, rcond=None)[0]
    per_hz = np.linalg.lstsq(x[:, :1], y, rcond=None)[0][0]
    result = {"runs": len(runs), "changes": len(changes), "mean_excess_J": float(y.mean()),
              "per_hz_and_dy_J": [float(coef[0]), float(coef[1])], "transition_energy_per_hz": float(per_hz),
              "startup_excess_J": float(np.mean(startup)) if startup else None,
              "startup_excess_sd_J": float(np.std(startup)) if startup else None,
              "start_energy_per_hz": start_per_hz, "starts": len(start_f), "model": model_path}
    if args.settling:
        buckets = {}
        for run in runs:
            for st in run:
                if not st.startup:
                    buckets.setdefault(min(st.strides_since_change, 5), []).append(st.mean_power - model.power(st.f, st.dy))
        result["settling"] = [{"strides_since_change": k, "strides": len(v), "mean_W": float(np.mean(v)),
                               "rms_W": float(np.sqrt(np.mean(np.square(v))))} for k, v in sorted(buckets.items())]
    if args.json:
        print(json.dumps(result, indent=1))
    else:
        print("fit_transients: %d runs, %d command changes; excess of the two strides after a change: mean %.1f J"
              % (len(runs), len(changes), y.mean()))
        print("fit_transients: excess = %.1f J/Hz |df| + %.1f J |dDY|; |df| alone: %.1f J/Hz"
              % (coef[0], coef[1], per_hz))
        if startup:
            print("fit_transients: start-up strides: %.0f J above the model per start (sd %.0f J, %d runs)"
                  % (np.mean(startup), np.std(startup), len(startup)))
        if start_f:
            print("fit_transients: the two strides after the start-up ones: %.0f J above the model on average"
                  " (%d starts); per Hz of the first stride's f: %.1f J/Hz" % (np.mean(start_excess), len(start_f), start_per_hz))
        for b in result.get("settling", []):
            print("fit_transients: %s strides since a change: %5d strides, power %+7.1f W above the model (RMS %.1f W)"
                  % ("%d" % b["strides_since_change"] if b["strides_since_change"] < 5 else "5+",
                     b["strides"], b["mean_W"], b["rms_W"]))
        print("transition_energy_per_hz: %.1f" % per_hz)
        if start_f:
            print("start_energy_per_hz: %.1f" % start_per_hz)
    return 0


if __name__ == "__main__":
    sys.exit(main())
