#!/usr/bin/python3
# Writes scenes/validation/fresh/sign_gantry.yaml: a motorway overhead sign gantry - a 33 m
# four-chord tube box truss on two tube trestles over six lanes - with its sign faces, walkway,
# traffic drawn per cloud, crash barriers, a lamp column beside it, verges and embankments.
# Rerun: /usr/bin/python3 tools/validation/fresh/gen_sign_gantry.py
from freshgen import (Comment, Flow, Lattice, Terrain, ambiguous, box, box_truss, crates, cylinder,
                      generator_line, path, profile, trees, turn_nodes, uniform, write_scene)

T = Terrain([200, 200], [100, 100], slope=(0.005, 0.0),
            bumps=[(x, s * 34.0, 1.6, 7.0) for x in range(-100, 101, 8) for s in (-1, 1)],
            reflectivity=0.2)
SPAN, WIDTH, DEPTH, ZB, PANELS = 33.0, 1.6, 1.8, 7.0, 16
CHORD = profile("round_tube", 0.14, 0.14, 0.01)
LACE = profile("round_tube", 0.076, 0.076, 0.005)
LEG = profile("round_tube", 0.324, 0.324, 0.012)
TB = profile("round_tube", 0.114, 0.114, 0.006)

lat = Lattice(**{"class": "structure", "reflectivity": 0.55, "profile": LACE, "joints": False})
lat.comment("truss: 16 panels of 2.06 m, 1.6 m wide, 1.8 m deep, 140 mm tube chords, 76 mm Warren lacing "
            "on all four faces; written along x, turned across the motorway (along y)")
name = box_truss(lat, "t", -SPAN / 2, SPAN / 2, PANELS, lambda t: (WIDTH, DEPTH), CHORD, LACE, pattern="warren", z0=ZB)
turn_nodes(lat, "t_", [0.0, 0.0], 90.0)
lat.comment("trestles: two 324 mm tube legs under each end's chords, 114 mm horizontals and X braces "
            "between them, the legs run up to the top chords")
for end, i in (("w", 0), ("e", PANELS)):
    for c in ("bs", "bn"):
        top = name(i, "t" + c[1])
        bot = name(i, c)
        p = lat.nodes[bot]
        lat.node(f"{end}{c}0", [p[0], p[1], 0.0])
        lat.node(f"{end}{c}1", [p[0], p[1], 2.4])
        lat.node(f"{end}{c}2", [p[0], p[1], 4.7])
        seq = [f"{end}{c}0", f"{end}{c}1", f"{end}{c}2", bot, top]
        for a, b in zip(seq, seq[1:]):
            lat.member(a, b, profile=LEG, part=1)
    for k in range(1, 3):
        lat.member(f"{end}bs{k}", f"{end}bn{k}", profile=TB, part=2)
    for a, b in ((0, 1), (1, 2)):
        lat.member(f"{end}bs{a}", f"{end}bn{b}", profile=TB, part=3)
        lat.member(f"{end}bn{a}", f"{end}bs{b}", profile=TB, part=3)
    lat.member(f"{end}bs2", name(i, "bn"), profile=TB, part=3)
    lat.member(f"{end}bn2", name(i, "bs"), profile=TB, part=3)
objs = [dict(lat.obj(), name="gantry")]
xf = WIDTH / 2
objs += [
    Comment("foundations (other), three sign faces (0.1 m, 6 x 3.5 / 5 x 3 / 6 x 3.5 m) facing +x, "
            "the walkway grating (0.8 m) on the back (-x) face"),
    box([0.0, -SPAN / 2, -0.3], [2.8, 1.4, 1.0], reflectivity=0.35),
    box([0.0, SPAN / 2, -0.3], [2.8, 1.4, 1.0], reflectivity=0.35),
    box([xf + 0.3, -9.0, ZB + 0.9], [0.1, 6.0, 3.5], reflectivity=0.8),
    box([xf + 0.3, 0.0, ZB + 1.1], [0.1, 5.0, 3.0], reflectivity=0.8),
    box([xf + 0.3, 9.0, ZB + 0.9], [0.1, 6.0, 3.5], reflectivity=0.8),
    box([-xf - 0.45, 0.0, ZB - 0.05], [0.8, SPAN - 1.5, 0.04], reflectivity=0.35),
]
amb = Lattice(**{"class": "other", "reflectivity": 0.5, "joints": False,
                 "profile": profile("hollow_box", 0.1, 0.05, 0.004)})
