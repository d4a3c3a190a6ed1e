"""tetfront.check on a mesh of the bundled cube: valid as meshed, a flipped
tet named as the one inverted tet, malformed arrays raising ValueError."""
import json

import numpy as np
import pytest

import tetfront
from conftest import read_off


@pytest.fixture(scope="module")
def cube(data_dir):
    return read_off(data_dir / "cube_h5.off")


@pytest.fixture(scope="module")
def cube_mesh(cube):
    points, tets, _ = tetfront.mesh(*cube)
    return points, tets


def failing_classes(report):
    return sorted(key for key, value in report.items()
                  if isinstance(value, dict) and "count" in value and value["count"] > 0)


def test_the_mesh_of_the_cube_is_valid_against_its_surface(cube, cube_mesh):
    report = tetfront.check(*cube_mesh, surface=cube)
    assert report["valid"], failing_classes(report)
    assert failing_classes(report) == []
    assert report["figures"]["tets"] == str(len(cube_mesh[1]))
    assert report["surface_triangles_lost"]["count"] == 0


def test_a_flipped_tet_is_named(cube, cube_mesh):
    points, tets = cube_mesh
    flipped = tets.copy()
    planted = len(tets) // 2
    flipped[planted, [0, 1]] = flipped[planted, [1, 0]]
    report = tetfront.check(points, flipped, surface=cube)
    assert not report["valid"]
    assert failing_classes(report) == ["inverted_tets"]
    assert report["inverted_tets"]["count"] == 1
    assert report["inverted_tets"]["first"][0]["indices"] == [planted]


def test_the_dict_is_the_cli_json(cube_mesh, cli, tmp_path):
    """Same keys and values as `tetfront check --json` on the same mesh."""
    points, tets = cube_mesh
    path = tmp_path / "cube.vtk"
    with path.open("w") as out:
        out.write("# vtk DataFile Version 3.0\ncube\nASCII\nDATASET UNSTRUCTURED_GRID\n")
        out.write("POINTS %d double\n" % len(points))
        out.writelines("%r %r %r\n" % tuple(map(float, p)) for p in points)
        out.write("CELLS %d %d\n" % (len(tets), 5 * len(tets)))
        out.writelines("4 %d %d %d %d\n" % tuple(t) for t in tets)
        out.write("CELL_TYPES %d\n" % len(tets) + "10\n" * len(tets))
    run = cli("check", path, "--json")
    assert run.returncode == 0, run.stdout + run.stderr
    from_cli = json.loads(run.stdout)
    from_python = tetfront.check(points, tets)
    del from_cli["file"], from_python["file"]
    assert from_python == from_cli


@pytest.mark.parametrize("bad_tets, message", [
    (lambda t: t[:, :3], "shape"),
    (lambda t: t.astype(np.float64), "dtype"),
    (lambda t: np.where(t == 0, 10**6, t), "out of range"),
])
def test_malformed_tets_raise_value_error(cube_mesh, bad_tets, message):
    points, tets = cube_mesh
    with pytest.raises(ValueError, match=message):
        tetfront.check(points, bad_tets(tets))


def test_a_surface_that_is_not_a_pair_raises_value_error(cube, cube_mesh):
    with pytest.raises(ValueError, match="surface: error: expected a"):
        tetfront.check(*cube_mesh, surface=cube[0])
    with pytest.raises(ValueError, match="surface points"):
        tetfront.check(*cube_mesh, surface=(cube[0][:, :2], cube[1]))


def test_ten_node_tets_are_checked_with_their_curved_jacobians(data_dir, cli):
    """(T, 10) tets in meshio's tetra10 order: tetfront's own second-order
    cube is valid; the curved fuzz seed (the cube's diagonal node past its
    quarter point) gives the CLI's count of folded tets, 6."""
    points, tets, _ = tetfront.mesh(*read_off(data_dir / "cube_h5.off"), element_order=2)
    assert tets.shape[1] == 10
    report = tetfront.check(points, tets)
    assert report["valid"], failing_classes(report)
    assert report["figures"]["edge_nodes"] != "0"
    assert report["jacobian_not_positive"]["count"] == 0
    # Swapped edge nodes no longer sit on their edges: one tet folds or they
    # are not shared, either way not valid.
    swapped = tets.copy()
    swapped[0, [4, 9]] = swapped[0, [9, 4]]
    assert not tetfront.check(points, swapped)["valid"]

    meshio = pytest.importorskip("meshio")
    seed = data_dir.parent / "tests" / "fuzz" / "seeds" / "gmsh" / "cube_p2_curved.msh"
    curved = meshio.read(seed)
    report = tetfront.check(curved.points, curved.cells_dict["tetra10"])
    run = cli("check", seed, "--json")
    assert run.returncode == 1, run.stdout + run.stderr
    folded = json.loads(run.stdout)["jacobian_not_positive"]["count"]
    assert folded == 6
    assert report["jacobian_not_positive"]["count"] == folded
    assert report["inverted_tets"]["count"] == 0
