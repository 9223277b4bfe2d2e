# Shared helpers for the validation-suite scene generators (tools/validation/gen_*.py and
# tools/validation/holdout/gen_*.py): a tiny YAML emitter (standard library only, no yaml module),
# a node-by-node lattice builder and the roll that turns an L-angle's legs onto two chosen faces.
# Not run on its own; every generator imports it. Rerun every generator: tools/validation/make-all.sh
import math
import os


class Flow:
    """A value written in YAML flow style on one line: {a: 1, b: [1, 2]}."""

    def __init__(self, value):
        self.value = value


class Comment:
    """A '# text' line inside a block list or mapping."""

    def __init__(self, text):
        self.text = text


def num(x):
    if isinstance(x, bool):
        return "true" if x else "false"
    if isinstance(x, int):
        return str(x)
    if isinstance(x, float):
        r = round(x, 4)
        if r == 0:
            r = 0.0
        s = f"{r:.4f}".rstrip("0").rstrip(".")
        return s if s not in ("", "-") else "0"
    return str(x)


def flow(v):
    if isinstance(v, Flow):
        v = v.value
    if isinstance(v, dict):
        return "{" + ", ".join(f"{k}: {flow(x)}" for k, x in v.items()) + "}"
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(flow(x) for x in v) + "]"
    return num(v)


def block(v, indent=0):
    """Block-style YAML of nested dicts/lists; Flow values and scalars stay on their key's line."""
    pad = " " * indent
    out = []
    if isinstance(v, dict):
        for k, x in v.items():
            if isinstance(x, Comment):
                out.append(f"{pad}# {x.text}")
            elif isinstance(x, (dict, list)) and not isinstance(x, Flow) and x:
                out.append(f"{pad}{k}:")
                out.extend(block(x, indent + 2))
            else:
                out.append(f"{pad}{k}: {flow(x)}")
    elif isinstance(v, list):
        for x in v:
            if isinstance(x, Comment):
                out.append(f"{pad}# {x.text}")
            elif isinstance(x, dict):
                inner = block(x, indent + 2)
                out.append(f"{pad}- {inner[0].lstrip()}")
                out.extend(inner[1:])
            else:
                out.append(f"{pad}- {flow(x)}")
    return out


def uniform(lo, hi):
    return Flow({"uniform": [lo, hi]})


def choice(*items):
    return Flow({"choice": list(items)})


def profile(kind, w, d=None, t=None, segments=None):
    p = {"type": kind, "size": [w, w if d is None else d]}
    if t is not None:
        p["thickness"] = t
    if segments is not None:
        p["segments"] = segments
    return Flow(p)


# --- vectors -------------------------------------------------------------------------------------

def sub(a, b):
    return [a[i] - b[i] for i in range(3)]


def add(a, b):
    return [a[i] + b[i] for i in range(3)]


def scale(a, s):
    return [a[i] * s for i in range(3)]


def dot(a, b):
    return sum(a[i] * b[i] for i in range(3))


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def norm(a):
    return math.sqrt(dot(a, a))


def unit(a):
    n = norm(a)
    return [x / n for x in a]


def lerp(a, b, t):
    return [a[i] + (b[i] - a[i]) * t for i in range(3)]


def member_axes(frm, to):
    """Trellis's member frame (src/scene/Builders.cpp memberAxes, roll 0): along, across, third."""
    along = unit(sub(to, frm))
    if abs(along[2]) > 0.999:
        across = sub([1.0, 0.0, 0.0], scale(along, along[0]))
    else:
        across = cross([0.0, 0.0, 1.0], along)
    across = unit(across)
    return along, across, cross(along, across)


def angle_roll(frm, to, leg1, leg2):
    """roll_deg that lays an l_angle's two legs (section +y and +z from its corner) along the world
    directions leg1 and leg2 (roughly perpendicular to the member): the corner then sits on the
    side opposite to both, e.g. outward on a tower leg when leg1/leg2 point at the two neighbours."""
    along, c1, c2 = member_axes(frm, to)
    if dot(cross(leg1, leg2), along) < 0:
        leg1, leg2 = leg2, leg1
    return math.degrees(math.atan2(dot(leg1, c2), dot(leg1, c1)))


