#!/usr/bin/python3
# HOLDOUT generator: writes scenes/validation/holdout/scaffold_tube.yaml (see that file's header).
# Kept apart so the segmenter's designers need not read it before the final check.
# Rerun: /usr/bin/python3 tools/validation/holdout/gen_scaffold.py   (or tools/validation/make-all.sh)
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from scenegen import Comment, Flow, Lattice, box, profile, repo_path, uniform, write_scene  # noqa: E402

BAYS, BAY = 5, 2.5          # along the facade (x)
DEPTH = 1.05                # standards' rows at y = 0 (inner) and y = DEPTH (outer)
LIFTS, LIFT = 4, 2.0        # working platforms at z = 2, 4, 6, 8
TUBE = profile("round_tube", 0.048, 0.048, 0.004, segments=12)
X0 = -BAYS * BAY / 2
TOP = LIFTS * LIFT + 1.0    # standards run 1 m above the top platform (guard rail)
BASE = 0.15                 # first ledger/transom (kicker) level

lat = Lattice(**{"class": "structure", "reflectivity": 0.55, "profile": TUBE, "joints": False,
                 "position": Flow([0, 0, 0.012])})
levels = [BASE] + [k * LIFT for k in range(1, LIFTS + 1)]
rails = [k * LIFT + 0.5 for k in range(1, LIFTS + 1)] + [k * LIFT + 1.0 for k in range(1, LIFTS + 1)]
zs = sorted(set([0.0] + levels + rails))
for i in range(BAYS + 1):
    for r, y in (("i", 0.0), ("o", DEPTH)):
        for z in zs:
            lat.node(f"{r}{i}_{z:g}", [X0 + i * BAY, y, z])


def n(r, i, z):
    return f"{r}{i}_{z:g}"


lat.comment("standards: vertical 48.3 mm tubes, split at every ledger level")
for i in range(BAYS + 1):
    for r in "io":
        for a, b in zip(zs, zs[1:]):
            lat.member(n(r, i, a), n(r, i, b))
lat.comment("ledgers along the facade at the kicker and every platform, both rows; outer guard rails")
for i in range(BAYS):
    for r in "io":
        for z in levels:
            lat.member(n(r, i, z), n(r, i + 1, z))
    for z in rails:
        lat.member(n("o", i, z), n("o", i + 1, z))
lat.comment("transoms across the scaffold at every standard pair and level")
for i in range(BAYS + 1):
    for z in levels:
        lat.member(n("i", i, z), n("o", i, z))
lat.comment("facade bracing: zig-zag diagonals across the outer face, lift by lift")
for k in range(LIFTS):
    z0, z1 = (BASE if k == 0 else k * LIFT), (k + 1) * LIFT
    for i in range(BAYS):
        if (i + k) % 2 == 0:
            lat.member(n("o", i, z0), n("o", i + 1, z1))
        else:
            lat.member(n("o", i + 1, z0), n("o", i, z1))
lat.comment("ledger bracing across the depth at alternate standards")
for i in range(0, BAYS + 1, 2):
    for k in range(LIFTS):
        z0, z1 = (BASE if k == 0 else k * LIFT), (k + 1) * LIFT
        lat.member(n("i", i, z0), n("o", i, z1))

objects = [lat.obj(), Comment("couplers (structure): small boxes at the standard-ledger joints")]
for i in range(BAYS + 1):
    for r, y in (("i", 0.0), ("o", DEPTH)):
        for z in levels:
            objects.append(box([X0 + i * BAY, y, z + 0.012], [0.1, 0.09, 0.075], cls="structure",
                               reflectivity=0.55))
objects.append(Comment("boards (other): four 225 x 38 mm planks per bay on every platform but the"
                       " one left part-boarded"))
for k in range(1, LIFTS + 1):
    z = k * LIFT + 0.012 + 0.024 + 0.019
    for i in range(BAYS):
        planks = 4 if not (k == 2 and i in (1, 2)) else 2
        for p in range(planks):
            y = 0.075 + 0.1125 + p * 0.225
            objects.append(box([X0 + (i + 0.5) * BAY, y, z], [BAY + 0.1, 0.22, 0.038], reflectivity=0.35))
    # toe boards on the outer face
    objects.append(box([0, DEPTH - 0.05, z + 0.1], [BAYS * BAY, 0.03, 0.15], reflectivity=0.35))
objects.append(Comment("base plates and sole boards (other)"))
for i in range(BAYS + 1):
    objects.append(box([X0 + i * BAY, DEPTH / 2, 0.019], [0.3, DEPTH + 0.5, 0.038], reflectivity=0.35))
objects += [
    Comment("the facade it stands against (other), 0.3 m behind the inner standards"),
    box([0, -0.55, 6.0], [BAYS * BAY + 6, 0.5, 12.0], reflectivity=0.4),
    Comment("loose tubes and a stack of boards on the ground (other), drawn per cloud"),
    {"type": "parallelepipeds", "class": "other", "count": uniform(3, 9),
     "size": Flow([uniform(1.5, 6.4), 0.048, 0.048]),
     "position": Flow({"uniform": [[-9, 1.8, 0.024], [9, 7, 0.024]]}), "above_ground": True,
     "rotation": "rpy", "rotation_deg": Flow([0, 0, uniform(0, 360)]), "reflectivity": 0.55},
    {"type": "parallelepipeds", "class": "other", "count": uniform(1, 3),
     "size": Flow([uniform(2.5, 4.0), uniform(0.5, 1.0), uniform(0.1, 0.6)]),
     "position": Flow({"uniform": [[-8, 2.5, 0.1], [8, 8, 0.3]]}), "above_ground": True,
     "rotation": "rpy", "rotation_deg": Flow([0, 0, uniform(0, 360)]), "no_overlap": True,
     "sensor_clearance": 0.5, "reflectivity": 0.35},
    {"type": "trees", "species": Flow({"choice": ["oak", "pine"]}), "count": uniform(2, 6),
     "distance": uniform(10, 30),
     "scale": Flow([uniform(0.7, 1.3), uniform(0.7, 1.3), uniform(0.7, 1.5)])},
]
header = [
    "Validation family 8 (HOLDOUT) - tube-and-coupler scaffolding against a facade.",
    "Stands for: a 5-bay (2.5 m), 4-lift (2 m), single-depth (1.05 m) access scaffold: standards,",
    "ledgers, transoms, facade and ledger braces, guard rails, all 48.3 mm tubes; couplers as small",
    "boxes (structure); planks, toe boards, sole boards (other); the building's wall behind it;",
    "loose tubes and board stacks on the ground (other, drawn per cloud); trees.",
    "Flat ground. Sensor: on_structure (a robot on a tube, 20 cm off it).",
    "Exercises: 48 mm members among large flat non-structure (boards, a wall, plank stacks);",
    "loose tubes on the ground as slender as the members but not part of the structure.",
    "Generated by tools/validation/holdout/gen_scaffold.py (rerun: /usr/bin/python3 "
    "tools/validation/holdout/gen_scaffold.py).",
]
ground = {"type": "plane", "size": Flow([100, 100]), "reflectivity": 0.2}
sensor = {"placement": "on_structure", "mount_height": 0.2, "jitter": 0.03, "clearance": 0.05}
write_scene(repo_path("scenes", "validation", "holdout", "scaffold_tube.yaml"), header, "val_scaffold_tube",
            ground, objects, sensor)
print(f"{lat.count()} members, {len(objects)} objects")
