#!/usr/bin/python3
"""Turns a dronecourse-sitl --log CSV into PNG pictures.

usage: scripts/plot_log.py RUN.csv [OUT_PREFIX]   (Debian python3 with python3-matplotlib)

Writes OUT_PREFIX-topview.png (north up, east right: vehicle truth and estimate, waypoints,
platform, truck path), OUT_PREFIX-altitude.png (height above the take-off point, truth and
estimate, with the mission phase) and OUT_PREFIX-tracking.png (distance between the filtered
truck estimate and the truck's true position, over time).
"""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"plot_log: {path} has no data rows")
    cols = {k: [] for k in rows[0].keys()}
    for r in rows:
        for k, v in r.items():
            try:
                cols[k].append(float(v))
            except (TypeError, ValueError):
                cols[k].append(math.nan)
    return cols


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    path = sys.argv[1]
    prefix = sys.argv[2] if len(sys.argv) > 2 else path.rsplit(".", 1)[0]
    c = load(path)
    need = ["t_s", "x", "y", "z", "est_x", "est_y", "est_z"]
    missing = [k for k in need if k not in c]
    if missing:
        sys.exit(f"plot_log: {path} lacks columns {missing}")
    t = c["t_s"]

    fig, ax = plt.subplots(figsize=(7, 8))
    ax.plot(c["y"], c["x"], label="vehicle (truth)", lw=1.2)
    ax.plot(c["est_y"], c["est_x"], label="vehicle (estimate)", lw=0.8, ls="--")
    if "truck_x" in c:
        ax.plot(c["truck_y"], c["truck_x"], label="truck", lw=0.8, color="tab:red", alpha=0.7)
    for i in range(1, 10):
        kx, ky = f"wp{i}_x", f"wp{i}_y"
        if kx in c and not math.isnan(c[kx][0]):
            ax.add_patch(plt.Circle((c[ky][0], c[kx][0]), 2.0, fill=False, color="tab:green"))
            ax.annotate(f"WP{i}", (c[ky][0], c[kx][0]), textcoords="offset points", xytext=(5, 5))
    if "platform_x" in c and not math.isnan(c["platform_x"][0]):
        px, py = c["platform_x"][0], c["platform_y"][0]
        ax.add_patch(plt.Rectangle((py - 1, px - 1), 2, 2, fill=True, alpha=0.4, color="tab:brown", label="platform"))
    ax.set_xlabel("east (m)")
    ax.set_ylabel("north (m)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    ax.set_title("top view")
    fig.tight_layout()
    fig.savefig(prefix + "-topview.png", dpi=110)

    fig, ax = plt.subplots(figsize=(9, 4))
    ax.plot(t, [-z for z in c["z"]], label="height (truth)")
    ax.plot(t, [-z for z in c["est_z"]], label="height (estimate)", ls="--")
    if "sonar_m" in c:
        ax.plot(t, c["sonar_m"], label="sonar reading", lw=0.6, alpha=0.6)
    if "phase" in c:
        ax2 = ax.twinx()
        ax2.step(t, c["phase"], where="post", color="gray", lw=0.8, alpha=0.6)
        ax2.set_ylabel("mission phase")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("m")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper left", fontsize=8)
    ax.set_title("altitude")
    fig.tight_layout()
    fig.savefig(prefix + "-altitude.png", dpi=110)

    if "trk_x" in c and "truck_x" in c:
        err = []
        for k in range(len(t)):
            dx = c["trk_x"][k] - c["truck_x"][k]
            dy = c["trk_y"][k] - c["truck_y"][k]
            dz = c["trk_z"][k] - c["truck_z"][k]
            err.append(math.sqrt(dx * dx + dy * dy + dz * dz))
        fig, ax = plt.subplots(figsize=(9, 4))
        ax.plot(t, err, label="|estimate - truth|")
        ax.set_xlabel("time (s)")
        ax.set_ylabel("tracking error (m)")
        ax.set_yscale("log")
        ax.grid(True, alpha=0.3)
        ax.set_title("truck tracking error")
        fig.tight_layout()
        fig.savefig(prefix + "-tracking.png", dpi=110)
    print(f"plot_log: wrote {prefix}-topview.png, {prefix}-altitude.png" +
          (f", {prefix}-tracking.png" if "trk_x" in c else ""))


if __name__ == "__main__":
    main()
