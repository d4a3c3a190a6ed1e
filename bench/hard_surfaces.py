#!/usr/bin/python3
"""Writes hard valid surfaces that are in no corpus, for robustness runs:
twisted prisms, thin slabs and plates, bars, cavities near a wall, boxes a
hair apart, needle cylinders, spiky stars, combs, bumpy and stretched
spheres, tiny and far-off cubes. Each is closed, manifold and outward.

    /usr/bin/python3 bench/hard_surfaces.py DIR
    /usr/bin/python3 bench/corpus_table.py --data DIR --folders hard --timeout 60

The first writes DIR/hard/*.off; the second meshes each with the defaults
and prints the table. Plain Python 3 standard library; the files are the
same, byte for byte, on every run.
"""
import math
import sys
from pathlib import Path

sys.dont_write_bytecode = True  # no __pycache__ beside data/'s surfaces
sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "data"))
from make_surfaces import dot, grid_box as box, off_text, signed_volume  # noqa: E402


def scaled(p, s):
    return (p[0] * s, p[1] * s, p[2] * s)


def unit(p):
    return scaled(p, 1.0 / math.sqrt(dot(p, p)))


def outward(points, triangles):
    """The triangles, all reversed if they enclose a negative volume."""
    if signed_volume(points, triangles) > 0:
        return triangles
    return [(a, c, b) for a, b, c in triangles]


def merged(*parts):
    points, triangles = [], []
    for p, t in parts:
        base = len(points)
        points += p
        triangles += [(a + base, b + base, c + base) for a, b, c in t]
    return points, triangles


def reversed_faces(surface):
    points, triangles = surface
    return points, [(a, c, b) for a, b, c in triangles]


def twisted_prism(n, twist_deg, height, layers=1):
    """An n-gon prism, each layer's top turned by twist_deg, each side quad
    split along its diagonal from bottom vertex i + 1 to top vertex i, its
    caps fans from their centres."""
    points, triangles = [], []
    for level in range(layers + 1):
        turn = math.radians(twist_deg) * level
        for i in range(n):
            a = 2 * math.pi * i / n + turn
            points.append((math.cos(a), math.sin(a), height * level / layers))
    for level in range(layers):
        for i in range(n):
            a, b = level * n + i, level * n + (i + 1) % n
            c, d = b + n, a + n
            triangles += [(a, b, d), (b, c, d)]
    bottom, top = len(points), len(points) + 1
    points += [(0.0, 0.0, 0.0), (0.0, 0.0, height)]
    for i in range(n):
        triangles.append((bottom, (i + 1) % n, i))
        triangles.append((top, layers * n + i, layers * n + (i + 1) % n))
    return points, outward(points, triangles)


def cylinder(n, radius, height, bands=1):
    """n points per ring, `bands` rings of side quads, fan caps (needles)."""
    points, triangles = [], []
    for level in range(bands + 1):
        for i in range(n):
            a = 2 * math.pi * i / n
            points.append((radius * math.cos(a), radius * math.sin(a), height * level / bands))
    for level in range(bands):
        for i in range(n):
            a, b = level * n + i, level * n + (i + 1) % n
            triangles += [(a, b, b + n), (a, b + n, a + n)]
    top = bands * n
    for i in range(1, n - 1):
        triangles += [(0, i + 1, i), (top, top + i, top + i + 1)]
    return points, outward(points, triangles)


