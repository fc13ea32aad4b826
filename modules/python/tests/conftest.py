"""Shared fixtures: the built module, the built `bodyfit` command and the sphere asset.

ctest (test python_module) puts the module on PYTHONPATH and names the command and the assets
folder in BODYFIT_CLI and BODYFIT_ASSETS."""
import json
import os
import pathlib
import subprocess

import pytest

import bodyfit

SPHERE_RADIUS = 40.0  # assets/sphere_R40.stl: a sphere of radius 40 about the origin
DX = 8.0              # 10 lattice cells across: about 520 particles, a few seconds


@pytest.fixture(scope="session")
def assets():
    folder = pathlib.Path(os.environ.get("BODYFIT_ASSETS",
                                         pathlib.Path(__file__).resolve().parents[3] / "assets"))
    assert (folder / "sphere_R40.stl").is_file(), f"no sphere_R40.stl in {folder}"
    return folder


@pytest.fixture(scope="session")
def sphere(assets):
    return str(assets / "sphere_R40.stl")


@pytest.fixture(scope="session")
def cli():
    program = os.environ.get("BODYFIT_CLI")
    if not program:
        pytest.skip("BODYFIT_CLI (the built bodyfit command) is not set; ctest sets it")
    assert os.access(program, os.X_OK), f"BODYFIT_CLI={program} is not an executable"
    return program


def run_cli(program, *args, cwd=None):
    """The command's exit status and stderr."""
    done = subprocess.run([program, *args], cwd=cwd, capture_output=True, text=True, timeout=120)
    return done.returncode, done.stderr


@pytest.fixture(scope="session")
def default_run(sphere):
    """generate() with the command's defaults (200 steps, seed 1, perturbation 0.25)."""
    return bodyfit.generate(sphere, DX)


@pytest.fixture(scope="session")
def cli_run(cli, sphere, tmp_path_factory):
    """`bodyfit generate` with the same defaults: its output folder and summary.json."""
    folder = tmp_path_factory.mktemp("cli") / "out"
    status, err = run_cli(cli, "generate", sphere, "--dx", "8", "--quiet", "--format", "csv,reload",
                          "--out", str(folder))
    assert status == 0, err
    return folder, json.loads((folder / "summary.json").read_text())
