"""mmgkit: ship manoeuvring prediction on the MMG standard method, from Python.

The C++ library (extension module ``mmgkit._mmgkit``) with Python conventions: SI units
(metres, seconds, m/s, 1/s) except angles, which are in degrees where an argument's name says
``_deg``; keyword arguments; NumPy arrays. Every manoeuvre returns a :class:`Result` whose
``indices`` are the command line's ``--json`` for the same run and whose ``history`` holds the
columns of its ``--csv``. See docs/python.md.

>>> import mmgkit
>>> ship = mmgkit.load_ship("kvlcc2")
>>> turn = mmgkit.turning(ship, rudder_deg=35)
>>> turn.indices["tactical_diameter_L"]  # doctest: +SKIP
3.11...
"""

import csv as _csv
import json as _json
import math as _math
import operator as _operator
import os as _os
import shlex as _shlex
import sys as _sys
import warnings as _warnings

from . import _mmgkit
from ._mmgkit import (  # noqa: F401  (re-exported)
    Error,
    History,
    InputError,
    Ship,
    SimulationError,
    UsageError,
)

__version__ = _mmgkit.__version__

__all__ = [
    "Error", "InputError", "UsageError", "SimulationError", "Ship", "History", "Result",
    "Fit", "load_ship", "estimate", "turning", "zigzag", "spiral", "reverse_spiral",
    "pull_out", "stop", "coast", "speed_change", "course_change", "run_scenario", "batch",
    "BatchResult", "read_log", "analyze", "identify_trials", "identify_captive", "data_dirs",
]


def data_dirs():
    """Folders searched for bundled ships (``ships/NAME.yaml``), first match wins.

    ``$MMGKIT_DATA_DIR`` if set, the installed ``share/mmgkit`` beside this package (an
    installed package ``PREFIX/lib/python3.X/dist-packages/mmgkit`` has its data in
    ``PREFIX/share/mmgkit``), then the source tree's ``data/`` and the configured install
    prefix's (both compiled in, as the command line does).
    """
    dirs = []
    if _os.environ.get("MMGKIT_DATA_DIR"):
        dirs.append(_os.environ["MMGKIT_DATA_DIR"])
    here = _os.path.dirname(_os.path.abspath(__file__))
    dirs.append(_os.path.normpath(_os.path.join(here, "..", "..", "..", "..", "share", "mmgkit")))
    return dirs


def _caller_stacklevel():
    """The stacklevel, for a warnings.warn in the function calling this one, of the first
    frame outside this file: the user's line that called the package, however deep the call
    went in here, so that the default filter tells warnings from different lines apart."""
    frame = _sys._getframe(1)
    level = 1
    while frame is not None and frame.f_code.co_filename == __file__:
        frame = frame.f_back
        level += 1
    return level


def _warn(message):
    _warnings.warn(message, stacklevel=_caller_stacklevel())


def _warn_all(messages, prefix=""):
    for m in messages:
        _warnings.warn(prefix + m, stacklevel=_caller_stacklevel())


# --------------------------------------------------------------------------------------------
# Ships


def load_ship(name_or_path, *, hull="auto", added_mass="zhou1983", friction="schoenherr",
              residual="holtrop", wake="holtrop1984", epsilon="auto",
              allow_extrapolation=False, warn=True):
    """Load a ship as the command line takes SHIP.

    Args:
        name_or_path: a ship file (format mmgkit-ship/1), a particulars file
            (mmgkit-particulars/1, estimated on the fly) or the name of a bundled ship
            (kvlcc2, kvlcc2_particulars, kcs, s175, onrt, esso_osaka, pcc, ...).
        hull, added_mass, friction, residual, wake, epsilon, allow_extrapolation: how a
            particulars file is estimated (the command line's estimation options): hull
            "auto" | "kijima1990" | "yoshimura2012"; added_mass "zhou1983" | "clarke1983";
            friction "schoenherr" | "ittc1957"; residual "holtrop" | "guldhammer_harvald";
            wake "holtrop1984" | "taylor" | "kristensen2012"; epsilon "auto" | "kijima1990" |
            "lee_shin1998".
        warn: issue the reader's and estimator's warnings with warnings.warn (they are
            also in Ship.warnings).

    Returns:
        Ship: name, path, particulars (read-only mapping, SI: L_pp [m], B [m], d [m],
        displacement [m^3], ..., rudder_max [rad]), coefficients (read-only mapping name ->
        non-dimensional value; Ship.set_coefficient changes one), sources (provenance of
        each value, read-only), warnings (tuple), approach_speed [m/s] (read-only: another
        speed is each manoeuvre's speed=).

    Raises:
        InputError: the file cannot be read or no bundled ship has that name; the message
            names the file, line and field.
    """
    ship = _mmgkit.load_ship(str(name_or_path), data_dirs(), hull, added_mass, friction,
                             residual, wake, epsilon, allow_extrapolation)
    if warn:
        _warn_all(ship.warnings, ship.path + ": ")
    return ship


