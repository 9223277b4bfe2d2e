# Shared pieces of the fresh validation-suite generators in tools/validation/fresh/ (2026-12-21,
# third session): everything of tools/validation/unseen/unseengen.py (scenegen's YAML emitter and
# lattice builder, finalgen's square column and box truss, blindgen's exact slope-plus-bumps
# terrain, leg extension and ground boxes, unseengen's node transforms, cylinders, people and
# vehicles), plus what these families need again: the rotation_deg of a box laid along two given
# axes (a panel on a tilted dish, a sheet on a pitched roof), a rope or cable as a polyline of round
# bars (sagging between two points), and the suite's paths.
# Not run on its own; every gen_*.py here imports it. Rerun them all:
#   for g in tools/validation/fresh/gen_*.py; do /usr/bin/python3 "$g"; done
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "unseen"))
from unseengen import (CORNERS, Comment, Flow, Lattice, Terrain, add, ambiguous, angle_roll,  # noqa: E402,F401
                       box, box_truss, choice, crates, cross, cylinder, extend_to_ground, ground_box,
                       lerp, move_nodes, norm, people, pitch_nodes, profile, repo_path, rod_box,
                       scale, square_column, sub, suite_generator_line, suite_path, trees,
                       triangular_column, turn_nodes, uniform, unit, vehicle, write_scene)


def axes_rpy(x_axis, y_axis):
    """rotation_deg [roll, pitch, yaw] (extrinsic x-y-z, R = Rz Ry Rx) that turns a box's x and y
    axes onto the given world directions (y is made orthogonal to x first)."""
    x = unit(x_axis)
    y = unit(sub(y_axis, scale(x, sum(x[i] * y_axis[i] for i in range(3)))))
    z = cross(x, y)
    pitch = math.degrees(math.asin(max(-1.0, min(1.0, -x[2]))))
    yaw = math.degrees(math.atan2(x[1], x[0]))
    roll = math.degrees(math.atan2(y[2], z[2]))
    return [round(roll, 3), round(pitch, 3), round(yaw, 3)]


def sag_points(a, b, sag, n=8):
    """n + 1 points of a cable from a to b hanging `sag` below the chord at mid-span (parabola)."""
    return [[a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t,
             a[2] + (b[2] - a[2]) * t - 4 * sag * t * (1 - t)] for t in (j / n for j in range(n + 1))]


def polyline(lat, tag, points, **kw):
    """Members of `lat` joining consecutive points (nodes TAG_0, TAG_1, ...): a rope or cable."""
    for j, p in enumerate(points):
        lat.node(f"{tag}_{j}", p)
        if j:
            lat.member(f"{tag}_{j - 1}", f"{tag}_{j}", **kw)


def path(name):
    return suite_path("fresh", name)


def generator_line(script):
    return suite_generator_line("fresh", script)
