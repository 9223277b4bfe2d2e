#!/usr/bin/python3
# Writes scenes/validation/unseen/oil_derrick.yaml: a land drilling rig's 42 m four-leg derrick
# (9 m -> 2.4 m square, L-angle legs, an open V-door face) on its substructure, with drill-pipe stands
# racked against the monkey board, drilling lines and blocks, a catwalk, a pipe rack of tubulars,
# mud tanks, a doghouse and trucks, on desert ground with low dunes.
# Rerun: /usr/bin/python3 tools/validation/unseen/gen_oil_derrick.py
from unseengen import (CORNERS, Comment, Flow, Lattice, Terrain, ambiguous, angle_roll, box, crates,
                       generator_line, ground_box, path, profile, sub, uniform, unit, vehicle,
                       write_scene)

T = Terrain([140, 140], [140, 140], slope=(0.005, -0.008),
            bumps=[(-40, 30, 2.5, 9), (-30, 42, 1.8, 7), (45, -35, 2.2, 10), (38, 40, 1.5, 8), (-45, -30, 1.2, 8)])
W0, W1, PANELS, PANEL = 9.0, 2.4, 14, 3.0
G = T.h(0, 0)
ZF = G + 7.0                     # the drill floor
LEG = profile("l_angle", 0.2, 0.2, 0.02)
GIRT = profile("l_angle", 0.1, 0.1, 0.009)
BRACE = profile("l_angle", 0.08, 0.08, 0.007)
VDOOR = 3                        # face 3 (+x) is the V-door: no bracing in its lowest four panels


def name(i, k):
    return f"d{i}{'abcd'[k]}"


lat = Lattice(**{"class": "structure", "reflectivity": 0.45, "profile": BRACE, "joints": False})
lat.comment("derrick: 14 panels of 3 m, 9 -> 2.4 m square; L 200 legs heel out, L 100 girts, L 80 X braces")
for i in range(PANELS + 1):
    h = (W0 + (W1 - W0) * i / PANELS) / 2
    for k, (sx, sy) in enumerate(CORNERS):
        lat.node(name(i, k), [sx * h, sy * h, ZF + i * PANEL])
for i in range(PANELS):
    for k in range(4):
        a, b = name(i, k), name(i + 1, k)
        pa = lat.nodes[a]
        l1 = unit(sub(lat.nodes[name(i, (k + 1) % 4)], pa))
        l2 = unit(sub(lat.nodes[name(i, (k - 1) % 4)], pa))
        lat.member(a, b, profile=LEG, part=1, roll_deg=round(angle_roll(pa, lat.nodes[b], l1, l2), 2))
for i in range(1, PANELS + 1):
    for k in range(4):
        if k == VDOOR and i < 4:
            continue
        lat.member(name(i, k), name(i, (k + 1) % 4), profile=GIRT, part=2)
for i in range(PANELS):
    for k in range(4):
        if k == VDOOR and i < 4:
            continue
        n = (k + 1) % 4
        lat.member(name(i, k), name(i + 1, n), part=3)
        lat.member(name(i, n), name(i + 1, k), part=3)
lat.comment("water table at the top: two L 200 crown beams across")
lat.member(name(PANELS, 0), name(PANELS, 1), profile=LEG, part=2)
lat.member(name(PANELS, 3), name(PANELS, 2), profile=LEG, part=2)
objs = [dict(lat.obj(), name="derrick")]
ZM = ZF + 9 * PANEL + 0.5
ZT = ZF + PANELS * PANEL
objs += [
    Comment("substructure and drill floor (other, a 12 x 11 x 7 m block), rotary table, drawworks, doghouse"),
    box([0, 0, G + 3.5 - 0.2], [12.0, 11.0, 7.4], reflectivity=0.45),
    box([0, 0, ZF + 0.4], [1.5, 1.5, 0.8], reflectivity=0.5),
    box([-3.0, 0, ZF + 1.2], [2.0, 4.5, 2.4], reflectivity=0.5),
    box([0, -7.5, ZF + 1.4], [6.0, 3.0, 2.8], reflectivity=0.55),
    Comment("monkey board at 27 m on the V-door side and its fingerboard (other); crown block; "
            "travelling block and top drive at 18 m"),
    box([2.2, 0, ZM], [1.2, 3.0, 0.1], reflectivity=0.4),
    box([0, 0, ZT + 0.8], [1.8, 1.6, 1.5], reflectivity=0.5),
    box([0, 0, ZF + 18.0], [1.0, 1.0, 3.5], reflectivity=0.55),
]

