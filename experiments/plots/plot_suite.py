#!/usr/bin/env python3
"""Plots of an `oabench run` result folder (matplotlib only).

usage: plot_suite.py DIR [--max-scenes N]

Reads DIR/episodes.csv, DIR/summary.csv, the per-episode traces DIR/traces/*.csv and the scenes'
geometry DIR/scenes/*.json (both when the suite kept traces) and writes DIR/plots/:
  trajectories_<scene>.png  top (x-y) and side (x-z) views, every avoider overlaid on the
                            obstacles (dark: those reaching into the heights, resp. the y band,
                            the robots passed through)
  velocity_<scene>.png      v and w over time per avoider (as the thesis' figures 4.1-4.4)
  success_rates.png         success rate per scene family and avoider, with 95% Wilson intervals,
                            one panel per variant (sensor and motion law)
Trajectories and velocities: only the first repetition of the first variant of each
(scene, avoider), and the first N scenes (--max-scenes, default 12).
"""

import csv
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import scene_drawing  # noqa: E402
from result_files import number, read_csv  # noqa: E402


def safe_name(text):
    return re.sub(r"[^A-Za-z0-9._=-]+", "_", text).strip("_") or "scene"


def safe_file_name(key, extension):
    """The name experiments/suite_runner.cc gives a scene's file (SafeFileName there): safe
    characters kept, '_' elsewhere, and the top 32 bits of the key's FNV-1a 64 hash."""
    safe = set(b"abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-.=")
    name = "".join(chr(b) if b in safe else "_" for b in key.encode())
    h = 0xcbf29ce484222325
    for byte in key.encode():
        h = ((h ^ byte) * 0x100000001b3) & 0xFFFFFFFFFFFFFFFF
    return "%s-%08x%s" % (name, h >> 32, extension)


def load_scene(directory, scene):
    path = os.path.join(directory, "scenes", safe_file_name(scene, ".json"))
    return scene_drawing.load(path) if os.path.exists(path) else None


def read_trace(path):
    columns = {"time_s": [], "x_m": [], "y_m": [], "z_m": [], "speed_mps": [],
               "turn_rate_radps": []}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            for key in columns:
                columns[key].append(float(row[key]))
    return columns


def first_episodes_per_scene(episodes, max_scenes):
    """{scene: [(avoider, row)]} with the first variant's repetition 0, for the first scenes."""
    scenes = []
    chosen = {}
    first_variant = episodes[0]["variant"] if episodes else ""
    for row in episodes:
        if row["variant"] != first_variant or row["repetition"] != "0" or not row["trace_file"]:
            continue
        scene = row["scene"]
        if scene not in chosen:
            if len(scenes) >= max_scenes:
                continue
            scenes.append(scene)
            chosen[scene] = []
        chosen[scene].append((row["avoider"], row))
    return scenes, chosen


