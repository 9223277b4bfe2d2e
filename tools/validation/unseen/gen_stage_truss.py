#!/usr/bin/python3
# Writes scenes/validation/unseen/stage_truss.yaml: an outdoor event stage's ground-supported roof
# grid - four 0.4 m aluminium box-truss towers and five 0.52 m box trusses 10.5 m up - with line
# arrays, lights and an LED wall hung from it, the stage deck, speaker stacks, a crowd barrier, a
# front-of-house tent, crew and an audience, in a park.
# Rerun: /usr/bin/python3 tools/validation/unseen/gen_stage_truss.py
from unseengen import (Comment, Flow, Lattice, ambiguous, box, box_truss, generator_line, move_nodes,
                       path, people, profile, square_column, trees, turn_nodes, uniform, write_scene)

HX, HY, ZR = 7.5, 5.5, 10.5      # tower centres at (+-HX, +-HY); roof trusses' bottom chords at ZR
CHORD = profile("round_tube", 0.05, 0.05, 0.004)
LACE = profile("round_tube", 0.03, 0.03, 0.003)
SEC = 0.52

lat = Lattice(**{"class": "structure", "reflectivity": 0.6, "profile": LACE, "joints": False})
lat.comment("four towers: 0.4 m square box truss, 50 mm chords, 30 mm zig-zag lacing, 21 panels of 0.5 m")
for k, (sx, sy) in enumerate(((1, 1), (-1, 1), (-1, -1), (1, -1))):
    square_column(lat, f"w{k}", (sx * HX, sy * HY), 0.0, ZR, 0.4, 0.4, 21, "zigzag", CHORD, LACE)
lat.comment("roof grid: 0.52 m box trusses (50 mm chords, 30 mm Warren lacing on all faces) front, "
            "back, both sides and down the middle")
n = 25
box_truss(lat, "rf", -HX, HX, n, lambda t: (SEC, SEC), CHORD, LACE, y0=-HY, z0=ZR)
box_truss(lat, "rb", -HX, HX, n, lambda t: (SEC, SEC), CHORD, LACE, y0=HY, z0=ZR)
for tag, x in (("rl", -HX), ("rr", HX), ("rm", 0.0)):
    box_truss(lat, tag, -HY, HY, 18, lambda t: (SEC, SEC), CHORD, LACE, z0=ZR + (0.06 if tag == "rm" else 0.0))
    turn_nodes(lat, tag + "_", (0.0, 0.0), 90.0)
    move_nodes(lat, tag + "_", (x, 0.0, 0.0))
objs = [dict(lat.obj(), name="stage_truss")]
objs += [
    Comment("tower base plates and ballast, sleeve blocks and hoists at the tower heads (other)"),
]
for sx, sy in ((1, 1), (-1, 1), (-1, -1), (1, -1)):
    objs.append(box([sx * HX, sy * HY, 0.05], [1.2, 1.2, 0.1], reflectivity=0.5))
    objs.append(box([sx * HX, sy * HY, ZR - 0.35], [0.6, 0.6, 0.5], reflectivity=0.5))
    objs.append(box([sx * (HX + 1.2), sy * HY, 0.5], [1.0, 1.0, 1.0], reflectivity=0.35))
objs += [
    Comment("stage deck 1.5 m high (other), an LED wall hung from the back truss, two line arrays "
            "from the front truss's ends, speaker stacks and sub-bass blocks on the ground"),
    box([0, 0.5, 0.75], [14.0, 9.0, 1.5], reflectivity=0.4),
    box([0, HY - 0.2, 6.0], [11.0, 0.2, 6.5], reflectivity=0.1),
    box([-HX + 0.9, -HY - 0.3, 7.6], [0.8, 0.65, 4.6], rotation_deg=[6, 0, 0], reflectivity=0.25),
    box([HX - 0.9, -HY - 0.3, 7.6], [0.8, 0.65, 4.6], rotation_deg=[6, 0, 0], reflectivity=0.25),
    box([-HX - 2.0, -HY, 1.2], [1.4, 1.0, 2.4], reflectivity=0.25),
    box([HX + 2.0, -HY, 1.2], [1.4, 1.0, 2.4], reflectivity=0.25),
    Comment("moving-head lights (0.4 m, other) under the front, middle and back trusses"),
]
for y in (-HY, HY):
    for x in (-4.5, -1.5, 1.5, 4.5):
        objs.append(box([x, y, ZR - 0.35], [0.4, 0.4, 0.5], reflectivity=0.3))
