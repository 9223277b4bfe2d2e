#!/usr/bin/python3
# Writes scenes/validation/final/boom_inclined.yaml: a crawler crane's 30 m tubular lattice boom
# lying inclined from its foot pin on the crane down to timber cribbing on a sloping gravel pad
# (or just lifted off it, per cloud), a spare boom insert on dunnage beside it; sensor on the boom.
# Rerun: /usr/bin/python3 tools/validation/final/gen_boom_inclined.py   (or tools/validation/make-all.sh)
import math

from finalgen import (Comment, Flow, Lattice, ambiguous, box, box_truss, choice, profile, repo_path, rod_box,
                      uniform, write_scene)

SLOPE = -0.05                    # the pad falls 5 % along +x (towards the boom tip)
L, PANELS = 30.0, 20             # boom length (foot pin -> tip) and 1.5 m lacing panels
FOOT_Z = 2.4                     # foot pin height above the pad (on the crane's upperworks)
CRIB_H = 0.6                     # cribbing stack under the tip
CHORD = profile("round_tube", 0.14, 0.14, 0.01)
LACE = profile("round_tube", 0.05, 0.05, 0.004)


def ground(x, y=0.0):
    """Height of the pad (a plain sloped terrain, no octaves): exact on its planar mesh."""
    return SLOPE * x


def section(t):
    """(width, depth) of the boom at t along it: tapered butt (5 m) and tip (4 m) sections."""
    x = L * t
    if x < 5.0:
        f = x / 5.0
        return 1.4 + 0.4 * f, 0.7 + 0.9 * f
    if x > L - 4.0:
        f = (L - x) / 4.0
        return 1.0 + 0.8 * f, 0.9 + 0.7 * f
    return 1.8, 1.6


DMAX = 1.6
boom = Lattice(**{"class": "structure", "reflectivity": 0.45, "profile": LACE, "joints": False})
boom.comment("four 140 mm tube chords, 50 mm tube Warren lacing on all four faces, a frame "
             "ring (struts and verticals) at every 1.5 m station; axis along x at z = 0")
box_truss(boom, "m", 0.0, L, PANELS, section, CHORD, LACE, "warren", z0=-DMAX / 2, verticals=True)
# pitch that puts the tip's bottom chords on the cribbing: z_tip = FOOT_Z - L sin(p)
tip_d = section(1.0)[1]
rest = math.degrees(math.asin((FOOT_Z + ground(0) - (ground(L) + CRIB_H + tip_d / 2)) / L))
lift = math.degrees(math.asin(2.0 / L))  # up to 2 m lifted off the cribbing
boom_obj = boom.obj()
boom_obj.update({"name": "boom", "position": Flow([0.0, 0.0, FOOT_Z]),
                 "rotation_deg": Flow([0, uniform(round(rest - lift, 3), round(rest, 3)), 0])})

insert = Lattice(**{"class": "structure", "reflectivity": 0.45, "profile": LACE, "joints": False})
insert.comment("a spare 9 m boom insert (same section) waiting on dunnage, pitched with the pad")
box_truss(insert, "i", -4.5, 4.5, 6, lambda t: (1.8, 1.6), CHORD, LACE, "warren", z0=0.0,
          verticals=True)
ins_obj = insert.obj()
ins_obj.update({"name": "insert", "on_ground": True, "position": Flow([14.0, 5.5, 0.15]),
                "rotation_deg": Flow([0, round(math.degrees(math.atan(-SLOPE)), 3), 0])})

objs = [boom_obj, ins_obj]
objs.append(Comment("the crawler crane (other): crawler tracks, carbody, upperworks, counterweight, "
                    "cab, the foot-pin lugs the boom is hinged on"))
objs += [
    dict(box([-3.0, -2.6, 0.0], [8.0, 1.1, 1.2], reflectivity=0.3), on_ground=True),
    dict(box([-3.0, 2.6, 0.0], [8.0, 1.1, 1.2], reflectivity=0.3), on_ground=True),
    box([-3.0, 0.0, 1.5], [4.0, 4.2, 1.0], reflectivity=0.35),
    box([-3.6, 0.0, 2.9], [6.4, 3.6, 1.8], reflectivity=0.5),
    box([-7.6, 0.0, 2.9], [1.6, 4.4, 2.4], reflectivity=0.3),
    box([-1.4, 2.3, 3.0], [1.6, 1.0, 2.0], reflectivity=0.6),
    box([-0.3, -0.85, 2.4], [0.6, 0.12, 0.7], reflectivity=0.4),
    box([-0.3, 0.85, 2.4], [0.6, 0.12, 0.7], reflectivity=0.4),
    Comment("the gantry (A-frame) on the upperworks and its boom-hoist ropes (other, 40 mm, slender)"),
    ambiguous(rod_box([-5.5, -1.4, 3.8], [-3.0, -1.2, 8.0], 0.16, reflectivity=0.4)),
    ambiguous(rod_box([-5.5, 1.4, 3.8], [-3.0, 1.2, 8.0], 0.16, reflectivity=0.4)),
    ambiguous(rod_box([-1.5, -1.4, 3.8], [-3.0, -1.2, 8.0], 0.16, reflectivity=0.4)),
    ambiguous(rod_box([-1.5, 1.4, 3.8], [-3.0, 1.2, 8.0], 0.16, reflectivity=0.4)),
    ambiguous(rod_box([-3.0, -0.4, 8.0], [-7.8, -0.4, 4.2], 0.04, reflectivity=0.3)),
    ambiguous(rod_box([-3.0, 0.4, 8.0], [-7.8, 0.4, 4.2], 0.04, reflectivity=0.3)),
]
objs.append(Comment("timber cribbing under the tip (other): three crossed layers of 0.2 m baulks"))
for layer in range(3):
    for k in (-1, 0, 1):
        if layer % 2 == 0:
            o = box([L - 1.2 + 0.5 * k, 0.0, 0.2 * layer], [0.2, 2.6, 0.2], reflectivity=0.35)
        else:
            o = box([L - 1.2, 0.9 * k, 0.2 * layer], [2.0, 0.2, 0.2], reflectivity=0.35)
        objs.append(ambiguous(dict(o, on_ground=True)))
