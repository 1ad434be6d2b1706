#!/usr/bin/env python3
"""Plots a gait_sweep directory: Fig. 4-style COM trajectories and the three Fig. 5 plots.

Usage: plot_gait_sweep.py DIR [--traj-seconds 10]

Reads DIR/sweep.csv and DIR/trajectories.csv (written by gait_sweep). For a trot sweep it writes
DIR/fig4_trajectories.png, DIR/fig5a_power_vs_omega.png, DIR/fig5b_speed_vs_omega.png and
DIR/fig5c_speed_vs_power.png; for a turn or sidestep sweep DIR/GAIT_trajectories.png,
DIR/GAIT_response.png (yaw rate or lateral speed against the gait's parameter) and
DIR/GAIT_power.png (power against that response).
"""
import argparse
import csv
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_csv(path):
    with open(path) as fh:
        return [{k: (v if k == "gait" else float(v)) for k, v in row.items()} for row in csv.DictReader(fh)]


# Per gait: the parameter's label, the response's key and label.
GAITS = {
    "trot": ("turn gain DY [-]", "yaw_rate_radps", "yaw rate ω [rad/s]"),
    "turn": ("toe sweep rotation yaw [rad]", "yaw_rate_radps", "yaw rate ω [rad/s]"),
    "sidestep": ("lateral toe sweep [m]", "lateral_speed_mps", "lateral speed [m/s]"),
}


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dir")
    ap.add_argument("--traj-seconds", type=float, default=10.0,
                    help="trajectory length shown in the Fig. 4 plot (the paper's runs: 10 s)")
    args = ap.parse_args(argv)
    try:
        runs = read_csv(os.path.join(args.dir, "sweep.csv"))
        traj = read_csv(os.path.join(args.dir, "trajectories.csv"))
    except (OSError, ValueError, KeyError) as e:
        sys.exit("plot_gait_sweep.py: %s" % e)
    gaits = {r["gait"] for r in runs}
    if len(gaits) != 1 or not gaits <= set(GAITS):
        sys.exit("plot_gait_sweep.py: %s: expected the runs of one of %s" % (args.dir, ", ".join(GAITS)))
    gait = gaits.pop()
    value_label, response_key, response_label = GAITS[gait]
    freqs = sorted({r["f"] for r in runs})
    gains = sorted({r["value"] for r in runs})
    colours = plt.get_cmap("viridis")
    fcol = {f: colours(i / max(1, len(freqs) - 1)) for i, f in enumerate(freqs)}
    dmax = max(abs(d) for d in gains) or 1.0
    dcmap = plt.get_cmap("coolwarm")

    # Fig. 4: COM (base_link) paths of the first traj-seconds, one panel per frequency.
    cols = 3
    rows = (len(freqs) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(3.6 * cols, 3.4 * rows), squeeze=False,
                             layout="constrained")
    for ax, f in zip(axes.flat, freqs):
        for d in gains:
            pts = [p for p in traj if p["f"] == f and p["value"] == d and p["t"] <= args.traj_seconds + 1e-9]
            if not pts:
                continue
            fell = any(r["fell"] for r in runs if r["f"] == f and r["value"] == d)
            ax.plot([p["x"] for p in pts], [p["y"] for p in pts], color=dcmap(0.5 + 0.5 * d / dmax),
                    lw=1.0, ls=":" if fell else "-")
        ax.set_title("f = %g Hz" % f, fontsize=10)
        ax.set_aspect("equal", adjustable="datalim")
        ax.grid(True, lw=0.3)
        ax.set_xlabel("x [m]", fontsize=8)
        ax.set_ylabel("y [m]", fontsize=8)
        ax.tick_params(labelsize=7)
    for ax in list(axes.flat)[len(freqs):]:
        ax.axis("off")
    sm = plt.cm.ScalarMappable(cmap=dcmap, norm=plt.Normalize(-dmax, dmax))
    fig.colorbar(sm, ax=axes, shrink=0.8, label=value_label)
    fig.suptitle("COM (base_link) trajectories, %g s runs: 1 s standing, straight, then %s"
                 % (args.traj_seconds, "turning" if gait == "trot" else gait), fontsize=10)
    fig.savefig(os.path.join(args.dir, "fig4_trajectories.png" if gait == "trot" else gait + "_trajectories.png"),
                dpi=80)
    plt.close(fig)

    up = [r for r in runs if not r["fell"]]

    def series_plot(name, xkey, ykey, xlabel, ylabel, title):
        fig, ax = plt.subplots(figsize=(5.6, 4.2))
        for f in freqs:
            pts = sorted((r for r in up if r["f"] == f), key=lambda r: r["value"])
            ax.plot([r[xkey] for r in pts], [r[ykey] for r in pts], "o-", ms=3.5, lw=0.8,
                    color=fcol[f], label="f = %g Hz" % f)
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.set_title(title, fontsize=10)
        ax.grid(True, lw=0.3)
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(os.path.join(args.dir, name), dpi=80)
        plt.close(fig)

    if gait != "trot":
        series_plot(gait + "_response.png", "value", response_key, value_label, response_label,
                    "%s: %s vs its parameter" % (gait, response_label.split(" [")[0]))
        series_plot(gait + "_power.png", response_key, "power_W", response_label, "mean power P [W]",
                    "%s: power vs %s" % (gait, response_label.split(" [")[0]))
        print("plot_gait_sweep.py: wrote 3 PNGs to %s" % args.dir)
        return
    series_plot("fig5a_power_vs_omega.png", "yaw_rate_radps", "power_W", "yaw rate ω [rad/s]",
                "mean power P [W]", "(a) power vs yaw rate")
    series_plot("fig5b_speed_vs_omega.png", "yaw_rate_radps", "forward_speed_mps", "yaw rate ω [rad/s]",
                "forward speed v [m/s]", "(b) forward speed vs yaw rate")
    series_plot("fig5c_speed_vs_power.png", "power_W", "forward_speed_mps", "mean power P [W]",
                "forward speed v [m/s]", "(c) forward speed vs power")
    print("plot_gait_sweep.py: wrote 4 PNGs to %s" % args.dir)


if __name__ == "__main__":
    main(sys.argv[1:])
