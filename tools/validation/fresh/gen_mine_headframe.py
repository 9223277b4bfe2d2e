#!/usr/bin/python3
# Writes scenes/validation/fresh/mine_headframe.yaml: a steel A-frame mine headframe - a four-post
# braced shaft tower and two inclined lattice back legs to the winder side, the sheave deck with
# two sheave wheels - the winding ropes to the winder house, cage guides in the shaft, a mine yard.
# Rerun: /usr/bin/python3 tools/validation/fresh/gen_mine_headframe.py
import math

from freshgen import (Comment, Flow, Lattice, Terrain, ambiguous, box, box_truss, crates, cylinder,
                      generator_line, move_nodes, path, pitch_nodes, polyline, profile, square_column,
                      trees, uniform, vehicle, write_scene)

T = Terrain([200, 200], [100, 100], slope=(0.0, 0.0),
            bumps=[(40, 45, 9.0, 12), (-60, 50, 6.0, 14), (55, -40, 7.0, 10), (-10, -60, 4.0, 12)],
            reflectivity=0.22)
H, WT = 32.0, 6.0
POST = profile("i_beam", 0.4, 0.4, 0.025)
STRUT = profile("hollow_box", 0.25, 0.25, 0.01)
BRACE = profile("l_angle", 0.15, 0.15, 0.014)
CH = profile("hollow_box", 0.3, 0.3, 0.012)
LACE = profile("l_angle", 0.1, 0.1, 0.008)

lat = Lattice(**{"class": "structure", "reflectivity": 0.45, "profile": BRACE, "joints": False})
lat.comment("shaft tower: four I 400 posts 6 m apart, 32 m, 8 panels of 4 m, 250 mm box struts, L 150 X "
            "bracing on the two side faces and zig-zag on the front and back")
col = square_column(lat, "s", (0.0, 0.0), 0.0, H, WT, WT, 8, "x", POST, BRACE, strut=STRUT)
lat.comment("sheave deck frame at 32 m: I 400 beams across (part 2)")
lat.member(col(8, 0), col(8, 2), profile=POST, part=2)
lat.member(col(8, 1), col(8, 3), profile=POST, part=2)
lat.comment("two back legs (1.6 x 1.2 m four-chord lattice, 300 mm box chords, L 100 Warren lacing) from "
            "footings 22 m behind (-x) to the tower's back posts at 30 m")
legs = []
for side, y in (("l", -WT / 2), ("r", WT / 2)):
    foot = [-24.0, y * 1.4, 0.0]
    head = [-WT / 2, y, H - 2.0]
    L = math.dist(foot, head)
    deg = math.degrees(math.atan2(head[2] - foot[2], math.hypot(head[0] - foot[0], head[1] - foot[1])))
    tag = f"k{side}"
    box_truss(lat, tag, 0.0, L, 12, lambda t: (1.2, 1.6), CH, LACE, pattern="warren", z0=-0.8)
    pitch_nodes(lat, tag + "_", [0.0, 0.0, 0.0], deg)
    yaw = math.atan2(head[1] - foot[1], head[0] - foot[0])
    c, s = math.cos(yaw), math.sin(yaw)
    for k, p in lat.nodes.items():
        if k.startswith(tag + "_"):
            lat.nodes[k] = [c * p[0] - s * p[1], s * p[0] + c * p[1], p[2]]
    move_nodes(lat, tag + "_", foot)
    legs.append((foot, head, tag))
    lat.comment(f"back leg {side}: its head ring to the tower's back post and the deck")
    for cc in ("bs", "bn", "ts", "tn"):
        post = 2 if y < 0 else 1   # the tower's back post on that side (CORNERS: 1 is -x +y, 2 is -x -y)
        lat.member(f"{tag}_12{cc}", col(6, post) if cc[0] == "b" else col(8, post),
                   profile=CH, part=3)
lat.comment("struts between the two back legs at a third and two thirds of their length (250 mm box)")
for i in (4, 8):
    lat.member(f"kl_{i}tn", f"kr_{i}ts", profile=STRUT, part=2)
    lat.member(f"kl_{i}bn", f"kr_{i}bs", profile=STRUT, part=2)
    lat.member(f"kl_{i}bn", f"kr_{i}ts", profile=STRUT, part=3)
objs = [dict(lat.obj(), name="headframe")]
objs += [
    Comment("sheave deck plate, two 4.5 m sheave wheels (0.3 m thick discs) on their bearings, the "
            "crane beam hood, the shaft collar, the bank (landing) deck at 6 m, footings (other)"),
    box([0.0, 0.0, H + 0.25], [7.0, 7.0, 0.1], reflectivity=0.35),
    box([-0.8, 0.0, H + 6.2], [8.0, 7.4, 0.15], reflectivity=0.5),
    box([0.0, 0.0, 0.4], [8.0, 8.0, 0.8], reflectivity=0.3),
    box([0.0, 0.0, 6.0], [6.4, 6.4, 0.2], reflectivity=0.35),
]
for y in (-1.2, 1.2):
    objs.append(cylinder([-0.5, y - 0.15, H + 2.7], [-0.5, y + 0.15, H + 2.7], 4.5, reflectivity=0.45, segments=40))
    objs.append(box([-0.5, y, H + 0.6], [0.8, 0.8, 0.6], reflectivity=0.4))
for foot, head, tag in legs:
    objs.append(box([foot[0], foot[1], 0.3], [2.6, 2.2, 1.2], reflectivity=0.35))

