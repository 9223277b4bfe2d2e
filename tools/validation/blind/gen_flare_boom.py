#!/usr/bin/python3
# Writes scenes/validation/blind/flare_boom.yaml: an offshore flare boom - a 60 m tapered square
# tubular lattice cantilevered up at 20 deg from a platform's top deck, its flare header, walkway
# and handrails along it, the flare tip; deck modules, crane, containers; the sea 27 m below.
# Rerun: /usr/bin/python3 tools/validation/blind/gen_flare_boom.py   (or tools/validation/make-all.sh)
import math

from blindgen import (Comment, Flow, Lattice, box, box_truss, generator_line, path, profile,
                      uniform, write_scene)

ROOT = [15.0, 0.0, 27.5]          # boom root pin on the deck edge (world)
PITCH, LENGTH, PANELS = 20.0, 60.0, 12
W0, W1 = 3.0, 1.2                 # section at the root and at the tip (square)
CHORD = profile("round_tube", 0.273, 0.273, 0.012)
WEB = profile("round_tube", 0.141, 0.141, 0.008)
STRUT = profile("round_tube", 0.114, 0.114, 0.006)
POSE = {"position": Flow(ROOT), "rotation_deg": Flow([0, -PITCH, 0])}
c, s = math.cos(math.radians(PITCH)), math.sin(math.radians(PITCH))


def world(u, v, w):
    """Boom frame (u along the boom, w up from its axis) to the world."""
    return [ROOT[0] + c * u - s * w, ROOT[1] + v, ROOT[2] + s * u + c * w]


def width(t):
    return W0 + (W1 - W0) * t


lat = Lattice(**{"class": "structure", "reflectivity": 0.5, "profile": WEB, "joints": False})
lat.comment("boom (its own frame: x along it, axis at z = 0): 273 mm chords, 141 mm X braces on "
            "all four faces, 114 mm frame struts, square 3.0 -> 1.2 m over 12 panels of 5 m")
box_truss(lat, "fb", 0.0, LENGTH, PANELS, lambda t: (width(t), width(t)), CHORD, WEB, pattern="x",
          z0=-W0 / 2, strut=STRUT, verticals=True)
objs = [dict(lat.obj(), name="boom", **POSE)]

att = Lattice(**{"class": "other", "reflectivity": 0.45, "joints": False,
                 "profile": profile("round_tube", 0.042, 0.042, 0.003)})
att.comment("in the boom frame, ambiguous (other): the 0.4 m flare header on 114 mm pipe "
            "supports, a 0.8 m walkway grating inside along the bottom, 42 mm handrails both sides")
for k in range(PANELS + 1):
    u = LENGTH * k / PANELS
    h = width(u / LENGTH) / 2
    att.node(f"h{k}", [u, 0.45, -h + 0.55])
    att.node(f"hs{k}", [u, 0.45, -h + 0.1])
    if k < PANELS:
        att.member(f"hs{k}", f"h{k}", profile=profile("round_tube", 0.114, 0.114, 0.006))
att.member("h0", f"h{PANELS}", profile=profile("round_tube", 0.4, 0.4, 0.01))
att.node("wk0", [0.0, -0.35, -W0 / 2 + 0.2])
att.node("wk1", [LENGTH - 1, -0.35, -W1 / 2 + 0.2])
att.member("wk0", "wk1", profile=profile("flat_bar", 0.8, 0.04))
for sd, y in (("l", -0.8), ("r", 0.1)):
    for k in range(0, 2 * PANELS + 1):
        u = min(LENGTH - 1, LENGTH * k / (2 * PANELS))
        zb = -W0 / 2 + 0.2 + (W0 - W1) / 2 * (u / (LENGTH - 1))   # on the straight walkway
        att.node(f"p{sd}{k}a", [u, y, zb])
        att.node(f"p{sd}{k}b", [u, y, zb + 1.1])
        att.member(f"p{sd}{k}a", f"p{sd}{k}b")
        if k:
            att.member(f"p{sd}{k - 1}b", f"p{sd}{k}b")
objs.append(dict(att.obj(), ambiguous=True, **POSE))
tip = world(LENGTH + 2.0, 0, 0)
objs += [
    Comment("flare tip and its heat shield at the boom's end (other)"),
    box(tip, [4.0, 1.2, 1.2], rotation_deg=[0, -PITCH - 70, 0], reflectivity=0.3),
    box(world(LENGTH - 0.5, 0, 0), [0.3, 3.0, 3.0], rotation_deg=[0, -PITCH, 0], reflectivity=0.5),
    Comment("the top deck (other) and its support columns, modules, containers, a pedestal crane"),
    box([0.0, 0.0, 26.75], [30.0, 26.0, 1.5], reflectivity=0.4),
]
for x in (-12.0, 12.0):
    for y in (-10.0, 10.0):
        objs.append(box([x, y, 13.0], [1.8, 1.8, 26.0], reflectivity=0.35))
