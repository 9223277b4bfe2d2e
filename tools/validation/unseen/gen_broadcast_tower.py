#!/usr/bin/python3
# Writes scenes/validation/unseen/broadcast_tower.yaml: a 60 m self-supporting triangular broadcast
# tower of round tubes (legs 406 -> 219 mm, tapering 9 -> 2 m) with three platforms, a cylindrical
# antenna mast on top, feeder ladder, panel antennas and dishes, on a wooded hilltop with a
# transmitter building, a fenced compound and a car park.
# Rerun: /usr/bin/python3 tools/validation/unseen/gen_broadcast_tower.py
import math

from unseengen import (Comment, Flow, Lattice, Terrain, ambiguous, box, crates, cylinder,
                       generator_line, ground_box, path, profile, trees, uniform, vehicle, write_scene)

T = Terrain([150, 150], [150, 150], slope=(0.0, 0.0),
            bumps=[(0, 0, 6.0, 30), (35, -20, -3.0, 15), (-30, 25, 2.0, 12)])
PANEL, PANELS, W0, W1 = 5.0, 12, 9.0, 2.0
ANG = (90.0, 210.0, 330.0)
PLATFORMS = (4, 8, 11)          # platform levels (panel tops)


def leg_profile(i):
    d = 0.406 if i < 4 else (0.323 if i < 8 else 0.219)
    return profile("round_tube", d, d, 0.012)


def brace_profile(i):
    d = 0.168 if i < 4 else (0.114 if i < 8 else 0.089)
    return profile("round_tube", d, d, 0.006)


Z0 = max(T.h(W0 / math.sqrt(3) * math.cos(math.radians(a)), W0 / math.sqrt(3) * math.sin(math.radians(a)))
         for a in ANG) + 0.4


def corner(k, i):
    z = Z0 + i * PANEL
    w = W0 + (W1 - W0) * i / PANELS
    r = w / math.sqrt(3)
    t = math.radians(ANG[k])
    return [r * math.cos(t), r * math.sin(t), z]


lat = Lattice(**{"class": "structure", "reflectivity": 0.5, "profile": brace_profile(0), "joints": False})
lat.comment("legs 406 / 323 / 219 mm tubes, horizontals and X braces 168 / 114 / 89 mm, 12 panels of 5 m")
for i in range(PANELS + 1):
    for k in range(3):
        lat.node(f"{i}{'abc'[k]}", corner(k, i))
for i in range(PANELS):
    for k in range(3):
        a, b = "abc"[k], "abc"[(k + 1) % 3]
        lat.member(f"{i}{a}", f"{i + 1}{a}", profile=leg_profile(i), part=1)
        lat.member(f"{i + 1}{a}", f"{i + 1}{b}", profile=brace_profile(i), part=2)
        # X bracing meeting a mid-face node, so each brace is two members
        m = f"x{i}{a}"
        lat.node(m, [(corner(k, i)[j] + corner((k + 1) % 3, i + 1)[j]) / 2 for j in range(3)])
        lat.member(f"{i}{a}", m, profile=brace_profile(i), part=3)
        lat.member(m, f"{i + 1}{b}", profile=brace_profile(i), part=3)
        lat.member(f"{i}{b}", m, profile=brace_profile(i), part=3)
        lat.member(m, f"{i + 1}{a}", profile=brace_profile(i), part=3)
lat.comment("plan bracing at the platform levels: a strut from each leg node to the opposite face's middle")
for i in PLATFORMS:
    for k in range(3):
        b, c = corner((k + 1) % 3, i), corner((k + 2) % 3, i)
        mid = lat.node(f"pm{i}{k}", [(b[j] + c[j]) / 2 for j in range(3)])
        lat.member(f"{i}{'abc'[k]}", mid, profile=brace_profile(i), part=2)
objs = [dict(lat.obj(), name="tower")]
objs.append(Comment("leg foundations (other)"))
for k in range(3):
    p = corner(k, 0)
    objs.append(ground_box(T, p[0], p[1], [1.6, 1.6, 1.0], sink=0.6, reflectivity=0.35))
objs.append(Comment("platform gratings (other): a triangle of three slabs inside each platform level"))
for i in PLATFORMS:
    w = W0 + (W1 - W0) * i / PANELS
    z = Z0 + i * PANEL + 0.25
    for k in range(3):
        t = math.radians(ANG[k] + 180)
        r = w / math.sqrt(3) / 2 * 0.9
        objs.append(box([r * math.cos(t), r * math.sin(t), z], [w * 0.75, w * 0.3, 0.05],
                        rotation_deg=[0, 0, ANG[k] + 90], reflectivity=0.4))
