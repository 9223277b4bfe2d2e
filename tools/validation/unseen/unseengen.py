# Shared pieces of the unseen validation-suite generators in tools/validation/unseen/ (2026-12-21,
# second session): everything of tools/validation/blind/blindgen.py (scenegen's YAML emitter and
# lattice builder, finalgen's square column and box truss, blindgen's exact slope-plus-bumps
# terrain, triangular column, leg extension and ground boxes), plus what several of these families
# need again: turning a group of lattice nodes about an axis (an inclined truss), a solid cylinder
# written as one round member (tanks, drums, pipes), and a crowd of person-sized boxes.
# Not run on its own; every gen_*.py here imports it. Rerun them all:
#   for g in tools/validation/unseen/gen_*.py; do /usr/bin/python3 "$g"; done
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "blind"))
from blindgen import (CORNERS, Comment, Flow, Lattice, Terrain, add, angle_roll, box,  # noqa: E402,F401
                      box_truss, choice, crates, cross, extend_to_ground, ground_box, lerp, norm,
                      profile, repo_path, rod_box, scale, square_column, sub, trees,
                      triangular_column, uniform, unit, write_scene)
from scenegen import ambiguous, suite_generator_line, suite_path  # noqa: E402,F401


def pitch_nodes(lat, prefix, pivot, deg):
    """Turns every node of `lat` whose name starts with `prefix` by `deg` about the y axis through
    `pivot` (positive: +x end up), so a truss written level along x becomes an inclined one."""
    a = math.radians(deg)
    c, s = math.cos(a), math.sin(a)
    for k, p in lat.nodes.items():
        if k.startswith(prefix):
            dx, dz = p[0] - pivot[0], p[2] - pivot[2]
            lat.nodes[k] = [pivot[0] + c * dx - s * dz, p[1], pivot[2] + s * dx + c * dz]


def cylinder(frm, to, diameter, cls="other", reflectivity=0.5, hollow=False, segments=24, name=None):
    """A solid (or thin-walled) cylinder from `frm` to `to`: a one-member lattice of a round bar
    (round tube) - how a tank, drum, pipe or mast top is written in the scene format."""
    prof = (profile("round_tube", diameter, diameter, min(0.02, diameter / 4), segments=segments)
            if hollow else profile("round_bar", diameter, segments=segments))
    lat = Lattice(**{"class": cls, "reflectivity": reflectivity, "profile": prof, "joints": False})
    lat.node("a", frm)
    lat.node("b", to)
    lat.member("a", "b")
    o = lat.obj()
    if name:
        o["name"] = name
    return o


def people(count, lo, hi, **kw):
    """A set of person-sized upright boxes (0.45 x 0.3 x 1.6-1.9 m, class other) on the ground."""
    o = {"type": "parallelepipeds", "class": "other", "count": count,
         "size": Flow([uniform(0.4, 0.5), uniform(0.25, 0.35), uniform(1.6, 1.9)]),
         "position": Flow({"uniform": [lo, hi]}), "on_ground": True, "rotation": "rpy",
         "rotation_deg": Flow([0, 0, uniform(0, 360)]), "no_overlap": True, "reflectivity": 0.35}
    o.update(kw)
    return o


def vehicle(size, x, y, yaw, z=0.0, reflectivity=0.5, on_ground=True):
    """A vehicle-sized box placed per cloud (x, y, yaw may be params), resting on the ground."""
    o = {"type": "box", "class": "other", "size": Flow(size), "position": Flow([x, y, z]),
         "rotation_deg": Flow([0, 0, yaw]), "reflectivity": reflectivity}
    if on_ground:
        o["on_ground"] = True
    return o


def path(name):
    return suite_path("unseen", name)


def generator_line(script):
    return suite_generator_line("unseen", script)


def turn_nodes(lat, prefix, pivot, deg):
    """Turns every node of `lat` whose name starts with `prefix` by `deg` about the vertical axis
    through `pivot` (x, y): a truss written along x laid along another direction."""
    a = math.radians(deg)
    c, s = math.cos(a), math.sin(a)
    for k, p in lat.nodes.items():
        if k.startswith(prefix):
            dx, dy = p[0] - pivot[0], p[1] - pivot[1]
            lat.nodes[k] = [pivot[0] + c * dx - s * dy, pivot[1] + s * dx + c * dy, p[2]]


def move_nodes(lat, prefix, offset):
    """Moves every node of `lat` whose name starts with `prefix` by `offset` (x, y, z)."""
    for k, p in lat.nodes.items():
        if k.startswith(prefix):
            lat.nodes[k] = [p[i] + offset[i] for i in range(3)]
