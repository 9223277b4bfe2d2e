#!/usr/bin/python3
# Writes scenes/validation/fresh/deck_truss_gantry.yaml: a Warren deck-truss road bridge over a
# valley (the trusses under the slab), with an under-bridge inspection gantry hanging from its
# bottom chords at a station drawn per cloud; the sensor on the truss, mostly under the slab.
# Rerun: /usr/bin/python3 tools/validation/fresh/gen_deck_truss_gantry.py
from freshgen import (Comment, Flow, Lattice, Terrain, ambiguous, box, box_truss, crates, generator_line,
                      path, profile, trees, turn_nodes, uniform, vehicle, write_scene)

T = Terrain([160, 160], [160, 160], slope=(0.0, 0.01),
            bumps=[(0.0, y, -4.43, 9.0) for y in range(-90, 91, 10)] + [(-50, 40, 3.0, 12), (55, -35, 2.0, 10)],
            reflectivity=0.22)
SPAN, PANELS, WIDTH, DEPTH, ZB = 48.0, 8, 6.0, 4.5, 1.4
CHORD = profile("i_beam", 0.4, 0.45, 0.025)
WEB = profile("hollow_box", 0.25, 0.25, 0.012)
CROSS = profile("i_beam", 0.25, 0.4, 0.016)

lat = Lattice(**{"class": "structure", "reflectivity": 0.45, "profile": WEB, "joints": False})
lat.comment("two Warren trusses with verticals (8 panels of 6 m, 6 m apart, 4.5 m deep): I 400 x 450 "
            "chords, 250 mm box verticals and diagonals, I 250 x 400 cross girders top and bottom at every "
            "node, Warren plan bracing in the top and bottom planes")
box_truss(lat, "d", -SPAN / 2, SPAN / 2, PANELS, lambda t: (WIDTH, DEPTH), CHORD, WEB, pattern="warren",
          verticals=True, z0=ZB, strut=CROSS)
lat.comment("sway frames: an X of 250 mm boxes across the truss at every second inner node")
for i in range(2, PANELS - 1, 2):
    lat.member(f"d_{i}bs", f"d_{i}tn", part=3)
    lat.member(f"d_{i}bn", f"d_{i}ts", part=3)
objs = [dict(lat.obj(), name="bridge")]
ZT = ZB + DEPTH
SLAB = ZT + 0.225
objs += [
    Comment("deck slab (0.3 m, 8.6 m wide) with parapets, abutments with bearings and back walls, approach "
            "embankments (other)"),
    box([0.0, 0.0, SLAB + 0.15], [SPAN + 3.0, 8.6, 0.3], reflectivity=0.35),
    box([0.0, -4.15, SLAB + 0.8], [SPAN + 3.0, 0.3, 1.0], reflectivity=0.4),
    box([0.0, 4.15, SLAB + 0.8], [SPAN + 3.0, 0.3, 1.0], reflectivity=0.4),
]
for s in (-1, 1):
    objs += [
        box([s * 25.2, 0.0, ZB - 0.425 - 1.7], [3.0, 9.0, 3.4], reflectivity=0.35),
        box([s * 26.9, 0.0, (0.3 + SLAB) / 2], [0.6, 9.0, SLAB - 0.3], reflectivity=0.35),
        box([s * 37.0, 0.0, (SLAB + 0.3 - 1.0) / 2], [20.0, 12.0, SLAB + 0.3 + 1.0], reflectivity=0.25),
    ]
    for y in (-WIDTH / 2, WIDTH / 2):
        objs.append(box([s * SPAN / 2, y, ZB - 0.325], [0.6, 0.6, 0.2], reflectivity=0.4))
objs += [
    Comment("river (a dark sheet) in the valley floor, boulders, traffic on the deck"),
    box([0.0, 0.0, T.h(0, 0) + 0.35], [7.0, 160.0, 0.1], reflectivity=0.05),
    crates(uniform(6, 14), [-12, -40, 0], [12, 40, 0], [uniform(0.4, 1.6), uniform(0.4, 1.4), uniform(0.3, 1.0)],
           rocks=True, reflectivity=0.3),
    vehicle([4.5, 1.8, 1.5], uniform(-22, 22), -1.8, uniform(-4, 4), z=SLAB + 0.3 + 0.75, on_ground=False),
    vehicle([10.0, 2.5, 3.2], uniform(-20, 20), 1.8, uniform(176, 184), z=SLAB + 0.3 + 1.6, on_ground=False),
    trees(uniform(6, 12), 24, 60, species="oak", s=(0.6, 1.1), keep_out=["bridge"], keep_out_margin=2.0),
    trees(uniform(4, 8), 30, 70, species="pine", s=(0.7, 1.1), keep_out=["bridge"], keep_out_margin=2.0),
]