def icosahedron():
    t = (1 + math.sqrt(5)) / 2
    points = [unit(p) for p in ((-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t),
                                (0, 1, t), (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1),
                                (-t, 0, -1), (-t, 0, 1))]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
             (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
             (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    return points, faces


def icosphere(levels):
    points, faces = icosahedron()
    for _ in range(levels):
        middle = {}

        def mid(a, b):
            key = (min(a, b), max(a, b))
            if key not in middle:
                middle[key] = len(points)
                points.append(unit(tuple(x + y for x, y in zip(points[a], points[b]))))
            return middle[key]

        split = []
        for a, b, c in faces:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            split += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = split
    return points, faces


def spiky(length):
    """An icosahedron with a spike of apex at `length` on each face."""
    points, faces = icosahedron()
    triangles = []
    for a, b, c in faces:
        centre = unit(tuple((x + y + z) / 3 for x, y, z in zip(points[a], points[b], points[c])))
        k = len(points)
        points.append(scaled(centre, length))
        triangles += [(a, b, k), (b, c, k), (c, a, k)]
    return points, outward(points, triangles)


def extruded(polygon, depth):
    """The counter-clockwise (x, z) polygon swept along y by depth; caps by
    ear clipping."""
    n = len(polygon)
    points = [(x, 0.0, z) for x, z in polygon] + [(x, depth, z) for x, z in polygon]

    def turn(a, b, c):
        return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])

    left, caps = list(range(n)), []
    while len(left) > 3:
        for k in range(len(left)):
            i0, i1, i2 = left[k - 1], left[k], left[(k + 1) % len(left)]
            a, b, c = polygon[i0], polygon[i1], polygon[i2]
            if turn(a, b, c) <= 0:
                continue
            if any(turn(a, b, polygon[j]) >= 0 and turn(b, c, polygon[j]) >= 0 and
                   turn(c, a, polygon[j]) >= 0 for j in left if j not in (i0, i1, i2)):
                continue
            caps.append((i0, i1, i2))
            left.pop(k)
            break
        else:
            raise RuntimeError("ear clipping found no ear")
    caps.append(tuple(left))
    triangles = []
    for a, b, c in caps:
        triangles += [(a, b, c), (a + n, c + n, b + n)]
    for i in range(n):
        j = (i + 1) % n
        triangles += [(i, j + n, j), (i, i + n, j + n)]
    return points, outward(points, triangles)


def comb(teeth, width, gap, tooth_height, base_height, depth):
    spans = [(k * (width + gap), k * (width + gap) + width) for k in range(teeth)]
    polygon = [(0.0, 0.0), (spans[-1][1], 0.0)]
    for k, (x0, x1) in enumerate(reversed(spans)):
        polygon += [(x1, base_height + tooth_height), (x0, base_height + tooth_height)]
        if k < teeth - 1:
            polygon += [(x0, base_height), (x0 - gap, base_height)]
    return extruded(polygon, depth)


def moved(surface, scale=1.0, shift=(0.0, 0.0, 0.0)):
    points, triangles = surface
    return [tuple(x * scale + s for x, s in zip(p, shift)) for p in points], triangles


def stretched(surface, factors):
    points, triangles = surface
    return [tuple(x * f for x, f in zip(p, factors)) for p in points], triangles


def bumpy(surface):
    points, triangles = surface
    return [scaled(p, 1 + 0.1 * math.sin(7 * p[0]) * math.cos(5 * p[1])) for p in points], triangles


