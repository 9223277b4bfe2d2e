#!/usr/bin/python3
# Writes scenes/validation/blind/warehouse_howe.yaml: a warehouse's roof of five pitched Howe
# trusses on I-beam columns, with purlins and rod bracing, walls and cladding around it, pallet
# racking (a lattice of bars, ambiguous) full of goods, a forklift, a scissor lift, high-bay lamps.
# Rerun: /usr/bin/python3 tools/validation/blind/gen_warehouse_howe.py   (or tools/validation/make-all.sh)
import math

from blindgen import (Comment, Flow, Lattice, box, generator_line, path, profile, uniform,
                      write_scene)

FRAMES = (-12.0, -6.0, 0.0, 6.0, 12.0)
HALF, EAVE, RISE, PANELS = 9.0, 6.5, 2.4, 8        # half span, eave height, ridge rise, panels
CHORD = profile("l_angle", 0.1, 0.1, 0.008)
WEB = profile("l_angle", 0.065, 0.065, 0.006)
COLUMN = profile("i_beam", 0.3, 0.3, 0.012)
PURLIN = profile("l_angle", 0.07, 0.16, 0.004)      # a cold-formed purlin, 70 x 160


def top_z(y):
    return EAVE + RISE * (1 - abs(y) / HALF)


lat = Lattice(**{"class": "structure", "reflectivity": 0.45, "profile": WEB, "joints": False})
for f, x in enumerate(FRAMES):
    lat.comment(f"frame {f} at x = {x}: two I 300 columns, a Howe truss (L 100 chords, L 65 webs)")
    ys = [-HALF + 2 * HALF * i / PANELS for i in range(PANELS + 1)]
    for i, y in enumerate(ys):
        lat.node(f"f{f}b{i}", [x, y, EAVE])
        lat.node(f"f{f}t{i}", [x, y, top_z(y)])
    for s, i in ((0, 0), (1, PANELS)):
        lat.node(f"f{f}c{s}", [x, ys[i], 0.0])
        lat.member(f"f{f}c{s}", f"f{f}b{i}", profile=COLUMN, part=1)
    for i in range(PANELS):
        lat.member(f"f{f}b{i}", f"f{f}b{i + 1}", profile=CHORD, part=9)
        a = f"f{f}b0" if i == 0 else f"f{f}t{i}"
        b = f"f{f}b{PANELS}" if i + 1 == PANELS else f"f{f}t{i + 1}"
        lat.member(a, b, profile=CHORD, part=8)
    for i in range(1, PANELS):
        lat.member(f"f{f}b{i}", f"f{f}t{i}", part=1)
        # Howe: diagonals rise towards mid-span (from the outer bottom node to the inner top node)
        if i < PANELS / 2:
            if i + 1 <= PANELS / 2:
                lat.member(f"f{f}b{i}", f"f{f}t{i + 1}", part=3)
        if i > PANELS / 2:
            lat.member(f"f{f}b{i}", f"f{f}t{i - 1}", part=3)
lat.comment("purlins (70 x 160 angles) along x at every top-chord node, eaves struts (hollow 150)")
for i in range(PANELS + 1):
    for f in range(len(FRAMES) - 1):
        a = f"f{f}b0" if i == 0 else (f"f{f}b{PANELS}" if i == PANELS else f"f{f}t{i}")
        b = a.replace(f"f{f}", f"f{f + 1}", 1)
        lat.member(a, b, profile=PURLIN if 0 < i < PANELS else profile("hollow_box", 0.15, 0.15, 0.006),
                   part=2)
lat.comment("roof plan bracing in the end bays and wall bracing (30 mm rods, X; part 16)")
for f0, f1 in ((0, 1), (3, 4)):
    for i in (0, 2, 4, 6):
        lat.member(f"f{f0}t{i}" if i else f"f{f0}b0", f"f{f1}t{i + 2}", profile=profile("round_bar", 0.03), part=16)
        lat.member(f"f{f1}t{i}" if i else f"f{f1}b0", f"f{f0}t{i + 2}", profile=profile("round_bar", 0.03), part=16)
    for s in (0, 1):
        lat.member(f"f{f0}c{s}", f"f{f1}b{s * PANELS}", profile=profile("round_bar", 0.03), part=16)
        lat.member(f"f{f1}c{s}", f"f{f0}b{s * PANELS}", profile=profile("round_bar", 0.03), part=16)
