"""snarc: the saturated neural adaptive robust output-feedback controller from Python.

The compiled module ``snarc._snarc`` runs the C++ library (the same functions the ``snarc``
command calls); this package adds thin conveniences: scenario loading from a path, a text or a
built-in name, results with their indices as dicts, and Matplotlib figures (``snarc.plot``).

Units are SI throughout (rad, rad/s, s, V, or N m when the motors are disabled); per-joint
series have shape (samples, N). See docs/python.md.
"""

from __future__ import annotations

import json
import os
from typing import Callable, Iterable, Optional, Sequence, Union

from . import _snarc
from ._snarc import (  # noqa: F401  (re-exported)
    Controller,
    Plant,
    Reference,
    Run,
    SampleRejected,
    Scenario,
    ScenarioError,
    capacities,
    joint_counts,
)

__all__ = [
    "Controller", "Plant", "Reference", "Run", "Scenario", "ScenarioError", "SampleRejected", "Result", "MonteCarloResult",
    "SweepResult", "TuneResult", "load_scenario", "simulate", "montecarlo", "sweep", "tune", "joint_counts",
    "capacities", "read_series",
]
__version__ = "0.1.0"


def _scenario_to_dict(self: Scenario) -> dict:
    """The resolved scenario (every default filled in) as a dict: the YAML of show()."""
    import yaml  # python3-yaml

    return yaml.safe_load(self.show())


Scenario.to_dict = _scenario_to_dict  # type: ignore[attr-defined]


def load_scenario(source: Union[str, os.PathLike, None] = None, overrides: Sequence[str] = ()) -> Scenario:
    """Load and validate a scenario.

    source: a YAML file path, YAML text (anything with a newline), ``"builtin:<name>"``, or None
    for the built-in paper scenario (as ``snarc compare``). overrides: ``"key.path=value"``
    strings, as ``--set`` on the command line. Raises snarc.ScenarioError (a ValueError) with the
    CLI's message ("<file>:<line>: <field>: found ..., allowed ...").
    """
    if source is None:
        source = ""
    if isinstance(source, os.PathLike):
        source = os.fspath(source)
    if not isinstance(source, str):
        raise TypeError(f"source: expected a path, YAML text or 'builtin:<name>', got {type(source).__name__}")
    ov = [overrides] if isinstance(overrides, str) else list(overrides)
    for o in ov:
        if not isinstance(o, str):
            raise TypeError(f"overrides: expected strings 'key.path=value', got {type(o).__name__}")
    return _snarc._load_scenario(source, ov)


class Result:
    """What simulate() returns: the runs (one per controller) and their indices.

    ``runs``: list of snarc.Run (series as read-only NumPy arrays); ``result["name"]`` or
    ``result[i]`` picks one. ``indices``: the dict ``snarc run -o`` writes as indices.json.
    """

    def __init__(self, sim: "_snarc._Simulation"):
        self._sim = sim
        self.runs: list = sim.runs
        self.scenario: Scenario = sim.scenario
        self.indices: dict = json.loads(sim.indices_json())

    def __getitem__(self, key: Union[int, str]) -> Run:
        if isinstance(key, int):
            return self.runs[key]
        for r in self.runs:
            if r.name == key:
                return r
        raise KeyError(f"{key!r}: no such controller (there are: {', '.join(r.name for r in self.runs)})")

    def __iter__(self):
        return iter(self.runs)

    def __len__(self) -> int:
        return len(self.runs)

    def run_indices(self, key: Union[int, str]) -> dict:
        """The indices.json entry of one controller."""
        return self.indices["controllers"][self[key].index]

    def table(self) -> str:
        """The Table-I-like Markdown table ``snarc run`` prints."""
        return self._sim.markdown_table()

    def indices_json(self) -> str:
        """indices.json as text."""
        return self._sim.indices_json()

    def save(self, folder: Union[str, os.PathLike]) -> list:
        """Write indices.json, series_<name>.csv and reference.csv (the reference, once, as
        ``snarc run -o``) into an existing folder; returns the paths. Files already there are not
        overwritten (FileExistsError). read_series() reads a series back with its reference."""
        folder = os.fspath(folder)
        files = [(os.path.join(folder, "indices.json"), self.indices_json())]
        files += [(os.path.join(folder, f"series_{r.name}.csv"), r.series_csv()) for r in self.runs]
        if self.runs:  # the longest run's reference covers every other run's samples
            longest = max(self.runs, key=lambda r: len(r.t))
            files.append((os.path.join(folder, "reference.csv"), longest.reference_csv()))
        for path, _ in files:
            if os.path.exists(path):
                raise FileExistsError(path)
        for path, text in files:
            with open(path, "x", encoding="utf-8") as f:
                f.write(text)
        return [p for p, _ in files]

    def __repr__(self) -> str:
        return f"snarc.Result({self.scenario.name!r}, runs={[r.name for r in self.runs]})"


