#!/usr/bin/python3
# Writes scenes/validation/crane_jib.yaml: a tower crane - square lattice mast, 30 m triangular
# lattice jib, counter-jib with ballast (other) - on a building site, sensor on the structure.
# Rerun: /usr/bin/python3 tools/validation/gen_crane_jib.py   (or tools/validation/make-all.sh)

from scenegen import Comment, Flow, Lattice, box, profile, repo_path, uniform, write_scene

MAST_H, MAST_PANEL, MHALF = 18.0, 2.0, 0.8
JIB_Z, JIB_LEN, JIB_PANEL, JIB_HW, JIB_H = 18.6, 30.0, 2.0, 0.6, 1.3
CJIB_LEN = 10.0
M_CHORD = profile("hollow_box", 0.14, 0.14, 0.01)
M_DIAG = profile("hollow_box", 0.07, 0.07, 0.005)
J_CHORD = profile("round_tube", 0.11, 0.11, 0.008)
J_DIAG = profile("round_tube", 0.05, 0.05, 0.004)
C_CHORD = profile("i_beam", 0.16, 0.24, 0.012)
TIE = profile("round_bar", 0.06, 0.06)
CORNERS = {"a": (1, 1), "b": (-1, 1), "c": (-1, -1), "d": (1, -1)}
ORDER = "abcd"

lat = Lattice(**{"class": "structure", "reflectivity": 0.5, "profile": M_DIAG, "joints": False})
npan = int(MAST_H / MAST_PANEL)
for i in range(npan + 1):
    for c, (sx, sy) in CORNERS.items():
        lat.node(f"m{i}{c}", [sx * MHALF, sy * MHALF, i * MAST_PANEL])
lat.comment("mast: 140 mm hollow-box chords, Warren diagonals on every face, struts every panel")
for i in range(npan):
    for k, c in enumerate(ORDER):
        nx = ORDER[(k + 1) % 4]
        lat.member(f"m{i}{c}", f"m{i + 1}{c}", profile=M_CHORD)
        lo, hi = (c, nx) if i % 2 == 0 else (nx, c)
        lat.member(f"m{i}{lo}", f"m{i + 1}{hi}")
for i in range(1, npan + 1):
    for k, c in enumerate(ORDER):
        lat.member(f"m{i}{c}", f"m{i}{ORDER[(k + 1) % 4]}")

lat.comment("jib: triangular section, two bottom chords (y = +-0.6) and a top chord 1.3 m up,")
lat.comment("110 mm tubes, 50 mm Warren lacing on the two sloping faces and the bottom face")
nj = int(JIB_LEN / JIB_PANEL)
for i in range(nj + 1):
    x = MHALF + i * JIB_PANEL
    lat.node(f"jl{i}", [x, JIB_HW, JIB_Z])
    lat.node(f"jr{i}", [x, -JIB_HW, JIB_Z])
    if i < nj:
        lat.node(f"jt{i}", [x + JIB_PANEL / 2, 0, JIB_Z + JIB_H])
lat.node("jtip", [MHALF + JIB_LEN, 0, JIB_Z + 0.2])
for i in range(nj):
    lat.member(f"jl{i}", f"jl{i + 1}", profile=J_CHORD)
    lat.member(f"jr{i}", f"jr{i + 1}", profile=J_CHORD)
    if i + 1 < nj:
        lat.member(f"jt{i}", f"jt{i + 1}", profile=J_CHORD)
    for s in "lr":
        lat.member(f"j{s}{i}", f"jt{i}", profile=J_DIAG)
        lat.member(f"jt{i}", f"j{s}{i + 1}", profile=J_DIAG)
    lat.member(f"jl{i}", f"jr{i}", profile=J_DIAG)
    lat.member(f"jl{i}", f"jr{i + 1}", profile=J_DIAG)
lat.member(f"jl{nj}", f"jr{nj}", profile=J_DIAG)
lat.member(f"jl{nj}", "jtip", profile=J_DIAG)
lat.member(f"jr{nj}", "jtip", profile=J_DIAG)
lat.member(f"jt{nj - 1}", "jtip", profile=J_CHORD)
lat.comment("jib root on the slewing frame: the jib's first nodes tie into the mast head")
lat.node("ha", [MHALF, MHALF, JIB_Z - 0.3])
lat.node("hd", [MHALF, -MHALF, JIB_Z - 0.3])
lat.node("hb", [-MHALF, MHALF, JIB_Z - 0.3])
lat.node("hc", [-MHALF, -MHALF, JIB_Z - 0.3])
for c in ORDER:
    lat.member(f"m{npan}{c}", f"h{c}", profile=M_CHORD)
lat.member("ha", "jl0", profile=M_CHORD)
lat.member("hd", "jr0", profile=M_CHORD)

lat.comment("tower head (A-frame apex 6 m above the slewing ring) and round-bar ties to jib and counter-jib")
lat.node("apex", [0, 0, JIB_Z + 6.0])
for c in ORDER:
    lat.member(f"h{c}", "apex", profile=M_CHORD)
lat.member("apex", f"jt{nj // 2}", profile=TIE)
lat.member("apex", f"jt{nj - 3}", profile=TIE)

