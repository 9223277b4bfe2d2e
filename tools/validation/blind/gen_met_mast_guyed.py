#!/usr/bin/python3
# Writes scenes/validation/blind/met_mast_guyed.yaml: a 50 m guyed triangular meteorological mast
# (0.8 m faces) on rolling grassland, guyed at four levels to three anchor blocks per radius, with
# instrument booms, a signal cable, a fenced base with a logger cabinet and solar frame, a pickup.
# Rerun: /usr/bin/python3 tools/validation/blind/gen_met_mast_guyed.py   (or tools/validation/make-all.sh)
import math

from blindgen import (Comment, Flow, Lattice, Terrain, box, crates, generator_line, ground_box,
                      path, profile, trees, triangular_column, uniform, write_scene)

T = Terrain([160, 160], [200, 200], slope=(0.035, -0.02),
            bumps=[(-18, 10, 1.4, 7), (22, 16, -1.0, 8), (10, -25, 1.8, 9), (-30, -20, 1.2, 10),
                   (4, 6, 0.3, 2.5)])
FACE, PANEL, PANELS = 0.8, 1.25, 40
LEG = profile("round_tube", 0.064, 0.064, 0.005)
LACE = profile("round_bar", 0.032)
GUY_LEVELS = ((12.0, 20.0), (24.0, 20.0), (36.0, 34.0), (48.0, 34.0))   # (height on mast, anchor radius)
ANG = (90.0, 210.0, 330.0)
R = FACE / math.sqrt(3.0)
Z0 = T.h(0, 0) + 0.55            # top of the 0.6 m plinth, sunk 0.05


def corner(k, z):
    t = math.radians(ANG[k])
    return [R * math.cos(t), R * math.sin(t), z]


lat = Lattice(**{"class": "structure", "reflectivity": 0.55, "profile": LACE, "joints": False})
lat.comment("legs 64 mm tubes; horizontals and zig-zag diagonals 32 mm round bar, 1.25 m panels")
triangular_column(lat, corner, PANELS, Z0, PANEL, LEG, "zigzag")
objs = [dict(lat.obj(), name="mast")]
objs.append(Comment("base plinth (other)"))
objs.append(box([0, 0, Z0 - 0.3], [1.6, 1.6, 0.6], reflectivity=0.35))

amb = Lattice(**{"class": "other", "reflectivity": 0.4, "joints": False,
                 "profile": profile("round_bar", 0.03)})
amb.comment("guy wires (30 mm: wire rope with its sheath and fittings) from the three leg nodes "
            "of each guy level to anchors 20 m and 34 m out, in the directions of the legs")
anchors = []
for lvl, (zg, rad) in enumerate(GUY_LEVELS):
    i = int(round(zg / PANEL))
    for k in range(3):
        t = math.radians(ANG[k])
        ax, ay = rad * math.cos(t), rad * math.sin(t)
        an = amb.node(f"anc{lvl}{k}", [ax, ay, T.h(ax, ay) + 0.5])
        tip = corner(k, Z0 + i * PANEL)
        amb.node(f"gt{lvl}{k}", tip)
        amb.member(an, f"gt{lvl}{k}")
        if (rad, k) not in anchors:
            anchors.append((rad, k))
amb.comment("instrument booms (other): 50 mm tubes 3 m out of the mast at 10, 30 and 48 m, two "
            "per level (120 deg apart), a 32 mm diagonal stay each; a 30 mm signal cable down leg a")
for lvl, zb in enumerate((10.0, 30.0, 48.0)):
    for j, ang in enumerate((30.0, 150.0)):
        t = math.radians(ang)
        ux, uy = math.cos(t), math.sin(t)
        r0 = R / 2 + 0.05
        a = amb.node(f"b{lvl}{j}a", [r0 * ux, r0 * uy, Z0 + zb])
        b = amb.node(f"b{lvl}{j}b", [(r0 + 3.0) * ux, (r0 + 3.0) * uy, Z0 + zb])
        s = amb.node(f"b{lvl}{j}s", [r0 * ux, r0 * uy, Z0 + zb - 1.2])
        amb.member(a, b, profile=profile("round_tube", 0.05, 0.05, 0.004))
        amb.member(s, amb.node(f"b{lvl}{j}m", [(r0 + 1.8) * ux, (r0 + 1.8) * uy, Z0 + zb]))
c0 = corner(0, Z0)
amb.node("cab_a", [c0[0] + 0.08, c0[1] + 0.08, T.h(0, 0) + 0.2])
amb.node("cab_b", [c0[0] + 0.08, c0[1] + 0.08, Z0 + 48.0])
amb.member("cab_a", "cab_b")
objs.append(dict(amb.obj(), ambiguous=True))
objs.append(Comment("anemometers and vanes at the boom tips (other, 0.2-0.35 m)"))
for lvl, zb in enumerate((10.0, 30.0, 48.0)):
    for ang in (30.0, 150.0):
        t = math.radians(ang)
        r = R / 2 + 3.05
        objs.append(box([r * math.cos(t), r * math.sin(t), Z0 + zb + 0.25], [0.2, 0.2, 0.35],
                        reflectivity=0.6))
