#!/usr/bin/python3
# Writes scenes/validation/fresh/greenhouse_venlo.yaml: a Venlo glasshouse - light lattice girders
# (40-60 mm) on slender columns, gutters, glazing bars and glass - full of benches, plant rows,
# heating pipes on the floor and an irrigation boom; the sensor on the steelwork inside.
# Rerun: /usr/bin/python3 tools/validation/fresh/gen_greenhouse_venlo.py
import math

from freshgen import (Comment, Flow, Lattice, ambiguous, box, crates, generator_line, path, people,
                      profile, trees, uniform, vehicle, write_scene)

SPANS, SPAN, BAYS, BAY = 4, 8.0, 6, 4.5       # spans across x (two roof ridges each), bays along y
HG, RISE = 4.5, 1.6                           # gutter height, ridge rise over a 4 m half-span
COL = profile("hollow_box", 0.1, 0.1, 0.004)
CH = profile("hollow_box", 0.06, 0.04, 0.003)
LACE = profile("round_bar", 0.03)
GUT = profile("hollow_box", 0.16, 0.12, 0.004)
BAR = profile("hollow_box", 0.04, 0.06, 0.003)
X0, Y0 = -SPANS * SPAN / 2, -BAYS * BAY / 2
LX, LY = SPANS * SPAN, BAYS * BAY
GLAZING = 15   # the glazing bars' own part id (scenes/README.md, "Labels": a member's own part)

lat = Lattice(**{"class": "structure", "reflectivity": 0.55, "profile": LACE, "joints": False})
lat.comment("columns (100 mm boxes) at every span line and bay, the gutters (160 x 120) on their heads")
for i in range(SPANS + 1):
    x = X0 + i * SPAN
    for j in range(BAYS + 1):
        y = Y0 + j * BAY
        lat.node(f"c{i}_{j}a", [x, y, 0.0])
        lat.node(f"c{i}_{j}b", [x, y, HG])
        lat.member(f"c{i}_{j}a", f"c{i}_{j}b", profile=COL, part=1)
        if j:
            lat.member(f"c{i}_{j - 1}b", f"c{i}_{j}b", profile=GUT, part=2)
lat.comment("lattice girders across each span at every bay line: 60 x 40 chords, 0.5 m deep, 30 mm "
            "round-bar Warren lacing, 8 panels of 1 m")
for i in range(SPANS):
    for j in range(BAYS + 1):
        y = Y0 + j * BAY
        t = f"g{i}_{j}"
        for k in range(9):
            x = X0 + i * SPAN + k
            lat.node(f"{t}t{k}", [x, y, HG])
            lat.node(f"{t}b{k}", [x, y, HG - 0.5])
            if k:
                lat.member(f"{t}t{k - 1}", f"{t}t{k}", profile=CH, part=8)
                lat.member(f"{t}b{k - 1}", f"{t}b{k}", profile=CH, part=9)
                a, b = (f"{t}b{k - 1}", f"{t}t{k}") if k % 2 else (f"{t}t{k - 1}", f"{t}b{k}")
                lat.member(a, b, part=3)
        lat.member(f"{t}b0", f"c{i}_{j}b", profile=CH, part=1)
        lat.member(f"{t}b8", f"c{i + 1}_{j}b", profile=CH, part=1)
        if j:
            lat.member(f"g{i}_{j - 1}t4", f"{t}t4", profile=GUT, part=2)  # the mid-span valley gutter
lat.comment("roof: two ridges per span (60 x 40 ridge bars), glazing bars (40 x 60) every 0.75 m from the "
            "gutters to the ridges")
for i in range(SPANS):
    for r in range(2):
        xr = X0 + i * SPAN + 2.0 + 4.0 * r
        lat.node(f"r{i}{r}a", [xr, Y0, HG + RISE * 0.5])
        lat.node(f"r{i}{r}b", [xr, Y0 + LY, HG + RISE * 0.5])
        lat.member(f"r{i}{r}a", f"r{i}{r}b", profile=CH, part=2)
        nb = int(LY / 0.75)
        for k in range(nb + 1):
            y = Y0 + k * LY / nb
            for side, xg in (("w", xr - 2.0), ("e", xr + 2.0)):
                lat.node(f"r{i}{r}{side}{k}g", [xg, y, HG + 0.06])
                lat.node(f"r{i}{r}{side}{k}r", [xr, y, HG + RISE * 0.5])
                lat.member(f"r{i}{r}{side}{k}g", f"r{i}{r}{side}{k}r", profile=BAR, part=GLAZING)
