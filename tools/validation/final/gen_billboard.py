#!/usr/bin/python3
# Writes scenes/validation/final/billboard.yaml: a 14 x 4.5 m roadside billboard (the board is
# class other) on a back frame of horizontal trusses and posts carried by two slender square
# lattice columns, with walkway, handrail, lamp arms, trees within 1 m of the columns, traffic.
# Rerun: /usr/bin/python3 tools/validation/final/gen_billboard.py   (or tools/validation/make-all.sh)
from finalgen import (Comment, Flow, Lattice, ambiguous, box, choice, profile, repo_path, rod_box,
                      square_column, uniform, write_scene)

COL_X, COL_H, COL_W, COL_PANELS = (-4.0, 4.0), 9.0, 1.0, 9
BW, BH, BZ = 14.0, 4.5, 9.0      # board width, height, its bottom edge
FY, BY = 0.0, -0.9               # front and back planes of the board frame
LEG = profile("hollow_box", 0.08, 0.08, 0.005)
BAR = profile("round_bar", 0.03, 0.03)
CHORD = profile("hollow_box", 0.1, 0.1, 0.006)
POST = profile("l_angle", 0.07, 0.07, 0.006)
DIAG = profile("l_angle", 0.05, 0.05, 0.005)
FRONT = 15                       # part of the front-plane chords and posts, the board's back on them:
                                 # no robot stands between them and the board (sensor filter below)

lat = Lattice(**{"class": "structure", "reflectivity": 0.45, "profile": DIAG, "joints": False})
lat.comment("two 1 m square columns: 80 mm box legs, 30 mm round-bar X bracing and struts")
for j, x in enumerate(COL_X):
    square_column(lat, f"c{j}", (x, BY / 2), 0.0, COL_H, COL_W, COL_W, COL_PANELS, "x", LEG, BAR)
lat.comment("board frame: front and back chords (100 mm boxes) at three levels, posts every 2 m "
            "(L 70), Warren diagonals in the level planes and X in the back plane (L 50)")
levels = (BZ, BZ + BH / 2, BZ + BH)
nx = 7
for li, z in enumerate(levels):
    for i in range(nx + 1):
        x = -BW / 2 + i * BW / nx
        lat.node(f"f{li}_{i}", [x, FY, z])
        lat.node(f"k{li}_{i}", [x, BY, z])
for li in range(3):
    for i in range(nx):
        lat.member(f"f{li}_{i}", f"f{li}_{i + 1}", profile=CHORD, part=FRONT)
        lat.member(f"k{li}_{i}", f"k{li}_{i + 1}", profile=CHORD)
    for i in range(nx + 1):
        lat.member(f"f{li}_{i}", f"k{li}_{i}", profile=POST)
    for i in range(nx):
        a, b = (f"f{li}_{i}", f"k{li}_{i + 1}") if i % 2 == 0 else (f"k{li}_{i}", f"f{li}_{i + 1}")
        lat.member(a, b)
for li in range(2):
    for i in range(nx + 1):
        lat.member(f"f{li}_{i}", f"f{li + 1}_{i}", profile=POST, part=FRONT)
        lat.member(f"k{li}_{i}", f"k{li + 1}_{i}", profile=POST)
    for i in range(nx):
        lat.member(f"k{li}_{i}", f"k{li + 1}_{i + 1}")
        lat.member(f"k{li}_{i + 1}", f"k{li + 1}_{i}")

objs = [dict(lat.obj(), name="billboard")]
objs += [
    Comment("the board (other): 14 x 4.5 m face panel, 0.12 m thick, fixed to the front chords"),
    box([0.0, FY + 0.05 + 0.06, BZ + BH / 2], [BW + 0.2, 0.12, BH + 0.2], reflectivity=0.8),
    Comment("service walkway (other): 0.9 m grating in front of the board's bottom edge, "
            "42 mm handrail on 42 mm posts (other: slender, touching the frame - ambiguous)"),
    box([0.0, FY + 0.65, BZ - 0.1], [BW, 0.9, 0.05], reflectivity=0.4),
    ambiguous(rod_box([-BW / 2, FY + 1.1, BZ + 1.0], [BW / 2, FY + 1.1, BZ + 1.0], 0.042, reflectivity=0.5)),
]
for i in range(8):
    x = -BW / 2 + i * BW / 7
    objs.append(ambiguous(rod_box([x, FY + 1.1, BZ - 0.07], [x, FY + 1.1, BZ + 1.0], 0.042, reflectivity=0.5)))
objs.append(Comment("four lamp arms (other, 50 mm bars, 1.6 m) from the walkway edge up at the board, "
                    "floodlight heads (other)"))
for x in (-5.2, -1.7, 1.7, 5.2):
    objs.append(ambiguous(rod_box([x, FY + 1.1, BZ - 0.1], [x, FY + 2.3, BZ + 0.9], 0.05, reflectivity=0.5)))
    objs.append(box([x, FY + 2.3, BZ + 1.0], [0.5, 0.35, 0.25], reflectivity=0.6))
objs += [
    Comment("access ladder (other) up column 0's -x face: two 60 mm stiles and 25 mm rungs"),
    ambiguous(rod_box([COL_X[0] - 0.85, BY / 2 - 0.22, 0.0], [COL_X[0] - 0.85, BY / 2 - 0.22, BZ], 0.06)),
    ambiguous(rod_box([COL_X[0] - 0.85, BY / 2 + 0.22, 0.0], [COL_X[0] - 0.85, BY / 2 + 0.22, BZ], 0.06)),
]
for k in range(1, 30):
    z = 0.3 * k
    objs.append(ambiguous(rod_box([COL_X[0] - 0.85, BY / 2 - 0.22, z], [COL_X[0] - 0.85, BY / 2 + 0.22, z], 0.025)))
