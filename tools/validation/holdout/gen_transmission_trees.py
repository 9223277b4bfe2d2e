#!/usr/bin/python3
# HOLDOUT generator: writes scenes/validation/holdout/transmission_trees.yaml (see that file's
# header). Kept apart so the segmenter's designers need not read it before the final check.
# Rerun: /usr/bin/python3 tools/validation/holdout/gen_transmission_trees.py   (or tools/validation/make-all.sh)
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from scenegen import (Comment, Flow, Lattice, angle_roll, box, profile, repo_path, rod_box, sub,  # noqa: E402
                      uniform, unit, write_scene)

LEVELS = [0, 4, 8, 12, 16, 19, 22, 25, 28]
HALVES = [3.5, 2.9, 2.3, 1.75, 1.2, 1.1, 1.0, 0.9, 0.8]
LEG = profile("l_angle", 0.15, 0.15, 0.012)
LEG_UP = profile("l_angle", 0.11, 0.11, 0.008)
BRACE = profile("l_angle", 0.07, 0.07, 0.006)
ARM = profile("l_angle", 0.1, 0.1, 0.008)
CORNERS = {"a": (1, 1), "b": (-1, 1), "c": (-1, -1), "d": (1, -1)}
ORDER = "abcd"

lat = Lattice(**{"class": "structure", "reflectivity": 0.4, "profile": BRACE, "joints": False,
                 "position": Flow([0, 0, -0.4])})
for i, (z, h) in enumerate(zip(LEVELS, HALVES)):
    for c, (sx, sy) in CORNERS.items():
        lat.node(f"{i}{c}", [sx * h, sy * h, z])
top = len(LEVELS) - 1
lat.node("peak", [0, 0, 31.0])
# cross-arm tips: lower arms at level 5 (19 m, ties from 22 m), upper arms at level 7 (25 m, ties from 28 m)
ARMS = {5: 5.5, 7: 4.5}
for lvl, reach in ARMS.items():
    z = LEVELS[lvl]
    lat.node(f"e{lvl}", [reach, 0, z])
    lat.node(f"w{lvl}", [-reach, 0, z])

lat.comment("legs: 150 x 150 x 12 mm angles in the body, 110 x 110 x 8 mm above the waist")
for i in range(top):
    for k, c in enumerate(ORDER):
        a, b = f"{i}{c}", f"{i + 1}{c}"
        pa, pb = lat.nodes[a], lat.nodes[b]
        l1 = unit(sub(lat.nodes[f"{i}{ORDER[(k + 1) % 4]}"], pa))
        l2 = unit(sub(lat.nodes[f"{i}{ORDER[(k - 1) % 4]}"], pa))
        lat.member(a, b, profile=LEG if i < 4 else LEG_UP, roll_deg=round(angle_roll(pa, pb, l1, l2), 2))
lat.comment("struts and X bracing on every face (70 x 70 x 6 mm)")
for i in range(top + 1):
    for k, c in enumerate(ORDER):
        n = ORDER[(k + 1) % 4]
        if i > 0:
            lat.member(f"{i}{c}", f"{i}{n}")
        if i < top:
            lat.member(f"{i}{c}", f"{i + 1}{n}")
            lat.member(f"{i}{n}", f"{i + 1}{c}")
lat.comment("plan bracing at the waist and under each arm")
for i in (4, 5, 7):
    lat.member(f"{i}a", f"{i}c")
    lat.member(f"{i}b", f"{i}d")
lat.comment("earth-wire peak")
for c in ORDER:
    lat.member(f"{top}{c}", "peak", profile=ARM)
lat.comment("cross-arms (100 x 100 x 8 mm): lower chords from the arm level, ties from the level above")
for lvl in ARMS:
    for c in "ad":
        lat.member(f"{lvl}{c}", f"e{lvl}", profile=ARM)
        lat.member(f"{lvl + 1}{c}", f"e{lvl}", profile=ARM)
    for c in "bc":
        lat.member(f"{lvl}{c}", f"w{lvl}", profile=ARM)
        lat.member(f"{lvl + 1}{c}", f"w{lvl}", profile=ARM)
    # arm lacing: mid-point cross ties
    for side, cs in (("e", "ad"), ("w", "bc")):
        tip = lat.nodes[f"{side}{lvl}"]
        for c in cs:
            root = lat.nodes[f"{lvl}{c}"]
            lat.node(f"{side}{lvl}{c}m", [0.5 * (root[0] + tip[0]), 0.5 * (root[1] + tip[1]), root[2]])
        lat.member(f"{side}{lvl}{cs[0]}m", f"{side}{lvl}{cs[1]}m")