def estimate(particulars_path, *, hull="auto", added_mass="zhou1983", friction="schoenherr",
             residual="holtrop", wake="holtrop1984", epsilon="auto",
             allow_extrapolation=False, model_scale=1.0, warn=True):
    """Estimate a complete ship from a particulars file (``mmgkit estimate``).

    Every coefficient's provenance ("given: ..." or "estimated: <formula>") is in the
    returned Ship's ``sources``. ``model_scale`` > 1 estimates the Reynolds-dependent values
    at a model of 1:model_scale. The other arguments as for :func:`load_ship`. Raises
    InputError if the file is not a particulars file or the estimate is refused.
    """
    ship = _mmgkit.estimate(str(particulars_path), data_dirs(), hull, added_mass, friction,
                            residual, wake, epsilon, allow_extrapolation, float(model_scale))
    if warn:
        _warn_all(ship.warnings, ship.path + ": ")
    return ship


def _ship(ship):
    return ship if isinstance(ship, Ship) else load_ship(ship)


# --------------------------------------------------------------------------------------------
# Manoeuvres


class Result:
    """One simulated or analysed run.

    Attributes:
        indices: dict, the command line's ``--json`` of the same run (advance_L,
            tactical_diameter_L, overshoots_deg, imo, conditions, ...; None where the run does
            not define a value). Each key carries its unit: _L ship lengths, _s, _deg, _m,
            _m_s, _kn (course_keeping.mean_speed_kn), _kW, _rpm, ...; not all SI.
        history: dict of 1-D float64 NumPy arrays with the command line's CSV columns:
            t_s, x_m, y_m (north, east), psi_deg, u_m_s, v_m_s, r_deg_s, delta_deg,
            rudder_command_deg, n_rps, track_m, event (1.0 at a located event), phi_deg,
            p_deg_s. A read-only view of ``raw`` (which analyze, to_csv and the identifiers
            use): the arrays cannot be written; ``.copy()`` one to change it.
        raw: the C++ time history (mmgkit.History), e.g. to write it as CSV or fit to it.
        warnings: what the command warned of (also issued with warnings.warn, except the
            ship's own warnings, which load_ship issued).
    """

    def __init__(self, raw, indices, warnings=()):
        self.raw = raw
        self.indices = indices
        self.warnings = list(warnings)
        self._history = None

    @property
    def history(self):
        if self._history is None:
            history = self.raw.to_dict()
            for column in history.values():
                column.flags.writeable = False
            self._history = history
        return self._history

    def to_csv(self, path):
        """Write the history as the command line's CSV (readable by read_log)."""
        with open(path, "w") as f:
            f.write(_mmgkit.write_csv(self.raw))

    def __repr__(self):
        i = self.indices or {}
        title = i.get("title", i.get("scenario", self.raw.name or "run"))
        return "<mmgkit.Result %s: %d samples>" % (title, len(self.raw))


# Every manoeuvre is its command of the command line, run in process (apps/commands.h Dispatch
# under a Capture): the keyword arguments become its options, the ship is handed over in
# memory, and the command's JSON and time history come back. Numbers are passed as the
# shortest text that reads back to the same double (repr).

_KNOT = 1852.0 / 3600.0  # m/s, as apps/cli.h kKnot


def _number(value):
    return repr(float(value))


