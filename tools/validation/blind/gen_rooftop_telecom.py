#!/usr/bin/python3
# Writes scenes/validation/blind/rooftop_telecom.yaml: a 15 m triangular tubular telecom mast on a
# steel grillage on a flat office roof 18 m above the street, with sector antennas, a dish, a cable
# ladder to the equipment cabinets, parapets, HVAC units, ducts, a lift overrun, neighbours.
# Rerun: /usr/bin/python3 tools/validation/blind/gen_rooftop_telecom.py   (or tools/validation/make-all.sh)
import math

from blindgen import (Comment, Flow, Lattice, box, generator_line, path, profile, trees,
                      triangular_column, uniform, write_scene)

ROOF = 0.0                        # the roof's surface; the street (the ground) is 18 m below
FACE, PANEL, PANELS = 1.4, 1.5, 10
LEG = profile("round_tube", 0.089, 0.089, 0.006)
BRACE = profile("l_angle", 0.05, 0.05, 0.005)
GRILL = profile("i_beam", 0.2, 0.3, 0.012)
ANG = (90.0, 210.0, 330.0)
R = FACE / math.sqrt(3.0)
MX, MY = 3.0, 2.0                 # mast axis on the roof
Z0 = ROOF + 0.4                   # leg base plates on the grillage


def corner(k, z):
    t = math.radians(ANG[k])
    return [MX + R * math.cos(t), MY + R * math.sin(t), z]


lat = Lattice(**{"class": "structure", "reflectivity": 0.5, "profile": BRACE, "joints": False})
lat.comment("mast: 89 mm tube legs, L 50 horizontals and X braces, 10 panels of 1.5 m, 1.4 m faces")
triangular_column(lat, corner, PANELS, Z0, PANEL, LEG, "x", first_strut=1)
lat.comment("grillage: I 200 x 300 beams on the roof under the legs (two along x, two across)")
ya, yb = corner(0, 0)[1], corner(1, 0)[1]
zg = ROOF + 0.1 + 0.15
for j, y in enumerate((ya, yb)):
    lat.node(f"g{j}a", [MX - 3.0, y, zg])
    lat.node(f"g{j}b", [MX + 3.0, y, zg])
    lat.member(f"g{j}a", f"g{j}b", profile=GRILL, part=2)
for j, x in enumerate((MX - 2.6, MX + 2.6)):
    lat.node(f"gx{j}a", [x, yb - 0.3, zg + 0.3])
    lat.node(f"gx{j}b", [x, ya + 0.3, zg + 0.3])
    lat.member(f"gx{j}a", f"gx{j}b", profile=GRILL, part=2)
objs = [dict(lat.obj(), name="mast")]
objs.append(Comment("grillage pads (other) and the roof slab (other: the roof is not the ground)"))
for j, y in enumerate((ya, yb)):
    for x in (MX - 2.6, MX + 2.6):
        objs.append(box([x, y, ROOF + 0.05], [0.5, 0.5, 0.1], reflectivity=0.35))
objs.append(dict(box([0, 0, -9.0], [30.0, 22.0, 18.0], reflectivity=0.25), name="building"))
top = Z0 + PANELS * PANEL
amb = Lattice(**{"class": "other", "reflectivity": 0.45, "joints": False,
                 "profile": profile("round_tube", 0.076, 0.076, 0.005)})
amb.comment("antenna mounting pipes (76 mm, 2.6 m, two per face) 0.35 m outside the head and a "
            "cable ladder (ambiguous: 60 x 10 stiles, 25 mm rungs every 0.3 m) down face b-c "
            "then across the roof to the cabinets")
NRM = [(math.cos(math.radians(a + 60)), math.sin(math.radians(a + 60))) for a in ANG]   # face normals
for k, (ux, uy) in enumerate(NRM):
    r = R / 2 + 0.35
    for j, off in enumerate((-0.45, 0.45)):
        px, py = MX + ux * r - uy * off, MY + uy * r + ux * off
        amb.node(f"mp{k}{j}a", [px, py, top - 2.4])
        amb.node(f"mp{k}{j}b", [px, py, top + 0.2])
        amb.member(f"mp{k}{j}a", f"mp{k}{j}b")
