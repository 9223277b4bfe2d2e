#!/usr/bin/python3
# Writes scenes/validation/unseen/conveyor_gallery.yaml: an inclined conveyor gallery - a 56 m
# four-chord box truss rising at 13 degrees from a ground hopper to a transfer tower, on two
# four-legged lattice trestles - with the belt, walkway, hood, handrails and a service pipe inside,
# at a quarry's stockpile yard with a wheel loader, spilled rock and a second, ground-level conveyor.
# Rerun: /usr/bin/python3 tools/validation/unseen/gen_conveyor_gallery.py
import math

from unseengen import (Comment, Flow, Lattice, Terrain, ambiguous, box, box_truss, crates,
                       generator_line, ground_box, lerp, path, pitch_nodes, profile, trees, uniform,
                       vehicle, write_scene)

T = Terrain([140, 120], [140, 120], slope=(0.03, -0.01),
            bumps=[(-10, 22, 7.0, 7), (8, 30, 5.0, 6), (60, -25, 2.0, 8), (-25, -20, -1.0, 6)])
L, PANELS, DEG = 56.0, 14, 13.0
WID, DEP = 3.0, 2.4
CHORD = profile("hollow_box", 0.15, 0.15, 0.008)
WEB = profile("l_angle", 0.075, 0.075, 0.007)
PLAN = profile("l_angle", 0.065, 0.065, 0.006)
TLEG = profile("i_beam", 0.25, 0.25, 0.012)
TBRACE = profile("l_angle", 0.09, 0.09, 0.008)
ZB0 = T.h(0, 0) + 2.2            # the gallery's tail, over the hopper
C, S = math.cos(math.radians(DEG)), math.sin(math.radians(DEG))

lat = Lattice(**{"class": "structure", "reflectivity": 0.45, "profile": WEB, "joints": False})
lat.comment("gallery: 56 m Warren box truss, 3.0 m wide, 2.4 m deep, 14 panels of 4 m, hollow 150 "
            "chords, L 75 webs, L 65 plan bracing; written level, then pitched 13 deg about its tail")
box_truss(lat, "g", 0.0, L, PANELS, lambda t: (WID, DEP), CHORD, WEB, pattern="warren",
          web_faces=("s", "n"), strut=PLAN)
for i in range(PANELS):
    for lo, hi in (("bs", "bn"), ("ts", "tn")):
        a, b = (f"g_{i}{lo}", f"g_{i + 1}{hi}") if i % 2 == 0 else (f"g_{i}{hi}", f"g_{i + 1}{lo}")
        lat.member(a, b, profile=PLAN, part=3)
pitch_nodes(lat, "g_", (0.0, 0.0, 0.0), DEG)
for k, p in lat.nodes.items():
    lat.nodes[k] = [p[0], p[1], p[2] + ZB0]
lat.comment("two trestles under panels 4-5 and 9-10: four I 250 legs from footings 5.6 x 4.5 m apart "
            "to the gallery's bottom chord nodes, struts and X bracing (L 90) on every face")
feet = []
for tr, i in (("a", 4), ("b", 9)):
    tops = [f"g_{i}bs", f"g_{i}bn", f"g_{i + 1}bn", f"g_{i + 1}bs"]
    xs = (lat.nodes[tops[0]][0] + lat.nodes[tops[2]][0]) / 2
    base = [(xs - 2.8, -2.25), (xs - 2.8, 2.25), (xs + 2.8, 2.25), (xs + 2.8, -2.25)]
    levels = 4 if i == 9 else 3
    for k in range(4):
        bx, by = base[k]
        lat.node(f"t{tr}{k}_0", [bx, by, T.h(bx, by) - 0.15])
        feet.append((bx, by))
        for lv in range(1, levels):
            lat.node(f"t{tr}{k}_{lv}", lerp(lat.nodes[f"t{tr}{k}_0"], lat.nodes[tops[k]], lv / levels))
    name = lambda k, lv: tops[k] if lv == levels else f"t{tr}{k}_{lv}"
    for k in range(4):
        for lv in range(levels):
            lat.member(name(k, lv), name(k, lv + 1), profile=TLEG, part=1)
    for lv in range(1, levels):
        for k in range(4):
            lat.member(name(k, lv), name((k + 1) % 4, lv), profile=TBRACE, part=2)
    for lv in range(levels):
        for k in range(4):
            n = (k + 1) % 4
            lat.member(name(k, lv), name(n, lv + 1), profile=TBRACE, part=3)
            lat.member(name(n, lv), name(k, lv + 1), profile=TBRACE, part=3)
objs = [dict(lat.obj(), name="gallery")]
objs.append(Comment("trestle footings (other)"))
for x, y in feet:
    objs.append(ground_box(T, x, y, [1.2, 1.2, 0.8], sink=0.5, reflectivity=0.35))


def gal(u, v, w):
    """A point of the gallery frame (u along it, v across, w up from the bottom chords) in the world."""
    return [u * C - w * S, v, ZB0 + u * S + w * C]


objs.append(Comment("inside the gallery (other): the belt on its idlers, the walkway grating, the hood "
                    "sheeting on hoops 0.5 m over the top chords' axes"))
