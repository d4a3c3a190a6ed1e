#!/usr/bin/python3
"""Makes the seeds of the surface fuzz targets, tests/fuzz/seeds/{off,obj,
stl,ply,poly,smesh} and, for the mesh files read as surfaces,
seeds/surface_{mesh,msh,vtu,vtk,inp}: a unit cube and a tetrahedron in each
format's variants (valid), and a few invalid surfaces (inward, open, non-manifold, self-intersecting,
degenerate, truncated), so that the fuzzer starts on both sides of every
check. Standard library only.

  /usr/bin/python3 tests/fuzz/make_surface_seeds.py
"""
import struct
from pathlib import Path

SEEDS = Path(__file__).resolve().parent / "seeds"

CUBE_POINTS = [(x, y, z) for z in (0, 1) for (x, y) in ((0, 0), (1, 0), (1, 1), (0, 1))]
CUBE_FACES = [(0, 2, 1), (0, 3, 2), (4, 5, 6), (4, 6, 7), (0, 1, 5), (0, 5, 4),
              (1, 2, 6), (1, 6, 5), (2, 3, 7), (2, 7, 6), (3, 0, 4), (3, 4, 7)]
TET_POINTS = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
TET_FACES = [(0, 2, 1), (0, 1, 3), (1, 2, 3), (0, 3, 2)]


def inward(faces):
    return [(a, c, b) for a, b, c in faces]


def shifted(points, d):
    return [(x + d, y + d, z + d) for x, y, z in points]


# Invalid surfaces, each failing one check of validate_soup.
def invalid_surfaces():
    two = CUBE_POINTS + shifted(CUBE_POINTS, 0.5)
    return {
        "inward_cube": (CUBE_POINTS, inward(CUBE_FACES)),
        "open_cube": (CUBE_POINTS, CUBE_FACES[:-1]),
        "fin_tet": (TET_POINTS + [(1, 1, 0)], TET_FACES + [(1, 2, 4)]),
        "intersecting_cubes": (two, CUBE_FACES + [tuple(v + 8 for v in f) for f in CUBE_FACES]),
        "flat_tet": ([(0, 0, 0), (1, 0, 0), (2, 0, 0), (0, 0, 1)], TET_FACES),
        "flipped_face_tet": (TET_POINTS, TET_FACES[:-1] + [inward(TET_FACES[-1:])[0]]),
    }


def off(points, faces, header="OFF"):
    lines = [header, "%d %d 0" % (len(points), len(faces))]
    lines += ["%r %r %r" % p for p in points]
    lines += ["%d %s" % (len(f), " ".join(map(str, f))) for f in faces]
    return ("\n".join(lines) + "\n").encode()


def obj(points, faces, style="plain"):
    lines = ["# seed", "o seed"] + ["v %r %r %r" % p for p in points]
    if style == "slashes":
        lines += ["vt 0 0", "vn 0 0 1"]
        lines += ["f " + " ".join("%d/1/1" % (v + 1) for v in f) for f in faces]
    elif style == "relative":
        n = len(points)
        lines += ["f " + " ".join(str(v - n) for v in f) for f in faces]
    else:
        lines += ["f " + " ".join(str(v + 1) for v in f) for f in faces]
    return ("\n".join(lines) + "\n").encode()


def stl_ascii(points, faces):
    out = ["solid seed"]
    for f in faces:
        out += ["facet normal 0 0 0", " outer loop"]
        out += ["  vertex %r %r %r" % points[v] for v in f]
        out += [" endloop", "endfacet"]
    out.append("endsolid seed")
    return ("\n".join(out) + "\n").encode()


def stl_binary(points, faces, header=b"binary seed"):
    body = b"".join(struct.pack("<12fH", 0, 0, 0, *[c for v in f for c in points[v]], 0) for f in faces)
    return header.ljust(80, b" ") + struct.pack("<I", len(faces)) + body


def ply(points, faces, fmt="ascii", extra=False):
    header = ["ply", "format %s 1.0" % fmt, "comment seed", "element vertex %d" % len(points),
              "property float x", "property float y", "property float z"]
    if extra:
        header += ["property uchar red"]
    header += ["element face %d" % len(faces), "property list uchar int vertex_indices"]
    if extra:
        header += ["property float quality", "element edge 1", "property int vertex1",
                   "property int vertex2"]
    header.append("end_header")
    text = ("\n".join(header) + "\n").encode()
    if fmt == "ascii":
        body = ["%r %r %r" % p + (" 7" if extra else "") for p in points]
        body += ["%d %s" % (len(f), " ".join(map(str, f))) + (" 0.5" if extra else "") for f in faces]
        body += ["0 1"] if extra else []
        return text + ("\n".join(body) + "\n").encode()
    e = "<" if fmt == "binary_little_endian" else ">"
    data = b"".join(struct.pack(e + "3f", *p) + (b"\x07" if extra else b"") for p in points)
    data += b"".join(struct.pack(e + "B%di" % len(f), len(f), *f) + (struct.pack(e + "f", 0.5) if extra else b"")
                     for f in faces)
    data += struct.pack(e + "2i", 0, 1) if extra else b""
    return text + data