ux, uy = NRM[1]
RUN = 5.0                         # the ladder's run across the roof, out from face b-c
ldx, ldy = MX + ux * (R / 2 + 0.2), MY + uy * (R / 2 + 0.2)
stile = profile("flat_bar", 0.06, 0.01)
for s, off in (("l", -0.2), ("r", 0.2)):
    amb.node(f"cl{s}a", [ldx - uy * off, ldy + ux * off, top - 0.5])
    amb.node(f"cl{s}b", [ldx - uy * off, ldy + ux * off, ROOF + 0.5])
    amb.node(f"cl{s}c", [ldx - uy * off + ux * RUN, ldy + ux * off + uy * RUN, ROOF + 0.5])
    amb.member(f"cl{s}a", f"cl{s}b", profile=stile, roll_deg=90)
    amb.member(f"cl{s}b", f"cl{s}c", profile=stile, roll_deg=90)
zr = top - 0.8
k = 0
while zr > ROOF + 0.6:
    amb.node(f"ru{k}a", [ldx + uy * 0.2, ldy - ux * 0.2, zr])
    amb.node(f"ru{k}b", [ldx - uy * 0.2, ldy + ux * 0.2, zr])
    amb.member(f"ru{k}a", f"ru{k}b", profile=profile("round_bar", 0.025))
    zr -= 0.3
    k += 1
dr = 0.3
while dr < RUN - 0.1:            # rungs of the run across the roof, along the face's normal
    cx, cy = ldx + ux * dr, ldy + uy * dr
    amb.node(f"rh{k}a", [cx + uy * 0.2, cy - ux * 0.2, ROOF + 0.5])
    amb.node(f"rh{k}b", [cx - uy * 0.2, cy + ux * 0.2, ROOF + 0.5])
    amb.member(f"rh{k}a", f"rh{k}b", profile=profile("round_bar", 0.025))
    dr += 0.3
    k += 1
objs.append(dict(amb.obj(), ambiguous=True))
objs.append(Comment("sector panels (other, ambiguous: bar-sized, 0.3 x 0.12 x 1.9 m, on the pipes)"))
for k, (ux, uy) in enumerate(NRM):
    r = R / 2 + 0.5
    for j, off in enumerate((-0.45, 0.45)):
        px, py = MX + ux * r - uy * off, MY + uy * r + ux * off
        objs.append(dict(box([px, py, top - 1.1], [0.12, 0.3, 1.9], reflectivity=0.6,
                             rotation_deg=[0, 0, round(math.degrees(math.atan2(uy, ux)), 2)]), ambiguous=True))
