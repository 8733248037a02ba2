"""Draws a scene's obstacles from above and from the side (matplotlib only).

The scene comes as the JSON object that experiments/scene_geometry_json.h writes
(WriteSceneGeometryJson): name, robot_radius_m, start_W, goal_W, goal_tolerance_m, bounds_W and
obstacles (box, sphere, cylinder, points, mesh, each with its pose and world bounding box).

Views: "top" looks down the world z axis (x across, y up the page); "side" looks along the world
y axis (x across, z up). An obstacle is projected exactly (the convex hull of a box's corners, of
a cylinder's rims; a sphere's circle; a mesh's triangles).

Floors and ceilings would hide everything from above, so drawing takes a `band` on the hidden
axis (for example the robot's height +- its radius): obstacles that reach into the band are drawn
dark, the others faint.

    import scene_drawing
    scene = scene_drawing.load("scene.json")
    scene_drawing.draw_scene(ax, scene, view="top", band=(1.2, 1.8))
"""

import json
import math

import matplotlib.patches as mpatches
from matplotlib.collections import PolyCollection

# (horizontal axis, vertical axis, hidden axis) per view.
VIEWS = {"top": (0, 1, 2), "side": (0, 2, 1)}
AXIS_NAMES = "xyz"

SOLID = "0.45"
FAINT = "0.90"


def load(path):
    with open(path) as f:
        return json.load(f)


def _rotate(rotation, v):
    return [sum(rotation[r][c] * v[c] for c in range(3)) for r in range(3)]


def _convex_hull(points):
    """Monotone chain; points as (x, y) tuples. Returns the hull counter-clockwise."""
    pts = sorted(set(points))
    if len(pts) <= 2:
        return pts

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return lower[:-1] + upper[:-1]


def _solid_points(obstacle):
    """World points whose convex hull is the obstacle (boxes and cylinders)."""
    p = obstacle["position_W"]
    rotation = obstacle["rotation_W"]
    body = []
    if obstacle["type"] == "box":
        sx, sy, sz = (0.5 * s for s in obstacle["size_m"])
        body = [(a * sx, b * sy, c * sz) for a in (-1, 1) for b in (-1, 1) for c in (-1, 1)]
    elif obstacle["type"] == "cylinder":
        r = obstacle["radius_m"]
        h = 0.5 * obstacle["height_m"]
        for k in range(32):
            t = 2 * math.pi * k / 32
            for z in (-h, h):
                body.append((r * math.cos(t), r * math.sin(t), z))
    return [[p[i] + w for i, w in enumerate(_rotate(rotation, b))] for b in body]


def _overlaps(lo, hi, band):
    return band is None or (hi >= band[0] and lo <= band[1])


def _in_window(obstacle, view, window):
    if window is None:
        return True
    h, v, _ = VIEWS[view]
    lo, hi = obstacle["aabb_min_W"], obstacle["aabb_max_W"]
    (x0, x1), (y0, y1) = window
    return hi[h] >= x0 and lo[h] <= x1 and hi[v] >= y0 and lo[v] <= y1


