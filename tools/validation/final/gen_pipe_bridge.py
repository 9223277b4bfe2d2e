#!/usr/bin/python3
# Writes scenes/validation/final/pipe_bridge.yaml: a 36 m box-truss pipe bridge on two lattice
# trestles across a plant road, its pipes and cable trays (other) running through it on the
# cross beams; sensor on the truss.
# Rerun: /usr/bin/python3 tools/validation/final/gen_pipe_bridge.py   (or tools/validation/make-all.sh)
from finalgen import (Comment, Flow, Lattice, ambiguous, box, box_truss, choice, profile, repo_path, rod_box,
                      square_column, uniform, write_scene)

SPAN, PANELS = 36.0, 12          # truss from x = -18 to 18, 3 m panels
W, DEPTH, Z0 = 3.0, 2.6, 7.0     # width, depth, bottom chords' axis height
TRESTLE_X, TRESTLE_W = (-12.0, 12.0), 3.0
CHORD = profile("i_beam", 0.2, 0.2, 0.012)
WEB = profile("hollow_box", 0.12, 0.12, 0.006)
PLAN = profile("l_angle", 0.08, 0.08, 0.007)
LEG = profile("hollow_box", 0.2, 0.2, 0.01)
TBRACE = profile("l_angle", 0.1, 0.1, 0.008)

lat = Lattice(**{"class": "structure", "reflectivity": 0.42, "profile": WEB, "joints": False})
lat.comment("truss: I 200 chords, 120 mm box verticals and Pratt diagonals on both sides, L 80 X "
            "plan bracing top and bottom; every bottom cross strut is a pipe support")
box_truss(lat, "t", -SPAN / 2, SPAN / 2, PANELS, lambda t: (W, DEPTH), CHORD, WEB, "pratt",
          z0=Z0, web_faces=("s", "n"))
for i in range(PANELS):
    for lo, hi in (("ts", "tn"), ("bs", "bn")):
        a, b = (f"t_{i}{lo}", f"t_{i + 1}{hi}") if i % 2 == 0 else (f"t_{i}{hi}", f"t_{i + 1}{lo}")
        lat.member(a, b, profile=PLAN, part=3)
lat.comment("trestles: 3 m square towers of 200 mm box legs and L 100 X bracing up to the chords")
for j, x in enumerate(TRESTLE_X):
    square_column(lat, f"r{j}", (x, 0.0), 0.0, Z0 - 0.1, TRESTLE_W, TRESTLE_W, 3, "x", LEG, TBRACE)

objs = [dict(lat.obj(), name="bridge")]
zsup = Z0 + 0.06                 # top of the bottom cross struts (120 mm)
pipes = [(-1.05, 0.50), (-0.35, 0.40), (0.25, 0.32), (0.75, 0.22), (1.15, 0.16), (1.30, 0.10)]
pipe_lat = Lattice(**{"class": "other", "reflectivity": 0.55, "joints": False,
                      "profile": profile("round_tube", 0.2, 0.2, 0.01)})
pipe_lat.comment("pipes 100-500 mm (other) on the bottom cross struts, from beyond one end to the other, "
                 "dropping to grade at the -x end")
for k, (y, d) in enumerate(pipes):
    z = zsup + d / 2
    pipe_lat.node(f"p{k}a", [-SPAN / 2 - 6.0, y, z])
    pipe_lat.node(f"p{k}b", [SPAN / 2 + 6.0, y, z])
    pipe_lat.node(f"p{k}g", [-SPAN / 2 - 6.0, y, 0.6])
    prof = profile("round_tube", d, d, round(max(0.006, d * 0.04), 4), 20)
    pipe_lat.member(f"p{k}a", f"p{k}b", profile=prof)
    pipe_lat.member(f"p{k}a", f"p{k}g", profile=prof)
pipe_lat.comment("two 250 mm pipes on the top cross struts")
for k, y in enumerate((-0.8, 0.8)):
    z = Z0 + DEPTH + 0.06 + 0.125
    pipe_lat.node(f"q{k}a", [-SPAN / 2 - 3.0, y, z])
    pipe_lat.node(f"q{k}b", [SPAN / 2 + 3.0, y, z])
    pipe_lat.member(f"q{k}a", f"q{k}b", profile=profile("round_tube", 0.25, 0.25, 0.01, 20))
objs.append(ambiguous(pipe_lat.obj()))
objs += [
    Comment("cable trays (other): 0.6 x 0.1 m ladders hung 0.5 m under the top chords on each side"),
    ambiguous(box([0.0, -W / 2 + 0.45, Z0 + DEPTH - 0.6], [SPAN, 0.6, 0.1], reflectivity=0.5)),
    ambiguous(box([0.0, W / 2 - 0.45, Z0 + DEPTH - 0.6], [SPAN, 0.6, 0.1], reflectivity=0.5)),
    Comment("pipe shoes / guides (other): small blocks under the big pipes at every strut"),
]
for i in range(PANELS + 1):
    x = -SPAN / 2 + i * SPAN / PANELS
    objs.append(box([x, -1.05, zsup - 0.06 + 0.02], [0.3, 0.3, 0.04], reflectivity=0.5))