objs += [
    Comment("a 0.9 m dish, remote radio units, equipment cabinets on a frame (other)"),
    box([MX - 0.9, MY + 0.2, top - 3.2], [0.35, 0.9, 0.9], reflectivity=0.6, rotation_deg=[0, 0, 180]),
    box([MX + 0.2, MY - 0.1, top - 2.6], [0.3, 0.25, 0.5], reflectivity=0.4),
    box([ldx - 0.9, ldy + uy * (RUN + 0.6), ROOF + 0.85], [1.6, 0.8, 1.7], reflectivity=0.5),
    box([ldx + 0.9, ldy + uy * (RUN + 0.6), ROOF + 0.85], [1.6, 0.8, 1.7], reflectivity=0.5),
    Comment("parapets 1.1 m high on the four roof edges, a lift overrun, a stair house (other)"),
    box([0, -10.85, 0.55], [30.0, 0.3, 1.1], reflectivity=0.4),
    box([0, 10.85, 0.55], [30.0, 0.3, 1.1], reflectivity=0.4),
    box([-14.85, 0, 0.55], [0.3, 22.0, 1.1], reflectivity=0.4),
    box([14.85, 0, 0.55], [0.3, 22.0, 1.1], reflectivity=0.4),
    box([-10.0, 6.5, 1.6], [4.0, 4.0, 3.2], reflectivity=0.5),
    box([-4.5, 8.0, 1.4], [3.0, 3.0, 2.8], reflectivity=0.5),
    Comment("HVAC units, ducts and a roof hatch (other), drawn per cloud away from the mast"),
    {"type": "parallelepipeds", "class": "other", "count": uniform(3, 6),
     "size": Flow([uniform(1.2, 3.5), uniform(1.0, 2.2), uniform(0.8, 2.0)]),
     "position": Flow({"uniform": [[-13, -9.5, 0.4], [13, 9.5, 0.4]]}),
     "rotation": "rpy", "no_overlap": True, "keep_out": ["mast"], "keep_out_margin": 0.8,
     "reflectivity": 0.55},
    {"type": "parallelepipeds", "class": "other", "count": uniform(2, 5),
     "size": Flow([uniform(3, 9), uniform(0.4, 0.8), uniform(0.3, 0.6)]),
     "position": Flow({"uniform": [[-10, -9, 0.6], [10, 9, 1.2]]}),
     "rotation": "rpy", "rotation_deg": Flow([0, 0, Flow({"choice": [0, 90]})]), "no_overlap": True,
     "keep_out": ["mast"], "keep_out_margin": 0.5, "reflectivity": 0.6},
    Comment("neighbouring buildings (other) and street trees, cars 18 m below (the ground)"),
    box([0, -30.0, 1.0], [40.0, 16.0, 38.0], reflectivity=0.35),
    box([36.0, 6.0, -3.0], [20.0, 30.0, 30.0], reflectivity=0.35),
    box([-34.0, 10.0, -8.0], [16.0, 40.0, 20.0], reflectivity=0.35),
    trees(uniform(3, 8), 14, 30, species="oak", s=(0.6, 0.9), keep_out=["building"], keep_out_margin=1.0),
    {"type": "parallelepipeds", "class": "other", "count": uniform(3, 8),
     "size": Flow([uniform(3.8, 4.8), uniform(1.7, 1.9), uniform(1.4, 1.6)]),
     "distance": uniform(13, 22), "on_ground": True, "rotation": "rpy", "no_overlap": True,
     "keep_out": ["building"], "keep_out_margin": 0.5,
     "rotation_deg": Flow([0, 0, uniform(0, 360)]), "reflectivity": 0.5},
]
header = [
    "Blind validation family B5 - triangular telecom mast on an office roof.",
    "Stands for: a 15 m three-legged rooftop telecom mast (1.4 m faces, 10 panels of 1.5 m: 89 mm",
    "tube legs, L 50 horizontals and X braces) on an I 200 x 300 steel grillage on pads, on a flat",
    "30 x 22 m roof 18 m above the street; three sectors of two panel antennas on 76 mm pipes, a",
    "dish, radio units, a cable ladder down one face and across the roof to two equipment",
    "cabinets; parapets, a lift overrun, a stair house, HVAC units (bases sunk in the slab) and",
    "ducts drawn per cloud;",
    "neighbouring buildings, street trees and parked cars below.",
    "The roof slab is class other (a block); the ground is the street, 18 m below (mostly beyond",
    "the 30 m range: ground returns are rare).",
    "Ambiguous (class other, ambiguous: true): the antenna pipes (76 mm tubes beside the head), the",
    "cable ladder (flat-bar stiles and 25 mm rungs every 0.3 m: a ladder built of bars, along a",
    "face and then lying 0.5 m over the roof) and the six sector panels (0.3 x 0.12 x 1.9 m,",
    "bar-sized). Not ambiguous: dish, radio units, cabinets, pads, parapets, HVAC, buildings. The",
    "grillage beams are structure (the mast stands on them).",
    "Sensor: on_structure on a leg (face_normal, 25 cm off): on its side, 0.5-15 m above the roof.",
    "Exercises: a lattice whose ground is not the lowest plane (the roof slab); the street far",
    "below; many boxes within 1-6 m; a ladder along a face.",
    *generator_line("gen_rooftop_telecom.py"),
]
ground = {"type": "plane", "size": Flow([140, 140]), "z": -18.0, "reflectivity": 0.2}
sensor = {"placement": "on_structure", "members": Flow({"objects": ["mast"], "roles": ["leg"]}),
          "orientation": "face_normal", "mount_height": 0.25, "jitter": 0.02, "clearance": 0.05}
write_scene(path("rooftop_telecom"), header, "blind_rooftop_telecom", ground, objs, sensor)
print(f"{lat.count()} members, {amb.count()} ambiguous bars")