for y in (-3.0, 0.0, 3.0):
    objs.append(box([0.0, y, ZR - 0.3], [0.4, 0.4, 0.5], reflectivity=0.3))

amb = Lattice(**{"class": "other", "reflectivity": 0.5, "joints": False,
                 "profile": profile("round_tube", 0.048, 0.048, 0.003)})
amb.comment("crowd barrier 2.5 m in front of the deck (other): 20 steel sections of 1 m, posts, rails "
            "and a raking stay each; four 30 mm hoist chains from the roof corners to the tower sleeves")
yb = -HY - 2.5
for j in range(21):
    x = -10.0 + j
    amb.node(f"b{j}a", [x, yb, 0.0])
    amb.node(f"b{j}b", [x, yb, 1.2])
    amb.node(f"b{j}m", [x, yb, 0.6])
    amb.node(f"b{j}f", [x, yb + 0.9, 0.0])
    amb.member(f"b{j}a", f"b{j}b")
    amb.member(f"b{j}b", f"b{j}f")
    if j:
        amb.member(f"b{j - 1}b", f"b{j}b")
        amb.member(f"b{j - 1}m", f"b{j}m")
for k, (sx, sy) in enumerate(((1, 1), (-1, 1), (-1, -1), (1, -1))):
    amb.node(f"c{k}a", [sx * (HX - 0.6), sy * HY, ZR + SEC])
    amb.node(f"c{k}b", [sx * (HX - 0.3), sy * HY, ZR - 1.6])
    amb.member(f"c{k}a", f"c{k}b", profile=profile("round_bar", 0.03))
objs.append(ambiguous(amb.obj()))
objs += [
    Comment("front-of-house tent and desk, crew on the deck, the audience behind the barrier, per cloud"),
    box([0, -24.0, 1.4], [5.0, 4.0, 2.8], reflectivity=0.7),
    people(uniform(2, 6), [-6, -3.5, 2.4], [6, 4.5, 2.4], on_ground=False),
    people(uniform(40, 110), [-14, -28, 0], [14, -HY - 3.4, 0]),
    trees(uniform(5, 12), 20, 45, centre=Flow([0, 12, 0]), s=(0.7, 1.2)),
]
header = [
    "Unseen validation family U7 - event stage: ground-supported aluminium box-truss roof grid.",
    "Stands for: a 15 x 11 m festival stage roof: four 0.4 m square box-truss towers 10.5 m high",
    "(50 mm tube chords, 30 mm zig-zag lacing, 0.5 m panels) and a grid of 0.52 m box trusses",
    "(front, back, sides, middle; 50 mm chords, 30 mm Warren lacing on all four faces) at 10.5 m;",
    "base plates, ballast, sleeve blocks; a 1.5 m stage deck, an LED wall and two line arrays hung",
    "from the roof, moving-head lights, speaker stacks; a crowd barrier; a front-of-house tent;",
    "2-6 crew on the deck, 40-110 people in the audience, park trees. Fixed roof and stage on a",
    "flat field; people, trees and the sensor vary per cloud.",
    "Ambiguous (class other, ambiguous: true): the crowd barrier (48 mm steel tube posts, rails and",
    "stays - a low lattice of the chords' size) and four 30 mm hoist chains along the towers. Not",
    "ambiguous: deck, LED wall, speakers, lights, sleeves, ballast, tent, people, trees.",
    "Sensor: on_structure on a roof-truss chord (parts 8, 9: the grid's top and bottom chords),",
    "upright (z up, 20 cm off the face): a levelled robot on the grid 10.5-11 m up, the fan along",
    "the grid, over the stage and the crowd. (Not on the towers: upright beside a 0.4 m tower leaves",
    "it inside the OS1's 0.8 m minimum range and the roof out of the +-22.5 deg fan.)",
    "Exercises: the thinnest members of the suites (30 mm lacing, 50 mm chords) in dense box",
    "trusses; a crowd of person-sized blocks; hung planar loads (LED wall, line arrays).",
    *generator_line("gen_stage_truss.py"),
]
ground = {"type": "plane", "size": Flow([100, 100]), "reflectivity": 0.25}
sensor = {"placement": "on_structure", "members": Flow({"objects": ["stage_truss"], "parts": [8, 9]}),
          "orientation": "upright", "mount_height": 0.2, "jitter": 0.02, "clearance": 0.05}
write_scene(path("stage_truss"), header, "unseen_stage_truss", ground, objs, sensor)
print(f"{lat.count()} members, {amb.count()} barrier/chains")