lat.comment("counter-jib: two I-beam chords 10 m back with cross members; ties to the apex")
ncj = 5
for i in range(ncj + 1):
    x = -MHALF - i * (CJIB_LEN - MHALF) / ncj
    lat.node(f"cl{i}", [x, MHALF, JIB_Z - 0.3])
    lat.node(f"cr{i}", [x, -MHALF, JIB_Z - 0.3])
for i in range(ncj):
    lat.member(f"cl{i}", f"cl{i + 1}", profile=C_CHORD)
    lat.member(f"cr{i}", f"cr{i + 1}", profile=C_CHORD)
for i in range(ncj + 1):
    lat.member(f"cl{i}", f"cr{i}", profile=M_DIAG)
lat.member("apex", f"cl{ncj}", profile=TIE)
lat.member("apex", f"cr{ncj}", profile=TIE)

cx_end = -CJIB_LEN
objects = [
    lat.obj(),
    Comment("ballast blocks on the counter-jib, slewing unit, cab (other)"),
    box([cx_end + 1.0, 0, JIB_Z + 0.9], [1.8, 2.2, 2.2], reflectivity=0.35),
    box([cx_end + 3.0, 0, JIB_Z + 0.5], [1.6, 1.8, 1.4], reflectivity=0.35),
    box([0, 0, JIB_Z - 0.9], [1.8, 1.8, 0.5], reflectivity=0.5),
    box([1.6, 1.4, JIB_Z - 0.4], [1.6, 1.2, 2.2], reflectivity=0.6),
    Comment("trolley and hook block (other), anywhere along the jib"),
    {"type": "box", "class": "other", "size": Flow([1.2, 1.4, 0.4]),
     "position": Flow([uniform(5, 28), 0, JIB_Z - 0.25]), "reflectivity": 0.6},
    {"type": "box", "class": "other", "size": Flow([0.5, 0.5, 0.9]),
     "position": Flow([uniform(5, 28), 0, uniform(4, 15)]), "reflectivity": 0.6},
    Comment("mast base: concrete footing (other)"),
    box([0, 0, -0.5], [4.0, 4.0, 1.2], reflectivity=0.35),
    Comment("building under construction (other): slab edge and columns, shifting per cloud"),
    {"type": "box", "class": "other", "size": Flow([uniform(12, 20), uniform(8, 14), 0.3]),
     "position": Flow([uniform(10, 16), uniform(-12, -8), uniform(3, 7)])},
    {"type": "parallelepipeds", "class": "other", "count": uniform(6, 12),
     "size": Flow([0.4, 0.4, uniform(3, 7)]),
     "position": Flow({"uniform": [[4, -16, 1.5], [22, -5, 3.5]]}), "rotation": "rpy",
     "rotation_deg": Flow([0, 0, 0]), "no_overlap": True, "reflectivity": 0.4},
    Comment("site clutter: containers, pallets, rebar bundles (parallelepiped)"),
    {"type": "parallelepipeds", "count": uniform(8, 20),
     "size": Flow([uniform(0.8, 6.0), uniform(0.3, 2.4), uniform(0.2, 2.6)]),
     "position": Flow({"uniform": [[-25, -4, 0.3], [25, 25, 1.2]]}), "above_ground": True,
     "rotation": "rpy", "rotation_deg": Flow([0, 0, uniform(0, 360)]), "no_overlap": True,
     "sensor_clearance": 0.5},
    {"type": "trees", "species": Flow({"choice": ["oak", "pine"]}), "count": uniform(2, 6),
     "distance": uniform(15, 35)},
]
header = [
    "Validation family 9 - tower-crane jib (long horizontal triangular lattice) on a lattice mast.",
    "Stands for: a flat-top-with-head tower crane: 18 m square mast (1.6 m, 140 mm hollow-box",
    "chords, Warren-braced), a 30 m triangular jib (1.2 m wide, 1.3 m deep, 110 mm tube chords,",
    "50 mm lacing) at 18.6 m, a 10 m I-beam counter-jib with ballast blocks, a tower-head apex",
    "with round-bar ties; slewing unit, cab, trolley and hook (other; trolley and hook move",
    "along the jib per cloud); a building under construction, containers and pallets around.",
    "Gentle site terrain with spoil heaps. Sensor: on_structure (mast or jib), 25 cm off a face.",
    "Exercises: a long horizontal lattice far above the ground seen from on it (ground at 18 m,",
    "near the edge of range), its chords and lacing receding to grazing angles; a vertical",
    "lattice and a horizontal one in the same cloud; heavy boxes (ballast, cab) on the members.",
    "Generated by tools/validation/gen_crane_jib.py (rerun: /usr/bin/python3 tools/validation/gen_crane_jib.py).",
]
ground = {"type": "terrain", "size": Flow([100, 100]), "cells": Flow([100, 100]), "amplitude": 0.3,
          "wavelength": 20, "octaves": 2, "seed": 9,
          "bumps": [Flow({"at": [-15, 12], "height": 2.0, "radius": 3}),
                    Flow({"at": [20, 15], "height": 1.2, "radius": 2.5})],
          "reflectivity": 0.22}
sensor = {"placement": "on_structure", "mount_height": 0.25, "jitter": 0.04, "clearance": 0.05}
write_scene(repo_path("scenes", "validation", "crane_jib.yaml"), header, "val_crane_jib",
            ground, objects, sensor)
print(f"{lat.count()} members")
