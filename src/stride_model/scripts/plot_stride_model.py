#!/usr/bin/python3
"""Plots of a stride model training run, from the CSVs `train --plot-dir DIR` writes.

  DIR/fig7_training_curve.png   MSE per epoch on train/validation/test (as the paper's Fig. 7)
  DIR/fig5_relationships.png    data vs model over the control domain (the Fig. 5 relationships:
                                P vs omega, v vs omega, v vs P, one colour per frequency)

Usage: plot_stride_model.py DIR
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_rows(path):
    with open(path, newline="") as f:
        return [r for r in csv.DictReader(line for line in f if not line.startswith("#"))]


def best_epoch(path):
    with open(path) as f:
        for line in f:
            if line.startswith("# best_epoch="):
                return int(line.split("=", 1)[1])
    return None


def plot_curve(d):
    rows = read_rows(d + "/training_curve.csv")
    epochs = [int(r["epoch"]) for r in rows]
    fig, ax = plt.subplots(figsize=(6, 4.2))
    for key, label in (("train_mse", "Train"), ("validation_mse", "Validation"), ("test_mse", "Test")):
        values = [float(r[key]) for r in rows]
        ax.semilogy(epochs, values, label=label)
    best = best_epoch(d + "/training_curve.csv")
    if best is not None:
        ax.axvline(best, color="0.5", linestyle=":", label="Best (epoch %d)" % best)
    ax.set_xlabel("Epoch")
    ax.set_ylabel("Mean squared error (normalised outputs)")
    ax.set_title("Levenberg-Marquardt training")
    ax.legend()
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(d + "/fig7_training_curve.png", dpi=110)
    plt.close(fig)


def plot_relationships(d):
    samples = read_rows(d + "/samples.csv")
    grid = read_rows(d + "/model_grid.csv")
    freqs = sorted({float(r["f"]) for r in grid})
    cmap = plt.get_cmap("viridis")
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.5))
    panels = (("omega", "power", "angular velocity ω [rad/s]", "power P [W]"),
              ("omega", "vx", "angular velocity ω [rad/s]", "forward velocity v [m/s]"),
              ("power", "vx", "power P [W]", "forward velocity v [m/s]"))
    for i, f in enumerate(freqs):
        colour = cmap(i / max(1, len(freqs) - 1))
        near = [r for r in samples if abs(float(r["f"]) - f) < 0.05]
        line = [r for r in grid if float(r["f"]) == f]
        for ax, (xk, yk, _, _) in zip(axes, panels):
            ax.scatter([float(r[xk]) for r in near], [float(r[yk]) for r in near], s=3, alpha=0.25, color=colour)
            ax.plot([float(r[xk]) for r in line], [float(r[yk]) for r in line], color=colour, linewidth=2,
                    label="f = %g Hz" % f)
    for ax, (_, _, xl, yl) in zip(axes, panels):
        ax.set_xlabel(xl)
        ax.set_ylabel(yl)
        ax.grid(True, alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle("Strides (dots) and model over dy in the domain (lines)")
    fig.tight_layout()
    fig.savefig(d + "/fig5_relationships.png", dpi=90)
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        sys.stderr.write("usage: plot_stride_model.py DIR\n")
        return 2
    d = sys.argv[1]
    plot_curve(d)
    plot_relationships(d)
    sys.stderr.write("plot_stride_model: wrote %s/fig7_training_curve.png and %s/fig5_relationships.png\n" % (d, d))
    return 0


if __name__ == "__main__":
    sys.exit(main())
