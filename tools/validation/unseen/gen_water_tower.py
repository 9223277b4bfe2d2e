#!/usr/bin/python3
# Writes scenes/validation/unseen/water_tower.yaml: an elevated steel water tank on six battered
# tubular legs with ring girts and 30 mm X tension rods, a central riser pipe, a ladder and the tank
# balcony, in a town park with oaks close to the legs, benches, a playground frame and parked cars.
# Rerun: /usr/bin/python3 tools/validation/unseen/gen_water_tower.py
import math

from unseengen import (Comment, Flow, Lattice, Terrain, ambiguous, box, crates, cylinder,
                       generator_line, ground_box, lerp, path, people, profile, trees, uniform,
                       vehicle, write_scene)

T = Terrain([120, 120], [120, 120], slope=(-0.02, 0.012), bumps=[(20, 18, 1.2, 8), (-25, -10, 0.8, 7)])
N, R0, R1, H, LEVELS = 6, 6.0, 4.0, 24.0, 4
LEG = profile("round_tube", 0.36, 0.36, 0.012)
GIRT = profile("round_tube", 0.2, 0.2, 0.008)
ROD = profile("round_bar", 0.03)
TANK_D, TANK_H = 10.0, 7.0
Z0 = max(T.h(R0 * math.cos(2 * math.pi * k / N), R0 * math.sin(2 * math.pi * k / N)) for k in range(N)) + 0.3


def leg(k, t):
    a = 2 * math.pi * k / N
    r = R0 + (R1 - R0) * t
    return [r * math.cos(a), r * math.sin(a), Z0 + H * t]


lat = Lattice(**{"class": "structure", "reflectivity": 0.55, "profile": GIRT, "joints": False})
lat.comment("six 356 mm tube legs battered 6 -> 4 m radius, 200 mm ring girts at four levels, "
            "30 mm X tension rods in every face panel, the 200 mm ring beam under the tank")
for k in range(N):
    for lv in range(LEVELS + 1):
        lat.node(f"l{k}_{lv}", leg(k, lv / LEVELS))
for k in range(N):
    n = (k + 1) % N
    for lv in range(LEVELS):
        lat.member(f"l{k}_{lv}", f"l{k}_{lv + 1}", profile=LEG, part=1)
        lat.member(f"l{k}_{lv + 1}", f"l{n}_{lv + 1}", part=2)
        lat.member(f"l{k}_{lv}", f"l{n}_{lv + 1}", profile=ROD, part=3)
        lat.member(f"l{n}_{lv}", f"l{k}_{lv + 1}", profile=ROD, part=3)