for (v, w, sy, sz) in ((0.55, 0.55, 1.3, 0.35), (-0.85, 0.12, 0.9, 0.05), (0.0, DEP + 0.5, WID + 0.4, 0.05)):
    c = gal(L / 2, v, w)
    objs.append(box(c, [L, sy, sz], rotation_deg=[0, -DEG, 0], reflectivity=0.45 if sz > 0.1 else 0.4))

amb = Lattice(**{"class": "other", "reflectivity": 0.45, "joints": False,
                 "profile": profile("round_tube", 0.042, 0.042, 0.003)})
amb.comment("walkway handrail (42 mm posts every 2 m, top and knee rails) and a 150 mm service water "
            "pipe on brackets along the outside of the north face")
for j in range(29):
    u = 0.5 + j * 1.95
    amb.node(f"p{j}a", gal(u, -0.35, 0.15))
    amb.node(f"p{j}b", gal(u, -0.35, 1.2))
    amb.node(f"p{j}k", gal(u, -0.35, 0.65))
    amb.member(f"p{j}a", f"p{j}b")
    if j:
        amb.member(f"p{j - 1}b", f"p{j}b")
        amb.member(f"p{j - 1}k", f"p{j}k")
amb.node("wa", gal(-1.0, WID / 2 + 0.35, 1.0))
amb.node("wb", gal(L + 1.0, WID / 2 + 0.35, 1.0))
amb.member("wa", "wb", profile=profile("round_tube", 0.15, 0.15, 0.006))
objs.append(ambiguous(amb.obj()))
head = gal(L, 0, 0)
objs += [
    Comment("tail hopper, head transfer tower (clad, other), drive house"),
    ground_box(T, -1.5, 0, [5.0, 5.0, 2.5], sink=0.2, reflectivity=0.4),
    ground_box(T, head[0] + 3.5, 0, [8.0, 8.0, head[2] - T.h(head[0] + 3.5, 0) + 3.0], sink=0.3, reflectivity=0.55),
    Comment("a ground conveyor (other) feeding the hopper from the stockpile, on low stands"),
    box([-14.0, 4.0, T.h(-14, 4) + 0.7], [24.0, 1.2, 0.5], rotation_deg=[0, 0, 20], reflectivity=0.45),
    Comment("wheel loader and dumper, per cloud; spilled rock and boulders; a few trees on the bank"),
    vehicle([8.5, 3.0, 3.4], uniform(-20, -5), uniform(-14, -6), uniform(0, 360)),
    vehicle([9.5, 4.0, 4.0], uniform(15, 35), uniform(-20, -12), uniform(-30, 30)),
    crates(uniform(15, 35), [-25, -15, 0], [60, 15, 0], [uniform(0.3, 1.6), uniform(0.3, 1.2), uniform(0.2, 0.9)],
           rocks=True, reflectivity=0.3, keep_out=["gallery"], keep_out_margin=0.2),
    trees(uniform(3, 8), 40, 65, centre=Flow([25, 0, 0]), s=(0.6, 1.1)),
]
header = [
    "Unseen validation family U3 - inclined conveyor gallery on lattice trestles at a quarry.",
    "Stands for: a 56 m four-chord Warren box-truss gallery (3.0 m wide, 2.4 m deep, 14 panels of",
    "4 m: hollow 150 chords, L 75 side webs, L 65 plan struts and diagonals in the top and bottom",
    "planes) rising at 13 deg from a tail hopper to a clad transfer tower 14 m up, on two trestles",
    "of four I 250 legs with L 90 struts and X bracing (3 and 4 levels); footings. Inside: the belt",
    "on its idlers, the walkway grating, the hood sheeting 0.5 m over the top chords. Around: a stockpile",
    "(two terrain bumps of 5-7 m), a ground conveyor, a wheel loader and a dumper, spilled rock,",
    "trees. Fixed gallery and terrain (slope + bumps, heights computed in the generator); vehicles,",
    "rocks, trees and the sensor vary per cloud.",
    "Ambiguous (class other, ambiguous: true): the walkway handrail (42 mm posts and rails inside",
    "the truss) and the 150 mm service pipe along the north face (a member-sized tube the length",
    "of the gallery, 0.35 m off it). Not ambiguous: belt, grating, hood, hopper, tower, vehicles.",
    "Sensor: on_structure on any gallery or trestle member (face_normal, 25 cm off): tilted 13 deg",
    "on the chords, on its side on the trestles, 0-15 m over the ground.",
    "Exercises: an inclined truss (no member level or vertical but the trestle struts); a hood",
    "plane and a belt inside the lattice; a stockpile slope rising next to it.",
    *generator_line("gen_conveyor_gallery.py"),
]
sensor = {"placement": "on_structure", "members": Flow({"objects": ["gallery"]}),
          "orientation": "face_normal", "mount_height": 0.25, "jitter": 0.02, "clearance": 0.05}
write_scene(path("conveyor_gallery"), header, "unseen_conveyor_gallery", T.spec(), objs, sensor)
print(f"{lat.count()} members, {amb.count()} ambiguous, head at {head[0]:.1f} m, {head[2]:.1f} m up")
