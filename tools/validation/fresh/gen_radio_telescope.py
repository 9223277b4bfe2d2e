#!/usr/bin/python3
# Writes scenes/validation/fresh/radio_telescope.yaml: a 25 m radio telescope - the dish's radial
# backing truss under its surface panels, tilted to 50 deg elevation on a two-tower steel alidade,
# with the quadripod and feed cabin - in a fenced compound on a plain.
# Rerun: /usr/bin/python3 tools/validation/fresh/gen_radio_telescope.py
import math

from freshgen import (Comment, Flow, Lattice, ambiguous, axes_rpy, box, crates, cylinder,
                      generator_line, lerp, path, people, profile, square_column, sub, trees,
                      uniform, unit, vehicle, write_scene)

F, RIBS = 9.0, 16
RADII = [2.0, 4.2, 6.4, 8.5, 10.5, 12.5]
TILT = 40.0                      # from the zenith, towards +x: 50 deg elevation
AXLE_LOCAL = -3.5                # the elevation axle under the vertex, along y
HA = 9.5                         # axle height above the ground
TOP = profile("round_tube", 0.168, 0.168, 0.01)
BOT = profile("round_tube", 0.14, 0.14, 0.008)
WEB = profile("round_tube", 0.089, 0.089, 0.006)
HOOP = profile("round_tube", 0.1, 0.1, 0.006)
HUB = profile("hollow_box", 0.3, 0.3, 0.014)
TOP_HOOP = 16   # the top-layer hoops' own part id: with the top chords (8) they carry the panels, 0.14 m
#                 over them, so the sensor's stances skip both (a robot there would be out on the reflector)
ca, sa = math.cos(math.radians(TILT)), math.sin(math.radians(TILT))


def world(p):
    """Dish frame (vertex at the origin, axis +z) -> world: tilt about the axle, axle at HA."""
    x, y, z = p[0], p[1], p[2] - AXLE_LOCAL
    return [x * ca + z * sa, y, -x * sa + z * ca + HA]


def wdir(v):
    return [v[0] * ca + v[2] * sa, v[1], -v[0] * sa + v[2] * ca]


def depth(r):
    return 3.0 - 2.2 * (r - RADII[0]) / (RADII[-1] - RADII[0])


def top_local(i, k):
    r, a = RADII[i], 2 * math.pi * k / RIBS
    return [r * math.cos(a), r * math.sin(a), r * r / (4 * F)]


dish = Lattice(**{"class": "structure", "reflectivity": 0.5, "profile": WEB, "joints": False})
dish.comment("16 radial rib trusses (168 mm top chord on the paraboloid, 140 mm bottom chord, 89 mm "
             "verticals and diagonals), depth 3.0 m at the hub ring to 0.8 m at the rim")
for i, r in enumerate(RADII):
    for k in range(RIBS):
        t = top_local(i, k)
        dish.node(f"t{i}_{k}", world(t))
        dish.node(f"u{i}_{k}", world([t[0], t[1], t[2] - depth(r)]))
for k in range(RIBS):
    for i in range(len(RADII)):
        dish.member(f"t{i}_{k}", f"u{i}_{k}", part=1)
        if i + 1 < len(RADII):
            dish.member(f"t{i}_{k}", f"t{i + 1}_{k}", profile=TOP, part=8)
            dish.member(f"u{i}_{k}", f"u{i + 1}_{k}", profile=BOT, part=9)
            a, b = (f"u{i}_{k}", f"t{i + 1}_{k}") if i % 2 == 0 else (f"t{i}_{k}", f"u{i + 1}_{k}")
            dish.member(a, b, part=3)
dish.comment("hoops: top and bottom rings at every station (300 mm box at the hub ring), and one "
             "diagonal per bay between ribs in the bottom layer")
for i in range(len(RADII)):
    for k in range(RIBS):
        n = (k + 1) % RIBS
        prof = HUB if i == 0 else HOOP
        dish.member(f"t{i}_{k}", f"t{i}_{n}", profile=prof, part=TOP_HOOP)
        dish.member(f"u{i}_{k}", f"u{i}_{n}", profile=prof, part=2)
        if i + 1 < len(RADII) and (i + k) % 2 == 0:
            dish.member(f"u{i}_{k}", f"u{i + 1}_{n}", part=3)
dish.comment("cradle: the hub ring and the second ring onto the two axle bearings (300 mm boxes)")
for s in (-1, 1):
    dish.node(f"ax{s}", world([0.0, s * 4.2, AXLE_LOCAL]))
    for k in ((4 if s > 0 else 12), (3 if s > 0 else 13), (5 if s > 0 else 11)):
        dish.member(f"ax{s}", f"u1_{k}", profile=HUB, part=3)
    for k in (0, 8):
        dish.member(f"ax{s}", f"u0_{k}", profile=HUB, part=3)
