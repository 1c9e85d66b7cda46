"""Measured logs: reading and analysing them as `mmgkit analyze` does."""

import inspect
import os
import warnings

import numpy as np
import pytest

import mmgkit
from test_manoeuvres import assert_same


def test_marin_turn_analysis_equals_the_cli(shared_dir, cli):
    # MARIN's 35 deg turn of the 7 m KVLCC2 model (SIMMAN 2008); expected: `mmgkit analyze
    # FILE --length 7 --json -`, the same reader and analysis, so to 1e-9 relative.
    path = os.path.join(shared_dir, "data", "kvlcc2_simman2008", "MARIN_FREE_KVLCC2_tc_35_m.dat")
    log = mmgkit.read_log(path)
    assert len(log["t_s"]) > 100 and np.all(np.diff(log["t_s"]) > 0)
    got = mmgkit.analyze(path, ship_length=7.0)
    assert_same(got, cli.json("analyze", path, "--length", "7"))


def test_bad_log_gives_file_and_line(tmp_path):
    # A CSV with the right header and a non-number on line 3: InputError at file:3.
    path = tmp_path / "bad.csv"
    header = ("t_s,x_m,y_m,psi_deg,u_m_s,v_m_s,r_deg_s,delta_deg,rudder_command_deg,n_rps,"
              "track_m,event,phi_deg,p_deg_s")
    row = ",".join(["0"] * 14)
    path.write_text(header + "\n" + row + "\n" + row.replace("0", "x", 1) + "\n")
    with pytest.raises(mmgkit.InputError) as e:
        mmgkit.read_log(str(path))
    assert e.value.line == 3 and "%s:3" % path in str(e.value)


def test_a_dict_needs_the_columns():
    with pytest.raises(ValueError, match="needs the column 'psi_deg'"):
        mmgkit.analyze({"t_s": np.arange(3.0), "x_m": np.zeros(3), "y_m": np.zeros(3)},
                       ship_length=100)


def _repeated_time_log(tmp_path):
    # A CSV with one time stamp repeated: the reader keeps the first and warns
    # ("1 rows repeat the time of the row before", database/src/trial_log.cc).
    header = ("t_s,x_m,y_m,psi_deg,u_m_s,v_m_s,r_deg_s,delta_deg,rudder_command_deg,n_rps,"
              "track_m,event,phi_deg,p_deg_s")
    rows = ["%g,%g,0,0,1,0,0,0,0,1,%g,0,0,0" % (t, t, t) for t in (0, 1, 1, 2, 3)]
    path = tmp_path / "repeated.csv"
    path.write_text(header + "\n" + "\n".join(rows) + "\n")
    return str(path)


def test_reader_warnings_point_at_the_callers_line(tmp_path):
    # Under the default filter a warning shows once per (text, line): two reads on two lines
    # show it twice, each at its line here, for read_log as for analyze of a path.
    path = _repeated_time_log(tmp_path)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("default")
        first = inspect.currentframe().f_lineno
        mmgkit.read_log(path)
        mmgkit.read_log(path)
        with pytest.raises(ValueError, match="no rudder execute"):
            mmgkit.analyze(path, ship_length=100)  # read (and warned), then not analysable
    repeated = [w for w in caught if "repeat the time" in str(w.message)]
    assert [(w.filename, w.lineno) for w in repeated] == [
        (__file__, first + 1), (__file__, first + 2), (__file__, first + 4)]
