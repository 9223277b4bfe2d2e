#!/usr/bin/python3
# Writes scenes/validation/fresh/luffing_jib_crane.yaml: a large crawler crane rigged with a
# luffing jib, erecting a wind turbine: a 42 m tubular box-lattice main boom standing at 82 deg,
# a 36 m luffing jib at 55 deg with its jib struts, the pendants and hoist rope, the turbine's
# tower standing and a nacelle on the hook, blades and tower sections on the hardstand.
# Rerun: /usr/bin/python3 tools/validation/fresh/gen_luffing_jib_crane.py
import math

from freshgen import (Comment, Flow, Lattice, Terrain, ambiguous, box, box_truss, crates, cylinder,
                      generator_line, ground_box, lerp, move_nodes, path, pitch_nodes, polyline,
                      profile, people, trees, uniform, vehicle, write_scene)

T = Terrain([200, 200], [100, 100], slope=(0.0, 0.0),
            bumps=[(-45, 40, 4.0, 14), (50, -45, 3.0, 12), (-60, -35, 5.0, 16), (70, 40, -2.0, 15)],
            reflectivity=0.25)
BOOM_L, BOOM_DEG, FOOT = 42.0, 82.0, [0.0, 0.0, 3.6]
JIB_L, JIB_DEG = 36.0, 55.0
CHORD = profile("round_tube", 0.22, 0.22, 0.016)
LACE = profile("round_tube", 0.089, 0.089, 0.006)
JCHORD = profile("round_tube", 0.168, 0.168, 0.012)
JLACE = profile("round_tube", 0.07, 0.07, 0.005)
STRUT = profile("round_tube", 0.114, 0.114, 0.008)


def boom_section(t):
    # 1.6 m square at the foot pin, 2.8 m over the middle, 1.4 m at the head
    if t < 0.12:
        w = 1.6 + (2.8 - 1.6) * t / 0.12
    elif t > 0.85:
        w = 2.8 - (2.8 - 1.4) * (t - 0.85) / 0.15
    else:
        w = 2.8
    return (w, w)


def jib_section(t):
    w = 1.4 if t < 0.1 or t > 0.9 else 2.0
    return (w, w)


lat = Lattice(**{"class": "structure", "reflectivity": 0.45, "profile": LACE, "joints": False})
lat.comment("main boom: 14 panels of 3 m, 220 mm tube chords, 89 mm Warren lacing on all four faces, "
            "written level along x, then stood up at 82 deg about its foot pin")
box_truss(lat, "b", 0.0, BOOM_L, 14, boom_section, CHORD, LACE, pattern="warren", z0=-1.4)
pitch_nodes(lat, "b_", [0.0, 0.0, 0.0], BOOM_DEG)
move_nodes(lat, "b_", FOOT)
head = lat.nodes["b_14tn"]
head_c = lerp(lat.nodes["b_14bs"], lat.nodes["b_14tn"], 0.5)
lat.comment("luffing jib: 12 panels of 3 m, 168 mm chords, 70 mm lacing, hinged at the boom head, 55 deg up")
box_truss(lat, "j", 0.0, JIB_L, 12, jib_section, JCHORD, JLACE, pattern="warren", z0=-1.0)
pitch_nodes(lat, "j_", [0.0, 0.0, 0.0], JIB_DEG)
move_nodes(lat, "j_", head_c)
jtip = lerp(lat.nodes["j_12bs"], lat.nodes["j_12tn"], 0.5)
lat.comment("jib struts: two 14 m two-chord lattice struts from the boom head, the rear one leaning back")
strut_ends = {}
for s, deg in (("sf", 70.0), ("sr", 105.0)):
    for side, y in (("l", -0.9), ("r", 0.9)):
        a = [head_c[0], y, head_c[2]]
        b = [head_c[0] + 14 * math.cos(math.radians(deg)), y * 0.5, head_c[2] + 14 * math.sin(math.radians(deg))]
        for j in range(8):
            lat.node(f"{s}{side}{j}", lerp(a, b, j / 7))
        for j in range(7):
            lat.member(f"{s}{side}{j}", f"{s}{side}{j + 1}", profile=STRUT, part=1)
    for j in range(1, 8):
        lat.member(f"{s}l{j}", f"{s}r{j}", part=2)
        lat.member(f"{s}l{j - 1}", f"{s}r{j}", part=3)
    strut_ends[s] = lerp(lat.nodes[f"{s}l7"], lat.nodes[f"{s}r7"], 0.5)