objs = [dict(dish.obj(), name="dish")]

alid = Lattice(**{"class": "structure", "reflectivity": 0.45, "profile": profile("hollow_box", 0.2, 0.2, 0.01),
                  "joints": False})
alid.comment("alidade: two 4-leg towers (400 mm box legs, 200 mm struts and X braces) carrying the axle, "
             "joined by two I 400 x 900 base girders on the azimuth track")
leg = profile("hollow_box", 0.4, 0.4, 0.016)
for s, tag in ((-1, "w"), (1, "e")):
    square_column(alid, tag, (0.0, s * 8.0), 0.0, HA - 0.6, 5.0, 1.4, 3, "x", leg,
                  profile("hollow_box", 0.2, 0.2, 0.01))
alid.member("w_0a", "e_0d", profile=profile("i_beam", 0.4, 0.9, 0.03), part=2)
alid.member("w_0b", "e_0c", profile=profile("i_beam", 0.4, 0.9, 0.03), part=2)
objs.append(dict(alid.obj(), name="alidade"))

objs += [
    Comment("elevation axle (0.9 m, other) between the tower heads, bearings, the azimuth track ring, "
            "the counterweight box under the hub, the drive cabin"),
    cylinder([0.0, -8.6, HA], [0.0, 8.6, HA], 0.9, reflectivity=0.5),
    box([0.0, -8.0, HA - 0.4], [1.6, 1.2, 0.8], reflectivity=0.4),
    box([0.0, 8.0, HA - 0.4], [1.6, 1.2, 0.8], reflectivity=0.4),
    cylinder([0.0, 0.0, -0.3], [0.0, 0.0, 0.15], 22.0, reflectivity=0.3, segments=48),
    box(world([-1.0, 0.0, AXLE_LOCAL - 1.2]), [3.0, 3.0, 2.0], rotation_deg=[0, TILT, 0], reflectivity=0.35),
    box([4.0, 0.0, 1.5], [3.0, 2.5, 3.0], reflectivity=0.55),
    Comment("80 surface panels (aluminium, 40 mm) on the top chords, one per rib bay and ring"),
]
for i in range(len(RADII) - 1):
    for k in range(RIBS):
        n = (k + 1) % RIBS
        p = [top_local(i, k), top_local(i, n), top_local(i + 1, k), top_local(i + 1, n)]
        c = [sum(q[j] for q in p) / 4 for j in range(3)]
        radial = sub(lerp(p[2], p[3], 0.5), lerp(p[0], p[1], 0.5))
        tang = sub(lerp(p[1], p[3], 0.5), lerp(p[0], p[2], 0.5))
        up = unit([-c[0] / (2 * F), -c[1] / (2 * F), 1.0])  # the paraboloid's normal there
        cc = [c[j] + up[j] * 0.14 for j in range(3)]
        size = [math.sqrt(sum(v * v for v in radial)) - 0.05, math.sqrt(sum(v * v for v in tang)) - 0.05, 0.04]
        objs.append(box(world(cc), size, rotation_deg=axes_rpy(wdir(radial), wdir(tang)), reflectivity=0.6))

feed = Lattice(**{"class": "other", "reflectivity": 0.45, "joints": False,
                  "profile": profile("round_tube", 0.32, 0.32, 0.01)})
feed.comment("quadripod: four 320 mm tube legs from the rim to the feed cabin at the focus (other, ambiguous)")
feed.node("focus", world([0.0, 0.0, F - 1.3]))
for k in (2, 6, 10, 14):
    t = top_local(len(RADII) - 1, k)
    feed.node(f"q{k}", world([t[0], t[1], t[2] + 0.25]))
    feed.member(f"q{k}", "focus")
objs.append(ambiguous(feed.obj()))
objs.append(box(world([0.0, 0.0, F - 0.3]), [2.0, 2.0, 2.4], rotation_deg=[0, TILT, 0], reflectivity=0.6))

fence = Lattice(**{"class": "other", "reflectivity": 0.35, "joints": False,
                   "profile": profile("round_tube", 0.06, 0.06, 0.004)})
fence.comment("compound fence (other, ambiguous): 60 mm posts every 3 m, two 42 mm rails, a 40 x 30 m square")
xs = [-20.0 + 3.0 * j for j in range(14)]
ys = [-15.0 + 3.0 * j for j in range(11)]
ring = ([(x, -15.0) for x in xs] + [(19.0, y) for y in ys] + [(x, 15.0) for x in reversed(xs)]
        + [(-20.0, y) for y in reversed(ys)])