def _knots(speed):
    """A speed [m/s] as the knots of --speed: the double q with q * 1852/3600 == speed when
    there is one (the command line multiplies by 1852/3600), else q = speed / (1852/3600),
    whose product is within 1 ulp of speed (not every double is such a product)."""
    v = float(speed)
    q = v / _KNOT
    for c in (q, _math.nextafter(q, _math.inf), _math.nextafter(q, -_math.inf)):
        if c * _KNOT == v:
            return repr(c)
    return repr(q)


def _metres_per_second(speed):
    return repr(float(speed)) + "m/s"  # with its unit: read as m/s, no warning


# keyword -> (option of the simulating commands, text of its value)
_CONDITIONS = {
    "speed": ("--speed", _knots),
    "rpm": ("--rpm", _number),
    "rps": ("--rps", _number),
    "scale": ("--scale", _number),
    "depth": ("--depth", _number),
    "dt": ("--dt", _number),
    "engine": ("--engine", str),
    "stopped_shaft": ("--stopped-shaft", str),
    "current": ("--current", _metres_per_second),
    "current_from_deg": ("--current-from", _number),
    "wind": ("--wind", _metres_per_second),
    "wind_from_deg": ("--wind-from", _number),
    "gusts": ("--gusts", str),
    "wave_height": ("--wave-height", _number),
    "wave_period": ("--wave-period", _number),
    "wave_from_deg": ("--wave-from", _number),
    "wave_spectrum": ("--wave-spectrum", str),
    "seed": ("--seed", lambda s: str(_operator.index(s))),
}


def _arguments(conditions, options, **command):
    """The command's arguments: its own options (``command``: option name without the
    dashes -> value; None: left out, True: a flag), the conditions, then ``options``."""
    args = []
    for name, value in command.items():
        if value is None or value is False:
            continue
        args.append("--" + name.replace("_", "-"))
        if value is not True:
            args.append(value if isinstance(value, str) else _number(value))
    for key, value in conditions.items():
        if key not in _CONDITIONS:
            raise TypeError("unexpected keyword argument '%s' (the conditions: %s)"
                            % (key, ", ".join(_CONDITIONS)))
        if value is not None:
            option, text = _CONDITIONS[key]
            args += [option, text(value)]
    return args + _options(options)


def _options(options):
    if options is None:
        return []
    if isinstance(options, str):
        return _shlex.split(options)
    return [_os.fspath(o) if isinstance(o, _os.PathLike) else str(o) for o in options]


# The function of each command run through _dispatch_command.
_FUNCTIONS = {
    "turn": "turning", "zigzag": "zigzag", "spiral": "spiral",
    "reverse-spiral": "reverse_spiral", "pullout": "pull_out", "stop": "stop",
    "coast": "coast", "speed-change": "speed_change", "course-change": "course_change",
    "run": "run_scenario",
}


def _dispatch_command(command, args, ship):
    """_mmgkit.dispatch with the command line's help refused (the command would print it and
    return no result) and a command that returned nothing made an error."""
    function = _FUNCTIONS.get(command, command)
    if "-h" in args or "--help" in args:
        raise UsageError("options: --help is for the command line; see help(mmgkit.%s)"
                         % function)
    indices, raw, warnings, status = _mmgkit.dispatch(command, args, ship)
    if status != 0 or indices is None or raw is None:
        raise UsageError("mmgkit %s gave no result (exit status %d); see help(mmgkit.%s)"
                         % (command, status, function))
    return indices, raw, warnings


def _ship_argument(ship):
    # Only names the ship (the command runs the one handed over); never read as an option.
    name = ship.name or "ship"
    return "ship" if name.startswith("-") else name


def _warn_run(warnings, ship):
    """The command's warnings but the ship's own (load_ship issued them), at the caller's
    line."""
    known = set()
    if ship is not None:
        known = {ship.path + ": " + w for w in ship.warnings}
    _warn_all(w for w in warnings if w not in known)


def _dispatch(command, ship, args):
    ship = _ship(ship)
    indices, raw, warnings = _dispatch_command(command, [_ship_argument(ship)] + args, ship)
    _warn_run(warnings, ship)
    return Result(raw, indices, warnings)


