#!/usr/bin/python3
# Writes scenes/validation/final/bridge_k_truss.yaml: a 40 m K-truss through road bridge over a
# wooded valley, on concrete abutments, with cars and lorries on its deck; sensor on the top
# chords, the verticals and the overhead bracing.
# Rerun: /usr/bin/python3 tools/validation/final/gen_bridge_k_truss.py   (or tools/validation/make-all.sh)
from finalgen import (Comment, Flow, Lattice, ambiguous, box, profile, repo_path, rod_box, uniform,
                      write_scene)

PANELS, PANEL = 8, 5.0
X0 = -PANELS * PANEL / 2
YT = 3.75                        # trusses at y = +-3.75 m
ZB, ZT = 1.0, 7.0                # chord axes
ZM = (ZB + ZT) / 2               # the K's apex on every inner vertical
ZP = 5.5                         # end portal strut
CHORD = profile("hollow_box", 0.4, 0.4, 0.016)
VERT = profile("i_beam", 0.3, 0.3, 0.014)
DIAG = profile("hollow_box", 0.25, 0.25, 0.01)
STRUT = profile("hollow_box", 0.2, 0.2, 0.008)
LAT = profile("l_angle", 0.12, 0.12, 0.01)
FLOOR = profile("i_beam", 0.3, 0.4, 0.016)
STRINGER = profile("i_beam", 0.15, 0.3, 0.01)

lat = Lattice(**{"class": "structure", "reflectivity": 0.4, "profile": DIAG, "joints": False})
for side, y in (("s", -YT), ("n", YT)):
    for i in range(PANELS + 1):
        x = X0 + i * PANEL
        lat.node(f"b{side}{i}", [x, y, ZB])
        lat.node(f"t{side}{i}", [x, y, ZT])
        if 0 < i < PANELS:
            lat.node(f"m{side}{i}", [x, y, ZM])
        else:
            lat.node(f"p{side}{i}", [x, y, ZP])
for side in "sn":
    lat.comment(f"truss {side}: 400 mm box chords, I 300 verticals split at mid-height, K diagonals")
    for i in range(PANELS):
        lat.member(f"t{side}{i}", f"t{side}{i + 1}", profile=CHORD, part=8)
        lat.member(f"b{side}{i}", f"b{side}{i + 1}", profile=CHORD, part=9)
    for i in range(PANELS + 1):
        if 0 < i < PANELS:
            lat.member(f"b{side}{i}", f"m{side}{i}", profile=VERT, part=1)
            lat.member(f"m{side}{i}", f"t{side}{i}", profile=VERT, part=1)
        else:
            lat.member(f"b{side}{i}", f"p{side}{i}", profile=CHORD, part=1)
            lat.member(f"p{side}{i}", f"t{side}{i}", profile=CHORD, part=1)
    for i in range(PANELS):
        # the K's arms open towards the nearer support: apex on the panel's inner vertical
        apex, ends = (i + 1, i) if i < PANELS // 2 else (i, i + 1)
        lat.member(f"m{side}{apex}", f"t{side}{ends}", part=3)
        lat.member(f"m{side}{apex}", f"b{side}{ends}", part=3)
lat.comment("overhead: a strut at every top node, L 120 X bracing in the top plane, end portals")
for i in range(PANELS + 1):
    lat.member(f"ts{i}", f"tn{i}", profile=STRUT, part=2)
for i in range(PANELS):
    lat.member(f"ts{i}", f"tn{i + 1}", profile=LAT, part=3)
    lat.member(f"tn{i}", f"ts{i + 1}", profile=LAT, part=3)
for i in (0, PANELS):
    lat.member(f"ps{i}", f"pn{i}", profile=STRUT, part=2)
    lat.member(f"ps{i}", f"tn{i}", profile=LAT, part=3)
    lat.member(f"pn{i}", f"ts{i}", profile=LAT, part=3)
lat.comment("deck frame: I 300x400 floor beams at every bottom node, four I 150x300 stringers on them")
for i in range(PANELS + 1):
    lat.member(f"bs{i}", f"bn{i}", profile=FLOOR, part=10)
zs = ZB + 0.2 + 0.15
for k, y in enumerate((-2.7, -0.9, 0.9, 2.7)):
    for i in range(PANELS + 1):
        lat.node(f"s{k}_{i}", [X0 + i * PANEL, y, zs])
    for i in range(PANELS):
        lat.member(f"s{k}_{i}", f"s{k}_{i + 1}", profile=STRINGER, part=10)

deck_top = zs + 0.15 + 0.25
objs = [dict(lat.obj(), name="bridge")]
objs += [
    Comment("concrete deck slab (other) on the stringers, and the approach embankment slabs"),
    box([0.0, 0.0, deck_top - 0.125], [PANELS * PANEL + 0.4, 7.0, 0.25], reflectivity=0.35),
    box([X0 - 6.5, 0.0, deck_top - 1.5], [10.0, 9.0, 3.0], reflectivity=0.3),
    box([-X0 + 6.5, 0.0, deck_top - 1.5], [10.0, 9.0, 3.0], reflectivity=0.3),
    Comment("abutments and wing walls (other) under the chord ends, bearings (other) on them"),
    box([X0 - 0.6, 0.0, -2.2], [2.6, 9.4, 5.0], reflectivity=0.3),
    box([-X0 + 0.6, 0.0, -2.2], [2.6, 9.4, 5.0], reflectivity=0.3),
]
for x in (X0, -X0):
    for y in (-YT, YT):
        objs.append(box([x, y, 0.55], [0.7, 0.7, 0.5], reflectivity=0.5))