objs += [
    box([-6.0, -4.0, 31.0], [12.0, 14.0, 7.0], reflectivity=0.5),
    box([-2.0, 9.5, 29.0], [9.0, 5.0, 3.0], reflectivity=0.5),
    box([9.0, -9.0, 30.5], [3.0, 3.0, 6.0], reflectivity=0.45),
    box([9.0, -9.0, 34.2], [2.0, 2.0, 1.5], reflectivity=0.45),
    box([9.0, -5.5, 36.0], [1.0, 14.0, 1.0], rotation_deg=[-25, 0, uniform(-60, 60)], reflectivity=0.45),
    {"type": "parallelepipeds", "class": "other", "count": uniform(2, 6),
     "size": Flow([6.06, 2.44, 2.59]), "position": Flow({"uniform": [[2, -10, 28.8], [12, 10, 28.8]]}),
     "rotation": "rpy", "rotation_deg": Flow([0, 0, Flow({"choice": [0, 90]})]), "no_overlap": True,
     "reflectivity": 0.5},
]
rail = Lattice(**{"class": "other", "reflectivity": 0.45, "joints": False,
                  "profile": profile("round_tube", 0.042, 0.042, 0.003)})
rail.comment("deck-edge handrail (other, ambiguous: tube posts and rails) along the east edge, "
             "broken where the boom root sits")
for k, y in enumerate([-13 + 1.5 * j for j in range(18)]):
    if abs(y) < 2.2:
        continue
    rail.node(f"r{k}a", [14.9, y, 27.5])
    rail.node(f"r{k}b", [14.9, y, 28.6])
    rail.member(f"r{k}a", f"r{k}b")
    if f"r{k - 1}b" in rail.nodes:
        rail.member(f"r{k - 1}b", f"r{k}b")
objs.append(dict(rail.obj(), ambiguous=True))
objs.append(Comment("boom root pins and brackets (other)"))
for y in (-W0 / 2, W0 / 2):
    objs.append(box([ROOT[0] - 0.3, y, ROOT[2] - W0 / 2 - 0.2], [1.0, 0.6, 1.0], reflectivity=0.4))
header = [
    "Blind validation family B4 - offshore flare boom over the sea.",
    f"Stands for: a {LENGTH:.0f} m flare boom cantilevered at {PITCH:.0f} deg from the east edge of a",
    "platform's top deck 27 m above the sea: a square four-chord tubular lattice tapering 3.0 ->",
    "1.2 m over 12 panels of 5 m (273 mm chords, 141 mm X braces on all four faces, 114 mm frame",
    "struts), with its flare header, walkway and handrails inside along the bottom and the flare",
    "tip at the end; the deck (a 30 x 26 m block) with its legs, a process module, a store, a",
    "pedestal crane (its boom turned per cloud), 2-6 containers placed per cloud, deck handrails.",
    "The sea is the ground (reflectivity 0.03, 27-48 m below the boom).",
    "Ambiguous (class other, ambiguous: true): the 0.4 m flare header on 114 mm supports running",
    "inside the boom the whole length, the walkway grating and its 42 mm handrail posts and rails",
    "(tubes inside the lattice, as slender as its bracing), the deck-edge handrail. Not ambiguous:",
    "deck, modules, containers, crane, tip.",
    "Sensor: on_structure on any boom member (face_normal, 30 cm off): high up, the sea far below",
    "and barely returning, the deck behind.",
    "Exercises: a lattice in the sky with almost no ground; an inclined, tapering frame; a pipe",
    "and walkway threaded through it; a large deck block at one end.",
    *generator_line("gen_flare_boom.py"),
]
ground = {"type": "plane", "size": Flow([300, 300]), "reflectivity": 0.03}
sensor = {"placement": "on_structure", "members": Flow({"objects": ["boom"]}),
          "orientation": "face_normal", "mount_height": 0.3, "jitter": 0.02, "clearance": 0.05}
write_scene(path("flare_boom"), header, "blind_flare_boom", ground, objs, sensor)
print(f"{lat.count()} members, {att.count()} attachments, tip at {[round(v, 1) for v in tip]}")
