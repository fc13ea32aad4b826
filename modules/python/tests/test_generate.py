"""bodyfit.generate on the sphere of radius 40 at dx = 8, against the geometry and the command."""
import math
import os
import signal
import threading
import time

import numpy as np
import pytest

import bodyfit
from conftest import DX, SPHERE_RADIUS


def lattice_centres_in_sphere(radius, dx, centre=(0.0, 0.0, 0.0)):
    """Cell centres the lattice generator puts inside a sphere: the domain is the sphere's box
    grown by 4 dx, and the centres sit at its lower corner + (i + 1/2) dx."""
    cells = int(round(2.0 * (radius + 4.0 * dx) / dx))
    axes = [c - radius - 4.0 * dx + (np.arange(cells) + 0.5) * dx for c in centre]
    points = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
    return points[np.linalg.norm(points - np.asarray(centre), axis=1) < radius]


def test_arrays_have_the_documented_shapes(default_run):
    n = len(default_run["volumes"])
    assert default_run["positions"].shape == (n, 3)
    assert default_run["normals"].shape == (n, 3)
    assert default_run["signed_distance"].shape == (n,)
    for name in ("positions", "volumes", "normals", "signed_distance"):
        assert default_run[name].dtype == np.float64
    assert default_run["dx"] == DX
    assert default_run["steps_run"] == 200 and not default_run["converged"]
    assert default_run["refinement"] == 1  # the sphere is 10 dx thick: no part below 3 dx


def test_particle_count_is_the_lattice_count(default_run):
    # The lattice puts one particle at every cell centre inside the mesh. The mesh's facets lie
    # within 0.002 of the sphere (edges of about 0.75 at radius 40), and the centres (odd
    # multiples of dx/2 = 4) have r^2 = 16 (a^2 + b^2 + c^2) with a, b, c odd, so r^2/16 = 3 mod 8
    # is never 100: the nearest centres are at r = 39.80 and 41.38, far from the faceting. The
    # count is therefore exactly that of the centres in the true sphere.
    start = default_run["diagnostics"]["start"]["particles"]
    assert start == len(lattice_centres_in_sphere(SPHERE_RADIUS, DX))
    # Volume counting: each counted cell lies in the sphere grown by half a cell diagonal and
    # covers the sphere shrunk by it, so volume/dx^3 of the two bounds the count.
    half_diagonal = 0.5 * math.sqrt(3.0) * DX
    low = 4.0 / 3.0 * math.pi * (SPHERE_RADIUS - half_diagonal) ** 3 / DX ** 3
    high = 4.0 / 3.0 * math.pi * (SPHERE_RADIUS + half_diagonal) ** 3 / DX ** 3
    assert low <= start <= high
    # Against the enclosed volume / dx^3 the command prints as "expected": within the particles
    # of one lattice layer under the surface (area / dx^2 = 4 pi R^2 / dx^2 = 79).
    assert abs(start - default_run["expected_particles"]) < 4.0 * math.pi * SPHERE_RADIUS ** 2 / DX ** 2
    # Relaxation removes one particle of each pair closer than 0.3 dx. The perturbation moves each
    # coordinate by at most 0.25 dx, so lattice neighbours start at least 0.5 dx apart, and the
    # repulsion only pushes close pairs apart: none is removed.
    assert default_run["diagnostics"]["start"]["spacing_min"] >= 0.5
    n = len(default_run["volumes"])
    assert default_run["diagnostics"]["end"]["particles"] == n == start


def test_particles_stay_inside_the_sphere(default_run):
    r = np.linalg.norm(default_run["positions"], axis=1)
    phi = default_run["signed_distance"]
    assert default_run["particles_outside_mesh"] == 0
    assert default_run["diagnostics"]["end"]["particles_outside_level_set"] == 0
    # The mesh is a convex polyhedron inscribed in the sphere, so its signed distance is convex and
    # at least r - R inside, and multilinear interpolation of a convex function overestimates it:
    # r <= R + phi (to the float rounding of the stored phi). Above, at most the interpolation
    # error of r - R over a cell: 1/2 (3 dx^2 / 4) max |Hessian| = 3 dx^2 / (8 r_min), r_min = the
    # nearest the cell's corners come to the centre, r - sqrt(3) dx.
    excess = phi - (r - SPHERE_RADIUS)
    assert excess.min() > -1e-5
    surface = phi >= -DX
    assert np.all(excess[surface] < 3.0 * DX ** 2 / (8.0 * (r[surface] - math.sqrt(3.0) * DX)))
    # Surface bounding holds the surface layer at phi = -dx/2: a particle the last step pushed past
    # it is returned at once, or by at most 0.05 dx (its longest inward step) where phi < 0. With
    # r <= R + phi every particle is within R - dx/2 + 0.05 dx of the centre.
    assert phi.max() <= -DX / 2.0 + 0.05 * DX
    assert r.max() <= SPHERE_RADIUS - DX / 2.0 + 0.05 * DX


def test_volumes_are_the_lattice_cell(default_run):
    assert np.all(default_run["volumes"] == DX ** 3)


