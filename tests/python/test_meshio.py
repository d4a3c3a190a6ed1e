"""Round trips through meshio (Debian python3-meshio)."""
import meshio
import numpy as np
import pytest

import tetfront
from conftest import read_off


@pytest.fixture(scope="module")
def cube_mesh(data_dir):
    return tetfront.mesh(*read_off(data_dir / "cube_h5.off"))


@pytest.mark.parametrize("extension", [".vtu", ".mesh", ".msh"])
def test_meshio_round_trip(cube_mesh, tmp_path, extension):
    points, tets, _ = cube_mesh
    path = tmp_path / f"cube{extension}"
    meshio.write(path, meshio.Mesh(points, [("tetra", tets)]))
    back = meshio.read(path)
    assert np.array_equal(back.points, points)
    assert np.array_equal(back.cells_dict["tetra"], tets)
    assert tetfront.quality(back.points, back.cells_dict["tetra"]) == tetfront.quality(points, tets)


def test_meshio_reads_the_cli_output(data_dir, cli, tmp_path, cube_mesh):
    """The CLI's .vtu (ASCII, with cell data) and .mesh read in meshio."""
    for name in ("cube.vtu", "cube.mesh"):
        run = cli("mesh", data_dir / "cube_h5.off", "-o", tmp_path / name, "--quiet")
        assert run.returncode == 0, run.stderr
        back = meshio.read(tmp_path / name)
        assert np.array_equal(back.points, cube_mesh[0])
        assert np.array_equal(back.cells_dict["tetra"], cube_mesh[1])
    sigma = meshio.read(tmp_path / "cube.vtu").cell_data["sigma_min"][0]
    assert sigma.mean() == pytest.approx(cube_mesh[2]["sigma_min"]["mean"], rel=1e-12)
