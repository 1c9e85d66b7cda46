"""Ships: loading, coefficients by name with their constraints, provenance, errors."""

import os

import pytest

import mmgkit


def test_bundled_kvlcc2(kvlcc2):
    # data/ships/kvlcc2.yaml: the SIMMAN 2008 KVLCC2 at full scale, L_pp 320 m, B 58 m
    # (exact values typed in the file, so exact comparison).
    assert kvlcc2.name.startswith("KVLCC2")
    assert kvlcc2.path.endswith(os.path.join("ships", "kvlcc2.yaml"))
    p = kvlcc2.particulars
    assert p["L_pp"] == 320.0 and p["B"] == 58.0
    assert kvlcc2.approach_speed > 0
    c = kvlcc2.coefficients
    assert c["hull.N_r"] < 0  # a yaw damping derivative is negative (the reader's constraint)
    assert all(isinstance(v, float) for v in c.values())
    assert "hull.N_r" in kvlcc2.sources


def test_particulars_file_is_estimated():
    # A particulars file is estimated on the fly (LoadShip); every estimated coefficient says
    # so in its source ("estimated: <formula>").
    ship = mmgkit.load_ship("kvlcc2_particulars", warn=False)
    assert any(s.startswith("estimated") for s in ship.sources.values())
    est = mmgkit.estimate("kvlcc2_particulars", warn=False)
    # Same file, same options, same deterministic estimate.
    assert est.coefficients == ship.coefficients


def test_estimate_refuses_a_ship_file():
    with pytest.raises(mmgkit.InputError, match="expected a particulars file"):
        mmgkit.estimate("kvlcc2")


def test_set_coefficient_respects_constraints(kvlcc2):
    ship = kvlcc2.copy()
    ship.set_coefficient("hull.N_r", -0.06)
    assert ship.coefficients["hull.N_r"] == -0.06
    assert kvlcc2.coefficients["hull.N_r"] != -0.06  # a copy is independent
    assert "set_coefficient" in ship.sources["hull.N_r"]
    # N_r is constrained negative by the ship-file reader: the message gives the reason.
    with pytest.raises(ValueError, match="must be negative"):
        ship.set_coefficient("hull.N_r", 0.01)
    with pytest.raises(ValueError, match="no coefficient 'hull.nonsense'"):
        ship.set_coefficient("hull.nonsense", 1.0)
    with pytest.raises(ValueError, match="unknown"):
        ship.coefficient("hull.nonsense")


def test_bad_ship_path_names_the_path():
    with pytest.raises(mmgkit.InputError) as e:
        mmgkit.load_ship("/nonexistent/ship.yaml")
    assert "/nonexistent/ship.yaml" in str(e.value)
    assert isinstance(e.value, ValueError) and isinstance(e.value, mmgkit.Error)


def test_bad_file_gives_file_and_line(tmp_path, kvlcc2):
    # A copy of the bundled file with one value made non-numeric: the reader's InputError
    # names the file and that line (1-based), and the exception carries them as attributes.
    lines = open(kvlcc2.path).read().splitlines()
    index = next(i for i, l in enumerate(lines) if l.strip().startswith("N_r:"))
    key, _ = lines[index].split(":", 1)
    lines[index] = key + ': {value: not_a_number, source: "test"}'
    bad = tmp_path / "bad.yaml"
    bad.write_text("\n".join(lines) + "\n")
    with pytest.raises(mmgkit.InputError) as e:
        mmgkit.load_ship(str(bad))
    assert e.value.file == str(bad)
    assert e.value.line == index + 1
    assert "%s:%d" % (bad, index + 1) in str(e.value)


def test_save_and_reload(tmp_path, kvlcc2):
    # WriteShipFile writes values that read back exactly (ship_file.h).
    path = tmp_path / "k.yaml"
    kvlcc2.save(str(path))
    again = mmgkit.load_ship(str(path))
    assert again.coefficients == kvlcc2.coefficients