amb = Lattice(**{"class": "other", "reflectivity": 0.4, "joints": False, "profile": profile("round_bar", 0.05)})
amb.comment("winding ropes (50 mm) from the sheaves' back down to the winder house drums 50 m behind, and "
            "from their front down the shaft to the cage and skip; four I 150 cage guides from the collar to "
            "the deck; the ladder and rest platforms' handrail in the tower (other, ambiguous)")
WX = -52.0
for j, y in enumerate((-1.2, 1.2)):
    polyline(amb, f"r{j}", [[-2.75, y, H + 2.7], [WX + 6.0, y, 8.0]])
    polyline(amb, f"d{j}", [[1.75, y, H + 2.7], [1.75, y, 10.2 + 10.8 * j]])
for j, (x, y) in enumerate(((1.2, -2.1), (2.3, -2.1), (1.2, 2.1), (2.3, 2.1))):
    polyline(amb, f"g{j}", [[x, y, 0.8], [x, y, H]], profile=profile("i_beam", 0.15, 0.15, 0.01))
for k in range(8):
    z0, z1 = 4.0 * k + 0.3, 4.0 * k + 4.0
    polyline(amb, f"l{k}", [[-2.6, -2.9, z0], [-2.6, -2.9, z1]], profile=profile("flat_bar", 0.065, 0.012))
    polyline(amb, f"m{k}", [[-2.6, -2.4, z0], [-2.6, -2.4, z1]], profile=profile("flat_bar", 0.065, 0.012))
objs.append(ambiguous(amb.obj()))
objs += [
    Comment("cage (1.6 x 1.4 x 3.5 m) and skip (1.4 x 1.4 x 6 m) in the shaft, the winder house, a "
            "substation, workshops, a conveyor gallery deck, ore piles"),
    box([1.75, -1.2, 8.5], [1.5, 1.4, 3.5], reflectivity=0.5),
    box([1.75, 1.2, 18.0], [1.4, 1.4, 6.0], reflectivity=0.5),
    box([WX, 0.0, 6.0], [14.0, 18.0, 12.0], reflectivity=0.55),
    box([20.0, -28.0, 3.0], [16.0, 10.0, 6.0], reflectivity=0.5),
    box([25.0, 15.0, 2.5], [10.0, 8.0, 5.0], reflectivity=0.4),
    crates(uniform(3, 8), [-40, 14, 0], [20, 35, 0], [uniform(3.0, 12.0), 2.44, 2.6], reflectivity=0.5,
           keep_out=["headframe"], keep_out_margin=2.0),
    vehicle([10.0, 4.5, 4.5], uniform(8, 25), uniform(-12, 8), uniform(0, 360)),
    vehicle([5.0, 2.0, 1.9], uniform(-40, -30), uniform(12, 20), uniform(0, 360)),
    crates(uniform(8, 20), [-45, -45, 0], [45, 45, 0], [uniform(0.4, 1.5), uniform(0.4, 1.2), uniform(0.3, 0.9)],
           rocks=True, reflectivity=0.3, keep_out=["headframe"], keep_out_margin=0.5),
    trees(uniform(4, 10), 60, 90, s=(0.7, 1.2)),
]
header = [
    "Fresh validation family N8 - steel A-frame mine headframe with its back legs and winding ropes.",
    "Stands for: a 32 m shaft headframe: a four-post shaft tower (I 400 posts 6 m apart, 8 panels of",
    "4 m, 250 mm box struts, L 150 X bracing) and two inclined 1.6 x 1.2 m four-chord lattice back",
    "legs (300 mm box chords, L 100 Warren lacing, 12 panels) from footings 24 m behind up to the",
    "tower's back posts at 30 m (55 deg from level), struts between them; a sheave deck",
    "with two 4.5 m sheave wheels, the crane hood, the bank deck, the collar and footings (other);",
    "the cage and skip in the shaft; the winder house 52 m behind, a substation, workshops,",
    "containers, a haul truck, a pickup, ore lumps, trees. Fixed headframe, buildings and terrain;",
    "containers, vehicles, lumps, trees and the sensor vary. Flat yard, hills beyond.",
    "Ambiguous (class other, ambiguous: true): the winding ropes (50 mm) from the sheaves to the",
    "winder house (two straight 50 m bars at 32 deg beside the back legs) and down the shaft, the",
    "four I 150 cage guides inside the tower, the ladder stiles in its back face. Not ambiguous:",
    "sheaves, decks, hood, collar, footings, cage, skip, buildings, vehicles, lumps, trees.",
    "Sensor: on_structure on any headframe member (face_normal, 30 cm off): on its side on a post, on",
    "the inclined back legs 1-30 m up (tilted), inside the tower among the guides and ropes.",
    "Exercises: the largest members of the suite (0.4 m I-posts, 0.3 m boxes) in two different",
    "lattices meeting at an angle; long ropes running parallel to the inclined legs.",
    *generator_line("gen_mine_headframe.py"),
]
sensor = {"placement": "on_structure", "members": Flow({"objects": ["headframe"]}),
          "orientation": "face_normal", "mount_height": 0.3, "jitter": 0.03, "clearance": 0.08}
write_scene(path("mine_headframe"), header, "fresh_mine_headframe", T.spec(), objs, sensor)
print(f"{lat.count()} members, leg angle {deg:.1f}")
for foot, head, tag in legs:
    print(tag, [round(v, 2) for v in lat.nodes[f"{tag}_12bs"]], [round(v, 2) for v in lat.nodes[f"{tag}_0bs"]])