objs.append(Comment("trestle footings (other)"))
for x in TRESTLE_X:
    objs.append(box([x, 0.0, -0.2], [4.0, 4.0, 0.6], reflectivity=0.35))
objs += [
    Comment("plant road under the span: a tanker / lorry and cars (parallelepiped) per cloud"),
    {"type": "parallelepipeds", "count": uniform(0, 1), "size": Flow([uniform(9, 12), 2.5, uniform(3.2, 3.8)]),
     "position": Flow({"uniform": [[-3, -3, 0], [3, 3, 0]]}), "on_ground": True,
     "rotation": "rpy", "rotation_deg": Flow([0, 0, uniform(85, 95)]), "sensor_clearance": 0.6},
    {"type": "parallelepipeds", "count": uniform(1, 4),
     "size": Flow([uniform(3.8, 5.2), uniform(1.7, 2.0), uniform(1.4, 2.0)]),
     "position": Flow({"uniform": [[-22, -12, 0], [22, -6, 0]]}), "on_ground": True,
     "rotation": "rpy", "rotation_deg": Flow([0, 0, uniform(0, 360)]), "no_overlap": True,
     "sensor_clearance": 0.6},
    Comment("process units (other): two storage tanks (as boxes), a pump house, valve skids"),
    box([-26.0, 10.0, 4.0], [9.0, 9.0, 8.0], reflectivity=0.6),
    box([26.0, 11.0, 5.0], [10.0, 10.0, 10.0], reflectivity=0.6),
    box(Flow([uniform(-8, 8), 8.0, 2.0]), [6.0, 4.0, 4.0], reflectivity=0.45),
    {"type": "parallelepipeds", "class": "other", "count": uniform(2, 5),
     "size": Flow([uniform(0.8, 2.5), uniform(0.8, 1.5), uniform(0.6, 1.8)]),
     "position": Flow({"uniform": [[-20, 3.5, 0], [20, 5.5, 0]]}), "on_ground": True,
     "rotation": "rpy", "rotation_deg": Flow([0, 0, uniform(0, 360)]), "no_overlap": True,
     "sensor_clearance": 0.5},
    Comment("road lighting columns (other, 0.15 m) and the bund wall (other)"),
    box([-6.0, -6.0, 4.5], [0.15, 0.15, 9.0], reflectivity=0.5),
    box([6.0, 6.0, 4.5], [0.15, 0.15, 9.0], reflectivity=0.5),
    box([0.0, 16.0, 0.6], [50.0, 0.3, 1.2], reflectivity=0.4),
    {"type": "trees", "species": choice("oak", "pine"), "count": uniform(2, 6),
     "position": Flow({"uniform": [[-30, -30, 0], [30, -18, 0]]}),
     "scale": Flow([uniform(0.7, 1.2), uniform(0.7, 1.2), uniform(0.7, 1.3)])},
]

header = [
    "Final validation family F6 - pipe bridge: box truss on lattice trestles, full of pipes.",
    "Stands for: a refinery / chemical-plant pipe bridge carrying a pipe rack over a plant road:",
    "a 36 m box truss 3.0 m wide and 2.6 m deep (12 panels of 3 m, I 200 chords, 120 mm box",
    "verticals and Pratt diagonals on both sides, L 80 X plan bracing top and bottom) 7-9.6 m up",
    "on two 3 m square trestles (200 mm box legs, L 100 X bracing). Six pipes 100-500 mm on the",
    "bottom cross struts and two 250 mm pipes on the top ones, running 3-6 m beyond the ends and",
    "dropping to grade at one end; two cable trays; shoes; footings; a lorry under the span, cars,",
    "tanks, a pump house, valve skids, lighting columns, a bund wall, trees. Flat ground.",
    "Class other: the pipe shoes (small blocks), the lighting columns (0.15 m, standing apart);",
    "marked ambiguous (scored apart): the pipes (round, long, level, resting on and running",
    "parallel to the chords inside the lattice), their vertical drops (as slender as the trestle",
    "legs), the cable trays.",
    "Sensor: on_structure on the truss or the trestles (face_normal, 25 cm off).",
    "Exercises: long slender non-structure inside a lattice, parallel to its members and touching",
    "them - the hardest case for a slenderness or connectivity rule; a lattice 7 m up over a road.",
    "Generated by tools/validation/final/gen_pipe_bridge.py (rerun: /usr/bin/python3 "
    "tools/validation/final/gen_pipe_bridge.py).",
]
ground = {"type": "plane", "size": Flow([90, 90]), "reflectivity": 0.25}
sensor = {"placement": "on_structure", "members": Flow({"objects": ["bridge"]}),
          "orientation": "face_normal", "mount_height": 0.25, "jitter": 0.03, "clearance": 0.05}
write_scene(repo_path("scenes", "validation", "final", "pipe_bridge.yaml"), header,
            "final_pipe_bridge", ground, objs, sensor)
print(f"{lat.count()} members, {pipe_lat.count()} pipe runs")
