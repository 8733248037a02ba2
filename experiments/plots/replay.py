#!/usr/bin/env python3
"""Draws a recorded episode frame by frame (matplotlib), as `oabench replay` streams it.

usage: replay.py FRAMES.jsonl|- OUT [--fps N]

Input (a file or stdin): JSON lines. The first is {"header": {...}, "scene": {...} or null,
"trajectory_W": [every step's position], "frames": count}; each next one is a decision, as
plot_decision.py reads it (experiments/decision_data.h). Each frame is 1280 x 720 pixels: the
scene from above and from the side with the trajectory so far (left), the avoider's own picture
(right: the ORM's angular map, VFH's primary histogram, the potential field's forces, or the
points).

OUT ending in .mp4 or .gif: the frames are encoded with ffmpeg (H.264 / a palette GIF); without
ffmpeg the frames are kept in OUT's name without its extension plus "_frames/" and a warning is
printed. Any other OUT is a folder that receives frame_00000.png, frame_00001.png, ...

Frames are drawn into a staging folder beside OUT and moved into place (or encoded) only when the
stream held every frame the first line announced: a stream that breaks off (oabench stopped) or a
SIGTERM, SIGINT or SIGHUP leaves nothing, and the exit status is 1.
"""

import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(__file__))
import plot_decision  # noqa: E402

FRAME_SIZE_IN = (12.8, 7.2)
DPI = 100


def draw_frame(fig, start, decision):
    fig.clf()
    grid = fig.add_gridspec(2, 2, width_ratios=[1.0, 1.6], left=0.06, right=0.98, top=0.9,
                            bottom=0.08, wspace=0.18, hspace=0.3)
    step = decision["step"]
    trajectory = start["trajectory_W"][: step + 1]
    scene = start.get("scene")
    for row, view in enumerate(("top", "side")):
        ax = fig.add_subplot(grid[row, 0])
        plot_decision.draw_scene_view(ax, decision, view, scene, trajectory, half_width_m=3.5)
        # The whole path, faint, so the viewer sees where the episode goes.
        h, v, _ = plot_decision.scene_drawing.VIEWS[view]
        whole = start["trajectory_W"]
        ax.plot([p[h] for p in whole], [p[v] for p in whole], "-", color="tab:blue", lw=0.6,
                alpha=0.25, zorder=3)
    if "orm" in decision:
        ax = fig.add_subplot(grid[:, 1])
        plot_decision.draw_orm_map(ax, decision)
        plot_decision.setup_angular_axes(ax, plot_decision.orm_title(decision))
    elif "vfh3d" in decision:
        ax = fig.add_subplot(grid[:, 1])
        plot_decision.draw_vfh(ax, decision, "primary")
    elif "potential_field" in decision:
        ax = fig.add_subplot(grid[:, 1])
        plot_decision.draw_scene_view(ax, decision, "top", scene, trajectory, half_width_m=2.0,
                                      forces=True, fill=True)
        ax.set_title("forces (top view): green attractive, red repulsive, black total",
                     fontsize=9)
    else:
        plot_decision.draw_points_angular(fig.add_subplot(grid[:, 1]), decision)
    header = start["header"]
    fig.suptitle("%s in %s   step %d, t = %.2f s   status: %s" % (
        decision["avoider"], header.get("scene_name", "?"), step, decision["time_s"],
        decision["output"]["status"]), fontsize=12)


def encode(frames_dir, out, fps):
    pattern = os.path.join(frames_dir, "frame_%05d.png")
    if out.endswith(".gif"):
        # One palette for the whole clip keeps the colours of the maps.
        filters = "fps=%g,split[a][b];[a]palettegen[p];[b][p]paletteuse" % fps
        command = ["ffmpeg", "-loglevel", "error", "-y", "-framerate", str(fps), "-i", pattern,
                   "-filter_complex", filters, out]
    else:
        command = ["ffmpeg", "-loglevel", "error", "-y", "-framerate", str(fps), "-i", pattern,
                   "-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf", "23", out]
    subprocess.run(command, check=True)


class Stopped(Exception):
    """The frame stream ended early, or a signal asked to stop: nothing is written then."""


def on_signal(number, frame):
    raise Stopped("stopped by signal %d" % number)


def read_frames(stream, start, frames_dir):
    """Draws every frame of the stream into frames_dir; returns the count."""
    expected = start.get("frames")
    fig = plt.figure(figsize=FRAME_SIZE_IN, dpi=DPI)
    count = 0
    try:
        for line in stream:
            if not line.strip():
                continue
            try:
                decision = json.loads(line)
            except json.JSONDecodeError:
                # The writer was stopped mid-line.
                raise Stopped("the frame stream broke off inside frame %d" % count)
            draw_frame(fig, start, decision)
            fig.savefig(os.path.join(frames_dir, "frame_%05d.png" % count), dpi=DPI)
            count += 1
    finally:
        plt.close(fig)
    if expected is not None and count < expected:
        raise Stopped("the frame stream ended after %d of %d frames" % (count, expected))
    return count


def main(argv):
    if len(argv) < 3:
        sys.stderr.write(__doc__)
        return 2
    source, out = argv[1], argv[2]
    fps = 10.0
    if len(argv) == 5 and argv[3] == "--fps":
        fps = float(argv[4])
    video = out.endswith(".mp4") or out.endswith(".gif")
    have_ffmpeg = shutil.which("ffmpeg") is not None
    if video and not have_ffmpeg:
        final_dir = os.path.splitext(out)[0] + "_frames"
        sys.stderr.write("warning: no ffmpeg: PNG frames in %s instead of %s\n" % (final_dir,
                                                                                 out))
    else:
        final_dir = None if video else out
    # Frames are drawn into a staging folder beside the output and moved into place (or encoded)
    # only when the stream is complete: an interrupted replay leaves nothing behind.
    parent = os.path.dirname(os.path.abspath(final_dir or out))
    staging = tempfile.mkdtemp(prefix=".oabench-replay-", dir=parent)
    for number in (signal.SIGTERM, signal.SIGINT, signal.SIGHUP):
        signal.signal(number, on_signal)
    try:
        stream = sys.stdin if source == "-" else open(source)
        first = stream.readline()
        if not first.strip():
            raise Stopped("the frame stream is empty")
        count = read_frames(stream, json.loads(first), staging)
        if final_dir is None:
            temporary = out + ".tmp.%d%s" % (os.getpid(), os.path.splitext(out)[1])
            try:
                encode(staging, temporary, fps)
                os.replace(temporary, out)
            finally:
                if os.path.exists(temporary):
                    os.remove(temporary)
        else:
            os.makedirs(final_dir, exist_ok=True)
            for name in sorted(os.listdir(staging)):
                os.replace(os.path.join(staging, name), os.path.join(final_dir, name))
    except Stopped as stopped:
        sys.stderr.write("replay.py: %s; nothing written\n" % stopped)
        return 1
    finally:
        shutil.rmtree(staging, ignore_errors=True)
    sys.stderr.write("replay: %d frames -> %s\n" % (count, final_dir or out))
    return 0 if count > 0 else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