def _read_csv(path: str):
    """Header names (without units and joint names) and the rows as text fields."""
    import gzip

    opener = gzip.open if path.endswith(".gz") else open
    with opener(path, "rt", encoding="utf-8") as f:
        lines = f.read().splitlines()
    if not lines:
        raise ValueError(f"{path}: empty file (expected a header line)")
    names = [h.split("[")[0].split("(")[0] for h in lines[0].split(",")]
    return names, [line.split(",") for line in lines[1:]]


def read_series(path: Union[str, os.PathLike], reference: bool = True) -> dict:
    """Read a series file written by ``snarc run/compare -o`` or Result.save, as arrays named
    like the attributes of a Run: ``t`` (K,), per-joint ``q``, ``e``, ... (K, N), ``alpha`` (K,),
    ``p`` (K, 2) for planar arms; empty fields are NaN.

    path: ``series_<controller>.csv`` or ``.csv.gz``. With reference=True the reference of the
    same folder (``reference.csv.gz`` or ``reference.csv``, written once per output) is joined on
    t (row by row, the times checked): ``q_d`` (K, N) and ``p_d`` (K, 2) for the series' own rows.
    Raises FileNotFoundError when there is no reference file, ValueError when its times differ.
    """
    import numpy as np

    path = os.fspath(path)

    def arrays(names, rows, keep=None):
        col = {}
        for c, n in enumerate(names):
            base, _, j = n.rpartition("_")
            key = base if j.isdigit() else n
            key = {"x": "p", "y": "p", "x_d": "p_d", "y_d": "p_d"}.get(key, key)
            col.setdefault(key, []).append(c)
        out = {}
        for key, cs in col.items():
            v = np.array([[float(r[c]) if c < len(r) and r[c] else np.nan for c in cs] for r in rows]).reshape(len(rows), len(cs))
            out[key] = v[:, 0] if key in ("t", "alpha") else v
        return out

    names, rows = _read_csv(path)
    out = arrays(names, rows)
    if reference:
        folder = os.path.dirname(path)
        ref = next((os.path.join(folder, f) for f in ("reference.csv.gz", "reference.csv")
                    if os.path.exists(os.path.join(folder, f))), None)
        if ref is None:
            raise FileNotFoundError(f"{os.path.join(folder, 'reference.csv.gz')}: no reference file beside {path}")
        rnames, rrows = _read_csv(ref)
        # Same samples in the same order (a run that stopped early has a prefix of them), t
        # written alike: row k of one is row k of the other.
        bad = next((k for k, r in enumerate(rows) if k >= len(rrows) or rrows[k][0] != r[0]), None)
        if bad is not None:
            raise ValueError(f"{ref}: no row for t = {rows[bad][0]} s (row {bad + 1}) of {path}")
        joined = arrays(rnames, rrows[:len(rows)])
        out.update({k: v for k, v in joined.items() if k != "t"})
    return out


def simulate(scenario: Union[Scenario, str, os.PathLike], controller: Union[None, str, int] = None, *,
             record_series: bool = True, progress: Optional[Callable[[float], None]] = None) -> Result:
    """Simulate the scenario's controllers (all, or one by name or index), as ``snarc run``.

    scenario: a Scenario, or anything load_scenario() takes. record_series=False keeps only the
    indices. progress(fraction 0..1) is called now and then. The GIL is released while the C++
    simulator runs. No files are written (see Result.save). Raises ValueError for a scenario
    that cannot be built (the CLI's message).
    """
    if not isinstance(scenario, Scenario):
        scenario = load_scenario(scenario)
    return Result(_snarc._simulate(scenario, controller, record_series, progress))


