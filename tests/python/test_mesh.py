"""tetfront.mesh, mesh_file and quality on the bundled surfaces."""
import json
import subprocess
import sys
import threading
import time
from pathlib import Path

import meshio
import numpy as np
import pytest

import tetfront
from conftest import check_mesh_of, cli_json, read_off


@pytest.fixture(scope="module")
def cube(data_dir):
    return read_off(data_dir / "cube_h5.off")


@pytest.fixture(scope="module")
def cube_mesh(cube):
    return tetfront.mesh(*cube)


def test_mesh_of_numpy_arrays_fills_the_cube(cube, cube_mesh):
    points, tets, report = cube_mesh
    assert report["converged"] and report["certified"] and report["status"] == "ok"
    assert tets.dtype == np.int64
    assert report["tets"] == len(tets) and report["vertices"] == len(points)
    assert report["stage1_tets"] + report["stage2_tets"] == report["generated_tets"]
    assert report["optimization"]["after"]["tets"] == len(tets)
    check_mesh_of(*cube, points, tets)


def test_report_is_the_cli_report(data_dir, cube_mesh, cli, tmp_path):
    """Same keys as `--report`, and the same values but the timings."""
    surface = data_dir / "cube_h5.off"
    cli_run = cli("mesh", surface, "-o", tmp_path / "cube.mesh", "--quiet",
                  "--report", tmp_path / "report.json")
    assert cli_run.returncode == 0, cli_run.stderr
    cli_report = json.loads((tmp_path / "report.json").read_text())
    report = cube_mesh[2]
    assert list(report) == list(cli_report)
    del report["seconds"], cli_report["seconds"]
    assert report == cli_report


def test_mesh_file_equals_mesh_of_arrays(data_dir, cube_mesh):
    points, tets, _ = tetfront.mesh_file(str(data_dir / "cube_h5.off"))
    assert np.array_equal(points, cube_mesh[0])
    assert np.array_equal(tets, cube_mesh[1])


def test_size_and_options_reach_the_mesher(cube, cube_mesh):
    coarse_points, coarse_tets, report = tetfront.mesh(*cube, size=0.4, certify=False)
    assert report["size"] == 0.4
    assert not report["certified"]
    assert len(coarse_tets) < len(cube_mesh[1])
    check_mesh_of(*cube, coarse_points, coarse_tets)


def test_no_convergence_raises_or_returns_the_partial_mesh(cube):
    # No pass per level, no restart, no fallback: the front cannot empty.
    stuck = dict(max_passes_per_level=0, max_restarts=0, fallback_rounds=0)
    with pytest.raises(tetfront.ConvergenceError, match="convergence deficiency") as caught:
        tetfront.mesh(*cube, **stuck)
    assert caught.value.report["converged"] is False
    assert caught.value.report["front_faces_left"] == len(cube[1])
    points, tets, report = tetfront.mesh(*cube, partial=True, **stuck)
    assert report["partial"] is True and len(tets) == 0


def test_quality_is_the_cli_quality(cube_mesh, cli, tmp_path):
    points, tets, report = cube_mesh
    quality = tetfront.quality(points, tets)
    for key in ("vertices", "edges", "faces", "tets", "sigma_min", "rho", "eta", "volume"):
        assert quality[key] == report[key], key
    # The same mesh read back by the CLI from a .mesh file that meshio wrote.
    meshio.write(tmp_path / "cube.mesh", meshio.Mesh(points, [("tetra", tets)]))
    cli_quality = cli_json(cli("quality", tmp_path / "cube.mesh", "--json"))
    assert cli_quality["tets"] == quality["tets"]
    assert cli_quality["edges"] == quality["edges"]
    assert cli_quality["eta"]["mean"] == pytest.approx(quality["eta"]["mean"], rel=1e-12)


