"""Manoeuvres against the command line: the same library calls, so the same numbers."""

import numpy as np
import pytest

import mmgkit

# The command line and the module run the same set-up (ApproachRevolutions, DefaultTimeStep)
# and the same simulation and analysis code on the same doubles: the indices agree to the last
# bits, and 1e-9 relative is far below any physical tolerance yet above JSON's round trip
# (nlohmann prints 17 significant digits).
EXACT = 1e-9



def assert_same(got, expected, where="indices"):
    """Equal JSON trees, numbers to EXACT relative (strings, flags and None exactly)."""
    if isinstance(expected, dict):
        assert isinstance(got, dict) and set(got) == set(expected), where
        for k in expected:
            assert_same(got[k], expected[k], where + "." + k)
    elif isinstance(expected, list):
        assert isinstance(got, list) and len(got) == len(expected), where
        for i, (g, e) in enumerate(zip(got, expected)):
            assert_same(g, e, "%s[%d]" % (where, i))
    elif isinstance(expected, float) and not isinstance(expected, bool):
        assert got == pytest.approx(expected, rel=EXACT, abs=1e-300), where
    else:
        assert got == expected, where


COLUMNS = ["t_s", "x_m", "y_m", "psi_deg", "u_m_s", "v_m_s", "r_deg_s", "delta_deg",
           "rudder_command_deg", "n_rps", "track_m", "event", "phi_deg", "p_deg_s"]


@pytest.fixture(scope="module")
def turn35(kvlcc2):
    return mmgkit.turning(kvlcc2, rudder_deg=35)


def test_turn_indices_equal_the_cli(turn35, cli):
    # Expected: `mmgkit turn kvlcc2 --json -` (35 deg to starboard, the defaults).
    expected = cli.json("turn", "kvlcc2")
    got = turn35.indices
    for key in ("advance_L", "tactical_diameter_L", "transfer_L", "time_to_90_s"):
        assert got[key] == pytest.approx(expected[key], rel=EXACT), key
    # The whole JSON, conditions and IMO verdicts included.
    assert_same(got, expected)
    assert got["conditions"]["propeller_rps"] == pytest.approx(
        expected["conditions"]["propeller_rps"], rel=EXACT)


def test_turn_tactical_diameter_is_kvlcc2s(turn35):
    # docs/api.md: 3.11 L for the KVLCC2 35 deg turn (two decimals there, hence abs 0.005).
    assert turn35.indices["tactical_diameter_L"] == pytest.approx(3.11, abs=0.005)


def test_history_columns(turn35):
    h = turn35.history
    assert list(h) == COLUMNS  # the command line's CSV columns, in its order
    n = len(h["t_s"])
    assert n == len(turn35.raw) > 100
    for key, a in h.items():
        assert a.dtype == np.float64 and a.ndim == 1 and len(a) == n, key
    assert np.all(np.diff(h["t_s"]) > 0)  # events are placed inside steps, never repeated
    assert h["psi_deg"][-1] == pytest.approx(720, abs=1e-6)  # ends at the heading change
    fresh = turn35.raw.to_dict()
    fresh["x_m"][:] = 0  # a copy: the C++ history is unchanged
    assert turn35.raw.to_dict()["x_m"][-1] == h["x_m"][-1] != 0


def test_history_equals_the_cli_csv(turn35, cli, tmp_path):
    # The CLI's CSV (%.9g) read back through read_log: equal to 9 significant digits.
    path = tmp_path / "turn.csv"
    cli("turn", "kvlcc2", "--csv", str(path))
    log = mmgkit.read_log(str(path))
    for key in COLUMNS:
        np.testing.assert_allclose(log[key], turn35.history[key], rtol=1e-8, atol=1e-9,
                                   err_msg=key)


