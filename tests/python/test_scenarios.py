"""Scenarios and batches: `mmgkit run` and `mmgkit batch` in process, against the command line."""

import numpy as np
import pytest

import mmgkit
from test_manoeuvres import assert_same

# The scenario is the command line's own `run` command on the same doubles: its JSON is printed
# with 17 significant digits, which read back exactly, so the only difference 1e-12 relative
# could hide is none at all; it is there instead of == only so that a failure prints both.
SAME_RUN = 1e-12


@pytest.fixture(scope="module")
def canal():
    return mmgkit.run_scenario("canal_transit")


def test_canal_transit_equals_the_cli(canal, cli):
    # Expected: `mmgkit run canal_transit --json -` (data/scenarios/canal_transit.yaml).
    expected = cli.json("run", "canal_transit")
    got = canal.indices
    for key in ("min_bank_clearance_m", "duration_s"):
        assert got[key] == pytest.approx(expected[key], rel=SAME_RUN), key
    assert_same(got, expected)
    # The history is the run's: it ends at the run's end.
    h = canal.history
    assert h["t_s"][-1] == got["duration_s"] and len(h["t_s"]) == len(canal.raw) > 100


def test_scenario_ship_can_be_replaced(canal):
    # The scenario's ship is data/ships/kvlcc2.yaml: the same ship handed over in memory gives
    # the same run (exactly: same doubles, same code); one with 20 % more yaw damping another.
    kvlcc2 = mmgkit.load_ship("kvlcc2")
    same = mmgkit.run_scenario("canal_transit", ship=kvlcc2)
    assert same.indices["min_bank_clearance_m"] == canal.indices["min_bank_clearance_m"]
    stiffer = kvlcc2.copy()
    stiffer.set_coefficient("hull.N_r", 1.2 * kvlcc2.coefficients["hull.N_r"])
    other = mmgkit.run_scenario("canal_transit", ship=stiffer)
    assert other.indices["min_bank_clearance_m"] != canal.indices["min_bank_clearance_m"]


def test_scenario_options_and_errors(tmp_path):
    # options: any argument of `mmgkit run`; a file it asks for is written.
    svg = tmp_path / "track.svg"
    mmgkit.run_scenario("canal_transit", options=["--svg", str(svg)])
    assert svg.stat().st_size > 1000
    with pytest.raises(mmgkit.InputError, match="no bundled scenario"):
        mmgkit.run_scenario("no_such_scenario")
    with pytest.raises(mmgkit.UsageError, match="--bogus"):
        mmgkit.run_scenario("canal_transit", options="--bogus 1")


# Two rudder angles by two approach speeds: four 180 deg turns of the bundled KVLCC2 (well under
# a second), with a text output beside the numbers.
STUDY = """format: mmgkit-study/1
name: turns
command: turn kvlcc2 --heading-change 180
parameters:
  - name: --rudder
    unit: deg
    values: [20, 35]
  - name: --speed
    unit: kn
    values: [13, 15.5]
outputs: [advance_L, tactical_diameter_L, time_to_90_s, title]
"""


def test_batch_equals_the_cli(cli, tmp_path):
    study = tmp_path / "study.yaml"
    study.write_text(STUDY)
    # Expected: the table `mmgkit batch STUDY -o DIR` writes, byte for byte: the same runs on
    # the same doubles, each number written as the shortest text that reads back exactly, the
    # rows in run order whatever the threads.
    cli("batch", str(study), "-o", str(tmp_path / "cli"), "-q")
    got = mmgkit.batch(study, tmp_path / "py", threads=2)
    assert ((tmp_path / "py" / "results.csv").read_bytes() ==
            (tmp_path / "cli" / "results.csv").read_bytes())
    t = got.table
    assert list(t) == ["run", "status", "--rudder [deg]", "--speed [kn]", "advance_L",
                       "tactical_diameter_L", "time_to_90_s", "title", "warnings", "error"]
    assert all(len(column) == 4 for column in t.values())
    assert t["run"].dtype == np.int64 and list(t["run"]) == [0, 1, 2, 3]
    assert t["status"] == ["ok"] * 4 and t["error"] == [""] * 4
    # The grid, first parameter slowest (docs/batch.md); values typed in the study, so exact.
    assert list(t["--rudder [deg]"]) == [20, 20, 35, 35]
    assert list(t["--speed [kn]"]) == [13, 15.5, 13, 15.5]
    assert t["tactical_diameter_L"].dtype == np.float64
    assert t["title"][3] == "35 deg turning circle to starboard"
    assert got["summary"]["outputs"]["tactical_diameter_L"]["count"] == 4
    assert got.summary == mmgkit._json.load(open(tmp_path / "cli" / "summary.json"))
    assert "tactical_diameter_L" in got.text and got.output_dir == str(tmp_path / "py")
    # A row is the command run alone: the table's number (exact text) is the turn's double.
    alone = mmgkit.turning("kvlcc2", rudder_deg=35, speed=15.5 * 1852 / 3600,
                           heading_change_deg=180).indices
    assert t["tactical_diameter_L"][3] == alone["tactical_diameter_L"]
    # Run again: the journal has every run, nothing is redone, the same table comes back.
    again = mmgkit.batch(study, tmp_path / "py")
    np.testing.assert_array_equal(again.table["advance_L"], t["advance_L"])


def test_batch_study_errors_name_the_line(tmp_path):
    study = tmp_path / "bad.yaml"
    study.write_text(STUDY.replace("values: [13, 15.5]", "values: []"))
    with pytest.raises(mmgkit.InputError) as e:
        mmgkit.batch(study, tmp_path / "out")
    assert e.value.file == str(study) and e.value.line > 0


def test_batch_gives_ctrl_c_back_to_python(tmp_path):
    # The command sets its own SIGINT handler (finish the runs in hand); the binding puts
    # Python's back afterwards, so that Ctrl-C is a KeyboardInterrupt again.
    import os
    import signal
    import time
    study = tmp_path / "study.yaml"
    study.write_text(STUDY)
    mmgkit.batch(study, tmp_path / "out", threads=1)
    with pytest.raises(KeyboardInterrupt):
        os.kill(os.getpid(), signal.SIGINT)
        time.sleep(1)
