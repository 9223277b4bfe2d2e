#!/usr/bin/python3
# Writes scenes/validation/fresh/ridge_tension_tower.yaml: a double-circuit lattice tension (angle)
# tower on a narrow mountain ridge among conifers - legs run on down the two flanks, heavy short
# cross-arms with horizontal tension strings, jumpers and conductors - pines grown up to 1 m of it.
# Rerun: /usr/bin/python3 tools/validation/fresh/gen_ridge_tension_tower.py
import math

from freshgen import (Comment, Flow, Lattice, Terrain, ambiguous, crates, cylinder, extend_to_ground,
                      generator_line, ground_box, path, polyline, profile, sag_points, square_column,
                      trees, uniform, write_scene)

# a ridge along y: a row of Gaussian bumps (their sum is ~ 2.26 x one bump's height), peaks beside
T = Terrain([220, 220], [220, 220], slope=(0.0, 0.03),
            bumps=[(-1.5, y, 11.0, 11.0) for y in range(-110, 111, 10)] + [(-45, 30, 8.0, 14), (50, -40, 10.0, 16)],
            reflectivity=0.22)
W0, WW, HW, H = 8.0, 2.4, 26.0, 38.0
LEG = profile("l_angle", 0.2, 0.2, 0.02)
LEG2 = profile("l_angle", 0.15, 0.15, 0.014)
BR = profile("l_angle", 0.1, 0.1, 0.008)
BR2 = profile("l_angle", 0.075, 0.075, 0.006)
ARM = profile("l_angle", 0.12, 0.12, 0.01)
gtop = max(T.h(sx * W0 / 2, sy * W0 / 2) for sx in (-1, 1) for sy in (-1, 1))
Z0 = gtop + 0.6

lat = Lattice(**{"class": "structure", "reflectivity": 0.4, "profile": BR, "joints": False})
lat.comment("body: 8 -> 2.4 m over 26 m (8 panels), L 200 legs heel out, L 100 X bracing and struts")
body = square_column(lat, "b", (0.0, 0.0), Z0, Z0 + HW, W0, WW, 8, "x", LEG, BR)
lat.comment("top: 2.4 -> 2.0 m over 12 m (4 panels), L 150 legs, L 75 zig-zag bracing, an earth-wire peak")
top = square_column(lat, "u", (0.0, 0.0), Z0 + HW, Z0 + H, WW, 2.0, 4, "zigzag", LEG2, BR2)
# the top part's bottom nodes are the body's top nodes: point its members at those, drop its own
same = {top(0, k): body(8, k) for k in range(4)}
for m in lat.members:
    if hasattr(m, "value"):
        m.value["from"] = same.get(m.value["from"], m.value["from"])
        m.value["to"] = same.get(m.value["to"], m.value["to"])
for n in same:
    del lat.nodes[n]
lat.comment("legs run on down their own lines to footings on the two flanks (the ridge falls away in x)")
feet = []
for k in range(4):
    a, b = lat.nodes[body(0, k)], lat.nodes[body(1, k)]
    f = lat.node(f"foot{k}", extend_to_ground(a, b, T, sink=0.3))
    lat.member(f, body(0, k), profile=LEG, part=1)
    feet.append(lat.nodes[f])
lat.comment("three levels of cross-arms out of both +-x faces: two bottom chords and two top chords to "
            "the tip, an L 120 tie across, a brace pair; reach 5.5 / 6.5 / 5.5 m")
arms = []
for lv, (ti, reach) in enumerate(((1, 5.5), (3, 6.5), (4, 5.5))):   # levels of the top part
    zb = lat.nodes[same.get(top(ti - 1, 0), top(ti - 1, 0))][2]
    zt = lat.nodes[top(ti, 0)][2]
    for sx in (-1, 1):
        c = [n for n in (same.get(top(ti - 1, k), top(ti - 1, k)) for k in range(4))
             if (lat.nodes[n][0] > 0) == (sx > 0)]
        u = [top(ti, k) for k in range(4) if (lat.nodes[top(ti, k)][0] > 0) == (sx > 0)]
        half = abs(lat.nodes[c[0]][0])
        tip = lat.node(f"a{lv}{sx}t", [sx * (half + reach), 0.0, zb])
        mid = lat.node(f"a{lv}{sx}m", [sx * (half + reach * 0.5), 0.0, zb + (zt - zb) * 0.25])
        for n in c:
            lat.member(n, tip, profile=ARM, part=14)
        for n in u:
            lat.member(n, tip, profile=ARM, part=14)
        for n in c + u:
            lat.member(n, mid, profile=BR2, part=14)
        arms.append((lat.nodes[tip], sx))
lat.comment("peak: earth-wire peak 3 m over the top")
lat.node("peak", [0.0, 0.0, Z0 + H + 3.0])
for k in range(4):
    lat.member(top(4, k), "peak", profile=BR, part=3)
objs = [dict(lat.obj(), name="tower")]
objs.append(Comment("four concrete footings (chimneys) under the feet (other)"))
for k, f in enumerate(feet):
    objs.append(ground_box(T, f[0], f[1], [1.2, 1.2, 1.2], sink=0.9, reflectivity=0.35))

