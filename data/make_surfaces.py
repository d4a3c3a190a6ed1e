#!/usr/bin/python3
"""Deterministic generator of the test surfaces of tetfront.

Writes closed, outward-oriented, manifold triangle surfaces as ASCII OFF, with
coordinates printed by repr() (they read back bit-exact). Plain Python 3
standard library; the output is byte-identical on every run.

  make_surfaces.py cube --h 0.05 -o FILE     unit cube, mean edge ~ h
  make_surfaces.py cube --n 14 -o FILE       unit cube, n x n squares per face
  make_surfaces.py sphere -o FILE            icosphere, radius 1, 1280 triangles
  make_surfaces.py torus -o FILE             torus R=1, r=0.4, 40 x 16 quads
  make_surfaces.py cavity -o FILE            unit cube with a cubic cavity
  make_surfaces.py plate -o FILE             plate 4 x 4 x 0.2 of 0.1 x 0.5 grid squares
  make_surfaces.py all DIR                   the data/ set of the tests
  make_surfaces.py check FILE...             check existing OFF files

--check (on any generating command) reads every written file back and checks
it: closed and consistently oriented (each edge used exactly twice, in
opposite directions), vertex-manifold, no degenerate triangle, no duplicate
or unused vertex, expected Euler characteristic and component count, positive
signed volume close to the expected one.
"""
import argparse
import math
import sys
from fractions import Fraction
from pathlib import Path

# Mean edge length of an n x n face grid split into triangles, times n: the
# closed cube has 12 n^2 legs of length 1/n and 6 n^2 diagonals of sqrt(2)/n.
CUBE_MEAN_EDGE_FACTOR = (2 + math.sqrt(2)) / 3

SPHERE_RADIUS = 1.0
SPHERE_LEVEL = 3  # 20 * 4^3 = 1280 triangles
TORUS_R, TORUS_r = 1.0, 0.4
TORUS_NU, TORUS_NV = 40, 16  # quads around the major and the minor circle
CAVITY_N_OUTER, CAVITY_N_INNER = 8, 4
CAVITY_LO, CAVITY_HI = 0.3, 0.7
PLATE_SIDES = (4.0, 4.0, 0.2)
PLATE_QUADS = (40, 8, 1)  # quads along x, y, z: thinner than its mean edge

DATA_SET_CUBE_K = (12, 5)  # data/cube_h<k>.off for h = 1/k

# Expected properties per kind: Euler characteristic, components, volume,
# relative tolerance on the volume (the polyhedral approximations of curved
# surfaces are a little smaller than the smooth solid).
EXPECTED = {
    "cube": dict(euler=2, components=1, volume=1.0, rel_tol=1e-12),
    "sphere": dict(euler=2, components=1,
                   volume=4.0 / 3.0 * math.pi * SPHERE_RADIUS ** 3, rel_tol=0.03),
    "torus": dict(euler=0, components=1,
                  volume=2 * math.pi ** 2 * TORUS_R * TORUS_r ** 2, rel_tol=0.05),
    "cavity": dict(euler=4, components=2,
                   volume=1.0 - (CAVITY_HI - CAVITY_LO) ** 3, rel_tol=1e-12),
    "plate": dict(euler=2, components=1,
                  volume=PLATE_SIDES[0] * PLATE_SIDES[1] * PLATE_SIDES[2], rel_tol=1e-12),
}


# ----------------------------------------------------------------- builders

def split_quad(p00, p10, p11, p01, main_diagonal):
    """Two triangles of the counter-clockwise quad p00 p10 p11 p01."""
    if main_diagonal:
        return [(p00, p10, p11), (p00, p11, p01)]
    return [(p00, p10, p01), (p10, p11, p01)]


def grid_coord(lo, hi, i, n):
    """The i-th of n+1 equally spaced values, with exact end points."""
    if i == 0:
        return lo
    if i == n:
        return hi
    return lo + (hi - lo) * i / n


