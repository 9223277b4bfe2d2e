#!/usr/bin/python3
# Writes scenes/validation/unseen/rail_parker_truss.yaml: a 60 m single-track Parker (camelback)
# through-truss railway bridge over a river valley - polygonal top chord, Pratt diagonals, counters
# in the middle panels, portals and sway bracing, floor beams and stringers - with sleepers, rails,
# a walkway, 0-2 wagons on the track, abutments, embankments and bank trees.
# Rerun: /usr/bin/python3 tools/validation/unseen/gen_rail_parker_truss.py
from unseengen import (Comment, Flow, Lattice, Terrain, ambiguous, box, crates, generator_line,
                       path, profile, trees, uniform, write_scene)

VALLEY = [(0.0, y, -3.6, 9.0) for y in range(-70, 71, 10)] + [(6.0, 20.0, -1.0, 6.0)]
T = Terrain([150, 150], [150, 150], slope=(0.0, 0.004), bumps=VALLEY)
PANELS, PANEL, YT = 10, 6.0, 3.2
X0 = -PANELS * PANEL / 2
ZB = 1.4                         # bottom chord axis; the banks are at z ~ 0, the river ~ 8 m below
RISE = (0, 7.0, 8.2, 9.0, 9.4, 9.5, 9.4, 9.0, 8.2, 7.0, 0)   # top-chord height over the bottom chord
TOPC = profile("hollow_box", 0.4, 0.4, 0.016)
BOTC = profile("i_beam", 0.3, 0.4, 0.016)
VERT = profile("i_beam", 0.25, 0.3, 0.012)
DIAG = profile("hollow_box", 0.3, 0.25, 0.012)
COUNTER = profile("flat_bar", 0.15, 0.025)
STRUT = profile("hollow_box", 0.2, 0.2, 0.008)
LAT = profile("l_angle", 0.12, 0.12, 0.01)
FLOOR = profile("i_beam", 0.3, 0.6, 0.016)
STRINGER = profile("i_beam", 0.2, 0.45, 0.012)

lat = Lattice(**{"class": "structure", "reflectivity": 0.4, "profile": DIAG, "joints": False})
for s, y in (("s", -YT), ("n", YT)):
    lat.comment(f"truss {s}: hollow 400 top chord and end posts, I 300 x 400 bottom chord, I 250 "
                f"verticals, hollow 300 x 250 Pratt diagonals, 150 x 25 counters in panels 4 and 5")
    for i in range(PANELS + 1):
        x = X0 + i * PANEL
        lat.node(f"b{s}{i}", [x, y, ZB])
        if 0 < i < PANELS:
            lat.node(f"t{s}{i}", [x, y, ZB + RISE[i]])
    for i in range(PANELS):
        lat.member(f"b{s}{i}", f"b{s}{i + 1}", profile=BOTC, part=9)
    for i in range(1, PANELS - 1):
        lat.member(f"t{s}{i}", f"t{s}{i + 1}", profile=TOPC, part=8)
    lat.member(f"b{s}0", f"t{s}1", profile=TOPC, part=8)
    lat.member(f"b{s}{PANELS}", f"t{s}{PANELS - 1}", profile=TOPC, part=8)
    for i in range(1, PANELS):
        lat.member(f"b{s}{i}", f"t{s}{i}", profile=VERT, part=1)
    for i in range(1, PANELS - 1):
        if i < PANELS // 2:
            lat.member(f"t{s}{i}", f"b{s}{i + 1}", part=3)
        else:
            lat.member(f"t{s}{i + 1}", f"b{s}{i}", part=3)
        if i in (4, 5):
            a, b = (f"b{s}{i}", f"t{s}{i + 1}") if i < PANELS // 2 else (f"t{s}{i}", f"b{s}{i + 1}")
            lat.member(a, b, profile=COUNTER, part=3)
