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


def test_ship_mappings_are_read_only_views(kvlcc2):
    # Ship.particulars / coefficients / sources are built afresh at each access: writing to one
    # would change a copy nobody sees, so they are read-only (types.MappingProxyType) and
    # warnings a tuple; set_coefficient is how a coefficient changes.
    ship = kvlcc2.copy()
    for name in ("particulars", "coefficients", "sources"):
        with pytest.raises(TypeError):
            getattr(ship, name)["hull.N_r"] = 99.0
    assert isinstance(ship.warnings, tuple)
    with pytest.raises(TypeError):
        ship.warnings[0:0] = ["x"]
    ship.set_coefficient("hull.N_r", -0.07)
    assert ship.coefficients["hull.N_r"] == -0.07  # the view shows the ship's value
    assert dict(ship.coefficients)["hull.N_r"] == -0.07  # and converts to a dict


def test_approach_speed_is_read_only(kvlcc2):
    # Setting it kept the file's service revolutions (a run at the new speed with the old
    # rps) and took NaN: another speed is each manoeuvre's speed=.
    ship = kvlcc2.copy()
    with pytest.raises(AttributeError):
        ship.approach_speed = 7.0
    assert ship.approach_speed == kvlcc2.approach_speed


def test_set_coefficient_message_shows_the_value(kvlcc2):
    # Expected: Python's repr of the value given ("1e-07"; std::to_string printed 0.000000).
    ship = kvlcc2.copy()
    with pytest.raises(ValueError, match=r"must be negative .*got 1e-07$"):
        ship.set_coefficient("hull.N_r", 1e-7)
    # 0.1 + 0.2 is 0.30000000000000004 (its repr): 17 digits, not to_string's 0.300000.
    with pytest.raises(ValueError, match=r"got 0\.30000000000000004$"):
        ship.set_coefficient("hull.N_r", 0.1 + 0.2)