def box_rpy(frm, to):
    """Centre, length and rotation_deg [roll, pitch, yaw] of a box whose x axis runs frm -> to."""
    d = sub(to, frm)
    length = norm(d)
    yaw = math.degrees(math.atan2(d[1], d[0]))
    pitch = -math.degrees(math.asin(max(-1.0, min(1.0, d[2] / length))))
    return lerp(frm, to, 0.5), length, [0.0, pitch, yaw]


def rod_box(frm, to, section, cls="other", reflectivity=None, size_override=None):
    """A `box` object spanning frm -> to (guy wire, rail, brace) with a square/rect section."""
    c, length, rpy = box_rpy(frm, to)
    sw, sd = (section, section) if not isinstance(section, (list, tuple)) else section
    o = {"type": "box", "class": cls, "size": Flow([length, sw, sd]), "position": Flow(c),
         "rotation_deg": Flow(rpy)}
    if size_override is not None:
        o["size"] = size_override
    if reflectivity is not None:
        o["reflectivity"] = reflectivity
    return o


def box(centre, size, cls="other", reflectivity=None, rotation_deg=None):
    o = {"type": "box", "class": cls, "size": Flow(size) if not isinstance(size, Flow) else size,
         "position": Flow(centre) if not isinstance(centre, Flow) else centre}
    if rotation_deg is not None:
        o["rotation_deg"] = Flow(rotation_deg) if not isinstance(rotation_deg, Flow) else rotation_deg
    if reflectivity is not None:
        o["reflectivity"] = reflectivity
    return o


def ambiguous(o):
    """Marks object o `ambiguous: true` (scenes/README.md, "Labels"): a thing built like a member
    and fixed to or lying against the lattice (segmenter/README.md, "Ambiguous cases"), scored
    apart. Returns o."""
    o["ambiguous"] = True
    return o


class Lattice:
    """A `lattice` object built node by node; members are deduplicated by their node pair."""

    def __init__(self, **keys):
        self.keys = keys
        self.nodes = {}
        self.members = []
        self.seen = set()

    def node(self, name, xyz):
        self.nodes[name] = [float(v) for v in xyz]
        return name

    def comment(self, text):
        self.members.append(Comment(text))

    def member(self, a, b, **kw):
        key = tuple(sorted((a, b)))
        if key in self.seen or a == b:
            return
        self.seen.add(key)
        m = {"from": a, "to": b}
        m.update(kw)
        self.members.append(Flow(m))

    def count(self):
        return len(self.seen)

    def obj(self):
        o = {"type": "lattice"}
        o.update(self.keys)
        o["nodes"] = {k: Flow(v) for k, v in self.nodes.items()}
        o["members"] = self.members
        return o


def write_scene(path, header, name, ground, objects, sensor):
    """Write a scene file: header comment lines, then name/ground/objects/sensor."""
    lines = [f"# {h}" if h else "#" for h in header]
    lines.append(f"name: {name}")
    if ground is not None:
        lines.append("ground:")
        lines.extend(block(ground, 2))
    lines.append("objects:")
    for o in objects:
        if isinstance(o, Comment):
            lines.append(f"  # {o.text}")
            continue
        lines.extend(block([o], 2))
    lines.append("sensor:")
    lines.extend(block(sensor, 2))
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"wrote {path}")


def repo_path(*parts):
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(os.path.dirname(here))
    return os.path.join(root, *parts)


def suite_path(suite, name):
    """scenes/validation/SUITE/NAME.yaml, for a suite written without running the segmenter."""
    return repo_path("scenes", "validation", suite, name + ".yaml")


def suite_generator_line(suite, script):
    """The last header lines of such a suite's scenes (spread into the header list with *)."""
    return [f"Generated by tools/validation/{suite}/{script}",
            f"(rerun: /usr/bin/python3 tools/validation/{suite}/{script}). Written without running the",
            f"segmenter on it: see scenes/validation/{suite}/README.md."]
