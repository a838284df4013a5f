#!/usr/bin/python3
"""Draws the experiments' figures in the thesis's style from DIR/plots.json and DIR/series_*.csv (issue 11).

usage: plot.py DIR [DIR ...]   (each DIR, or any directory below it, holding a plots.json)
"axes": six stacked axes x, y, z (mm), alpha, beta, gamma (deg) against time, measured solid, reference dashed;
for a step experiment a seventh panel zooms on the first step, with its rise and 2 % settling times.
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


def first_step(t, ref):
    """Index of the first sample where the reference jumps (a step: one sample's change of a third of its range)."""
    span = max(ref) - min(ref)
    if span <= 0:
        return None
    for i in range(1, len(ref)):
        if abs(ref[i] - ref[i - 1]) > span / 3:
            return i
    return None


def step_metrics(t, measured, ref, i):
    """10-90 % rise time and 2 % settling time (s) of the step at sample i, from the measured response."""
    before, after = ref[i - 1], ref[i]
    size = after - before
    if size == 0:
        return None, None
    frac = [(m - before) / size for m in measured[i:]]
    ts = t[i:]
    t10 = next((ts[k] for k, f in enumerate(frac) if f >= 0.1), None)
    t90 = next((ts[k] for k, f in enumerate(frac) if f >= 0.9), None)
    rise = t90 - t10 if t10 is not None and t90 is not None else None
    settle = None
    for k in range(len(frac) - 1, -1, -1):
        if abs(frac[k] - 1) > 0.02:
            settle = ts[k + 1] - t[i] if k + 1 < len(ts) else None
            break
    return rise, settle


def plot_step_zoom(ax, runs):
    """The first step of the axis whose reference steps most, zoomed in, with its rise and settling times."""
    label, c = runs[0]
    t = [v - c["time_s"][0] for v in c["time_s"]]
    best = None
    for name, ylabel, k in AXES:
        ref = c["ref_used_" + name] if name == "z_m" else c["ref_" + name]
        i = first_step(t, ref)
        if i is not None and (best is None or abs(ref[i] - ref[i - 1]) * k > best[0]):
            best = (abs(ref[i] - ref[i - 1]) * k, name, ylabel, k, i, ref)
    if best is None:
        ax.set_visible(False)
        return
    _, name, ylabel, k, i, ref = best
    lo, hi = t[i] - 0.02, t[i] + 0.25
    idx = [j for j in range(len(t)) if lo <= t[j] <= hi]
    measured = c["measured_" + name]
    ax.plot([t[j] for j in idx], [measured[j] * k for j in idx], lw=1.0, label="measured")
    ax.plot([t[j] for j in idx], [ref[j] * k for j in idx], lw=1.0, ls="--", label="reference")
    end = idx[-1] + 1 if idx else len(t)
    rise, settle = step_metrics(t[:end], measured[:end], ref[:end], i)
    text = "zoom on the first step of " + ylabel
    if rise is not None:
        text += f": rise (10-90 %) {rise * 1e3:.0f} ms"
    if settle is not None:
        text += f", 2 % settling {settle * 1e3:.0f} ms"
        ax.axvline(t[i] + settle, color="grey", lw=0.6, ls=":")
    ax.set_title(text, fontsize=8)
    ax.set_ylabel(ylabel)
    ax.set_xlabel("time (s)")
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=7, loc="best")


def plot_axes(runs, title, out, zoom_step=False):
    rows = 7 if zoom_step else 6
    fig = plt.figure(figsize=(7.5, 11.5 if zoom_step else 10))
    grid = fig.add_gridspec(rows, 1, height_ratios=[1] * 6 + ([1.6] if zoom_step else []))
    axs = [fig.add_subplot(grid[0])]
    axs += [fig.add_subplot(grid[r], sharex=axs[0]) for r in range(1, 6)]
    for label, c in runs:
        t = [v - c["time_s"][0] for v in c["time_s"]]
        for ax, (name, ylabel, k) in zip(axs, AXES):
            ref = "ref_used_" + name if name == "z_m" else "ref_" + name
            line, = ax.plot(t, [v * k for v in c["measured_" + name]], lw=0.8,
                            label=f"{label} measured" if len(runs) > 1 else "measured")
            ax.plot(t, [v * k for v in c[ref]], lw=0.8, ls="--", color=line.get_color(), alpha=0.7,
                    label=f"{label} reference" if len(runs) > 1 else "reference")
            ax.set_ylabel(ylabel)
            ax.grid(True, lw=0.3)
    axs[5].set_xlabel("time (s)")
    for ax in axs[:5]:
        ax.tick_params(labelbottom=False)
    axs[0].set_title(title, fontsize=10)
    axs[0].legend(fontsize=7, loc="best")
    if zoom_step:
        plot_step_zoom(fig.add_subplot(grid[6]), runs)
    fig.tight_layout()
    fig.savefig(out, dpi=90)
    plt.close(fig)


def plot_xy(runs, title, out):
    fig, ax = plt.subplots(figsize=(6.5, 6))
    for label, c in runs:
        line, = ax.plot([v * 1e3 for v in c["measured_x_m"]], [v * 1e3 for v in c["measured_y_m"]], lw=0.8,
                        label=f"{label} measured" if len(runs) > 1 else "measured")
        ax.plot([v * 1e3 for v in c["ref_x_m"]], [v * 1e3 for v in c["ref_y_m"]], lw=0.8, ls="--", color=line.get_color(),
                alpha=0.7, label=f"{label} reference" if len(runs) > 1 else "reference")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, lw=0.3)
    ax.set_title(title + " (measured solid, reference dashed)", fontsize=10)
    ax.legend(fontsize=7, loc="best")
    fig.tight_layout()
    fig.savefig(out, dpi=90)
    plt.close(fig)


def plot_dir(d):
    with open(os.path.join(d, "plots.json")) as f:
        plots = json.load(f)
    drawn = 0
    for n, p in enumerate(plots, 1):
        print(f"plot: {d}: {n}/{len(plots)} {p['file']}", file=sys.stderr, flush=True)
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
        if p["kind"] == "xy":
            plot_xy(runs, title, os.path.join(d, p["file"]))
        else:
            plot_axes(runs, title, os.path.join(d, p["file"]), zoom_step=p["experiment"].startswith("step"))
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