ztop = Z0 + PANELS * PANEL
objs += [
    Comment("antenna mast on the top (other): a 0.6 m cylinder 9 m high on a 2 m base plate"),
    box([0, 0, ztop + 0.2], [1.8, 1.8, 0.3], reflectivity=0.45),
    ambiguous(cylinder([0, 0, ztop + 0.35], [0, 0, ztop + 9.35], 0.6, reflectivity=0.6)),
    Comment("panel antennas (2.6 x 0.5 x 0.15) on the upper two platforms' legs, two dishes (other)"),
]
for i, lvl in enumerate((8, 11)):
    for k in range(3):
        p = corner(k, lvl)
        t = math.radians(ANG[k])
        for off in (-25, 25):
            u = math.radians(ANG[k] + off)
            objs.append(box([p[0] + 0.7 * math.cos(u), p[1] + 0.7 * math.sin(u), p[2] - 1.8],
                            [0.15, 0.5, 2.6], rotation_deg=[0, 0, ANG[k] + off], reflectivity=0.6))
for lvl, k in ((6, 0), (9, 2)):
    p = corner(k, lvl)
    t = math.radians(ANG[k] + 60)
    objs.append(box([p[0] + 1.0 * math.cos(t), p[1] + 1.0 * math.sin(t), p[2] - 1.0], [0.5, 1.8, 1.8],
                    rotation_deg=[0, 0, ANG[k] + 60], reflectivity=0.7))

amb = Lattice(**{"class": "other", "reflectivity": 0.45, "joints": False,
                 "profile": profile("round_tube", 0.042, 0.042, 0.003)})
amb.comment("platform handrails (42 mm posts and rails, 1.1 m) round the three platform levels")
for i in PLATFORMS:
    for k in range(3):
        a, b = corner(k, i), corner((k + 1) % 3, i)
        for j in range(5):
            p = [a[q] + (b[q] - a[q]) * j / 4 for q in range(3)]
            amb.node(f"h{i}{k}{j}a", [p[0], p[1], p[2] + 0.2])
            amb.node(f"h{i}{k}{j}b", [p[0], p[1], p[2] + 1.3])
            amb.member(f"h{i}{k}{j}a", f"h{i}{k}{j}b")
            if j:
                amb.member(f"h{i}{k}{j - 1}b", f"h{i}{k}{j}b")
amb.comment("feeder cable ladder up the middle of face a-b 0.35 m out of it (two 60 x 12 flat-bar stiles, 30 mm rungs every 0.42 m)")
for s, d in (("l", -0.2), ("r", 0.2)):
    for i in range(PANELS + 1):
        a, b = corner(0, i), corner(1, i)
        mx, my = (a[0] + b[0]) / 2, (a[1] + b[1]) / 2
        ux, uy = (b[0] - a[0]), (b[1] - a[1])
        n, m = math.hypot(ux, uy), math.hypot(mx, my)
        ox, oy = 0.35 * mx / m, 0.35 * my / m        # 0.35 m out of the face
        amb.node(f"f{s}{i}", [mx + ox + d * ux / n, my + oy + d * uy / n, a[2] if i else T.h(mx, my) + 0.3])
    for i in range(PANELS):
        amb.member(f"f{s}{i}", f"f{s}{i + 1}", profile=profile("flat_bar", 0.06, 0.012))
for i in range(PANELS):
    for j in range(1, 12):
        tt = j / 12
        pl = [amb.nodes[f"fl{i}"][q] + (amb.nodes[f"fl{i + 1}"][q] - amb.nodes[f"fl{i}"][q]) * tt for q in range(3)]
        pr = [amb.nodes[f"fr{i}"][q] + (amb.nodes[f"fr{i + 1}"][q] - amb.nodes[f"fr{i}"][q]) * tt for q in range(3)]
        amb.node(f"fr{i}_{j}a", pl)
        amb.node(f"fr{i}_{j}b", pr)
        amb.member(f"fr{i}_{j}a", f"fr{i}_{j}b", profile=profile("round_bar", 0.03))
objs.append(ambiguous(amb.obj()))

fence = Lattice(**{"class": "other", "reflectivity": 0.35, "joints": False,
                   "profile": profile("round_tube", 0.06, 0.06, 0.004)})