objs = [dict(lat.obj(), name="roof")]

pitch = math.degrees(math.atan2(RISE, HALF))
slope_len = math.hypot(RISE, HALF)
objs += [
    Comment("roof cladding on the purlins, walls (other); the doorway in the -x gable is open"),
    box([0, -HALF / 2, EAVE + RISE / 2 + 0.2], [27.0, slope_len + 0.6, 0.05], rotation_deg=[pitch, 0, 0],
        reflectivity=0.5),
    box([0, HALF / 2, EAVE + RISE / 2 + 0.2], [27.0, slope_len + 0.6, 0.05], rotation_deg=[-pitch, 0, 0],
        reflectivity=0.5),
    box([0, -HALF - 0.35, EAVE / 2], [27.0, 0.2, EAVE], reflectivity=0.55),
    box([0, HALF + 0.35, EAVE / 2], [27.0, 0.2, EAVE], reflectivity=0.55),
    box([13.35, 0, (EAVE + RISE) / 2], [0.2, 2 * HALF + 0.9, EAVE + RISE], reflectivity=0.55),
    box([-13.35, -5.5, (EAVE + RISE) / 2], [0.2, 7.9, EAVE + RISE], reflectivity=0.55),
    box([-13.35, 5.5, (EAVE + RISE) / 2], [0.2, 7.9, EAVE + RISE], reflectivity=0.55),
    box([-13.35, 0, 6.2], [0.2, 3.1, 4.4], reflectivity=0.55),
]
rack = Lattice(**{"class": "other", "reflectivity": 0.5, "joints": False,
                  "profile": profile("box", 0.09, 0.07)})
rack.comment("pallet racking (other, ambiguous: a lattice of bars): two back-to-back runs along x, "
             "upright frames every 2.7 m (90 x 70 uprights 1.1 m apart, 30 mm lacing), beam pairs "
             "(50 x 120) at 1.6, 3.2 and 4.8 m")
RUNS = (-5.2, -4.1, 3.0, 4.1)          # y of the upright lines (two runs of one depth each)
XS = [-11.0 + 2.7 * k for k in range(9)]
for r in range(0, 4, 2):
    y0, y1 = RUNS[r], RUNS[r + 1]
    for k, x in enumerate(XS):
        for s, y in enumerate((y0, y1)):
            rack.node(f"u{r}{k}{s}a", [x, y, 0.0])
            rack.node(f"u{r}{k}{s}b", [x, y, 5.6])
            rack.member(f"u{r}{k}{s}a", f"u{r}{k}{s}b")
        for j in range(7):
            za, zb = 0.15 + 0.78 * j, 0.15 + 0.78 * (j + 1)
            a = rack.node(f"l{r}{k}{j}", [x, y0 if j % 2 == 0 else y1, za])
            b = rack.node(f"l{r}{k}{j}t", [x, y1 if j % 2 == 0 else y0, zb])
            rack.member(a, b, profile=profile("round_bar", 0.03), part=16)
        for lvl, z in enumerate((1.6, 3.2, 4.8)):
            for s, y in enumerate((y0, y1)):
                rack.node(f"bm{r}{k}{lvl}{s}", [x, y, z])
                if k:
                    rack.member(f"bm{r}{k - 1}{lvl}{s}", f"bm{r}{k}{lvl}{s}", profile=profile("box", 0.05, 0.12))
objs.append(dict(rack.obj(), name="racking", ambiguous=True))
objs.append(Comment("goods on the racking and on the floor (other): pallets of boxes per cloud"))
for r in range(0, 4, 2):
    yc = (RUNS[r] + RUNS[r + 1]) / 2
    for z in (0.15, 1.66, 3.26, 4.86):
        objs.append({"type": "parallelepipeds", "class": "other", "count": uniform(3, 8),
                     "size": Flow([uniform(1.0, 1.2), uniform(0.9, 1.05), 1.0]),
                     "position": Flow({"uniform": [[-9.6, yc, z + 0.5], [9.6, yc, z + 0.5]]}),
                     "rotation": "rpy", "no_overlap": True, "reflectivity": 0.4})