def draw_obstacles(ax, obstacles, view="top", band=None, window=None, solid=SOLID, faint=FAINT,
                   zorder=1):
    """Draws each obstacle's projection; dark when it reaches into `band` (hidden axis)."""
    h, v, hidden = VIEWS[view]
    layers = {True: [], False: []}  # solid?: [draw callables]
    for obstacle in obstacles:
        if not _in_window(obstacle, view, window):
            continue
        kind = obstacle["type"]
        lo, hi = obstacle["aabb_min_W"], obstacle["aabb_max_W"]
        dark = _overlaps(lo[hidden], hi[hidden], band)
        if kind in ("box", "cylinder"):
            hull = _convex_hull([(q[h], q[v]) for q in _solid_points(obstacle)])
            layers[dark].append(("polygon", hull))
        elif kind == "sphere":
            c = obstacle["position_W"]
            r = obstacle["radius_m"]
            if band is not None:
                # The sphere's section at the band's nearest height, when the band cuts it.
                d = 0.0 if band[0] <= c[hidden] <= band[1] else min(
                    abs(c[hidden] - band[0]), abs(c[hidden] - band[1]))
                dark = d < r
            layers[dark].append(("circle", (c[h], c[v]), r))
        elif kind == "points":
            pts = [(q[h], q[v]) for q in obstacle["points_W"]]
            layers[dark].append(("points", pts))
        elif kind == "mesh":
            vertices = obstacle["vertices_W"]
            solid_tris, faint_tris = [], []
            for t in obstacle["triangles"]:
                corners = [vertices[i] for i in t]
                zs = [c[hidden] for c in corners]
                tri = [(c[h], c[v]) for c in corners]
                (solid_tris if _overlaps(min(zs), max(zs), band) else faint_tris).append(tri)
            layers[False].append(("triangles", faint_tris))
            layers[True].append(("triangles", solid_tris))
    for dark in (False, True):
        colour = solid if dark else faint
        z = zorder + (0.5 if dark else 0.0)
        for item in layers[dark]:
            if item[0] == "polygon" and len(item[1]) >= 3:
                ax.add_patch(mpatches.Polygon(item[1], closed=True, facecolor=colour,
                                              edgecolor="none", zorder=z))
            elif item[0] == "circle":
                ax.add_patch(mpatches.Circle(item[1], item[2], facecolor=colour, edgecolor="none",
                                             zorder=z))
            elif item[0] == "points" and item[1]:
                xs, ys = zip(*item[1])
                ax.plot(xs, ys, ".", color=colour, markersize=2, zorder=z)
            elif item[0] == "triangles" and item[1]:
                ax.add_collection(PolyCollection(item[1], facecolors=colour, edgecolors=colour,
                                                 linewidths=0.2, zorder=z))


def draw_scene(ax, scene, view="top", band=None, window=None, show_start=True, show_goal=True,
               zorder=1):
    """Obstacles, the bounds' outline, the start and the goal region."""
    h, v, _ = VIEWS[view]
    draw_obstacles(ax, scene.get("obstacles", []), view=view, band=band, window=window,
                   zorder=zorder)
    lo, hi = scene["bounds_W"]["min"], scene["bounds_W"]["max"]
    ax.add_patch(mpatches.Rectangle((lo[h], lo[v]), hi[h] - lo[h], hi[v] - lo[v], fill=False,
                                    edgecolor="0.6", linestyle=":", linewidth=0.8, zorder=zorder))
    if show_start:
        s = scene["start_W"]
        ax.plot(s[h], s[v], "o", color="black", markersize=4, zorder=zorder + 2)
    if show_goal:
        g = scene["goal_W"]
        ax.add_patch(mpatches.Circle((g[h], g[v]), scene.get("goal_tolerance_m", 0.3),
                                     facecolor="none", edgecolor="goldenrod", linewidth=1.2,
                                     zorder=zorder + 2))
        ax.plot(g[h], g[v], "*", color="gold", markeredgecolor="black", markersize=11,
                zorder=zorder + 2)


def label_axes(ax, view, frame="W"):
    h, v, _ = VIEWS[view]
    ax.set_xlabel("%s_%s [m]" % (AXIS_NAMES[h], frame))
    ax.set_ylabel("%s_%s [m]" % (AXIS_NAMES[v], frame))


def set_window(ax, center, half_width_m, view):
    """Shows the square of half width `half_width_m` around `center` (a world point)."""
    h, v, _ = VIEWS[view]
    ax.set_xlim(center[h] - half_width_m, center[h] + half_width_m)
    ax.set_ylim(center[v] - half_width_m, center[v] + half_width_m)
    ax.set_aspect("equal", adjustable="box")


def window_around(center, half_width_m, view):
    h, v, _ = VIEWS[view]
    return ((center[h] - half_width_m, center[h] + half_width_m),
            (center[v] - half_width_m, center[v] + half_width_m))