_CONDITIONS_DOC = """
        speed: approach speed [m/s, full scale] (default: the ship file's approach speed).
        rpm, rps: propeller revolutions [1/min] or [1/s], full scale (default: the ship
            file's at its own speed in deep water, else the self-propulsion point).
        scale: run the Froude-scaled model of 1:scale (speed, revolutions, depth, wind,
            current and waves stay full-scale values and are converted).
        depth: uniform water depth [m] (default: deep water); the shallow-water factors of
            the estimators apply.
        dt: RK4 time step [s] (default: 0.2 L/U, at most a twentieth of a 4-DOF roll period).
        engine: None (the ship file's engine), "fixed" (revolutions held at the order) or an
            engine sized from the approach: "slow_speed_diesel", "medium_speed_diesel",
            "steam_turbine", "electric".
        stopped_shaft: twin screw: "port" or "starboard" shaft stopped at the execute.
        current [m/s], current_from_deg [deg from north]: a uniform current.
        wind [m/s at 10 m], wind_from_deg [deg from north], gusts ("davenport", "harris",
            "npd", "api"; default steady): the ship needs a wind section.
        wave_height [m], wave_period [s], wave_from_deg [deg from north], wave_spectrum
            (None: a regular wave; "jonswap", "ittc": Hs and Tp of a sea).
        seed: integer seed of the gusts' and the sea's random phases (default 1).
        options: more arguments of the command, as on the command line (a list, or one
            string split as a shell does), e.g. ["--svg", "turn.svg"]; not those the
            keywords give (the command refuses an option given twice).

    Raises:
        UsageError: what the command line refuses (its message names its options: --rudder
            for rudder_deg, --speed in knots for speed, ...); InputError, SimulationError."""


def _doc(text):
    def wrap(f):
        f.__doc__ = text.replace("{conditions}", _CONDITIONS_DOC.strip("\n"))
        return f
    return wrap


@_doc("""Turning circle (``mmgkit turn``).

    Args:
        ship: a Ship or anything load_ship takes.
        rudder_deg: rudder angle [deg], positive, at most the gear's limit.
        side: "starboard" or "port".
        heading_change_deg: end of the turn [deg of heading change].
        duration: end of the turn by time [s] (whichever comes first).
        pull_out: after the turn, rudder amidships and record the pull-out (20 L/U).
        pull_out_duration: not available (``mmgkit turn`` has no such option): a UsageError
            unless None; pull_out(ship, duration=...) runs a pull-out of a given length.
{conditions}

    Returns:
        Result with indices advance_L, transfer_L, tactical_diameter_L, time_to_90_s, ...
    """)
def turning(ship, rudder_deg=35.0, side="starboard", *, heading_change_deg=720.0,
            duration=None, pull_out=False, pull_out_duration=None, options=None,
            **conditions):
    if pull_out_duration is not None:
        raise UsageError("pull_out_duration: `mmgkit turn` has no such option (its pull-out "
                         "lasts 20 L/U); pull_out(ship, duration=...) runs one of a given "
                         "length")
    return _dispatch("turn", ship, _arguments(
        conditions, options, rudder=rudder_deg, side=side, heading_change=heading_change_deg,
        duration=duration, pull_out=bool(pull_out)))


@_doc("""Zig-zag (``mmgkit zigzag``).

    Args:
        ship: a Ship or anything load_ship takes.
        rudder_deg: rudder angle [deg].
        check_deg: check angle of heading deviation [deg] (default: rudder_deg).
        first: "starboard" or "port" first.
        reversals: number of rudder reversals.
{conditions}

    Returns:
        Result with indices overshoots_deg, reversal_times_s, time_to_first_check_s, ...
    """)
def zigzag(ship, rudder_deg=10.0, check_deg=None, first="starboard", reversals=4, *,
           options=None, **conditions):
    return _dispatch("zigzag", ship, _arguments(
        conditions, options, rudder=rudder_deg, check=check_deg, first=first,
        reversals=str(_operator.index(reversals))))