def test_meshing_releases_the_gil(data_dir):
    """A Python thread keeps running while the mesher works: its longest
    pause is a small part of the meshing time."""
    surface = read_off(data_dir / "cube_h12.off")
    ticks, done = [], threading.Event()

    def tick():
        while not done.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.001)

    ticker = threading.Thread(target=tick)
    ticker.start()
    start = time.monotonic()
    try:
        tetfront.mesh(*surface, certify=False)
    finally:
        elapsed = time.monotonic() - start
        done.set()
        ticker.join()
    stamps = [start] + [t for t in ticks if start < t < start + elapsed] + [start + elapsed]
    longest_pause = max(np.diff(stamps))
    assert elapsed > 0.5, "the run is too short to tell"
    assert longest_pause < 0.25 * elapsed, (longest_pause, elapsed)


def test_plots_are_svg_text(cube_mesh):
    points, tets, _ = cube_mesh
    histograms = tetfront.plot_quality(points, tets, title="cube")
    assert histograms.startswith("<?xml") and "σ_min" in histograms
    section = tetfront.plot_slice(points, tets, "y=0.5", measure="rho")
    assert "section y=0.5" in section and "<polygon" in section
    with pytest.raises(ValueError, match="slice plane 'w=1'"):
        tetfront.plot_slice(points, tets, "w=1")
    with pytest.raises(ValueError, match="measure needs sigma_min, rho or eta"):
        tetfront.plot_slice(points, tets, "z=0.5", measure="volume")


def test_ctrl_c_during_meshing_raises_keyboard_interrupt(data_dir):
    """SIGINT while the mesher runs stops it at once with KeyboardInterrupt,
    not a crash or a result: the mesher polls Python's signal handlers
    (Options::should_stop). The cube at size 0.01 is millions of tets, minutes
    of work, so only a prompt stop ends the child within the timeout. The
    child interpreter keeps a stray signal off this test process, and shows
    that meshing works again after the interrupt."""
    script = f"""
import os, signal, sys, threading
import tetfront
sys.path.insert(0, {str(Path(__file__).parent)!r})
from conftest import read_off
surface = read_off({str(data_dir / "cube_h5.off")!r})
threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
try:
    tetfront.mesh(*surface, size=0.01, certify=False)
except KeyboardInterrupt:
    points, tets, report = tetfront.mesh(*surface)
    print("interrupted" if report["certified"] else "not certified after the interrupt")
    sys.exit(0)
print("not interrupted")
sys.exit(1)
"""
    run = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                         timeout=120)
    assert run.returncode == 0 and run.stdout.strip() == "interrupted", run.stdout + run.stderr


def test_time_limit_raises_or_returns_the_partial_mesh(cube):
    # The limit is first checked after 256 tets; cube_h5 has about 1,200.
    with pytest.raises(tetfront.ConvergenceError, match="time limit of 1e-09 s reached") as caught:
        tetfront.mesh(*cube, time_limit=1e-9)
    assert caught.value.report["time_limit_reached"] is True
    points, tets, report = tetfront.mesh(*cube, time_limit=1e-9, partial=True)
    assert report["partial"] is True and report["converged"] is False
    with pytest.raises(ValueError, match="time_limit must be >= 0"):
        tetfront.mesh(*cube, time_limit=-1.0)


def test_threads_change_no_bit_of_the_mesh(cube):
    one = tetfront.mesh(*cube, threads=1)
    two = tetfront.mesh(*cube, threads=2)
    assert one[0].tobytes() == two[0].tobytes() and one[1].tobytes() == two[1].tobytes()
    with pytest.raises(ValueError, match="threads must be in"):
        tetfront.mesh(*cube, threads=-1)


