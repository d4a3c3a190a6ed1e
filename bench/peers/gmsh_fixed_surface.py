#!/usr/bin/python3
"""Volume mesh of a closed OFF surface by Gmsh (Debian python3-gmsh), the
surface kept fixed.

The triangles are given to Gmsh as the mesh of one discrete surface (nodes
and elements through the API, so no coordinate goes through text), then a
surface loop and a volume are meshed with Mesh.Algorithm3D = ALGORITHM
(1 Delaunay, 4 Frontal, 10 HXT) and a uniform size SIZE (Mesh.MeshSizeMin =
Mesh.MeshSizeMax). One thread, like tetfront. The nodes and tets are read
back through the API and written as Medit .mesh with exact doubles (Gmsh's
ASCII .msh prints 16 digits, which moves vertices by an ulp).
Prints "seconds S" (generate(3) only) and "tets N" on stdout. Exits 3 with
"unavailable: ..." on stderr when this Gmsh build lacks the algorithm.

usage: /usr/bin/python3 gmsh_fixed_surface.py SURFACE.off SIZE ALGORITHM OUT.mesh
"""
import sys
import time

import gmsh

from off_medit import read_off, write_medit


def build_model(points, faces):
    gmsh.model.add("fixed_surface")
    surface = gmsh.model.addDiscreteEntity(2)
    gmsh.model.mesh.addNodes(2, surface, list(range(1, len(points) + 1)),
                             [x for p in points for x in p])
    gmsh.model.mesh.addElementsByType(surface, 2, [], [i + 1 for f in faces for i in f])
    loop = gmsh.model.geo.addSurfaceLoop([surface])
    gmsh.model.geo.addVolume([loop])
    gmsh.model.geo.synchronize()


def mesh_points_and_tets():
    tags, coords, _ = gmsh.model.mesh.getNodes()
    index = {int(tag): i for i, tag in enumerate(tags)}
    points = [tuple(float(x) for x in coords[3 * i:3 * i + 3]) for i in range(len(tags))]
    _, nodes = gmsh.model.mesh.getElementsByType(4)
    tets = [tuple(index[int(n)] for n in nodes[4 * t:4 * t + 4]) for t in range(len(nodes) // 4)]
    return points, tets


def main():
    surface, size, algorithm, out = sys.argv[1], float(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
    points, faces = read_off(surface)
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.option.setNumber("General.NumThreads", 1)
    build_model(points, faces)
    gmsh.option.setNumber("Mesh.Algorithm3D", algorithm)
    gmsh.option.setNumber("Mesh.MeshSizeMin", size)
    gmsh.option.setNumber("Mesh.MeshSizeMax", size)
    start = time.perf_counter()
    try:
        gmsh.model.mesh.generate(3)
    except Exception as error:  # the gmsh module raises plain Exception
        message = str(error)
        # Debian's Gmsh is built without Netgen, which its Frontal 3D needs.
        if "requires" in message:
            print(f"unavailable: {message}", file=sys.stderr)
            sys.exit(3)
        raise SystemExit(f"gmsh: {message}")
    seconds = time.perf_counter() - start
    points, tets = mesh_points_and_tets()
    gmsh.finalize()
    write_medit(out, points, tets)
    print(f"seconds {seconds:.6f}")
    print(f"tets {len(tets)}")


if __name__ == "__main__":
    main()
