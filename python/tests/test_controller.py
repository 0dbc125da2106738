"""snarc.Controller: bit-identical to the C++ core, and every bad argument a clean exception."""
import subprocess

import numpy as np
import pytest

import snarc


def reference(exe, scalar, n, l, steps):
    """Inputs and commands of the C++ core, exactly (hex floats)."""
    out = subprocess.run([exe, scalar, str(n), str(l), str(steps)], check=True, capture_output=True, text=True).stdout
    rows = [[float.fromhex(x) for x in line.split()] for line in out.splitlines()]
    return np.array(rows)


def same_params_controller(scalar, n, l):
    """The helper's parameters: core defaults, centres ((7k + 3j) mod 11 - 5) / 5, width 0.7, gain 0.5."""
    k = np.arange(l)[:, None]
    j = np.arange(3 * n)[None, :]
    centres = ((7 * k + 3 * j) % 11 - 5) / 5.0
    c = snarc.Controller(n, l, scalar, network={"centres": centres, "width": 0.7, "gain": 0.5})
    c.configure()
    return c


@pytest.mark.parametrize("scalar", ["float64", "float32"])
@pytest.mark.parametrize("n,l", [(2, 32), (6, 16)])
def test_bit_identical_to_cpp(reference_exe, scalar, n, l):
    ref = reference(reference_exe, scalar, n, l, 3000)
    dt = np.float32 if scalar == "float32" else np.float64
    c = same_params_controller(scalar, n, l)
    c.reset(np.zeros(n, dt))
    us = []
    for row in ref:
        v = row[2:].astype(dt)
        q, q_d, qd_d, qdd_d = (np.ascontiguousarray(v[i * n:(i + 1) * n]) for i in range(4))
        us.append(c.step(float(row[0]), float(row[1]), q, q_d, qd_d, qdd_d))
    u = np.array(us)
    assert u.dtype == dt
    want = ref[:, 2 + 4 * n:].astype(dt)
    # Not a tolerance: every bit equal (the commands move, so this is not vacuous).
    assert np.ptp(want) > 1.0
    assert np.array_equal(u.view(np.uint64 if dt == np.float64 else np.uint32),
                          want.view(np.uint64 if dt == np.float64 else np.uint32))


def test_out_argument_and_terms():
    c = same_params_controller("float64", 2, 32)
    c.reset(np.zeros(2))
    out = np.empty(2)
    z = np.zeros(2)
    r = c.step(0.0, 1e-3, np.array([0.01, -0.02]), z, z, z, out=out)
    assert r is out
    t = c.terms
    assert set(t) >= {"e", "z", "q_hat", "q_hat_dot", "r_hat", "u_feedback", "u_network", "u_robust",
                      "u_unclamped", "w_row_norm", "alpha_hat", "sigma_norm", "gamma_d"}
    assert np.allclose(t["u_feedback"] + t["u_network"] + t["u_robust"], t["u_unclamped"])
    assert np.array_equal(t["e"], [0.01, -0.02])
    assert c.counters["steps"] == 1


def test_certificate_and_params_round_trip():
    c = same_params_controller("float64", 2, 32)
    cert = c.certificate()
    assert cert["bounded"] and cert["within_limit"]
    assert np.allclose(cert["bound"], cert["feedback"] + cert["network"] + cert["robust"])
    d = snarc.Controller(2, 32, **c.params)
    d.configure()
    for k, v in c.params.items():
        if isinstance(v, np.ndarray):
            assert np.array_equal(v, d.params[k]), k


def test_from_scenario_matches_simulator_command():
    # The scenario's controller, fed what the simulated controller saw, commands what it commanded.
    s = snarc.load_scenario("builtin:paper_scara", ["timing.duration=3", "timing.final_window=1"])
    run = snarc.simulate(s, "eq29")[0]
    c = snarc.Controller.from_scenario(s, "eq29")
    assert (c.n_joints, c.neurons) == (2, 32)
    c.reset(np.ascontiguousarray(run.q_meas[0]))
    ref = snarc.Reference(s)
    assert all(np.array_equal(a, b) for a, b in zip(ref(0.25), s.reference(0.25)))
    for k in range(2000):
        t = run.t[k]
        q_d, qd_d, qdd_d = ref(t)
        u = c.step(t, s.sample_period, np.ascontiguousarray(run.q_meas[k]), q_d, qd_d, qdd_d)
        assert np.array_equal(u, run.u_cmd[k]), k
    c32 = snarc.Controller.from_scenario(s, "eq29", scalar="float32")
    assert c32.scalar == "float32" and c32.configured


