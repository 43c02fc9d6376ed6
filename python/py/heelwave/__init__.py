"""heelwave from Python: how far a ship rolls when a sudden heeling moment hits it in waves.

The functions run the commands of heelwave's command line on the same Rust core (a PyO3
extension, ``heelwave._native``): each takes a scenario (a dict, JSON text, or None for
``{}``, the paper's DTMB 5415 case; the schema of docs/interface.md) and the command's
options (a dict with the names of the WebAssembly functions' options), and returns the
result as a dict whose arrays are NumPy arrays (``null`` entries become NaN). Bad input
raises :class:`HeelwaveError` with the command line's one-line message.

    >>> import heelwave as hw
    >>> r = hw.simulate({"heeling": {"lever_m": 0.45}})
    >>> r["dynamic_angle_deg"], r["series"]["roll_deg"].shape

Campaigns: :func:`batch` runs JSON Lines cases (``heelwave batch``'s format) on every core;
:class:`Session` keeps the shared set-up between calls; :mod:`heelwave.campaign` spreads
cases over Dask and gathers them into pandas.
"""

import json

import numpy as np

from . import _native
from ._native import HeelwaveError

__all__ = [
    "HeelwaveError",
    "Session",
    "batch",
    "coefficients",
    "commands",
    "criteria",
    "expand",
    "gm_wave",
    "gz",
    "gz_wave",
    "heeling",
    "hydrostatics",
    "mathieu",
    "probability",
    "rao",
    "roll_stats",
    "run",
    "run_json",
    "simulate",
    "spectrum",
    "sweep",
    "to_arrays",
    "version",
]

__version__ = _native.version()


def version():
    """The version of the heelwave core."""
    return _native.version()


def commands():
    """The commands :func:`run` accepts."""
    return list(_native.commands())


def _json(value, what):
    """A scenario or options object as JSON text: dicts are dumped, text is taken as JSON."""
    if value is None:
        return "{}"
    if isinstance(value, (str, bytes)):
        return value.decode() if isinstance(value, bytes) else value
    if isinstance(value, dict):
        return json.dumps(value, allow_nan=False)
    raise TypeError(f"{what} must be a dict, JSON text or None, not {type(value).__name__}")


def _line(case):
    """A batch case as its JSON line."""
    if isinstance(case, (str, bytes)):
        return case.decode() if isinstance(case, bytes) else case
    if isinstance(case, dict):
        return json.dumps(case, allow_nan=False)
    raise TypeError(f"a case must be a dict or a JSON line, not {type(case).__name__}")


def _array(items):
    """A JSON list as a NumPy array when it is one (numbers with nulls, booleans, a matrix);
    otherwise the list."""
    if not items:
        return np.array([], dtype=float)
    if all(isinstance(x, bool) for x in items):
        return np.array(items, dtype=bool)
    numbers = [x for x in items if x is not None]
    if all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in numbers) and numbers:
        if len(numbers) == len(items) and all(isinstance(x, int) for x in items):
            return np.array(items, dtype=np.int64)
        return np.array([np.nan if x is None else x for x in items], dtype=float)
    if all(isinstance(x, list) for x in items):
        rows = [_array(x) for x in items]
        if all(isinstance(r, np.ndarray) and r.ndim == 1 for r in rows) and len(
            {r.shape for r in rows}
        ) == 1:
            return np.stack(rows)
        return rows
    return [to_arrays(x) for x in items]


def to_arrays(value):
    """A parsed JSON result with its arrays as NumPy arrays (recursively)."""
    if isinstance(value, dict):
        return {k: to_arrays(v) for k, v in value.items()}
    if isinstance(value, list):
        return _array(value)
    return value


def run_json(command, scenario=None, options=None):
    """Run a command and return its result as compact JSON text: the command line's output
    (``heelwave COMMAND``), in one line."""
    return _native.run(command, _json(scenario, "scenario"), _json(options, "options"))


def run(command, scenario=None, options=None, arrays=True):
    """Run a command (``hydrostatics``, ``gz``, ``heeling``, ``simulate``, ``sweep``,
    ``gm-wave``, ``gz-wave``, ``coefficients``, ``rao``, ``spectrum``, ``mathieu``,
    ``probability``, ``roll-stats``) and return its result as a dict, arrays as NumPy arrays
    unless ``arrays`` is False."""
    result = json.loads(run_json(command, scenario, options))
    return to_arrays(result) if arrays else result


def hydrostatics(scenario=None):
    """Free-floating equilibrium and the hydrostatic table."""
    return run("hydrostatics", scenario)


