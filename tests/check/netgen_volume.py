# Meshes the volume bounded by an OFF surface with Netgen (Debian
# python3-netgen), the surface kept fixed as issue 4 describes: a
# netgen.meshing.Mesh with one FaceDescriptor and an Element2D per input
# triangle, then GenerateVolumeMesh. Writes ASCII VTK legacy with every digit
# (bit-exact doubles):
#   netgen_volume.py SURFACE.off OUT.vtk MAXH
import sys

from netgen.meshing import Element2D, FaceDescriptor, Mesh, MeshingParameters, MeshPoint, Pnt

src, out, maxh = sys.argv[1], sys.argv[2], float(sys.argv[3])
tok = [t for line in open(src) for t in line.split('#')[0].split()]
nv, nf = int(tok[1]), int(tok[2])
points = [tuple(float(x) for x in tok[4 + 3 * i:7 + 3 * i]) for i in range(nv)]
at = 4 + 3 * nv
triangles = []
for _ in range(nf):
    triangles.append(tuple(int(x) for x in tok[at + 1:at + 4]))
    at += 4

mesh = Mesh(dim=3)
numbers = [mesh.Add(MeshPoint(Pnt(*p))) for p in points]
# Outward triangles with the inside as domain 1 (domin, the side their
# normal points away from).
face = mesh.Add(FaceDescriptor(surfnr=1, domin=1, domout=0, bc=1))
for a, b, c in triangles:
    mesh.Add(Element2D(face, [numbers[a], numbers[b], numbers[c]]))
mesh.GenerateVolumeMesh(MeshingParameters(maxh=maxh))

coordinates = [p.p for p in mesh.Points()]
tets = [[v.nr - 1 for v in e.vertices] for e in mesh.Elements3D()]
if not tets:
    sys.exit("netgen made no tets")
with open(out, "w") as f:
    f.write("# vtk DataFile Version 3.0\nnetgen\nASCII\nDATASET UNSTRUCTURED_GRID\n")
    f.write("POINTS %d double\n" % len(coordinates))
    f.writelines("%r %r %r\n" % tuple(p) for p in coordinates)
    f.write("CELLS %d %d\n" % (len(tets), 5 * len(tets)))
    f.writelines("4 %d %d %d %d\n" % tuple(t) for t in tets)
    f.write("CELL_TYPES %d\n" % len(tets) + "10\n" * len(tets))
