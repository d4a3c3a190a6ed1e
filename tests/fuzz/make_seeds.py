#!/usr/bin/python3
"""Makes the binary seeds of tests/fuzz/seeds (also read by
tests/io/read_tet_formats_test.cpp): a Gmsh mesh of the unit cube (83 tets)
as .msh 2.2 and 4.1, binary and ASCII (the twins), and the same mesh as
.vtu with base64 inline data (meshio, uncompressed), appended raw data and
appended base64 data (written here, UInt64 headers, as VTK does). Also
Gmsh surface meshes of the cube with physical groups (tests/io/
read_surface_test.cpp reads their markers): seeds/surface_msh/box_*.msh.
And the second-order (10-node) form of the cube's mesh (gmsh -order 2):
seeds/gmsh/tiny*_p2*.msh, seeds/vtk/tiny_p2.vtk, seeds/vtu/tiny_p2.vtu and
seeds/tetgen/tiny_p2_with_face (TetGen's -o2 layout). And the linear cube as
VTK 5.1 legacy (OFFSETS and CONNECTIVITY), ASCII and binary: seeds/vtk/tiny_v51_*.vtk.
And Gmsh's Abaqus .inp of the cube, linear and second-order: seeds/inp/tiny*.inp.

  /usr/bin/python3 tests/fuzz/make_seeds.py
"""
import base64
import zlib
from pathlib import Path

import gmsh
import meshio
import numpy as np

SEEDS = Path(__file__).resolve().parent / "seeds"


def gmsh_seeds():
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.model.occ.addBox(0, 0, 0, 1, 1, 1)
    gmsh.model.occ.synchronize()
    for option in ("MeshSizeFromPoints", "MeshSizeFromCurvature", "MeshSizeExtendFromBoundary"):
        gmsh.option.setNumber("Mesh." + option, 0)
    gmsh.option.setNumber("Mesh.MeshSizeMin", 0.7)
    gmsh.option.setNumber("Mesh.MeshSizeMax", 0.7)
    gmsh.model.mesh.generate(3)
    for version, tag in ((2.2, "tiny22"), (4.1, "tiny41")):
        gmsh.option.setNumber("Mesh.MshFileVersion", version)
        for binary, name in ((1, tag + "_binary.msh"), (0, tag + "_binary_twin.msh")):
            gmsh.option.setNumber("Mesh.Binary", binary)
            gmsh.write(str(SEEDS / "gmsh" / name))
    gmsh.finalize()


def marked_surface_seeds():
    """The cube's surface, its faces 1-2 in physical group 7 and 3-6 in 9, as
    .msh 2.2 and 4.1, ASCII and binary; and 4.1 binary without the groups
    (the markers are then the entity tags 1-6)."""
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.model.occ.addBox(0, 0, 0, 1, 1, 1)
    gmsh.model.occ.synchronize()
    gmsh.option.setNumber("Mesh.MeshSizeMin", 0.7)
    gmsh.option.setNumber("Mesh.MeshSizeMax", 0.7)
    gmsh.model.mesh.generate(2)
    gmsh.model.addPhysicalGroup(2, [1, 2], 7)
    gmsh.model.addPhysicalGroup(2, [3, 4, 5, 6], 9)
    for version, tag in ((2.2, "22"), (4.1, "41")):
        gmsh.option.setNumber("Mesh.MshFileVersion", version)
        for binary, suffix in ((0, ""), (1, "_binary")):
            gmsh.option.setNumber("Mesh.Binary", binary)
            gmsh.write(str(SEEDS / "surface_msh" / ("box_physicals_%s%s.msh" % (tag, suffix))))
    gmsh.model.removePhysicalGroups()
    gmsh.option.setNumber("Mesh.Binary", 1)
    gmsh.write(str(SEEDS / "surface_msh" / "box_entities_41_binary.msh"))
    gmsh.finalize()


def zlib_array(raw, word, block_size, level):
    """VTK's vtkZLibDataCompressor layout of `raw`: the header [blocks,
    block size, last block's size, compressed sizes] in `word` ("<u4" or
    "<u8"), and the blocks, each a zlib stream."""
    pieces = [raw[i:i + block_size] for i in range(0, len(raw), block_size)] or [b""]
    streams = [zlib.compress(p, level) for p in pieces]
    last = len(pieces[-1]) if len(pieces[-1]) != block_size else 0
    header = np.array([len(pieces), block_size, last] + [len(z) for z in streams], dtype=word)
    return header.tobytes(), b"".join(streams)


