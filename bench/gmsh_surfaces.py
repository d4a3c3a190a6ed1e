#!/usr/bin/python3
"""Surfaces that are not in the repository, made by Gmsh's OpenCASCADE kernel.

The project's own test surfaces (data/make_surfaces.py) are structured grids of
right triangles. These are unstructured, as a CAD mesher makes them: a torus
(R = 1, r = 0.4) at two sizes, a sphere, a cylinder, a plate with a hole and an
L bracket, each meshed by Gmsh at one target size and written as OFF into DIR.
Then, e.g.:

    /usr/bin/python3 bench/optimize_series.py --tetfront build/tetfront --no-cubes --surfaces DIR

Needs python3-gmsh (Debian). Deterministic for a given Gmsh version.
"""
import argparse
from pathlib import Path

import gmsh


def torus():
    gmsh.model.occ.addTorus(0, 0, 0, 1, 0.4)


def sphere():
    gmsh.model.occ.addSphere(0, 0, 0, 1)


def cylinder():
    gmsh.model.occ.addCylinder(0, 0, 0, 0, 0, 2, 0.5)


def plate_with_hole():
    plate = gmsh.model.occ.addBox(0, 0, 0, 2, 1, 0.3)
    hole = gmsh.model.occ.addCylinder(1, 0.5, -0.1, 0, 0, 0.5, 0.25)
    gmsh.model.occ.cut([(3, plate)], [(3, hole)])


def bracket():
    foot = gmsh.model.occ.addBox(0, 0, 0, 1, 1, 0.2)
    wall = gmsh.model.occ.addBox(0, 0, 0, 0.2, 1, 1)
    gmsh.model.occ.fuse([(3, foot)], [(3, wall)])


SURFACES = [  # (file name, shape, Gmsh mesh size)
    ("gmsh_torus_s018", torus, 0.18),  # as coarse as data/torus.off
    ("gmsh_torus_s010", torus, 0.10),
    ("gmsh_sphere_s010", sphere, 0.10),
    ("gmsh_cylinder_s008", cylinder, 0.08),
    ("gmsh_plate_hole_s005", plate_with_hole, 0.05),
    ("gmsh_bracket_s004", bracket, 0.04),
]


def write_off(path):
    tags, coords, _ = gmsh.model.mesh.getNodes()
    index = {int(t): i for i, t in enumerate(tags)}
    _, node_tags = gmsh.model.mesh.getElementsByType(2)  # 3-node triangles
    triangles = [[index[int(t)] for t in node_tags[i:i + 3]] for i in range(0, len(node_tags), 3)]
    with open(path, "w") as f:
        f.write(f"OFF\n{len(tags)} {len(triangles)} 0\n")
        for i in range(len(tags)):
            f.write("%.17g %.17g %.17g\n" % tuple(coords[3 * i:3 * i + 3]))
        for t in triangles:
            f.write(f"3 {t[0]} {t[1]} {t[2]}\n")
    return len(tags), len(triangles)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dir", type=Path, help="where to write the .off files")
    args = parser.parse_args()
    args.dir.mkdir(parents=True, exist_ok=True)
    for name, shape, size in SURFACES:
        gmsh.initialize()
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.model.add(name)
        shape()
        gmsh.model.occ.synchronize()
        gmsh.option.setNumber("Mesh.MeshSizeMin", size)
        gmsh.option.setNumber("Mesh.MeshSizeMax", size)
        gmsh.model.mesh.generate(2)
        vertices, triangles = write_off(args.dir / f"{name}.off")
        gmsh.finalize()
        print(f"wrote {args.dir / name}.off: {vertices} vertices, {triangles} triangles")


if __name__ == "__main__":
    main()
