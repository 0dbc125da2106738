"""Matplotlib figures of snarc results (headless: figures are built without pyplot).

- run_figure(run): the paper's Fig. 5-7 layout for one controller: (a) desired and actual path,
  (b) a magnified part, (c) control signals, (d) tracking errors.
- comparison(result): every controller of a simulate() result overlaid (errors and commands).
- montecarlo_histogram(mc, index): histograms of one index over the Monte Carlo draws.
- sweep_heatmap(sw, index): one index of a sweep over its first two axes, per controller.

Each returns a matplotlib.figure.Figure; save it with fig.savefig(path).
"""

from __future__ import annotations

from typing import Optional, Sequence, Union

import numpy as np
from matplotlib.figure import Figure

__all__ = ["run_figure", "comparison", "montecarlo_histogram", "sweep_heatmap"]


def _u_unit(run) -> str:
    return "V"


def run_figure(run, *, title: Optional[str] = None, zoom: Optional[Sequence[float]] = None,
               u_unit: str = "V") -> Figure:
    """Four panels for one snarc.Run (needs recorded series).

    (a) p_d and p in the plane (mm) for planar arms, else q_d and q per joint (rad) over time;
    (b) the same magnified: the last 2 s by default, or zoom=(t0, t1) s; (c) u_cmd per joint
    (u_unit); (d) e per joint (mrad).
    """
    t = np.asarray(run.t)
    if t.size == 0:
        raise ValueError("run_figure: the run has no recorded series (simulate(..., record_series=True))")
    fig = Figure(figsize=(11, 8), layout="constrained")
    ax = fig.subplots(2, 2)
    t0, t1 = zoom if zoom is not None else (max(t[0], t[-1] - 2.0), t[-1])
    sel = (t >= t0) & (t <= t1)
    if run.has_task:
        p, pd = np.asarray(run.p) * 1e3, np.asarray(run.p_d) * 1e3
        for a, s, label in ((ax[0, 0], slice(None), "(a) end-effector path"), (ax[0, 1], sel, f"(b) magnified, t in [{t0:.3g}, {t1:.3g}] s")):
            a.plot(pd[s, 0], pd[s, 1], "k--", lw=1, label="desired")
            a.plot(p[s, 0], p[s, 1], lw=1, label="actual")
            a.set_xlabel("x [mm]")
            a.set_ylabel("y [mm]")
            a.set_aspect("equal", adjustable="datalim")
            a.set_title(label)
            a.legend(loc="best", fontsize=8)
    else:
        q, qd = np.asarray(run.q), np.asarray(run.q_d)
        for a, s, label in ((ax[0, 0], slice(None), "(a) joint positions"), (ax[0, 1], sel, f"(b) magnified, t in [{t0:.3g}, {t1:.3g}] s")):
            for j in range(q.shape[1]):
                a.plot(t[s], qd[s, j], "k--", lw=0.8)
                a.plot(t[s], q[s, j], lw=1, label=f"q_{j + 1}")
            a.set_xlabel("t [s]")
            a.set_ylabel("q [rad]")
            a.set_title(label)
            a.legend(loc="best", fontsize=8)
    u = np.asarray(run.u_cmd)
    e = np.asarray(run.e)
    for j in range(u.shape[1]):
        ax[1, 0].plot(t, u[:, j], lw=0.8, label=f"u_{j + 1}")
        ax[1, 1].plot(t, e[:, j] * 1e3, lw=0.8, label=f"e_{j + 1}")
    ax[1, 0].set_xlabel("t [s]")
    ax[1, 0].set_ylabel(f"u [{u_unit}]")
    ax[1, 0].set_title("(c) control signals")
    ax[1, 1].set_xlabel("t [s]")
    ax[1, 1].set_ylabel("e [mrad]")
    ax[1, 1].set_title("(d) tracking errors")
    for a in (ax[1, 0], ax[1, 1]):
        a.legend(loc="best", fontsize=8)
        a.grid(alpha=0.3)
    fig.suptitle(title or f"{run.name} ({run.type})")
    return fig


def comparison(result, *, u_unit: str = "V", title: Optional[str] = None) -> Figure:
    """Every run of a snarc.Result overlaid: tracking error (mrad, left) and command (right),
    one row per joint."""
    runs = list(result)
    if not runs or np.asarray(runs[0].t).size == 0:
        raise ValueError("comparison: no recorded series")
    n = runs[0].joints
    fig = Figure(figsize=(11, 2.6 * n + 1), layout="constrained")
    ax = np.atleast_2d(fig.subplots(n, 2, sharex=True, squeeze=False))
    for r in runs:
        t, e, u = np.asarray(r.t), np.asarray(r.e), np.asarray(r.u_cmd)
        for j in range(n):
            ax[j, 0].plot(t, e[:, j] * 1e3, lw=0.8, label=r.name)
            ax[j, 1].plot(t, u[:, j], lw=0.8, label=r.name)
    for j in range(n):
        ax[j, 0].set_ylabel(f"e_{j + 1} [mrad]")
        ax[j, 1].set_ylabel(f"u_{j + 1} [{u_unit}]")
        for a in ax[j]:
            a.grid(alpha=0.3)
    ax[0, 0].legend(loc="best", fontsize=8)
    ax[-1, 0].set_xlabel("t [s]")
    ax[-1, 1].set_xlabel("t [s]")
    fig.suptitle(title or f"{result.scenario.name}: controllers compared")
    return fig