def gz(scenario=None, options=None):
    """Still-water GZ curve; options ``heel_max_deg`` (90), ``heel_step_deg`` (2)."""
    return run("gz", scenario, options)


def heeling(scenario=None):
    """The heeling lever with its static and energy-balance dynamic angles."""
    return run("heeling", scenario)


def simulate(scenario=None, options=None):
    """The time-domain run; option ``loads`` (False): also the loads by origin."""
    return run("simulate", scenario, options)


def sweep(scenario=None, options=None):
    """The dynamic angle against crest position from one shared start-up; options ``from``,
    ``to``, ``step`` (0, 1, 0.05), ``full`` (True; False stops after the first swing)."""
    return run("sweep", scenario, options)


def gm_wave(scenario=None, options=None):
    """Quasi-static GM on the scenario's wave against crest position; options ``from``,
    ``to``, ``step``."""
    return run("gm-wave", scenario, options)


def gz_wave(scenario=None, options=None):
    """GZ on the scenario's wave with its crest at ``heeling.crest_position``; options
    ``heel_max_deg`` (60), ``heel_step_deg`` (5)."""
    return run("gz-wave", scenario, options)


def coefficients(scenario=None, options=None):
    """Radiation and excitation coefficients; options ``from``, ``to``, ``step`` (rad/s)."""
    return run("coefficients", scenario, options)


def rao(scenario=None, options=None):
    """Heave and pitch RAOs; options ``from``, ``to``, ``step`` (rad/s), ``time_domain``."""
    return run("rao", scenario, options)


def spectrum(scenario=None):
    """Amplitude spectrum of the roll after the onset."""
    return run("spectrum", scenario)


def mathieu(scenario=None):
    """The Ince–Strutt chart with the ship's operating point."""
    return run("mathieu", scenario)


def probability(scenario=None, options=None):
    """In the scenario's ``sea_state``: the probability that the moment, switched on at a
    random instant, rolls the ship past 30°, 40°, the deck edge, downflooding or the
    vanishing angle, with confidence intervals; options ``onsets`` (50), ``seeds`` (2),
    ``record_s`` (600), ``thresholds_deg`` ([]), ``downflooding_deg``, ``confidence``
    (0.95)."""
    return run("probability", scenario, options)


def roll_stats(scenario=None, options=None):
    """In the scenario's ``sea_state`` without the moment: roll maxima, their Rayleigh and
    Weibull fits and the most probable largest roll in an hour; options ``seeds`` (1),
    ``record_s`` (900)."""
    return run("roll-stats", scenario, options)


def criteria(scenario=None, options=None):
    """The verdicts of the stability rules on the scenario's loading (IS Code 2008 Part A 2.2,
    2.3, 3.1; the Level 1 checks of MSC.1/Circ.1627); option ``time_domain`` (False) also runs
    the weather criterion's scenario in the time domain."""
    return run("criteria", scenario, options)


def expand(line):
    """The cases of a batch line (a grid expands into every combination) as case dicts."""
    return [json.loads(c) for c in _native.expand(_line(line))]


def batch(cases, threads=0, share_setup=True, arrays=False):
    """Run batch cases (dicts or JSON lines in ``heelwave batch``'s format, grids included)
    on ``threads`` threads (0: every core) and return one output dict per case in input
    order: ``id``, ``line``, ``set`` (grid values, if any), ``command``, ``ok``, and
    ``result`` or ``error``. Cases with the same hull and loading share their set-up."""
    lines = _native.run_batch([_line(c) for c in cases], threads, share_setup)
    out = [json.loads(line) for line in lines]
    if arrays:
        for o in out:
            if "result" in o:
                o["result"] = to_arrays(o["result"])
    return out


class Session:
    """Runs cases with one shared set-up (still-water statics, coefficient sources,
    coefficients at each encounter frequency) kept between calls, as a Dask worker process
    keeps it across its tasks. Files named in scenarios are read once per session. The
    numbers are those of a fresh run."""

    def __init__(self):
        self._native = _native.Session()

    def run(self, command, scenario=None, options=None, arrays=True):
        """As :func:`run`, with the session's set-up."""
        text = self._native.run(command, _json(scenario, "scenario"), _json(options, "options"))
        result = json.loads(text)
        return to_arrays(result) if arrays else result

    def batch(self, cases, threads=0):
        """As :func:`batch`, with the session's set-up."""
        return [json.loads(line) for line in self._native.batch([_line(c) for c in cases], threads)]

    def counts(self):
        """How many set-up entries the session holds (files, statics, sources,
        coefficients, memory_fits)."""
        return json.loads(self._native.counts())
