#!/usr/bin/python3
# Writes scenes/validation/blind/catenary_portal.yaml: two lattice catenary portals (square angle
# columns and a Warren box boom) over four electrified tracks in a shallow cutting, with the
# overhead line (wires, drop tubes, registration arms), rails on ballast, a train, lineside kit.
# Rerun: /usr/bin/python3 tools/validation/blind/gen_catenary_portal.py   (or tools/validation/make-all.sh)
from blindgen import (Comment, Flow, Lattice, Terrain, box, box_truss, crates, generator_line,
                      ground_box, path, profile, square_column, trees, uniform, write_scene)

CUT = [(sx * 31, y, 4.5, 8.0) for sx in (-1, 1) for y in range(-60, 61, 12)]   # cutting sides
T = Terrain([120, 130], [150, 160], slope=(0.0, 0.012), bumps=CUT + [(-12, 40, 0.6, 4)])
TRACKS = (-6.75, -2.25, 2.25, 6.75)
PORTALS = (-24.0, 24.0)
ROLL = [0.6875, 0, 0]             # atan(0.012): ballast, rails and troughs follow the line's grade
COL_X, COL_W, TOP = 11.0, 0.6, 7.6
LEG = profile("l_angle", 0.08, 0.08, 0.008)
BRACE = profile("l_angle", 0.05, 0.05, 0.005)
CHORD = profile("l_angle", 0.075, 0.075, 0.007)
WEB = profile("l_angle", 0.045, 0.045, 0.005)

lat = Lattice(**{"class": "structure", "reflectivity": 0.4, "profile": BRACE, "joints": False})
objs = []
for p, yc in enumerate(PORTALS):
    for s, xc in enumerate((-COL_X, COL_X)):
        g = max(T.h(xc + dx, yc + dy) for dx in (-0.5, 0.5) for dy in (-0.5, 0.5))
        lat.comment(f"portal {p} column {s}: 0.6 m square, L 80 legs heel out, L 50 zig-zag "
                    f"bracing, 9 panels from its base plate {g + 0.25:.2f} to {TOP}")
        square_column(lat, f"c{p}{s}", (xc, yc), g + 0.25, TOP, COL_W, COL_W, 9, "zigzag", LEG, BRACE)
        objs.append(box([xc, yc, g - 0.2], [1.2, 1.2, 0.9], reflectivity=0.35))
    lat.comment(f"portal {p} boom: 22.6 m four-chord Warren box truss, 0.6 x 0.9 m, L 75 chords, "
                "L 45 lacing on all four faces, resting on the column heads")
    box_truss(lat, f"b{p}", -COL_X - COL_W / 2, COL_X + COL_W / 2, 19, lambda t: (COL_W, 0.9),
              CHORD, WEB, pattern="warren", y0=yc, z0=TOP)
objs.insert(0, dict(lat.obj(), name="portals"))
objs.insert(1, Comment("column foundations (other)"))

ole = Lattice(**{"class": "other", "reflectivity": 0.45, "joints": False,
                 "profile": profile("round_tube", 0.055, 0.055, 0.004)})
ole.comment("overhead line (other, ambiguous): per track a 55 mm drop tube from the boom, a "
            "registration arm and a 45 mm steady arm at each portal; contact and catenary wires "
            "(30 mm with clamps) over the whole scene")
wire = profile("round_bar", 0.03)
for t, xt in enumerate(TRACKS):
    for p, yc in enumerate(PORTALS):
        a = ole.node(f"d{t}{p}a", [xt + 0.3, yc, TOP])
        b = ole.node(f"d{t}{p}b", [xt + 0.3, yc, 5.9])
        c = ole.node(f"d{t}{p}c", [xt - 0.4, yc, 5.65])
        ole.member(a, b)
        ole.member(b, c, profile=profile("round_tube", 0.045, 0.045, 0.004))
    for w, (z, dx) in enumerate(((5.6, -0.4), (6.9, 0.0))):
        ole.node(f"w{t}{w}a", [xt + dx, -64.0, z])
        ole.node(f"w{t}{w}b", [xt + dx, 64.0, z])
        ole.member(f"w{t}{w}a", f"w{t}{w}b", profile=wire)
objs.append(dict(ole.obj(), ambiguous=True))

objs.append(Comment("ballast beds and rails (other): 3.4 m beds 0.35 m high, rails 70 x 150 mm"))
for xt in TRACKS:
    gz = T.h(xt, 0.0)
    objs.append(box([xt, 0, gz + 0.1], [3.4, 128, 0.5], reflectivity=0.25, rotation_deg=ROLL))
    for dx in (-0.75, 0.75):
        objs.append(box([xt + dx, 0, gz + 0.43], [0.07, 128, 0.15], reflectivity=0.6, rotation_deg=ROLL))
