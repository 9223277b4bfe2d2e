#!/usr/bin/python3
# Writes scenes/validation/blind/bowstring_arch.yaml: a 42 m bowstring (tied-arch) road bridge over
# a dry river channel - two parabolic box-section arch ribs with round-bar hangers, tie girders,
# cross girders and crown wind bracing - with its deck, railings, lamps, traffic and bank trees.
# Rerun: /usr/bin/python3 tools/validation/blind/gen_bowstring_arch.py   (or tools/validation/make-all.sh)
from blindgen import (Comment, Flow, Lattice, Terrain, box, crates, generator_line, ground_box,
                      path, profile, trees, uniform, write_scene)

VALLEY = [(0.0, y, -5.0, 6.5) for y in range(-50, 51, 10)]
EMBANK = [(sx * 31.0, y, 1.2, 5.0) for sx in (-1, 1) for y in (-6.0, 0.0, 6.0)]
T = Terrain([110, 110], [220, 220], slope=(0.01, -0.03), bumps=VALLEY + EMBANK)
HALF, RISE, STATIONS, Y = 21.0, 7.5, 14, 4.2
RIB = profile("hollow_box", 0.4, 0.35, 0.014)
TIE = profile("hollow_box", 0.4, 0.4, 0.016)
XG = profile("i_beam", 0.25, 0.4, 0.014)
WIND = profile("hollow_box", 0.25, 0.25, 0.01)
ZD = max(T.h(sx * HALF, y) for sx in (-1, 1) for y in (-Y, Y)) + 1.6   # tie on its bearings


def arch_z(x):
    return ZD + RISE * (1 - (x / HALF) ** 2)


xs = [-HALF + 2 * HALF * i / STATIONS for i in range(STATIONS + 1)]
lat = Lattice(**{"class": "structure", "reflectivity": 0.45, "profile": WIND, "joints": False})
lat.comment("two arch ribs (hollow 400 x 350, 14 chords of a parabola, 7.5 m rise), tie girders "
            "(hollow 400), I 250 x 400 cross girders at every hanger station")
for s, y in (("s", -Y), ("n", Y)):
    for i, x in enumerate(xs):
        lat.node(f"a{s}{i}", [x, y, arch_z(x)])
        lat.node(f"t{s}{i}", [x, y, ZD])
    for i in range(STATIONS):
        lat.member(f"a{s}{i}", f"a{s}{i + 1}", profile=RIB, part=15)
        lat.member(f"t{s}{i}", f"t{s}{i + 1}", profile=TIE, part=9)
for i in range(STATIONS + 1):
    lat.node(f"xs{i}", [xs[i], -Y + 0.2, ZD - 0.25])
    lat.node(f"xn{i}", [xs[i], Y - 0.2, ZD - 0.25])
    lat.member(f"xs{i}", f"xn{i}", profile=XG, part=10)
lat.comment("crown wind bracing: hollow 250 struts between the ribs where they are over 5.5 m above "
            "the deck, 168 mm X tubes between the struts")
crown = [i for i, x in enumerate(xs) if arch_z(x) - ZD > 5.5]
for i in crown:
    lat.member(f"as{i}", f"an{i}", part=2)
for i, j in zip(crown, crown[1:]):
    lat.member(f"as{i}", f"an{j}", profile=profile("round_tube", 0.168, 0.168, 0.008), part=3)
    lat.member(f"an{i}", f"as{j}", profile=profile("round_tube", 0.168, 0.168, 0.008), part=3)
objs = [dict(lat.obj(), name="bridge")]

hg = Lattice(**{"class": "structure", "reflectivity": 0.5, "joints": False,
                "profile": profile("round_bar", 0.06)})
hg.comment("hangers (structure, ambiguous): 60 mm round bars, tie to rib at the 13 inner stations")
for s, y in (("s", -Y), ("n", Y)):
    for i in range(1, STATIONS):
        hg.node(f"h{s}{i}a", [xs[i], y, ZD + 0.2])
        hg.node(f"h{s}{i}b", [xs[i], y, arch_z(xs[i]) - 0.175])
        hg.member(f"h{s}{i}a", f"h{s}{i}b")
objs.append(dict(hg.obj(), name="hangers", ambiguous=True))

rail = Lattice(**{"class": "other", "reflectivity": 0.45, "joints": False,
                  "profile": profile("round_tube", 0.05, 0.05, 0.004)})
rail.comment("deck railings (other, ambiguous: tube posts every 1.5 m and two rails) 0.35 m "
             "inside the ribs, and four lamp columns (168 mm) with arms")
zt = ZD + 0.2 + 0.25
for s, y in (("s", -Y + 0.35), ("n", Y - 0.35)):
    n = 28
    for k in range(n + 1):
        x = -HALF + 2 * HALF * k / n
        rail.node(f"r{s}{k}a", [x, y, zt])
        rail.node(f"r{s}{k}b", [x, y, zt + 1.1])
        rail.node(f"r{s}{k}m", [x, y, zt + 0.55])
        rail.member(f"r{s}{k}a", f"r{s}{k}b")
        if k:
            rail.member(f"r{s}{k - 1}b", f"r{s}{k}b")
            rail.member(f"r{s}{k - 1}m", f"r{s}{k}m")