@_doc("""Dieudonne spiral (``mmgkit spiral``): the rudder stepped from starboard to port and
    back, each angle held until steady.

    Args:
        max_rudder_deg: largest rudder angle of the sequence [deg].
        hold: time at each rudder angle [s] (default 40 L/U).
{conditions}
    """)
def spiral(ship, max_rudder_deg=25.0, *, hold=None, options=None, **conditions):
    return _dispatch("spiral", ship, _arguments(conditions, options, max_rudder=max_rudder_deg,
                                                hold=hold))


@_doc("""Bech reverse spiral (``mmgkit reverse-spiral``): an autopilot holds each ordered
    r' = r L/U from +max_r_prime to -max_r_prime in steps of ``step``.

    Args:
        max_r_prime, step: non-dimensional yaw rates [-].
        hold: time at each order [s] (default 40 L/U).
{conditions}
    """)
def reverse_spiral(ship, max_r_prime=0.5, step=0.05, *, hold=None, options=None,
                   **conditions):
    return _dispatch("reverse-spiral", ship, _arguments(conditions, options, max_r=max_r_prime,
                                                        step=step, hold=hold))


@_doc("""Pull-out from steady turns both ways (``mmgkit pullout``).

    Args:
        rudder_deg: rudder angle of the turns [deg].
        duration: time after midships [s] (default 40 L/U).
{conditions}

    Returns:
        (indices, starboard Result, port Result): indices with the keys of
        ``mmgkit pullout --json`` (starboard/port residual_r_prime, stable, half_life_s;
        stable, residual_difference); each Result's indices are None.
    """)
def pull_out(ship, rudder_deg=35.0, *, duration=None, options=None, **conditions):
    ship = _ship(ship)
    args = [_ship_argument(ship)] + _arguments(conditions, options, rudder=rudder_deg,
                                               duration=duration)
    indices, (stbd, port), warnings = _dispatch_command("pullout", args, ship)
    _warn_run(warnings, ship)
    return indices, Result(stbd, None, warnings), Result(port, None, warnings)


@_doc("""Crash stop (``mmgkit stop``): an engine order at t = 0, rudder amidships, until the
    ship is dead in the water; head and track reach, lateral deviation, IMO verdict.

    Args:
        order: telegraph order (full_astern, half_astern, ..., stop, ..., full_ahead).
        order_rps: ordered revolutions [1/s] instead of the telegraph order.
{conditions}
    """)
def stop(ship, order="full_astern", *, order_rps=None, options=None, **conditions):
    return _dispatch("stop", ship, _arguments(conditions, options, order=order,
                                              order_rps=order_rps))


@_doc("""Stop engine, coasting (``mmgkit coast``) until the speed has fallen to
    ``to_fraction`` of the approach speed.

    Args:
        order: telegraph order (default "stop").
        order_rps: ordered revolutions [1/s] instead.
        to_fraction: end of the run, a fraction of the approach speed in (0, 1).
{conditions}
    """)
def coast(ship, order="stop", *, to_fraction=0.25, order_rps=None, options=None,
          **conditions):
    return _dispatch("coast", ship, _arguments(conditions, options, order=order,
                                               order_rps=order_rps, to=to_fraction))


@_doc("""Speed change by a telegraph order (``mmgkit speed-change``).

    Args:
        order: telegraph order (default "half_ahead").
        order_rps: ordered revolutions [1/s] instead.
        duration: length of the run [s] (default 100 L/U).
{conditions}
    """)
def speed_change(ship, order="half_ahead", *, duration=None, order_rps=None, options=None,
                 **conditions):
    return _dispatch("speed-change", ship, _arguments(conditions, options, order=order,
                                                      order_rps=order_rps, duration=duration))


@_doc("""Course change / initial turning (``mmgkit course-change``): rudder until the new
    course, counter-rudder until the swing stops, then midships.

    Args:
        rudder_deg: rudder angle [deg].
        change_deg: course change [deg], in (0, 180].
        counter_deg: counter-rudder [deg] (default rudder_deg).
        side: "starboard" or "port".
{conditions}
    """)