ring = [p for j, p in enumerate(ring) if p != ring[j - 1]]  # the corners once (the last one is the first)
for j, (x, y) in enumerate(ring):
    fence.node(f"p{j}a", [x, y, -0.1])
    fence.node(f"p{j}b", [x, y, 1.9])
    fence.member(f"p{j}a", f"p{j}b")
    for r, z in enumerate((0.9, 1.8)):
        fence.node(f"p{j}r{r}", [x, y, z])
        if j:
            fence.member(f"p{j - 1}r{r}", f"p{j}r{r}", profile=profile("round_tube", 0.042, 0.042, 0.003))
objs.append(ambiguous(fence.obj()))
objs += [
    Comment("control building, a 4 m dish on a plinth, cabinets, cars, visitors, stones, trees"),
    box([-14.0, 9.0, 2.0], [8.0, 5.0, 4.0], reflectivity=0.55),
    box([12.0, -11.0, 0.6], [1.5, 1.5, 1.2], reflectivity=0.4),
    box([12.0, -11.0, 2.5], [0.3, 4.0, 4.0], rotation_deg=[0, 30, 0], reflectivity=0.6),
    crates(uniform(2, 5), [-18, -13, 0], [18, -6, 0], [uniform(0.6, 1.2), uniform(0.4, 0.8), uniform(1.2, 2.0)],
           reflectivity=0.5, keep_out=["alidade"], keep_out_margin=1.0),
    vehicle([4.6, 1.8, 1.5], uniform(-35, -25), uniform(-10, 10), uniform(0, 360)),
    vehicle([4.6, 1.8, 1.5], uniform(-35, -25), uniform(-10, 10), uniform(0, 360)),
    people(uniform(0, 6), [-18, -13, 0], [18, 13, 0], keep_out=["alidade"], keep_out_margin=0.5),
    crates(uniform(4, 10), [-40, -40, 0], [40, 40, 0], [uniform(0.2, 0.8), uniform(0.2, 0.7), uniform(0.15, 0.5)],
           rocks=True, reflectivity=0.3, keep_out=["alidade"], keep_out_margin=1.0),
    trees(uniform(5, 12), 32, 70, s=(0.7, 1.2)),
]
header = [
    "Fresh validation family N2 - radio telescope: the dish's backing truss, seen from beneath it.",
    "Stands for: a 25 m steerable parabolic radio telescope (f = 9 m) parked at 50 deg elevation:",
    "16 radial rib trusses (168 mm tube top chords on the paraboloid, 140 mm bottom chords, 89 mm",
    "verticals and diagonals, 3.0 -> 0.8 m deep), top and bottom hoop rings at six radii (a 300 mm",
    "box hub ring), bottom-layer bay diagonals, a 300 mm box cradle onto the elevation axle; a two-",
    "tower alidade (400 mm box legs, 200 mm X braces, I 400 x 900 base girders). 80 aluminium",
    "surface panels on the top chords, the 0.9 m axle, bearings, counterweight, drive cabin, the",
    "azimuth track ring (other); the quadripod to the feed cabin; a fenced compound with a control",
    "building, a small dish, cabinets, cars, visitors, stones and trees. Fixed telescope, fence and",
    "building; cabinets, cars, visitors, stones, trees and the sensor vary. Flat ground.",
    "Ambiguous (class other, ambiguous: true): the quadripod (four 320 mm tubes from the rim to the",
    "focus: members bigger than the chords, joined to the rim) and the compound fence (posts and",
    "rails). Not ambiguous: panels, axle, cabins, buildings, dish, cars, people, stones, trees.",
    "Sensor: on_structure on a dish or alidade member but the top chords (part 8) and top hoops",
    "(part 16), whose panels are nearer than the 0.3 m mount (face_normal, 30 cm off): under the",
    "backing truss looking up into it and the panels, on a rib's side, on its side on an alidade leg.",
    "Exercises: a curved, radial lattice (no member level or vertical in the dish) under a nearly",
    "continuous curved sheet; tube sizes 89-168 mm beside 300-400 mm boxes.",
    *generator_line("gen_radio_telescope.py"),
]
sensor = {"placement": "on_structure", "members": Flow({"objects": ["dish", "alidade"], "parts": [1, 2, 3, 9]}),
          "orientation": "face_normal", "mount_height": 0.3, "jitter": 0.03, "clearance": 0.08}
write_scene(path("radio_telescope"), header, "fresh_radio_telescope",
            {"type": "plane", "size": [160, 160], "reflectivity": 0.22},
            objs, sensor)
zs = [p[2] for p in dish.nodes.values()]
print(f"{dish.count()} dish members, {alid.count()} alidade, dish z {min(zs):.1f}-{max(zs):.1f}")
