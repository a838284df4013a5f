#!/usr/bin/python3
"""Draws the experiments' figures in the thesis's style from DIR/plots.json and DIR/series_*.csv (issue 11).

usage: plot.py DIR [DIR ...]   (each DIR, or any directory below it, holding a plots.json)
"axes": six stacked axes x, y, z (mm), alpha, beta, gamma (deg) against time, measured solid, reference dashed.
"xy": the x-y view of the measured path over the reference, equal axes.
Uses Debian's python3-matplotlib (Agg backend: no display needed).
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

AXES = [("x_m", "x (mm)", 1e3), ("y_m", "y (mm)", 1e3), ("z_m", "z (mm)", 1e3),
        ("alpha_rad", "α (deg)", 57.29577951308232), ("beta_rad", "β (deg)", 57.29577951308232),
        ("gamma_rad", "γ (deg)", 57.29577951308232)]
MAX_POINTS = 6000  # per line: a 1 kHz record of minutes is thinned for the figure only


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    step = max(1, len(rows) // MAX_POINTS)
    rows = rows[::step]
    cols = {k: [float(r[k]) for r in rows] for k in rows[0]} if rows else {}
    return cols


def plot_axes(runs, title, out):
    fig, axs = plt.subplots(6, 1, figsize=(7.5, 10), sharex=True)
    for label, c in runs:
        t = [v - c["time_s"][0] for v in c["time_s"]]
        for ax, (name, ylabel, k) in zip(axs, AXES):
            ref = "ref_used_" + name if name == "z_m" else "ref_" + name
            line, = ax.plot(t, [v * k for v in c["measured_" + name]], lw=0.8, label=label)
            ax.plot(t, [v * k for v in c[ref]], lw=0.8, ls="--", color=line.get_color(), alpha=0.7)
            ax.set_ylabel(ylabel)
            ax.grid(True, lw=0.3)
    axs[-1].set_xlabel("time (s)")
    axs[0].set_title(title, fontsize=10)
    if len(runs) > 1:
        axs[0].legend(fontsize=7, loc="best")
    fig.tight_layout()
    fig.savefig(out, dpi=90)
    plt.close(fig)


def plot_xy(runs, title, out):
    fig, ax = plt.subplots(figsize=(6.5, 6))
    for label, c in runs:
        line, = ax.plot([v * 1e3 for v in c["measured_x_m"]], [v * 1e3 for v in c["measured_y_m"]], lw=0.8, label=label)
        ax.plot([v * 1e3 for v in c["ref_x_m"]], [v * 1e3 for v in c["ref_y_m"]], lw=0.8, ls="--", color=line.get_color(), alpha=0.7)
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, lw=0.3)
    ax.set_title(title + " (measured solid, reference dashed)", fontsize=10)
    if len(runs) > 1:
        ax.legend(fontsize=7, loc="best")
    fig.tight_layout()
    fig.savefig(out, dpi=90)
    plt.close(fig)


def plot_dir(d):
    with open(os.path.join(d, "plots.json")) as f:
        plots = json.load(f)
    drawn = 0
    for p in plots:
        runs = []
        for label in p["series"]:
            path = os.path.join(d, "series_" + label + ".csv")
            if os.path.exists(path):
                runs.append((label, read(path)))
        runs = [r for r in runs if r[1]]
        if not runs:
            print(f"plot: {d}: no series for {p['file']}", file=sys.stderr)
            continue
        title = f"{p['experiment']} on {p['installation']}: {p['title']}"
        (plot_xy if p["kind"] == "xy" else plot_axes)(runs, title, os.path.join(d, p["file"]))
        drawn += 1
    return drawn


def main(argv):
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    total = 0
    for root in argv[1:]:
        for d, _, files in os.walk(root):
            if "plots.json" in files:
                total += plot_dir(d)
    print(f"plot: {total} figures", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
