#!/usr/bin/python3
# Writes scenes/validation/final/substation_gantry.yaml: a line of substation lattice portal
# frames (square L-angle columns, box-truss beams, earth-wire peaks) among busbars, insulators,
# conductors, breakers, a transformer and the yard fence; sensor on its side on a column leg.
# Rerun: /usr/bin/python3 tools/validation/final/gen_substation_gantry.py   (or tools/validation/make-all.sh)
from finalgen import (Comment, Flow, Lattice, ambiguous, box, box_truss, choice, profile, repo_path, rod_box,
                      square_column, uniform, write_scene)

COLS_X = (-9.0, 0.0, 9.0)      # three columns, two 9 m bays
COL_H, COL_W0, COL_W1, COL_PANELS = 11.0, 1.0, 0.6, 8
BEAM_D = 0.7                   # beam: 0.7 x 0.7 m box truss whose bottom chords sit at 10.3 m
LEG = profile("l_angle", 0.09, 0.09, 0.008)
BRACE = profile("l_angle", 0.05, 0.05, 0.005)
CHORD = profile("l_angle", 0.075, 0.075, 0.006)
WEB = profile("l_angle", 0.045, 0.045, 0.004)

lat = Lattice(**{"class": "structure", "reflectivity": 0.42, "profile": BRACE, "joints": False})
lat.comment("columns: 90x90x8 mm angle legs (heel out), 50x50x5 zig-zag braces and struts")
for j, x in enumerate(COLS_X):
    name = square_column(lat, f"c{j}", (x, 0.0), 0.0, COL_H, COL_W0, COL_W1, COL_PANELS, "zigzag",
                         LEG, BRACE)
    lat.comment(f"earth-wire peak on column {j}: four angles to an apex 2.2 m above the head")
    apex = lat.node(f"c{j}_apex", [x, 0.0, COL_H + 2.2])
    for k in range(4):
        lat.member(name(COL_PANELS, k), apex, profile=WEB, part=3)
lat.comment("beams: 0.6 x 0.7 m Warren box trusses of 75x75x6 mm chords and 45x45x4 mm lacing")
zb = COL_H - BEAM_D
for j in range(len(COLS_X) - 1):
    x0, x1 = COLS_X[j] + COL_W1 / 2, COLS_X[j + 1] - COL_W1 / 2
    box_truss(lat, f"b{j}", x0, x1, 8, lambda t: (0.6, BEAM_D), CHORD, WEB, "warren", z0=zb,
              chord_parts=(2, 2))

objs = [dict(lat.obj(), name="gantry")]
objs.append(Comment("strain insulator strings (other, 0.22 m discs as a bar) from the beams' "
                    "bottom chords, conductors (other, 32 mm) sagging away to -y, droppers (32 mm) "
                    "down to the busbars"))
for j in range(2):
    for k in (-1, 0, 1):
        x = (COLS_X[j] + COLS_X[j + 1]) / 2 + 2.6 * k
        top = [x, -0.3, zb]
        low = [x, -2.4, zb - 0.9]
        objs.append(ambiguous(rod_box(top, low, 0.22, reflectivity=0.5)))
        objs.append(ambiguous(rod_box(low, [x, -14.0, zb - 3.5], 0.032, reflectivity=0.3)))
        objs.append(ambiguous(rod_box(low, [x, -3.0, 5.6], 0.032, reflectivity=0.3)))
objs.append(Comment("busbars (other): 120 mm tubes at 5.6 m on post insulators (0.25 m) on I-section "
                    "steel stands (other, 0.2 m) - slender, level, right beside the columns: ambiguous"))
for k in (-1, 0, 1):
    y = -3.0 + 0.9 * k
    objs.append(ambiguous(rod_box([-13.0, y, 5.6], [13.0, y, 5.6], 0.12, reflectivity=0.55)))
for x in (-10.5, -4.5, 1.5, 7.5, 12.5):
    for k in (-1, 0, 1):
        y = -3.0 + 0.9 * k
        objs.append(ambiguous(box([x, y, 1.5], [0.2, 0.2, 3.0], reflectivity=0.4)))
        objs.append(ambiguous(box([x, y, 4.3], [0.25, 0.25, 2.4], reflectivity=0.6)))
