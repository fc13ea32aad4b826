"""Bad input to bodyfit.generate raises with the message `bodyfit generate` prints after "error: "."""
import math
import re

import pytest

import bodyfit
from conftest import run_cli

# (keyword arguments of generate(), the same input on the command line), mesh = the sphere.
BAD_VALUES = [
    (dict(dx=0), ["--dx", "0"]),
    (dict(dx=-8), ["--dx", "-8"]),
    (dict(dx=-8.5), ["--dx", "-8.5"]),
    (dict(dx=math.nan), ["--dx", "nan"]),
    (dict(dx=math.inf), ["--dx", "inf"]),
    (dict(dx=8, scale=0), ["--dx", "8", "--scale", "0"]),
    (dict(dx=8, steps=-1), ["--dx", "8", "--steps", "-1"]),
    (dict(dx=8, steps=1.5), ["--dx", "8", "--steps", "1.5"]),
    (dict(dx=8, steps=10, tolerance=0.01), ["--dx", "8", "--steps", "10", "--tolerance", "0.01"]),
    (dict(dx=8, tolerance=-1), ["--dx", "8", "--tolerance", "-1"]),
    (dict(dx=8, translate=(1, 2)), ["--dx", "8", "--translate", "1,2"]),
    (dict(dx=8, threads=-2), ["--dx", "8", "--threads", "-2"]),
    (dict(dx=8, refinement=9), ["--dx", "8", "--refinement", "9"]),
    (dict(dx=8, perturbation=5), ["--dx", "8", "--perturbation", "5"]),
    (dict(dx=8, seed=-1), ["--dx", "8", "--seed", "-1"]),
]


def cli_message(program, args):
    status, err = run_cli(program, "generate", *args, "--quiet")
    assert status == 2, err
    found = re.search(r"^bodyfit: error: (.*)$", err, re.MULTILINE)
    assert found, err
    return found.group(1)


@pytest.mark.parametrize("kwargs, args", BAD_VALUES, ids=[" ".join(a) for _, a in BAD_VALUES])
def test_bad_values_raise_the_commands_message(cli, sphere, kwargs, args):
    kwargs = dict(kwargs)
    dx = kwargs.pop("dx")
    with pytest.raises(bodyfit.InputError) as error:
        bodyfit.generate(sphere, dx, **kwargs)
    assert isinstance(error.value, ValueError)
    assert str(error.value) == cli_message(cli, [sphere] + args)


def test_bad_meshes_raise_the_commands_message(cli, sphere, tmp_path):
    garbage = tmp_path / "garbage.stl"
    garbage.write_bytes(bytes(range(256)) * 12)
    empty = tmp_path / "empty.stl"
    empty.write_bytes(b"")
    text = tmp_path / "mesh.txt"
    text.write_text("not a mesh")
    truncated = tmp_path / "truncated.stl"
    with open(sphere, "rb") as f:
        truncated.write_bytes(f.read(100000))
    for mesh in [tmp_path / "no_such_mesh.stl", garbage, empty, text, truncated, tmp_path]:
        with pytest.raises(ValueError) as error:
            bodyfit.generate(mesh, 8)
        assert str(error.value) == cli_message(cli, [str(mesh), "--dx", "8"]), mesh
    with pytest.raises(ValueError, match="MESH must name a file, got an empty string"):
        bodyfit.generate("", 8)


def test_values_of_the_wrong_type_raise_type_errors(sphere):
    with pytest.raises(TypeError, match="dx must be a number, got str"):
        bodyfit.generate(sphere, "eight")
    with pytest.raises(TypeError, match="translate must be a sequence of three numbers"):
        bodyfit.generate(sphere, 8, translate="1,2,3")
    with pytest.raises(TypeError):
        bodyfit.generate(sphere, 8, 200)  # the options are keyword-only