def add_box(points, triangles, n, lo=0.0, hi=1.0, inward=False):
    """Appends the surface of [lo,hi]^3 with an n x n grid per face.

    Vertices are keyed by their integer grid index, so the faces share the
    vertices of the cube edges. The diagonal of a square alternates with the
    parity of the index sum of its lowest corner (a checkerboard)."""
    index = {}

    def vertex(key):
        if key not in index:
            index[key] = len(points)
            points.append(tuple(grid_coord(lo, hi, k, n) for k in key))
        return index[key]

    for axis in range(3):
        b, c = (axis + 1) % 3, (axis + 2) % 3  # e_b x e_c = e_axis
        for side in (0, n):
            u, v = (b, c) if side == n else (c, b)  # u x v points outward
            for i in range(n):
                for j in range(n):
                    corners = []
                    for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)):
                        key = [0, 0, 0]
                        key[axis], key[u], key[v] = side, i + di, j + dj
                        corners.append(vertex(tuple(key)))
                    for t in split_quad(*corners, (side + i + j) % 2 == 0):
                        triangles.append((t[0], t[2], t[1]) if inward else t)


def cube_surface(n):
    points, triangles = [], []
    add_box(points, triangles, n)
    return points, triangles


def cavity_surface(n_outer=CAVITY_N_OUTER, n_inner=CAVITY_N_INNER):
    """Unit cube with the cavity [0.3,0.7]^3; the cavity's triangles face into
    the cavity, so the surface is outward for the solid between the cubes."""
    points, triangles = [], []
    add_box(points, triangles, n_outer)
    add_box(points, triangles, n_inner, CAVITY_LO, CAVITY_HI, inward=True)
    return points, triangles


def icosahedron():
    t = (1 + math.sqrt(5)) / 2
    points = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0),
              (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
              (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    triangles = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11),
                 (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6), (7, 1, 8),
                 (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9),
                 (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    return [normalized(p) for p in points], triangles


def normalized(p):
    length = math.sqrt(sum(x * x for x in p))
    return tuple(x / length for x in p)


def subdivide_on_sphere(points, triangles):
    """Splits each triangle in four, projecting the edge midpoints."""
    midpoint = {}

    def middle(a, b):
        key = (min(a, b), max(a, b))
        if key not in midpoint:
            midpoint[key] = len(points)
            points.append(normalized([(x + y) / 2 for x, y in zip(points[a], points[b])]))
        return midpoint[key]

    result = []
    for a, b, c in triangles:
        ab, bc, ca = middle(a, b), middle(b, c), middle(c, a)
        result += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
    return result


def sphere_surface(level=SPHERE_LEVEL, radius=SPHERE_RADIUS):
    points, triangles = icosahedron()
    for _ in range(level):
        triangles = subdivide_on_sphere(points, triangles)
    return [tuple(radius * x for x in p) for p in points], triangles


def torus_surface(R=TORUS_R, r=TORUS_r, nu=TORUS_NU, nv=TORUS_NV):
    """Parametric torus around the z axis; (d/du x d/dv) points outward."""
    points = []
    for i in range(nu):
        u = 2 * math.pi * i / nu
        for j in range(nv):
            v = 2 * math.pi * j / nv
            ring = R + r * math.cos(v)
            points.append((ring * math.cos(u), ring * math.sin(u), r * math.sin(v)))

    def vertex(i, j):
        return (i % nu) * nv + (j % nv)

    triangles = []
    for i in range(nu):
        for j in range(nv):
            quad = (vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1), vertex(i, j + 1))
            triangles += split_quad(*quad, (i + j) % 2 == 0)
    return points, triangles


def grid_box(lo, hi, quads):
    """The box [lo, hi] with quads[a] squares along axis a on each face; a
    square's diagonal alternates with the parity of its grid position."""
    points, triangles, index = [], [], {}

    def vertex(p):
        if p not in index:
            index[p] = len(points)
            points.append(p)
        return index[p]

    for axis in range(3):
        u, w = [a for a in range(3) if a != axis]
        for side in (0, 1):
            for i in range(quads[u]):
                for j in range(quads[w]):
                    corners = []
                    for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)):
                        p = [0.0, 0.0, 0.0]
                        p[axis] = hi[axis] if side else lo[axis]
                        p[u] = lo[u] + (hi[u] - lo[u]) * (i + di) / quads[u]
                        p[w] = lo[w] + (hi[w] - lo[w]) * (j + dj) / quads[w]
                        corners.append(vertex(tuple(p)))
                    a, b, c, d = corners
                    pair = [(a, b, c), (a, c, d)] if (i + j) % 2 == 0 else [(a, b, d), (b, c, d)]
                    for t in pair:
                        n = cross(sub(points[t[1]], points[t[0]]), sub(points[t[2]], points[t[0]]))
                        out = n[axis] > 0 if side else n[axis] < 0
                        triangles.append(t if out else (t[0], t[2], t[1]))
    return points, triangles


