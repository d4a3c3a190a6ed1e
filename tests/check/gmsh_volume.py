# Meshes the volume bounded by an OFF surface with gmsh (Debian python3-gmsh),
# keeping its triangles, and writes binary VTK (bit-exact doubles; gmsh ASCII
# .msh prints 16 digits, which moves vertices):
#   gmsh_volume.py SURFACE.off OUT.vtk ALGORITHM3D THREADS [ORDER]
import sys, gmsh
src, out, algo, threads = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
order = int(sys.argv[5]) if len(sys.argv) > 5 else 1
tok = [t for line in open(src) for t in line.split('#')[0].split()]
nv, nf = int(tok[1]), int(tok[2]); p = 4
pts = [tok[p + 3 * i: p + 3 * i + 3] for i in range(nv)]; p += 3 * nv
stl = out + ".stl"
with open(stl, "w") as f:
    f.write("solid s\n")
    for _ in range(nf):
        a, b, c = (int(x) for x in tok[p + 1:p + 4]); p += 4
        f.write("facet normal 0 0 0\nouter loop\n")
        for v in (a, b, c): f.write("vertex %s %s %s\n" % tuple(pts[v]))
        f.write("endloop\nendfacet\n")
    f.write("endsolid s\n")
gmsh.initialize(); gmsh.option.setNumber("General.Terminal", 0)
gmsh.option.setNumber("General.NumThreads", threads)
gmsh.merge(stl)
loop = gmsh.model.geo.addSurfaceLoop([e[1] for e in gmsh.model.getEntities(2)])
gmsh.model.geo.addVolume([loop]); gmsh.model.geo.synchronize()
gmsh.option.setNumber("Mesh.Algorithm3D", algo)
gmsh.model.mesh.generate(3)
if order > 1: gmsh.model.mesh.setOrder(order)
gmsh.option.setNumber("Mesh.MshFileVersion", 4.1)
gmsh.option.setNumber("Mesh.Binary", 1 if out.endswith(".vtk") else 0)
gmsh.write(out); gmsh.finalize()
