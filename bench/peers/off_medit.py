"""OFF reading and Medit .mesh writing shared by the peer runners.

Coordinates are written with repr(), which round-trips a double exactly, so
the input surface's vertices reach `tetfront check --surface` bit for bit.
"""


def read_off(path):
    """Returns (points as float triples, triangles as 0-based index triples)."""
    tokens = []
    with open(path) as f:
        for line in f:
            tokens.extend(line.split("#", 1)[0].split())
    if not tokens or tokens[0] != "OFF":
        raise SystemExit(f"{path}: not an OFF file")
    nv, nf = int(tokens[1]), int(tokens[2])
    values = tokens[4:]
    points = [tuple(map(float, values[3 * i:3 * i + 3])) for i in range(nv)]
    faces, k = [], 3 * nv
    for _ in range(nf):
        n = int(values[k])
        if n != 3:
            raise SystemExit(f"{path}: face {len(faces)} has {n} vertices, not 3")
        faces.append(tuple(int(x) for x in values[k + 1:k + 4]))
        k += n + 1
    return points, faces


def write_medit(path, points, tets):
    """points: float triples; tets: 0-based, positively oriented quadruples."""
    with open(path, "w") as f:
        f.write("MeshVersionFormatted 2\nDimension 3\n")
        f.write(f"Vertices\n{len(points)}\n")
        for x, y, z in points:
            f.write(f"{x!r} {y!r} {z!r} 0\n")
        f.write(f"Tetrahedra\n{len(tets)}\n")
        for a, b, c, d in tets:
            f.write(f"{a + 1} {b + 1} {c + 1} {d + 1} 1\n")
        f.write("End\n")