def test_kd_per_joint():
    # kd: a number for every joint or one per joint, returned per joint; a scenario's list
    # reaches the controller, and the two joints' gains act separately.
    assert np.array_equal(snarc.Controller(2, 32, kd=25).params["kd"], [25, 25])
    assert np.array_equal(snarc.Controller(2, 32, kd=[20, 35]).params["kd"], [20, 35])
    with pytest.raises(ValueError, match=r"kd: shape \(3,\), expected a number or \(2,\)"):
        snarc.Controller(2, 32, kd=[1, 2, 3])
    c = snarc.Controller(2, 32, kd=[20, -1])
    with pytest.raises(ValueError, match="gain must be finite and positive"):
        c.configure()
    s = snarc.load_scenario("builtin:paper_scara", ["timing.duration=1", "timing.final_window=0.5",
                                                    "controllers[eq29].kd=[20, 35]"])
    assert s.to_dict()["controllers"][0]["kd"] == [20, 35]
    c = snarc.Controller.from_scenario(s, "eq29")
    assert np.array_equal(c.params["kd"], [20, 35])
    run = snarc.simulate(s, "eq29")[0]
    c.reset(np.ascontiguousarray(run.q_meas[0]))
    ref = snarc.Reference(s)
    for k in range(200):
        q_d, qd_d, qdd_d = ref(run.t[k])
        u = c.step(run.t[k], s.sample_period, np.ascontiguousarray(run.q_meas[k]), q_d, qd_d, qdd_d)
        assert np.array_equal(u, run.u_cmd[k]), k


def test_from_scenario_rejects_baselines():
    s = snarc.load_scenario("builtin:paper_scara")
    with pytest.raises(ValueError, match=r"controllers\[3\] \(pd\): not the paper's controller"):
        snarc.Controller.from_scenario(s, "pd")
    with pytest.raises(ValueError, match="--controller: found 'zz', allowed one of eq29"):
        snarc.Controller.from_scenario(s, "zz")


def test_compiled_sizes_are_the_simulator_table():
    # src/sim/dispatch.hpp: N = 1..8, l in 16..256.
    assert snarc.joint_counts == list(range(1, 9))
    assert snarc.capacities == [16, 32, 64, 128, 256]
    for n in snarc.joint_counts:
        c = snarc.Controller(n, 16)
        c.configure()
        c.reset(np.zeros(n))
        assert c.step(0.0, 1e-3, np.full(n, 0.01), np.zeros(n), np.zeros(n), np.zeros(n)).shape == (n,)


@pytest.mark.parametrize("n", [0, 9, 12])
def test_joint_count_outside_set(n):
    with pytest.raises(ValueError, match=r"n_joints: found %d, allowed one of 1, 2, 3, 4, 5, 6, 7, 8 \(the compiled" % n):
        snarc.Controller(n, 32)


@pytest.mark.parametrize("l", [0, 8, 33, 512])
def test_capacity_outside_set(l):
    with pytest.raises(ValueError, match=r"neurons: found %d, allowed one of 16, 32, 64, 128, 256" % l):
        snarc.Controller(2, l)


def test_bad_scalar_and_params():
    with pytest.raises(ValueError, match="scalar: found 'int8'"):
        snarc.Controller(2, 32, "int8")
    with pytest.raises(TypeError, match="unknown parameter 'lambda_'"):
        snarc.Controller(2, 32, lambda_=3)
    with pytest.raises(ValueError, match=r"Lambda: shape \(3,\), expected a number or \(2,\)"):
        snarc.Controller(2, 32, Lambda=[1, 2, 3])
    with pytest.raises(TypeError, match="kd: expected numbers"):
        snarc.Controller(2, 32, kd="fast")
    with pytest.raises(ValueError, match="error_sat.kind: found 'sigmoid'"):
        snarc.Controller(2, 32, error_sat={"kind": "sigmoid"})
    with pytest.raises(ValueError, match=r"network.centres: shape \(40, 6\)"):
        snarc.Controller(2, 32, network={"centres": np.zeros((40, 6))})


