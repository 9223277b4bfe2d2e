#!/usr/bin/python3
# Writes scenes/validation/final/telecom_hillside.yaml: a 24 m angle-iron telecom tower on a steep
# wooded hillside (leg extensions down to each footing), with its climbing ladder, cable tray,
# ice bridge, antennas and a dense stand of trees within 1 m of the legs; sensor on a leg.
# Rerun: /usr/bin/python3 tools/validation/final/gen_telecom_hillside.py   (or tools/validation/make-all.sh)
import math

from finalgen import (Comment, Flow, Lattice, ambiguous, angle_roll, box, choice, profile, repo_path, sub,
                      uniform, unit, write_scene)

SLOPE = (0.45, 0.12)             # 24 deg down-slope towards -x, a cross-fall along y
BUMPS = [(-6.0, 5.0, 1.2, 2.5), (5.0, -7.0, -0.8, 3.0), (9.0, 8.0, 1.0, 3.5)]
PANELS, PANEL_H, W0, W1 = 8, 3.0, 3.6, 1.5   # panels, panel height, face width base / top
LEG = profile("l_angle", 0.1, 0.1, 0.009)
BRACE = profile("l_angle", 0.05, 0.05, 0.005)
STRUT = profile("l_angle", 0.06, 0.06, 0.005)


def ground(x, y):
    """The terrain's height (plain slope + Gaussian bumps, no octaves: src/scene/Builders.cpp)."""
    h = SLOPE[0] * x + SLOPE[1] * y
    for bx, by, bh, r in BUMPS:
        h += bh * math.exp(-0.5 * ((x - bx) ** 2 + (y - by) ** 2) / r ** 2)
    return h


S3 = math.sqrt(3.0)
ANG = (90.0, 210.0, 330.0)       # corners a, b, c; face b-c faces -y


def side(z):
    return W0 + (W1 - W0) * (z - Z0) / (PANELS * PANEL_H)


def corner(k, z):
    r = side(z) / S3             # circumradius
    t = math.radians(ANG[k])
    return [r * math.cos(t), r * math.sin(t), z]


Z0 = 0.0
Z0 = max(ground(*corner(k, 0.0)[:2]) for k in range(3)) + 0.4   # 0.4 m above the highest footing
top = Z0 + PANELS * PANEL_H
lat = Lattice(**{"class": "structure", "reflectivity": 0.4, "profile": STRUT, "joints": False})
for i in range(PANELS + 1):
    for k in range(3):
        lat.node(f"{i}{'abc'[k]}", corner(k, Z0 + i * PANEL_H))
lat.comment("legs: 100x100x9 mm angles, heel out (legs along the two faces that meet there)")
for i in range(PANELS):
    for k in range(3):
        a, b = f"{i}{'abc'[k]}", f"{i + 1}{'abc'[k]}"
        pa, pb = lat.nodes[a], lat.nodes[b]
        l1 = unit(sub(lat.nodes[f"{i}{'abc'[(k + 1) % 3]}"], pa))
        l2 = unit(sub(lat.nodes[f"{i}{'abc'[(k - 1) % 3]}"], pa))
        lat.member(a, b, profile=LEG, part=1, roll_deg=round(angle_roll(pa, pb, l1, l2), 2))
lat.comment("struts L 60 at every level, X braces L 50 on the three faces of every panel")
for i in range(PANELS + 1):
    for k in range(3):
        lat.member(f"{i}{'abc'[k]}", f"{i}{'abc'[(k + 1) % 3]}", part=2)
for i in range(PANELS):
    for k in range(3):
        c, n = "abc"[k], "abc"[(k + 1) % 3]
        lat.member(f"{i}{c}", f"{i + 1}{n}", profile=BRACE, part=3)
        lat.member(f"{i}{n}", f"{i + 1}{c}", profile=BRACE, part=3)
lat.comment("leg extensions: each leg continued on its own line down into its footing (0.2 m in), "
            "X bracing across the two downhill faces' extensions")
feet = []
for k in range(3):
    a, b = lat.nodes[f"0{'abc'[k]}"], lat.nodes[f"1{'abc'[k]}"]
    d = [b[i] - a[i] for i in range(3)]
    s = 0.0
    for _ in range(30):          # the foot where the leg's line meets the ground, 0.2 m below it
        p = [a[i] - s * d[i] for i in range(3)]
        s = (a[2] - (ground(p[0], p[1]) - 0.2)) / d[2]
    p = [a[i] - s * d[i] for i in range(3)]
    feet.append(lat.node(f"foot{'abc'[k]}", p))
    lat.member(feet[k], f"0{'abc'[k]}", profile=LEG, part=1)
