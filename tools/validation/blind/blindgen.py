# Shared pieces of the blind (unseen) validation-suite generators in tools/validation/blind/:
# scenegen's YAML emitter and lattice builder (tools/validation/scenegen.py), finalgen's square
# column and box truss (tools/validation/final/finalgen.py), and a terrain made of a plain slope
# plus Gaussian bumps (no octaves) whose height the generators compute with the formula of
# src/scene/Builders.cpp (TerrainHeight), so feet, footings and anchors meet it exactly.
# Not run on its own; every gen_*.py here imports it. Rerun them all: tools/validation/make-all.sh
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, ".."))
sys.path.insert(0, os.path.join(HERE, "..", "final"))
from scenegen import (Comment, Flow, Lattice, add, angle_roll, box, choice, cross, lerp,  # noqa: E402,F401
                      norm, profile, repo_path, rod_box, scale, sub, suite_generator_line, suite_path,
                      uniform, unit, write_scene)
from finalgen import CORNERS, box_truss, square_column  # noqa: E402,F401


class Terrain:
    """A `terrain` ground of slope + bumps only (amplitude 0, octaves 0): h(x, y) is exact."""

    def __init__(self, size, cells, slope=(0.0, 0.0), bumps=(), z=0.0, reflectivity=0.2):
        self.size, self.cells, self.slope, self.bumps, self.z = size, cells, slope, bumps, z
        self.reflectivity = reflectivity

    def h(self, x, y):
        v = self.z + self.slope[0] * x + self.slope[1] * y
        for bx, by, bh, r in self.bumps:
            r2 = (x - bx) ** 2 + (y - by) ** 2
            if r2 < 25 * r * r:
                v += bh * math.exp(-0.5 * r2 / (r * r))
        return v

    def spec(self):
        s = {"type": "terrain", "size": Flow(list(self.size)), "cells": Flow(list(self.cells)),
             "z": self.z, "slope": Flow(list(self.slope)), "amplitude": 0.0, "octaves": 0}
        if self.bumps:
            s["bumps"] = Flow([{"at": [bx, by], "height": h, "radius": r}
                               for bx, by, h, r in self.bumps])
        s["reflectivity"] = self.reflectivity
        return s


def triangular_column(lat, corner, panels, z0, panel, leg, bracing, first_strut=0):
    """A triangular lattice column of `panels` panels of height `panel` from z0: nodes
    <level><a|b|c> at corner(k, z), legs (profile `leg`, part 1), struts round every level from
    `first_strut` up (part 2, the lattice's default profile) and face bracing (part 3): 'zigzag'
    (one diagonal per face and panel, alternating) or 'x' (both)."""
    for i in range(panels + 1):
        for k in range(3):
            lat.node(f"{i}{'abc'[k]}", corner(k, z0 + i * panel))
    for i in range(panels):
        for k in range(3):
            lat.member(f"{i}{'abc'[k]}", f"{i + 1}{'abc'[k]}", profile=leg, part=1)
    for i in range(first_strut, panels + 1):
        for k in range(3):
            lat.member(f"{i}{'abc'[k]}", f"{i}{'abc'[(k + 1) % 3]}", part=2)
    for i in range(panels):
        for k in range(3):
            a, b = "abc"[k], "abc"[(k + 1) % 3]
            if bracing == "x":
                lat.member(f"{i}{a}", f"{i + 1}{b}", part=3)
                lat.member(f"{i}{b}", f"{i + 1}{a}", part=3)
            elif i % 2 == 0:
                lat.member(f"{i}{a}", f"{i + 1}{b}", part=3)
            else:
                lat.member(f"{i}{b}", f"{i + 1}{a}", part=3)


def extend_to_ground(a, b, terrain, sink=0.15):
    """The point on the line b -> a (continued past a) where it meets the ground, `sink` below it."""
    d = [b[i] - a[i] for i in range(3)]
    s = 0.0
    for _ in range(40):
        p = [a[i] - s * d[i] for i in range(3)]
        s = (a[2] - (terrain.h(p[0], p[1]) - sink)) / d[2]
    return [a[i] - s * d[i] for i in range(3)]


def ground_box(terrain, x, y, size, yaw=0.0, sink=0.1, **kw):
    """A box standing on the terrain at (x, y), its base `sink` below the highest corner's ground."""
    hx, hy = size[0] / 2, size[1] / 2
    c, s = math.cos(math.radians(yaw)), math.sin(math.radians(yaw))
    g = max(terrain.h(x + c * u - s * v, y + s * u + c * v) for u in (-hx, hx) for v in (-hy, hy))
    return box([x, y, g - sink + size[2] / 2], size, rotation_deg=[0, 0, yaw] if yaw else None, **kw)


def crates(count, lo, hi, size, reflectivity=0.5, cls="other", rocks=False, **kw):
    """A parallelepipeds set on the ground (class other): crates upright, rocks tumbled."""
    o = {"type": "parallelepipeds", "count": count, "class": cls,
         "size": Flow(size), "position": Flow({"uniform": [lo, hi]}), "on_ground": True}
    if rocks:
        o["rotation"] = "uniform"
    else:
        o["rotation"] = "rpy"
        o["rotation_deg"] = Flow([0, 0, uniform(0, 360)])
    o["no_overlap"] = True
    o["reflectivity"] = reflectivity
    o.update(kw)
    return o


def trees(count, dmin, dmax, species=None, s=(0.6, 1.1), **kw):
    o = {"type": "trees", "species": species or choice("oak", "pine"), "count": count,
         "distance": uniform(dmin, dmax),
         "scale": Flow([uniform(*s), uniform(*s), uniform(s[0], s[1] + 0.2)])}
    o.update(kw)
    return o


def path(name):
    return suite_path("blind", name)


def generator_line(script):
    return suite_generator_line("blind", script)