def test_set_coefficient_changes_the_turn(kvlcc2, turn35):
    # 20 % more yaw damping: a larger turning circle (the direction every MMG ship shows;
    # the size of the change is the model's, so only the sign and a 1 % floor are tested).
    ship = kvlcc2.copy()
    ship.set_coefficient("hull.N_r", 1.2 * kvlcc2.coefficients["hull.N_r"])
    td = mmgkit.turning(ship).indices["tactical_diameter_L"]
    assert td > 1.01 * turn35.indices["tactical_diameter_L"]


@pytest.mark.parametrize("rudder,first", [(10, "starboard"), (20, "port")])
def test_zigzag_overshoots_equal_the_cli(kvlcc2, cli, rudder, first):
    # Expected: `mmgkit zigzag kvlcc2 --rudder R --first SIDE --json -`.
    expected = cli.json("zigzag", "kvlcc2", "--rudder", str(rudder), "--first", first)
    got = mmgkit.zigzag(kvlcc2, rudder_deg=rudder, first=first).indices
    assert len(got["overshoots_deg"]) == len(expected["overshoots_deg"]) >= 2
    assert_same(got, expected)
    assert got["overshoots_deg"] == pytest.approx(expected["overshoots_deg"], rel=EXACT)
    assert got["period_s"] == pytest.approx(expected["period_s"], rel=EXACT)


def test_shallow_water_and_speed_equal_the_cli(kvlcc2, cli):
    # --speed is in knots on the command line, m/s here: 14 kn = 14 * 1852 / 3600 m/s, the
    # same double the command line computes; --depth 40 m (h/d = 1.9).
    expected = cli.json("turn", "kvlcc2", "--speed", "14", "--depth", "40")
    got = mmgkit.turning(kvlcc2, speed=14 * (1852.0 / 3600.0), depth=40).indices
    assert got["tactical_diameter_L"] == pytest.approx(expected["tactical_diameter_L"],
                                                       rel=EXACT)
    assert got["notes"] == expected["notes"]  # the under-keel clearance note
    assert got["conditions"]["water_depth_m"] == 40
    assert_same(got, expected)


def test_crash_stop_equals_the_cli(kvlcc2, cli):
    # Expected: `mmgkit stop kvlcc2 --json -` (full astern, revolutions at once).
    expected = cli.json("stop", "kvlcc2")
    got = mmgkit.stop(kvlcc2).indices
    assert_same(got, expected)
    assert got["track_reach_L"] == pytest.approx(expected["track_reach_L"], rel=EXACT)


@pytest.mark.parametrize("command,function", [
    ("course-change", mmgkit.course_change), ("coast", mmgkit.coast),
    ("speed-change", mmgkit.speed_change), ("spiral", mmgkit.spiral),
    ("reverse-spiral", mmgkit.reverse_spiral)])
def test_other_manoeuvres_equal_the_cli(kvlcc2, cli, command, function):
    # Expected: `mmgkit COMMAND kvlcc2 --json -` with its defaults, which the functions share.
    result = function(kvlcc2)
    assert_same(result.indices, cli.json(command, "kvlcc2"), command)
    assert len(result.history["t_s"]) > 10


def test_runs_in_threads_give_the_same_numbers(kvlcc2, turn35):
    # The simulations release the GIL; concurrent runs share nothing and give the same doubles.
    from concurrent.futures import ThreadPoolExecutor
    with ThreadPoolExecutor(4) as pool:
        runs = list(pool.map(lambda _: mmgkit.turning(kvlcc2), range(8)))
    for r in runs:
        assert r.indices["tactical_diameter_L"] == turn35.indices["tactical_diameter_L"]


def test_pull_out(kvlcc2, cli):
    expected = cli.json("pullout", "kvlcc2")
    indices, stbd, port = mmgkit.pull_out(kvlcc2)
    assert_same(indices, expected)
    assert indices["starboard"]["residual_r_prime"] == pytest.approx(
        expected["starboard"]["residual_r_prime"], rel=EXACT, abs=1e-12)
    assert len(stbd.history["t_s"]) > 10 and len(port.history["t_s"]) > 10


