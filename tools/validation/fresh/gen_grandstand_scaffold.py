#!/usr/bin/python3
# Writes scenes/validation/fresh/grandstand_scaffold.yaml: a temporary tube-and-fitting grandstand
# - 11 raked rows on a grid of 48.3 mm standards, ledgers, transoms, raking bearers and braces -
# beside a sports pitch, with spectators drawn per cloud and loose tubes lying on the ground.
# Rerun: /usr/bin/python3 tools/validation/fresh/gen_grandstand_scaffold.py
from freshgen import (Comment, Flow, Lattice, box, crates, generator_line, path, people, profile,
                      trees, uniform, vehicle, write_scene, ambiguous)

BAYS, BAY = 8, 2.5
ROWS, ROW, RISE, Z0 = 10, 0.8, 0.4, 0.6          # the raking bearers' line: z = Z0 + RISE * y / ROW
YS = [0.0, 1.6, 3.2, 4.8, 6.4, 8.0]              # standard lines front to back
X = [-BAYS * BAY / 2 + i * BAY for i in range(BAYS + 1)]
TUBE = profile("round_tube", 0.0483, 0.0483, 0.004)


def deck(y):
    return Z0 + RISE * y / ROW


def board(r):
    """Top of row r's deck boards: on the bearers at the row's back edge (y = (r + 1) * ROW)."""
    return deck((r + 1) * ROW) - 0.06 + 0.064


lat = Lattice(**{"class": "structure", "reflectivity": 0.5, "profile": TUBE, "joints": False})
lat.comment("standards (part 1) split at every lift: a base lift at 0.15 m, lifts every 2 m under the "
            "deck, the bearer level 6 cm under the deck; the back and side standards run on as guard posts")
levels = {}
for j, y in enumerate(YS):
    top = deck(y) - 0.06
    zs = [z for z in (0.15, 2.15, 4.15) if z < top - 0.3] + [top]
    levels[j] = zs
    for i, x in enumerate(X):
        guard = j in (0, len(YS) - 1) or i in (0, BAYS)
        pts = [0.0] + zs + ([deck(y) + 0.9, deck(y) + 1.45] if guard else [])
        for k, z in enumerate(pts):
            lat.node(f"s{i}_{j}_{k}", [x, y, z])
            if k:
                lat.member(f"s{i}_{j}_{k - 1}", f"s{i}_{j}_{k}", part=1)
lat.comment("ledgers along x at every lift and the bearer level (part 2); transoms along y at the lifts "
            "common to both lines (part 11); raking bearers along y under the rows (part 3)")
for j in range(len(YS)):
    n = len(levels[j]) + (2 if j in (0, len(YS) - 1) else 0)
    for k in range(1, n + 1):
        for i in range(BAYS):
            lat.member(f"s{i}_{j}_{k}", f"s{i + 1}_{j}_{k}", part=2)
for j in range(len(YS) - 1):
    for k in range(1, len(levels[j])):
        if levels[j][k - 1] == levels[j + 1][k - 1]:
            for i in range(BAYS + 1):
                lat.member(f"s{i}_{j}_{k}", f"s{i}_{j + 1}_{k}", part=11)
    for i in range(BAYS + 1):
        lat.member(f"s{i}_{j}_{len(levels[j])}", f"s{i}_{j + 1}_{len(levels[j + 1])}", part=3)
lat.comment("side guard rails following the rake (the front and back rails are ledgers above)")
for i in (0, BAYS):
    for j in range(len(YS) - 1):
        for k in (1, 2):
            lat.member(f"s{i}_{j}_{len(levels[j]) + k}", f"s{i}_{j + 1}_{len(levels[j + 1]) + k}", part=3)
lat.comment("bracing: alternate facade braces on the back face and on the two end frames, lift by lift")
back = len(YS) - 1
for i in range(BAYS):
    for k in range(1, len(levels[back])):
        lo, hi = (i, i + 1) if (i + k) % 2 else (i + 1, i)
        a, b = f"s{lo}_{back}_{k - 1}", f"s{hi}_{back}_{k}"
        lat.member(a, b, part=3)
for i in (0, BAYS):
    for j in range(len(YS) - 1):
        kk = min(len(levels[j]), len(levels[j + 1]))
        for k in range(1, kk):
            lat.member(f"s{i}_{j}_{k - 1}", f"s{i}_{j + 1}_{k}", part=3)
objs = [dict(lat.obj(), name="grandstand")]

objs.append(Comment("deck boards (40 mm) and seat planks (50 mm, 0.42 m over the deck) of the 10 rows, "
                    "toe boards at the back, sole boards under the standards (other)"))
W = BAYS * BAY
for r in range(ROWS):
    y0 = r * ROW
    objs.append(box([0.0, y0 + ROW / 2, board(r) - 0.02], [W + 0.3, ROW - 0.02, 0.04], reflectivity=0.35))
    objs.append(box([0.0, y0 + 0.55, board(r) + 0.42], [W - 0.2, 0.3, 0.05], reflectivity=0.5))
    objs.append(box([0.0, y0 + 0.02, board(r) - 0.2], [W, 0.03, 0.36], reflectivity=0.4))
for j, y in enumerate(YS):
    objs.append(box([0.0, y, 0.019], [W + 0.5, 0.225, 0.038], reflectivity=0.35))
objs.append(Comment("spectators: 0-14 seated per row (0.4-0.5 x 0.3-0.4 x 0.85-1.0 m boxes at the seats), a few "
                    "standing at the front rail and on the grass"))
