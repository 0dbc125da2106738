"""snarc.sweep / snarc.tune (and montecarlo's progress): the CLI's results and messages, the
GIL released, exceptions raised in a progress callback propagated without harm."""
import json
import subprocess
import threading

import numpy as np
import pytest

import snarc

SHORT = ["timing.duration=0.3", "timing.final_window=0.1"]
GRIDS = ["trajectory.omega=[0.5,1.5]", "plant.joints[0].motor.u_max=[30]"]
TUNE_SETS = ["timing.duration=1", "timing.final_window=0.5"]
TUNE_ARGS = dict(evals=3, draws=1, holdout=1, threads=1)


def sets_args(sets):
    return [a for s in sets for a in ("--set", s)]


def run(cli, args):
    # No gnuplot on PATH: figures are skipped, the files compared do not depend on them.
    return subprocess.run([cli, *args], capture_output=True, text=True, env={"PATH": "/nonexistent"})


def test_sweep_equals_cli(cli, tmp_path):
    p = run(cli, ["sweep", "builtin:paper_scara", *sets_args(SHORT), *[a for g in GRIDS for a in ("--grid", g)],
                  "--threads", "2", "-o", str(tmp_path / "sw")])
    assert p.returncode == 0, p.stderr
    calls = []
    r = snarc.sweep("builtin:paper_scara", GRIDS, overrides=SHORT, threads=1, progress=lambda d, t: calls.append((d, t)))
    assert r.csv == (tmp_path / "sw" / "sweep.csv").read_text()
    assert r.table == (tmp_path / "sw" / "sweep.md").read_text()
    assert r.summary == json.loads((tmp_path / "sw" / "sweep.json").read_text())
    assert calls and calls[-1] == (2, 2)
    assert r.failed == 0 and r.shape == (2, 1)
    assert [a for a, _ in r.axes] == ["trajectory.omega", "plant.joints[0].motor.u_max"]
    g = r.grid("e_f", joint=1, stat="mean")
    assert g.shape == (2, 1)
    row = next(x for x in r.summary["rows"] if x["index"] == [1, 0] and x["controller"] == r.controllers[0])
    assert g[1, 0] == row["joints"][1]["e_f"]["mean"]


@pytest.mark.parametrize("grid", ["trajectory.omega=2:1:3", "trajectory.nosuch=[1]", "trajectory.omega=[a]",
                                  "trajectory.omega"])
def test_sweep_bad_grid_same_message_as_cli(cli, grid):
    p = run(cli, ["sweep", "builtin:paper_scara", *sets_args(SHORT), "--grid", grid])
    assert p.returncode == 2
    with pytest.raises(ValueError) as e:
        snarc.sweep("builtin:paper_scara", [grid], overrides=SHORT)
    assert f"error: {e.value}\n" in p.stderr


def test_sweep_bad_arguments():
    with pytest.raises(ValueError, match="at least one --grid"):
        snarc.sweep(None, [])
    with pytest.raises(ValueError, match="draws: found -1"):
        snarc.sweep(None, GRIDS, draws=-1)
    with pytest.raises(TypeError, match="grids: expected strings"):
        snarc.sweep(None, [1.5])
    with pytest.raises(ValueError, match="more than the maximum 10000"):
        snarc.sweep(None, ["trajectory.omega=0.5:2:101", "plant.joints[0].motor.u_max=10:30:100"])


def test_tune_equals_cli(cli, tmp_path):
    out = tmp_path / "tu"
    p = run(cli, ["tune", "builtin:paper_scara", *sets_args(TUNE_SETS), "--evals", "3", "--draws", "1",
                  "--holdout", "1", "--threads", "1", "-o", str(out)])
    assert p.returncode == 0, p.stderr
    calls = []
    s = snarc.load_scenario("builtin:paper_scara", TUNE_SETS)
    r = snarc.tune(s, progress=lambda *a: calls.append(a), **TUNE_ARGS)
    assert r.history_csv == (out / "history.csv").read_text()
    assert r.table == (out / "table.md").read_text()
    assert r.tuned.show() == (out / "tuned.yaml").read_text()
    want = json.loads((out / "tune.json").read_text())
    for k in ("wall_s", "cpu_s", "elapsed_at_s"):  # wall clock: differ run to run
        want.pop(k), r.summary.pop(k)
    assert r.summary == want
    assert [c[:2] for c in calls] == [(1, 3), (2, 3), (3, 3)]
    h = r.history
    assert h["values"].shape == (3, len(r.names)) and h["objective"].shape == (3,)
    assert h["objective"][r.best_index] == h["best_objective"][-1] == min(h["objective"])
    assert r.best == dict(zip(r.names, h["values"][r.best_index]))


@pytest.mark.parametrize("kw,flag", [({"fix": ["kd"]}, ["--fix", "kd"]), ({"fix": {"nosuch": 3}}, ["--fix", "nosuch=3"]),
                                     ({"bound": {"kd": (50, 1)}}, ["--bound", "kd=50:1"]),
                                     ({"margin": 3.0}, ["--margin", "3"]),
                                     ({"tie": ["K1", "gamma_alpha"]}, ["--tie", "K1,gamma_alpha"])])
def test_tune_bad_options_same_message_as_cli(cli, tmp_path, kw, flag):
    p = run(cli, ["tune", "builtin:paper_scara", *sets_args(TUNE_SETS), *flag, "-o", str(tmp_path / "x")])
    assert p.returncode == 2
    with pytest.raises(ValueError) as e:
        snarc.tune(snarc.load_scenario("builtin:paper_scara", TUNE_SETS), **kw)
    assert f"error: {e.value}\n" in p.stderr
    assert not (tmp_path / "x").exists()


def test_tune_bad_choice_and_types():
    s = snarc.load_scenario("builtin:paper_scara", TUNE_SETS)
    with pytest.raises(ValueError, match="--robust: found 'zz', allowed mean or worst"):
        snarc.tune(s, robust="zz")
    with pytest.raises(ValueError, match="evals: found 0"):
        snarc.tune(s, evals=0)
    with pytest.raises(TypeError, match="draws: expected an integer"):
        snarc.tune(s, draws=1.5)


class Boom(Exception):
    pass


def boom(*_):
    raise Boom("from the callback")


@pytest.mark.parametrize("call", [
    lambda: snarc.sweep(None, ["trajectory.omega=[1]"], draws=20, overrides=SHORT, threads=2, progress=boom),
    lambda: snarc.montecarlo(snarc.load_scenario(None, SHORT), 40, threads=2, progress=boom),
    lambda: snarc.tune(snarc.load_scenario(None, TUNE_SETS), progress=boom, **TUNE_ARGS),
])
def test_progress_exception_propagates(call):
    with pytest.raises(Boom, match="from the callback"):
        call()
    # The interpreter and the module are fine afterwards.
    assert snarc.sweep(None, ["trajectory.omega=[1]"], overrides=SHORT, threads=1).failed == 0


def test_sweep_releases_the_gil():
    ticks = []
    done = threading.Event()

    def count():
        while not done.is_set():
            ticks.append(1)
            done.wait(0.005)

    t = threading.Thread(target=count)
    t.start()
    try:
        snarc.sweep(None, ["trajectory.omega=[0.5,1.5]"], overrides=SHORT, threads=1)
    finally:
        done.set()
        t.join()
    assert len(ticks) > 5