def test_analyze_a_result_gives_its_indices(turn35):
    # The analysis of the module's own history (through the dict of columns) is the same
    # analysis on the same samples; the degree round trip moves the last bit only.
    got = mmgkit.analyze(turn35.history, ship_length=320.0)
    assert got["tactical_diameter_L"] == pytest.approx(turn35.indices["tactical_diameter_L"],
                                                       rel=EXACT)


def test_usage_errors(kvlcc2):
    with pytest.raises(mmgkit.UsageError, match="steering gear's limit"):
        mmgkit.turning(kvlcc2, rudder_deg=50)
    with pytest.raises(ValueError, match="port or starboard"):
        mmgkit.turning(kvlcc2, side="left")
    with pytest.raises(ValueError, match="aground"):
        mmgkit.turning(kvlcc2, depth=10)


def test_wind_current_and_waves_equal_the_cli(cli):
    # The bundled car carrier (data/ships/pcc.yaml, with a wind section, no drift table) in a
    # beam wind with gusts, a current and an irregular sea; expected: the command line with the
    # same options (the keywords are those options: m/s, deg from north, seed), so EXACT.
    pcc = mmgkit.load_ship("pcc", warn=False)
    expected = cli.json("turn", "pcc", "--wind", "15", "--wind-from", "90", "--gusts", "api",
                        "--current", "0.5m/s", "--current-from", "45", "--wave-height", "2",
                        "--wave-period", "8", "--wave-spectrum", "jonswap", "--seed", "7",
                        "--heading-change", "180")
    with pytest.warns(UserWarning, match="wave drift coefficients estimated"):
        got = mmgkit.turning(pcc, wind=15, wind_from_deg=90, gusts="api", current=0.5,
                             current_from_deg=45, wave_height=2, wave_period=8,
                             wave_spectrum="jonswap", seed=7, heading_change_deg=180)
    assert "approach in the wind and waves" in got.indices["conditions"]["disturbance"]
    assert_same(got.indices, expected)


def test_scale_engine_and_options_equal_the_cli(kvlcc2, cli, tmp_path):
    # The 1:45.714 model (SIMMAN's) at the full-scale 15.5 kn with a diesel sized from the
    # approach; expected: `mmgkit zigzag kvlcc2 --scale 45.714 --speed 15.5 --engine ...`.
    expected = cli.json("zigzag", "kvlcc2", "--scale", "45.714", "--speed", "15.5", "--engine",
                        "slow_speed_diesel", "--reversals", "2")
    svg = tmp_path / "zz.svg"
    got = mmgkit.zigzag(kvlcc2, scale=45.714, speed=15.5 * 1852 / 3600,
                        engine="slow_speed_diesel", options=["--svg", str(svg)], reversals=2)
    assert_same(got.indices, expected)
    assert got.indices["conditions"]["ship"].endswith("(model 1:45.714)")
    assert svg.stat().st_size > 1000  # options: any other argument of the command
    with pytest.raises(mmgkit.UsageError, match="unrecognised option '--bogus'"):
        mmgkit.zigzag(kvlcc2, options=["--bogus"])
    with pytest.raises(TypeError, match="unexpected keyword argument 'windy'"):
        mmgkit.zigzag(kvlcc2, windy=3)
    with pytest.raises(mmgkit.UsageError, match="no such option"):
        mmgkit.turning(kvlcc2, pull_out=True, pull_out_duration=100)


def test_speed_in_m_s_is_the_cli_knots_exactly(kvlcc2):
    # --speed is in knots; the m/s given is sent as the knots that give back the same double
    # (q * 1852 / 3600 == speed), so the approach speed in the JSON is the one given, exactly.
    for speed in (7.0, 14 * 1852 / 3600, 6.123456789):
        got = mmgkit.stop(kvlcc2, speed=speed).indices["conditions"]["approach_speed_m_s"]
        assert got == speed