for j, (x, y) in enumerate(((-10.5, -3.6), (10.5, -3.6), (-4.5, 3.6), (16.5, 3.6))):
    rail.node(f"lp{j}a", [x, y, zt])
    rail.node(f"lp{j}b", [x, y, zt + 7.0])
    rail.node(f"lp{j}c", [x, y + (1.2 if y < 0 else -1.2), zt + 7.3])
    rail.member(f"lp{j}a", f"lp{j}b", profile=profile("round_tube", 0.168, 0.168, 0.006))
    rail.member(f"lp{j}b", f"lp{j}c", profile=profile("round_tube", 0.076, 0.076, 0.005))
objs.append(dict(rail.obj(), ambiguous=True))
objs += [
    Comment("deck slab on the cross girders, abutments and bearings, the approach roads (other)"),
    box([0, 0, ZD + 0.2 + 0.125], [2 * HALF + 0.8, 2 * Y - 0.3, 0.25], reflectivity=0.3),
    ground_box(T, -HALF - 1.2, 0, [3.4, 10.5, 3.0], sink=1.0, reflectivity=0.35),
    ground_box(T, HALF + 1.2, 0, [3.4, 10.5, 3.0], sink=1.0, reflectivity=0.35),
    box([-HALF - 12.0, 0, ZD + 0.2], [18.0, 8.5, 0.5], reflectivity=0.25),
    box([HALF + 12.0, 0, ZD + 0.2], [18.0, 8.5, 0.5], reflectivity=0.25),
    Comment("traffic on the deck (cars, a van) and boulders, driftwood in the channel, per cloud"),
    {"type": "parallelepipeds", "class": "other", "count": uniform(0, 4),
     "size": Flow([uniform(3.8, 5.5), uniform(1.7, 2.0), uniform(1.4, 2.3)]),
     "position": Flow({"uniform": [[-18, -2.0, ZD + 1.2], [18, 2.0, ZD + 1.2]]}), "rotation": "rpy",
     "no_overlap": True, "reflectivity": 0.55},
    crates(uniform(10, 25), [-8, -40, 0], [8, 40, 0], [uniform(0.3, 2.0), uniform(0.3, 1.5), uniform(0.2, 1.0)],
           rocks=True, reflectivity=0.3),
    Comment("bank trees, two within 1 m of an abutment / rib end; more along the banks"),
    {"type": "trees", "species": "oak", "count": 2,
     "position": Flow({"uniform": [[-HALF - 2.5, 5.6, 0], [-HALF + 0.5, 6.2, 0]]}),
     "scale": Flow([uniform(0.6, 0.9), uniform(0.6, 0.9), uniform(0.7, 1.0)])},
    {"type": "trees", "species": Flow({"choice": ["oak", "pine"]}), "count": uniform(8, 16),
     "position": Flow({"uniform": [[-45, -45, 0], [45, 45, 0]]}), "keep_out": ["bridge"], "keep_out_margin": 2.0,
     "scale": Flow([uniform(0.5, 1.1), uniform(0.5, 1.1), uniform(0.6, 1.2)])},
]
header = [
    "Blind validation family B7 - bowstring (tied-arch) road bridge over a dry river channel.",
    "Stands for: a 42 m tied-arch bridge: two parabolic arch ribs 8.4 m apart (hollow 400 x 350,",
    "7.5 m rise, 14 straight chords) tied by hollow 400 tie girders, I 250 x 400 cross girders at",
    "every 3 m station under the deck, hollow 250 wind struts with 168 mm X tubes where the ribs",
    "are more than 5.5 m above the deck, 60 mm round-bar hangers; on abutments over a 5 m deep",
    "channel with boulders; deck slab, railings, lamp columns, 0-4 vehicles on the deck, approach",
    "roads, bank trees (two within about 1 m of the south-west rib end).",
    "Ambiguous: the 26 hangers (class structure, ambiguous: true - they are members, but 60 mm",
    "bars like cables); the railings and lamp columns (class other, ambiguous: true - tube posts",
    "and rails 0.35 m inside the ribs). Not ambiguous: deck, abutments, vehicles, rocks.",
    "Sensor: on_structure on the ribs, ties, cross girders or wind bracing (face_normal, 25 cm",
    "off): tilted on a curved rib up to 9 m over the deck, or on a tie at the deck's edge.",
    "Exercises: a curved member made of chords; a slab between the girders; railings beside the",
    "ties; a deep channel under a lattice 5-7 m above it.",
    *generator_line("gen_bowstring_arch.py"),
]
sensor = {"placement": "on_structure", "members": Flow({"objects": ["bridge"]}),
          "orientation": "face_normal", "mount_height": 0.25, "jitter": 0.02, "clearance": 0.05}
write_scene(path("bowstring_arch"), header, "blind_bowstring_arch", T.spec(), objs, sensor)
print(f"{lat.count()} members, {hg.count()} hangers, deck tie at {ZD:.2f}")