def test_read_surface_gives_the_triangles_and_their_markers(data_dir, cube, cube_mesh):
    points, triangles, markers = tetfront.read_surface(str(data_dir / "cube_h5.off"))
    assert np.array_equal(points, cube[0]) and np.array_equal(triangles, cube[1])
    assert markers.dtype == np.int64 and markers.shape == (len(triangles),)
    assert (markers == 1).all()  # OFF has no groups
    assert np.array_equal(tetfront.mesh(points, triangles)[1], cube_mesh[1])
    # Gmsh's box: physical group 7 on the faces x = 0 and x = 1, 9 on the others.
    box = data_dir.parent / "tests" / "fuzz" / "seeds" / "surface_msh" / "box_physicals_41.msh"
    points, triangles, markers = tetfront.read_surface(str(box))
    on_x_face = np.array([(points[t, 0] == points[t[0], 0]).all() and points[t[0], 0] in (0, 1)
                          for t in triangles])
    assert np.array_equal(markers, np.where(on_x_face, 7, 9))
    with pytest.raises(tetfront.InputError):
        tetfront.read_surface(str(data_dir / "absent.off"))


def test_triangulate_splits_polygon_faces(tmp_path):
    quads = tmp_path / "quads.off"
    quads.write_text("OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
                     "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n")
    with pytest.raises(tetfront.InputError, match="--triangulate splits polygons"):
        tetfront.read_surface(str(quads))
    points, triangles, markers = tetfront.read_surface(str(quads), triangulate=True)
    assert triangles.shape == (12, 3) and len(points) == 8
    _, tets, report = tetfront.mesh_file(str(quads), triangulate=True)
    assert len(tets) > 0 and report["certified"]
    with pytest.raises(tetfront.InputError):
        tetfront.mesh_file(str(quads))


def test_optimize_improves_another_mesh_and_keeps_its_boundary(cube):
    generated = tetfront.mesh(*cube, optimize=False)
    points, tets, report = tetfront.optimize(generated[0], generated[1])
    assert report["certified"] and report["status"] == "ok"
    before, after = report["optimization"]["before"], report["optimization"]["after"]
    assert after["eta_mean"] > before["eta_mean"] and after["tets"] == len(tets)
    # tetfront's own optimisation of the same mesh, the same surface points first.
    meshed = tetfront.mesh(*cube)
    assert np.array_equal(points, meshed[0]) and np.array_equal(tets, meshed[1])
    check_mesh_of(*cube, points, tets)
    # With the boundary given, reversed (as TetGen writes it): the same.
    reversed_triangles = cube[1][:, ::-1]
    again = tetfront.optimize(generated[0], generated[1], triangles=reversed_triangles)
    assert np.array_equal(again[1], tets)
    bad = generated[1].copy()
    bad[3, [0, 1]] = bad[3, [1, 0]]
    with pytest.raises(tetfront.InputError, match="not a valid tet mesh to optimise: 1 inverted"):
        tetfront.optimize(generated[0], bad)


def test_return_regions_labels_each_solid(cube):
    """Two cubes, the first at x + 3: its tets are region 1, the other's 2."""
    points, triangles = cube
    two_points = np.vstack([points + [3.0, 0.0, 0.0], points])
    two_triangles = np.vstack([triangles, triangles + len(points)])
    assert len(tetfront.mesh(two_points, two_triangles)) == 3  # as before
    out_points, tets, regions, report = tetfront.mesh(two_points, two_triangles,
                                                      return_regions=True)
    assert report["regions"] == 2 and regions.dtype == np.int64
    assert regions.shape == (len(tets),)
    assert np.array_equal(regions, np.where(out_points[tets[:, 0], 0] >= 2.0, 1, 2))
    one = tetfront.mesh(*cube, return_regions=True)
    assert np.array_equal(one[2], np.ones(len(one[1]), dtype=np.int64))


def test_region_points_label_their_solids_as_a_poly_region_list(cube):
    points, triangles = cube
    two_points = np.vstack([points + [3.0, 0.0, 0.0], points])
    two_triangles = np.vstack([triangles, triangles + len(points)])
    out_points, tets, regions, _ = tetfront.mesh(
        two_points, two_triangles, region_points=[[0.5, 0.5, 0.5, 7]], return_regions=True)
    assert np.array_equal(regions, np.where(out_points[tets[:, 0], 0] >= 2.0, 8, 7))
    with pytest.raises(tetfront.InputError, match=r"region 0 at \(9.5, 0.5, 0.5\) lies outside"):
        tetfront.mesh(two_points, two_triangles, region_points=[[9.5, 0.5, 0.5, 7]])
    with pytest.raises(ValueError, match=r"region_points: error: label 7.5.* is not an integer"):
        tetfront.mesh(two_points, two_triangles, region_points=[[0.5, 0.5, 0.5, 7.5]])


