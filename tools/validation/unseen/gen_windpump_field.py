#!/usr/bin/python3
# Writes scenes/validation/unseen/windpump_field.yaml: a farm windpump - a 12 m four-leg tapering
# angle-iron lattice tower with rod bracing, a platform, the 3 m wheel, vane and pump rod - in a
# rolling paddock with a stock tank, a trough, wire fences, livestock, a ute and a few gums.
# Rerun: /usr/bin/python3 tools/validation/unseen/gen_windpump_field.py
import math

from unseengen import (Comment, Flow, Lattice, Terrain, ambiguous, box, crates, cylinder,
                       extend_to_ground, generator_line, ground_box, path, profile, square_column,
                       trees, uniform, vehicle, write_scene)

T = Terrain([140, 140], [140, 140], slope=(0.04, 0.02),
            bumps=[(-20, 25, 2.0, 10), (30, -10, -1.5, 9), (12, 30, 1.2, 6), (-35, -30, 2.5, 12), (1, -2, 0.3, 2)])
W0, W1, H, PANELS = 2.6, 0.5, 12.0, 6
LEG = profile("l_angle", 0.05, 0.05, 0.006)
GIRT = profile("l_angle", 0.04, 0.04, 0.005)
ROD = profile("round_bar", 0.03)
gmax = max(T.h(sx * W0 / 2, sy * W0 / 2) for sx in (-1, 1) for sy in (-1, 1))
Z0 = gmax + 0.3
ZT = Z0 + H

lat = Lattice(**{"class": "structure", "reflectivity": 0.4, "profile": GIRT, "joints": False})
lat.comment("tower: 6 panels of 2 m, 2.6 -> 0.5 m, L 50 legs heel out, L 40 girts, 30 mm X rods")
name = square_column(lat, "t", (0.0, 0.0), Z0, ZT, W0, W1, PANELS, "x", LEG, ROD, strut=GIRT)
lat.comment("legs run on down their own lines into the ground (anchor posts)")
for k in range(4):
    a, b = lat.nodes[name(0, k)], lat.nodes[name(1, k)]
    f = lat.node(f"foot{k}", extend_to_ground(a, b, T, sink=0.4))
    lat.member(f, name(0, k), profile=LEG, part=1)
lat.comment("platform frame at 10 m: an L 40 ring 1.6 m square on four L 40 outriggers")
lv = 5
for k, (sx, sy) in enumerate(((1, 1), (-1, 1), (-1, -1), (1, -1))):
    lat.node(f"pf{k}", [sx * 0.8, sy * 0.8, lat.nodes[name(lv, k)][2]])
    lat.member(name(lv, k), f"pf{k}", part=2)
for k in range(4):
    lat.member(f"pf{k}", f"pf{(k + 1) % 4}", part=2)
objs = [dict(lat.obj(), name="windpump")]
objs += [
    Comment("platform boards, the gearbox head, the wheel (18 sheet-steel blades round a hub, 3 m) "
            "and the tail vane (other)"),
    box([0, 0, lat.nodes["pf0"][2] + 0.05], [1.5, 1.5, 0.04], reflectivity=0.3),
    box([0.1, 0, ZT + 0.35], [0.9, 0.45, 0.5], reflectivity=0.5),
    box([-0.35, 0, ZT + 0.9], [0.25, 0.25, 0.25], reflectivity=0.5),
]
for j in range(18):
    a = 360.0 * j / 18
    r = 0.95
    ca, sa = math.cos(math.radians(a)), math.sin(math.radians(a))
    objs.append(box([-0.5, r * ca, ZT + 0.9 + r * sa], [0.02, 1.1, 0.3], rotation_deg=[a, 0, 0],
                    reflectivity=0.55))
objs.append(box([1.9, 0, ZT + 0.95], [2.4, 0.03, 0.9], reflectivity=0.55))
objs.append(box([0.8, 0, ZT + 0.6], [1.6, 0.06, 0.06], reflectivity=0.5))

amb = Lattice(**{"class": "other", "reflectivity": 0.45, "joints": False,
                 "profile": profile("round_bar", 0.03)})
amb.comment("pump rod (30 mm) down the axis to the bore head, the 60 mm rising main beside it, and "
            "the 50 mm delivery pipe across the ground to the tank")
g0 = T.h(0, 0)
amb.node("pr_a", [0.0, 0.0, ZT + 0.1])
amb.node("pr_b", [0.0, 0.0, g0 + 0.6])
amb.member("pr_a", "pr_b")
amb.node("rm_a", [0.12, 0.0, g0 + 0.5])
amb.node("rm_b", [0.12, 0.0, g0 + 1.4])
amb.member("rm_a", "rm_b", profile=profile("round_tube", 0.06, 0.06, 0.004))
TX, TY = 7.0, 4.0
amb.node("dp_a", [0.12, 0.0, g0 + 0.55])
amb.node("dp_b", [TX - 1.8, TY * (TX - 1.8) / TX, T.h(TX - 1.8, TY * (TX - 1.8) / TX) + 2.0])
amb.member("dp_a", "dp_b", profile=profile("round_tube", 0.05, 0.05, 0.004))
objs.append(ambiguous(amb.obj()))
objs += [
    Comment("bore head, stock tank (a 3.6 m x 2 m cylinder), trough (other)"),
    ground_box(T, 0.0, 0.0, [0.6, 0.6, 0.6], sink=0.1, reflectivity=0.4),
    cylinder([TX, TY, T.h(TX, TY) - 0.2], [TX, TY, T.h(TX, TY) + 2.0], 3.6, reflectivity=0.5, segments=32),
    ground_box(T, TX - 4.0, TY + 2.5, [4.0, 0.8, 0.6], yaw=30, sink=0.1, reflectivity=0.45),
]