amb.comment("sign support bars (100 x 50 mm, two per sign, bolted to the front chords), walkway brackets, "
            "handrail posts and two 42 mm rails (other, ambiguous)")
for j, (y, w, h, zc) in enumerate(((-9.0, 6.0, 3.5, ZB + 0.9), (0.0, 5.0, 3.0, ZB + 1.1), (9.0, 6.0, 3.5, ZB + 0.9))):
    for s in (-1, 1):
        yy = y + s * w * 0.3
        amb.node(f"sb{j}{s}a", [xf + 0.2, yy, zc - h / 2 + 0.1])
        amb.node(f"sb{j}{s}b", [xf + 0.2, yy, zc + h / 2 - 0.1])
        amb.member(f"sb{j}{s}a", f"sb{j}{s}b", part=1)
rail = profile("round_tube", 0.042, 0.042, 0.003)
ys = [-SPAN / 2 + 0.75 + k * (SPAN - 1.5) / 14 for k in range(15)]
for k, y in enumerate(ys):
    amb.node(f"hp{k}a", [-xf - 0.8, y, ZB - 0.07])
    amb.node(f"hp{k}b", [-xf - 0.8, y, ZB + 1.05])
    amb.member(f"hp{k}a", f"hp{k}b", profile=rail)
    amb.node(f"br{k}", [-xf - 0.07, y, ZB - 0.07])
    amb.member(f"hp{k}a", f"br{k}", profile=profile("l_angle", 0.06, 0.06, 0.006))
    for r, z in enumerate((0.55, 1.05)):
        amb.node(f"hr{k}{r}", [-xf - 0.8, y, ZB + z])
        if k:
            amb.member(f"hr{k - 1}{r}", f"hr{k}{r}", profile=rail)
objs.append(ambiguous(amb.obj()))

bar = Lattice(**{"class": "other", "reflectivity": 0.6, "joints": False,
                 "profile": profile("box", 0.31, 0.08)})
bar.comment("steel crash barriers (other, ambiguous): W-beams (310 x 80) 0.6 m up on 150 mm posts every "
            "2 m along both verges, 160 m long, the first 1.5 m from a trestle leg")
for s in (-1, 1):
    y = s * (SPAN / 2 - 1.7)
    for k in range(41):
        x = -80.0 + 4.0 * k
        g = T.h(x, y)
        bar.node(f"b{s}_{k}a", [x, y, g - 0.2])
        bar.node(f"b{s}_{k}b", [x, y, g + 0.75])
        bar.member(f"b{s}_{k}a", f"b{s}_{k}b", profile=profile("i_beam", 0.1, 0.15, 0.007), part=1)
        bar.node(f"b{s}_{k}w", [x, y - s * 0.15, g + 0.6])
        if k:
            bar.member(f"b{s}_{k - 1}w", f"b{s}_{k}w", part=2)
objs.append(ambiguous(bar.obj()))
lamp = Lattice(**{"class": "other", "reflectivity": 0.55, "joints": False,
                  "profile": profile("round_tube", 0.2, 0.2, 0.006)})
lamp.comment("a 12 m lamp column in the central reserve 5 m from the gantry, with two 2 m arms (other, ambiguous)")
lamp.node("a", [5.0, 0.0, -0.2])
lamp.node("b", [5.0, 0.0, 12.0])
lamp.member("a", "b")
for s in (-1, 1):
    lamp.node(f"arm{s}", [5.0, s * 2.0, 12.3])
    lamp.member("b", f"arm{s}", profile=profile("round_tube", 0.076, 0.076, 0.004))