@pytest.mark.parametrize("kw,msg", [
    ({"Lambda": -1.0}, "gain must be finite and positive"),
    ({"Lambda": 0.4}, r"gain condition \(26\) violated"),
    ({"kd": float("nan")}, "gain must be finite and positive"),
    ({"control_sat": {"M": 30.0, "L": 10.0}}, "certified output bound exceeds the actuator limit"),
    ({"error_sat": {"M": 0.5, "L": 0.6}}, r"eq. \(29\) saturation needs 0 < L < M"),
    ({"alpha0": 2.0}, "projection bounds"),
])
def test_configure_reports_validate_message(kw, msg):
    c = snarc.Controller(2, 32, **kw)
    with pytest.raises(ValueError, match=msg):
        c.configure()
    assert not c.configured


def test_reset_before_configure():
    with pytest.raises(ValueError, match="configure"):
        snarc.Controller(2, 32).reset(np.zeros(2))


def good():
    c = same_params_controller("float64", 2, 32)
    c.reset(np.zeros(2))
    return c


Z = np.zeros(2)


def test_step_wrong_shapes_dtypes_layouts():
    c = good()
    with pytest.raises(TypeError, match="q: expected a numpy.ndarray of dtype float64, got list"):
        c.step(0.0, 1e-3, [0.0, 0.0], Z, Z, Z)
    with pytest.raises(TypeError, match="q_d: dtype float32, expected float64"):
        c.step(0.0, 1e-3, Z, np.zeros(2, np.float32), Z, Z)
    with pytest.raises(TypeError, match="qd_d: dtype int64"):
        c.step(0.0, 1e-3, Z, Z, np.zeros(2, np.int64), Z)
    with pytest.raises(ValueError, match=r"qdd_d: shape \(3,\), expected \(2,\)"):
        c.step(0.0, 1e-3, Z, Z, Z, np.zeros(3))
    with pytest.raises(ValueError, match=r"q: shape \(2, 1\), expected \(2,\)"):
        c.step(0.0, 1e-3, np.zeros((2, 1)), Z, Z, Z)
    with pytest.raises(ValueError, match="q: array is not contiguous"):
        c.step(0.0, 1e-3, np.zeros(4)[::2], Z, Z, Z)
    with pytest.raises(TypeError, match="q: dtype >f8, expected float64"):
        c.step(0.0, 1e-3, Z.astype(">f8"), Z, Z, Z)
    with pytest.raises(TypeError):
        c.step("now", 1e-3, Z, Z, Z, Z)
    with pytest.raises(ValueError, match="out: array is read-only"):
        ro = np.zeros(2)
        ro.flags.writeable = False
        c.step(0.0, 1e-3, Z, Z, Z, Z, out=ro)
    # Nothing above reached the core.
    assert c.counters["steps"] == 0 and c.counters["rejected"] == 0
    c32 = snarc.Controller(2, 32, "float32")
    c32.configure()
    c32.reset(np.zeros(2, np.float32))
    with pytest.raises(TypeError, match="q: dtype float64, expected float32"):
        c32.step(0.0, 1e-3, Z, Z, Z, Z)


def test_step_rejected_samples_hold_like_the_core():
    c = good()
    u0 = c.step(0.0, 1e-3, np.array([0.05, 0.0]), Z, Z, Z).copy()
    with pytest.raises(snarc.SampleRejected, match=r"non-finite input \(NaN or Inf\)"):
        c.step(0.001, 1e-3, np.array([np.nan, 0.0]), Z, Z, Z)
    assert np.array_equal(c.last_u, u0)
    assert c.counters["rejected"] == 1 and c.last_status == -202
    with pytest.raises(ValueError, match="sample period Ts must be finite and > 0"):
        c.step(0.001, 0.0, Z, Z, Z, Z)
    with pytest.raises(ValueError, match="time went backwards"):
        c.step(-1.0, 1e-3, Z, Z, Z, Z)
    with pytest.raises(ValueError, match="measurement jumped"):
        c.step(0.002, 1e-3, np.array([3.0, 0.0]), Z, Z, Z)
    with pytest.raises(ValueError, match="above input_limit"):
        c.step(0.002, 1e-3, Z, np.array([1e6, 0.0]), Z, Z)
    # A good sample resumes.
    c.step(0.003, 1e-3, Z, Z, Z, Z)
    assert c.counters["steps"] == 2
