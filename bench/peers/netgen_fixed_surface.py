#!/usr/bin/env python3
"""Volume mesh of a closed OFF surface by Netgen, the surface kept fixed.

Builds a netgen.meshing.Mesh with one FaceDescriptor and an Element2D per
input triangle, runs GenerateVolumeMesh(maxh=H) with Netgen's default
optimisation, and writes a Gmsh 2 file. Prints the meshing seconds (without
Python start-up and import) on stdout as "seconds S".

usage: /usr/bin/python3 netgen_fixed_surface.py SURFACE.off H OUT.msh
"""
import sys
import time

from netgen.meshing import Element2D, FaceDescriptor, Mesh, MeshingParameters, MeshPoint
from netgen.csg import Pnt


def read_off(path):
    tokens = []
    with open(path) as f:
        for line in f:
            line = line.split("#", 1)[0].split()
            tokens.extend(line)
    if tokens[0] != "OFF":
        raise SystemExit(f"{path}: not an OFF file")
    nv, nf = int(tokens[1]), int(tokens[2])
    values = tokens[4:]
    points = [tuple(map(float, values[3 * i:3 * i + 3])) for i in range(nv)]
    faces, k = [], 3 * nv
    for _ in range(nf):
        n = int(values[k])
        faces.append(tuple(int(x) for x in values[k + 1:k + 1 + n]))
        k += n + 1
    return points, faces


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
    write_medit(mesh, out)
    print(f"seconds {seconds:.3f}")
    print(f"tets {len(mesh.Elements3D())}")


def write_medit(mesh, path):
    points = [tuple(p.p) for p in mesh.Points()]
    tets = [[v.nr - 1 for v in e.vertices] for e in mesh.Elements3D()]
    with open(path, "w") as f:
        f.write("MeshVersionFormatted 2\nDimension 3\n")
        f.write(f"Vertices\n{len(points)}\n")
        for p in points:
            f.write(f"{p[0]!r} {p[1]!r} {p[2]!r} 0\n")
        f.write(f"Tetrahedra\n{len(tets)}\n")
        for a, b, c, d in tets:
            # Netgen's tets are negatively oriented: swap two vertices.
            f.write(f"{b + 1} {a + 1} {c + 1} {d + 1} 1\n")
        f.write("End\n")


if __name__ == "__main__":
    main()