objs.append(Comment("guard rails (other): level 0.35 x 0.1 m W-beams on posts inside each truss - "
                    "slender, parallel to the bottom chords: ambiguous"))
for y in (-3.25, 3.25):
    objs.append(ambiguous(box([0.0, y, deck_top + 0.55], [PANELS * PANEL, 0.1, 0.35], reflectivity=0.6)))
    for i in range(PANELS * 2 + 1):
        objs.append(ambiguous(box([X0 + i * PANEL / 2, y + (0.08 if y > 0 else -0.08), deck_top + 0.35],
                                  [0.1, 0.1, 0.7], reflectivity=0.5)))
objs += [
    Comment("traffic (parallelepiped): cars in one lane, lorries and vans in the other, per cloud"),
    {"type": "parallelepipeds", "count": uniform(0, 4),
     "size": Flow([uniform(3.8, 4.9), uniform(1.7, 1.9), 1.5]),
     "position": Flow({"uniform": [[X0 + 3, -1.9, deck_top + 0.76], [-X0 - 3, -1.5, deck_top + 0.76]]}),
     "no_overlap": True, "sensor_clearance": 0.6},
    {"type": "parallelepipeds", "count": uniform(0, 2),
     "size": Flow([uniform(6.0, 12.0), 2.5, uniform(2.6, 3.6)]),
     "position": Flow({"uniform": [[X0 + 7, 1.6, deck_top + 1.85], [-X0 - 7, 1.8, deck_top + 1.85]]}),
     "no_overlap": True, "sensor_clearance": 0.6},
    Comment("oaks on both banks beside the end panels (crowns within 1 m of the trusses) and in "
            "the valley either side of the deck"),
]
for cx in (X0, -X0):
    for cy in (-8.5, 8.5):
        objs.append({"type": "trees", "species": "oak", "count": uniform(0, 2), "centre": Flow([cx, cy, 0]),
                     "distance": uniform(0.5, 2.5),
                     "scale": Flow([uniform(0.8, 1.2), uniform(0.8, 1.2), uniform(0.8, 1.1)])})
for y0, y1 in ((-16, -7.5), (7.5, 16)):
    objs.append({"type": "trees", "species": "oak", "count": uniform(1, 4),
                 "position": Flow({"uniform": [[-14, y0, 0], [14, y1, 0]]}),
                 "scale": Flow([uniform(0.8, 1.2), uniform(0.8, 1.2), uniform(0.7, 1.0)])})
objs += [
    {"type": "trees", "species": "pine", "count": uniform(3, 8), "distance": uniform(24, 40),
     "scale": Flow([uniform(0.8, 1.2), uniform(0.8, 1.2), uniform(0.8, 1.3)])},
]

header = [
    "Final validation family F4 - K-truss through road bridge over a wooded valley, with traffic.",
    "Stands for: a 40 m single-span steel through-truss road bridge: two K trusses 6 m deep and",
    "7.5 m apart, 8 panels of 5 m (K diagonals meeting at mid-height of every inner vertical,",
    "opening towards the supports), 400 mm box chords and end posts, I 300 verticals, 250 mm box",
    "diagonals; overhead struts, L 120 X bracing and end portals; I 300x400 floor beams and four",
    "I 150x300 stringers under a concrete slab (other). Abutments, bearings, approach embankments,",
    "guard rails on posts (other); 0-4 cars and 0-2 lorries on the deck; oaks on the banks within",
    "1 m of the trusses and in the valley (9 m deep, rolling), pines further out.",
    "Class other: the bearings (small blocks between chord and abutment), the deck slab touching",
    "the stringers; marked ambiguous (scored apart): the guard rails (0.35 x 0.1 m level beams)",
    "and their 0.1 m posts.",
    "Sensor: on_structure on the top chords, the verticals and the overhead struts (roles",
    "top_chord, vertical, strut), face_normal, 25 cm off the face: 6 m over the deck, 15 m over",
    "the valley floor.",
    "Exercises: heavy members (0.25-0.4 m) beside vehicles of the same height as the lower panels;",
    "two storeys of non-structure (deck, valley) under the lattice; a K pattern (two braces meeting",
    "mid-member); foliage against the end posts.",
    "Generated by tools/validation/final/gen_bridge_k_truss.py (rerun: /usr/bin/python3 "
    "tools/validation/final/gen_bridge_k_truss.py).",
]
ground = {"type": "terrain", "size": Flow([100, 100]), "cells": Flow([160, 160]), "amplitude": 0.6,
          "wavelength": 25, "octaves": 3, "seed": 44,
          "bumps": Flow([{"at": [0, 0], "height": -9.0, "radius": 7.0}]), "reflectivity": 0.22}
sensor = {"placement": "on_structure",
          "members": Flow({"objects": ["bridge"], "roles": ["top_chord", "vertical", "strut"]}),
          "orientation": "face_normal", "mount_height": 0.25, "jitter": 0.03, "clearance": 0.05}
write_scene(repo_path("scenes", "validation", "final", "bridge_k_truss.yaml"), header,
            "final_bridge_k_truss", ground, objs, sensor)
print(f"{lat.count()} members")