class MonteCarloResult:
    """What montecarlo() returns.

    ``summary``: the dict ``snarc montecarlo -o`` writes as montecarlo.json (per controller and
    joint: mean, std, median, p95, worst of rms_e, rms_u, e_M, e_f, u_peak). ``per_run``: the
    rows of montecarlo.csv as arrays, {controller: {index: ndarray (runs, N), "completed":
    (runs,) bool, "t_end": (runs,) s}}, index names as the CSV columns without units.
    ``table`` (Markdown, as printed) and ``csv`` (montecarlo.csv) as text. ``failed``: draws
    with a failed run (diverged, non-finite or unbuildable; the CLI exits 3 when it is > 0).
    """

    def __init__(self, scenario: Scenario, runs: int, seed: int, payload: tuple):
        text, self.table, self.csv, self.failed = payload
        self.summary: dict = json.loads(text)
        self.per_run = _per_run(self.csv, scenario.controllers, scenario.joints, runs)
        self.scenario = scenario
        self.runs = runs
        self.seed = seed

    def __repr__(self) -> str:
        return f"snarc.MonteCarloResult({self.scenario.name!r}, runs={self.runs}, seed={self.seed})"


def _per_run(csv: str, controllers: Sequence[str], joints: int, runs: int) -> dict:
    """montecarlo.csv's rows as arrays: {controller: {column: (runs, N) or (runs,)}}."""
    import numpy as np

    lines = csv.splitlines()
    header = [h.split("[")[0] for h in lines[0].split(",")]  # names without units
    rows = [line.split(",") for line in lines[1:]]
    out = {c: {} for c in controllers}
    col = {h: i for i, h in enumerate(header)}
    per_joint = [h for h in header if h not in ("run", "controller", "joint", "completed", "t_end")]
    for c in controllers:
        mine = [r for r in rows if r[col["controller"]] == c]
        mine.sort(key=lambda r: (int(r[col["run"]]), int(r[col["joint"]])))
        for h in per_joint:
            out[c][h] = np.array([float(r[col[h]]) if r[col[h]] else np.nan for r in mine]).reshape(runs, joints)
        first = mine[::joints]
        out[c]["completed"] = np.array([r[col["completed"]] in ("1", "true") for r in first])
        out[c]["t_end"] = np.array([float(r[col["t_end"]]) for r in first])
    return out


def montecarlo(scenario: Union[Scenario, str, os.PathLike, None] = None, runs: int = 100, *, seed: int = 1,
               threads: int = 0, overrides: Iterable[str] = (),
               progress: Optional[Callable[[int, int], None]] = None) -> MonteCarloResult:
    """Every controller on ``runs`` draws of the scenario's uncertainty, as ``snarc montecarlo``.

    threads: worker threads (0 = all cores); results do not depend on it. progress(done,
    total) is called from the calling thread with the GIL held, about 4 times a second; an
    exception it raises stops the study and is re-raised here (Ctrl-C too). overrides apply
    when scenario is not a Scenario. The GIL is released while the draws run.
    """
    if not isinstance(scenario, Scenario):
        scenario = load_scenario(scenario, list(overrides))
    if isinstance(runs, bool) or not isinstance(runs, int) or runs < 1:
        raise ValueError(f"runs: found {runs!r}, allowed an integer >= 1")
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise ValueError(f"seed: found {seed!r}, allowed an integer >= 0")
    if isinstance(threads, bool) or not isinstance(threads, int) or not 0 <= threads <= 4096:
        raise ValueError(f"threads: found {threads!r}, allowed 0..4096")
    return MonteCarloResult(scenario, runs, seed, _snarc._montecarlo(scenario, runs, seed, threads, progress))


def _count(name: str, v, lo: int, hi: int) -> int:
    """An integer in lo..hi, else the ValueError naming the argument (a TypeError for a non-integer)."""
    if isinstance(v, bool) or not isinstance(v, int):
        raise TypeError(f"{name}: expected an integer, got {type(v).__name__}")
    if not lo <= v <= hi:
        raise ValueError(f"{name}: found {v!r}, allowed {lo}..{hi}")
    return v


def _strings(name: str, v) -> list:
    v = [v] if isinstance(v, str) else list(v)
    for x in v:
        if not isinstance(x, str):
            raise TypeError(f"{name}: expected strings, got {type(x).__name__}")
    return v