amb = Lattice(**{"class": "other", "reflectivity": 0.5, "joints": False,
                 "profile": profile("round_tube", 0.127, 0.127, 0.009)})
amb.comment("drill-pipe stands (127 mm, 28 m) racked in the setback, leaning to the fingerboard")
k = 0
for row in range(3):
    for col in range(8):
        y = -1.4 + 0.4 * col
        amb.node(f"p{k}a", [1.0 + 0.35 * row, y, ZF + 0.1])
        amb.node(f"p{k}b", [1.8 + 0.25 * row, y * 0.7, ZM + 0.9])
        amb.member(f"p{k}a", f"p{k}b")
        k += 1
amb.comment("eight drilling lines (35 mm) from the crown block to the travelling block, the "
            "deadline and fastline to the floor")
for j in range(8):
    y = -0.35 + 0.1 * j
    amb.node(f"l{j}a", [0.0, y, ZT + 0.1])
    amb.node(f"l{j}b", [0.0, y * 0.8, ZF + 19.7])
    amb.member(f"l{j}a", f"l{j}b", profile=profile("round_bar", 0.035))
for j, (x, y) in enumerate(((-0.7, 0.6), (-0.7, -0.6))):
    amb.node(f"dl{j}a", [x, y, ZT + 0.1])
    amb.node(f"dl{j}b", [-3.0 if j else -2.6, y, ZF + 2.4])
    amb.member(f"dl{j}a", f"dl{j}b", profile=profile("round_bar", 0.035))
amb.comment("monkey-board handrail (42 mm) and fingers (60 mm bars)")
tube = profile("round_tube", 0.042, 0.042, 0.003)
for j, (x, y) in enumerate(((1.6, -1.5), (2.8, -1.5), (2.8, 1.5), (1.6, 1.5))):
    amb.node(f"h{j}a", [x, y, ZM + 0.05])
    amb.node(f"h{j}b", [x, y, ZM + 1.1])
    amb.member(f"h{j}a", f"h{j}b", profile=tube)
for j in range(3):
    amb.member(f"h{j}b", f"h{j + 1}b", profile=tube)
for j in range(6):
    y = -1.25 + 0.5 * j
    amb.node(f"f{j}a", [2.8, y, ZM + 0.9])
    amb.node(f"f{j}b", [1.0, y, ZM + 0.9])
    amb.member(f"f{j}a", f"f{j}b", profile=profile("round_bar", 0.06))
objs.append(ambiguous(amb.obj()))

rack = Lattice(**{"class": "other", "reflectivity": 0.45, "joints": False,
                  "profile": profile("round_tube", 0.127, 0.127, 0.009)})
rack.comment("pipe rack off the V-door (other, ambiguous: tubulars like members): four I 200 rack "
             "stands, 18 drill pipes and 8 casing joints (178 mm) 9.5 m long lying on them")
RX0 = 14.0
for j, y in enumerate((-6.0, -2.0, 2.0, 6.0)):
    for s, x in (("a", RX0 - 1.5), ("b", RX0 + 1.5)):
        rack.node(f"st{j}{s}0", [x, y, T.h(x, y) - 0.1])
        rack.node(f"st{j}{s}1", [x, y, G + 0.9])
        rack.member(f"st{j}{s}0", f"st{j}{s}1", profile=profile("i_beam", 0.2, 0.2, 0.01))
    rack.member(f"st{j}a1", f"st{j}b1", profile=profile("i_beam", 0.2, 0.2, 0.01))
for j in range(26):
    d = 0.127 if j < 18 else 0.178
    x = RX0 - 1.3 + (j % 13) * 0.2
    z = G + 1.0 + d / 2 + (0.2 if j >= 13 else 0.0)
    rack.node(f"t{j}a", [x, -7.5, z])
    rack.node(f"t{j}b", [x, 2.0, z])
    rack.member(f"t{j}a", f"t{j}b", profile=profile("round_tube", d, d, 0.009))