def medit(points, faces):
    lines = ["MeshVersionFormatted 2", "Dimension 3", "Vertices", str(len(points))]
    lines += ["%r %r %r 0" % p for p in points]
    lines += ["Triangles", str(len(faces))] + ["%d %d %d 1" % tuple(v + 1 for v in f) for f in faces]
    return ("\n".join(lines + ["End"]) + "\n").encode()


def msh41(points, faces):
    n, m = len(points), len(faces)
    lines = ["$MeshFormat", "4.1 0 8", "$EndMeshFormat", "$Nodes", "1 %d 1 %d" % (n, n),
             "2 1 0 %d" % n] + [str(i + 1) for i in range(n)] + ["%r %r %r" % p for p in points]
    lines += ["$EndNodes", "$Elements", "1 %d 1 %d" % (m, m), "2 1 2 %d" % m]
    lines += ["%d %d %d %d" % ((i + 1,) + tuple(v + 1 for v in f)) for i, f in enumerate(faces)]
    return ("\n".join(lines + ["$EndElements"]) + "\n").encode()


def msh22(points, faces):
    lines = ["$MeshFormat", "2.2 0 8", "$EndMeshFormat", "$Nodes", str(len(points))]
    lines += ["%d %r %r %r" % ((i + 1,) + p) for i, p in enumerate(points)]
    lines += ["$EndNodes", "$Elements", str(len(faces))]
    lines += ["%d 2 2 1 1 %d %d %d" % ((i + 1,) + tuple(v + 1 for v in f)) for i, f in enumerate(faces)]
    return ("\n".join(lines + ["$EndElements"]) + "\n").encode()


def vtk_legacy(points, faces):
    lines = ["# vtk DataFile Version 2.0", "seed", "ASCII", "DATASET UNSTRUCTURED_GRID",
             "POINTS %d double" % len(points)] + ["%r %r %r" % p for p in points]
    lines += ["CELLS %d %d" % (len(faces), 4 * len(faces))] + ["3 %d %d %d" % f for f in faces]
    lines += ["CELL_TYPES %d" % len(faces)] + ["5"] * len(faces)
    return ("\n".join(lines) + "\n").encode()


def vtu(points, faces):
    def array(kind, name, values, components=""):
        return ('<DataArray type="%s" Name="%s" %sformat="ascii">\n%s\n</DataArray>'
                % (kind, name, components, " ".join(values)))
    cells = [array("Int64", "connectivity", [str(v) for f in faces for v in f]),
             array("Int64", "offsets", [str(3 * (i + 1)) for i in range(len(faces))]),
             array("UInt8", "types", ["5"] * len(faces))]
    text = ['<?xml version="1.0"?>',
            '<VTKFile type="UnstructuredGrid" version="0.1" byte_order="LittleEndian">',
            "<UnstructuredGrid>", '<Piece NumberOfPoints="%d" NumberOfCells="%d">'
            % (len(points), len(faces)), "<Points>",
            array("Float64", "Points", ["%r" % c for p in points for c in p], 'NumberOfComponents="3" '),
            "</Points>", "<Cells>"] + cells + ["</Cells>", "</Piece>", "</UnstructuredGrid>",
                                               "</VTKFile>"]
    return ("\n".join(text) + "\n").encode()


def abaqus(points, faces):
    """Triangle elements in two sets (markers 2 and 5), as Gmsh's -2 .inp."""
    text = b"*HEADING\n*NODE\n" + b"".join(b"%d, %r, %r, %r\n" % ((i + 1,) + tuple(p))
                                           for i, p in enumerate(points))
    half = len(faces) // 2
    for first, part, elements in ((0, b"S3, ELSET=Surface2", faces[:half]),
                                  (half, b"CPS3, ELSET=Surface5", faces[half:])):
        text += b"*ELEMENT, TYPE=" + part + b"\n"
        text += b"".join(b"%d, %d, %d, %d\n" % ((first + i + 1,) + tuple(v + 1 for v in f))
                         for i, f in enumerate(elements))
    return text


MESH_WRITERS = {"mesh": medit, "msh": msh41, "vtu": vtu, "vtk": vtk_legacy, "inp": abaqus}


