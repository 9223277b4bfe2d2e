#!/usr/bin/python3
# Writes scenes/validation/final/floodlight_mast.yaml: a 40 m stadium floodlight mast (square
# tube lattice with diamond bracing) topped by a tilted lattice headframe carrying 30 floodlights,
# a grated head platform and handrails; sensor on the headframe, 38-46 m up: no ground in range.
# Rerun: /usr/bin/python3 tools/validation/final/gen_floodlight_mast.py   (or tools/validation/make-all.sh)
import math

from finalgen import (CORNERS, Comment, Flow, Lattice, ambiguous, box, choice, profile, repo_path, rod_box,
                      uniform, write_scene)

H, PANELS, W0, W1 = 40.0, 10, 3.2, 1.6
LEG = profile("round_tube", 0.168, 0.168, 0.008)
BRACE = profile("round_tube", 0.06, 0.06, 0.004)
STRUT = profile("round_tube", 0.076, 0.076, 0.005)
FRAME = profile("hollow_box", 0.12, 0.12, 0.006)
RAIL = profile("hollow_box", 0.08, 0.12, 0.005)
TILT = math.radians(15)          # the headframe leans 15 deg forward (+y), towards the pitch
HF_W, HF_H, ROWS = 9.0, 5.0, 5


def half(z):
    return (W0 + (W1 - W0) * z / H) / 2


mast = Lattice(**{"class": "structure", "reflectivity": 0.5, "profile": BRACE, "joints": False})
mast.comment("mast: 168 mm tube legs, 76 mm struts at every 4 m panel, diamond bracing (60 mm): "
             "braces joining the mid-points of each face panel's legs and of its top and bottom struts")
for i in range(PANELS + 1):
    z = H * i / PANELS
    for k, (sx, sy) in enumerate(CORNERS):
        mast.node(f"{i}{'abcd'[k]}", [sx * half(z), sy * half(z), z])
for i in range(PANELS):
    zm = H * (i + 0.5) / PANELS
    for k, (sx, sy) in enumerate(CORNERS):
        c, n = "abcd"[k], "abcd"[(k + 1) % 4]
        mast.node(f"{i}{c}m", [sx * half(zm), sy * half(zm), zm])
    for k in range(4):
        c, n = "abcd"[k], "abcd"[(k + 1) % 4]
        mast.member(f"{i}{c}", f"{i}{c}m", profile=LEG, part=1)
        mast.member(f"{i}{c}m", f"{i + 1}{c}", profile=LEG, part=1)
        mast.member(f"{i + 1}{c}", f"{i + 1}{n}", profile=STRUT, part=2)
        lo, hi = mast.nodes[f"{i}{c}"], mast.nodes[f"{i}{n}"]
        mast.node(f"{i}{c}{n}b", [(lo[j] + hi[j]) / 2 for j in range(3)])
        lo, hi = mast.nodes[f"{i + 1}{c}"], mast.nodes[f"{i + 1}{n}"]
        mast.node(f"{i}{c}{n}t", [(lo[j] + hi[j]) / 2 for j in range(3)])
        for a, b in ((f"{i}{c}m", f"{i}{c}{n}b"), (f"{i}{c}{n}b", f"{i}{n}m"),
                     (f"{i}{n}m", f"{i}{c}{n}t"), (f"{i}{c}{n}t", f"{i}{c}m")):
            mast.member(a, b, part=3)
mast.comment("plan diagonals at every second level")
for i in range(2, PANELS + 1, 2):
    mast.member(f"{i}a", f"{i}c", profile=STRUT, part=2)

head = Lattice(**{"class": "structure", "reflectivity": 0.5, "profile": FRAME, "joints": True})
head.comment("headframe: a 9 x 5 m frame of 120 mm boxes leaning 15 deg towards +y, on two raking "
             "struts from the mast head; five 80x120 mm lamp rails across it")
y0, z0 = half(H) + 0.3, H + 0.4
up = [0.0, math.sin(TILT), math.cos(TILT)]


def hp(x, s):
    return [x, y0 + s * up[1], z0 + s * up[2]]


for r in range(ROWS + 1):
    s = HF_H * r / ROWS
    for x in (-HF_W / 2, -HF_W / 6, HF_W / 6, HF_W / 2):
        head.node(f"h{r}_{x:+.1f}", hp(x, s))
xs = (-HF_W / 2, -HF_W / 6, HF_W / 6, HF_W / 2)
for r in range(ROWS + 1):
    for a, b in zip(xs, xs[1:]):
        head.member(f"h{r}_{a:+.1f}", f"h{r}_{b:+.1f}", profile=(FRAME if r in (0, ROWS) else RAIL))
for r in range(ROWS):
    for x in xs:
        head.member(f"h{r}_{x:+.1f}", f"h{r + 1}_{x:+.1f}")
for x in (-HF_W / 2, HF_W / 2):
    head.member(f"h0_{x:+.1f}", f"h{ROWS}_{-x:+.1f}", profile=RAIL, part=3)
head.comment("the frame's seat on the mast head and two raking back struts")
for k, (sx, sy) in enumerate(CORNERS):
    head.node(f"m{k}", [sx * half(H), sy * half(H), H])
head.member("m0", f"h0_{HF_W / 6:+.1f}")
head.member("m1", f"h0_{-HF_W / 6:+.1f}")
head.member("m0", f"h0_{HF_W / 2:+.1f}")
head.member("m1", f"h0_{-HF_W / 2:+.1f}")
head.member("m3", f"h{ROWS}_{HF_W / 6:+.1f}")
head.member("m2", f"h{ROWS}_{-HF_W / 6:+.1f}")

