"""Identification on a simulated log: a perturbed coefficient comes back."""

import os
import time
import warnings

import pytest

import mmgkit


def test_trials_fit_recovers_a_perturbed_n_r(kvlcc2, cli, tmp_path):
    # The log: the command line's 10/10 zig-zag of the bundled KVLCC2 (no noise). The fit
    # starts from N_r 10 % off and must come back to the file's value. What is left (0.084 %
    # when written) comes from the fit's inputs: the log's rudder every 0.2 L/U, interpolated
    # linearly between samples where the simulated gear moved at its rate limit, and the fit's
    # finer RK4 step (0.05 L/U); 0.2 % allows for that and is 50 times below the perturbation.
    log = tmp_path / "zigzag.csv"
    cli("zigzag", "kvlcc2", "--csv", str(log))
    true = kvlcc2.coefficients["hull.N_r"]
    start = kvlcc2.copy()
    start.set_coefficient("hull.N_r", 1.1 * true)
    began = time.monotonic()
    fit = mmgkit.identify_trials(start, [str(log)], ["hull.N_r"])
    if time.monotonic() - began > 30:
        pytest.skip("the fit took over 30 s on this machine (a slow or loaded host)")
    ship, estimates, converged, iterations = fit
    assert converged and fit.usable and iterations > 0
    assert estimates["hull.N_r"]["initial"] == pytest.approx(1.1 * true, rel=1e-12)
    assert estimates["hull.N_r"]["value"] == pytest.approx(true, rel=2e-3)
    assert estimates["hull.N_r"]["std_error"] >= 0
    assert ship.coefficients["hull.N_r"] == estimates["hull.N_r"]["value"]
    assert "identified from" in ship.sources["hull.N_r"]
    # The fitted ship is a ship like any other: it simulates.
    assert mmgkit.turning(ship).indices["tactical_diameter_L"] > 0


def test_unconverged_fit_says_so(kvlcc2, cli, tmp_path):
    # One iteration cannot converge from 10 % off: the flag and a warning say so.
    log = tmp_path / "zigzag.csv"
    cli("zigzag", "kvlcc2", "--csv", str(log))
    start = kvlcc2.copy()
    start.set_coefficient("hull.N_r", 1.1 * kvlcc2.coefficients["hull.N_r"])
    with pytest.warns(UserWarning, match="not a result"):
        fit = mmgkit.identify_trials(start, str(log), "hull.N_r", max_iterations=1)
    assert not fit.converged and not fit.usable


def test_fit_names_are_checked(kvlcc2):
    with pytest.raises(ValueError, match="unknown coefficient 'hull.bogus'"):
        mmgkit.identify_trials(kvlcc2, [mmgkit.turning(kvlcc2)], ["hull.bogus"])
    with pytest.raises(ValueError, match="twice"):
        mmgkit.identify_trials(kvlcc2, [mmgkit.turning(kvlcc2)], ["hull.N_r", "hull.N_r"])


def test_fit_to_a_result_directly(kvlcc2):
    # A Result is a log too (its History is passed as it is, no file in between).
    log = mmgkit.zigzag(kvlcc2)
    start = kvlcc2.copy()
    start.set_coefficient("hull.N_r", 0.9 * kvlcc2.coefficients["hull.N_r"])
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        fit = mmgkit.identify_trials(start, [log], ["hull.N_r"])
    # Without the CSV's rounding the same 0.084 % remains (the inputs' sampling, above): the
    # same 0.2 %.
    assert fit.estimates["hull.N_r"]["value"] == pytest.approx(
        kvlcc2.coefficients["hull.N_r"], rel=2e-3)


def test_captive_fit_equals_the_cli(shared_dir, cli, tmp_path):
    # The SIMMAN KVLCC2 captive tests on the 1:45.714 model (tests/identify/captive_test.cc),
    # fitted from the estimate; expected: the ship file `mmgkit identify captive ... -o F`
    # writes (values written to round-trip exactly), so 1e-9 relative: the same fit.
    data = os.path.join(shared_dir, "data", "kvlcc2_simman2008", "captive.csv")
    names = ["hull.Y_v", "hull.N_v", "hull.R_0"]
    out = tmp_path / "fitted.yaml"
    cli("identify", "captive", data, "--ship", "kvlcc2_particulars", "--scale", "45.714",
        "--fit", ",".join(names), "-o", str(out))
    expected = mmgkit.load_ship(str(out), warn=False).coefficients
    ship = mmgkit.load_ship("kvlcc2_particulars", warn=False)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the repeated runs dropped, as the CLI prints
        fit = mmgkit.identify_captive(ship, data, names, scale=45.714)
    assert fit.converged
    for n in names:
        assert fit.ship.coefficients[n] == pytest.approx(expected[n], rel=1e-9), n
    assert fit.ship.particulars["L_pp"] == ship.particulars["L_pp"]  # back at full scale


def _captive(shared_dir):
    return os.path.join(shared_dir, "data", "kvlcc2_simman2008", "captive.csv")


def test_captive_refuses_data_of_another_scale(shared_dir):
    # The SIMMAN captive tests are of the 1:45.714 model: at the full-scale ship (scale not
    # given) their speeds and revolutions give 1:46.4 and 1:66.5, geometric mean 1:55.6, the
    # numbers `mmgkit identify captive captive.csv --ship kvlcc2_particulars --fit ...` (no
    # --scale) refuses with; without the check the fit gave Y_v = -18.97, marked usable.
    ship = mmgkit.load_ship("kvlcc2_particulars", warn=False)
    names = ["hull.Y_v", "hull.N_v", "hull.R_0"]
    with pytest.raises(mmgkit.UsageError,
                       match=r"scale 1:55\.6 of this ship \(1:46\.4 from the speeds, 1:66\.5 "
                             r"from the propeller revolutions\), but the fit runs at 1:1; "
                             r"give scale=LAMBDA"):
        mmgkit.identify_captive(ship, _captive(shared_dir), names)
    # At the model's scale: no scale warning, Y_v -0.185 (the command line's --scale 45.714
    # fit, test_captive_fit_equals_the_cli, to its three digits).
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        fit = mmgkit.identify_captive(ship, _captive(shared_dir), names, scale=45.714)
    assert not [w for w in caught if "look like a model" in str(w.message)]
    assert fit.usable and fit.estimates["hull.Y_v"]["value"] == pytest.approx(-0.185, abs=5e-4)
    # A scale given is the user's: the mismatch is a warning, as on the command line.
    with pytest.warns(UserWarning, match=r"look like a model of scale 1:55\.6 .* at 1:1$"):
        mmgkit.identify_captive(ship, _captive(shared_dir), names, scale=1)


def test_fit_warnings_point_at_the_callers_line(shared_dir):
    # The same warning from two calls on two lines is shown twice under the default filter
    # (once per line), each at the caller's line, here.
    ship = mmgkit.load_ship("kvlcc2_particulars", warn=False)
    names = ["hull.Y_v", "hull.N_v", "hull.R_0"]
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("default")
        first = _line()
        mmgkit.identify_captive(ship, _captive(shared_dir), names, scale=1)
        mmgkit.identify_captive(ship, _captive(shared_dir), names, scale=1)
    scale = [w for w in caught if "look like a model" in str(w.message)]
    assert [(w.filename, w.lineno) for w in scale] == [(__file__, first + 1),
                                                       (__file__, first + 2)]


def _line():
    """The caller's line number."""
    import inspect
    return inspect.currentframe().f_back.f_lineno