lat.member("sfl0", "b_14tn", part=3)
lat.member("srl0", "b_14ts", part=3)
# the crane is written as three objects of class structure, so the sensor's stances can be held to
# the main boom: `boom_lower` (its members wholly below 30 m), `boom_upper` (the rest of it) and `jib`
# (jib and struts). A robot climbs the boom from its foot; above ~30 m no ground is in the OS1's range.
parts = {"boom_lower": Lattice(**lat.keys), "boom_upper": Lattice(**lat.keys), "jib": Lattice(**lat.keys)}
for m in lat.members:
    if not hasattr(m, "value"):
        continue
    a, b = m.value["from"], m.value["to"]
    if not (a.startswith("b_") and b.startswith("b_")):
        dst = parts["jib"]
    elif lat.nodes[a][2] < 30.0 and lat.nodes[b][2] < 30.0:
        dst = parts["boom_lower"]
    else:
        dst = parts["boom_upper"]
    dst.nodes[a], dst.nodes[b] = lat.nodes[a], lat.nodes[b]
    dst.member(a, b, **{k: v for k, v in m.value.items() if k not in ("from", "to")})
parts["boom_lower"].comment("main boom below 30 m: 220 mm chords, 89 mm Warren lacing")
objs = [dict(p.obj(), name=k) for k, p in parts.items()]
objs += [
    Comment("crawler tracks, car body, upper works, counterweight stack and superlift tray (other)"),
    box([2.0, -3.6, 0.7], [12.0, 1.6, 1.4], reflectivity=0.3),
    box([2.0, 3.6, 0.7], [12.0, 1.6, 1.4], reflectivity=0.3),
    box([0.0, 0.0, 1.9], [6.0, 5.0, 1.0], reflectivity=0.4),
    box([-3.5, 0.0, 3.4], [11.0, 4.2, 2.0], reflectivity=0.55),
    box([-9.0, 0.0, 5.5], [2.4, 4.6, 4.0], reflectivity=0.35),
    box([-18.0, 0.0, 0.8], [4.0, 8.0, 1.6], reflectivity=0.35),
    box([1.5, 2.6, 3.6], [2.2, 1.2, 2.0], reflectivity=0.6),
]
rig = Lattice(**{"class": "other", "reflectivity": 0.4, "joints": False, "profile": profile("round_bar", 0.07)})
rig.comment("pendants (70 mm bars) from the strut heads to the jib tip and to the superlift tray, the "
            "luffing and hoist ropes (40 mm) and the hook block (other, ambiguous)")
polyline(rig, "pf", [strut_ends["sf"], jtip])
polyline(rig, "pr", [strut_ends["sr"], [-9.0, 0.0, 7.5]])
polyline(rig, "pb", [head, [-18.0, 0.0, 1.6]])
rope = profile("round_bar", 0.04)
TT = round(jtip[2] - 18.0, 1)          # the tower's top: the nacelle hangs 3 m over it
hook = [jtip[0], 0.0, TT + 10.0]
polyline(rig, "h1", [[jtip[0], -0.3, jtip[2] - 0.6], [hook[0], -0.3, hook[2] + 1.5]], profile=rope)
polyline(rig, "h2", [[jtip[0], 0.3, jtip[2] - 0.6], [hook[0], 0.3, hook[2] + 1.5]], profile=rope)
polyline(rig, "hb", [[hook[0], 0.0, hook[2] + 1.5], [hook[0], 0.0, hook[2]]], profile=profile("box", 0.8, 0.5))
polyline(rig, "sl1", [[hook[0], 0.0, hook[2]], [hook[0] - 3.5, -1.6, hook[2] - 3.0]], profile=rope)
polyline(rig, "sl2", [[hook[0], 0.0, hook[2]], [hook[0] + 3.5, 1.6, hook[2] - 3.0]], profile=rope)
objs.append(ambiguous(rig.obj()))
TX = jtip[0]
objs += [
    Comment(f"turbine: the {TT:.0f} m tower (4.3 m at the base, 3.6 m at the top) standing {TX:.1f} m from the "
            "foot pin, the nacelle (12 x 4 x 4 m) on the hook just over it, its foundation (other)"),
    cylinder([TX, 0.0, -0.5], [TX, 0.0, TT / 2], 4.3, reflectivity=0.7, segments=32),
    cylinder([TX, 0.0, TT / 2], [TX, 0.0, TT], 3.6, reflectivity=0.7, segments=32),
    box([TX, 0.0, TT + 0.5], [5.0, 5.0, 1.0], reflectivity=0.4),
    box([TX, 0.0, hook[2] - 5.0], [12.0, 4.0, 4.0], reflectivity=0.75),
    box([TX, 0.0, 0.3], [20.0, 20.0, 0.6], reflectivity=0.35),
    Comment("three blades (62 m, tapering boxes) on trestles, two tower sections on saddles, containers"),
]
for j in range(3):
    y = 18.0 + 6.0 * j
    objs.append(box([TX - 10.0, y, 1.6], [30.0, 3.6, 1.2], reflectivity=0.75))
    objs.append(box([TX + 14.0, y, 1.4], [22.0, 1.8, 0.6], reflectivity=0.75))