fence.comment("compound fence (other): 26 x 26 m, 60 mm posts every 3.25 m, 42 mm top and bottom rails")
pts = []
for side in range(4):
    for f in range(8):
        u = -13.0 + 3.25 * f
        pts.append([(u, -13.0), (13.0, u), (-u, 13.0), (-13.0, -u)][side])
for j, (x, y) in enumerate(pts):
    g = T.h(x, y)
    fence.node(f"p{j}a", [x, y, g - 0.1])
    fence.node(f"p{j}b", [x, y, g + 2.2])
    fence.member(f"p{j}a", f"p{j}b")
    fence.node(f"p{j}l", [x, y, g + 0.15])
    fence.node(f"p{j}h", [x, y, g + 2.1])
for j in range(len(pts)):
    if j in (4, 5):              # the gate on the south side
        continue
    for r in "lh":
        fence.member(f"p{j}{r}", f"p{(j + 1) % len(pts)}{r}", profile=profile("round_tube", 0.042, 0.042, 0.003))
objs.append(ambiguous(fence.obj()))
objs += [
    Comment("transmitter building, generator, cable bridge posts, two cars (per cloud), a forest ring"),
    ground_box(T, 7.5, -7.0, [8.0, 5.0, 3.5], yaw=0, sink=0.3, reflectivity=0.5),
    ground_box(T, -8.0, -8.5, [3.0, 1.5, 2.0], yaw=0, sink=0.1, reflectivity=0.5),
    vehicle([4.5, 1.8, 1.5], uniform(-6, 2), uniform(-22, -17), uniform(0, 360)),
    vehicle([5.2, 2.0, 1.9], uniform(3, 10), uniform(-24, -18), uniform(0, 360)),
    crates(uniform(4, 10), [-12, -12, 0], [12, 12, 0], [uniform(0.4, 1.5), uniform(0.4, 1.0), uniform(0.3, 1.2)],
           reflectivity=0.4, keep_out=["tower"], keep_out_margin=0.5),
    trees(uniform(18, 30), 16, 45, species="pine", s=(0.7, 1.3)),
    trees(uniform(6, 12), 15, 40, species="oak", s=(0.7, 1.2)),
]
header = [
    "Unseen validation family U2 - self-supporting triangular broadcast tower on a wooded hilltop.",
    "Stands for: a 60 m triangular tower tapering 9 -> 2 m (12 panels of 5 m) of round tubes:",
    "legs 406 / 323 / 219 mm in the bottom, middle and top third, horizontals and X braces (split",
    "at a mid-face node) 168 / 114 / 89 mm, plan struts at three platform levels (20, 40, 55 m)",
    "with gratings and handrails; a 0.6 m x 9 m cylindrical antenna on top; panel antennas and two",
    "dishes; a feeder cable ladder up one face to the ground; leg foundations; a transmitter",
    "building, generator, 26 m compound fence, cars, a ring of pines and oaks (15-45 m) on a 6 m",
    "hill. Fixed tower, antennas and terrain (bumps, heights computed in the generator); cars,",
    "crates, trees and the sensor vary per cloud.",
    "Ambiguous (class other, ambiguous: true): the antenna cylinder (a 0.6 m tube standing on the",
    "lattice's axis, the legs' size), the platform handrails (42 mm tubes), the feeder ladder (flat",
    "bars and 30 mm rungs along a face), the compound fence (tube posts and rails). Not ambiguous:",
    "panels, dishes, gratings, foundations, building, cars, trees.",
    "Sensor: on_structure on a leg or a horizontal (roles [leg, strut], face_normal, 30 cm off the",
    "face): on its side on a leg or on its back on a horizontal, 0-60 m up; from high poses the",
    "ground is beyond the OS1's range.",
    "Exercises: legs of 0.2-0.4 m (the largest round members of the suites) tapering and changing",
    "size up the tower; a dense forest round the base; a tall tower seen from its own legs.",
    *generator_line("gen_broadcast_tower.py"),
]
sensor = {"placement": "on_structure", "members": Flow({"objects": ["tower"], "roles": ["leg", "strut"]}),
          "orientation": "face_normal", "mount_height": 0.3, "jitter": 0.02, "clearance": 0.05}
write_scene(path("broadcast_tower"), header, "unseen_broadcast_tower", T.spec(), objs, sensor)
print(f"{lat.count()} members, {amb.count()} handrail/ladder, {fence.count()} fence, Z0 {Z0:.2f}")