def surfaces():
    cube = ((0, 0, 0), (1, 1, 1))
    yield "cube_12_triangles", box(*cube, (1, 1, 1))
    yield "cube_12_triangles_x1e-9", moved(box(*cube, (1, 1, 1)), scale=1e-9)
    yield "cube_12_triangles_at_1e9", moved(box(*cube, (1, 1, 1)), shift=(1e9, 0, 0))
    yield "bar_100_to_1", box((0, 0, 0), (100, 1, 1), (1, 1, 1))
    yield "bar_graded", box((0, 0, 0), (10, 1, 1), (100, 3, 3))
    yield "cube_anisotropic_grid", box(*cube, (40, 4, 20))
    for n, twist in ((3, 30), (3, 50), (4, 35), (5, 30), (6, 25), (8, 20)):
        yield f"twist_n{n}_{twist}deg", twisted_prism(n, twist, 1.0)
    yield "twist_tower_n4", twisted_prism(4, 30, 3.0, layers=4)
    yield "twist_flat_n3", twisted_prism(3, 40, 0.05)
    yield "twist_tall_n3", twisted_prism(3, 40, 20.0)
    for thickness in (1e-2, 1e-3, 1e-4):
        yield f"slab_12_triangles_{thickness:g}", box((0, 0, 0), (1, 1, thickness), (1, 1, 1))
        yield f"slab_grid10_{thickness:g}", box((0, 0, 0), (1, 1, thickness), (10, 10, 1))
    yield "slab_grid50_0.001", box((0, 0, 0), (1, 1, 1e-3), (50, 50, 1))
    yield "plate_4x4x0.2_two_layers", box((0, 0, 0), (4, 4, 0.2), (40, 8, 2))
    yield "plate_2x4x0.2", box((0, 0, 0), (2, 4, 0.2), (20, 8, 1))
    yield "plate_4x4x0.2", box((0, 0, 0), (4, 4, 0.2), (40, 8, 1))  # data/hard/plate.off
    yield "cavity_near_wall", merged(box(*cube, (6, 6, 6)), reversed_faces(
        box((0.3, 0.3, 0.001), (0.7, 0.7, 0.4), (3, 3, 3))))
    yield "two_cavities", merged(box((0, 0, 0), (2, 1, 1), (10, 5, 5)), reversed_faces(
        box((0.2, 0.2, 0.2), (0.8, 0.8, 0.8), (2, 2, 2))), reversed_faces(
        box((1.2, 0.2, 0.2), (1.8, 0.8, 0.8), (1, 1, 1))))
    yield "cavity_fine_in_coarse", merged(box(*cube, (4, 4, 4)), reversed_faces(
        box((0.45, 0.45, 0.45), (0.55, 0.55, 0.55), (10, 10, 10))))
    yield "cavity_coarse_in_fine", merged(box(*cube, (24, 24, 24)), reversed_faces(
        box((0.2, 0.2, 0.2), (0.8, 0.8, 0.8), (1, 1, 1))))
    yield "two_boxes_gap_1e-4", merged(box(*cube, (4, 4, 4)),
                                       box((0, 0, 1 + 1e-4), (1, 1, 2), (3, 3, 3)))
    yield "two_boxes_offset_gap_1e-8", merged(box(*cube, (4, 4, 4)),
                                              box((0.5, 0.5, 1 + 1e-8), (1.5, 1.5, 2), (5, 5, 5)))
    for n, radius, height in ((12, 0.01, 1), (40, 0.02, 2), (6, 0.5, 0.01), (64, 1, 0.05)):
        yield f"cylinder_n{n}_r{radius:g}_h{height:g}", cylinder(n, radius, height)
    yield "cylinder_30_bands", cylinder(48, 0.3, 3.0, bands=30)
    yield "disc_200_fan", cylinder(200, 0.5, 0.5, bands=2)
    yield "spiky_3", spiky(3)
    yield "spiky_10", spiky(10)
    yield "comb_5", comb(5, 0.1, 0.02, 1.0, 0.2, 0.5)
    yield "comb_12", comb(12, 0.05, 0.01, 1.0, 0.1, 0.4)
    yield "comb_20_thin", comb(20, 0.01, 0.005, 0.5, 0.05, 0.3)
    yield "bumpy_sphere", bumpy(icosphere(4))
    yield "ellipsoid_25_to_1", stretched(icosphere(2), (5, 0.5, 0.2))
    yield "ellipsoid_20_to_1_fine", stretched(icosphere(4), (10, 1, 0.5))


def main(argv):
    if len(argv) != 1:
        sys.exit(__doc__)
    folder = Path(argv[0]) / "hard"
    folder.mkdir(parents=True, exist_ok=True)
    count = 0
    for name, (points, triangles) in surfaces():
        if signed_volume(points, triangles) <= 0:
            sys.exit(f"hard_surfaces: {name} is not outward")
        (folder / f"{name}.off").write_text(off_text(points, triangles), encoding="ascii")
        count += 1
    print(f"wrote {count} surfaces to {folder}")


if __name__ == "__main__":
    main(sys.argv[1:])
