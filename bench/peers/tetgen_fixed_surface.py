"""TetGen (Debian `tetgen` 1.5) on a closed OFF surface, the surface kept
fixed (-Y: no Steiner point on the boundary), quality -q1.414 and the volume
bound a<V> with V the volume of the regular tet of edge SIZE.

peers_series.py runs the `tetgen` process itself (so that its peak RSS is
TetGen's own) and uses these helpers for the command line, the meshing
seconds TetGen prints, and its .node/.ele output.
"""
import math
import re
from pathlib import Path


def regular_tet_volume(edge):
    return edge ** 3 / (6.0 * math.sqrt(2.0))


def command(surface, size):
    """`surface` should sit in a scratch directory: TetGen writes beside it."""
    return ["tetgen", "-pYq1.414a%r" % regular_tet_volume(size), str(surface)]


def meshing_seconds(stdout):
    """TetGen's own clock: "Total running seconds" less "Output seconds" (it
    starts after reading the input), or None when it printed neither."""
    total = re.search(r"Total running seconds:\s*([0-9.eE+-]+)", stdout)
    output = re.search(r"Output seconds:\s*([0-9.eE+-]+)", stdout)
    if not total:
        return None
    return float(total.group(1)) - (float(output.group(1)) if output else 0.0)


def output_files(surface):
    """TetGen names its result SURFACE_STEM.1.node / .ele beside the input."""
    stem = Path(surface).with_suffix("")
    return Path(f"{stem}.1.node"), Path(f"{stem}.1.ele")


def _records(path):
    """The non-comment lines of a TetGen file, split into tokens."""
    with open(path) as f:
        return [line.split("#", 1)[0].split() for line in f if line.split("#", 1)[0].strip()]


def to_medit(node_path, ele_path, out_path):
    """Writes TetGen's result as Medit .mesh, coordinates copied as text (so
    exactly as TetGen printed them), indices rebased to the first node's
    number. Returns the number of tets."""
    nodes, tets = _records(node_path), _records(ele_path)
    count, first = int(nodes[0][0]), int(nodes[1][0])
    with open(out_path, "w") as f:
        f.write(f"MeshVersionFormatted 2\nDimension 3\nVertices\n{count}\n")
        for record in nodes[1:count + 1]:
            f.write(f"{record[1]} {record[2]} {record[3]} 0\n")
        f.write(f"Tetrahedra\n{int(tets[0][0])}\n")
        for record in tets[1:int(tets[0][0]) + 1]:
            a, b, c, d = (int(i) - first + 1 for i in record[1:5])
            f.write(f"{a} {b} {c} {d} 1\n")
        f.write("End\n")
    return int(tets[0][0])
