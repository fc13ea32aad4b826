"""bodyfit.generate_bodies: several bodies fitted together, as `bodyfit generate --body ...`."""
import json
import math

import numpy as np
import pytest

import bodyfit
from conftest import run_cli

# A block of water in a box tank, walls 4 dx thick, open at the top: 600 water particles.
DX = 0.1
WATER = "box(0,0,0,1,1,0.6)"
TANK = "box(-0.4,-0.4,-0.4,1.4,1.4,1) - box(0,0,0,1,1,5)"


@pytest.fixture(scope="module")
def tank_run():
    return bodyfit.generate_bodies({"Water": WATER, "Tank": TANK}, DX,
                                   roles={"Water": "fluid", "Tank": "wall"}, steps=50)


def test_bodies_come_back_in_order_with_their_roles_and_arrays(tank_run):
    assert list(tank_run) == ["Water", "Tank"]
    water, tank = tank_run["Water"], tank_run["Tank"]
    assert water["role"] == "fluid" and tank["role"] == "wall"
    assert water["positions"].shape == (600, 3)
    assert np.all(water["volumes"] == DX ** 3)
    assert "normals" not in water  # a fluid starts from positions and volumes
    assert tank["normals"].shape == tank["positions"].shape
    lengths = np.linalg.norm(tank["normals"], axis=1)
    near = np.isclose(lengths, 1.0)
    assert near.sum() > 0.5 * len(lengths)  # unit in the level set's band; deeper ones may be zero
    assert np.all(near | (lengths == 0.0))


def test_the_interfaces_are_measured_both_ways(tank_run):
    across = tank_run["Water"]["interfaces"]["Tank"]
    back = tank_run["Tank"]["interfaces"]["Water"]
    for figures in (across, back):
        assert figures["inside_other"] == 0
        assert abs(figures["mean_offset"]) < 0.1 and figures["min_distance"] >= 0.8
    # Most of the water's 280 lattice particles next to the walls (600 less the 8 x 8 x 5 inside).
    assert 0.8 * 280 <= across["particles"] <= 1.1 * 280
    assert tank_run["Water"]["diagnostics"]["particles_outside_exact"] == 0


def test_a_fluids_open_surface_is_its_free_surface(tank_run):
    # The top, less the strip within dx of the walls: 8 x 8 surface particles of dx^2 each.
    open_surface = tank_run["Water"]["open_surface"]
    assert open_surface["area"] == pytest.approx(0.64, abs=1e-12)
    assert open_surface["mean_normal"] == pytest.approx((0.0, 0.0, 1.0), abs=1e-12)
    assert open_surface["area_off_mean"] == 0.0
    assert "open_surface" not in tank_run["Tank"]
    leaking = {"Water": WATER, "Tank": TANK + " - box(0.2,-1,0.1,0.8,0.5,0.5)"}
    with pytest.raises(bodyfit.InputError, match="fluid 'Water' is not enclosed by the walls"):
        bodyfit.generate_bodies(leaking, DX, roles={"Water": "fluid"}, steps=1, up="+z")
    with pytest.raises(TypeError, match="up must be None or an axis"):
        bodyfit.generate_bodies(leaking, DX, up=3)


def test_the_same_set_up_gives_the_commands_particles(cli, tank_run, tmp_path):
    out = tmp_path / "out"
    status, err = run_cli(cli, "generate", "--body", "Water=" + WATER, "--body", "Tank=" + TANK,
                          "--role", "Water=fluid", "--role", "Tank=wall", "--dx", str(DX), "--steps", "50",
                          "--format", "reload,csv", "--quiet", "--out", str(out))
    assert status == 0, err
    for name in ("Water", "Tank"):
        written = bodyfit.read(out / f"{name}.reload")
        assert np.array_equal(written["positions"], tank_run[name]["positions"])
        assert np.array_equal(written["volumes"], tank_run[name]["volumes"])
    csv = bodyfit.read(out / "Tank.csv")
    assert np.array_equal(np.column_stack([csv["Normal_x"], csv["Normal_y"], csv["Normal_z"]]),
                          tank_run["Tank"]["normals"])
    summary = json.loads((out / "summary.json").read_text())
    assert [b["name"] for b in summary["bodies"]] == ["Water", "Tank"]
    assert summary["bodies"][0]["diagnostics"] == tank_run["Water"]["diagnostics"]


def test_progress_is_called_about_every_tenth_of_the_steps():
    calls = []
    bodyfit.generate_bodies({"A": "box(0,0,0,1,1,1)", "B": "box(1,0,0,2,1,1)"}, 0.25, steps=20,
                            progress=lambda *args: calls.append(args))
    assert [c[0] for c in calls] == list(range(2, 21, 2))
    assert all(c[1] == 20 and math.isnan(c[2]) and math.isnan(c[3]) for c in calls)