lat.comment("overhead: a hollow 200 strut at every top node, L 120 X bracing, portal knee braces")
for i in range(1, PANELS):
    lat.member(f"ts{i}", f"tn{i}", profile=STRUT, part=2)
for i in range(1, PANELS - 1):
    lat.member(f"ts{i}", f"tn{i + 1}", profile=LAT, part=3)
    lat.member(f"tn{i}", f"ts{i + 1}", profile=LAT, part=3)
for i in (1, PANELS - 1):
    for s, sy in (("s", -1), ("n", 1)):
        k = lat.node(f"k{s}{i}", [X0 + i * PANEL, sy * YT, ZB + RISE[i] - 1.6])
        m = lat.node(f"km{s}{i}", [X0 + i * PANEL, sy * (YT - 1.6), ZB + RISE[i]])
        lat.member(k, m, profile=LAT, part=3)
lat.comment("deck: I 300 x 600 floor beams at every bottom node, I 200 x 450 stringers at y = +-0.9, "
            "L 120 X bottom lateral bracing")
for i in range(PANELS + 1):
    lat.member(f"bs{i}", f"bn{i}", profile=FLOOR, part=10)
    for sy in (-1, 1):
        lat.node(f"st{sy}{i}", [X0 + i * PANEL, sy * 0.9, ZB])
for i in range(PANELS):
    for sy in (-1, 1):
        lat.member(f"st{sy}{i}", f"st{sy}{i + 1}", profile=STRINGER, part=10)
    lat.member(f"bs{i}", f"bn{i + 1}", profile=LAT, part=3)
    lat.member(f"bn{i}", f"bs{i + 1}", profile=LAT, part=3)
objs = [dict(lat.obj(), name="bridge")]

ZR = ZB + 0.225 + 0.2 + 0.075     # rail axis: stringer top + sleeper + half the rail
deck = Lattice(**{"class": "other", "reflectivity": 0.3, "joints": False,
                  "profile": profile("box", 0.25, 0.2)})
deck.comment("timber sleepers (other) every 0.65 m on the stringers")
for j in range(int(2 * -X0 / 0.65) + 1):
    x = X0 + 0.3 + j * 0.65
    if x > -X0 - 0.2:
        break
    deck.node(f"s{j}a", [x, -1.3, ZB + 0.325])
    deck.node(f"s{j}b", [x, 1.3, ZB + 0.325])
    deck.member(f"s{j}a", f"s{j}b")
objs.append(deck.obj())
rails = Lattice(**{"class": "other", "reflectivity": 0.5, "joints": False,
                   "profile": profile("i_beam", 0.07, 0.15, 0.015)})
rails.comment("two rails (70 x 150) from embankment to embankment, and the walkway handrail "
              "(42 mm posts every 2 m, rail at 1.1 m) on cantilevers outside the south truss")
for sy in (-1, 1):
    rails.node(f"r{sy}a", [-70.0, sy * 0.75, ZR])
    rails.node(f"r{sy}b", [70.0, sy * 0.75, ZR])
    rails.member(f"r{sy}a", f"r{sy}b")
tube = profile("round_tube", 0.042, 0.042, 0.003)
for j in range(31):
    x = X0 + j * 2.0
    rails.node(f"h{j}a", [x, -YT - 1.3, ZB + 0.35])
    rails.node(f"h{j}b", [x, -YT - 1.3, ZB + 1.45])
    rails.member(f"h{j}a", f"h{j}b", profile=tube)
    if j:
        rails.member(f"h{j - 1}b", f"h{j}b", profile=tube)