objs.append(Comment("anchor blocks (other) with a 0.5 m anchor plate"))
for rad, k in anchors:
    t = math.radians(ANG[k])
    objs.append(ground_box(T, rad * math.cos(t), rad * math.sin(t), [1.8, 1.2, 0.7], yaw=ANG[k],
                           sink=0.2, reflectivity=0.35))

fence = Lattice(**{"class": "other", "reflectivity": 0.35, "joints": False,
                   "profile": profile("round_tube", 0.06, 0.06, 0.004)})
fence.comment("base compound fence (other, ambiguous: posts and rails of tube like the lattice): "
              "6 x 6 m, posts every 2 m, two 42 mm rails")
pts = []
for s in range(12):
    side_, f = divmod(s, 3)
    u = -3.0 + 2.0 * f
    xy = [(u, -3.0), (3.0, u), (-u, 3.0), (-3.0, -u)][side_]
    pts.append(xy)
for j, (x, y) in enumerate(pts):
    g = T.h(x, y)
    fence.node(f"p{j}a", [x, y, g - 0.1])
    fence.node(f"p{j}b", [x, y, g + 1.8])
    fence.member(f"p{j}a", f"p{j}b")
    for r, zz in (("l", 0.5), ("h", 1.7)):
        fence.node(f"p{j}{r}", [x, y, g + zz])
for j in range(12):
    n = (j + 1) % 12
    if j == 10:                  # the gate gap on the west side
        continue
    for r in "lh":
        fence.member(f"p{j}{r}", f"p{n}{r}", profile=profile("round_tube", 0.042, 0.042, 0.003))
objs.append(dict(fence.obj(), ambiguous=True))
objs += [
    Comment("logger cabinet, battery box and a solar panel on a frame inside the compound (other)"),
    ground_box(T, 1.8, -1.6, [0.6, 0.4, 1.4], yaw=10, reflectivity=0.6),
    ground_box(T, 1.6, 1.9, [0.8, 0.6, 0.5], reflectivity=0.4),
    box([-1.8, -1.8, T.h(-1.8, -1.8) + 1.3], [1.6, 1.0, 0.05], rotation_deg=[0, -35, 45],
        reflectivity=0.15),
    ground_box(T, -1.8, -1.8, [0.1, 0.1, 1.0], reflectivity=0.4),
    Comment("a pickup by the gate, per cloud a few metres either way (other)"),
    {"type": "box", "class": "other", "size": Flow([5.3, 1.9, 1.8]),
     "position": Flow([uniform(-9.5, -6.5), uniform(-3, 3), 0]), "rotation_deg": Flow([0, 0, uniform(-30, 30)]),
     "on_ground": True, "reflectivity": 0.5},
    Comment("hay bales, troughs and stones in the field; hedgerow trees"),
    crates(uniform(6, 14), [-40, -40, 0], [40, 40, 0], [uniform(0.8, 1.8), uniform(0.6, 1.2), uniform(0.5, 1.2)],
           reflectivity=0.35, keep_out=["mast"], keep_out_margin=4.0),
    trees(uniform(4, 10), 12, 45, s=(0.6, 1.2), keep_out=["mast"]),
]
header = [
    "Blind validation family B1 - guyed meteorological mast on rolling grassland.",
    "Stands for: a 50 m guyed triangular met / wind-resource mast (0.8 m faces, 40 panels of",
    "1.25 m: 64 mm tube legs, 32 mm round-bar horizontals and zig-zag diagonals), guyed at 12,",
    "24, 36 and 48 m in the three leg directions to anchors 20 m and 34 m out; instrument booms at",
    "10, 30 and 48 m; a fenced base compound with a logger cabinet, battery box and solar panel;",
    "a pickup; hay bales and stones; hedgerow trees. Fixed mast and terrain (slope + bumps, heights",
    "computed in the generator); pickup, bales, trees and the sensor vary per cloud.",
    "Ambiguous (class other, ambiguous: true): the twelve 30 mm guy wires (slender, straight, joined",
    "to the leg nodes - geometrically a member), the instrument booms and their stays (50 / 32 mm",
    "tubes and bars cantilevered from the lattice) and the signal cable along leg a; the compound",
    "fence (tube posts and rails, a lattice of bars). Not ambiguous: anemometers, plinth, anchors.",
    "Sensor: on_structure on a leg (face_normal, 25 cm off): on its side on a vertical member,",
    "0.2-50 m up; the mast's far side is within the OS1's 0.8 m minimum range.",
    "Exercises: a very slender lattice (32 mm lacing) seen along its own axis; long guys that",
    "cross the whole scan; gently rolling ground seen from high up.",
    *generator_line("gen_met_mast_guyed.py"),
]
sensor = {"placement": "on_structure", "members": Flow({"objects": ["mast"], "roles": ["leg"]}),
          "orientation": "face_normal", "mount_height": 0.25, "jitter": 0.02, "clearance": 0.05}
write_scene(path("met_mast_guyed"), header, "blind_met_mast_guyed", T.spec(), objs, sensor)
print(f"{lat.count()} members, {amb.count()} ambiguous attachments")