objs.append(ambiguous(rack.obj()))
objs += [
    Comment("catwalk ramp from the V-door down to the pipe rack (other)"),
    box([9.5, 0, (ZF + G + 1.0) / 2], [7.5, 1.8, 0.4], rotation_deg=[0, 39.0, 0], reflectivity=0.45),
    box([12.5, 0, G + 0.5], [6.0, 1.8, 1.0], reflectivity=0.45),
    Comment("mud tanks, pumps, generators, fuel tank along the south side; trucks and pickups per cloud"),
    ground_box(T, -4.0, -15.0, [12.0, 3.0, 2.8], sink=0.1, reflectivity=0.45),
    ground_box(T, 9.0, -15.0, [12.0, 3.0, 2.8], sink=0.1, reflectivity=0.45),
    ground_box(T, -16.0, 4.0, [6.0, 2.5, 2.6], sink=0.1, reflectivity=0.5),
    ground_box(T, -16.0, -2.0, [6.0, 2.5, 2.6], sink=0.1, reflectivity=0.5),
    ground_box(T, -18.0, 14.0, [9.0, 2.8, 2.8], yaw=90, sink=0.1, reflectivity=0.55),
    vehicle([12.0, 2.5, 3.6], uniform(20, 35), uniform(-25, 25), uniform(0, 360)),
    vehicle([5.5, 2.0, 1.9], uniform(-30, -22), uniform(-25, 25), uniform(0, 360)),
    vehicle([5.5, 2.0, 1.9], uniform(-30, -22), uniform(-25, 25), uniform(0, 360)),
    Comment("scrub, stones and spare drums scattered over the pad (other)"),
    crates(uniform(20, 40), [-40, -40, 0], [40, 40, 0], [uniform(0.3, 1.2), uniform(0.3, 1.2), uniform(0.2, 0.9)],
           reflectivity=0.3, rocks=True, keep_out=["derrick"], keep_out_margin=6.0),
]
header = [
    "Unseen validation family U6 - land drilling rig derrick on a desert pad.",
    "Stands for: a 42 m four-leg derrick on a 7 m substructure: 14 panels of 3 m tapering 9 -> 2.4 m",
    "square, L 200 x 20 legs heel out, L 100 girts, L 80 X braces on three faces, the V-door face",
    "(+x) open for its lowest four panels; crown beams. The drill floor and substructure (one",
    "12 x 11 x 7 m block), rotary table, drawworks, doghouse, monkey board at 27 m, crown block,",
    "travelling block and top drive; 24 racked drill-pipe stands; the drilling lines; a catwalk",
    "ramp; a pipe rack of 26 tubulars; mud tanks, generators, trucks and pickups; stones and",
    "drums on low dunes. Fixed rig and terrain (slope + bumps, heights computed in the generator);",
    "vehicles, stones and the sensor vary per cloud.",
    "Ambiguous (class other, ambiguous: true): the 24 drill-pipe stands (127 mm tubes 28 m long",
    "leaning inside the derrick, a second lattice of near-parallel tubes), the drilling lines",
    "(35 mm), the monkey-board handrail and fingers; the pipe rack (tubulars lying on I 200",
    "stands). Not ambiguous: substructure, floor equipment, blocks, catwalk, tanks, vehicles.",
    "Sensor: on_structure on any derrick member, orientation uniform (any attitude, 30 cm off the",
    "face): 7-49 m above the pad, often tilted so the fan sweeps up or down the derrick.",
    "Exercises: 0.2 m angles with a bundle of racked pipe inside; an open face; a sensor in any",
    "attitude; a large block (the substructure) the lattice stands on.",
    *generator_line("gen_oil_derrick.py"),
]
sensor = {"placement": "on_structure", "members": Flow({"objects": ["derrick"]}),
          "orientation": "uniform", "mount_height": 0.3, "jitter": 0.02, "clearance": 0.05}
write_scene(path("oil_derrick"), header, "unseen_oil_derrick", T.spec(), objs, sensor)
print(f"{lat.count()} members, {amb.count()} stands/lines, {rack.count()} rack, floor {ZF:.2f}")
