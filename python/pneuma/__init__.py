"""pneuma from Python: load and run graphs, sweep parameters, identify models.

    import pneuma
    g = pneuma.load("configs/examples/demo.yaml", set={"amp.k": 3})
    r = g.run(duration="2s", signals=["wave.y", "smooth.y"])
    r["smooth.y"]              # numpy array owning the recorded buffer
    r.to_pandas()              # t, then one column per signal, as `pneuma run`'s CSV
    table = pneuma.sweep("g.yaml", grid={"imp.K_d": [1, 2], "F_r": [1, 3]},
                         metrics=["rms(ft.force, 3, 1s)", "impact"])

Graph errors are raised as pneuma.GraphError (.file .line .column .message .diagnostics).
See docs/python.md.
"""
import os as _os

from . import _pneuma
from ._pneuma import GraphError, InputError, Result, __version__, read_log

__all__ = ["load", "Graph", "Result", "GraphError", "InputError", "blocks", "read_log", "identify", "sweep", "run_point",
           "__version__"]


def _plugin_dirs():
    # beside the module: <build>/python/pneuma → <build>/plugins (a build tree);
    # <prefix>/lib/python3/dist-packages/pneuma → <prefix>/lib/pneuma/plugins (installed)
    here = _os.path.dirname(_os.path.abspath(__file__))
    cands = [_os.path.join(here, "..", "..", "plugins"), _os.path.join(here, "..", "..", "..", "pneuma", "plugins")]
    return [_os.path.normpath(c) for c in cands if _os.path.isdir(c)]


_pneuma._set_default_plugin_dirs(_plugin_dirs())


def _value_text(v):
    """A Python value as the text of `--set KEY=VALUE`."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_value_text(x) for x in v) + "]"
    if isinstance(v, float):
        return repr(v)  # the shortest text that reads back to the same double
    return str(v)


def _sets(set):
    if set is None:
        return []
    if isinstance(set, dict):
        return [f"{k}={_value_text(v)}" for k, v in set.items()]
    return [str(s) for s in set]  # already "KEY=VALUE"


def _duration(d):
    if d is None:
        return None
    return d if isinstance(d, str) else repr(float(d))  # a bare number is in seconds


def _result_to_pandas(self):
    """A DataFrame with t [s] then the signals, as `pneuma run`'s CSV log reads back."""
    import pandas as pd
    cols = {"t": self.t}
    for n in self.names:
        cols[n] = self.signals[n]
    return pd.DataFrame(cols)


Result.to_pandas = _result_to_pandas


class Graph:
    """A graph file read with its overrides. Each run() starts from the loaded state."""

    def __init__(self, path, set=None, plugin_paths=()):
        self.path = _os.fspath(path)
        self.sets = _sets(set)
        self.plugin_paths = [_os.fspath(p) for p in plugin_paths]
        self._g = _pneuma.Graph(self.path, self.sets, self.plugin_paths)

    def run(self, duration=None, signals=None):
        """Runs in simulated time (the graph's duration unless given: "2s", 0.5 [s]).

        signals: names as in the graph's log section ("blk.port", "blk.port[i]", "blk",
        "all"); default: the graph's log section. The GIL is released while it runs.
        """
        if isinstance(signals, str):
            signals = [signals]
        return self._g._run(_duration(duration), None if signals is None else list(signals))

    @property
    def tick_ns(self):
        return self._g.tick_ns

    @property
    def duration_ns(self):
        return self._g.duration_ns

    @property
    def seed(self):
        return self._g.seed

    @property
    def blocks(self):
        """(name, type) of each block, in file order."""
        return self._g.blocks

    def __repr__(self):
        return f"pneuma.Graph({self.path!r}, set={self.sets!r})"


def load(path, set=None, plugin_paths=()):
    """Reads and builds a graph; raises GraphError with every error of the file."""
    return Graph(path, set=set, plugin_paths=plugin_paths)


def blocks(plugin_paths=()):
    """Every block type found (as `pneuma blocks --json`): a list of dicts."""
    import json
    return json.loads(_pneuma._blocks_json([_os.fspath(p) for p in plugin_paths]))


def identify(model=None, files=(), job=None, columns=None, out=None, plots=False, min_fit=None, fix=None, init=None):
    """Fits a model to CSV logs (as `pneuma identify`): model linear | cubic | hammerstein,
    files the logs, job a job file (its keys, then these arguments over them: scales,
    lever, options the arguments do not name), columns {role: column} for t, x, f, u, y,
    fix / init {parameter: value} ("0", "10N/mm") as --fix / --init. Returns a dict:
    params {name: {value, sigma, unit, fixed, at_bound}}, fit_estimation, fit_validation
    [%], residual_std, rejected ("" when accepted), warnings, written, report."""
    if not hasattr(_pneuma, "_identify"):
        raise RuntimeError("this build of pneuma has no identification (it was configured without Ceres: "
                           "apt-get install libceres-dev, then configure again)")
    return _pneuma._identify(None if job is None else _os.fspath(job), model, [_os.fspath(f) for f in files],
                             dict(columns or {}), None if out is None else _os.fspath(out), bool(plots), min_fit,
                             {k: _value_text(v) for k, v in (fix or {}).items()},
                             {k: _value_text(v) for k, v in (init or {}).items()})


def freqresp(path, inject, amplitude, band, measure=(), excitation="multisine", lines=30, periods=8, start="2s",
             coherence=0.9, set=None, plugin_paths=()):
    """The frequency response of a graph from an injection at an input (as `pneuma
    freqresp`): BLOCK.INPUT reads what it read + d, d of peak `amplitude` over `band` =
    (f_min, f_max) in Hz. Returns (curves, summary): curves {name: {f_hz, h, gain,
    phase_deg, coherence}} as numpy arrays, "L", "S", "T" where the injection breaks a loop
    and "SIGNAL/d" per measured signal; summary the dict of freqresp.json (crossover,
    margins, bandwidth, the excitation, the overrides that placed the injection)."""
    import json
    f_min, f_max = band
    curves, summary = _pneuma._freqresp(_os.fspath(path), inject, float(amplitude), float(f_min), float(f_max),
                                        list(measure), excitation, int(lines), int(periods),
                                        start if isinstance(start, str) else repr(float(start)), float(coherence),
                                        _sets(set), [_os.fspath(p) for p in plugin_paths])
    return curves, json.loads(summary)


from .sweep import run_point, sweep  # noqa: E402
