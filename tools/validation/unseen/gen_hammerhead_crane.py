#!/usr/bin/python3
# Writes scenes/validation/unseen/hammerhead_crane.yaml: a flat-top (hammerhead) tower crane on a
# building site - a square L-angle mast, a horizontal four-chord box-truss jib with a trolley, hoist
# ropes and a hanging load, a counter-jib carrying concrete ballast, base ballast blocks, a
# building under construction, cabins, containers and stacks of rebar.
# Rerun: /usr/bin/python3 tools/validation/unseen/gen_hammerhead_crane.py
from unseengen import (Comment, Flow, Lattice, Terrain, ambiguous, box, box_truss, crates,
                       generator_line, path, profile, square_column, trees, uniform,
                       write_scene)

T = Terrain([140, 140], [140, 140], slope=(0.01, 0.015),
            bumps=[(-22, 14, 2.2, 4), (-26, 20, 1.6, 3), (25, -24, 1.4, 5), (30, 30, -0.8, 6)])
W, H, PANELS = 1.7, 30.0, 12
LEG = profile("l_angle", 0.15, 0.15, 0.014)
BRACE = profile("l_angle", 0.075, 0.075, 0.007)
CHORD = profile("l_angle", 0.1, 0.1, 0.009)
LACE = profile("round_tube", 0.06, 0.06, 0.004)
CJ_CHORD = profile("i_beam", 0.14, 0.2, 0.009)
Z0 = T.h(0, 0) + 0.35           # top of the foundation block, its base sunk
ZT = Z0 + H                      # mast top
ZJ = ZT + 1.6                    # jib bottom chords, on the slewing unit
JIB, CJIB = 42.0, 15.0

lat = Lattice(**{"class": "structure", "reflectivity": 0.5, "profile": BRACE, "joints": False})
lat.comment("mast: 1.7 m square, 12 panels of 2.5 m, L 150 legs heel out, L 75 zig-zag bracing")
square_column(lat, "m", (0.0, 0.0), Z0, ZT, W, W, PANELS, "zigzag", LEG, BRACE)
lat.comment("slewing-unit frame on the mast top: four L 150 posts up to the jib's heel")
for k, (sx, sy) in enumerate(((1, 1), (-1, 1), (-1, -1), (1, -1))):
    lat.node(f"sp{k}a", [sx * W / 2, sy * W / 2, ZT])
    lat.node(f"sp{k}b", [sx * 0.9, sy * 0.6, ZJ])
    lat.member(f"sp{k}a", f"sp{k}b", profile=LEG, part=1)
lat.comment("jib: 42 m four-chord Warren box truss, 1.2 m wide, 1.5 -> 0.8 m deep, L 100 chords, 60 mm lacing")
box_truss(lat, "j", 0.9, JIB, 21, lambda t: (1.2, 1.5 - 0.7 * t), CHORD, LACE, pattern="warren",
          z0=ZJ, chord_parts=(8, 9))
lat.comment("counter-jib: 15 m, 1.8 m wide, 0.6 m deep, I 140 x 200 chords, Pratt webs")
box_truss(lat, "c", -CJIB, -0.9, 6, lambda t: (1.8, 0.6), CJ_CHORD, LACE, pattern="pratt",
          z0=ZJ, chord_parts=(8, 9))
for c in ("bs", "bn"):
    lat.member(f"j_0{c}", f"c_6{c}", profile=CJ_CHORD, part=9)
objs = [dict(lat.obj(), name="crane")]
objs += [
    Comment("foundation block, base ballast on its four sides, slewing unit, cab, hoist winch (other)"),
    box([0, 0, Z0 - 0.75], [6.0, 6.0, 1.5], reflectivity=0.35),
    box([2.1, 0, Z0 + 0.6], [1.0, 3.0, 1.2], reflectivity=0.35),
    box([-2.1, 0, Z0 + 0.6], [1.0, 3.0, 1.2], reflectivity=0.35),
    box([0, 0, ZT + 0.8], [1.6, 1.6, 1.0], reflectivity=0.5),
    box([0.6, 1.6, ZT + 1.2], [2.2, 1.3, 2.0], reflectivity=0.6),
    box([-4.0, 0, ZJ + 0.9], [2.0, 1.4, 1.1], reflectivity=0.55),
    Comment("counter-jib ballast: five concrete slabs standing on the chords at its tail (other)"),
]
for k in range(5):
    objs.append(box([-CJIB + 0.4 + 0.55 * k, 0, ZJ + 0.6 + 1.1], [0.5, 2.0, 2.2], reflectivity=0.35))

