"""A thick spherical shell (radii 1 and INNER) meshed by Gmsh at size SIZE,
made second-order on its curved geometry (no high-order optimisation, so
coarse sizes leave folded elements), written to OUT.msh and, beside it, as
.inp and .vtk. Prints Gmsh's own count of tets whose Jacobian's lower bound
is not positive (the AnalyseMeshQuality plugin: Bezier bounds), as
"gmsh_folded N of M".

usage: gmsh_curved_shell.py OUT.msh SIZE INNER
"""
import sys

import gmsh


def main(out, size, inner):
    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.option.setNumber("General.NumThreads", 1)
    gmsh.option.setNumber("Mesh.RandomSeed", 1)
    gmsh.model.occ.addSphere(0, 0, 0, 1)
    gmsh.model.occ.addSphere(0, 0, 0, inner)
    gmsh.model.occ.cut([(3, 1)], [(3, 2)])
    gmsh.model.occ.synchronize()
    gmsh.option.setNumber("Mesh.MeshSizeMin", size)
    gmsh.option.setNumber("Mesh.MeshSizeMax", size)
    gmsh.model.mesh.generate(3)
    gmsh.model.mesh.setOrder(2)
    gmsh.option.setNumber("Mesh.MshFileVersion", 4.1)
    gmsh.write(out)
    stem = out[:-len(".msh")] if out.endswith(".msh") else out
    gmsh.write(stem + ".inp")  # C3D10
    gmsh.write(stem + ".vtk")  # VTK_QUADRATIC_TETRA
    gmsh.plugin.setNumber("AnalyseMeshQuality", "JacobianDeterminant", 1)
    gmsh.plugin.setNumber("AnalyseMeshQuality", "CreateView", 1)
    gmsh.plugin.setNumber("AnalyseMeshQuality", "DimensionOfElements", 3)
    gmsh.plugin.run("AnalyseMeshQuality")
    view = gmsh.view.getTags()[-1]
    _, tags, data, _, _ = gmsh.view.getModelData(view, 0)
    folded = sum(1 for d in data if d[0] <= 0)  # d[0]: min J / max J
    print("gmsh_folded %d of %d" % (folded, len(tags)))
    gmsh.finalize()


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(sys.argv[1], float(sys.argv[2]), float(sys.argv[3]))
