#!/usr/bin/python3
# Writes scenes/validation/frame_heavy.yaml: a heavy industrial frame (0.3-0.4 m columns and beams),
# sensor on its side on a column.
# Rerun: /usr/bin/python3 tools/validation/gen_frame_heavy.py   (or tools/validation/make-all.sh)
import math

from scenegen import Comment, Flow, Lattice, box, profile, repo_path, uniform, write_scene

XS = [-9.0, -3.0, 3.0, 9.0]      # 3 bays of 6 m along x
YS = [-5.0, 0.0, 5.0]            # 2 bays of 5 m along y
LEVELS = [4.5, 9.0]
COL_I = profile("i_beam", 0.3, 0.36, 0.022)
COL_BOX = profile("hollow_box", 0.35, 0.35, 0.016)
COL = 0.36                       # column envelope, for the beam lengths

lat = Lattice(**{"class": "structure", "reflectivity": 0.45, "joints": False})
lat.comment("columns: HE-like I-beams 300 x 360 mm (flanges 22 mm) inside, 350 mm hollow boxes on the corners")
for i, x in enumerate(XS):
    for j, y in enumerate(YS):
        lat.node(f"c{i}{j}0", [x, y, 0])
        lat.node(f"c{i}{j}1", [x, y, LEVELS[-1] + 0.2])
        corner = i in (0, len(XS) - 1) and j in (0, len(YS) - 1)
        lat.member(f"c{i}{j}0", f"c{i}{j}1", profile=COL_BOX if corner else COL_I,
                   roll_deg=0 if corner else (90 if j == 1 else 0))

sec = lambda: uniform(0.3, 0.4)  # noqa: E731
objects = [
    lat.obj(),
    Comment("beams (structure, solid boxes: sections drawn 0.3-0.4 m per cloud) - written as boxes,"),
    Comment("not lattice members, so the sensor's on_structure stance is always on a column"),
]
for z in LEVELS:
    for j, y in enumerate(YS):
        for a, b in zip(XS, XS[1:]):
            objects.append(box([0.5 * (a + b), y, z], Flow([b - a - COL, sec(), sec()]), cls="structure", reflectivity=0.45))
    for i, x in enumerate(XS):
        for a, b in zip(YS, YS[1:]):
            objects.append(box([x, 0.5 * (a + b), z], Flow([sec(), b - a - COL, sec()]), cls="structure", reflectivity=0.45))
objects.append(Comment("vertical X bracing (structure, 0.3 m boxes) in the two end bays of the long sides"))
for y in (YS[0], YS[-1]):
    for a, b in ((XS[0], XS[1]), (XS[2], XS[3])):
        for (x0, z0, x1, z1) in ((a, 0.3, b, LEVELS[0]), (b, 0.3, a, LEVELS[0])):
            dx, dz = x1 - x0, z1 - z0
            length = math.hypot(dx, dz) - 0.45
            pitch = -math.degrees(math.atan2(dz, dx))
            objects.append(box([0.5 * (x0 + x1), y, 0.5 * (z0 + z1)], Flow([length, 0.3, 0.3]),
                               cls="structure", rotation_deg=[0, round(pitch, 3), 0], reflectivity=0.45))
objects += [
    Comment("mezzanine floor slab in one bay and a pipe run on the upper beams (other)"),
    box([-6.0, -2.5, LEVELS[0] + 0.35], [5.6, 4.6, 0.25], reflectivity=0.35),
    # pipes bearing on the beams are slender members on the frame: ambiguous
    # (segmenter/README.md, "Ambiguous cases"), scored apart
    {"type": "box", "class": "other", "ambiguous": True, "size": Flow([17.5, uniform(0.2, 0.4), uniform(0.2, 0.4)]),
     "position": Flow([0, uniform(-1.5, 1.5), LEVELS[1] + 0.45]), "reflectivity": 0.5},
    {"type": "box", "class": "other", "ambiguous": True, "size": Flow([17.5, uniform(0.1, 0.3), uniform(0.1, 0.3)]),
     "position": Flow([0, uniform(1.8, 3.0), LEVELS[1] + 0.35]), "reflectivity": 0.5},
    Comment("column base plinths (other)"),
]
for x in XS:
    for y in YS:
        objects.append(box([x, y, 0.1], [0.8, 0.8, 0.4], reflectivity=0.35))
objects += [
    Comment("machinery, tanks, a forklift and pallets inside and around the frame"),
    {"type": "parallelepipeds", "class": "other", "count": uniform(2, 6),
     "size": Flow([uniform(1.0, 3.5), uniform(0.8, 2.5), uniform(0.8, 3.0)]),
     "position": Flow({"uniform": [[-8, -4, 0.6], [8, 4, 1.2]]}), "rotation": "rpy",
     "rotation_deg": Flow([0, 0, Flow({"choice": [0, 90]})]), "no_overlap": True, "sensor_clearance": 0.6,
     "reflectivity": 0.5},
    {"type": "parallelepipeds", "count": uniform(5, 15),
     "size": Flow([uniform(0.8, 1.2), uniform(0.8, 1.2), uniform(0.15, 1.2)]),
     "position": Flow({"uniform": [[-20, -15, 0.1], [20, 15, 0.5]]}), "rotation": "rpy",
     "rotation_deg": Flow([0, 0, uniform(0, 360)]), "no_overlap": True, "sensor_clearance": 0.5},
    {"type": "trees", "species": Flow({"choice": ["oak", "pine"]}), "count": uniform(2, 8),
     "distance": uniform(14, 35)},
]
header = [
    "Validation family 12 - heavy-member industrial frame, sensor on its side on a column.",
    "Stands for: a two-storey steel process / pipe-rack frame, 3 x 2 bays (6 m x 5 m), 9.2 m high:",
    "columns 300x360 mm I-beams (350 mm hollow boxes at the corners), beams at 4.5 m and 9 m",
    "with sections drawn 0.3-0.4 m per cloud, 0.3 m X bracing in the end bays; a mezzanine slab,",
    "pipe runs (other), plinths, machinery and pallets. Flat concrete ground.",
    "The beams and braces are `box` objects of class structure (not lattice members), so the",
    "sensor's on_structure stance always lands on a column: a robot clamped to a vertical member,",
    "the sensor's z axis horizontal (the scan fan vertical), 35 cm off the face.",
    "Exercises: members as big as the clutter (0.3-0.4 m sections vs 0.8-3.5 m machines) - a",
    "slenderness or size test must not reject them; broad flat member faces close to the sensor",
    "that look like walls; a vertical scan plane.",
    "Generated by tools/validation/gen_frame_heavy.py (rerun: /usr/bin/python3 tools/validation/gen_frame_heavy.py).",
]
ground = {"type": "plane", "size": Flow([100, 100]), "reflectivity": 0.25}
sensor = {"placement": "on_structure", "mount_height": 0.35, "jitter": 0.05, "end_margin": 0.1,
          "clearance": 0.1}
write_scene(repo_path("scenes", "validation", "frame_heavy.yaml"), header, "val_frame_heavy",
            ground, objects, sensor)
print(f"{lat.count()} members, {len(objects)} objects")