def course_change(ship, rudder_deg=10.0, change_deg=20.0, *, counter_deg=None,
                  side="starboard", options=None, **conditions):
    return _dispatch("course-change", ship, _arguments(
        conditions, options, rudder=rudder_deg, change=change_deg, counter=counter_deg,
        side=side))


# --------------------------------------------------------------------------------------------
# Scenarios and batches


def _bundled(name, folder):
    """A file as given, else FOLDER/NAME.yaml in data_dirs(), else the name as it is (the
    command line then looks in the source tree's data and the install prefix's)."""
    name = _os.fspath(name)
    if _os.path.exists(name):
        return name
    for d in data_dirs():
        path = _os.path.join(d, folder, name + ".yaml")
        if _os.path.exists(path):
            return path
    return name


def run_scenario(scenario, ship=None, options=None):
    """Run a scenario file (``mmgkit run SCENARIO``, docs/scenario_file.md).

    Args:
        scenario: a scenario file (mmgkit-scenario/1) or a bundled one: canal_transit,
            berthing, car_carrier_beam_wind, tanker_course_keeping, tanker_port_entry.
        ship: a Ship (or anything load_ship takes) run instead of the scenario's ship;
            None: the scenario's.
        options: more arguments of ``mmgkit run`` (a list, or one string split as a shell
            does): e.g. ["--statistics-from", "600"], ["--svg", "track.svg"].

    Returns:
        Result: indices = ``mmgkit run SCENARIO --json -`` (scenario, ship, end, duration_s,
        events, min_under_keel_clearance_m, min_bank_clearance_m, course_keeping, ...; each
        key carries its unit: _s, _m, _deg, course_keeping.mean_speed_kn in knots, _kW,
        _rpm, ...), history = the run's time history (its ``--csv`` columns).
    """
    if ship is not None:
        ship = _ship(ship)
    args = [_bundled(scenario, "scenarios")] + _options(options)
    indices, raw, warnings = _dispatch_command("run", args, ship)
    _warn_run(warnings, ship)
    return Result(raw, indices, warnings)


class BatchResult:
    """The outcome of :func:`batch`; also indexable as a dict (``result["table"]``).

    Attributes:
        table: dict column -> values, the columns of ``results.csv`` in its order (run,
            status, the parameters in the study's units, the outputs, warnings, error): a
            column whose every value is a number (or empty) as a float64 NumPy array with NaN
            where empty (``run`` as int64); ``status``, ``warnings``, ``error`` and text
            outputs (an ``end`` reason) as lists of str.
        summary: dict, ``summary.json`` (per output count, failed, mean, sd, min, p5 .. p95,
            max; the exceedance probabilities with their 95 % intervals; the warnings).
        output_dir: the folder (results.csv, summary.json, summary.txt, report.html, the
            figures, journal/, series/).
        text: the summary as the command prints it (summary.txt).
    """

    def __init__(self, output_dir, table, summary, text):
        self.output_dir = output_dir
        self.table = table
        self.summary = summary
        self.text = text

    def __getitem__(self, key):
        return getattr(self, key)

    def __repr__(self):
        runs = len(self.table.get("run", ()))
        return "<mmgkit.BatchResult %s: %d runs>" % (self.output_dir, runs)


_TEXT_COLUMNS = ("status", "warnings", "error")


def _read_table(path):
    import numpy as np
    with open(path, newline="") as f:
        rows = list(_csv.reader(f))
    header, body = rows[0], rows[1:]
    table = {}
    for i, name in enumerate(header):
        values = [r[i] if i < len(r) else "" for r in body]
        if name == "run":
            table[name] = np.array([int(v) for v in values], dtype=np.int64)
            continue
        if name not in _TEXT_COLUMNS:
            try:
                table[name] = np.array([float(v) if v != "" else np.nan for v in values],
                                       dtype=np.float64)
                continue
            except ValueError:
                pass
        table[name] = values
    return table