objs = [dict(mast.obj(), name="mast"), dict(head.obj(), name="headframe")]
objs.append(Comment("30 floodlights (other, 0.7 x 0.45 x 0.6 m) in front of the five rails"))
for r in range(1, ROWS + 1):
    s = HF_H * (r - 0.5) / ROWS
    for k in range(6):
        x = -HF_W / 2 + HF_W * (k + 0.5) / 6
        c = hp(x, s)
        objs.append(box([c[0], c[1] + 0.45 * math.cos(TILT), c[2] - 0.45 * math.sin(TILT)],
                        [0.7, 0.45, 0.6], reflectivity=0.7,
                        rotation_deg=[-math.degrees(TILT), 0, 0]))
objs += [
    Comment("head platform (other): 0.05 m grating 5 x 3.6 m round the mast at 40 m, and its "
            "handrails (42 mm, 1.1 m up - slender, around the members: ambiguous)"),
    box([0.0, 0.0, H - 0.1], [5.0, 3.6, 0.05], reflectivity=0.4),
    ambiguous(rod_box([-2.5, -1.8, H + 1.0], [2.5, -1.8, H + 1.0], 0.042)),
    ambiguous(rod_box([-2.5, -1.8, H + 1.0], [-2.5, 1.8, H + 1.0], 0.042)),
    ambiguous(rod_box([2.5, -1.8, H + 1.0], [2.5, 1.8, H + 1.0], 0.042)),
    ambiguous(rod_box([-2.5, -1.8, H - 0.1], [-2.5, -1.8, H + 1.0], 0.042)),
    ambiguous(rod_box([2.5, -1.8, H - 0.1], [2.5, -1.8, H + 1.0], 0.042)),
    ambiguous(rod_box([-2.5, 1.8, H - 0.1], [-2.5, 1.8, H + 1.0], 0.042)),
    ambiguous(rod_box([2.5, 1.8, H - 0.1], [2.5, 1.8, H + 1.0], 0.042)),
    Comment("rest platform (other) at 20 m, a lightning finial (other) above the headframe"),
    box([0.0, 0.0, 19.9], [3.2, 3.2, 0.05], reflectivity=0.4),
    ambiguous(rod_box([0.0, 0.0, H], [0.0, 0.0, H + 8.0], 0.05)),
    Comment("aircraft-warning lamps and junction boxes (other) on the head, per cloud"),
    {"type": "parallelepipeds", "class": "other", "count": uniform(2, 5),
     "size": Flow([uniform(0.25, 0.6), uniform(0.2, 0.4), uniform(0.3, 0.8)]),
     "position": Flow({"uniform": [[-2.2, -1.6, H + 0.3], [2.2, 1.5, H + 0.6]]}),
     "no_overlap": True, "sensor_clearance": 0.4, "reflectivity": 0.6},
    Comment("the stadium: a stand (other) 12-30 m off with its roof 18-22 m up, the pitch (ground)"),
    box([0.0, 22.0, 5.0], [60.0, 16.0, 10.0], reflectivity=0.4),
    box([0.0, 22.0, 20.0], [62.0, 18.0, 0.4], reflectivity=0.5),
    {"type": "trees", "species": choice("oak", "pine"), "count": uniform(2, 6), "distance": uniform(8, 16),
     "scale": Flow([uniform(0.7, 1.2), uniform(0.7, 1.2), uniform(0.7, 1.3)])},
]

header = [
    "Final validation family F9 - stadium floodlight mast: high up on the headframe, no ground.",
    "Stands for: a 40 m floodlight mast (square, 3.2 -> 1.6 m, 10 panels of 4 m; 168 mm tube legs,",
    "76 mm struts, 60 mm diamond bracing, plan diagonals) with a 9 x 5 m headframe of 120 mm boxes",
    "leaning 15 deg over the pitch on raking struts, five 80x120 mm lamp rails carrying 30",
    "floodlights; a grated head platform with handrails, a rest platform at 20 m, a lightning",
    "finial, warning lamps and junction boxes; a stand whose roof is 20 m up, 13 m away.",
    "Class other: the floodlights (bulky, clamped to the rails), the platforms' gratings (planes",
    "through the legs); marked ambiguous (scored apart): the handrails (42 mm tubes around the",
    "members), the finial (50 mm).",
    "Sensor: on_structure on the headframe (face_normal, 25 cm off): 40-46 m above the pitch, so",
    "the ground is beyond the OS1's 30 m range; the stand roof is the only big surface in view.",
    "Exercises: no ground in the cloud (a ground fit must not grab the headframe, the platform",
    "grating or the stand roof); a lattice dense with bulky lamps; a sensor facing its own",
    "members at 0.25 m with the far scene 20+ m away.",
    "Generated by tools/validation/final/gen_floodlight_mast.py (rerun: /usr/bin/python3 "
    "tools/validation/final/gen_floodlight_mast.py).",
]
ground = {"type": "plane", "size": Flow([120, 120]), "reflectivity": 0.25}
sensor = {"placement": "on_structure", "members": Flow({"objects": ["headframe"]}),
          "orientation": "face_normal", "mount_height": 0.25, "jitter": 0.03, "clearance": 0.05}
write_scene(repo_path("scenes", "validation", "final", "floodlight_mast.yaml"), header,
            "final_floodlight_mast", ground, objs, sensor)
print(f"{mast.count()} mast members, {head.count()} headframe members")