def test_optimize_keeps_each_tets_region(cube):
    points, tets, _ = tetfront.mesh(*cube, optimize=False)
    centroid_x = points[tets].mean(axis=1)[:, 0]
    labels = np.where(centroid_x < 0.5, 4, 8)
    out_points, out_tets, out_regions, report = tetfront.optimize(
        points, tets, regions=labels, return_regions=True)
    assert report["certified"] and report["regions"] == 2
    assert set(np.unique(out_regions)) == {4, 8}
    # The faces between the labels stay: each label's volume is kept.
    def volumes(p, t, r):
        a, b, c, d = (p[t[:, k]] for k in range(4))
        v = np.einsum("ij,ij->i", b - a, np.cross(c - a, d - a)) / 6
        return {label: v[r == label].sum() for label in (4, 8)}
    before, after = volumes(points, tets, labels), volumes(out_points, out_tets, out_regions)
    for label in (4, 8):
        assert after[label] == pytest.approx(before[label], rel=1e-12)
    # One label on every tet comes back as given.
    one = tetfront.optimize(points, tets, regions=np.full(len(tets), 5), return_regions=True)
    assert np.array_equal(one[2], np.full(len(one[1]), 5))
    with pytest.raises(ValueError, match=r"regions: error: expected an integer array of shape"):
        tetfront.optimize(points, tets, regions=labels[:-1])
    with pytest.raises(ValueError, match=r"regions: error: expected an integer array"):
        tetfront.optimize(points, tets, regions=labels.astype(float))


def test_order_2_gives_ten_node_tets_in_meshio_order(cube, cube_mesh, tmp_path):
    lin_points, lin_tets, _ = cube_mesh
    points, tets, report = tetfront.mesh(*cube, element_order=2)
    assert tets.shape == (len(lin_tets), 10)
    assert np.array_equal(tets[:, :4], lin_tets)  # the same linear mesh, its corners first
    assert np.array_equal(points[:len(lin_points)], lin_points)
    assert report["edge_nodes"] == len(points) - len(lin_points) == report["edges"]
    assert report["vertices"] == len(lin_points)
    # VTK's (meshio's tetra10) order: edges 01, 12, 02, 03, 13, 23, at their midpoints.
    for k, (i, j) in enumerate([(0, 1), (1, 2), (0, 2), (0, 3), (1, 3), (2, 3)]):
        assert np.array_equal(points[tets[:, 4 + k]], 0.5 * (points[tets[:, i]] + points[tets[:, j]]))
    path = tmp_path / "p2.vtu"
    meshio.write(path, meshio.Mesh(points, [("tetra10", tets)]))
    assert np.array_equal(meshio.read(path).cells_dict["tetra10"], tets)
    with pytest.raises(ValueError, match="element_order must be 1 or 2"):
        tetfront.mesh(*cube, element_order=3)


def test_quality_of_ten_node_tets_is_their_corners(data_dir):
    """quality() takes meshio's tetra10 too: the corners' figures, and the
    edge nodes counted apart from the vertices."""
    surface = read_off(data_dir / "cube_h5.off")
    points, tets, _ = tetfront.mesh(*surface)
    p2_points, p2_tets, _ = tetfront.mesh(*surface, element_order=2)
    linear, quadratic = tetfront.quality(points, tets), tetfront.quality(p2_points, p2_tets)
    assert quadratic["tets"] == linear["tets"]
    assert quadratic["vertices"] == linear["vertices"]
    assert quadratic["edge_nodes"] == len(p2_points) - len(points) > 0
    assert quadratic["eta"] == linear["eta"]