def tetgen_plc(points, faces, poly, tail=b"0\n"):
    """TetGen's .poly or .smesh with its nodes (numbered from 1 in .poly, 0
    in .smesh) and a facet marker per face, then `tail` (holes, regions)."""
    first = 1 if poly else 0
    text = b"%d 3 0 0\n" % len(points) + b"".join(
        b"%d %r %r %r\n" % ((i + first,) + tuple(p)) for i, p in enumerate(points))
    text += b"%d 1\n" % len(faces)
    for i, f in enumerate(faces):
        corners = b" ".join(b"%d" % (v + first) for v in f)
        n = len(f)
        text += (b"1 0 %d\n%d %s\n" % (1 + i // 2, n, corners)) if poly else (b"%d %s %d\n" % (n, corners, 1 + i // 2))
    return text + tail


def write(fmt, name, data, folder=None):
    (SEEDS / (folder or fmt)).mkdir(parents=True, exist_ok=True)
    (SEEDS / (folder or fmt) / (name + "." + fmt)).write_bytes(data)


def main():
    bad = invalid_surfaces()
    write("off", "cube", off(CUBE_POINTS, CUBE_FACES))
    write("off", "tet_coff", b"COFF\n4 4 6\n" + b"".join(b"%r %r %r 255 0 0 255\n" % p for p in TET_POINTS)
          + b"".join(b"3 %d %d %d\n" % f for f in TET_FACES))
    write("off", "quads_cube", b"OFF 8 6 0\n" + b"".join(b"%d %d %d\n" % p for p in CUBE_POINTS)
          + b"4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n")
    write("off", "truncated_tet", off(TET_POINTS, TET_FACES)[:-9])
    write("obj", "cube", obj(CUBE_POINTS, CUBE_FACES))
    write("obj", "cube_slashes", obj(CUBE_POINTS, CUBE_FACES, "slashes"))
    write("obj", "tet_relative", obj(TET_POINTS, TET_FACES, "relative"))
    # Polygons, for --triangulate: the cube's six quads; an L-shaped prism (concave hexagons).
    quads = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)]
    write("obj", "quads_cube", obj(CUBE_POINTS, quads))
    l_shape = [(0, 0), (2, 0), (2, 1), (1, 1), (1, 2), (0, 2)]
    prism = [(x, y, z) for z in (0, 1) for (x, y) in l_shape]
    sides = [(i, (i + 1) % 6, 6 + (i + 1) % 6, 6 + i) for i in range(6)]
    write("obj", "l_prism", obj(prism, [tuple(reversed(range(6))), tuple(range(6, 12))] + sides))
    write("stl", "cube_ascii", stl_ascii(CUBE_POINTS, CUBE_FACES))
    write("stl", "tet_binary", stl_binary(TET_POINTS, TET_FACES))
    write("stl", "cube_binary_solid_header", stl_binary(CUBE_POINTS, CUBE_FACES, b"solid seed"))
    write("ply", "cube_ascii", ply(CUBE_POINTS, CUBE_FACES))
    write("ply", "tet_ascii_extra", ply(TET_POINTS, TET_FACES, extra=True))
    write("ply", "tet_le", ply(TET_POINTS, TET_FACES, "binary_little_endian"))
    write("ply", "tet_be_extra", ply(TET_POINTS, TET_FACES, "binary_big_endian", extra=True))
    for name, (points, faces) in bad.items():
        write("off", name, off(points, faces))
    for name in ("inward_cube", "fin_tet", "intersecting_cubes"):
        points, faces = bad[name]
        write("obj", name, obj(points, faces))
        write("ply", name, ply(points, faces, "binary_little_endian"))
    for name in ("open_cube", "flat_tet", "flipped_face_tet", "inward_cube", "intersecting_cubes"):
        points, faces = bad[name]
        ascii = name in ("open_cube", "intersecting_cubes")
        write("stl", name, stl_ascii(points, faces) if ascii else stl_binary(points, faces))
    for fmt, writer in MESH_WRITERS.items():
        folder = "surface_" + fmt
        write(fmt, "cube", writer(CUBE_POINTS, CUBE_FACES), folder)
        for name in ("inward_cube", "open_cube", "intersecting_cubes"):
            write(fmt, name, writer(*bad[name]), folder)
    write("msh", "tet_22", msh22(TET_POINTS, TET_FACES), "surface_msh")
    write("poly", "cube_hole_outside", tetgen_plc(CUBE_POINTS, CUBE_FACES, True, b"1\n1 2 2 2\n0\n"))
    write("poly", "cube_hole_inside", tetgen_plc(CUBE_POINTS, CUBE_FACES, True, b"1\n1 0.5 0.5 0.5\n"))
    write("poly", "cube_regions", tetgen_plc(CUBE_POINTS, CUBE_FACES, True,
                                             b"0\n2\n1 0.5 0.5 0.5 7 0.1\n2 0.25 0.5 0.5 7.0\n"))
    write("poly", "cube_region_outside", tetgen_plc(CUBE_POINTS, CUBE_FACES, True, b"0\n1\n1 2 2 2 -3\n"))
    write("poly", "tet", tetgen_plc(TET_POINTS, TET_FACES, True))
    write("poly", "quads_cube", tetgen_plc(CUBE_POINTS, quads, True))
    write("smesh", "cube", tetgen_plc(CUBE_POINTS, CUBE_FACES, False, b"0\n0\n"))
    write("smesh", "tet_region", tetgen_plc(TET_POINTS, TET_FACES, False, b"0\n1\n1 0.1 0.1 0.1 1 0.5\n"))
    for name in ("inward_cube", "open_cube"):
        write("smesh", name, tetgen_plc(*bad[name], False))


if __name__ == "__main__":
    main()