objs += [
    Comment("forklift (body, mast, forks) and a scissor lift under the trusses, both placed per cloud"),
    {"type": "box", "class": "other", "size": Flow([2.4, 1.2, 2.1]),
     "position": Flow([uniform(-9, 9), uniform(-1.5, 1.5), 1.05]), "rotation_deg": Flow([0, 0, uniform(0, 360)]),
     "reflectivity": 0.5},
    {"type": "box", "class": "other", "size": Flow([2.5, 1.2, 0.9]),
     "position": Flow([uniform(-9, 9), uniform(6.0, 7.5), 0.45]), "rotation_deg": Flow([0, 0, uniform(-20, 20)]),
     "reflectivity": 0.5},
    {"type": "box", "class": "other", "size": Flow([2.3, 1.1, 0.12]),
     "position": Flow([uniform(-9, 9), uniform(6.0, 7.5), uniform(2.5, 5.2)]), "reflectivity": 0.5},
    {"type": "parallelepipeds", "class": "other", "count": uniform(6, 14),
     "size": Flow([uniform(0.8, 1.3), uniform(0.8, 1.3), uniform(0.3, 1.6)]),
     "position": Flow({"uniform": [[-12.5, -8.4, 0], [12.5, 8.4, 0]]}), "on_ground": True,
     "keep_out": ["racking"], "keep_out_margin": 0.2,
     "rotation": "rpy", "rotation_deg": Flow([0, 0, uniform(0, 360)]), "no_overlap": True, "reflectivity": 0.4},
]
objs.append(Comment("high-bay lamps (other) hung 0.5 m under the bottom chords between the frames"))
for x in (-9.0, -3.0, 3.0, 9.0):
    for y in (-4.5, 0.0, 4.5):
        objs.append(box([x, y, EAVE - 0.6], [0.5, 0.5, 0.35], reflectivity=0.7))
header = [
    "Blind validation family B3 - warehouse roof of pitched Howe trusses, racking beneath.",
    "Stands for: a 24 x 18 m steel warehouse bay: five frames 6 m apart, each two I 300 columns",
    "6.5 m high and a pitched Howe truss (18 m span, 2.4 m rise, 8 panels: L 100 chords, L 65",
    "verticals and diagonals rising towards mid-span), 70 x 160 purlins and hollow 150 eaves struts",
    "between them, 30 mm X-rod roof and wall bracing in the end bays; cladding, walls and an open",
    "doorway; two runs of pallet racking 5.6 m high with goods drawn per cloud, pallets on the",
    "floor, a forklift and a scissor lift raised to 2.5-5.2 m (per cloud), twelve high-bay lamps.",
    "Ambiguous (class other, ambiguous: true): the pallet racking - 90 x 70 uprights, 30 mm lacing",
    "and 50 x 120 beams, a regular lattice of bars of the roof's own sizes, 1-2 m below the",
    "trusses. Not ambiguous: cladding, walls, goods, lamps, vehicles (all planes or blocks).",
    "Sensor: on_structure on a bottom chord, truss vertical or diagonal, or on its side on a column",
    "(face_normal, 25 cm off), up to 9 m up inside a closed building: floor, walls and roof in range.",
    "(Not on the top chords, purlins or roof rods: 25 cm off their upper faces is above the cladding.)",
    "Exercises: planar trusses seen edge-on from inside; a roof plane 0.2 m above the top chords;",
    "a second lattice (racking) of the same sizes that is not structure.",
    *generator_line("gen_warehouse_howe.py"),
]
ground = {"type": "plane", "size": Flow([60, 60]), "reflectivity": 0.3}
sensor = {"placement": "on_structure",
          "members": Flow({"objects": ["roof"], "parts": [1, 3, 9]}),
          "orientation": "face_normal", "mount_height": 0.25, "jitter": 0.02, "clearance": 0.05}
write_scene(path("warehouse_howe"), header, "blind_warehouse_howe", ground, objs, sensor)
print(f"{lat.count()} members, {rack.count()} racking bars")
