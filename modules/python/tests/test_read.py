"""bodyfit.read on the command's files, and on files it must refuse."""
import numpy as np
import pytest

import bodyfit


def test_reload_file_round_trips(cli_run, default_run):
    folder, summary = cli_run
    data = bodyfit.read(str(folder / "particles.reload"))
    assert sorted(data) == ["positions", "volumes"]
    assert data["positions"].shape == (summary["diagnostics"]["end"]["particles"], 3)
    assert np.array_equal(data["positions"], default_run["positions"])
    assert np.array_equal(data["volumes"], default_run["volumes"])


def test_csv_header_names_become_keys(cli_run, default_run):
    folder, _ = cli_run
    data = bodyfit.read(folder / "particles.csv")
    header = (folder / "particles.csv").read_text().splitlines()[0].split(",")
    assert list(data) == header
    assert header[:4] == ["x", "y", "z", "volume"] and "Phi" in header and "Normal_x" in header
    assert all(column.shape == (len(default_run["volumes"]),) for column in data.values())
    assert np.array_equal(data["volume"], default_run["volumes"])
    # The same doubles numpy reads from the text (17 significant digits round-trip).
    table = np.loadtxt(folder / "particles.csv", delimiter=",", skiprows=1)
    assert np.array_equal(table[:, 0], data["x"]) and np.array_equal(table[:, -1], data[header[-1]])


def test_csv_with_quoted_names_and_crlf(tmp_path):
    path = tmp_path / "small.csv"
    path.write_bytes(b'x,"a,b","say ""hi"""\r\n1,2.5,-3e-310\r\n4,5,6\r\n')
    data = bodyfit.read(path)
    assert list(data) == ["x", "a,b", 'say "hi"']
    assert np.array_equal(data["a,b"], [2.5, 5.0]) and data['say "hi"'][0] == -3e-310


@pytest.mark.parametrize("content, message", [
    (b"", " is empty: expected a header line such as x,y,z,volume"),
    (b"x,y\n1,2\n3\n", " line 3 has 1 fields, the header 2"),
    (b"x,y\n1,2,3\n", " line 2 has 3 fields, the header 2"),
    (b"x,y\n1,two\n", " line 2, column 'y': 'two' is not a number"),
    (b"x,x\n1,2\n", ": the header names column 'x' twice"),
    (b"x,y\n1,nan\n", " line 2, column 'y': 'nan' is not a finite number"),
    (b"x,y\n-inf,2\n", " line 2, column 'x': '-inf' is not a finite number"),
])
def test_bad_csv_names_the_problem(tmp_path, content, message):
    path = tmp_path / "bad.csv"
    path.write_bytes(content)
    with pytest.raises(bodyfit.InputError) as error:
        bodyfit.read(path)
    assert str(error.value) == f"CSV file '{path}'" + message


def test_bad_reload_names_the_problem(tmp_path, cli_run):
    folder, _ = cli_run
    missing = tmp_path / "none.reload"
    with pytest.raises(ValueError, match="reload file '.*none.reload' does not exist or is not a regular file"):
        bodyfit.read(missing)
    truncated = tmp_path / "cut.reload"
    truncated.write_bytes((folder / "particles.reload").read_bytes()[:1000])
    with pytest.raises(bodyfit.InputError, match="is truncated"):
        bodyfit.read(truncated)
    other = tmp_path / "text.reload"
    other.write_text("not a reload file, but long enough to hold a header")
    with pytest.raises(bodyfit.InputError, match="is not a bodyfit reload file"):
        bodyfit.read(other)


def test_unsupported_formats_are_refused(tmp_path):
    for name, message in [("p.vtp", "has no reader for them"), ("p.ply", "has no reader for them"),
                          ("p.xyz", "unknown particle file extension '.xyz'"), ("p", "extension ''")]:
        path = tmp_path / name
        path.write_text("whatever")
        with pytest.raises(ValueError, match=message):
            bodyfit.read(path)
    with pytest.raises(TypeError):
        bodyfit.read(42)


def test_h5part_file_datasets_become_keys(cli, sphere, tmp_path):
    from conftest import run_cli
    status, err = run_cli(cli, "generate", sphere, "--dx", "8", "--steps", "5", "--quiet", "--format",
                          "h5part,reload", "--out", str(tmp_path))
    assert status == 0, err
    data = bodyfit.read(tmp_path / "particles.h5part")
    reload = bodyfit.read(tmp_path / "particles.reload")
    assert list(data)[:4] == ["x", "y", "z", "Volume"]
    assert np.array_equal(np.column_stack([data["x"], data["y"], data["z"]]), reload["positions"])
    assert np.array_equal(data["Volume"], reload["volumes"])
    broken = tmp_path / "broken.h5part"
    broken.write_bytes(b"not hdf5")
    with pytest.raises(bodyfit.InputError, match="broken.h5part"):
        bodyfit.read(broken)
    # One bit flipped in a particle's x: the dataset's checksum refuses it.
    content = (tmp_path / "particles.h5part").read_bytes()
    at = content.find(np.float64(data["x"][3]).tobytes())
    assert at >= 0
    flipped = tmp_path / "flipped.h5part"
    flipped.write_bytes(content[:at + 2] + bytes([content[at + 2] ^ 0x04]) + content[at + 3:])
    with pytest.raises(bodyfit.InputError, match="checksum"):
        bodyfit.read(flipped)


def test_a_path_with_a_nul_character_is_refused(tmp_path):
    with pytest.raises(ValueError, match="the path holds a NUL character"):
        bodyfit.read(str(tmp_path / "particles.csv") + "\0.reload")
