#!/usr/bin/env python3
"""Volume mesh of a closed OFF surface by Netgen, the surface kept fixed.

Builds a netgen.meshing.Mesh with one FaceDescriptor and an Element2D per
input triangle, runs GenerateVolumeMesh(maxh=H) with Netgen's default
optimisation, and writes a positively oriented Medit .mesh
(bench/peers/off_medit.py). Prints the meshing seconds (without
Python start-up and import) on stdout as "seconds S".

usage: /usr/bin/python3 netgen_fixed_surface.py SURFACE.off H OUT.mesh
"""
import sys
import time

from netgen.meshing import Element2D, FaceDescriptor, Mesh, MeshingParameters, MeshPoint
from netgen.csg import Pnt

from off_medit import read_off, write_medit


def main():
    surface, h, out = sys.argv[1], float(sys.argv[2]), sys.argv[3]
    points, faces = read_off(surface)
    start = time.perf_counter()
    mesh = Mesh(dim=3)
    ids = [mesh.Add(MeshPoint(Pnt(*p))) for p in points]
    face_index = mesh.Add(FaceDescriptor(surfnr=1, domin=1, domout=0, bc=1))
    for a, b, c in faces:
        # Netgen orients surface elements with the domain on the left: an
        # outward triangle is given in reverse.
        mesh.Add(Element2D(face_index, [ids[a], ids[b], ids[c]]))
    mesh.GenerateVolumeMesh(MeshingParameters(maxh=h))
    seconds = time.perf_counter() - start
    points, tets = points_and_tets(mesh)
    write_medit(out, points, tets)
    print(f"seconds {seconds:.6f}")
    print(f"tets {len(mesh.Elements3D())}")


def points_and_tets(mesh):
    points = [tuple(p.p) for p in mesh.Points()]
    # Netgen's tets are negatively oriented: swap two vertices.
    tets = [(b, a, c, d) for a, b, c, d in
            ([v.nr - 1 for v in e.vertices] for e in mesh.Elements3D())]
    return points, tets


if __name__ == "__main__":
    main()