def plot_scene(directory, out, scene, entries):
    fig, (top, side) = plt.subplots(1, 2, figsize=(12, 5))
    vfig, (vax, wax) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    geometry = load_scene(directory, scene)
    heights, widths = [], []  # z and y the robots passed through, for the views' bands
    for avoider, row in entries:
        trace_path = os.path.join(directory, row["trace_file"])
        if not os.path.exists(trace_path):
            continue
        t = read_trace(trace_path)
        if not t["time_s"]:
            continue
        heights += [min(t["z_m"]), max(t["z_m"])]
        widths += [min(t["y_m"]), max(t["y_m"])]
        label = "%s (%s)" % (avoider, row["outcome"])
        line, = top.plot(t["x_m"], t["y_m"], label=label)
        side.plot(t["x_m"], t["z_m"], color=line.get_color())
        # Start (circle) and where the episode ended (cross).
        for ax, vertical in ((top, "y_m"), (side, "z_m")):
            ax.plot(t["x_m"][0], t[vertical][0], "o", color="black", markersize=4)
            ax.plot(t["x_m"][-1], t[vertical][-1], "x", color=line.get_color())
        vax.plot(t["time_s"], t["speed_mps"], label=label)
        wax.plot(t["time_s"], t["turn_rate_radps"], label=label)
    if geometry is not None:
        radius = geometry.get("robot_radius_m", 0.0)
        start = geometry["start_W"]
        z_band = (min(heights, default=start[2]) - radius, max(heights, default=start[2]) + radius)
        y_band = (min(widths, default=start[1]) - radius, max(widths, default=start[1]) + radius)
        scene_drawing.draw_scene(top, geometry, view="top", band=z_band, zorder=0)
        scene_drawing.draw_scene(side, geometry, view="side", band=y_band, zorder=0)
    for ax, ylabel, title in ((top, "y [m]", "top view"), (side, "z [m]", "side view")):
        ax.set_xlabel("x [m]")
        ax.set_ylabel(ylabel)
        ax.set_title("%s: %s" % (scene, title))
        ax.set_aspect("equal", adjustable="datalim")
        ax.grid(True, alpha=0.3)
    top.legend(fontsize="small")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "trajectories_%s.png" % safe_name(scene)), dpi=100)
    plt.close(fig)
    vax.set_ylabel("v [m/s]")
    vax.set_title("%s: velocity profiles" % scene)
    wax.set_ylabel("w [rad/s]")
    wax.set_xlabel("time [s]")
    for ax in (vax, wax):
        ax.grid(True, alpha=0.3)
    vax.legend(fontsize="small")
    vfig.tight_layout()
    vfig.savefig(os.path.join(out, "velocity_%s.png" % safe_name(scene)), dpi=100)
    plt.close(vfig)


def plot_success_rates(summary, out):
    """One panel per variant, one bar per (family, avoider)."""
    families, avoiders, variants = [], [], []
    for row in summary:
        for values, key in ((families, "family"), (avoiders, "avoider"), (variants, "variant")):
            if row[key] not in values:
                values.append(row[key])
    width = 0.8 / max(1, len(avoiders))
    fig, axes = plt.subplots(len(variants), 1, squeeze=False, sharex=True,
                             figsize=(max(6, 1.2 * len(families) * max(1, len(avoiders)) / 2),
                                      0.5 + 4.0 * len(variants)))
    for ax, variant in zip(axes[:, 0], variants):
        for a, avoider in enumerate(avoiders):
            xs, rates, low, high = [], [], [], []
            for f, family in enumerate(families):
                for row in summary:
                    if (row["family"], row["avoider"], row["variant"]) != (family, avoider,
                                                                           variant):
                        continue
                    rate = number(row["success_rate"])
                    if rate is None:
                        continue
                    xs.append(f + (a - (len(avoiders) - 1) / 2) * width)
                    rates.append(rate)
                    low.append(max(0.0, rate - number(row["success_ci95_low"])))
                    high.append(max(0.0, number(row["success_ci95_high"]) - rate))
            ax.bar(xs, rates, width, yerr=[low, high], capsize=3, label=avoider)
        ax.set_ylim(0, 1.05)
        ax.set_ylabel("success rate (95% Wilson interval)")
        ax.set_title("success per scene family (variant: %s)" % variant)
        ax.legend(fontsize="small")
        ax.grid(True, axis="y", alpha=0.3)
    axes[-1, 0].set_xticks(range(len(families)))
    axes[-1, 0].set_xticklabels(families, rotation=20, ha="right")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "success_rates.png"), dpi=100)
    plt.close(fig)


def main(argv):
    if len(argv) < 2 or argv[1] in ("-h", "--help"):
        print(__doc__)
        return 0 if len(argv) >= 2 else 2
    directory = argv[1]
    max_scenes = 12
    if "--max-scenes" in argv:
        max_scenes = int(argv[argv.index("--max-scenes") + 1])
    out = os.path.join(directory, "plots")
    os.makedirs(out, exist_ok=True)
    episodes = read_csv(os.path.join(directory, "episodes.csv"))
    scenes, chosen = first_episodes_per_scene(episodes, max_scenes)
    for scene in scenes:
        plot_scene(directory, out, scene, chosen[scene])
    summary_path = os.path.join(directory, "summary.csv")
    if os.path.exists(summary_path):
        summary = read_csv(summary_path)
        if summary:
            plot_success_rates(summary, out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