line = Lattice(**{"class": "other", "reflectivity": 0.35, "joints": False, "profile": profile("round_bar", 0.25)})
line.comment("tension strings (4 m, 250 mm discs as a round bar) along +-y from each arm tip, the jumper "
             "loop under the tip (40 mm), conductors (40 mm, drawn as 8 segments sagging 4 m) out 60 m to "
             "the next towers down the ridge; two earth wires from the peak")
for j, (tip, sx) in enumerate(arms):
    for sy in (-1, 1):
        s_end = [tip[0], sy * 4.2, tip[2]]
        polyline(line, f"s{j}{sy}", [[tip[0], sy * 0.2, tip[2]], s_end])
        far = [tip[0], sy * 60.0, T.h(tip[0], sy * 60.0) + (tip[2] - T.h(tip[0], 0)) - 2.0]
        polyline(line, f"c{j}{sy}", sag_points(s_end, far, 4.0), profile=profile("round_bar", 0.04))
    polyline(line, f"j{j}", [[tip[0], -4.2, tip[2]], [tip[0], -2.0, tip[2] - 2.2], [tip[0], 2.0, tip[2] - 2.2],
                             [tip[0], 4.2, tip[2]]], profile=profile("round_bar", 0.04))
pk = [0.0, 0.0, Z0 + H + 3.0]
for sy in (-1, 1):
    far = [0.0, sy * 60.0, T.h(0.0, sy * 60.0) + (pk[2] - T.h(0, 0)) - 1.0]
    polyline(line, f"e{sy}", sag_points(pk, far, 2.5), profile=profile("round_bar", 0.03))
objs.append(ambiguous(line.obj()))
objs += [
    Comment("dense pines (12 m at scale 1) - four within 1 m of the legs and braces at the base, a stand "
            "on both flanks - and rocks; a track along the ridge"),
]
for k, f in enumerate(feet):
    for dr, da in ((2.6, 0.0), (3.2, 0.5)):
        ang = math.atan2(f[1], f[0]) + da
        r = math.hypot(f[0], f[1]) + dr
        objs.append({"type": "trees", "species": "pine", "count": 1,
                     "position": Flow([uniform(r * math.cos(ang) - 0.5, r * math.cos(ang) + 0.5),
                                       uniform(r * math.sin(ang) - 0.5, r * math.sin(ang) + 0.5), 0]),
                     "scale": Flow([uniform(0.8, 1.0), uniform(0.8, 1.0), uniform(0.9, 1.4)])})
objs += [
    trees(uniform(28, 40), 8, 30, species="pine", s=(0.7, 1.2), keep_out=["tower"], keep_out_margin=0.3),
    trees(uniform(10, 18), 30, 60, species="pine", s=(0.8, 1.3)),
    crates(uniform(6, 14), [-25, -25, 0], [25, 25, 0], [uniform(0.4, 1.8), uniform(0.4, 1.5), uniform(0.3, 1.0)],
           rocks=True, reflectivity=0.3, keep_out=["tower"], keep_out_margin=0.5),
]
header = [
    "Fresh validation family N6 - double-circuit tension tower on a mountain ridge among conifers.",
    "Stands for: a 38 m lattice tension (angle) tower on a narrow ridge: body 8 -> 2.4 m square over",
    "26 m (8 panels; L 200 x 20 legs heel out, L 100 X bracing), top 2.4 -> 2.0 m over 12 m",
    "(L 150 legs, L 75 zig-zag), three levels of heavy short cross-arms (reach 5.5 / 6.5 / 5.5 m,",
    "L 120 chords, L 75 braces) out of both faces, an earth-wire peak; the legs run on down their own",
    "lines to four footings on the ridge's two flanks (its crest 1.5 m off the axis: the feet at",
    "four heights, 3.6 m apart; the flanks 45 deg a few metres out).",
    "Tension strings along the line from every arm tip, jumper loops, six sagging conductors and two",
    "earth wires out 60 m along the ridge; pines, eight of them 2-4 m outside the feet (crowns within",
    "1 m of the legs and braces), a stand of 28-40 within 8-30 m and more beyond; rocks.",
    "Fixed tower, lines and terrain (ridge of bumps, heights computed in the generator); trees, rocks",
    "and the sensor vary.",
    "Ambiguous (class other, ambiguous: true): the strings, jumpers, conductors and earth wires (round",
    "bars 30-250 mm, joined to the arm tips and the peak). Not ambiguous: footings, trees, rocks.",
    "Sensor: on_structure on any tower member (face_normal, 30 cm off): on its side on a leg, on the",
    "bracing and arms 0-41 m up, over the flanks falling away.",
    "Exercises: an angle-iron tower whose base spans a ridge (feet at four heights), dense conifers",
    "against it, long wires leaving the arm tips.",
    *generator_line("gen_ridge_tension_tower.py"),
]
sensor = {"placement": "on_structure", "members": Flow({"objects": ["tower"]}),
          "orientation": "face_normal", "mount_height": 0.3, "jitter": 0.03, "clearance": 0.08}
write_scene(path("ridge_tension_tower"), header, "fresh_ridge_tension_tower", T.spec(), objs, sensor)
print(f"{lat.count()} members, {line.count()} line bars, feet z {[round(f[2], 2) for f in feet]}, Z0 {Z0:.2f}")