for k, n in ((0, 1), (1, 2)):    # faces a-b and b-c: corner b is downhill (-x)
    lat.member(feet[k], f"0{'abc'[n]}", profile=BRACE, part=3)
    lat.member(feet[n], f"0{'abc'[k]}", profile=BRACE, part=3)
objs = [dict(lat.obj(), name="tower")]
objs.append(Comment("concrete footings (other) at the three feet"))
for k in range(3):
    f = lat.nodes[feet[k]]
    objs.append(box([f[0], f[1], ground(f[0], f[1]) + 0.1], [0.9, 0.9, 0.8], reflectivity=0.35))


def face_y(z):
    """The -y face of the tower (between corners b and c) at height z: y = -inradius."""
    return -side(z) / (2 * S3)


att = Lattice(**{"class": "other", "reflectivity": 0.5, "joints": False,
                 "profile": profile("flat_bar", 0.065, 0.012)})
att.comment("climbing ladder 0.4 m outside the -y face, on its batter: 65x12 stiles, 22 mm rungs "
            "every 0.3 m, from the ground to the head")
gl = ground(0.0, face_y(Z0) - 0.4)
zs = [gl + 0.3 * k for k in range(int((top - gl) / 0.3) + 1)]
for sx in (-0.22, 0.22):
    att.node(f"st{sx:+.2f}a", [sx, face_y(gl) - 0.4, gl])
    att.node(f"st{sx:+.2f}b", [sx, face_y(top) - 0.4, top])
    att.member(f"st{sx:+.2f}a", f"st{sx:+.2f}b", roll_deg=90)
for k, z in enumerate(zs[1:]):
    att.node(f"r{k}a", [-0.22, face_y(z) - 0.4, z])
    att.node(f"r{k}b", [0.22, face_y(z) - 0.4, z])
    att.member(f"r{k}a", f"r{k}b", profile=profile("round_bar", 0.022, 0.022))
NRM = (math.cos(math.radians(30)), math.sin(math.radians(30)))   # outward normal of face c-a
att.comment("cable tray (other) 0.3 m outside face c-a: 400 x 80 mm, from the ice bridge to the head")
ztray = Z0 + 2.7
hx = lambda z: side(z) / (2 * S3) + 0.3
att.node("tray_a", [NRM[0] * hx(ztray), NRM[1] * hx(ztray), ztray])
att.node("tray_b", [NRM[0] * hx(top), NRM[1] * hx(top), top])
att.member("tray_a", "tray_b", profile=profile("flat_bar", 0.4, 0.08), roll_deg=120)
att.comment("ice bridge (other): a level 0.3 m tray on two 89 mm posts from the tower to the shelter")
sx, sy = 8.0 * NRM[0], 8.0 * NRM[1]
gs = ground(sx, sy)
att.node("ib_t", [NRM[0] * hx(ztray), NRM[1] * hx(ztray), ztray])
att.node("ib_s", [6.4 * NRM[0], 6.4 * NRM[1], ztray])
att.member("ib_t", "ib_s", profile=profile("flat_bar", 0.3, 0.06))
for k, r in enumerate((3.5, 5.5)):
    att.node(f"ibp{k}a", [r * NRM[0], r * NRM[1], ground(r * NRM[0], r * NRM[1]) - 0.1])
    att.node(f"ibp{k}b", [r * NRM[0], r * NRM[1], ztray - 0.03])
    att.member(f"ibp{k}a", f"ibp{k}b", profile=profile("round_tube", 0.089, 0.089, 0.005))
att.comment("antenna mounting pipes (other, 76 mm, 3 m) on three faces of the head")
FACES = ((0.0, -1.0), NRM, (-NRM[0], NRM[1]))   # the three faces' outward normals
for k, (ux, uy) in enumerate(FACES):
    r = W1 / (2 * S3) + 0.5
    att.node(f"mp{k}a", [ux * r, uy * r, top - 2.6])
    att.node(f"mp{k}b", [ux * r, uy * r, top + 0.4])
    att.member(f"mp{k}a", f"mp{k}b", profile=profile("round_tube", 0.076, 0.076, 0.005))
objs.append(ambiguous(att.obj()))
objs.append(Comment("panel antennas (other, 0.3 x 0.12 x 2 m) on the pipes, a 1.2 m dish (other)"))
for ux, uy in FACES:
    r = W1 / (2 * S3) + 0.7
    objs.append(ambiguous(box([ux * r, uy * r, top - 1.0], [0.12, 0.3, 2.0], reflectivity=0.6,
                              rotation_deg=[0, 0, round(math.degrees(math.atan2(uy, ux)), 2)])))
