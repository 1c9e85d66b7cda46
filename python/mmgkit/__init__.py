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

import os as _os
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
    "pull_out", "stop", "coast", "speed_change", "course_change", "read_log", "analyze",
    "identify_trials", "identify_captive", "data_dirs",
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


def _warn_all(messages, prefix=""):
    for m in messages:
        _warnings.warn(prefix + m, stacklevel=3)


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
        Ship: name, path, particulars (dict, SI: L_pp [m], B [m], d [m], displacement
        [m^3], ..., rudder_max [rad]), coefficients (dict name -> non-dimensional value),
        sources (provenance of each value), warnings, approach_speed [m/s].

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
            tactical_diameter_L, overshoots_deg, imo, conditions, ...; lengths in ship
            lengths L, times in s, angles in degrees, speeds in m/s; None where the run does
            not define a value).
        history: dict of 1-D float64 NumPy arrays with the command line's CSV columns:
            t_s, x_m, y_m (north, east), psi_deg, u_m_s, v_m_s, r_deg_s, delta_deg,
            rudder_command_deg, n_rps, track_m, event (1.0 at a located event), phi_deg,
            p_deg_s. Copies: changing them changes nothing else.
        raw: the C++ time history (mmgkit.History), e.g. to write it as CSV or fit to it.
    """

    def __init__(self, raw, indices):
        self.raw = raw
        self.indices = indices
        self._history = None

    @property
    def history(self):
        if self._history is None:
            self._history = self.raw.to_dict()
        return self._history

    def to_csv(self, path):
        """Write the history as the command line's CSV (readable by read_log)."""
        with open(path, "w") as f:
            f.write(_mmgkit.write_csv(self.raw))

    def __repr__(self):
        title = (self.indices or {}).get("title", self.raw.name or "run")
        return "<mmgkit.Result %s: %d samples>" % (title, len(self.raw))


def _options(speed, rpm, rps, depth, dt, engine):
    if rpm is not None and rps is not None:
        raise UsageError("give rpm or rps, not both")
    if rpm is not None:
        rps = float(rpm) / 60.0
    return _mmgkit.RunOptions(speed=speed, rps=rps, depth=depth, dt=dt, engine=engine)


