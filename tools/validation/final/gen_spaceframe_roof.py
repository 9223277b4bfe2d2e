#!/usr/bin/python3
# Writes scenes/validation/final/spaceframe_roof.yaml: a double-layer square-on-offset-square
# tube space-frame canopy roof on six tree columns, its roof deck on top, a forecourt with pump
# islands, cars and lamp posts under and around it; sensor below it, tipped to look up.
# Rerun: /usr/bin/python3 tools/validation/final/gen_spaceframe_roof.py   (or tools/validation/make-all.sh)
from finalgen import (Comment, Flow, Lattice, box, choice, profile, repo_path, rod_box, uniform,
                      write_scene)

A, NX, NY = 1.8, 10, 7           # top-layer grid: 10 x 7 cells of 1.8 m (18 x 12.6 m)
H, D = 5.8, 1.3                  # bottom layer at 5.8 m, top layer 1.3 m above it
X0, Y0 = -NX * A / 2, -NY * A / 2
TOP = profile("round_tube", 0.076, 0.076, 0.005)
BOT = profile("round_tube", 0.089, 0.089, 0.005)
DIAG = profile("round_tube", 0.06, 0.06, 0.004)
COL = profile("round_tube", 0.32, 0.32, 0.012)
BRANCH = profile("round_tube", 0.14, 0.14, 0.008)
COLS = [(1, 1), (4, 1), (8, 1), (1, 5), (4, 5), (8, 5)]   # bottom-layer nodes the columns carry

lat = Lattice(**{"class": "structure", "reflectivity": 0.5, "profile": DIAG, "joints": True})
for i in range(NX + 1):
    for j in range(NY + 1):
        lat.node(f"t{i}_{j}", [X0 + i * A, Y0 + j * A, H + D])
for i in range(NX):
    for j in range(NY):
        lat.node(f"b{i}_{j}", [X0 + (i + 0.5) * A, Y0 + (j + 0.5) * A, H])
lat.comment("top chords: 76 mm tubes on the 1.8 m grid")
for i in range(NX + 1):
    for j in range(NY + 1):
        if i < NX:
            lat.member(f"t{i}_{j}", f"t{i + 1}_{j}", profile=TOP)
        if j < NY:
            lat.member(f"t{i}_{j}", f"t{i}_{j + 1}", profile=TOP)
lat.comment("bottom chords: 89 mm tubes on the offset grid")
for i in range(NX):
    for j in range(NY):
        if i < NX - 1:
            lat.member(f"b{i}_{j}", f"b{i + 1}_{j}", profile=BOT)
        if j < NY - 1:
            lat.member(f"b{i}_{j}", f"b{i}_{j + 1}", profile=BOT)
lat.comment("diagonals: 60 mm tubes from every bottom node up to its four top nodes")
for i in range(NX):
    for j in range(NY):
        for di in (0, 1):
            for dj in (0, 1):
                lat.member(f"b{i}_{j}", f"t{i + di}_{j + dj}")
lat.comment("tree columns: 323 mm tubes, four 140 mm branches from 1.6 m below the head")
for n, (i, j) in enumerate(COLS):
    x, y = X0 + (i + 0.5) * A, Y0 + (j + 0.5) * A
    lat.node(f"c{n}f", [x, y, 0.0])
    lat.node(f"c{n}h", [x, y, H - 1.6])
    lat.member(f"c{n}f", f"c{n}h", profile=COL, part=1)
    lat.member(f"c{n}h", f"b{i}_{j}", profile=COL, part=1)
    for di, dj in ((-1, 0), (1, 0), (0, -1), (0, 1)):
        lat.member(f"c{n}h", f"b{i + di}_{j + dj}", profile=BRANCH, part=3)

objs = [dict(lat.obj(), name="roof")]
zt = H + D
objs += [
    Comment("roof deck (other): purlins and sheeting as one 0.15 m slab resting on the top chords"),
    box([0.0, 0.0, zt + 0.038 + 0.075], [NX * A + 0.6, NY * A + 0.6, 0.15], reflectivity=0.3),
    Comment("fascia (other): 0.9 m plates hanging round the roof's edge, 0.4 m out"),
    box([0.0, Y0 - 0.3, zt - 0.2], [NX * A + 0.6, 0.05, 0.9], reflectivity=0.7),
    box([0.0, -Y0 + 0.3, zt - 0.2], [NX * A + 0.6, 0.05, 0.9], reflectivity=0.7),
    box([X0 - 0.3, 0.0, zt - 0.2], [0.05, NY * A + 0.6, 0.9], reflectivity=0.7),
    box([-X0 + 0.3, 0.0, zt - 0.2], [0.05, NY * A + 0.6, 0.9], reflectivity=0.7),
]
objs.append(Comment("pump islands (other): kerbed plinths with two dispensers each"))
for x in (-5.4, 0.0, 5.4):
    objs.append(box([x, 0.0, 0.1], [1.2, 5.0, 0.2], reflectivity=0.45))
    for y in (-1.3, 1.3):
        objs.append(box([x, y, 1.05], [0.6, 1.0, 1.7], reflectivity=0.6))
    objs.append(Comment("a 0.1 m bollard at each island end (other)"))
    for y in (-2.7, 2.7):
        objs.append(box([x, y, 0.5], [0.1, 0.1, 1.0], reflectivity=0.5))