def plate_surface(sides=PLATE_SIDES, quads=PLATE_QUADS):
    return grid_box((0, 0, 0), sides, quads)


def cube_n_for_h(h):
    return max(1, round(CUBE_MEAN_EDGE_FACTOR / h))


# ---------------------------------------------------------------------- I/O

def off_text(points, triangles):
    lines = ["OFF", "%d %d 0" % (len(points), len(triangles))]
    lines += [" ".join(repr(float(x)) for x in p) for p in points]
    lines += ["3 %d %d %d" % t for t in triangles]
    return "\n".join(lines) + "\n"


def write_off(path, points, triangles):
    Path(path).write_text(off_text(points, triangles), encoding="ascii")


def read_off(path):
    """Reads a triangle OFF file (comments '#' and blank lines allowed)."""
    words = []
    for line in Path(path).read_text(encoding="ascii").splitlines():
        words += line.split("#", 1)[0].split()
    if not words or words[0] != "OFF":
        raise ValueError("%s: not an OFF file" % path)
    nv, nf = int(words[1]), int(words[2])
    pos = 4
    points = []
    for _ in range(nv):
        points.append(tuple(float(w) for w in words[pos:pos + 3]))
        pos += 3
    triangles = []
    for k in range(nf):
        if words[pos] != "3":
            raise ValueError("%s: face %d is not a triangle" % (path, k))
        triangles.append(tuple(int(w) for w in words[pos + 1:pos + 4]))
        pos += 4
    return points, triangles


# -------------------------------------------------------------------- check

def sub(p, q):
    return (p[0] - q[0], p[1] - q[1], p[2] - q[2])


def cross(p, q):
    return (p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0])


def dot(p, q):
    return p[0] * q[0] + p[1] * q[1] + p[2] * q[2]


def signed_volume(points, triangles):
    return math.fsum(dot(points[a], cross(points[b], points[c]))
                     for a, b, c in triangles) / 6.0


def undirected_edges(triangles):
    return {(min(a, b), max(a, b)) for t in triangles for a, b in zip(t, t[1:] + t[:1])}


def edge_lengths(points, triangles):
    return [math.dist(points[a], points[b]) for a, b in sorted(undirected_edges(triangles))]


def orientation_defects(triangles):
    """Edges not used exactly once in each direction (open, non-manifold or
    inconsistently oriented)."""
    directed = {}
    for k, t in enumerate(triangles):
        for a, b in zip(t, t[1:] + t[:1]):
            directed.setdefault((a, b), []).append(k)
    defects = []
    for (a, b), faces in sorted(directed.items()):
        if len(faces) != 1:
            defects.append("edge %d->%d used %d times in that direction" % (a, b, len(faces)))
        elif (b, a) not in directed:
            defects.append("edge %d-%d is a border (face %d)" % (a, b, faces[0]))
    return defects