def tet_vtu(points, tets, layout, word, encode, compressor=""):
    """A .vtu of tets: layout "inline" (base64 in each DataArray) or
    "raw"/"base64" (<AppendedData>). encode(raw, level) gives an array's
    header and data, base64-encoded apart (as VTK does) unless raw; headers
    of `word` ("<u4" or "<u8"). The connectivity has zlib level 0 (stored),
    the rest 9, so that a compressed file has stored, fixed and dynamic
    blocks."""
    arrays = [("Points", "Float64", points.astype("<f8"), 3, 9),
              ("connectivity", "Int64", tets.astype("<i8").ravel(), 1, 0),
              ("offsets", "Int64", np.arange(4, 4 * len(tets) + 1, 4, dtype="<i8"), 1, 9),
              ("types", "UInt8", np.full(len(tets), 10, dtype="u1"), 1, 9)]
    tags, blocks, offset = [], [], 0
    for name, vtk_type, data, components, level in arrays:
        header, body = encode(data.tobytes(), level)
        block = header + body if layout == "raw" else base64.b64encode(header) + base64.b64encode(body)
        if layout == "inline":
            tags.append('<DataArray type="%s" Name="%s" NumberOfComponents="%d" format="binary">%s</DataArray>'
                        % (vtk_type, name, components, block.decode()))
        else:
            tags.append('<DataArray type="%s" Name="%s" NumberOfComponents="%d" format="appended" offset="%d"/>'
                        % (vtk_type, name, components, offset))
            blocks.append(block)
            offset += len(block)
    text = ('<?xml version="1.0"?>\n<VTKFile type="UnstructuredGrid" version="1.0" '
            'byte_order="LittleEndian" header_type="%s"%s>\n'
            '<UnstructuredGrid>\n<Piece NumberOfPoints="%d" NumberOfCells="%d">\n<Points>\n%s\n'
            '</Points>\n<Cells>\n%s\n</Cells>\n</Piece>\n</UnstructuredGrid>\n'
            % ("UInt64" if word == "<u8" else "UInt32",
               ' compressor="%s"' % compressor if compressor else "",
               len(points), len(tets), tags[0], "\n".join(tags[1:])))
    if layout == "inline":
        return (text + "</VTKFile>\n").encode()
    return (text + '<AppendedData encoding="%s">\n_' % layout).encode() + b"".join(blocks) + \
        b"\n</AppendedData>\n</VTKFile>\n"


def appended_vtu(points, tets, encoding):
    """Every array in <AppendedData>, each a UInt64 byte count then the data."""
    return tet_vtu(points, tets, encoding, "<u8",
                   lambda raw, level: (np.array([len(raw)], dtype="<u8").tobytes(), raw))


def zlib_vtu(points, tets, layout, word, block_size):
    """A compressed .vtu (vtkZLibDataCompressor), in blocks of block_size."""
    return tet_vtu(points, tets, layout, word,
                   lambda raw, level: zlib_array(raw, word, block_size, level), "vtkZLibDataCompressor")


def compressed_vtu_seeds():
    mesh = meshio.read(SEEDS / "gmsh" / "tiny41_binary.msh")
    points, tets = mesh.points, mesh.cells_dict["tetra"]
    meshio.write(SEEDS / "vtu" / "tiny_zlib_meshio.vtu", meshio.Mesh(points, [("tetra", tets)]))
    for layout, word in (("inline", "<u8"), ("raw", "<u8"), ("base64", "<u4")):
        (SEEDS / "vtu" / ("tiny_zlib_%s.vtu" % layout)).write_bytes(zlib_vtu(points, tets, layout, word, 500))


def vtu_seeds():
    mesh = meshio.read(SEEDS / "gmsh" / "tiny41_binary.msh")
    points, tets = mesh.points, mesh.cells_dict["tetra"]
    tet_mesh = meshio.Mesh(points, [("tetra", tets)])
    meshio.write(SEEDS / "vtu" / "tiny_base64.vtu", tet_mesh, binary=True, compression=None)
    meshio.write(SEEDS / "vtu" / "tiny_base64_twin.vtu", tet_mesh, binary=False)
    for encoding in ("raw", "base64"):
        (SEEDS / "vtu" / ("tiny_appended_%s.vtu" % encoding)).write_bytes(appended_vtu(points, tets, encoding))


# TetGen -o2's edge order after the corners (0-based corner pairs).
TETGEN_TET_EDGES = [(2, 3), (0, 3), (0, 1), (1, 2), (1, 3), (0, 2)]