def batch(study, output_dir, threads=0, fresh=False):
    """Run a study (``mmgkit batch STUDY -o OUTPUT_DIR``, docs/batch.md): many runs of one
    command or scenario with parameters varied, on a pool of threads in this process.

    Args:
        study: a study file (mmgkit-study/1).
        output_dir: the output folder (created). A journal there lets an interrupted study
            resume: the same call again does only the runs not yet done.
        threads: worker threads (0: every core).
        fresh: discard the runs a journal in output_dir already holds.

    Returns:
        BatchResult: table (results.csv as NumPy arrays and lists), summary (summary.json),
        output_dir, text.

    The command's summary text is returned (``text``), not printed; the two lines it writes on
    standard error (the number of runs and threads; the time taken) are written there. Ctrl-C
    finishes the runs in hand, writes the table of those and raises KeyboardInterrupt.
    Batches run one at a time (a second thread's call waits). Raises InputError for a study
    file it cannot read (file, line, field) or parameters the base run does not take,
    UsageError for the arguments.
    """
    output_dir = _os.fspath(output_dir)
    if _os.fspath(study) in ("-h", "--help"):  # the command would print its help, no result
        raise UsageError("study: --help is for the command line; see help(mmgkit.batch)")
    args = [_os.fspath(study), "-o", output_dir, "--threads", str(_operator.index(threads)),
            "-q"]
    if fresh:
        args.append("--fresh")
    status, text = _mmgkit.batch(args)
    if status == 130:
        raise KeyboardInterrupt("mmgkit batch interrupted; %s holds the runs done, the same "
                                "call again resumes" % output_dir)
    if status != 0:
        raise UsageError("mmgkit batch gave no result (exit status %d); see help(mmgkit.batch)"
                         % status)
    with open(_os.path.join(output_dir, "summary.json")) as f:
        summary = _json.load(f)
    return BatchResult(output_dir, _read_table(_os.path.join(output_dir, "results.csv")),
                       summary, text)


# --------------------------------------------------------------------------------------------
# Logs


def _history(log):
    """A C++ History from a path, a Result, a History or a dict of columns."""
    if isinstance(log, History):
        return log
    if isinstance(log, Result):
        return log.raw
    if isinstance(log, dict):
        return _mmgkit.history_from_dict(log, "history")
    return _read(log)


def _read(path):
    h = _mmgkit.read_log(_os.fspath(path))
    _warn_all(h.warnings, str(path) + ": ")
    return h


def read_log(path):
    """Read a measured or simulated time history by its content.

    MARIN free-running .dat (SIMMAN 2008), the command line's CSV, NMEA 0183 or a pond log
    (FRT-DS-ESSO). The reader's warnings are issued with warnings.warn.

    Returns:
        dict of 1-D float64 NumPy arrays with the command line's CSV columns (t_s, x_m, y_m,
        psi_deg, u_m_s, v_m_s, r_deg_s, delta_deg, rudder_command_deg, n_rps, track_m,
        event, phi_deg, p_deg_s).

    Raises:
        InputError: the file cannot be read (file, line and field in the message).
    """
    return _read(path).to_dict()


def analyze(log_or_result, ship_length=None, *, ship=None, type="auto", check_deg=None):
    """Indices of a time history as ``mmgkit analyze`` gives them (its ``--json``).

    Args:
        log_or_result: a log path, a dict of columns (read_log's), a Result or a History.
        ship_length: L [m] (or ``ship``: a Ship or a name whose L_pp is taken).
        type: "auto" (by the rudder trace), "turn" or "zigzag".
        check_deg: zig-zag check angle [deg] (default: the rudder angle).
    """
    if ship_length is None:
        if ship is None:
            raise UsageError("give ship_length [m] or ship")
        ship_length = _ship(ship).particulars["L_pp"]
    name = str(log_or_result) if isinstance(log_or_result, (str, _os.PathLike)) else "history"
    indices = _mmgkit.analyze(_history(log_or_result), float(ship_length), type, check_deg, name)
    _warn_all(n for n in indices.get("notes", []) if "not those of the standard" in n)
    return indices


# --------------------------------------------------------------------------------------------
# Identification