objects = [lat.obj(), Comment("concrete chimneys (other) at the four feet")]
for c, (sx, sy) in CORNERS.items():
    objects.append(box([sx * 3.5, sy * 3.5, -0.5], [1.0, 1.0, 1.6], reflectivity=0.35))
objects.append(Comment("insulator strings (other) under the arm tips, conductors and earth wire (other, 30 mm)"))
for lvl, reach in ARMS.items():
    z = LEVELS[lvl] - 0.4
    for x in (reach, -reach):
        objects.append(box([x, 0, z - 1.1], [0.18, 0.18, 2.2], reflectivity=0.5))
        low = z - 2.2
        for s in (1, -1):
            objects.append(rod_box([x, 0, low], [x, s * 22.0, low - 1.6], 0.03, reflectivity=0.7))
            objects.append(rod_box([x, s * 22.0, low - 1.6], [x, s * 45.0, low - 0.4], 0.03, reflectivity=0.7))
for s in (1, -1):
    objects.append(rod_box([0, 0, 30.6], [0, s * 22.0, 29.4], 0.02, reflectivity=0.7))
    objects.append(rod_box([0, s * 22.0, 29.4], [0, s * 45.0, 30.3], 0.02, reflectivity=0.7))
objects += [
    Comment("trees grown up against and into the tower: trunks 2-4.5 m from its axis (the base faces are 3.5 m out)"),
    {"type": "trees", "species": "oak", "count": uniform(1, 3), "distance": uniform(2.0, 4.5),
     "scale": Flow([uniform(0.6, 1.1), uniform(0.6, 1.1), uniform(0.7, 1.3)])},
    {"type": "trees", "species": "pine", "count": uniform(1, 3), "distance": uniform(2.5, 4.5),
     "scale": Flow([uniform(0.6, 1.0), uniform(0.6, 1.0), uniform(0.6, 1.4)])},
    {"type": "trees", "species": Flow({"choice": ["oak", "pine"]}), "count": uniform(4, 10),
     "distance": uniform(9, 30),
     "scale": Flow([uniform(0.7, 1.3), uniform(0.7, 1.3), uniform(0.7, 1.6)])},
]
header = [
    "Validation family 4 (HOLDOUT) - transmission-tower section of L-angles with cross-arms, trees",
    "within 1 m of it.",
    "Stands for: a 31 m double-circuit lattice transmission tower (7 m square base, waist at 16 m),",
    "legs 150x150x12 / 110x110x8 mm angles, X-braced faces, two pairs of cross-arms, with insulator",
    "strings, sagging conductors and earth wires (other) and oaks / pines grown up against it.",
    "Rolling terrain with bumps. Sensor: free inside the base, 0.8-4 m above the ground, turned",
    "on its side (roll 90) so the scan fan sweeps up through the tower and down to the ground.",
    "Exercises: foliage and trunks touching and interpenetrating the members; long slender",
    "non-structure lines (conductors); a vertical scan plane looking up from inside a lattice.",
    "Generated by tools/validation/holdout/gen_transmission_trees.py (rerun: /usr/bin/python3 "
    "tools/validation/holdout/gen_transmission_trees.py).",
]
ground = {"type": "terrain", "size": Flow([100, 100]), "cells": Flow([100, 100]), "amplitude": 1.0,
          "wavelength": 25, "octaves": 3, "seed": 4,
          "bumps": [Flow({"at": [18, 12], "height": 2.5, "radius": 6}),
                    Flow({"at": [-14, -20], "height": -1.5, "radius": 8}),
                    Flow({"at": [-20, 15], "height": 1.5, "radius": 5})],
          "reflectivity": 0.2}
sensor = {"region": {"min": Flow([-2.0, -2.0, 0.8]), "max": Flow([2.0, 2.0, 4.0])}, "above_ground": True,
          "rotation": "fixed", "rotation_deg": Flow([90, 0, 30]), "clearance": 0.2}
write_scene(repo_path("scenes", "validation", "holdout", "transmission_trees.yaml"), header,
            "val_transmission_trees", ground, objects, sensor)
print(f"{lat.count()} members")