objs.append(ambiguous(rails.obj()))
objs += [
    Comment("walkway grating on the cantilevers (other)"),
    box([0, -YT - 0.75, ZB + 0.3], [2 * -X0, 1.0, 0.05], reflectivity=0.35),
    Comment("abutments and embankments with ballast (other); the river (a dark sheet) in the valley"),
]
for sx in (-1, 1):
    x = sx * (-X0 + 1.5)
    zg = T.h(x, 0)
    objs.append(box([x, 0, (ZB - 0.3 + zg - 3.0) / 2], [3.0, 9.0, ZB - 0.3 - zg + 3.0], reflectivity=0.35))
    ze = T.h(sx * 50.0, 0) - 0.3
    objs.append(box([sx * 50.0, 0, (ze + ZB + 0.42) / 2], [34.0, 5.0, ZB + 0.42 - ze], reflectivity=0.3))
zr = T.h(0, 0)
objs += [
    box([0, 0, zr + 1.5], [11.0, 150.0, 0.05], reflectivity=0.04),
    Comment("0-2 wagons (20 x 3 x 4.2 m) on the track, anywhere from embankment to embankment, per cloud"),
    {"type": "parallelepipeds", "class": "other", "count": uniform(0, 2), "size": Flow([20.0, 3.0, 4.2]),
     "position": Flow({"uniform": [[-55, 0, ZR + 0.1 + 2.1], [55, 0, ZR + 0.1 + 2.1]]}),
     "rotation": "rpy", "no_overlap": True, "reflectivity": 0.5},
    Comment("boulders on the banks, bank trees (oaks and pines) up and down the valley"),
    crates(uniform(10, 25), [-25, -40, 0], [25, 40, 0], [uniform(0.4, 1.8), uniform(0.4, 1.4), uniform(0.3, 1.0)],
           rocks=True, reflectivity=0.3, keep_out=["bridge"], keep_out_margin=0.5),
    trees(uniform(10, 20), 12, 55, s=(0.6, 1.2), keep_out=["bridge"], keep_out_margin=1.0),
]
header = [
    "Unseen validation family U5 - Parker (camelback) through-truss railway bridge over a river.",
    "Stands for: a 60 m single-track through truss, 10 panels of 6 m, trusses 6.4 m apart, the",
    "polygonal top chord 7.0 -> 9.5 m over the bottom chord (hollow 400 top chord and inclined end",
    "posts, I 300 x 400 bottom chord, I 250 verticals, hollow 300 x 250 Pratt diagonals, 150 x 25",
    "flat-bar counters in the middle panels); hollow 200 top struts, L 120 top and bottom X",
    "bracing, portal knee braces; I 300 x 600 floor beams and I 200 x 450 stringers; sleepers, two",
    "rails, a walkway with grating and handrail outside the south truss; abutments, ballasted",
    "embankments, the river 8 m below, 0-2 wagons on the track, boulders and bank trees. Fixed",
    "bridge and terrain (a valley of bumps, heights computed in the generator); wagons, rocks,",
    "trees and the sensor vary per cloud.",
    "Ambiguous (class other, ambiguous: true): the rails (70 x 150 I sections the bridge's length,",
    "on the deck between the trusses) and the walkway handrail (42 mm tubes). Not ambiguous:",
    "sleepers (a row of short blocks), grating, wagons, abutments, embankments, rocks, trees.",
    "Sensor: on_structure on any bridge member (face_normal, 25 cm off): over the deck on the",
    "chords, verticals and bracing, or under it on the floor beams and bottom laterals, over water.",
    "Exercises: a polygonal (non-parallel) chord; wagons filling the gap between the trusses; a",
    "near-zero-reflectivity river under the deck; 25 mm counters beside 0.4 m chords.",
    *generator_line("gen_rail_parker_truss.py"),
]
sensor = {"placement": "on_structure", "members": Flow({"objects": ["bridge"]}),
          "orientation": "face_normal", "mount_height": 0.25, "jitter": 0.02, "clearance": 0.05}
write_scene(path("rail_parker_truss"), header, "unseen_rail_parker_truss", T.spec(), objs, sensor)
print(f"{lat.count()} members, {rails.count()} rails/handrail, river bed {zr:.2f}, banks "
      f"{T.h(-32, 0):.2f} / {T.h(32, 0):.2f}")
