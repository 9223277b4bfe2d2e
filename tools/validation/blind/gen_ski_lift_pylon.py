#!/usr/bin/python3
# Writes scenes/validation/blind/ski_lift_pylon.yaml: a chairlift line pylon - a tapered square
# angle-iron lattice tower with a box-truss crossarm, sheave trains, the haul rope with chairs,
# a ladder and a crossarm platform - on a steep, rocky, snow-free mountainside with scree and pines.
# Rerun: /usr/bin/python3 tools/validation/blind/gen_ski_lift_pylon.py   (or tools/validation/make-all.sh)
import math

from blindgen import (Comment, Flow, Lattice, Terrain, box, box_truss, crates, extend_to_ground,
                      generator_line, ground_box, path, profile, square_column, trees, uniform,
                      write_scene)

ROCKS = [(-4.0, 3.0, 1.2, 1.3), (3.5, -2.5, 0.9, 1.0), (6.0, 5.0, 1.6, 1.8), (-7.0, -6.0, 2.0, 2.2),
         (1.5, 8.0, 1.1, 1.2), (-2.0, -9.0, 1.4, 1.6), (9.0, -7.0, 2.2, 2.5), (-10.0, 10.0, 2.5, 3.0),
         (2.5, 2.8, 0.5, 0.6), (-2.6, -1.8, 0.45, 0.5), (12.0, 14.0, 3.0, 3.5), (-14.0, -16.0, 3.5, 4.0)]
T = Terrain([90, 130], [180, 260], slope=(0.08, 0.36), bumps=ROCKS)
W0, W1, H, PANELS = 2.4, 0.9, 14.0, 7
LEG = profile("l_angle", 0.1, 0.1, 0.01)
BRACE = profile("l_angle", 0.05, 0.05, 0.005)
CHORD = profile("l_angle", 0.08, 0.08, 0.008)
ARM_HALF, ROPE_X = 3.3, 2.9

gmax = max(T.h(sx * W0 / 2, sy * W0 / 2) for sx in (-1, 1) for sy in (-1, 1))
Z0 = gmax + 0.5                  # the first panel's base, 0.5 m above the highest footing
TOP = Z0 + H
lat = Lattice(**{"class": "structure", "reflectivity": 0.45, "profile": BRACE, "joints": False})
lat.comment("tower: 100 x 100 x 10 legs heel out, L 50 X bracing, 7 panels of 2 m, 2.4 -> 0.9 m")
name = square_column(lat, "t", (0.0, 0.0), Z0, TOP, W0, W1, PANELS, "x", LEG, BRACE)
lat.comment("leg extensions down each leg's line into its footing, X-braced on the downhill faces")
feet = []
for k in range(4):
    a, b = lat.nodes[name(0, k)], lat.nodes[name(1, k)]
    f = extend_to_ground(a, b, T, sink=0.2)
    feet.append(lat.node(f"foot{k}", f))
    lat.member(feet[k], name(0, k), profile=LEG, part=1)
for k in range(4):
    n = (k + 1) % 4
    lat.member(feet[k], name(0, n), part=3)
    lat.member(feet[n], name(0, k), part=3)
lat.comment("crossarm: a 6.6 m four-chord Warren box truss, 0.8 x 0.8 m, across the line on the head")
box_truss(lat, "arm", -ARM_HALF, ARM_HALF, 8, lambda t: (0.8, 0.8), CHORD, BRACE, pattern="warren",
          z0=TOP, chord_parts=(14, 14))
objs = [dict(lat.obj(), name="pylon")]
objs.append(Comment("footings (other), one per leg"))
for f in feet:
    p = lat.nodes[f]
    objs.append(ground_box(T, p[0], p[1], [1.0, 1.0, 0.8], sink=0.4, reflectivity=0.35))

amb = Lattice(**{"class": "other", "reflectivity": 0.45, "joints": False,
                 "profile": profile("round_bar", 0.05)})
amb.comment("haul rope (50 mm) over both sheave trains: down the line at 30 %, up it at 40 %")
zr = TOP - 0.75
for s, x in (("w", -ROPE_X), ("e", ROPE_X)):
    amb.node(f"r{s}0", [x, -55.0, zr - 0.30 * 55.0])
    amb.node(f"r{s}1", [x, 0.0, zr])
    amb.node(f"r{s}2", [x, 55.0, zr + 0.40 * 55.0])
    amb.member(f"r{s}0", f"r{s}1")
    amb.member(f"r{s}1", f"r{s}2")
amb.comment("ladder on the -y face (60 x 10 stiles, 25 mm rungs every 0.3 m), 0.35 m out, on its batter")


def face_y(z):
    return -(W0 + (W1 - W0) * (z - Z0) / H) / 2 - 0.35


gl = T.h(0.0, face_y(Z0) - 0.3) + 0.1
for sx in (-0.2, 0.2):
    amb.node(f"ls{sx:+.1f}a", [sx, face_y(gl), gl])
    amb.node(f"ls{sx:+.1f}b", [sx, face_y(TOP), TOP + 0.8])
    amb.member(f"ls{sx:+.1f}a", f"ls{sx:+.1f}b", profile=profile("flat_bar", 0.06, 0.01), roll_deg=90)
z, k = gl + 0.3, 0
while z < TOP + 0.7:
    amb.node(f"lr{k}a", [-0.2, face_y(z), z])
    amb.node(f"lr{k}b", [0.2, face_y(z), z])
    amb.member(f"lr{k}a", f"lr{k}b", profile=profile("round_bar", 0.025))
    z += 0.3
    k += 1