_CONDITIONS_DOC = """
        speed: approach speed [m/s] (default: the ship file's approach speed).
        rpm, rps: propeller revolutions [1/min] or [1/s] (default: the ship file's at its own
            speed in deep water, else the self-propulsion point).
        depth: uniform water depth [m] (default: deep water); the shallow-water factors of
            the estimators apply.
        dt: RK4 time step [s] (default: 0.2 L/U, at most a twentieth of a 4-DOF roll period).
        engine: None (the ship file's engine), "fixed" (revolutions held at the order) or an
            engine sized from the approach: "slow_speed_diesel", "medium_speed_diesel",
            "steam_turbine", "electric"."""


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
        pull_out: after the turn, rudder amidships and record the pull-out.
        pull_out_duration: time after midships [s] (default 20 L/U).
{conditions}

    Returns:
        Result with indices advance_L, transfer_L, tactical_diameter_L, time_to_90_s, ...
    """)
def turning(ship, rudder_deg=35.0, side="starboard", *, speed=None, rpm=None, rps=None,
            heading_change_deg=720.0, duration=None, pull_out=False, pull_out_duration=None,
            depth=None, dt=None, engine=None):
    raw, indices = _mmgkit.turning(_ship(ship), _options(speed, rpm, rps, depth, dt, engine),
                                   float(rudder_deg), side, float(heading_change_deg),
                                   duration, bool(pull_out), pull_out_duration)
    return Result(raw, indices)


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
           speed=None, rpm=None, rps=None, depth=None, dt=None, engine=None):
    raw, indices = _mmgkit.zigzag(_ship(ship), _options(speed, rpm, rps, depth, dt, engine),
                                  float(rudder_deg), check_deg, first, int(reversals))
    return Result(raw, indices)


@_doc("""Dieudonne spiral (``mmgkit spiral``): the rudder stepped from starboard to port and
    back, each angle held until steady.

    Args:
        max_rudder_deg: largest rudder angle of the sequence [deg].
        hold: time at each rudder angle [s] (default 40 L/U).
{conditions}
    """)
def spiral(ship, max_rudder_deg=25.0, *, hold=None, speed=None, rpm=None, rps=None,
           depth=None, dt=None, engine=None):
    raw, indices = _mmgkit.spiral(_ship(ship), _options(speed, rpm, rps, depth, dt, engine),
                                  float(max_rudder_deg), hold)
    return Result(raw, indices)


@_doc("""Bech reverse spiral (``mmgkit reverse-spiral``): an autopilot holds each ordered
    r' = r L/U from +max_r_prime to -max_r_prime in steps of ``step``.

    Args:
        max_r_prime, step: non-dimensional yaw rates [-].
        hold: time at each order [s] (default 40 L/U).
{conditions}
    """)
def reverse_spiral(ship, max_r_prime=0.5, step=0.05, *, hold=None, speed=None, rpm=None,
                   rps=None, depth=None, dt=None, engine=None):
    raw, indices = _mmgkit.reverse_spiral(
        _ship(ship), _options(speed, rpm, rps, depth, dt, engine), float(max_r_prime),
        float(step), hold)
    return Result(raw, indices)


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
def pull_out(ship, rudder_deg=35.0, *, duration=None, speed=None, rpm=None, rps=None,
             depth=None, dt=None, engine=None):
    stbd, port, indices = _mmgkit.pull_out(
        _ship(ship), _options(speed, rpm, rps, depth, dt, engine), float(rudder_deg), duration)
    return indices, Result(stbd, None), Result(port, None)


@_doc("""Crash stop (``mmgkit stop``): an engine order at t = 0, rudder amidships, until the
    ship is dead in the water; head and track reach, lateral deviation, IMO verdict.

    Args:
        order: telegraph order (full_astern, half_astern, ..., stop, ..., full_ahead).
        order_rps: ordered revolutions [1/s] instead of the telegraph order.
{conditions}
    """)
def stop(ship, order="full_astern", *, order_rps=None, speed=None, rpm=None, rps=None,
         depth=None, dt=None, engine=None):
    raw, indices = _mmgkit.engine_order(
        _ship(ship), _options(speed, rpm, rps, depth, dt, engine), "dead_in_water", order,
        order_rps, 0.25, None)
    return Result(raw, indices)


@_doc("""Stop engine, coasting (``mmgkit coast``) until the speed has fallen to
    ``to_fraction`` of the approach speed.

    Args:
        order: telegraph order (default "stop").
        order_rps: ordered revolutions [1/s] instead.
        to_fraction: end of the run, a fraction of the approach speed in (0, 1).
{conditions}
    """)
def coast(ship, order="stop", *, to_fraction=0.25, order_rps=None, speed=None, rpm=None,
          rps=None, depth=None, dt=None, engine=None):
    raw, indices = _mmgkit.engine_order(
        _ship(ship), _options(speed, rpm, rps, depth, dt, engine), "speed_fraction", order,
        order_rps, float(to_fraction), None)
    return Result(raw, indices)


@_doc("""Speed change by a telegraph order (``mmgkit speed-change``).

    Args:
        order: telegraph order (default "half_ahead").
        order_rps: ordered revolutions [1/s] instead.
        duration: length of the run [s] (default 100 L/U).
{conditions}
    """)
def speed_change(ship, order="half_ahead", *, duration=None, order_rps=None, speed=None,
                 rpm=None, rps=None, depth=None, dt=None, engine=None):
    raw, indices = _mmgkit.engine_order(
        _ship(ship), _options(speed, rpm, rps, depth, dt, engine), "duration", order,
        order_rps, 0.25, duration)
    return Result(raw, indices)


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
                  side="starboard", speed=None, rpm=None, rps=None, depth=None, dt=None,
                  engine=None):
    raw, indices = _mmgkit.course_change(
        _ship(ship), _options(speed, rpm, rps, depth, dt, engine), float(rudder_deg),
        float(change_deg), counter_deg, side)
    return Result(raw, indices)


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
        _warnings.warn("the fit is not a result: " + fit.status, stacklevel=3)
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


def identify_captive(ship, data, fit, *, scale=1.0, use_rudder_forces=True,
                     max_iterations=100):
    """Fit coefficients to captive-model tests (``mmgkit identify captive``).

    Args:
        ship: the model and the start values.
        data: a SIMMAN captive.csv or an mmgkit captive CSV.
        fit: coefficient names.
        scale: Froude scale of the tested model, 1:scale (the data's revolutions are the
            model's); the fit runs on the ship scaled to it, the fitted ship comes back at the
            ship's own scale. No check of the data's scale here (the command line has one).
        use_rudder_forces: also fit the measured rudder force and thrust where given.

    Returns:
        Fit, as identify_trials.
    """
    ship = _ship(ship)
    names = [n.strip() for n in fit.split(",")] if isinstance(fit, str) else list(fit)
    fitted, details = _mmgkit.identify_captive(ship, _os.fspath(data), names, float(scale),
                                               bool(use_rudder_forces), int(max_iterations))
    return _finish_fit(fitted, details)