for j in range(2):
    objs.append(cylinder([TX - 30.0, -14.0 - 6.0 * j, 2.5], [TX + 0.0, -14.0 - 6.0 * j, 2.5], 4.2,
                         reflectivity=0.7, segments=32))
objs += [
    crates(uniform(2, 5), [-35, -30, 0], [-10, -12, 0], [uniform(6.0, 12.0), 2.44, 2.6], reflectivity=0.5,
           keep_out=["boom_lower"], keep_out_margin=2.0),
    vehicle([16.0, 2.5, 3.5], uniform(-30, -10), uniform(10, 30), uniform(0, 360)),
    vehicle([7.0, 2.4, 3.2], uniform(-30, -10), uniform(-40, -32), uniform(0, 360)),
    vehicle([5.2, 2.0, 1.9], uniform(10, 30), uniform(-45, -35), uniform(0, 360)),
    people(uniform(2, 8), [-15, -15, 0], [35, 15, 0], keep_out=["boom_lower"], keep_out_margin=0.5),
    crates(uniform(6, 14), [-60, -60, 0], [60, 60, 0], [uniform(0.3, 1.2), uniform(0.3, 1.0), uniform(0.2, 0.7)],
           rocks=True, reflectivity=0.3, keep_out=["boom_lower"], keep_out_margin=2.0),
    trees(uniform(8, 16), 55, 90, species="pine", s=(0.8, 1.3)),
]
header = [
    "Fresh validation family N1 - crawler crane with a luffing jib erecting a wind turbine.",
    "Stands for: a 600-750 t crawler crane on a wind-farm hardstand: a 42 m main boom (14 panels",
    "of 3 m, 1.6 -> 2.8 -> 1.4 m square, 220 mm tube chords, 89 mm Warren tube lacing on every",
    "face) standing at 82 deg on its foot pin 3.6 m up, a 36 m luffing jib (12 panels, 168 mm chords,",
    "70 mm lacing, 1.4 -> 2.0 m) at 55 deg from the boom head, and two 14 m two-chord jib struts",
    "(114 mm tubes). Tracks, car body, upper works, counterweight and superlift tray (other); the",
    "turbine tower (two cylinders, 57 m) 26.5 m out under the jib tip and the 12 m nacelle on the hook",
    "3 m over it; blades on trestles, tower sections on saddles, containers, trucks, people, stones,",
    "pines beyond.",
    "Fixed crane, turbine and terrain; containers, vehicles, people, stones, trees and the sensor vary.",
    "Ambiguous (class other, ambiguous: true): the pendants (70 mm bars) from the strut heads to the",
    "jib tip and the superlift tray and from the boom head to the tray, the hoist ropes, hook block",
    "and slings: straight bars tens of metres long, joined to the lattice. Not ambiguous: tracks,",
    "upper works, ballast, tower, nacelle, blades, containers, vehicles, people, stones, trees.",
    "Sensor: on_structure on any main-boom member (face_normal, 30 cm off; the crane is three objects",
    "of class structure, boom_lower / boom_upper / jib, so the stances keep to the boom): on its side",
    "or face-on to a chord or lacing tube 4-46 m up (above ~30 m no ground in the OS1's range).",
    "Exercises: a tall, wide tube lattice seen from inside it (the fan often runs along the boom),",
    "a taller smooth cylinder (the tower) 20-25 m off, long pendant bars leaving the lattice, blade",
    "slabs on the ground.",
    *generator_line("gen_luffing_jib_crane.py"),
]
sensor = {"placement": "on_structure", "members": Flow({"objects": ["boom_lower", "boom_upper"]}),
          "orientation": "face_normal", "mount_height": 0.3, "jitter": 0.03, "clearance": 0.08}
write_scene(path("luffing_jib_crane"), header, "fresh_luffing_jib_crane", T.spec(), objs, sensor)
print(f"{lat.count()} members, {rig.count()} rope bars, jib tip {jtip[0]:.1f} {jtip[2]:.1f}, head {head_c[2]:.1f}")