lat.comment("tank floor grid: two 200 mm diametral struts from opposite legs at the top")
for k in range(N // 2):
    lat.member(f"l{k}_{LEVELS}", f"l{k + N // 2}_{LEVELS}", part=2)
objs = [dict(lat.obj(), name="tower")]
ztop = Z0 + H
objs += [
    Comment("the tank (other): a 10 m x 7 m cylinder on the ring, a low conical roof as a slab, a hatch"),
    cylinder([0, 0, ztop + 0.1], [0, 0, ztop + 0.1 + TANK_H], TANK_D, reflectivity=0.6, segments=40),
    cylinder([0, 0, ztop + 0.1 + TANK_H], [0, 0, ztop + 0.9 + TANK_H], TANK_D * 0.7, reflectivity=0.6, segments=40),
    Comment("leg footings (other)"),
]
for k in range(N):
    p = leg(k, 0)
    objs.append(ground_box(T, p[0], p[1], [1.2, 1.2, 0.7], sink=0.4, reflectivity=0.35))
objs.append(Comment("riser pipe (other, ambiguous): 0.9 m from a valve pit to the tank floor, in the axis"))
objs.append(ambiguous(cylinder([0, 0, T.h(0, 0) - 0.2], [0, 0, ztop + 0.2], 0.9, reflectivity=0.5)))
objs.append(ground_box(T, 0, 0, [2.2, 2.2, 1.0], sink=0.2, reflectivity=0.35))

amb = Lattice(**{"class": "other", "reflectivity": 0.45, "joints": False,
                 "profile": profile("round_bar", 0.025)})
amb.comment("ladder up the outside of leg 0 (flat-bar stiles 0.4 m apart, 0.45 m out, 25 mm rungs), "
            "then up the tank wall; balcony handrail (42 mm posts and rails) round the tank's foot")
p0, p1 = leg(0, 0), leg(0, 1)
out0, out1 = [p0[0] + 0.45, 0, T.h(p0[0] + 0.45, 0) + 0.1], [p1[0] + 0.45, 0, ztop]
for s in (-0.2, 0.2):
    amb.node(f"s{s:+.1f}a", [out0[0], s, out0[2]])
    amb.node(f"s{s:+.1f}b", [out1[0], s, out1[2]])
    amb.member(f"s{s:+.1f}a", f"s{s:+.1f}b", profile=profile("flat_bar", 0.06, 0.012))
j, f = 0, 0.3 / math.hypot(out1[0] - out0[0], out1[2] - out0[2])
t = f
while t < 1:
    a, b = lerp([out0[0], -0.2, out0[2]], [out1[0], -0.2, out1[2]], t), lerp([out0[0], 0.2, out0[2]], [out1[0], 0.2, out1[2]], t)
    amb.node(f"r{j}a", a)
    amb.node(f"r{j}b", b)
    amb.member(f"r{j}a", f"r{j}b")
    t += f
    j += 1
tube = profile("round_tube", 0.042, 0.042, 0.003)
rb = TANK_D / 2 + 0.9
for k in range(24):
    a = 2 * math.pi * k / 24
    amb.node(f"h{k}a", [rb * math.cos(a), rb * math.sin(a), ztop + 0.15])
    amb.node(f"h{k}b", [rb * math.cos(a), rb * math.sin(a), ztop + 1.25])
    amb.member(f"h{k}a", f"h{k}b", profile=tube)
for k in range(24):
    amb.member(f"h{k}b", f"h{(k + 1) % 24}b", profile=tube)
objs.append(ambiguous(amb.obj()))
objs.append(Comment("balcony grating (other): twelve slabs round the tank's foot on the ring"))
for k in range(12):
    a = 2 * math.pi * (k + 0.5) / 12
    r = TANK_D / 2 + 0.45
    objs.append(box([r * math.cos(a), r * math.sin(a), ztop + 0.05], [1.0, 2.8, 0.05],
                    rotation_deg=[0, 0, math.degrees(a)], reflectivity=0.4))

play = Lattice(**{"class": "other", "reflectivity": 0.5, "joints": False,
                  "profile": profile("round_tube", 0.076, 0.076, 0.004)})
play.comment("playground climbing frame 14 m south-east (other, ambiguous: a tube lattice of the "
             "girts' kind): 3 x 2 bays of 1.5 m, two levels, diagonal ropes as 30 mm bars")
px, py = 10.0, -10.0
for i in range(4):
    for j in range(3):
        for lv in range(3):
            play.node(f"q{i}{j}{lv}", [px + 1.5 * i, py + 1.5 * j, T.h(px + 1.5 * i, py + 1.5 * j) - 0.1 + 1.2 * lv if lv else T.h(px + 1.5 * i, py + 1.5 * j) - 0.1])
for i in range(4):
    for j in range(3):
        for lv in range(2):
            play.member(f"q{i}{j}{lv}", f"q{i}{j}{lv + 1}")
            if i < 3:
                play.member(f"q{i}{j}{lv + 1}", f"q{i + 1}{j}{lv + 1}")
            if j < 2:
                play.member(f"q{i}{j}{lv + 1}", f"q{i}{j + 1}{lv + 1}")
        if i < 3:
            play.member(f"q{i}{j}0", f"q{i + 1}{j}1", profile=profile("round_bar", 0.03))
objs.append(ambiguous(play.obj()))
objs += [
    Comment("park: benches, bins, a pump house, parked cars (per cloud), walkers, oaks (two close to legs)"),
    ground_box(T, -9.0, 7.0, [4.0, 3.0, 2.8], yaw=15, sink=0.2, reflectivity=0.5),
    crates(uniform(4, 9), [-18, -18, 0], [18, 18, 0], [uniform(1.5, 2.0), uniform(0.5, 0.6), uniform(0.45, 0.9)],
           reflectivity=0.4, keep_out=["tower"], keep_out_margin=0.3),
    people(uniform(2, 8), [-20, -20, 0], [20, 20, 0]),
    vehicle([4.5, 1.8, 1.5], uniform(-26, -20), uniform(-15, 15), uniform(80, 100)),
    vehicle([4.3, 1.8, 1.45], uniform(-26, -20), uniform(-15, 15), uniform(80, 100)),
    vehicle([6.0, 2.2, 2.6], uniform(-26, -20), uniform(-15, 15), uniform(80, 100)),
    {"type": "trees", "species": "oak", "count": 1, "position": Flow([-7.6, 1.8, 0]),
     "scale": Flow([uniform(0.8, 1.1), uniform(0.8, 1.1), uniform(0.9, 1.3)])},
    {"type": "trees", "species": "oak", "count": 1, "position": Flow([2.6, -7.6, 0]),
     "scale": Flow([uniform(0.7, 1.0), uniform(0.7, 1.0), uniform(0.8, 1.2)])},
    trees(uniform(6, 14), 14, 45, s=(0.7, 1.3)),
]
header = [
    "Unseen validation family U4 - elevated water tank on a six-legged tubular lattice, in a park.",
    "Stands for: a 1000 m3 town water tower: six 356 mm tube legs battered from 6 to 4 m radius",
    "over 24 m, 200 mm tube ring girts at four levels and a ring beam, 30 mm X tension rods in all",
    "24 face panels, two diametral struts under the tank; footings; a 10 x 7 m cylindrical tank",
    "(other) with its roof, a balcony grating and handrail; a 0.9 m riser pipe up the axis from a",
    "valve pit; a ladder up a leg; a park with a pump house, benches, walkers, a tube climbing",
    "frame, cars on the street and oaks (two trunks 2.4 m from a leg). Fixed tower, tank and terrain (slope",
    "+ bumps, heights computed in the generator); benches, people, cars, trees and the sensor vary.",
    "Ambiguous (class other, ambiguous: true): the riser pipe (a 0.9 m cylinder in the lattice's",
    "axis, larger than its legs), the ladder (flat bars, 25 mm rungs, 0.45 m off a leg) and the",
    "balcony handrail, the playground frame (76 mm tubes, a small lattice). Not ambiguous: tank,",
    "grating, footings, pit, pump house, benches, cars, people, trees.",
    "Sensor: on_structure on a leg or a girt (roles [leg, strut], face_normal, 30 cm off): on its",
    "side on a battered leg or on its back under a girt, 0-24 m up; the tank fills the sky.",
    "Exercises: a few big round members with 30 mm rods between them (two scales in one lattice);",
    "a huge non-structure cylinder resting on the lattice; trees within reach of a leg.",
    *generator_line("gen_water_tower.py"),
]
sensor = {"placement": "on_structure", "members": Flow({"objects": ["tower"], "roles": ["leg", "strut"]}),
          "orientation": "face_normal", "mount_height": 0.3, "jitter": 0.02, "clearance": 0.05}
write_scene(path("water_tower"), header, "unseen_water_tower", T.spec(), objs, sensor)
print(f"{lat.count()} members, {amb.count()} ladder/handrail, {play.count()} playground")