class SweepResult:
    """What sweep() returns.

    ``summary``: the dict ``snarc sweep -o`` writes as sweep.json (axes, and one row per cell and
    controller: runs, diverged, nonfinite, unbuildable, note, and per joint mean, std, median,
    p95, worst of rms_e (rad), rms_u (V), e_M (rad), e_f (rad), u_peak (V)). ``axes``: list of
    (path, values ndarray). ``table`` (sweep.md) and ``csv`` (sweep.csv) as text. ``failed``:
    runs with a failed controller (the CLI exits 3 when it is > 0). ``scenario``: the base
    scenario (no grid value applied).
    """

    def __init__(self, payload: tuple):
        import numpy as np

        text, self.table, self.csv, self.failed, self.scenario = payload
        self.summary: dict = json.loads(text)
        self.axes = [(a["path"], np.array(a["values"], dtype=float)) for a in self.summary["axes"]]
        self.controllers: list = list(dict.fromkeys(r["controller"] for r in self.summary["rows"]))

    @property
    def shape(self) -> tuple:
        """Values per axis, in grid order."""
        return tuple(len(v) for _, v in self.axes)

    def grid(self, index: str = "e_f", controller: Union[None, str] = None, joint: int = 0,
             stat: str = "mean"):
        """One index over the grid: ndarray of shape ``self.shape`` (axis k along dimension k),
        NaN where the cell could not be built. index: rms_e, rms_u, e_M, e_f, u_peak; stat: mean,
        std, median, p95, worst (over the cell's draws); joint 0-based; controller: a name (None:
        the first)."""
        import numpy as np

        name = self.controllers[0] if controller is None else controller
        if name not in self.controllers:
            raise KeyError(f"{name!r}: no such controller (there are: {', '.join(self.controllers)})")
        out = np.full(self.shape, np.nan)
        for r in self.summary["rows"]:
            if r["controller"] != name:
                continue
            joints = r["joints"]
            if not 0 <= joint < len(joints):
                raise IndexError(f"joint: found {joint}, allowed 0..{len(joints) - 1}")
            v = joints[joint][index][stat]
            out[tuple(r["index"])] = np.nan if v is None else v
        return out

    def __repr__(self) -> str:
        return f"snarc.SweepResult({self.scenario.name!r}, shape={self.shape}, draws={self.summary['draws']})"


def sweep(scenario: Union[Scenario, str, os.PathLike, None] = None, grids: Sequence[str] = (), *, draws: int = 0,
          seed: int = 1, threads: int = 0, force: bool = False, overrides: Iterable[str] = (),
          progress: Optional[Callable[[int, int], None]] = None) -> SweepResult:
    """Every controller over the cartesian product of ``grids``, as ``snarc sweep``.

    grids: ``"path=lo:hi:count"``, ``"path=lo:hi:count:log"`` or ``"path=[v1,v2,...]"`` over any
    ``--set`` path (the last grid varies fastest). scenario: a path, YAML text,
    ``"builtin:<name>"`` or None (the paper scenario), loaded with overrides then each cell's
    values, as the CLI does; a Scenario is re-read from its resolved YAML (show()), so values
    derived from a swept one at load time keep the scenario's. draws: Monte Carlo draws per cell
    (0: the nominal scenario once); draw k of every cell is the same draw (seed). force: allow
    more than 10000 cells. progress(done, total) as in montecarlo(). Bad grids, paths or values
    raise ValueError with the CLI's message. The GIL is released while the cells run.
    """
    if isinstance(scenario, Scenario):
        source, ov = scenario.show(), []
    else:
        source = "" if scenario is None else os.fspath(scenario) if isinstance(scenario, os.PathLike) else scenario
        if not isinstance(source, str):
            raise TypeError(f"scenario: expected a Scenario, a path, YAML text or 'builtin:<name>', got "
                            f"{type(source).__name__}")
        ov = _strings("overrides", overrides)
    g = _strings("grids", grids)
    if not g:
        raise ValueError("sweep: give at least one --grid path=values")
    _count("draws", draws, 0, 100000000)
    _count("seed", seed, 0, 2**64 - 1)
    _count("threads", threads, 0, 4096)
    return SweepResult(_snarc._sweep(source, ov, g, draws, seed, threads, bool(force), progress))


class TuneResult:
    """What tune() returns (as ``snarc tune -o``, without files).

    ``tuned``: the scenario with the tuned controller (``tuned.show()`` is tuned.yaml).
    ``summary``: tune.json as a dict (space, best, start/tuned indices on the nominal, search and
    held-out draws). ``table``: table.md; ``history_csv``: history.csv. ``history``: one entry
    per evaluation as arrays: ``values`` (evals, variables) in physical units (``names`` order),
    ``objective`` (evals,), ``best_objective`` (evals,) best so far, ``rejected`` (evals,) bool,
    ``stage`` list ("start", "global", "local"). ``best``: {variable: value} of the best
    evaluation; ``best_index``; ``stop_reason``.
    """

    def __init__(self, d: dict):
        self.tuned: Scenario = d["tuned"]
        self.controller: str = d["controller"]
        self.summary: dict = json.loads(d["json"])
        self.table: str = d["table"]
        self.history_csv: str = d["history_csv"]
        self.names: list = d["names"]
        self.history = {k: d[k] for k in ("values", "objective", "best_objective", "rejected", "stage")}
        self.best_index: int = d["best"]
        self.best: dict = dict(zip(self.names, (float(x) for x in d["values"][self.best_index])))
        self.stop_reason: str = d["stop_reason"]

    def __repr__(self) -> str:
        return (f"snarc.TuneResult({self.controller!r}, evals={len(self.history['objective'])}, "
                f"best={self.history['objective'][self.best_index]:.4g}, stop={self.stop_reason!r})")