def test_history_is_a_read_only_view(turn35):
    # Result.history is cached and analyze / to_csv / the identifiers use the raw history:
    # writing to the arrays would make them disagree, so they are read-only; copy() to change.
    h = turn35.history
    assert h is turn35.history  # cached
    for key, a in h.items():
        assert not a.flags.writeable, key
    with pytest.raises(ValueError, match="read-only"):
        h["psi_deg"][0] = 1.0
    mine = h["psi_deg"].copy()
    mine[0] = 1.0  # a copy can be changed


def _csv_columns(path):
    import csv
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return {name: np.array([float(r[i]) for r in rows[1:]]) for i, name in enumerate(rows[0])}


@pytest.mark.parametrize("rudder,first", [(10, "starboard"), (20, "port")])
def test_a_dict_converts_degrees_as_the_csv_reader(kvlcc2, tmp_path, rudder, first):
    # A dict of columns is converted to SI as the CSV reader converts its text (degrees times
    # pi/180, database/src/trial_log.cc ReadTimeHistoryCsv), so the CSV's columns as a dict and
    # the CSV file itself are the same samples: analyze gives the same doubles, to the bit (but
    # the name). Expected: analyze of the file. Zig-zags: their overshoots move with the last
    # bit of the heading (dividing by 180/pi instead, as before, changed the 10/10's).
    zz = mmgkit.zigzag(kvlcc2, rudder_deg=rudder, first=first)
    path = tmp_path / "zz.csv"
    zz.to_csv(str(path))
    got = mmgkit.analyze(_csv_columns(path), ship_length=320.0)
    expected = mmgkit.analyze(str(path), ship_length=320.0)
    for key in ("id", "title"):  # "history" / the file's name
        got.pop(key), expected.pop(key)
    assert got == expected


def test_analyze_a_result_history_equals_analyze_the_result(kvlcc2):
    # analyze(r.history) goes through degrees and back (one rounding each way, which no factor
    # makes exact for every double), analyze(r) uses the raw history: the same to 1e-12
    # relative; the turn's indices to the bit (they do not depend on the last bit).
    for r in (mmgkit.turning(kvlcc2), mmgkit.zigzag(kvlcc2, rudder_deg=20, first="port")):
        via_dict = mmgkit.analyze(r.history, ship_length=320.0)
        direct = mmgkit.analyze(r, ship_length=320.0)
        assert_same(via_dict, direct, where="analyze")
    turn = mmgkit.turning(kvlcc2)
    assert mmgkit.analyze(turn.history, 320.0) == mmgkit.analyze(turn, 320.0)


@pytest.mark.parametrize("call", [
    lambda s: mmgkit.turning(s, options=["--help"]),
    lambda s: mmgkit.zigzag(s, options="-h"),
    lambda s: mmgkit.pull_out(s, options=["--help"]),
    lambda s: mmgkit.run_scenario("canal_transit", options=["--help"]),
])
def test_help_in_options_is_refused(kvlcc2, call, capsys):
    # The command would print its help and return no result (AttributeError afterwards): a
    # UsageError pointing at the Python help instead, and nothing printed.
    with pytest.raises(mmgkit.UsageError, match=r"--help is for the command line; see "
                                                r"help\(mmgkit\.\w+\)"):
        call(kvlcc2)
    assert capsys.readouterr().out == ""


def test_speed_in_m_s_is_within_one_ulp(kvlcc2):
    # Not every double is q * 1852/3600 for a double q: 3.077607360639432 m/s is not, the
    # nearest product (the knots sent, 3.077607360639432 / (1852/3600)) is 1 ulp above.
    # Expected: that product, computed here as the command line computes it.
    speed = 3.077607360639432
    got = mmgkit.stop(kvlcc2, speed=speed).indices["conditions"]["approach_speed_m_s"]
    assert got == (speed / (1852.0 / 3600.0)) * (1852.0 / 3600.0) == 3.0776073606394325
    assert abs(got - speed) <= np.spacing(speed)