objs.append(box([-NRM[0] * 1.3, NRM[1] * 1.3, top - 4.0], [0.5, 1.2, 1.2], reflectivity=0.6,
                rotation_deg=[0, 0, 150]))
objs += [
    Comment("equipment shelter (other) on a levelled pad uphill, at the ice bridge's end"),
    box([sx, sy, gs + 1.2], [3.0, 2.6, 3.0], reflectivity=0.5),
    Comment("a dense stand: 10-16 trees 2.4-5 m from the axis (trunks within ~1 m of the legs, "
            "crowns through the lattice), 15-25 more down and across the slope; rocks"),
    {"type": "trees", "species": choice("oak", "pine"), "count": uniform(10, 16), "distance": uniform(2.4, 5.0),
     "scale": Flow([uniform(0.5, 0.9), uniform(0.5, 0.9), uniform(0.6, 1.1)])},
    {"type": "trees", "species": choice("oak", "pine"), "count": uniform(15, 25), "distance": uniform(6, 26),
     "scale": Flow([uniform(0.6, 1.1), uniform(0.6, 1.1), uniform(0.7, 1.3)])},
    {"type": "parallelepipeds", "count": uniform(4, 10),
     "size": Flow([uniform(0.3, 1.4), uniform(0.3, 1.0), uniform(0.2, 0.8)]),
     "position": Flow({"uniform": [[-15, -15, 0.0], [15, 15, 0.1]]}), "above_ground": True,
     "rotation": "uniform", "no_overlap": True, "sensor_clearance": 0.5, "reflectivity": 0.3},
]

header = [
    "Final validation family F8 - triangular telecom tower on a steep wooded hillside, with ladder.",
    "Stands for: a 24 m self-supporting three-legged angle-iron telecom tower (8 panels of 3 m,",
    "faces 3.6 -> 1.5 m wide; 100x100x9 legs heel out, L 50 X braces, L 60 struts) on a 24 deg",
    "slope with a cross-fall and hummocks, its legs extended on their own lines down into footings",
    "at three heights (1.6 m apart), the downhill extensions X-braced. Its climbing ladder, a",
    "cable tray, an ice bridge to a shelter, antenna pipes, panels and a dish; a dense stand of",
    "10-16 oaks / pines 2.4-5 m from the axis (trunks within about 1 m of the legs, crowns grown",
    "through the lattice) and 15-25 more around, rocks. Fixed terrain (its heights are computed",
    "in the generator, so the feet meet it); trees, rocks and the sensor vary per cloud.",
    "Class other: the dish, the shelter, the footings; marked ambiguous (scored apart): the ladder",
    "(65x12 mm stiles and 22 mm rungs every 0.3 m, parallel to a face 0.4 m out - a lattice",
    "itself), the cable tray (400x80 mm flat strip along a face), the ice bridge tray and its 89 mm",
    "posts, the 76 mm antenna pipes and the panel antennas on them (0.3 x 0.12 x 2 m bars, as in",
    "tower_k_high).",
    "Sensor: on_structure on a leg (roles [leg], face_normal, 25 cm off): on its side on a",
    "vertical-ish member, 0.5-26 m above the ground, among the crowns.",
    "Exercises: steep ground (a plane fit tilts 24 deg; a height rule sees feet 1.6 m apart); foliage",
    "and trunks touching and inside the lattice; a ladder as regular and slender as the bracing",
    "bolted alongside it; occlusion by crowns from a sensor on its side.",
    "Generated by tools/validation/final/gen_telecom_hillside.py (rerun: /usr/bin/python3 "
    "tools/validation/final/gen_telecom_hillside.py).",
]
ground_spec = {"type": "terrain", "size": Flow([70, 70]), "cells": Flow([175, 175]),
               "slope": Flow(list(SLOPE)), "amplitude": 0.0, "octaves": 0,
               "bumps": Flow([{"at": [bx, by], "height": h, "radius": r} for bx, by, h, r in BUMPS]),
               "reflectivity": 0.2}
sensor = {"placement": "on_structure", "members": Flow({"objects": ["tower"], "roles": ["leg"]}),
          "orientation": "face_normal", "mount_height": 0.25, "jitter": 0.03, "clearance": 0.05}
write_scene(repo_path("scenes", "validation", "final", "telecom_hillside.yaml"), header,
            "final_telecom_hillside", ground_spec, objs, sensor)
print(f"{lat.count()} members, {att.count()} attachments, feet at "
      + ", ".join(f"{lat.nodes[f][2]:.2f}" for f in feet) + f", first level {Z0:.2f}")