objs.append(ambiguous(lamp.obj()))
objs += [
    Comment("lamp heads, the concrete central barrier (0.6 x 0.9 m), a gantry cabinet; traffic on both "
            "carriageways (cars and lorries drawn per cloud, aligned with the lanes)"),
    box([5.0, -2.0, 12.2], [0.7, 0.3, 0.15], reflectivity=0.6),
    box([5.0, 2.0, 12.2], [0.7, 0.3, 0.15], reflectivity=0.6),
    box([0.0, 0.0, 0.45], [200.0, 0.6, 0.9], reflectivity=0.45),
    box([-2.0, -SPAN / 2 - 1.4, 0.8], [0.8, 0.6, 1.6], reflectivity=0.5),
]
for lo, hi in (([-70, -14.5, 0], [70, -1.5, 0]), ([-70, 1.5, 0], [70, 14.5, 0])):
    objs.append(crates(uniform(4, 12), lo, hi, [uniform(4.2, 4.9), uniform(1.75, 1.9), uniform(1.4, 1.6)],
                       reflectivity=0.6, rotation_deg=Flow([0, 0, uniform(-2, 2)]), keep_out=["gantry"],
                       keep_out_margin=0.3))
    objs.append(crates(uniform(0, 4), lo, hi, [uniform(12.0, 16.5), 2.55, uniform(3.6, 4.0)],
                       reflectivity=0.5, rotation_deg=Flow([0, 0, uniform(-1, 1)]), keep_out=["gantry"],
                       keep_out_margin=0.3))
objs += [
    trees(uniform(8, 16), 30, 70, s=(0.6, 1.1), keep_out=["gantry"], keep_out_margin=5.0),
]
header = [
    "Fresh validation family N7 - motorway overhead sign gantry over six lanes, with traffic.",
    "Stands for: a 33 m span four-chord sign gantry: a box truss 1.6 m wide and 1.8 m deep (16 panels",
    "of 2.06 m, 140 mm tube chords, 76 mm Warren tube lacing on all four faces) 7 m over the road on",
    "two trestles of 324 mm tube legs with 114 mm horizontals and X braces; three sign faces (other)",
    "on support bars on the front chords, a walkway grating on brackets on the back face with a",
    "handrail; foundations, a cabinet, the central barrier, a 12 m lamp column 5 m from the truss,",
    "W-beam crash barriers on both verges, cars and lorries on both carriageways (drawn per cloud),",
    "embankments with trees. Fixed gantry, barriers, lamp and terrain; traffic, trees and the",
    "sensor vary.",
    "Ambiguous (class other, ambiguous: true): the sign support bars, walkway brackets and handrail",
    "(bars and tubes fixed to the truss), the crash barriers (rails on posts, 1.5 m from the trestle",
    "legs) and the lamp column (a 200 mm pole with arms beside the truss). Not ambiguous: signs,",
    "grating, foundations, cabinet, central barrier, lamp heads, vehicles, trees.",
    "Sensor: on_structure on any gantry member (face_normal, 25 cm off): on the chords and lacing",
    "7-9 m over the traffic, on its side on a trestle leg.",
    "Exercises: a long narrow truss whose front face is hidden by large flat signs, over moving",
    "traffic, with rails and a pole of member size in view.",
    *generator_line("gen_sign_gantry.py"),
]
sensor = {"placement": "on_structure", "members": Flow({"objects": ["gantry"]}),
          "orientation": "face_normal", "mount_height": 0.25, "jitter": 0.03, "clearance": 0.06}
write_scene(path("sign_gantry"), header, "fresh_sign_gantry", T.spec(), objs, sensor)
print(f"{lat.count()} members, ground at y 16.5: {T.h(0, 16.5):.2f}, y 0: {T.h(0, 0):.2f}")