@pytest.mark.parametrize("bodies, kwargs, message", [
    ({"A": "box(0,0,0,1,1,1)", "B": "box(0.5,0,0,1.5,1,1)"}, {}, "bodies 'A' and 'B' overlap by more than dx"),
    ({"A": "box(0,0,0,1,1,1)"}, {}, "two or more bodies"),
    ({"A": "box(0,0,0,1,1,1)", "B": "box(1,0,0,2,1,1)"}, {"roles": {"C": "fluid"}}, "names no body"),
    ({"A": "box(0,0,0,1,1,1)", "B": "box(1,0,0,2,1,1) - A - "}, {}, "shape of 'B'"),
    ({"A": "box(0,0,0,1,1,1)", "B": "box(1,0,0,2,1,1)"}, {"domain": (0, 0, 0, 1, 1, 1)}, "--domain does not hold body 'B'"),
])
def test_bad_set_ups_raise_the_commands_message(bodies, kwargs, message):
    with pytest.raises(bodyfit.InputError, match=message):
        bodyfit.generate_bodies(bodies, 0.25, steps=2, **kwargs)


def test_arguments_of_the_wrong_type_raise_type_errors():
    with pytest.raises(TypeError, match="bodies must be a dict"):
        bodyfit.generate_bodies(["box(0,0,0,1,1,1)"], 0.25)
    with pytest.raises(TypeError, match="roles must be a dict"):
        bodyfit.generate_bodies({"A": "box(0,0,0,1,1,1)", "B": "box(1,0,0,2,1,1)"}, 0.25, roles=["A"])


def _load_as_pysph(path):
    """The file read by the steps of PySPH's own loader (pysph.solver.output.HDFOutput._load and
    _get_particles; PySPH itself is not installed here): per array its constants and, per
    property, the attributes name, type, default, stride and stored, the data where stored."""
    import h5py

    def text(value):
        return value.decode("utf-8") if isinstance(value, bytes) else str(value)

    arrays = {}
    with h5py.File(path, "r") as f:
        solver_data = {text(k): v for k, v in f["solver_data"].attrs.items()}
        for name, group in f["particles"].items():
            constants = {text(k): np.array(v) for k, v in group["constants"].items()}
            properties = {}
            for pname, dataset in group["arrays"].items():
                attrs = dataset.attrs
                prop = {"name": text(attrs["name"]), "type": text(attrs["type"]), "default": attrs["default"],
                        "stride": attrs.get("stride", 1)}
                if attrs["stored"]:
                    prop["data"] = np.array(dataset)
                properties[text(pname)] = prop
            arrays[text(name)] = {"constants": constants, "properties": properties}
    return solver_data, arrays


def test_the_pysph_file_loads_as_pysph_loads_it(cli, tmp_path):
    out = tmp_path / "out"
    status, err = run_cli(cli, "generate", "--body", "Water=" + WATER, "--body", "Tank=" + TANK,
                          "--role", "Water=fluid", "--role", "Tank=wall", "--dx", str(DX), "--steps", "20",
                          "--smoothing-ratio", "1.3", "--format", "pysph,reload,csv", "--quiet", "--out", str(out))
    assert status == 0, err
    solver_data, arrays = _load_as_pysph(str(out / "bodies.hdf5"))  # load() takes only names ending .hdf5
    assert solver_data == {"t": 0.0, "dt": 0.0, "count": 0}
    assert sorted(arrays) == ["Tank", "Water"]
    for name in ("Water", "Tank"):
        props = arrays[name]["properties"]
        reload = bodyfit.read(out / f"{name}.reload")
        n = len(reload["volumes"])
        for k, axis in enumerate("xyz"):
            assert np.array_equal(props[axis]["data"], reload["positions"][:, k])
        assert np.array_equal(props["V"]["data"], reload["volumes"])
        assert np.all(props["h"]["data"] == 1.3 * DX)
        assert np.array_equal(props["gid"]["data"], np.arange(n)) and props["gid"]["type"] == "unsigned int"
        assert np.all(props["tag"]["data"] == 0) and np.all(props["pid"]["data"] == 0)
        for prop in props.values():
            assert prop["type"] in ("double", "int", "unsigned int") and prop["stride"] == 1 and prop["default"] == 0
            assert len(prop["data"]) == n
    assert "nx" not in arrays["Water"]["properties"]
    csv = bodyfit.read(out / "Tank.csv")
    for axis in "xyz":
        assert np.array_equal(arrays["Tank"]["properties"]["n" + axis]["data"], csv["Normal_" + axis])