def tetgen_p2_text(points, tets, triangles):
    """node, ele and face texts joined by NUL bytes (the fuzz_tetgen input)."""
    node = "%d 3 0 0\n" % len(points) + "".join(
        "%d %r %r %r\n" % (i + 1, *map(float, p)) for i, p in enumerate(points))
    mid = {}
    for t in tets:  # meshio's (VTK's) order: corners, then edges 01, 12, 02, 03, 13, 23
        for k, (a, b) in enumerate([(0, 1), (1, 2), (0, 2), (0, 3), (1, 3), (2, 3)]):
            mid[frozenset((t[a], t[b]))] = t[4 + k]
    ele = "%d 10 0\n" % len(tets) + "".join(
        "%d %s\n" % (i + 1, " ".join(str(v + 1) for v in list(t[:4]) + [mid[frozenset((t[a], t[b]))] for a, b in TETGEN_TET_EDGES]))
        for i, t in enumerate(tets))
    face = "%d 1\n" % len(triangles) + "".join(
        "%d %s 1\n" % (i + 1, " ".join(str(v + 1) for v in f))  # 6 nodes: edges 01, 12, 20
        for i, f in enumerate(triangles))
    return (node + "\0" + ele + "\0" + face).encode()


def second_order_seeds():
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.open(str(SEEDS / "gmsh" / "tiny41_binary.msh"))
    gmsh.model.mesh.setOrder(2)
    for version, tag in ((2.2, "22"), (4.1, "41")):
        gmsh.option.setNumber("Mesh.MshFileVersion", version)
        for binary, suffix in ((0, ""), (1, "_binary")):
            gmsh.option.setNumber("Mesh.Binary", binary)
            gmsh.write(str(SEEDS / "gmsh" / ("tiny%s_p2%s.msh" % (tag, suffix))))
    gmsh.option.setNumber("Mesh.Binary", 0)
    gmsh.write(str(SEEDS / "vtk" / "tiny_p2.vtk"))
    gmsh.finalize()
    mesh = meshio.read(SEEDS / "gmsh" / "tiny41_p2_binary.msh")
    tets, triangles = mesh.cells_dict["tetra10"], mesh.cells_dict["triangle6"]
    meshio.write(SEEDS / "vtu" / "tiny_p2.vtu", meshio.Mesh(mesh.points, [("tetra10", tets)]),
                 binary=False)
    (SEEDS / "tetgen" / "tiny_p2_with_face").write_bytes(tetgen_p2_text(mesh.points, tets, triangles))


def curved_seeds():
    """A unit cube of 6 second-order tets (fewer than fuzz_reader's 64, so
    that it is checked) with curved edges: the diagonal's node moved past
    its quarter point (6 folded tets), and a face diagonal's bent."""
    points = [[v & 1, (v >> 1) & 1, v >> 2] for v in range(8)]
    corners = [[0, 1, 3, 7], [0, 3, 2, 7], [0, 2, 6, 7], [0, 6, 4, 7], [0, 4, 5, 7], [0, 5, 1, 7]]
    edge_node = {}

    def node(a, b):
        key = (min(a, b), max(a, b))
        if key not in edge_node:
            edge_node[key] = len(points)
            points.append([(points[a][k] + points[b][k]) / 2 for k in range(3)])
        return edge_node[key]

    vtk_edges = [(0, 1), (1, 2), (0, 2), (0, 3), (1, 3), (2, 3)]  # tetra10's order
    tets = [t + [node(t[a], t[b]) for a, b in vtk_edges] for t in corners]
    points = np.array(points, dtype=float)
    points[edge_node[(0, 7)]] = [0.9, 0.9, 0.9]  # nearer 7 than a quarter of the edge
    points[edge_node[(0, 3)]] += [0.1, -0.1, 0.05]
    mesh = meshio.Mesh(points, [("tetra10", np.array(tets))])
    meshio.write(SEEDS / "gmsh" / "cube_p2_curved.msh", mesh, file_format="gmsh22", binary=False)
    meshio.write(SEEDS / "vtu" / "cube_p2_curved.vtu", mesh, binary=False)


def vtk51_seeds():
    mesh = meshio.read(SEEDS / "gmsh" / "tiny41_binary.msh")
    cells = [("tetra", mesh.cells_dict["tetra"]), ("triangle", mesh.cells_dict["triangle"])]
    for binary, name in ((False, "ascii"), (True, "binary")):
        meshio.write(SEEDS / "vtk" / ("tiny_v51_%s.vtk" % name), meshio.Mesh(mesh.points, cells),
                     binary=binary)


def abaqus_seeds():
    (SEEDS / "inp").mkdir(exist_ok=True)
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.open(str(SEEDS / "gmsh" / "tiny41_binary.msh"))
    gmsh.write(str(SEEDS / "inp" / "tiny.inp"))
    gmsh.model.mesh.setOrder(2)
    gmsh.write(str(SEEDS / "inp" / "tiny_p2.inp"))
    gmsh.finalize()


if __name__ == "__main__":
    gmsh_seeds()
    vtu_seeds()
    marked_surface_seeds()
    second_order_seeds()
    curved_seeds()
    compressed_vtu_seeds()
    vtk51_seeds()
    abaqus_seeds()