_INDEX_UNITS = {"rms_e": ("mrad", 1e3), "e_M": ("mrad", 1e3), "e_f": ("mrad", 1e3), "rms_u": ("V", 1.0),
                "u_peak": ("V", 1.0), "u_peak_applied": ("V", 1.0), "frac_at_limit": ("1", 1.0),
                "tv_per_s": ("V/s", 1.0)}


def montecarlo_histogram(mc, index: Union[str, Sequence[str]] = ("rms_e", "e_f"), *, bins: int = 20,
                         title: Optional[str] = None) -> Figure:
    """Histograms over the draws of a snarc.MonteCarloResult: one row per index, one column per
    joint, every controller overlaid. Errors in mrad, commands in V."""
    names = [index] if isinstance(index, str) else list(index)
    ctls = list(mc.per_run)
    n = mc.scenario.joints
    fig = Figure(figsize=(5 * n, 3.2 * len(names) + 0.8), layout="constrained")
    ax = fig.subplots(len(names), n, squeeze=False)
    for i, name in enumerate(names):
        if name not in _INDEX_UNITS:
            raise ValueError(f"index: found {name!r}, allowed one of {', '.join(_INDEX_UNITS)}")
        unit, scale = _INDEX_UNITS[name]
        for j in range(n):
            vals = [np.asarray(mc.per_run[c][name])[:, j] * scale for c in ctls]
            lo = min(v.min() for v in vals)
            hi = max(v.max() for v in vals)
            edges = np.linspace(lo, hi if hi > lo else lo + 1e-12, bins + 1)
            for c, v in zip(ctls, vals):
                ax[i, j].hist(v, bins=edges, alpha=0.5, label=c)
            ax[i, j].set_xlabel(f"{name}, joint {j + 1} [{unit}]")
            ax[i, j].set_ylabel("runs")
    ax[0, 0].legend(loc="best", fontsize=8)
    fig.suptitle(title or f"{mc.scenario.name}: Monte Carlo, {mc.runs} runs (seed {mc.seed})")
    return fig


def sweep_heatmap(sw, index: str = "e_f", *, joint: int = 0, stat: str = "mean",
                  controllers: Optional[Sequence[str]] = None, title: Optional[str] = None) -> Figure:
    """Heat maps of one index of a snarc.SweepResult over its first two axes (x: the first, y:
    the second; further axes at their first value), one panel per controller (default: all),
    a shared colour scale. Errors in mrad, commands in V; NaN cells (not built) left blank."""
    if len(sw.axes) < 2:
        raise ValueError(f"sweep_heatmap: needs two swept axes, the sweep has {len(sw.axes)}")
    if index not in ("rms_e", "rms_u", "e_M", "e_f", "u_peak"):
        raise ValueError(f"index: found {index!r}, allowed one of rms_e, rms_u, e_M, e_f, u_peak")
    unit, scale = _INDEX_UNITS[index]
    names = list(controllers) if controllers is not None else list(sw.controllers)
    rest = (0,) * (len(sw.axes) - 2)
    grids = [sw.grid(index, c, joint=joint, stat=stat)[(slice(None), slice(None)) + rest] * scale for c in names]
    finite = [g[np.isfinite(g)] for g in grids]
    lo = min((f.min() for f in finite if f.size), default=0.0)
    hi = max((f.max() for f in finite if f.size), default=1.0)
    (xp, xv), (yp, yv) = sw.axes[0], sw.axes[1]
    cols = min(len(names), 4)
    rows = (len(names) + cols - 1) // cols
    fig = Figure(figsize=(4.2 * cols + 1, 3.6 * rows + 0.8), layout="constrained")
    ax = fig.subplots(rows, cols, squeeze=False)
    im = None
    for k, (c, g) in enumerate(zip(names, grids)):
        a = ax[k // cols, k % cols]
        im = a.pcolormesh(np.arange(len(xv) + 1) - 0.5, np.arange(len(yv) + 1) - 0.5, g.T, vmin=lo, vmax=hi,
                          shading="flat")
        a.set_xticks(range(len(xv)), [f"{v:.4g}" for v in xv])
        a.set_yticks(range(len(yv)), [f"{v:.4g}" for v in yv])
        a.set_xlabel(xp)
        a.set_ylabel(yp)
        a.set_title(c)
    for k in range(len(names), rows * cols):
        ax[k // cols, k % cols].set_visible(False)
    fig.colorbar(im, ax=ax, label=f"{index} ({stat}), joint {joint + 1} [{unit}]")
    fig.suptitle(title or f"{sw.scenario.name}: sweep of {index}")
    return fig