g = Lattice(**{"class": "other", "reflectivity": 0.45, "joints": False,
               "profile": profile("round_tube", 0.048, 0.048, 0.004)})
g.comment("inspection gantry (other, ambiguous): a 15 m box truss 1.0 x 1.2 m across the bridge (100 mm "
          "box chords, 48 mm tube lacing), 2.6 m under the bottom chords on four 100 mm box hangers from "
          "trolleys on the chords' bottom flanges; its x drawn per cloud with the object's position")
GZ = ZB - 0.225 - 2.6 - 1.2
box_truss(g, "g", -7.5, 7.5, 10, lambda t: (1.0, 1.2), profile("hollow_box", 0.1, 0.1, 0.006),
          profile("round_tube", 0.048, 0.048, 0.004), pattern="warren", z0=GZ)
turn_nodes(g, "g_", [0.0, 0.0], 90.0)
for side, y in (("s", -WIDTH / 2), ("n", WIDTH / 2)):
    for x in (-0.5, 0.5):
        g.node(f"h{side}{x}a", [x, y, ZB - 0.245])
        g.node(f"h{side}{x}b", [x, y, GZ + 1.2])
        g.member(f"h{side}{x}a", f"h{side}{x}b", profile=profile("hollow_box", 0.1, 0.1, 0.006))
g.comment("walkway boards (0.8 m x 40 mm) on the bottom chords and the four trolleys: they ride with it")
g.node("wb_a", [0.0, -7.5, GZ + 0.07])
g.node("wb_b", [0.0, 7.5, GZ + 0.07])
g.member("wb_a", "wb_b", profile=profile("box", 0.8, 0.04))
for side, y in (("s", -WIDTH / 2), ("n", WIDTH / 2)):
    g.node(f"tr{side}a", [-0.7, y, ZB - 0.4])
    g.node(f"tr{side}b", [0.7, y, ZB - 0.4])
    g.member(f"tr{side}a", f"tr{side}b", profile=profile("box", 0.5, 0.3))
g.comment("handrails 1.1 m over the walkway, 42 mm")
for x in (-0.5, 0.5):
    g.node(f"r{x}a", [x, -7.5, GZ + 1.1])
    g.node(f"r{x}b", [x, 7.5, GZ + 1.1])
    g.member(f"r{x}a", f"r{x}b", profile=profile("round_tube", 0.042, 0.042, 0.003))
gantry = ambiguous(g.obj())
gantry["position"] = Flow([uniform(-12.0, 12.0), 0, 0])
objs.append(gantry)
header = [
    "Fresh validation family N3 - Warren deck-truss road bridge with an under-bridge inspection gantry.",
    "Stands for: a 48 m single-span deck-truss road bridge over a 10 m deep valley with a river: two",
    "Warren trusses with verticals under the slab (8 panels of 6 m, 6 m apart, 4.5 m deep), I 400 x",
    "450 chords, 250 mm box verticals and diagonals, I 250 x 400 cross girders at every node top and",
    "bottom, Warren plan bracing in both planes, X sway frames; a 0.3 m slab with parapets on the top",
    "chords, bearings, abutments, back walls and approach embankments (other); a car and a truck on",
    "the deck; the river, boulders, oaks and pines on the banks. An inspection gantry (a 15 m box",
    "truss, 100 mm chords, 48 mm lacing, hung 2.6 m under the bottom chords) at a station drawn per",
    "cloud (walkway boards and trolleys ride in it). Fixed bridge and terrain (slope + bumps,",
    "heights computed in the generator).",
    "Ambiguous (class other, ambiguous: true): the gantry - a small lattice joined to the bridge's",
    "bottom chords by hangers and running across it. Not ambiguous: slab, parapets, abutments,",
    "bearings, embankments, river, boulders, vehicles, trees.",
    "Sensor: on_structure on any bridge member (face_normal, 30 cm off): on the bottom chords and",
    "bottom bracing looking up into the truss and the slab's underside, on its side on a vertical,",
    "on the top chords right under the slab (a 0.3 m gap), 1.4-6 m above the banks or 12-16 m above",
    "the river.",
    "Exercises: a lattice under a continuous slab (the slab shadows the top chords), a second smaller",
    "lattice hanging under it, ground far below at mid-span.",
    *generator_line("gen_deck_truss_gantry.py"),
]
sensor = {"placement": "on_structure", "members": Flow({"objects": ["bridge"]}),
          "orientation": "face_normal", "mount_height": 0.3, "jitter": 0.03, "clearance": 0.08}
write_scene(path("deck_truss_gantry"), header, "fresh_deck_truss_gantry", T.spec(), objs, sensor)
print(f"{lat.count()} members, gantry {g.count()}, ground at x=24: {T.h(24, 0):.2f}, mid {T.h(0, 0):.2f}")