objs += [
    Comment("cars at the pumps and passing (parallelepiped), in the four lanes beside the islands, "
            "drawn per cloud"),
    {"type": "parallelepipeds", "count": uniform(2, 6),
     "size": Flow([uniform(3.8, 4.8), uniform(1.7, 1.9), uniform(1.4, 1.7)]),
     "position": Flow([choice(-8.1, -2.7, 2.7, 8.1), uniform(-4, 4), 0.0]), "on_ground": True,
     "rotation": "rpy", "rotation_deg": Flow([0, 0, choice(88, 90, 92, 270)]), "no_overlap": True,
     "sensor_clearance": 0.6},
    Comment("shop (other) beside the canopy, price-sign pylon and lamp posts (other, 0.15 m poles)"),
    box([0.0, 13.0, 2.0], [16.0, 8.0, 4.0], reflectivity=0.55),
    box([-13.0, -9.0, 3.5], [0.4, 2.0, 7.0], reflectivity=0.6),
    box([12.0, -8.0, 4.0], [0.15, 0.15, 8.0], reflectivity=0.5),
    box([-12.0, 6.0, 4.0], [0.15, 0.15, 8.0], reflectivity=0.5),
    rod_box([12.0, -8.0, 8.0], [11.0, -8.0, 8.0], 0.12),
    rod_box([-12.0, 6.0, 8.0], [-11.0, 6.0, 8.0], 0.12),
    Comment("air / water tower and bins (other)"),
    box(Flow([uniform(9.5, 11.0), uniform(2, 5), 0.7]), [0.5, 0.5, 1.4], reflectivity=0.5),
    {"type": "parallelepipeds", "class": "other", "count": uniform(1, 4),
     "size": Flow([uniform(0.5, 1.2), uniform(0.5, 0.8), uniform(0.8, 1.3)]),
     "position": Flow({"uniform": [[-10, -7, 0], [10, -6.5, 0]]}), "on_ground": True,
     "rotation": "rpy", "rotation_deg": Flow([0, 0, uniform(0, 360)]), "no_overlap": True,
     "sensor_clearance": 0.5},
    {"type": "trees", "species": choice("oak", "pine"), "count": uniform(3, 7),
     "distance": uniform(16, 28),
     "scale": Flow([uniform(0.6, 1.1), uniform(0.6, 1.1), uniform(0.6, 1.2)])},
]

header = [
    "Final validation family F3 - space-frame canopy roof on tree columns, sensor below looking up.",
    "Stands for: a filling-station / bus-station canopy: an 18 x 12.6 m double-layer square-on-",
    "offset-square tube space frame (1.8 m grid, 1.3 m deep; 76 mm top and 89 mm bottom chords,",
    "60 mm diagonals, node cubes) 5.8-7.1 m up on six 323 mm tube columns with four 140 mm",
    "branches each; its roof deck (a slab resting on the top chords) and 0.9 m fascia plates",
    "around it. Pump islands with dispensers and bollards, 2-6 cars, the shop, a price-sign",
    "pylon, lamp posts, bins and trees. Flat concrete ground.",
    "Class other (none marked ambiguous: planes and free-standing posts): the roof deck and fascia",
    "(large planes touching the top chords), the lamp posts and their arms (0.12-0.15 m), the",
    "bollards (0.1 m posts).",
    "Sensor: free under the roof (0.5-2.5 m above the ground, clear of the columns), turned fixed",
    "roll 70 deg, yaw 25 deg: a robot at the foot of a column tipped back to look up; the scan fan",
    "sweeps over the roof soffit overhead and down to the ground on the other side.",
    "Exercises: a lattice seen from below against a ceiling-like plane that touches it; a layer",
    "of structure 6-7 m up with ground and cars under it; big vertical columns next to lamp posts",
    "and bollards; a tilted scan.",
    "Generated by tools/validation/final/gen_spaceframe_roof.py (rerun: /usr/bin/python3 "
    "tools/validation/final/gen_spaceframe_roof.py).",
]
ground = {"type": "plane", "size": Flow([80, 80]), "reflectivity": 0.3}
sensor = {"region": {"min": Flow([X0 + 0.8, Y0 + 0.8, 0.5]), "max": Flow([-X0 - 0.8, -Y0 - 0.8, 2.5])},
          "rotation": "fixed", "rotation_deg": Flow([70, 0, 25]), "clearance": 0.3}
write_scene(repo_path("scenes", "validation", "final", "spaceframe_roof.yaml"), header,
            "final_spaceframe_roof", ground, objs, sensor)
print(f"{lat.count()} members")
