#!/usr/bin/python3
# Writes scenes/validation/blind/steel_frame_site.yaml: a three-storey steel building frame under
# construction (I-beam columns, beams and secondary beams, facade bracing, an unfinished top
# storey, decking on part of the first floor) on a building site with steel bundles, a scaffold
# stair tower against it, a scissor lift, a telescopic crane, cabins, fencing and spoil.
# Rerun: /usr/bin/python3 tools/validation/blind/gen_steel_frame_site.py   (or tools/validation/make-all.sh)
from blindgen import (Comment, Flow, Lattice, Terrain, box, crates, generator_line, ground_box,
                      path, profile, rod_box, trees, uniform, write_scene)

T = Terrain([100, 100], [200, 200], slope=(0.0, 0.0),
            bumps=[(24, 16, 3.0, 4.0), (-22, 18, 1.5, 3.0), (-18, -16, -0.5, 2.5), (26, -20, 2.0, 5.0),
                   (0, 25, 0.8, 6.0)])
XS = (-12.0, -6.0, 0.0, 6.0, 12.0)
YS = (-7.5, -2.5, 2.5, 7.5)
LEVELS = (4.0, 8.0, 12.0)
COL = profile("i_beam", 0.3, 0.3, 0.014)
MAIN = profile("i_beam", 0.18, 0.4, 0.012)
SEC = profile("i_beam", 0.15, 0.3, 0.01)
BRACE = profile("hollow_box", 0.15, 0.15, 0.008)

lat = Lattice(**{"class": "structure", "reflectivity": 0.4, "profile": SEC, "joints": False})
lat.comment("columns: I 300 on base plates, to 12 m (the +x end column line only to 8 m: next lift)")
for i, x in enumerate(XS):
    for j, y in enumerate(YS):
        ztop = LEVELS[-1] if i < 4 else LEVELS[1]
        if i < 2:
            ztop += 1.2          # splice stubs standing up over the west end
        lat.node(f"c{i}{j}0", [x, y, 0.1])
        for k, z in enumerate(LEVELS):
            if z <= ztop:
                lat.node(f"c{i}{j}{k + 1}", [x, y, z])
        lat.node(f"c{i}{j}t", [x, y, ztop])
        prev = f"c{i}{j}0"
        for k, z in enumerate(LEVELS):
            if z <= ztop:
                lat.member(prev, f"c{i}{j}{k + 1}", profile=COL, part=1)
                prev = f"c{i}{j}{k + 1}"
        if ztop > LEVELS[-1] - 0.01 + 0.5:
            lat.member(prev, f"c{i}{j}t", profile=COL, part=1)
lat.comment("main beams (I 180 x 400) along y on every column line, secondary beams (I 150 x 300) "
            "along x; the third floor only over the west half")
for k, z in enumerate(LEVELS):
    for i in range(len(XS)):
        if k == 2 and i > 2:
            continue
        if k == 2 and i == 4:
            continue
        for j in range(len(YS) - 1):
            a, b = f"c{i}{j}{k + 1}", f"c{i}{j + 1}{k + 1}"
            if a in lat.nodes and b in lat.nodes:
                lat.member(a, b, profile=MAIN, part=2)
    for j in range(len(YS)):
        for i in range(len(XS) - 1):
            if k == 2 and i >= 2:
                continue
            a, b = f"c{i}{j}{k + 1}", f"c{i + 1}{j}{k + 1}"
            if a in lat.nodes and b in lat.nodes:
                lat.member(a, b, part=2)
lat.comment("facade X bracing (hollow 150) in the second bay of both long sides, ground and first storey")
for j in (0, 3):
    for k in range(2):
        lo = "0" if k == 0 else "1"
        hi = str(k + 1)
        lat.member(f"c1{j}{lo}", f"c2{j}{hi}", profile=BRACE, part=3)
        lat.member(f"c2{j}{lo}", f"c1{j}{hi}", profile=BRACE, part=3)
objs = [dict(lat.obj(), name="frame")]
objs.append(Comment("concrete pads under the columns and the ground-floor slab (other)"))
objs.append(box([0, 0, 0.0], [25.0, 16.0, 0.2], reflectivity=0.35))
objs.append(Comment("metal decking (other) on the first floor, west four bays, on the beams"))
for i in range(2):
    for j in range(2):
        objs.append(box([(XS[i] + XS[i + 1]) / 2, (YS[j] + YS[j + 1]) / 2, LEVELS[0] + 0.2 + 0.03],
                        [5.9, 4.9, 0.06], reflectivity=0.6))
bund = Lattice(**{"class": "other", "reflectivity": 0.4, "joints": False, "profile": SEC})
bund.comment("steel bundles laid out for erection (other, ambiguous: I-beams like the frame's): "
             "six I 150 x 300 x 9 m and four I 300 x 6 m columns on timber dunnage")
for k in range(6):
    y = -13.0 + 0.32 * k
    bund.node(f"b{k}a", [-8.0, y, 0.35])
    bund.node(f"b{k}b", [1.0, y, 0.35])
    bund.member(f"b{k}a", f"b{k}b")
for k in range(4):
    x = 6.0 + 0.35 * k
    bund.node(f"k{k}a", [x, -11.0, 0.4])
    bund.node(f"k{k}b", [x, -17.0, 0.4])
    bund.member(f"k{k}a", f"k{k}b", profile=COL)