objs += [
    Comment("a train on one track (other): three 20 m cars, position along the line per cloud"),
    {"type": "parallelepipeds", "class": "other", "count": 3, "size": Flow([2.9, 19.8, 3.9]),
     "position": Flow({"uniform": [[2.25, -60, 0.6], [2.25, 60, 0.6]]}), "on_ground": True, "rotation": "rpy",
     "rotation_deg": Flow(ROLL),
     "no_overlap": True, "reflectivity": 0.55},
    Comment("lineside: cable troughs, a location cabinet beside a column, a signal, relay room"),
    box([-9.6, 0, T.h(-9.6, 0) + 0.1], [0.45, 128, 0.35], reflectivity=0.4, rotation_deg=ROLL),
    box([9.6, 0, T.h(9.6, 0) + 0.1], [0.45, 128, 0.35], reflectivity=0.4, rotation_deg=ROLL),
    ground_box(T, 12.2, -23.6, [0.9, 0.6, 1.6], yaw=0, reflectivity=0.55),
    ground_box(T, -12.0, 26.0, [1.2, 0.8, 1.8], reflectivity=0.55),
    ground_box(T, 9.2, 8.0, [0.15, 0.15, 4.5], reflectivity=0.4),
    box([8.95, 8.0, T.h(9.2, 8.0) + 4.2], [0.35, 0.25, 1.1], reflectivity=0.2),
    ground_box(T, -16.5, -8.0, [4.0, 6.0, 3.2], reflectivity=0.45),
]
fence = Lattice(**{"class": "other", "reflectivity": 0.3, "joints": False,
                   "profile": profile("box", 0.08, 0.08)})
fence.comment("palisade line fences 14 m either side (other, ambiguous): posts every 2.75 m and "
              "two rails, all bar-like")
for s, xf in enumerate((-14.0, 14.0)):
    ys = [-60 + 2.75 * k for k in range(44)]
    for k, y in enumerate(ys):
        g = T.h(xf, y)
        fence.node(f"f{s}{k}a", [xf, y, g - 0.1])
        fence.node(f"f{s}{k}b", [xf, y, g + 1.8])
        fence.member(f"f{s}{k}a", f"f{s}{k}b")
        for r, z in (("l", 0.4), ("h", 1.6)):
            fence.node(f"f{s}{k}{r}", [xf, y, g + z])
            if k:
                fence.member(f"f{s}{k - 1}{r}", f"f{s}{k}{r}", profile=profile("flat_bar", 0.05, 0.1))
objs.append(dict(fence.obj(), ambiguous=True))
objs += [
    Comment("trees and scrub on the cutting sides, some within 1 m of a column; spoil and sleepers"),
    {"type": "trees", "species": Flow({"choice": ["oak", "pine"]}), "count": uniform(8, 16),
     "position": Flow({"uniform": [[17, -60, 0], [34, 60, 0]]}),
     "scale": Flow([uniform(0.5, 1.0), uniform(0.5, 1.0), uniform(0.5, 1.1)])},
    {"type": "trees", "species": Flow({"choice": ["oak", "pine"]}), "count": uniform(8, 16),
     "position": Flow({"uniform": [[-34, -60, 0], [-17, 60, 0]]}),
     "scale": Flow([uniform(0.5, 1.0), uniform(0.5, 1.0), uniform(0.5, 1.1)])},
    {"type": "trees", "species": "oak", "count": 2,
     "position": Flow({"uniform": [[12.2, -26.5, 0], [13.0, -25.5, 0]]}),
     "scale": Flow([uniform(0.3, 0.5), uniform(0.3, 0.5), uniform(0.4, 0.7)])},
    crates(uniform(6, 14), [-13, -60, 0], [13, 60, 0], [uniform(0.3, 2.6), uniform(0.2, 0.3), uniform(0.15, 0.25)],
           reflectivity=0.3, keep_out=["portals"], keep_out_margin=0.3),
]
header = [
    "Blind validation family B2 - railway catenary portals over four tracks in a cutting.",
    "Stands for: two headspan-free overhead-line portals 48 m apart: 7.6 m square lattice columns",
    "(0.6 m, L 80 legs heel out, L 50 zig-zag bracing, 9 panels) on concrete foundations either side",
    "of four tracks, carrying a 22.6 m four-chord Warren box boom (0.6 x 0.9 m, L 75 chords, L 45",
    "lacing on every face). Under it the overhead line, ballast beds with rails, a 3-car train",
    "placed anew per cloud, cable troughs, a location cabinet, a signal, a relay room, palisade",
    "fences 14 m out, and trees on the cutting sides (two within about 1 m of a column).",
    "Ambiguous (class other, ambiguous: true): the overhead line - 55 mm drop tubes hung from the",
    "booms, registration and steady arms (45 mm), contact and catenary wires (30 mm, straight,",
    "128 m long, passing 0.1-2 m under the boom) - and the palisade fences (bar posts and rails).",
    "Not ambiguous: rails and ballast (on the ground), train, cabinets, foundations, sleepers.",
    "Sensor: on_structure on any portal member (face_normal, 25 cm off): on a boom chord 7.6-8.5 m",
    "up looking along or across the tracks, or on its side on a column.",
    "Exercises: wires parallel to and under a lattice boom; a boom whose chords are in line with",
    "long rails and troughs; a cutting that rises 4 m either side; a train as a large plane nearby.",
    *generator_line("gen_catenary_portal.py"),
]
sensor = {"placement": "on_structure", "members": Flow({"objects": ["portals"]}),
          "orientation": "face_normal", "mount_height": 0.25, "jitter": 0.02, "clearance": 0.05}
write_scene(path("catenary_portal"), header, "blind_catenary_portal", T.spec(), objs, sensor)
print(f"{lat.count()} members, {ole.count()} line parts, {fence.count()} fence bars")
