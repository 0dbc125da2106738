"""snarc.plot returns Matplotlib figures with the panels it promises (headless)."""
import matplotlib

matplotlib.use("Agg")

import pytest  # noqa: E402

import snarc  # noqa: E402
import snarc.plot  # noqa: E402


@pytest.fixture(scope="module")
def result():
    return snarc.simulate(snarc.load_scenario("builtin:paper_scara", ["timing.duration=3", "timing.final_window=1"]), None)


def test_run_figure(result, tmp_path):
    fig = snarc.plot.run_figure(result["eq29"])
    assert len(fig.axes) == 4
    assert [a.get_title()[:3] for a in fig.axes] == ["(a)", "(b)", "(c)", "(d)"]
    fig.savefig(tmp_path / "f.png")
    assert (tmp_path / "f.png").stat().st_size > 10000


def test_comparison(result):
    fig = snarc.plot.comparison(result)
    assert len(fig.axes) == 4
    assert len(fig.axes[0].lines) == len(result)


def test_montecarlo_histogram():
    mc = snarc.montecarlo(snarc.load_scenario("builtin:paper_scara", ["timing.duration=3", "timing.final_window=1", "uncertainty.mass=0.2"]),
                          3, threads=1)
    fig = snarc.plot.montecarlo_histogram(mc, ["rms_e", "u_peak"])
    assert len(fig.axes) == 4
    with pytest.raises(ValueError, match="index: found 'nope'"):
        snarc.plot.montecarlo_histogram(mc, "nope")


def test_run_without_series(result):
    r = snarc.simulate(result.scenario, "pd", record_series=False)
    with pytest.raises(ValueError, match="no recorded series"):
        snarc.plot.run_figure(r[0])


def test_sweep_heatmap(tmp_path):
    sw = snarc.sweep(None, ["trajectory.omega=[0.5,1.5]", "plant.joints[0].motor.u_max=[24,30]"],
                     overrides=["timing.duration=0.3", "timing.final_window=0.1"], threads=1)
    fig = snarc.plot.sweep_heatmap(sw, "e_f", controllers=["eq29", "pd"])
    assert [a.get_title() for a in fig.axes[:2]] == ["eq29", "pd"]
    assert fig.axes[0].get_xlabel() == "trajectory.omega"
    fig.savefig(tmp_path / "h.png")
    with pytest.raises(ValueError, match="index: found 'nope'"):
        snarc.plot.sweep_heatmap(sw, "nope")