amb.comment("crossarm platform handrail (42 mm posts and rail) along the +y side of the arm")
for j in range(9):
    x = -ARM_HALF + j * 2 * ARM_HALF / 8
    amb.node(f"hp{j}a", [x, 0.75, TOP + 0.05])
    amb.node(f"hp{j}b", [x, 0.75, TOP + 1.1])
    amb.member(f"hp{j}a", f"hp{j}b", profile=profile("round_tube", 0.042, 0.042, 0.003))
    if j:
        amb.member(f"hp{j - 1}b", f"hp{j}b", profile=profile("round_tube", 0.042, 0.042, 0.003))
amb.comment("chair hangers (40 mm) on the rope either side of the pylon")
chairs = []
for s, x in (("w", -ROPE_X), ("e", ROPE_X)):
    for j, y in enumerate((-14.0, 9.0) if s == "w" else (-6.0, 17.0)):
        zz = zr + (0.30 if y < 0 else 0.40) * y
        amb.node(f"ch{s}{j}a", [x, y, zz])
        amb.node(f"ch{s}{j}b", [x, y, zz - 2.2])
        amb.member(f"ch{s}{j}a", f"ch{s}{j}b", profile=profile("round_tube", 0.04, 0.04, 0.003))
        chairs.append([x, y, zz - 2.4])
objs.append(dict(amb.obj(), ambiguous=True))
objs.append(Comment("sheave trains (other): 3.2 m beams of wheels under the arm ends; the platform "
                    "grating on the arm; chairs (seat, back) on their hangers"))
for x in (-ROPE_X, ROPE_X):
    objs.append(box([x, 0.0, zr + 0.1], [0.35, 3.2, 0.45], reflectivity=0.5))
objs.append(box([0.0, 0.45, TOP + 0.03], [2 * ARM_HALF, 0.7, 0.04], reflectivity=0.4))
for c in chairs:
    objs.append(box(c, [1.8, 0.6, 0.1], reflectivity=0.5))
    objs.append(box([c[0], c[1] + 0.3, c[2] + 0.35], [1.8, 0.08, 0.6], reflectivity=0.5))
objs += [
    Comment("scree and boulders (other, tumbled), some against the footings; a few small pines"),
    crates(uniform(25, 45), [-20, -25, 0], [20, 25, 0], [uniform(0.2, 1.6), uniform(0.2, 1.2), uniform(0.15, 0.9)],
           rocks=True, reflectivity=0.3, keep_out=["pylon"], keep_out_margin=0.1),
    crates(uniform(6, 12), [-2.2, -2.2, 0], [2.2, 2.2, 0], [uniform(0.2, 0.5), uniform(0.2, 0.4), uniform(0.15, 0.3)],
           rocks=True, reflectivity=0.3),
    trees(uniform(3, 9), 6, 35, species="pine", s=(0.3, 0.7)),
    Comment("a lift maintenance quad parked on the access track, per cloud"),
    {"type": "box", "class": "other", "size": Flow([2.1, 1.2, 1.2]),
     "position": Flow([uniform(5.5, 8.0), uniform(-4, 4), 0]), "rotation_deg": Flow([0, 0, uniform(60, 120)]),
     "on_ground": True, "reflectivity": 0.5},
]
header = [
    "Blind validation family B6 - chairlift line pylon on a rocky mountainside (no snow).",
    "Stands for: a 14 m square tapered angle-iron lattice pylon (2.4 -> 0.9 m, 7 panels: 100 x 100",
    "x 10 legs heel out, L 50 X bracing) on a 36 % slope with rock outcrops, its legs extended on",
    "their own lines into footings at four heights, the extensions X-braced; a 6.6 m Warren box-",
    "truss crossarm (L 80 chords) with sheave trains, a platform and handrail; the haul rope with",
    "four chairs; a ladder on the downhill face; scree, boulders (some inside and against the",
    "footings), a few small pines, a maintenance quad. Fixed pylon and terrain (slope + bumps,",
    "heights computed in the generator); rocks, pines, quad and sensor vary per cloud.",
    "Ambiguous (class other, ambiguous: true): the 50 mm haul rope (straight, through the arm's",
    "ends, 110 m long), the chair hangers (40 mm tubes), the ladder (flat-bar stiles, 25 mm rungs),",
    "the platform handrail (42 mm posts and rail). Not ambiguous: sheave trains, chairs, grating,",
    "footings, rocks.",
    "Sensor: on_structure on any pylon member (face_normal, 25 cm off): on its side on a leg or",
    "tilted on a brace or on the arm, 0-15 m above steep ground.",
    "Exercises: steep rough ground with boulders touching the lattice; a rope line through the",
    "scan; leg extensions of four lengths.",
    *generator_line("gen_ski_lift_pylon.py"),
]
sensor = {"placement": "on_structure", "members": Flow({"objects": ["pylon"]}),
          "orientation": "face_normal", "mount_height": 0.25, "jitter": 0.02, "clearance": 0.05}
write_scene(path("ski_lift_pylon"), header, "blind_ski_lift_pylon", T.spec(), objs, sensor)
print(f"{lat.count()} members, {amb.count()} ambiguous, feet at "
      + ", ".join(f"{lat.nodes[f][2]:.2f}" for f in feet) + f", Z0 {Z0:.2f}")