objs.append(Comment("concrete bases (other) under each column"))
for x in COL_X:
    objs.append(box([x, BY / 2, -0.2], [1.8, 1.8, 0.6], reflectivity=0.35))
objs += [
    Comment("road (ground plane) along y = 9 m: passing cars and vans (parallelepiped), per cloud"),
    {"type": "parallelepipeds", "count": uniform(1, 5),
     "size": Flow([uniform(3.8, 6.0), uniform(1.7, 2.1), uniform(1.4, 2.5)]),
     "position": Flow({"uniform": [[-25, 7.5, 0], [25, 11.0, 0]]}), "on_ground": True,
     "rotation": "rpy", "rotation_deg": Flow([0, 0, choice(0, 180)]), "no_overlap": True,
     "sensor_clearance": 0.6},
    Comment("lamp posts (other, 0.16 m, 8 m) along the road and the verge fence (other)"),
    box([-12.0, 6.0, 4.0], [0.16, 0.16, 8.0], reflectivity=0.5),
    box([12.0, 6.0, 4.0], [0.16, 0.16, 8.0], reflectivity=0.5),
    rod_box([-12.0, 6.0, 8.0], [-12.0, 7.5, 8.0], 0.1),
    rod_box([12.0, 6.0, 8.0], [12.0, 7.5, 8.0], 0.1),
    rod_box([-30.0, 5.5, 0.9], [30.0, 5.5, 0.9], 0.06, reflectivity=0.5),
]
for i in range(21):
    objs.append(box([-30.0 + 3.0 * i, 5.5, 0.5], [0.1, 0.1, 1.0], reflectivity=0.4))
objs.append(Comment("trees: one or two small oaks / pines within 0.5-1.5 m of each column's face "
                    "(crowns in the columns and the frame), more behind"))
for x in COL_X:
    objs.append({"type": "trees", "species": choice("oak", "pine"), "count": uniform(1, 2),
                 "centre": Flow([x, BY / 2 - 0.3, 0]), "distance": uniform(1.0, 2.0),
                 "scale": Flow([uniform(0.5, 0.8), uniform(0.5, 0.8), uniform(0.6, 1.0)])})
objs += [
    {"type": "trees", "species": choice("oak", "pine"), "count": uniform(3, 8),
     "position": Flow({"uniform": [[-20, -20, 0], [20, -5, 0]]}),
     "scale": Flow([uniform(0.7, 1.2), uniform(0.7, 1.2), uniform(0.7, 1.3)])},
    Comment("a parked service van (parallelepiped) and sign panels stacked on pallets (other)"),
    {"type": "parallelepipeds", "count": 1, "size": Flow([5.2, 2.0, 2.3]),
     "position": Flow({"uniform": [[-10, -6, 0], [10, -3.5, 0]]}), "on_ground": True,
     "rotation": "rpy", "rotation_deg": Flow([0, 0, uniform(-20, 20)]), "sensor_clearance": 0.6},
    {"type": "parallelepipeds", "class": "other", "count": uniform(0, 3),
     "size": Flow([uniform(2.0, 3.0), uniform(1.0, 1.2), uniform(0.3, 0.9)]),
     "position": Flow({"uniform": [[-9, -3, 0], [9, -2.0, 0]]}), "on_ground": True,
     "rotation": "rpy", "rotation_deg": Flow([0, 0, uniform(-10, 10)]), "no_overlap": True,
     "sensor_clearance": 0.5},
]

header = [
    "Final validation family F5 - roadside billboard on a lattice support (the board is other).",
    "Stands for: a 14 x 4.5 m advertising hoarding 9-13.5 m up: a board frame of front and back",
    "100 mm box chords at three levels, L 70 posts every 2 m, L 50 Warren and X diagonals, on two",
    "1 m square lattice columns of 80 mm box legs and 30 mm round-bar X bracing. The board face",
    "(other, 0.12 m) fixed to the front chords, a grating walkway with handrail, lamp arms and",
    "floodlights, an access ladder, column bases; a road with traffic, lamp posts, a verge fence,",
    "a service van, panel stacks; small trees within 0.5-1.5 m of each column. Flat ground.",
    "Class other: the board (a 63 m2 plane touching the frame), the walkway grating, the lamp",
    "heads, the lamp posts (0.16 m) and the fence (0.1 m posts, 60 mm rail); marked ambiguous (bars",
    "fixed to the lattice, scored apart): the handrail and its posts (42 mm), the lamp arms (50 mm",
    "bars), the ladder (60 mm stiles, 25 mm rungs).",
    "Sensor: on_structure on the columns and the back frame (face_normal, 25 cm off; the front-plane",
    "chords and posts the board is fixed to carry part 15 and are left out): on a column (on its",
    "side), or in the frame behind the board 9-13.5 m up.",
    "Exercises: a large planar non-structure face bolted to a lattice - region growing leaks into",
    "it, or the board's plane is taken for the ground; the thinnest members (30 mm round bars)",
    "next to ladders and handrails as slender; foliage inside the columns.",
    "Generated by tools/validation/final/gen_billboard.py (rerun: /usr/bin/python3 "
    "tools/validation/final/gen_billboard.py).",
]
ground = {"type": "plane", "size": Flow([80, 80]), "reflectivity": 0.2}
sensor = {"placement": "on_structure",
          "members": Flow({"objects": ["billboard"], "roles": ["vertical", "horizontal", "diagonal"]}),
          "orientation": "face_normal", "mount_height": 0.25, "jitter": 0.03, "clearance": 0.05}
write_scene(repo_path("scenes", "validation", "final", "billboard.yaml"), header, "final_billboard",
            ground, objs, sensor)
print(f"{lat.count()} members")