objs.append(Comment("dunnage under the insert (other, 0.15 m timbers as slender as the lacing)"))
for x in (10.5, 14.0, 17.5):
    objs.append(ambiguous(dict(box([x, 5.5, 0.0], [0.15, 2.6, 0.15], reflectivity=0.35), on_ground=True)))
objs += [
    Comment("hook block on the pad by the tip, wire-rope drums, rigging boxes (other)"),
    dict(box(Flow([uniform(L - 1, L + 2), uniform(-3.5, -2.2), 0.0]), [0.9, 0.6, 1.5],
             reflectivity=0.5), on_ground=True),
    {"type": "parallelepipeds", "class": "other", "count": uniform(3, 7),
     "size": Flow([uniform(0.8, 2.0), uniform(0.6, 1.2), uniform(0.5, 1.4)]),
     "position": Flow({"uniform": [[2, -7.5, 0], [26, -3.5, 0]]}), "on_ground": True,
     "rotation": "rpy", "rotation_deg": Flow([0, 0, uniform(0, 360)]), "no_overlap": True,
     "sensor_clearance": 0.5},
    Comment("a low-loader trailer and a pickup (parallelepiped)"),
    {"type": "parallelepipeds", "count": 1, "size": Flow([12.0, 2.5, 1.1]),
     "position": Flow({"uniform": [[6, -12, 0], [14, -10, 0]]}), "on_ground": True,
     "rotation": "rpy", "rotation_deg": Flow([0, 0, uniform(-8, 8)]), "sensor_clearance": 0.5},
    {"type": "parallelepipeds", "count": 1, "size": Flow([5.3, 1.9, 1.8]),
     "position": Flow({"uniform": [[-14, -8, 0], [-9, 8, 0]]}), "on_ground": True,
     "rotation": "rpy", "rotation_deg": Flow([0, 0, uniform(0, 360)]), "sensor_clearance": 0.5},
    Comment("riggers (other, 0.5 x 0.3 x 1.8 m) near the boom"),
    {"type": "parallelepipeds", "class": "other", "count": uniform(0, 3),
     "size": Flow([0.5, 0.3, 1.8]), "position": Flow({"uniform": [[2, -4, 0], [28, 4, 0]]}),
     "on_ground": True, "rotation": "rpy", "rotation_deg": Flow([0, 0, uniform(0, 360)]),
     "no_overlap": True, "sensor_clearance": 0.5},
    {"type": "trees", "species": choice("oak", "pine"), "count": uniform(3, 8),
     "distance": uniform(14, 30), "centre": Flow([12, 0, 0]),
     "scale": Flow([uniform(0.7, 1.2), uniform(0.7, 1.2), uniform(0.7, 1.4)])},
]

header = [
    "Final validation family F2 - crawler-crane lattice boom lying inclined on a sloping pad.",
    "Stands for: a 30 m tubular lattice boom of a crawler crane during assembly / lay-down: 1.8 x",
    "1.6 m section (butt 1.4 x 0.7 m at the foot pin, tip 1.0 x 0.9 m), 140 mm tube chords, 50 mm",
    "tube Warren lacing, frame rings every 1.5 m; hinged 2.4 m up on the crane and falling to",
    f"timber cribbing on a 5 % slope ({rest:.1f} deg), or lifted up to 2 m off it (pitch drawn per",
    "cloud). A spare 9 m insert lies on dunnage beside it. The crane's tracks, body, counterweight,",
    "cab and A-frame, a low-loader, a pickup, rigging boxes, riggers and trees around.",
    "Class other; marked ambiguous (scored apart): the A-frame bars (0.16 m) and boom-hoist ropes",
    "(40 mm), the cribbing baulks and the dunnage (0.15-0.2 m timbers, as slender as the chords,",
    "touching the lattice).",
    "Sensor: on_structure on the boom (any member, face_normal, 25 cm off the face): mostly on its",
    "side on a chord or a lacing tube, 0.4-3 m above the ground.",
    "Exercises: a long lattice whose height above the ground goes from 0 (resting) to 3 m along",
    "it - a height-above-ground rule or a ground fit with a generous distance swallows its tip;",
    "a sloping ground; the structure in contact with timbers and with a bulky machine at its foot.",
    "Generated by tools/validation/final/gen_boom_inclined.py (rerun: /usr/bin/python3 "
    "tools/validation/final/gen_boom_inclined.py).",
]
ground_spec = {"type": "terrain", "size": Flow([90, 90]), "cells": Flow([150, 150]),
               "slope": Flow([SLOPE, 0.0]), "amplitude": 0.0, "octaves": 0,
               "bumps": Flow([{"at": [-20, 18], "height": 1.5, "radius": 4},
                              {"at": [30, -22], "height": 2.0, "radius": 5}]),
               "reflectivity": 0.24}
sensor = {"placement": "on_structure", "members": Flow({"objects": ["boom"]}),
          "orientation": "face_normal", "mount_height": 0.25, "jitter": 0.03, "clearance": 0.05}
write_scene(repo_path("scenes", "validation", "final", "boom_inclined.yaml"), header,
            "final_boom_inclined", ground_spec, objs, sensor)
print(f"{boom.count() + insert.count()} members, rest pitch {rest:.2f} deg")