lat.comment("wind bracing: 30 mm X rods in the two end bays of both long walls")
for i in (0, SPANS):
    for j in (0, BAYS - 1):
        lat.member(f"c{i}_{j}a", f"c{i}_{j + 1}b", part=3)
        lat.member(f"c{i}_{j + 1}a", f"c{i}_{j}b", part=3)
objs = [dict(lat.obj(), name="greenhouse")]

objs.append(Comment("glass (other, 5 mm drawn 20 mm) on the roof slopes; the walls' roll-up screens are open "
                    "(a 0.6 m plinth only): glass on a wall would stand inside the 0.2 m mount of a stance "
                    "on the wall line"))
slope = math.degrees(math.atan2(RISE * 0.5, 2.0))
L = math.hypot(2.0, RISE * 0.5)
for i in range(SPANS):
    for r in range(2):
        xr = X0 + i * SPAN + 2.0 + 4.0 * r
        for s in (-1, 1):
            objs.append(box([xr + s * 1.0, 0.0, HG + RISE * 0.25 + 0.1], [L, LY, 0.02],
                            rotation_deg=[0, s * slope, 0], reflectivity=0.1))
for s in (-1, 1):
    objs.append(box([s * (LX / 2 + 0.1), 0.0, 0.3], [0.1, LY, 0.6], reflectivity=0.4))
    objs.append(box([0.0, s * (LY / 2 + 0.1), 0.3], [LX, 0.1, 0.6], reflectivity=0.4))
objs.append(Comment("benches (1.6 m wide, 0.8 m high) with plants, in rows along y; a 1.5 m path along x"))
for i in range(SPANS):
    for k in range(4):
        x = X0 + i * SPAN + 1.0 + 2.0 * k
        for yh in (-1, 1):
            yc = yh * (LY / 4 + 0.4)
            objs.append(box([x, yc, 0.75], [1.6, LY / 2 - 2.4, 0.1], reflectivity=0.4))
            objs.append(box([x, yc, 0.35], [1.4, LY / 2 - 2.6, 0.7], reflectivity=0.3))
            objs.append(crates(uniform(8, 16), [x - 0.7, yc - LY / 4 + 1.3, 1.0],
                               [x + 0.7, yc + LY / 4 - 1.3, 1.0],
                               [uniform(0.2, 0.5), uniform(0.2, 0.5), uniform(0.3, 0.9)],
                               reflectivity=0.45, on_ground=False))

pipes = Lattice(**{"class": "other", "reflectivity": 0.5, "joints": False,
                   "profile": profile("round_tube", 0.051, 0.051, 0.003)})
pipes.comment("heating pipes (other, ambiguous): 51 mm tubes in pairs on the floor under every bench row "
              "(pipe-rail), 12 cm up, and two risers up each end column line to a 76 mm header")
for i in range(SPANS):
    for k in range(4):
        x = X0 + i * SPAN + 1.0 + 2.0 * k
        for dx in (-0.9, 0.9):
            pipes.node(f"p{i}{k}{dx}a", [x + dx, Y0 + 0.5, 0.12])
            pipes.node(f"p{i}{k}{dx}b", [x + dx, Y0 + LY - 0.5, 0.12])
            pipes.member(f"p{i}{k}{dx}a", f"p{i}{k}{dx}b")
pipes.node("ha", [X0 + 0.3, Y0 + 0.4, 0.3])
pipes.node("hb", [X0 + LX - 0.3, Y0 + 0.4, 0.3])
pipes.member("ha", "hb", profile=profile("round_tube", 0.076, 0.076, 0.004))
pipes.comment("and the irrigation boom's two 50 mm rails along the second span, hung under the girders")
for x in (X0 + SPAN + 1.2, X0 + SPAN + 6.8):
    pipes.node(f"rail{x}a", [x, Y0, HG - 0.55])
    pipes.node(f"rail{x}b", [x, Y0 + LY, HG - 0.55])
    pipes.member(f"rail{x}a", f"rail{x}b", profile=profile("round_tube", 0.05, 0.05, 0.003))
objs.append(ambiguous(pipes.obj()))

boom = Lattice(**{"class": "other", "reflectivity": 0.5, "joints": False,
                  "profile": profile("round_tube", 0.03, 0.03, 0.003)})
boom.comment("irrigation boom (other, ambiguous): a 7.6 m triangular tube truss (50 mm top tube, 30 mm "
             "lacing) on a trolley under the second span's girders, its y drawn per cloud")