objs.append(dict(bund.obj(), ambiguous=True))
objs += [
    Comment("dunnage baulks (other) under the bundles"),
    box([-7.0, -12.2, 0.1], [0.2, 2.6, 0.2], reflectivity=0.3),
    box([0.0, -12.2, 0.1], [0.2, 2.6, 0.2], reflectivity=0.3),
    box([6.5, -12.0, 0.12], [1.8, 0.2, 0.24], reflectivity=0.3),
    box([6.5, -16.0, 0.12], [1.8, 0.2, 0.24], reflectivity=0.3),
    Comment("scaffold stair tower against the east end (other, ambiguous: a tube lattice)"),
    {"type": "scaffold", "class": "other", "boards_class": "other", "ambiguous": True, "bays": 2, "lifts": 5,
     "bay_length": 2.5, "width": 1.3, "lift_height": 2.0, "boards": "all",
     "position": Flow([13.2, 0.0, 0.0]), "rotation_deg": Flow([0, 0, 90]), "on_ground": True},
    Comment("a scissor lift inside the frame (per cloud) and a telescopic crane beside it (other)"),
    {"type": "box", "class": "other", "size": Flow([2.5, 1.2, 1.0]),
     "position": Flow([uniform(-10, 10), uniform(-6, 6), 0.6]), "rotation_deg": Flow([0, 0, uniform(0, 360)]),
     "reflectivity": 0.5},
    {"type": "box", "class": "other", "size": Flow([2.4, 1.2, 0.12]),
     "position": Flow([uniform(-10, 10), uniform(-6, 6), uniform(2.0, 3.4)]), "reflectivity": 0.5},
    ground_box(T, -4.0, 13.0, [10.0, 2.8, 3.2], reflectivity=0.5),
    rod_box([-4.0, 13.0, 3.6], [-2.0, 8.4, 14.5], 0.7, reflectivity=0.5),
    Comment("site cabins, containers, a welfare unit, deck sheet stacks, bins, spoil (other)"),
    ground_box(T, -22.0, -6.0, [6.06, 2.44, 2.59], yaw=90, reflectivity=0.5),
    ground_box(T, -22.0, 0.0, [6.06, 2.44, 2.59], yaw=90, reflectivity=0.5),
    ground_box(T, -22.0, 0.0, [6.06, 2.44, 2.59], yaw=90, sink=-2.59, reflectivity=0.5),
    crates(uniform(5, 12), [-20, -20, 0], [20, 20, 0], [uniform(1.0, 3.0), uniform(0.8, 1.2), uniform(0.3, 1.2)],
           keep_out=["frame"], keep_out_margin=0.5, reflectivity=0.5),
]
fence = Lattice(**{"class": "other", "reflectivity": 0.35, "joints": False,
                   "profile": profile("round_tube", 0.04, 0.04, 0.003)})
fence.comment("temporary fence panels (other, ambiguous: 40 mm tube frames) round the site, 3.5 m panels")
k = 0
for (xa, ya), (xb, yb) in (((-28, -22), (28, -22)), ((28, -22), (28, 22)), ((28, 22), (-28, 22))):
    n = int(max(abs(xb - xa), abs(yb - ya)) / 3.5)
    for m in range(n):
        x0, y0 = xa + (xb - xa) * m / n, ya + (yb - ya) * m / n
        x1, y1 = xa + (xb - xa) * (m + 1) / n, ya + (yb - ya) * (m + 1) / n
        g = max(T.h(x0, y0), T.h(x1, y1))
        p = [fence.node(f"f{k}{c}", v) for c, v in
             (("a", [x0, y0, g + 0.15]), ("b", [x1, y1, g + 0.15]), ("c", [x1, y1, g + 2.0]), ("d", [x0, y0, g + 2.0]))]
        for u, v in zip(p, p[1:] + p[:1]):
            fence.member(u, v)
        k += 1
objs.append(dict(fence.obj(), ambiguous=True))
objs.append(trees(uniform(3, 8), 30, 45, s=(0.6, 1.1)))
header = [
    "Blind validation family B8 - steel building frame under construction on a site.",
    "Stands for: a 24 x 15 m three-storey steel frame being erected: 20 I 300 columns on a 6 x 5 m",
    "grid (the east column line stops at 8 m, splice stubs stand 1.2 m above 12 m over the west end),",
    "I 180 x 400 main beams along y and I 150 x 300 secondary beams along x at 4, 8 and 12 m (the",
    "third floor only over the west half), hollow 150 X bracing in one bay of each long side;",
    "decking on four first-floor bays; a scaffold stair tower against the east end, a scissor",
    "lift raised under the first floor (per cloud), a telescopic crane's boom over the frame,",
    "steel bundles laid out on dunnage, cabins and containers, pallets, spoil heaps, a temporary",
    "fence, trees.",
    "Ambiguous (class other, ambiguous: true): the steel bundles (I-beams of the frame's own",
    "sections lying 1-6 m from it), the scaffold stair tower (48 mm tubes, boards, against the",
    "frame), the fence panels (40 mm tube frames). Not ambiguous: decking, slab, crane, lift, cabins.",
    "Sensor: on_structure on any frame member (face_normal, 25 cm off): on a beam's flange or web,",
    "or on its side on a column, 0.1-13 m up.",
    "Exercises: open-section I-beams in an orthogonal grid; a half-built top storey; beams of the",
    "same section lying on the ground; a tube tower against the frame.",
    *generator_line("gen_steel_frame_site.py"),
]
sensor = {"placement": "on_structure", "members": Flow({"objects": ["frame"]}),
          "orientation": "face_normal", "mount_height": 0.25, "jitter": 0.02, "clearance": 0.05}
write_scene(path("steel_frame_site"), header, "blind_steel_frame_site", T.spec(), objs, sensor)
print(f"{lat.count()} members, {bund.count()} bundle beams, {fence.count()} fence tubes")
