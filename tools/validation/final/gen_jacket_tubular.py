#!/usr/bin/python3
# Writes scenes/validation/final/jacket_tubular.yaml: an offshore-jacket-like four-legged tubular
# frame (battered 400 mm legs, X-braced faces, plan-braced levels) standing on load-out skids in
# a fabrication yard, with conductors, risers and a boat landing (other); sensor on a brace.
# Rerun: /usr/bin/python3 tools/validation/final/gen_jacket_tubular.py   (or tools/validation/make-all.sh)
from finalgen import (Comment, Flow, Lattice, ambiguous, box, choice, profile, repo_path, rod_box,
                      square_column, uniform, write_scene)

W0, W1, HEIGHT, BAYS, ZS = 14.0, 9.0, 24.0, 4, 1.2   # base / top width, height, bays, skid top
LEG = profile("round_tube", 0.4, 0.4, 0.02, 20)
BRACE = profile("round_tube", 0.25, 0.25, 0.012, 16)
HORIZ = profile("round_tube", 0.22, 0.22, 0.01, 16)
PLAN = profile("round_tube", 0.18, 0.18, 0.008, 16)

lat = Lattice(**{"class": "structure", "reflectivity": 0.5, "profile": BRACE, "joints": False})
lat.comment("legs 400 mm tubes battered 14 -> 9 m, X braces 250 mm, level horizontals 220 mm")
name = square_column(lat, "j", (0.0, 0.0), ZS, ZS + HEIGHT, W0, W1, BAYS, "x", LEG, BRACE, HORIZ,
                     heel_out=False)
lat.comment("mudline frame and plan X bracing (180 mm) at every level")
for k in range(4):
    lat.member(name(0, k), name(0, (k + 1) % 4), profile=HORIZ, part=2)
for i in range(BAYS + 1):
    lat.member(name(i, 0), name(i, 2), profile=PLAN, part=2)
    lat.member(name(i, 1), name(i, 3), profile=PLAN, part=2)
objs = [dict(lat.obj(), name="jacket")]

att = Lattice(**{"class": "other", "reflectivity": 0.5, "joints": False,
                 "profile": profile("round_tube", 0.3, 0.3, 0.012, 16)})
att.comment("six 300 mm well conductors through the plan bracing, 2 m above the top")
for a, x in enumerate((-1.2, 0.0, 1.2)):
    for b, y in enumerate((-0.6, 0.6)):
        att.node(f"w{a}{b}l", [x, y, ZS + 0.3])
        att.node(f"w{a}{b}h", [x, y, ZS + HEIGHT + 2.0])
        att.member(f"w{a}{b}l", f"w{a}{b}h")
att.comment("two 250 / 200 mm risers and a J-tube along leg a, 0.6-0.9 m inboard of it, on its batter")
la, lb = lat.nodes[name(0, 0)], lat.nodes[name(BAYS, 0)]
for k, (off, d) in enumerate(((0.6, 0.25), (0.9, 0.2), (1.2, 0.16))):
    # inboard of leg a (+x +y corner): towards -x by `off`, towards -y by `off` or 0.3 `off`
    oy = off * (0.3 if k % 2 else 1.0)
    att.node(f"r{k}a", [la[0] - off, la[1] - oy, la[2] + 0.5])
    att.node(f"r{k}b", [lb[0] - off, lb[1] - oy, lb[2] + 1.0])
    att.member(f"r{k}a", f"r{k}b", profile=profile("round_tube", d, d, 0.01, 16))
att.comment("boat landing on face c-d (y-): two 300 mm verticals and 200 mm bumper rails, 1.5 m out")
ya = -W0 / 2 - 1.5
for k, x in enumerate((-1.8, 1.8)):
    att.node(f"bl{k}l", [x, ya, ZS + 0.5])
    att.node(f"bl{k}h", [x, ya, ZS + 9.0])
    att.member(f"bl{k}l", f"bl{k}h")
for z in (ZS + 2.0, ZS + 5.0, ZS + 8.0):
    att.node(f"bz{z:.0f}a", [-1.8, ya, z])
    att.node(f"bz{z:.0f}b", [1.8, ya, z])
    att.member(f"bz{z:.0f}a", f"bz{z:.0f}b", profile=profile("round_tube", 0.2, 0.2, 0.01, 16))
objs.append(ambiguous(att.obj()))