def _pairs(name: str, v, form) -> list:
    """{NAME: value} or "NAME=..." strings -> the CLI's strings."""
    if isinstance(v, dict):
        return [form(k, x) for k, x in v.items()]
    return _strings(name, v)


def tune(scenario: Union[Scenario, str, os.PathLike, None] = None, *, controller: Optional[str] = None,
         evals: int = 200, draws: int = 4, holdout: int = 8, time: float = 0.0, robust: str = "mean",
         objective: str = "e_f", settle: float = 1.0, weight_rms: float = 0.2, weight_tv: float = 0.05,
         seed: int = 1, threads: int = 0, global_algo: str = "crs2", local_algo: str = "bobyqa",
         global_fraction: float = 0.6, margin: float = 0.5, fix=(), bound=(), choices: Sequence[int] = (),
         tie: Optional[Sequence[str]] = None, overrides: Iterable[str] = (), progress: Optional[Callable[[int, int, float], None]] = None) -> TuneResult:
    """Tune one snarc controller of the scenario, as ``snarc tune`` (docs/tuning.md).

    controller: its name (None: the first snarc one). evals: evaluations, the start included;
    draws / holdout: draws of the uncertainty per candidate / for the re-check; time: wall budget
    (s, 0 = none); robust: mean | worst; objective: e_f | task_rms | e_M_after | rms_u | worst_e_f; settle (s)
    for e_M_after; weight_rms, weight_tv: weights of rms(e) and TV(u) relative to the start;
    global_algo: crs2 | esch | mlsl | none; local_algo: bobyqa | sbplx | none; margin: the
    sampled-time rule Ts * max(kd_i, Lambda_i) <= margin. fix: {"kd": 30} or ["kd=30"]; bound:
    {"Lambda": (5, 100)} or ["Lambda=5:100"] (per joint: "Lambda[1]", "kd[1]"); choices: network
    widths [16, 32, 64]; tie: per-joint families searched as one common factor each, e.g.
    ["K1", "Lambda"] ([] unties all, kd included; None keeps the scenario's tune.tie, by default
    kd tied on every arm). progress(evals, max_evals, best objective) after each evaluation (GIL held;
    an exception in it stops the search after the evaluation in progress and is re-raised).
    Bad options raise ValueError with the CLI's message. The GIL is released during the search.
    """
    if not isinstance(scenario, Scenario):
        scenario = load_scenario(scenario, list(overrides))
    opts = {
        "evals": _count("evals", evals, 1, 100000000), "draws": _count("draws", draws, 1, 100000),
        "holdout": _count("holdout", holdout, 0, 100000), "seed": _count("seed", seed, 0, 2**64 - 1),
        "threads": _count("threads", threads, 0, 4096), "robust": robust, "objective": objective,
        "global": global_algo, "local": local_algo,
        "fix": _pairs("fix", fix, lambda k, x: f"{k}={x}"),
        "bound": _pairs("bound", bound, lambda k, x: f"{k}={x[0]}:{x[1]}"),
    }
    for k, v in (("time", time), ("settle", settle), ("weight_rms", weight_rms), ("weight_tv", weight_tv),
                 ("global_fraction", global_fraction), ("margin", margin)):
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise TypeError(f"{k}: expected a number, got {type(v).__name__}")
        opts[k] = float(v)
    if not 0 <= opts["time"] <= 1e9:
        raise ValueError(f"time: found {time!r}, allowed 0..1e9 s")
    for k, v in (("robust", robust), ("objective", objective), ("global", global_algo), ("local", local_algo)):
        if not isinstance(v, str):
            raise TypeError(f"{k}: expected a string, got {type(v).__name__}")
    if controller is not None:
        opts["controller"] = str(controller)
    ch = list(choices)
    if ch:
        opts["choices"] = ["count=" + ",".join(str(int(c)) if float(c).is_integer() else repr(c) for c in ch)]
    if tie is not None:
        opts["tie"] = _strings("tie", tie) or ["none"]
    return TuneResult(_snarc._tune(scenario, opts, progress))
