"""snarc.load_scenario / simulate / montecarlo: the CLI's results and the CLI's messages."""
import json
import os
import subprocess

import numpy as np
import pytest

import snarc

SETS = ["timing.duration=3", "timing.final_window=1"]


def cli_run(cli, args, tmp_path):
    out = tmp_path / "out"
    # Figures skipped (no gnuplot on PATH): the files compared do not depend on them.
    p = subprocess.run([cli, *args, "-o", str(out)], capture_output=True, text=True, env={"PATH": "/nonexistent"})
    return p, out


def sets_args(sets):
    return [a for s in sets for a in ("--set", s)]


def test_simulate_indices_equal_snarc_run(cli, tmp_path):
    p, out = cli_run(cli, ["run", "builtin:paper_scara", *sets_args(SETS)], tmp_path)
    assert p.returncode == 0, p.stderr
    want = json.loads((out / "indices.json").read_text())
    got = snarc.simulate(snarc.load_scenario("builtin:paper_scara", SETS))
    assert got.indices == want
    assert got.indices_json() == (out / "indices.json").read_text()
    # The default files (csv.gz, each column at its resolution: 1e-9 rad and m) read back with
    # the one reference joined, for every controller.
    for run in got:
        s = snarc.read_series(out / f"series_{run.name}.csv.gz")
        assert np.abs(s["q_d"] - run.q_d).max() <= 5e-10 + 1e-15
        assert np.abs(s["p_d"] - run.p_d).max() <= 5e-10 + 1e-15
        assert np.abs(s["e"] - run.e).max() <= 5e-10 + 1e-15


def test_one_controller_and_series_equal_csv(cli, tmp_path, source_dir):
    path = os.path.join(source_dir, "scenarios", "paper_scara.yaml")
    # Plain CSV with shortest round-trip numbers: the text series_csv() gives (the CLI's
    # default is csv.gz at each column's resolution, docs/outputs.md).
    p, out = cli_run(cli, ["run", path, "--controller", "pd", "--series-format", "csv", "--series-precision", "exact",
                           *sets_args(SETS)], tmp_path)
    assert p.returncode == 0, p.stderr
    r = snarc.simulate(snarc.load_scenario(path, SETS), "pd")
    assert [x.name for x in r] == ["pd"]
    assert r.indices == json.loads((out / "indices.json").read_text())
    csv = (out / "series_pd.csv").read_text()
    assert r["pd"].series_csv() == csv
    assert r["pd"].reference_csv() == (out / "reference.csv").read_text()
    assert "q_d_1[rad]" not in csv.splitlines()[0]  # the reference is written once, beside
    # The arrays are the CSV's columns (same names, same units), the reference joined on t.
    got = snarc.read_series(out / "series_pd.csv")
    run = r["pd"]
    assert run.q.shape == (3000, 2) and run.t.shape == (3000,) and run.p.shape == (3000, 2)
    for name in ["t", "q", "q_d", "e", "q_meas", "u_cmd", "u_applied", "p", "p_d"]:
        assert got[name].shape == run[name].shape, name
        assert np.allclose(got[name], run[name], rtol=1e-12, atol=0), name
    assert np.isnan(got["alpha"]).all() and np.isnan(run.alpha).all()  # a baseline has no adaptive estimates
    assert not run.q.flags.writeable
    # Without its reference file the join is refused, not silently left out.
    alone = tmp_path / "alone"
    alone.mkdir()
    (alone / "series_pd.csv").write_text(csv)
    with pytest.raises(FileNotFoundError, match="reference"):
        snarc.read_series(alone / "series_pd.csv")
    assert "q_d" not in snarc.read_series(alone / "series_pd.csv", reference=False)


def test_record_series_false_keeps_indices():
    s = snarc.load_scenario("builtin:paper_scara", SETS)
    a = snarc.simulate(s, "eq29")
    b = snarc.simulate(s, "eq29", record_series=False)
    assert a.indices == b.indices
    assert b[0].t.shape == (0,) and b[0].q.shape == (0, 2)


def test_progress_callback():
    seen = []
    snarc.simulate(snarc.load_scenario("builtin:paper_scara", SETS), 0, progress=seen.append)
    assert seen[-1] == 1.0 and len(seen) > 10 and all(0 <= f <= 1 for f in seen)


def test_progress_exception_propagates():
    def boom(_):
        raise RuntimeError("stop here")
    with pytest.raises(RuntimeError, match="stop here"):
        snarc.simulate(snarc.load_scenario("builtin:paper_scara", SETS), 0, progress=boom)


def test_show_equals_snarc_show(cli):
    want = subprocess.run([cli, "show", "builtin:paper_scara", "--set", "controllers[0].kd=20"],
                          capture_output=True, text=True, check=True).stdout
    s = snarc.load_scenario("builtin:paper_scara", ["controllers[0].kd=20"])
    assert s.show() == want
    d = s.to_dict()
    assert d["controllers"][0]["kd"] == 20
    # The dump loads back to the same scenario.
    assert snarc.load_scenario(s.show()).show() == want