objs += [
    Comment("load-out skid beams (other, 1.2 m box girders) under each leg row, mudmats at the feet"),
    box([0.0, -W0 / 2, ZS / 2], [30.0, 1.2, ZS], reflectivity=0.4),
    box([0.0, W0 / 2, ZS / 2], [30.0, 1.2, ZS], reflectivity=0.4),
]
for sx in (-1, 1):
    for sy in (-1, 1):
        objs.append(box([sx * W0 / 2, sy * W0 / 2, ZS + 0.15], [2.6, 2.6, 0.3],
                        reflectivity=0.45))
objs += [
    Comment("the yard: a crawler crane's body, containers, pipe spools, man-lifts (other), per cloud"),
    box([-22.0, 0.0, 2.5], [8.0, 6.0, 5.0], reflectivity=0.5),
    {"type": "parallelepipeds", "count": uniform(2, 6), "size": Flow([choice(6.06, 12.19), 2.44, 2.59]),
     "position": Flow({"uniform": [[-18, 12, 0], [18, 22, 0]]}), "on_ground": True,
     "rotation": "rpy", "rotation_deg": Flow([0, 0, choice(0, 90)]), "no_overlap": True,
     "sensor_clearance": 0.6},
    {"type": "parallelepipeds", "class": "other", "count": uniform(3, 8),
     "size": Flow([uniform(2.0, 6.0), uniform(0.3, 0.6), uniform(0.3, 0.6)]),
     "position": Flow({"uniform": [[12, -14, 0], [24, 14, 0]]}), "on_ground": True,
     "rotation": "rpy", "rotation_deg": Flow([0, 0, uniform(0, 360)]), "no_overlap": True,
     "sensor_clearance": 0.5},
    Comment("man-lift (other): a base and a 0.35 m boom mast up beside the jacket"),
    box(Flow([uniform(-4, 4), -W0 / 2 - 5.0, 1.0]), [2.5, 1.5, 2.0], reflectivity=0.6),
    ambiguous(rod_box([0.0, -W0 / 2 - 5.0, 2.0], [0.0, -W0 / 2 - 3.0, 14.0], 0.35, reflectivity=0.6)),
    {"type": "trees", "species": choice("oak", "pine"), "count": uniform(2, 6),
     "distance": uniform(22, 35),
     "scale": Flow([uniform(0.7, 1.2), uniform(0.7, 1.2), uniform(0.7, 1.3)])},
]

header = [
    "Final validation family F7 - offshore-jacket-like tubular X-braced frame in a fabrication yard.",
    "Stands for: a four-legged steel jacket before load-out: 400 mm tube legs battered from 14 m",
    "to 9 m square over 24 m (4 bays of 6 m), 250 mm X braces on every face and bay, 220 mm",
    "horizontals and 180 mm plan X bracing at every level, standing on two 1.2 m skid beams;",
    "six 300 mm well conductors through it, two risers and a J-tube along one leg, a boat",
    "landing on one face, mudmats; a crawler crane's body, containers, pipe spools, a man-lift",
    "with its boom up beside the frame, trees far off. Flat concrete ground.",
    "Class other: the pipe spools on the ground (5+ m off), the skid beams the legs stand on (1.2 m",
    "girders); marked ambiguous (scored apart): the conductors (vertical 300 mm tubes inside the",
    "frame, crossing the plan bracing), the risers and J-tube (160-250 mm tubes parallel to a leg,",
    "0.6-1.2 m off it), the boat landing (tubes as big as the braces, 1.5 m off a face), the",
    "man-lift boom (0.35 m, 3-5 m off a face).",
    "Sensor: on_structure on an X brace (roles [brace], face_normal, 30 cm off): inside or on a",
    "face of the frame, 1-25 m up, tilted with the brace.",
    "Exercises: big round members (0.18-0.4 m, several times the thin families'), with tubular",
    "non-structure of the same size and shape running through and beside them; inclined legs;",
    "a sensor tilted 40-50 deg with the brace.",
    "Generated by tools/validation/final/gen_jacket_tubular.py (rerun: /usr/bin/python3 "
    "tools/validation/final/gen_jacket_tubular.py).",
]
ground = {"type": "plane", "size": Flow([90, 90]), "reflectivity": 0.3}
sensor = {"placement": "on_structure", "members": Flow({"objects": ["jacket"], "roles": ["brace"]}),
          "orientation": "face_normal", "mount_height": 0.3, "jitter": 0.03, "clearance": 0.05}
write_scene(repo_path("scenes", "validation", "final", "jacket_tubular.yaml"), header,
            "final_jacket_tubular", ground, objs, sensor)
print(f"{lat.count()} members, {att.count()} attachments")