hoist = Lattice(**{"class": "other", "reflectivity": 0.4, "joints": False,
                   "profile": profile("round_bar", 0.03)})
hoist.comment("trolley (a 1.6 x 1.3 x 0.5 box member) on the jib's bottom chords, four 30 mm hoist "
              "falls to the hook block, four slings to a bundle of six I 200 beams 6 m long; the "
              "whole group at a trolley position drawn per cloud")
hoist.node("ta", [-0.8, 0, ZJ - 0.05])
hoist.node("tb", [0.8, 0, ZJ - 0.05])
hoist.member("ta", "tb", profile=profile("box", 1.3, 0.5))
zh = Z0 + 11.0
for k, (dx, dy) in enumerate(((0.3, 0.25), (-0.3, 0.25), (-0.3, -0.25), (0.3, -0.25))):
    hoist.node(f"f{k}a", [dx, dy, ZJ - 0.3])
    hoist.node(f"f{k}b", [dx * 0.4, dy * 0.4, zh + 0.6])
    hoist.member(f"f{k}a", f"f{k}b")
hoist.node("ha", [0, 0, zh + 0.6])
hoist.node("hb", [0, 0, zh - 0.2])
hoist.member("ha", "hb", profile=profile("box", 0.5, 0.4))
for k, (dx, dy) in enumerate(((2.5, 0.3), (-2.5, 0.3), (2.5, -0.3), (-2.5, -0.3))):
    hoist.node(f"s{k}", [dx, dy, zh - 3.0])
    hoist.member("hb", f"s{k}", profile=profile("round_bar", 0.03))
for k in range(6):
    y = -0.25 + 0.1 * (k % 6)
    hoist.node(f"b{k}a", [-3.0, y, zh - 3.1])
    hoist.node(f"b{k}b", [3.0, y, zh - 3.1])
    hoist.member(f"b{k}a", f"b{k}b", profile=profile("i_beam", 0.1, 0.2, 0.008))
hg = hoist.obj()
hg["position"] = Flow([uniform(8.0, 38.0), 0, 0])
objs.append(ambiguous(hg))

ladder = Lattice(**{"class": "other", "reflectivity": 0.45, "joints": False,
                    "profile": profile("round_bar", 0.025)})
ladder.comment("mast ladder inside the +y face (flat-bar stiles, 25 mm rungs every 0.3 m) and "
               "the counter-jib walkway handrails (42 mm posts and rails, both sides)")
for sx in (-0.2, 0.2):
    ladder.node(f"s{sx:+.1f}a", [sx, W / 2 - 0.2, Z0])
    ladder.node(f"s{sx:+.1f}b", [sx, W / 2 - 0.2, ZT + 1.0])
    ladder.member(f"s{sx:+.1f}a", f"s{sx:+.1f}b", profile=profile("flat_bar", 0.06, 0.012), roll_deg=90)
k, z = 0, Z0 + 0.3
while z < ZT + 1.0:
    ladder.node(f"r{k}a", [-0.2, W / 2 - 0.2, z])
    ladder.node(f"r{k}b", [0.2, W / 2 - 0.2, z])
    ladder.member(f"r{k}a", f"r{k}b")
    z += 0.3
    k += 1
tube = profile("round_tube", 0.042, 0.042, 0.003)
for sy in (-1, 1):
    for j in range(7):
        x = -11.6 + j * (11.6 - 1.1) / 6
        ladder.node(f"hp{sy}{j}a", [x, sy * 0.9, ZJ + 0.6])
        ladder.node(f"hp{sy}{j}b", [x, sy * 0.9, ZJ + 1.65])
        ladder.member(f"hp{sy}{j}a", f"hp{sy}{j}b", profile=tube)
        if j:
            ladder.member(f"hp{sy}{j - 1}b", f"hp{sy}{j}b", profile=tube)