class Fit:
    """A fit's outcome; unpacks as ``ship, estimates, converged, iterations = fit``.

    Attributes:
        ship: the Ship with the fitted values (their sources say where they came from, the
            fit's covariance is its uncertainty section).
        estimates: dict name -> {"initial", "value", "std_error"} (non-dimensional).
        converged: bool; usable: converged and no coefficient on a physical bound.
        iterations, status (one line), warnings, rms, cost, correlation (NumPy matrix),
        undetermined, at_bound, rudder_offsets_deg, report, and details (the whole dict).
    """

    def __init__(self, ship, details):
        self.ship = ship
        self.details = details
        for key, value in details.items():
            setattr(self, key, value)

    def __iter__(self):
        return iter((self.ship, self.estimates, self.converged, self.iterations))

    def __repr__(self):
        return "<mmgkit.Fit %s: %s>" % (", ".join(self.names), self.status)


def _finish_fit(ship, details):
    fit = Fit(ship, details)
    _warn_all(details["warnings"])
    if not fit.usable:
        # Never silently: the caller sees the flag and a warning.
        _warn("the fit is not a result: " + fit.status)
    return fit


def identify_trials(ship, logs, fit, *, segment=10.0, dt=None, prior=0.0,
                    rudder_offset=False, sigma_psi_deg=0.2, sigma_r_deg_s=0.01, sigma_uv=0.02,
                    max_iterations=200, measured_wind=True):
    """Fit coefficients to free-running logs (``mmgkit identify trials``).

    Output error with multiple shooting, the measured rudder and revolutions as inputs.

    Args:
        ship: the model and the start values (a Ship or a name / path).
        logs: paths (MARIN, CSV, NMEA, pond logs), dicts of columns, Results or Histories.
        fit: coefficient names, e.g. ["hull.N_r"] (or one comma-separated string).
        segment: multiple-shooting segment [L/U].
        dt: RK4 step [s] (default 0.05 L/U at each log's mean speed).
        prior: Gaussian prior on each coefficient, relative standard deviation (0: none).
        rudder_offset: also estimate each log's neutral rudder offset.
        sigma_psi_deg [deg], sigma_r_deg_s [deg/s], sigma_uv [m/s]: measurement noise.
        max_iterations: Levenberg-Marquardt iterations.
        measured_wind: apply a log's measured wind where the ship has wind data.

    Returns:
        Fit (unpacks as fitted ship, estimates, converged, iterations). A fit that is not
        usable (not converged, or a coefficient on its bound) says so in ``usable`` and
        ``status`` and with warnings.warn.
    """
    ship = _ship(ship)
    names = [n.strip() for n in fit.split(",")] if isinstance(fit, str) else list(fit)
    if isinstance(logs, (str, _os.PathLike, dict, Result, History)):
        logs = [logs]
    histories = [_history(log) for log in logs]
    what = ", ".join(str(log) if isinstance(log, (str, _os.PathLike)) else "a history"
                     for log in logs)
    fitted, details = _mmgkit.identify_trials(
        ship, histories, names, what, float(segment), dt, float(prior), bool(rudder_offset),
        float(sigma_psi_deg), float(sigma_r_deg_s), float(sigma_uv), int(max_iterations),
        bool(measured_wind))
    return _finish_fit(fitted, details)


def identify_captive(ship, data, fit, *, scale=None, use_rudder_forces=True,
                     max_iterations=100):
    """Fit coefficients to captive-model tests (``mmgkit identify captive``).

    Args:
        ship: the model and the start values.
        data: a SIMMAN captive.csv or an mmgkit captive CSV.
        fit: coefficient names.
        scale: Froude scale of the tested model, 1:scale (the data's revolutions are the
            model's); the fit runs on the ship scaled to it, the fitted ship comes back at the
            ship's own scale. None: 1, and, as the command line without --scale, a UsageError
            suggesting the scale when the data's speeds and revolutions are those of a model
            of another scale; a scale given that the data do not fit is a warning.
        use_rudder_forces: also fit the measured rudder force and thrust where given.

    Returns:
        Fit, as identify_trials.
    """
    ship = _ship(ship)
    names = [n.strip() for n in fit.split(",")] if isinstance(fit, str) else list(fit)
    fitted, details = _mmgkit.identify_captive(
        ship, _os.fspath(data), names, None if scale is None else float(scale),
        bool(use_rudder_forces), int(max_iterations))
    return _finish_fit(fitted, details)