fence = Lattice(**{"class": "other", "reflectivity": 0.35, "joints": False,
                   "profile": profile("round_bar", 0.1)})
fence.comment("paddock fences (other): timber posts (100 mm) every 4 m, four 30 mm wires (drawn "
              "thicker than real, as the OS1 would not resolve 4 mm) on two sides of a 40 m paddock, "
              "and a steel-tube stock yard 6 x 5 m by the trough")
for side, (x0, y0, dx, dy) in enumerate(((-20, -15, 1, 0), (20, -15, 0, 1))):
    for j in range(11):
        x, y = x0 + dx * 4 * j, y0 + dy * 4 * j
        g = T.h(x, y)
        fence.node(f"f{side}_{j}a", [x, y, g - 0.2])
        fence.node(f"f{side}_{j}b", [x, y, g + 1.2])
        fence.member(f"f{side}_{j}a", f"f{side}_{j}b")
        for w, z in enumerate((0.3, 0.6, 0.9, 1.15)):
            fence.node(f"f{side}_{j}w{w}", [x, y, g + z])
            if j:
                fence.member(f"f{side}_{j - 1}w{w}", f"f{side}_{j}w{w}", profile=ROD)
YX, YY = -9.0, 6.0
for j, (x, y) in enumerate(((0, 0), (6, 0), (6, 5), (0, 5))):
    px, py = YX + x, YY + y
    g = T.h(px, py)
    fence.node(f"y{j}a", [px, py, g - 0.1])
    fence.node(f"y{j}b", [px, py, g + 1.6])
    fence.member(f"y{j}a", f"y{j}b", profile=profile("round_tube", 0.076, 0.076, 0.004))
    for r, z in enumerate((0.5, 1.0, 1.5)):
        fence.node(f"y{j}r{r}", [px, py, g + z])
for j in range(4):
    for r in range(3):
        fence.member(f"y{j}r{r}", f"y{(j + 1) % 4}r{r}", profile=profile("round_tube", 0.048, 0.048, 0.003))
objs.append(ambiguous(fence.obj()))
objs += [
    Comment("livestock (cattle-sized blocks 2.0-2.4 x 0.6-0.8 x 1.3-1.6 m) anywhere in the paddock, "
            "some at the trough; a ute; stones; a few gums (oaks) and a pine windbreak"),
    crates(uniform(4, 16), [-18, -14, 0], [18, 22, 0], [uniform(2.0, 2.4), uniform(0.6, 0.8), uniform(1.3, 1.6)],
           reflectivity=0.25, keep_out=["windpump"], keep_out_margin=0.3),
    crates(uniform(0, 4), [2, 5, 0], [7, 9, 0], [uniform(2.0, 2.4), uniform(0.6, 0.8), uniform(1.3, 1.6)],
           reflectivity=0.25),
    vehicle([5.0, 1.9, 1.8], uniform(-16, -10), uniform(-12, -6), uniform(0, 360)),
    crates(uniform(5, 15), [-30, -30, 0], [30, 30, 0], [uniform(0.2, 0.8), uniform(0.2, 0.7), uniform(0.15, 0.5)],
           rocks=True, reflectivity=0.3, keep_out=["windpump"], keep_out_margin=0.5),
    trees(uniform(2, 5), 15, 40, species="oak", s=(0.8, 1.4)),
    trees(uniform(4, 8), 35, 50, species="pine", s=(0.6, 1.0)),
]
header = [
    "Unseen validation family U8 - farm windpump in a rolling paddock.",
    "Stands for: a 12 m four-leg tapering angle-iron windpump tower (2.6 -> 0.5 m, 6 panels of 2 m:",
    "L 50 x 6 legs heel out, run on into the ground, L 40 girts, 30 mm X rods), a platform at 10 m",
    "on L 40 outriggers; the gearbox head, an 18-blade 3 m wheel and the tail vane (other); the",
    "pump rod and rising main to the bore head and a delivery pipe to a 3.6 m stock tank; a trough;",
    "paddock fences (timber posts, wires) and a tube stock yard; 4-20 cattle-sized blocks, a ute,",
    "stones, gums and a pine windbreak. Fixed windpump, tank, fences and terrain (slope + bumps,",
    "heights computed in the generator); livestock, ute, stones, trees and the sensor vary.",
    "Ambiguous (class other, ambiguous: true): the pump rod (30 mm) on the tower's axis, the rising",
    "main and delivery pipe (60 / 50 mm tubes), the fences and the stock yard (posts and wires or",
    "tube rails: rows of slender members). Not ambiguous: wheel, vane, head, boards, tank, trough,",
    "bore head, livestock, ute, stones, trees.",
    "Sensor: on_structure on any windpump member (face_normal, 20 cm off): on its side on a leg,",
    "tilted on a rod or girt, 0-12 m above rolling grass.",
    "Exercises: a tiny lattice (40-50 mm angles, 30 mm rods) in open country where the ground and",
    "animals dominate the returns; blade sheets at the head; fences of members at a distance.",
    *generator_line("gen_windpump_field.py"),
]
sensor = {"placement": "on_structure", "members": Flow({"objects": ["windpump"]}),
          "orientation": "face_normal", "mount_height": 0.2, "jitter": 0.02, "clearance": 0.05}
write_scene(path("windpump_field"), header, "unseen_windpump_field", T.spec(), objs, sensor)
print(f"{lat.count()} members, {amb.count()} rod/pipes, {fence.count()} fence, Z0 {Z0:.2f}")