objs.append(ambiguous(ladder.obj()))

objs.append(Comment("building under construction north of the crane: slabs on 0.4 m concrete columns (other)"))
for lvl in range(3):
    objs.append(box([0, 15.0, T.h(0, 15) + 0.1 + 3.3 * lvl], [24.0, 12.0, 0.25], reflectivity=0.4))
    if lvl < 2:
        for cx in (-11.0, -5.5, 0.0, 5.5, 11.0):
            for cy in (10.0, 15.0, 20.0):
                objs.append(box([cx, cy, T.h(0, 15) + 0.1 + 3.3 * lvl + 1.65], [0.4, 0.4, 3.1],
                                reflectivity=0.4))
objs += [
    Comment("site cabins and containers (other), per cloud along the south fence"),
    {"type": "parallelepipeds", "class": "other", "count": uniform(3, 6),
     "size": Flow([uniform(6.0, 12.0), 2.4, uniform(2.5, 2.6)]),
     "position": Flow({"uniform": [[-25, -22, 0], [25, -14, 0]]}), "on_ground": True, "rotation": "rpy",
     "rotation_deg": Flow([0, 0, uniform(-8, 8)]), "no_overlap": True, "reflectivity": 0.5},
    Comment("rebar and formwork stacks, pallets of blocks near the crane base, per cloud (other)"),
    crates(uniform(8, 18), [-14, -12, 0], [14, 6, 0], [uniform(0.8, 6.0), uniform(0.4, 1.6), uniform(0.2, 1.2)],
           reflectivity=0.4, keep_out=["crane"], keep_out_margin=0.6),
    {"type": "box", "class": "other", "size": Flow([7.5, 2.5, 3.2]),
     "position": Flow([uniform(-18, -10), uniform(-10, -4), 0]), "rotation_deg": Flow([0, 0, uniform(0, 360)]),
     "on_ground": True, "reflectivity": 0.5},
    trees(uniform(2, 6), 28, 55, s=(0.6, 1.1)),
]
header = [
    "Unseen validation family U1 - hammerhead (flat-top) tower crane on a building site.",
    "Stands for: a 30 m square mast (1.7 m, 12 panels: L 150 x 14 legs heel out, L 75 zig-zag",
    "bracing and struts), a slewing-unit frame, a 42 m horizontal four-chord Warren jib (1.2 m wide,",
    "1.5 -> 0.8 m deep: L 100 chords, 60 mm tube lacing), a 15 m counter-jib (I 140 x 200 chords,",
    "Pratt webs) carrying five concrete ballast slabs; foundation block and base ballast, cab,",
    "winch; a trolley with hoist falls and a hanging bundle of beams at a position drawn per cloud;",
    "a three-storey concrete frame under construction 9 m north, cabins, containers, rebar stacks,",
    "a truck, a few trees. Fixed crane and terrain (slope + bumps, heights computed in the",
    "generator); the hoist group, cabins, stacks, truck, trees and the sensor vary per cloud.",
    "Ambiguous (class other, ambiguous: true): the hoist group - 30 mm falls and slings, the",
    "bundle of I 200 beams (members of lattice size, hung under the jib), with the trolley and hook",
    "block; the mast ladder (flat-bar stiles, 25 mm rungs, inside a face) and the counter-jib",
    "handrails (42 mm tubes). Not ambiguous: ballast, cab, building, cabins, stacks (blocks).",
    "Sensor: on_structure on any crane member (face_normal, 25 cm off): on its side on the mast",
    "0-30 m up, or on the jib 32 m up, looking down at the site.",
    "Exercises: two long horizontal trusses at right angles to a mast; concrete blocks resting on",
    "the lattice; a column-and-slab building beside it (not structure); a hanging load of beams.",
    *generator_line("gen_hammerhead_crane.py"),
]
sensor = {"placement": "on_structure", "members": Flow({"objects": ["crane"]}),
          "orientation": "face_normal", "mount_height": 0.25, "jitter": 0.02, "clearance": 0.05}
write_scene(path("hammerhead_crane"), header, "unseen_hammerhead_crane", T.spec(), objs, sensor)
print(f"{lat.count()} members, {hoist.count()} hoist, {ladder.count()} ladder/handrail")