objs += [
    Comment("circuit breakers and disconnectors (other): tanks on stands, drawn per cloud"),
    {"type": "parallelepipeds", "class": "other", "count": uniform(3, 6),
     "size": Flow([uniform(0.6, 1.2), uniform(0.6, 1.2), uniform(1.5, 3.0)]),
     "position": Flow({"uniform": [[-12, 2.5, 0.0], [12, 6.0, 0.0]]}), "on_ground": True,
     "rotation": "rpy", "rotation_deg": Flow([0, 0, uniform(0, 90)]), "no_overlap": True,
     "sensor_clearance": 0.5, "reflectivity": 0.5},
    Comment("power transformer (other): tank, conservator, radiator banks"),
    box([0.0, 9.5, 2.0], [6.0, 3.4, 4.0], reflectivity=0.35),
    box([0.0, 8.6, 4.7], [4.0, 0.8, 0.8], reflectivity=0.4),
    box([-3.6, 9.5, 1.8], [1.0, 3.0, 3.2], reflectivity=0.35),
    box([3.6, 9.5, 1.8], [1.0, 3.0, 3.2], reflectivity=0.35),
    Comment("cable trench covers (other), flush concrete slabs"),
    box([0.0, -1.6, 0.05], [26.0, 1.0, 0.1], reflectivity=0.45),
    Comment("control kiosk (other) and a service van (parallelepiped), drawn per cloud"),
    box(Flow([uniform(-16, -13), uniform(4, 8), 1.4]), [4.0, 3.0, 2.8], reflectivity=0.5),
    {"type": "parallelepipeds", "count": 1, "size": Flow([5.2, 2.0, 2.3]),
     "position": Flow({"uniform": [[-10, -9, 1.15], [10, -7, 1.15]]}), "rotation": "rpy",
     "rotation_deg": Flow([0, 0, uniform(-15, 15)]), "sensor_clearance": 0.5},
]
objs.append(Comment("yard fence (other): 76 mm posts every 3 m and two rails, at y = +-15 m"))
for y in (-15.0, 15.0):
    for i in range(11):
        x = -15.0 + 3.0 * i
        objs.append(box([x, y, 1.2], [0.076, 0.076, 2.4], reflectivity=0.4))
    for z in (1.0, 2.3):
        objs.append(rod_box([-15.0, y, z], [15.0, y, z], 0.05, reflectivity=0.4))
objs.append({"type": "trees", "species": choice("oak", "pine"), "count": uniform(3, 8),
             "distance": uniform(18, 28),
             "scale": Flow([uniform(0.7, 1.2), uniform(0.7, 1.2), uniform(0.7, 1.3)])})

header = [
    "Final validation family F1 - substation gantry: lattice portal frames among live equipment.",
    "Stands for: an outdoor 110-220 kV substation's line-termination gantry: three square lattice",
    "columns (11 m, 1.0 -> 0.6 m, 90x90x8 mm angle legs heel out, 50x50x5 zig-zag braces) with",
    "earth-wire peaks, and two 8.4 m Warren box-truss beams (0.6 x 0.7 m, 75x75x6 chords, 45x45x4",
    "lacing) between them at 10.3-11 m. Strain insulator strings, sagging conductors and droppers,",
    "three 120 mm busbars on post insulators and I-section steel stands, breakers, a transformer,",
    "cable-trench covers, a kiosk, a van, the yard fence and trees beyond it. Flat gravel ground.",
    "Class other: the breakers, transformer, kiosk, the fence posts and rails (standing apart, at",
    "+-15 m); marked ambiguous (slender and attached or right beside the columns, scored apart): the",
    "insulator strings (touch the beams), the conductors and droppers (32 mm lines), the busbars",
    "(level 120 mm tubes), their post insulators and steel stands (0.2 m vertical posts).",
    "Sensor: on_structure on a column leg (roles [leg]), face_normal - the robot clamped on a",
    "vertical member, so the sensor lies on its side and the scan fan is vertical.",
    "Exercises: many slender level and vertical non-structure members of the same size as the",
    "lattice members, some touching it; thin L-angles seen edge-on; a vertical scan plane.",
    "Generated by tools/validation/final/gen_substation_gantry.py (rerun: /usr/bin/python3 "
    "tools/validation/final/gen_substation_gantry.py).",
]
ground = {"type": "plane", "size": Flow([80, 80]), "reflectivity": 0.25}
sensor = {"placement": "on_structure", "members": Flow({"objects": ["gantry"], "roles": ["leg"]}),
          "orientation": "face_normal", "mount_height": 0.25, "jitter": 0.03, "clearance": 0.05}
write_scene(repo_path("scenes", "validation", "final", "substation_gantry.yaml"), header,
            "final_substation_gantry", ground, objs, sensor)
print(f"{lat.count()} members")