bx0 = X0 + SPAN + 0.2
for k in range(9):
    x = bx0 + k * 0.95
    boom.node(f"t{k}", [x, 0.0, HG - 1.0])
    boom.node(f"l{k}", [x, -0.2, HG - 1.35])
    boom.node(f"r{k}", [x, 0.2, HG - 1.35])
    boom.member(f"l{k}", f"r{k}")
    boom.member(f"t{k}", f"l{k}")
    if k:
        boom.member(f"t{k - 1}", f"t{k}", profile=profile("round_tube", 0.05, 0.05, 0.003))
        boom.member(f"l{k - 1}", f"l{k}")
        boom.member(f"r{k - 1}", f"r{k}")
        boom.member(f"t{k - 1}", f"r{k}")
for x in (bx0 + 1.0, bx0 + 6.6):
    boom.node(f"h{x}a", [x, 0.0, HG - 1.0])
    boom.node(f"h{x}b", [x, 0.0, HG - 0.58])
    boom.member(f"h{x}a", f"h{x}b", profile=profile("box", 0.15, 0.2))
bo = ambiguous(boom.obj())
bo["position"] = Flow([0, uniform(-12.0, 12.0), 0])
objs.append(bo)
objs += [
    Comment("trolleys and bins on the path, workers; outside: a yard, a van, a shed, trees"),
    crates(uniform(2, 6), [X0 + 1, -0.6, 0], [X0 + LX - 1, 0.6, 0],
           [uniform(0.8, 1.4), uniform(0.5, 0.7), uniform(0.9, 1.8)],
           reflectivity=0.5),
    people(uniform(0, 4), [X0 + 1, -0.6, 0], [X0 + LX - 1, 0.6, 0]),
    vehicle([5.0, 2.0, 2.2], uniform(-12, 12), uniform(-22, -18), uniform(-10, 10)),
    box([LX / 2 + 8.0, 0.0, 2.5], [6.0, 10.0, 5.0], reflectivity=0.5),
    trees(uniform(4, 10), 30, 55, s=(0.7, 1.2)),
]
header = [
    "Fresh validation family N4 - Venlo glasshouse: thin lattice girders above benches and plants.",
    "Stands for: a 32 x 27 m Venlo greenhouse of 4 spans of 8 m (two roof ridges each) by 6 bays of",
    "4.5 m, gutter 4.5 m up: 100 mm box columns, 160 x 120 gutters, lattice girders across every",
    "span at every bay line (60 x 40 box chords, 0.5 m deep, 30 mm round-bar Warren lacing), ridge",
    "bars and 40 x 60 glazing bars (part 15) every 0.75 m, 30 mm X rods in the end bays. Glass",
    "(other, 20 mm, reflectivity 0.1) on the roof; the walls' roll-up screens open over a 0.6 m",
    "plinth; 32 benches with 8-16 plants each (drawn per cloud); trolleys,",
    "workers; outside a van, a shed and trees. Flat ground.",
    "Ambiguous (class other, ambiguous: true): the heating pipes (51 mm tubes in pairs on the floor",
    "under every bench row, a 76 mm header) - members lying on the ground, parallel to the columns'",
    "grid - the irrigation boom's two 50 mm rails under the girders, and the irrigation boom (a",
    "7.6 m triangular 30-50 mm tube truss hung under the girders of the second span, its y drawn",
    "per cloud). Not ambiguous: glass, plinth, benches, plants,",
    "trolleys, people, van, shed, trees.",
    "Sensor: on_structure on a column, a girder's bottom chord or lacing or a wind rod (parts 1, 3, 9;",
    "not the gutters, ridges, top chords or glazing bars, whose top faces are within 0.2 m of the",
    "glass: a robot there is out on the roof; face_normal, 20 cm off): on its side on a column, on",
    "the girders' thin chords and lacing 4-4.5 m up, under the glass.",
    "Exercises: the thinnest members of the suites (30-60 mm) in a dense, regular grid, under and",
    "beside glass sheets, over a floor of benches and plants; parallel pipes on the floor.",
    *generator_line("gen_greenhouse_venlo.py"),
]
sensor = {"placement": "on_structure", "members": Flow({"objects": ["greenhouse"], "parts": [1, 3, 9]}),
          "orientation": "face_normal", "mount_height": 0.2, "jitter": 0.02, "clearance": 0.05}
write_scene(path("greenhouse_venlo"), header, "fresh_greenhouse_venlo",
            {"type": "plane", "size": [120, 120], "reflectivity": 0.25},
            objs, sensor)
print(f"{lat.count()} members, {pipes.count()} pipes, {boom.count()} boom")