def vertex_manifold_defects(num_points, triangles):
    """Vertices whose incident triangles do not form one closed fan."""
    fan = [dict() for _ in range(num_points)]  # at vertex a: b -> c
    for a, b, c in triangles:
        fan[a][b], fan[b][c], fan[c][a] = c, a, b
    defects = []
    for v, links in enumerate(fan):
        if not links:
            defects.append("vertex %d is unused" % v)
            continue
        start = next(iter(links))
        steps, w = 1, links[start]
        while w != start and w in links and steps <= len(links):
            w, steps = links[w], steps + 1
        if w != start or steps != len(links):
            defects.append("vertex %d: its triangles are not one fan" % v)
    return defects


def component_count(num_points, triangles):
    parent = list(range(num_points))

    def root(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    for a, b, c in triangles:
        for x in (b, c):
            parent[root(x)] = root(a)
    return len({root(a) for t in triangles for a in t})


def basic_defects(points, triangles):
    defects = []
    if len(set(points)) != len(points):
        defects.append("%d duplicate vertices" % (len(points) - len(set(points))))
    for k, (a, b, c) in enumerate(triangles):
        if not all(0 <= i < len(points) for i in (a, b, c)):
            defects.append("face %d: vertex index out of range" % k)
        elif len({a, b, c}) < 3:
            defects.append("face %d: repeated vertex" % k)
        else:
            n = cross(sub(points[b], points[a]), sub(points[c], points[a]))
            if dot(n, n) == 0.0:
                defects.append("face %d: zero area" % k)
    return defects


def surface_stats(points, triangles):
    lengths = edge_lengths(points, triangles)
    return dict(vertices=len(points), triangles=len(triangles), edges=len(lengths),
                euler=len(points) - len(lengths) + len(triangles),
                components=component_count(len(points), triangles),
                volume=signed_volume(points, triangles),
                mean_edge=math.fsum(lengths) / len(lengths),
                min_edge=min(lengths), max_edge=max(lengths))


def expectation_defects(stats, kind):
    if stats["volume"] <= 0:
        return ["signed volume %r is not positive (inward?)" % stats["volume"]]
    if kind is None:
        return []
    want = EXPECTED[kind]
    defects = []
    for key in ("euler", "components"):
        if stats[key] != want[key]:
            defects.append("%s is %d, expected %d" % (key, stats[key], want[key]))
    if abs(stats["volume"] - want["volume"]) > want["rel_tol"] * want["volume"]:
        defects.append("volume %r, expected %r (rel. tol. %g)"
                       % (stats["volume"], want["volume"], want["rel_tol"]))
    return defects


def check_surface(path, kind):
    """Checks the OFF file at path; prints one report line; returns ok."""
    points, triangles = read_off(path)
    defects = basic_defects(points, triangles)
    if not defects:
        defects = (orientation_defects(triangles)
                   + vertex_manifold_defects(len(points), triangles))
    stats = surface_stats(points, triangles) if not defects else None
    if stats:
        defects = expectation_defects(stats, kind)
    status = "OK" if not defects else "FAIL"
    print("check %s [%s]: %s" % (path, kind or "generic", status))
    if stats:
        expected = EXPECTED[kind]["volume"] if kind else float("nan")
        print("  V=%d F=%d E=%d euler=%d components=%d volume=%.12g (expected %.12g)"
              % (stats["vertices"], stats["triangles"], stats["edges"], stats["euler"],
                 stats["components"], stats["volume"], expected))
        print("  edge length: mean %.6g min %.6g max %.6g"
              % (stats["mean_edge"], stats["min_edge"], stats["max_edge"]))
    for d in defects[:10]:
        print("  defect: " + d)
    if len(defects) > 10:
        print("  ... and %d more defects" % (len(defects) - 10))
    return not defects


def kind_from_name(path):
    name = Path(path).name
    for prefix, kind in (("cube_cavity", "cavity"), ("cavity", "cavity"),
                         ("cube", "cube"), ("sphere", "sphere"), ("torus", "torus"),
                         ("plate", "plate")):
        if name.startswith(prefix):
            return kind
    return None


# ---------------------------------------------------------------------- CLI

def emit(path, kind, surface, check, note=""):
    """Writes the surface, prints a summary; with check, verifies the file
    (including the bit-exact round trip). Returns ok."""
    points, triangles = surface
    write_off(path, points, triangles)
    lengths = edge_lengths(points, triangles)
    print("wrote %s: %d vertices, %d triangles, mean edge %.6g%s"
          % (path, len(points), len(triangles), math.fsum(lengths) / len(lengths), note))
    if not check:
        return True
    if read_off(path) != (points, [tuple(t) for t in triangles]):
        print("check %s: FAIL: the file does not read back bit-exact" % path)
        return False
    return check_surface(path, kind)


def parse_length(text):
    """A positive length: a decimal number or a fraction such as 1/12."""
    value = float(Fraction(text))
    if value <= 0:
        raise argparse.ArgumentTypeError("must be positive: %s" % text)
    return value


def cube_from_args(args):
    n = args.n if args.n else cube_n_for_h(args.h)
    note = " (n=%d%s)" % (n, ", target h %.6g" % args.h if not args.n else "")
    return cube_surface(n), note


def write_data_set(directory, check):
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    ok = True
    for k in DATA_SET_CUBE_K:
        n = cube_n_for_h(1.0 / k)
        ok &= emit(directory / ("cube_h%d.off" % k), "cube", cube_surface(n), check,
                   " (n=%d, target h 1/%d = %.6g)" % (n, k, 1.0 / k))
    ok &= emit(directory / "sphere.off", "sphere", sphere_surface(), check)
    ok &= emit(directory / "torus.off", "torus", torus_surface(), check)
    ok &= emit(directory / "cube_cavity.off", "cavity", cavity_surface(), check)
    # Out of the top folder, which the example pictures test meshes file by file:
    # its fallbacks take 10-15 s.
    (directory / "hard").mkdir(exist_ok=True)
    ok &= emit(directory / "hard" / "plate.off", "plate", plate_surface(), check)
    return ok


def parse_args(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub_parsers = parser.add_subparsers(dest="command", required=True)
    cube = sub_parsers.add_parser("cube", help="unit cube [0,1]^3")
    size = cube.add_mutually_exclusive_group(required=True)
    size.add_argument("--h", type=parse_length,
                      help="target mean edge length (e.g. 0.05 or 1/12)")
    size.add_argument("--n", type=int, help="squares per face side")
    for name in ("sphere", "torus", "cavity", "plate"):
        sub_parsers.add_parser(name, help="the data set's %s" % name)
    for p in sub_parsers.choices.values():
        p.add_argument("-o", "--output", required=True, help="output OFF file")
    every = sub_parsers.add_parser("all", help="write the data/ set into DIR")
    every.add_argument("directory")
    check = sub_parsers.add_parser("check", help="check OFF files")
    check.add_argument("files", nargs="+")
    check.add_argument("--kind", choices=sorted(EXPECTED),
                       help="expected kind (default: from the file name)")
    for p in sub_parsers.choices.values():
        if p is not check:
            p.add_argument("--check", action="store_true",
                           help="read each written file back and check it")
    return parser.parse_args(argv)


def main(argv):
    args = parse_args(argv)
    if args.command == "check":
        results = [check_surface(f, args.kind or kind_from_name(f)) for f in args.files]
        return 0 if all(results) else 1
    if args.command == "all":
        return 0 if write_data_set(args.directory, args.check) else 1
    if args.command == "cube":
        surface, note = cube_from_args(args)
    else:
        builders = dict(sphere=sphere_surface, torus=torus_surface, cavity=cavity_surface,
                        plate=plate_surface)
        surface, note = builders[args.command](), ""
    return 0 if emit(args.output, args.command, surface, args.check, note) else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
