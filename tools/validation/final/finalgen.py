# Shared pieces of the final (unseen) validation-suite generators in tools/validation/final/:
# scenegen's YAML emitter and lattice builder (tools/validation/scenegen.py), plus the two lattice
# shapes most of these families are made of - a square lattice column / tower and a horizontal
# four-chord box truss - written node by node into a scenegen.Lattice.
# Not run on its own; every gen_*.py here imports it. Rerun them all: tools/validation/make-all.sh
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from scenegen import (Comment, Flow, Lattice, ambiguous, angle_roll, box, choice,  # noqa: E402,F401
                      profile, repo_path, rod_box, sub, uniform, unit, write_scene)

CORNERS = ((1, 1), (-1, 1), (-1, -1), (1, -1))  # counter-clockwise seen from above


def square_column(lat, tag, centre, z0, z1, w0, w1, panels, bracing, leg, brace, strut=None,
                  heel_out=True, top_strut=True):
    """A square lattice column from z0 to z1 centred on (x, y) = centre, side w0 at the bottom
    and w1 at the top, `panels` panels; bracing 'x' (both diagonals of every face panel) or
    'zigzag' (one, alternating). Struts at every level above the base (not at the top when
    top_strut is false). L-angle legs get their heel outwards unless heel_out is false. Nodes
    are named TAG_<level><corner a-d>; returns the function (level, corner) -> node name."""
    strut = strut or brace
    cx, cy = centre

    def name(i, k):
        return f"{tag}_{i}{'abcd'[k]}"

    for i in range(panels + 1):
        t = i / panels
        z = z0 + (z1 - z0) * t
        h = (w0 + (w1 - w0) * t) / 2
        for k, (sx, sy) in enumerate(CORNERS):
            lat.node(name(i, k), [cx + sx * h, cy + sy * h, z])
    for i in range(panels):
        for k in range(4):
            a, b = name(i, k), name(i + 1, k)
            kw = {"profile": leg, "part": 1}
            if heel_out and leg.value["type"] == "l_angle":
                pa, pb = lat.nodes[a], lat.nodes[b]
                l1 = unit(sub(lat.nodes[name(i, (k + 1) % 4)], pa))
                l2 = unit(sub(lat.nodes[name(i, (k - 1) % 4)], pa))
                kw["roll_deg"] = round(angle_roll(pa, pb, l1, l2), 2)
            lat.member(a, b, **kw)
    for i in range(1, panels + 1):
        if i == panels and not top_strut:
            continue
        for k in range(4):
            lat.member(name(i, k), name(i, (k + 1) % 4), profile=strut, part=2)
    for i in range(panels):
        for k in range(4):
            n = (k + 1) % 4
            if bracing == "x":
                lat.member(name(i, k), name(i + 1, n), profile=brace, part=3)
                lat.member(name(i, n), name(i + 1, k), profile=brace, part=3)
            elif bracing == "zigzag":
                if (i + k) % 2 == 0:
                    lat.member(name(i, k), name(i + 1, n), profile=brace, part=3)
                else:
                    lat.member(name(i, n), name(i + 1, k), profile=brace, part=3)
    return name


def box_truss(lat, tag, x0, x1, panels, section, chord, web, pattern="warren", y0=0.0, z0=0.0,
              chord_parts=(8, 9), web_faces=("s", "n", "t", "b"), verticals=None, strut=None):
    """A horizontal four-chord box truss along x from x0 to x1, `panels` panels; section(t) gives
    (width, depth) at t in [0, 1] along it, centred on y = y0, bottom chords at z = z0 (or centred
    on z0 + depth/2 when the depth varies, so the axis stays straight). Faces: s (y-), n (y+),
    t (top), b (bottom); each braced 'warren' (alternating diagonals), 'pratt' (verticals, diagonals
    falling to mid-span) or 'x'. Chords carry parts chord_parts (top, bottom). Nodes
    TAG_<i><corner>, corners bs, bn, ts, tn. Returns the node-name function."""
    strut = strut or web
    verticals = (pattern != "warren") if verticals is None else verticals

    def name(i, c):
        return f"{tag}_{i}{c}"

    dmax = max(section(i / panels)[1] for i in range(panels + 1))
    for i in range(panels + 1):
        t = i / panels
        x = x0 + (x1 - x0) * t
        w, d = section(t)
        zb = z0 + (dmax - d) / 2
        for c, (sy, top) in {"bs": (-1, 0), "bn": (1, 0), "ts": (-1, 1), "tn": (1, 1)}.items():
            lat.node(name(i, c), [x, y0 + sy * w / 2, zb + top * d])
    for i in range(panels):
        for c in ("ts", "tn"):
            lat.member(name(i, c), name(i + 1, c), profile=chord, part=chord_parts[0])
        for c in ("bs", "bn"):
            lat.member(name(i, c), name(i + 1, c), profile=chord, part=chord_parts[1])
    faces = {"s": ("bs", "ts"), "n": ("bn", "tn"), "t": ("ts", "tn"), "b": ("bs", "bn")}
    for i in range(panels + 1):
        # frame ring at every station: the verticals of the side faces and the top/bottom struts
        for f, (lo, hi) in faces.items():
            side = f in ("s", "n")
            if side and not (verticals or i in (0, panels)):
                continue
            lat.member(name(i, lo), name(i, hi), profile=(web if side else strut),
                       part=(1 if side else 2))
    for f in web_faces:
        lo, hi = faces[f]
        for i in range(panels):
            falling = (i + 0.5) < panels / 2
            if pattern == "x":
                lat.member(name(i, lo), name(i + 1, hi), profile=web, part=3)
                lat.member(name(i, hi), name(i + 1, lo), profile=web, part=3)
            elif pattern == "pratt":
                a, b = (name(i, hi), name(i + 1, lo)) if falling else (name(i, lo), name(i + 1, hi))
                lat.member(a, b, profile=web, part=3)
            else:
                a, b = (name(i, lo), name(i + 1, hi)) if i % 2 == 0 else (name(i, hi), name(i + 1, lo))
                lat.member(a, b, profile=web, part=3)
    return name