def test_normals_are_unit_and_radial_at_the_surface(default_run):
    phi = default_run["signed_distance"]
    surface = phi >= -DX
    assert np.count_nonzero(surface) == default_run["diagnostics"]["end"]["surface_particles"]
    normals = default_run["normals"][surface]
    assert np.allclose(np.linalg.norm(normals, axis=1), 1.0, rtol=0, atol=1e-12)
    # A normal leans from the radial direction by the facets' tilt (edges of 0.75 at radius 40:
    # 0.02 rad) plus the multilinear blend of the radial field x/|x| over a cell, whose second
    # derivative is at most (2/sqrt(3)) / r^2: 1/2 (3 dx^2 / 4) (2/sqrt(3)) / r_min^2, r_min = r - sqrt(3) dx.
    positions = default_run["positions"][surface]
    r = np.linalg.norm(positions, axis=1)
    angle = np.arccos(np.clip(np.einsum("ij,ij->i", normals, positions / r[:, None]), -1.0, 1.0))
    assert np.all(angle < 0.02 + 0.75 * DX ** 2 / math.sqrt(3.0) / (r - math.sqrt(3.0) * DX) ** 2)


def test_relaxation_brings_the_surface_layer_to_half_a_spacing(default_run):
    start, end = default_run["diagnostics"]["start"], default_run["diagnostics"]["end"]
    assert end["D_avg"] < start["D_avg"]
    assert end["residual_interior"] < start["residual_interior"]
    assert [row["step"] for row in default_run["history"]] == [0] + list(range(20, 201, 20))
    assert default_run["history"][0] == start and default_run["history"][-1] == end


def test_same_arguments_give_the_commands_particles(default_run, cli_run):
    """The command and the module run one pipeline: the files hold the same doubles."""
    folder, summary = cli_run
    reload = bodyfit.read(folder / "particles.reload")
    assert np.array_equal(reload["positions"], default_run["positions"])
    assert np.array_equal(reload["volumes"], default_run["volumes"])
    csv = bodyfit.read(folder / "particles.csv")
    assert np.array_equal(np.column_stack([csv["x"], csv["y"], csv["z"]]), default_run["positions"])
    assert np.array_equal(np.column_stack([csv["Normal_x"], csv["Normal_y"], csv["Normal_z"]]),
                          default_run["normals"])
    assert np.array_equal(csv["Phi"], default_run["signed_distance"])
    assert summary["diagnostics"] == default_run["diagnostics"]
    for key in ("steps_run", "converged", "particles_outside_mesh"):
        assert summary[key] == default_run[key]
    assert summary["options"]["refinement"] == default_run["refinement"]
    assert summary["expected_particles"] == default_run["expected_particles"]


def test_options_reach_the_pipeline(sphere):
    # No perturbation and no step: the particles are the lattice centres in the sphere of radius 20
    # about (100, 0, 0), which fall on a grid with a node at the centre (the box's lower corner is
    # 4 + 1/2 cells below a node), the nearest to the surface at r = 8 sqrt(6) = 19.6.
    moved = bodyfit.generate(sphere, DX, steps=0, scale=0.5, translate=(100, 0, 0), seed=3, perturbation=0.0,
                             threads=1)
    assert moved["steps_run"] == 0 and moved["threads_used"] == 1
    assert moved["mesh"]["bounding_box"]["lower"] == pytest.approx([80.0, -20.0, -20.0], abs=1e-9)
    expected = lattice_centres_in_sphere(20.0, DX, centre=(100.0, 0.0, 0.0))
    key = lambda p: np.lexsort(p.T)
    positions = moved["positions"]
    assert positions.shape == expected.shape
    assert np.allclose(positions[key(positions)], expected[key(expected)], rtol=0, atol=1e-9)

    converged = bodyfit.generate(sphere, DX, tolerance=0.05)
    assert converged["converged"] and 0 < converged["steps_run"] < 2000
    assert converged["history"][-1]["step"] == converged["steps_run"]


def test_progress_is_called_at_the_measured_steps(sphere):
    calls = []
    bodyfit.generate(sphere, DX, steps=20, progress=lambda *args: calls.append(args))
    assert [c[:2] for c in calls] == [(step, 20) for step in range(2, 21, 2)]
    assert all(isinstance(c[2], float) and isinstance(c[3], float) for c in calls)


def test_an_exception_in_progress_ends_the_run(sphere):
    def stop(step, limit, d_avg, residual):
        raise KeyError("stop at %d" % step)

    with pytest.raises(KeyError, match="stop at 2"):
        bodyfit.generate(sphere, DX, steps=20, progress=stop)
    with pytest.raises(TypeError, match="progress must be None or a callable"):
        bodyfit.generate(sphere, DX, progress=5)


def test_ctrl_c_ends_a_long_run(sphere):
    """The computation runs without the GIL and looks for Python's signals between steps."""
    first_measurement = threading.Event()
    calls = []

    def progress(*args):
        calls.append(args)
        first_measurement.set()

    def interrupt():
        first_measurement.wait(60)
        time.sleep(0.2)  # the callback has returned: the run is back in C++ without the GIL
        os.kill(os.getpid(), signal.SIGINT)

    helper = threading.Thread(target=interrupt)
    helper.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            bodyfit.generate(sphere, DX, steps=20000, progress=progress)
    finally:
        first_measurement.set()
        helper.join()
    assert len(calls) == 1  # ended between the first and the second measurement (at 10 %, 20 %)
