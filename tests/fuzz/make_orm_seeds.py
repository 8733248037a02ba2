#!/usr/bin/env python3
"""Writes the hand-made seed inputs of the orm_step fuzz target (corpus/orm_step/), in the
encoding orm_step_entry.cc documents. Rerun after changing that encoding."""
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "corpus", "orm_step")

# OrmAvoider::Parameters::Describe() rows: (min, max).
PARAMETER_RANGES = [(0.5, 30.0), (1e-3, 10.0), (0.0, 1.0), (0.0, 20.0), (0.0, 1.0)]
SPECIAL = {"nan": 170, "inf": 171, "-inf": 172, "zero": 173, "-zero": 174, "huge": 175,
           "max": 177, "denorm": 179}


def u16(x):
    return struct.pack(">H", max(0, min(65535, int(round(x)))))


def in_range(value, low, high):
    return u16((value - low) / (high - low) * 65535)


def coordinate(value):
    """An ordinary coordinate within 10 m, or a special value by name, or a raw double."""
    if isinstance(value, str):
        return bytes([SPECIAL[value]])
    if abs(value) < 10:
        return bytes([0]) + u16(value / 10 * 32768 + 32768)
    return bytes([255]) + struct.pack("<d", value)


def flags(steps=1, raw_parameters=False, raw_limits=False, reset=False, rotated=False):
    return bytes([raw_parameters | raw_limits << 1 | (steps - 1) << 2 | reset << 4 | rotated << 5])


def header(parameters=(3.0, 0.6, 1, 1.0, 1), limits=(0.3, 0.3, 0.7), goal=(5, 0, 0),
           rotation=None, raw=False, **kw):
    out = flags(rotated=rotation is not None, raw_parameters=raw, **kw)
    for value, (low, high) in zip(parameters, PARAMETER_RANGES):
        out += coordinate(value) if raw else in_range(value, low, high)
    if kw.get("raw_limits"):
        out += b"".join(coordinate(v) for v in limits)
    else:
        out += in_range(limits[0], 0.05, 1.0) + in_range(limits[1], 0.05, 2.0)
        out += in_range(limits[2], 0.1, 3.0)
    out += b"".join(coordinate(v) for v in goal)
    out += b"".join(in_range(v, -50, 50) for v in (1.0, 2.0, 0.5))
    if rotation is not None:
        out += b"".join(in_range(a, -3.14159265, 3.14159265) for a in rotation)
    return out + in_range(0.5, 0, 1)


def points(pts):
    out = bytes([len(pts)])
    for p in pts:
        if isinstance(p, int):  # a copy of earlier point number p
            out += bytes([0]) + u16(p)
        else:
            out += bytes([100]) + b"".join(coordinate(v) for v in p)
    return out


def wall(x, half=1.5, step=0.1):
    n = int(half / step)
    return [(x, i * step, j * step) for i in range(-n, n + 1, 3) for j in range(-n, n + 1, 3)]


SEEDS = {
    "free_space": header() + points([]),
    "wall_ahead": header() + points(wall(1.2)),
    "doorway_three_steps": header(steps=3, rotation=(0.3, 0.1, 0.0)) +
    points(wall(1.0)[:60]) + points(wall(0.9)[30:]) + points(wall(0.8)),
    "dirty_points": header(steps=2, reset=True) +
    points([(1, 0, 0), ("nan", 0, 0), ("inf", "-inf", 0), ("zero", "-zero", "zero"),
            ("huge", 1, 1), ("max", "denorm", 0), 0, 0, 1, (0.1, 0.05, 0.0)]) +
    points([(0.2, 0, 0), 0, 0, 0]),
    "inside_robot": header(limits=(0.5, 0.3, 0.7)) +
    points([(0.1, 0, 0), (0, 0.1, 0), (0, 0, -0.1), (0.4, 0.2, 0.1)]),
    "goal_at_centre": header(goal=(0, 0, 0)) + points([(1, 0, 0)]),
    "goal_behind_far": header(goal=(-1e5, 3, 0), parameters=(0.5, 10, 0, 20, 0)) +
    points(wall(-1.0)),
    "raw_parameters_nan": header(raw=True, parameters=("nan", 0.6, 1, 1, 1)) + points([]),
    "raw_parameters_valid": header(raw=True, parameters=(6.0, 0.6, 1, 1, 0)) +
    points(wall(2.0)),
    "raw_limits_zero_radius": header(raw_limits=True, limits=("zero", 0.3, 0.7)) + points([]),
    "nan_goal": header(goal=("nan", 0, 0)) + points([(1, 0, 0)]),
}

os.makedirs(OUT, exist_ok=True)
for name, data in SEEDS.items():
    with open(os.path.join(OUT, name), "wb") as f:
        f.write(data)
print(f"wrote {len(SEEDS)} seeds to {OUT}")