for r in range(ROWS):
    y0 = r * ROW
    objs.append({"type": "parallelepipeds", "class": "other", "count": uniform(0, 14),
                 "size": Flow([uniform(0.4, 0.5), uniform(0.3, 0.4), uniform(0.85, 1.0)]),
                 "position": Flow({"uniform": [[-W / 2 + 0.4, y0 + 0.5, board(r) + 0.5],
                                                [W / 2 - 0.4, y0 + 0.6, board(r) + 0.5]]}),
                 "rotation": "rpy", "rotation_deg": Flow([0, 0, uniform(-20, 20)]), "no_overlap": True,
                 "reflectivity": 0.35})
objs.append(people(uniform(2, 12), [-14, -12, 0], [14, -2, 0], keep_out=["grandstand"], keep_out_margin=0.3))

loose = {"type": "parallelepipeds", "class": "other", "count": uniform(10, 30), "hollow": True, "wall": 0.004,
         "size": Flow([uniform(2.0, 6.4), 0.0483, 0.0483]),
         "position": Flow({"uniform": [[14.0, 1.0, 0.03], [17.0, 7.0, 0.03]]}), "rotation": "rpy",
         "rotation_deg": Flow([0, 0, uniform(-12, 12)]), "no_overlap": True, "reflectivity": 0.5}
objs += [
    Comment("loose scaffold tubes (48.3 mm, 2-6.4 m) lying on the grass beside the stand (other, ambiguous)"),
    ambiguous(loose),
    Comment("a tube stillage (a frame of tubes) by the lorry (other, ambiguous), board stacks, fitting bags"),
]
st = Lattice(**{"class": "other", "reflectivity": 0.45, "joints": False, "profile": TUBE})
for k, (x, y) in enumerate(((19.0, -1.0), (21.0, -1.0), (21.0, 1.0), (19.0, 1.0))):
    st.node(f"p{k}a", [x, y, 0.0])
    st.node(f"p{k}b", [x, y, 1.2])
    st.member(f"p{k}a", f"p{k}b")
for k in range(4):
    st.member(f"p{k}b", f"p{(k + 1) % 4}b")
for j in range(6):
    st.node(f"t{j}a", [18.5, -0.6 + 0.25 * j, 1.25 + 0.05 * (j % 2)])
    st.node(f"t{j}b", [22.5, -0.6 + 0.25 * j, 1.25 + 0.05 * (j % 2)])
    st.member(f"t{j}a", f"t{j}b")
objs.append(ambiguous(st.obj()))
objs += [
    crates(uniform(2, 5), [14, -6, 0], [24, -2, 0], [uniform(3.0, 3.9), 0.23, uniform(0.3, 0.8)], reflectivity=0.4),
    crates(uniform(3, 8), [12, 8, 0], [18, 12, 0], [uniform(0.3, 0.5), uniform(0.3, 0.5), uniform(0.2, 0.4)],
           rocks=True, reflectivity=0.45),
    vehicle([9.0, 2.5, 3.2], uniform(24, 28), uniform(-4, 8), uniform(80, 100)),
    Comment("the pitch: a 1 m advertising-board line 6 m in front, goal frame far off, trees behind the stand"),
    box([0.0, -6.0, 0.5], [40.0, 0.15, 1.0], reflectivity=0.6),
    box([0.0, -40.0, 1.22], [7.3, 0.12, 2.44], reflectivity=0.8),
    trees(uniform(6, 12), 12, 30, s=(0.6, 1.1), centre=[0, 34, 0], keep_out=["grandstand"], keep_out_margin=2.0),
]
header = [
    "Fresh validation family N5 - temporary tube-and-fitting grandstand beside a pitch.",
    "Stands for: a 20 m long, 10-row temporary grandstand (rows 0.8 m deep, 0.4 m rise, the first",
    "1.0 m up, the last 4.6 m): all 48.3 mm tubes - standards on a 2.5 x 1.6 m grid on sole boards,",
    "a base lift at 0.15 m and lifts every 2 m, ledgers along the rows, transoms, raking bearers",
    "under the rows, alternate facade braces on the back and the two end frames, back and side guard",
    "rails. Deck boards, seat planks and risers (other) on it; 0-14 seated spectators per row and",
    "people on the grass (drawn per cloud); a board line, a goal, a lorry, board stacks, fitting",
    "bags, trees. Flat grass.",
    "Ambiguous (class other, ambiguous: true): the loose scaffold tubes (10-30, 2-6.4 m) lying on the",
    "grass beside the stand - the stand's own tube - and the tube stillage by the lorry. Not",
    "ambiguous: boards, planks, risers, sole boards, spectators, the board line, goal, lorry, stacks,",
    "trees.",
    "Sensor: on_structure on any grandstand tube (face_normal, 20 cm off): under the rows in the",
    "forest of standards, on its side on a standard, on the rakers just under the boards.",
    "Exercises: the 48 mm tube grid under a stepped deck of boards and seated people; the same tube",
    "lying loose on the ground a few metres away.",
    *generator_line("gen_grandstand_scaffold.py"),
]
sensor = {"placement": "on_structure", "members": Flow({"objects": ["grandstand"]}),
          "orientation": "face_normal", "mount_height": 0.2, "jitter": 0.02, "clearance": 0.05}
write_scene(path("grandstand_scaffold"), header, "fresh_grandstand_scaffold",
            {"type": "plane", "size": [120, 120], "reflectivity": 0.22}, objs, sensor)
print(f"{lat.count()} members")