def cli_error(cli, args):
    p = subprocess.run([cli, *args], capture_output=True, text=True)
    assert p.returncode == 2, p
    assert p.stderr.startswith("error: ")
    return p.stderr.splitlines()[0][len("error: "):]


@pytest.mark.parametrize("make", [
    lambda d: ("nope.yaml", []),
    lambda d: (d("timing: {duration: [1\n"), []),
    lambda d: (d("timing:\n  duration: 60\n  sample_period: 0\n"), []),
    lambda d: (d("nonsense_key: 1\n"), []),
    lambda d: ("builtin:paper_scara", ["timing.duration=-1"]),
    lambda d: ("builtin:paper_scara", ["controllers[7].kd=1"]),
    lambda d: ("builtin:paper_scara", ["controllers[0].Lambda=[0.3, 0.3]"]),
    lambda d: ("builtin:nothing", []),
])
def test_bad_scenarios_same_message_as_cli(cli, tmp_path, make):
    def write(text):
        p = tmp_path / "bad.yaml"
        p.write_text(text)
        return str(p)
    source, sets = make(write)
    msg = cli_error(cli, ["show", source, *sets_args(sets)])
    with pytest.raises(ValueError) as e:
        snarc.load_scenario(source, sets)
    assert isinstance(e.value, snarc.ScenarioError)
    assert str(e.value) == msg


def test_bad_scenario_as_text():
    with pytest.raises(snarc.ScenarioError, match="<text>:2: malformed YAML"):
        snarc.load_scenario("timing: {duration: [1\n")
    with pytest.raises(TypeError):
        snarc.load_scenario(42)
    with pytest.raises(TypeError):
        snarc.load_scenario("builtin:paper_scara", [1])


def test_unknown_controller_same_message_as_cli(cli):
    msg = cli_error(cli, ["run", "builtin:paper_scara", "--controller", "zz"])
    with pytest.raises(ValueError) as e:
        snarc.simulate(snarc.load_scenario("builtin:paper_scara"), "zz")
    assert str(e.value) == msg


def test_montecarlo_equals_cli(cli, tmp_path):
    sets = ["timing.duration=3", "timing.final_window=1", "uncertainty.mass=0.2"]
    s = snarc.load_scenario("builtin:paper_scara", sets)
    p = subprocess.run([cli, "montecarlo", "builtin:paper_scara", "--runs", "3", "--seed", "5", "--threads", "2",
                        *sets_args(sets), "-o", str(tmp_path / "mc")], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    calls = []
    mc = snarc.montecarlo(s, 3, seed=5, threads=1, progress=lambda d, t: calls.append((d, t)))
    assert mc.summary == json.loads((tmp_path / "mc" / "montecarlo.json").read_text())
    assert mc.csv == (tmp_path / "mc" / "montecarlo.csv").read_text()
    assert mc.table == (tmp_path / "mc" / "montecarlo.md").read_text()
    assert calls and calls[-1] == (3, 3)
    name = s.controllers[0]
    assert mc.per_run[name]["rms_e"].shape == (3, 2)
    assert mc.per_run[name]["completed"].all()


@pytest.mark.parametrize("kw,msg", [({"runs": 0}, "runs: found 0"), ({"runs": 2, "seed": -1}, "seed: found -1"),
                                    ({"runs": 2, "threads": -2}, "threads: found -2")])
def test_montecarlo_bad_arguments(kw, msg):
    with pytest.raises(ValueError, match=msg):
        snarc.montecarlo(snarc.load_scenario("builtin:paper_scara", SETS), **kw)


def test_result_save_never_overwrites(tmp_path):
    r = snarc.simulate(snarc.load_scenario("builtin:paper_scara", SETS), "pd")
    files = r.save(tmp_path)
    assert sorted(os.path.basename(f) for f in files) == ["indices.json", "reference.csv", "series_pd.csv"]
    with pytest.raises(FileExistsError):
        r.save(tmp_path)


def test_plant_steps_like_the_simulator():
    s = snarc.load_scenario("builtin:paper_scara", SETS)
    plant = snarc.Plant(s)
    run = snarc.simulate(s, "pd")[0]
    plant.reset(np.ascontiguousarray(run.q[0]), np.zeros(2))
    for k in range(200):
        assert np.array_equal(plant.q, run.q[k]), k
        plant.advance(run.t[k], s.sample_period, np.ascontiguousarray(run.u_applied[k]))
    with pytest.raises(ValueError, match=r"u: shape \(3,\)"):
        plant.advance(0.2, 1e-3, np.zeros(3))
