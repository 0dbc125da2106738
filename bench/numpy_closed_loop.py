"""The 20 s paper closed loop (builtin:paper_scara, controller eq29) in plain NumPy beside snarc
(issue 17; not run in CI):
  PYTHONPATH=build/release/python /usr/bin/python3 bench/numpy_closed_loop.py build/release [repeats]

The NumPy loop is the simulator's loop (src/sim/run_n.inl) transcribed: encoder floor
quantisation, the reference (infinity path, analytic IK), the controller step (10)-(16)
(bench/numpy_step.py), output limit and 13-bit PWM, and the analytic SCARA (src/plant/arm2.cpp,
analytic_plant2.cpp: viscous damping, smooth tanh friction, geared DC motors with Lm = 0
quasi-static current, voltage clamp) by fixed-step RK4 at plant_step with the voltage held
over each sample (the scenario run with timing.integrator=rk4 and plant_step 1e-4 s, the
scenario files' integration before dopri5 became their default; snarc's own default is timed
beside it). Plant and controller numbers come from the scenario (snarc.load_scenario,
Controller.from_scenario: the network centres, widths, scaling and sups are designed by snarc
and are not timed). Timed: the reference for every sample (vectorised) and the whole loop.
1. Same loop: with PWM off and the encoder at 2^40 counts/rev (resolution 5.7e-12 rad) in both,
   max |dq| and |du| against snarc.simulate() over the 20 s; the same for the shipped scenario.
2. Times (shipped scenario, 20 s, alternating runs, medians): the NumPy loop (wall, CPU),
   snarc.simulate(scenario, "eq29", record_series=False) (check and construction included, the
   network design a cache hit in this process), `snarc run builtin:paper_scara --controller
   eq29 --set timing.duration=20` (no -o; the whole process: start, load, design, run, table;
   user+sys of the child process).
"""
import os
import resource
import statistics
import subprocess
import sys
import time

import numpy as np

import snarc

# The integration the NumPy loop transcribes (fixed-step RK4 at 1e-4 s), for both loops.
RK4 = ("timing.integrator=rk4", "timing.plant_step=0.0001")
from numpy_step import NumpyStep  # bench/numpy_step.py (the script's folder is on sys.path)

TWO_PI = 6.283185307179586476925286766559
DURATION = 20.0
SMOOTH = ["plant.pwm_bits=0", f"plant.joint_defaults.encoder.counts_per_rev={2 ** 40}"]


class NumpyPlant:
    """AnalyticPlant2 for a scara2 with motors, Lm = 0, smooth or no friction, no disturbance;
    state x = [q1, q2, qd1, qd2]; the C++ order of operations."""

    def __init__(self, sd):
        pl, arm = sd["plant"], {k: float(v) for k, v in sd["plant"]["arm"].items()}
        js = pl["joints"]
        if pl["kind"] != "scara2" or not pl["motors_enabled"] or len(js) != 2:
            raise ValueError("plant: transcribed for kind scara2 with motors_enabled, 2 joints")
        for j in js:
            dist = j["disturbance"]
            if float(j["motor"]["Lm"]) != 0 or j["friction"]["model"] not in ("smooth", "none") or \
                    float(dist["sin_amp"]) or float(dist["step_value"]) or float(dist["rand_std"]) or \
                    float(j["encoder"]["noise_std"]):
                raise ValueError("plant.joints: transcribed for Lm = 0, smooth/none friction, no disturbance, no noise")
        m = [{k: float(v) for k, v in j["motor"].items()} for j in js]
        fr = [{k: (v if k == "model" else float(v)) for k, v in j["friction"].items()} for j in js]
        f = lambda key: np.array([x[key] for x in m])  # noqa: E731
        self.a = arm["m1"] * arm["lc1"] * arm["lc1"] + arm["I1"] + arm["m2"] * (arm["l1"] * arm["l1"] + arm["lc2"] * arm["lc2"]) + arm["I2"]
        self.b = arm["m2"] * arm["l1"] * arm["lc2"]
        self.d = arm["m2"] * arm["lc2"] * arm["lc2"] + arm["I2"]
        self.jr = f("n") * f("n") * f("Jm")
        self.dtot = np.array([float(j["damping"]) for j in js]) + f("n") * f("n") * f("bm")
        self.kbn, self.R, self.ktl = f("Kb") * f("n"), f("R"), f("eta") * f("n") * f("Kt")
        self.u_max = f("u_max")
        on = np.array([x["model"] == "smooth" for x in fr])
        self.fc = np.where(on, [x["Fc"] for x in fr], 0.0)
        self.fs = np.where(on, [x["Fs"] for x in fr], 0.0)
        self.vs = np.array([x["v_stribeck"] for x in fr])
        self.v_eps = np.array([x["v_eps"] for x in fr])
        self.stribeck = bool(np.any(self.vs > 0))
        if sd["timing"].get("integrator", "rk4") != "rk4":
            raise ValueError("timing.integrator: the NumPy loop transcribes fixed-step RK4; run with timing.integrator=rk4")
        self.h_int = float(sd["timing"]["plant_step"])

    def deriv(self, x, u):
        qd = x[2:]
        c2, s2 = np.cos(x[1]), np.sin(x[1])
        m11, m12, m22 = self.a + 2.0 * self.b * c2 + self.jr[0], self.d + self.b * c2, self.d + self.jr[1]
        h = -self.b * s2
        cqd = np.array([h * qd[1] * qd[0] + h * (qd[0] + qd[1]) * qd[1], -h * qd[0] * qd[0]])
        tau = self.ktl * ((u - self.kbn * qd) / self.R)                   # tau_m = eta n Kt i, i quasi-static
        level = self.fc
        if self.stribeck:
            level = np.where(self.vs > 0, self.fc + (self.fs - self.fc) * np.exp(-(qd / np.where(self.vs > 0, self.vs, 1.0)) ** 2), self.fc)
        r = tau - cqd - self.dtot * qd - level * np.tanh(qd / self.v_eps)  # G = 0 (scara2), no disturbance
        det = m11 * m22 - m12 * m12
        return np.concatenate([qd, [(r[0] * m22 - m12 * r[1]) / det, (m11 * r[1] - r[0] * m12) / det]])

    def advance(self, x, h, u):
        u = np.clip(np.nan_to_num(u, nan=0.0), -self.u_max, self.u_max)
        nsub = round(h / self.h_int)
        dt = h / nsub
        hdt, dt6 = 0.5 * dt, dt / 6.0
        for _ in range(nsub):
            k1 = self.deriv(x, u)
            k2 = self.deriv(x + hdt * k1, u)
            k3 = self.deriv(x + hdt * k2, u)
            k4 = self.deriv(x + dt * k3, u)
            x = x + dt6 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
        return x


def reference(sd, t):
    """Infinity path (t_ramp = 0) and analytic IK, qd = J^-1 pd, qdd = J^-1 (pdd - Jdot qd),
    vectorised over the sample times t; arrays (K, 2)."""
    tr, arm = sd["trajectory"], sd["plant"]["arm"]
    if tr["kind"] != "infinity" or float(tr["t_ramp"]) != 0:
        raise ValueError("trajectory: transcribed for kind infinity with t_ramp 0")
    cx, cy, a, w = (float(tr[k]) for k in ("cx", "cy", "a", "omega"))
    l1, l2 = float(arm["l1"]), float(arm["l2"])
    th, thd, thdd = w * t, w * 1.0, w * 0.0
    s1, c1, s2, c2 = np.sin(th), np.cos(th), np.sin(2.0 * th), np.cos(2.0 * th)
    x, y = cx + a * s1, cy + a * s2
    pd = (a * c1 * thd, 2.0 * a * c2 * thd)
    pdd = (a * (c1 * thdd - s1 * thd * thd), 2.0 * a * (c2 * thdd - 2.0 * s2 * thd * thd))
    cq2 = (x * x + y * y - l1 * l1 - l2 * l2) / (2.0 * l1 * l2)
    sq2 = np.sqrt(1.0 - cq2 * cq2) * (1.0 if tr["elbow"] == "down" else -1.0)
    q2 = np.arctan2(sq2, cq2)
    q1 = np.arctan2(y, x) - np.arctan2(l2 * sq2, l1 + l2 * cq2)
    q12 = q1 + q2
    sa, ca, sb, cb = np.sin(q1), np.cos(q1), np.sin(q12), np.cos(q12)
    j00, j01, j10, j11 = -l1 * sa - l2 * sb, -l2 * sb, l1 * ca + l2 * cb, l2 * cb
    det = j00 * j11 - j01 * j10
    solve = lambda b0, b1: ((b0 * j11 - j01 * b1) / det, (j00 * b1 - b0 * j10) / det)  # noqa: E731
    v1, v2 = solve(*pd)
    w12 = v1 + v2
    d00, d01 = -l1 * ca * v1 - l2 * cb * w12, -l2 * cb * w12
    d10, d11 = -l1 * sa * v1 - l2 * sb * w12, -l2 * sb * w12
    a1, a2 = solve(pdd[0] - (d00 * v1 + d01 * v2), pdd[1] - (d10 * v1 + d11 * v2))
    return np.stack([q1, q2], 1), np.stack([v1, v2], 1), np.stack([a1, a2], 1)


class Setup:
    """What the loop needs from the scenario, prepared before timing."""

    def __init__(self, overrides=()):
        self.scenario = snarc.load_scenario("builtin:paper_scara", [f"timing.duration={DURATION:g}", *RK4, *overrides])
        self.sd = self.scenario.to_dict()
        spec = next(c for c in self.sd["controllers"] if c["name"] == "eq29")
        self.params = snarc.Controller.from_scenario(self.scenario, "eq29").params
        self.observer_start = spec.get("observer_start", "integral_zero")
        self.plant = NumpyPlant(self.sd)
        pl, tm = self.sd["plant"], self.sd["timing"]
        self.cpr = np.array([float(j["encoder"]["counts_per_rev"]) for j in pl["joints"]])
        self.bits = int(pl["pwm_bits"])
        self.ts, self.vmax = float(tm["sample_period"]), float(tm["divergence_velocity"])
        self.duration = float(tm["duration"])
        init = self.sd["initial"]
        self.dq0, self.relative = np.array(init["q"], dtype=float), bool(init["relative"])
        self.qd0 = np.array(init["qd"], dtype=float)


def pwm(u, u_max, bits):
    """pwm_quantize (pwm.hpp): round to nearest count, halves away from zero, saturate."""
    mc = float(2 ** (bits - 1) - 1)
    s = u / u_max * mc
    tr = np.trunc(s)
    r = np.where(np.abs(s - tr) >= 0.5, tr + np.sign(s), tr)
    return np.clip(r, -mc, mc) * u_max / mc


def numpy_loop(st, duration=None):
    """The closed loop over `duration` s (default: the scenario's); returns the sample times,
    q (true, at each sample), q_meas, u_cmd, u_applied, and the wall time (s) spent in the
    controller step and in the plant (timers around the two calls, ~0.1 us per sample)."""
    ts, plant, lim = st.ts, st.plant, st.params["output_limit"]
    k_n = round((st.duration if duration is None else duration) / ts)
    t = np.arange(k_n) * ts
    q_d, qd_d, qdd_d = reference(st.sd, t)
    ctl = NumpyStep(st.params, st.observer_start)
    x = np.concatenate([q_d[0] + st.dq0 if st.relative else st.dq0, st.qd0])
    enc = lambda q: np.floor(q * st.cpr / TWO_PI) * TWO_PI / st.cpr  # noqa: E731  (encoder.hpp)
    ctl.reset(enc(x[:2]), qd_d[0])
    qs, qms, us, uas = (np.empty((k_n, 2)) for _ in range(4))
    split = {"controller": 0.0, "plant": 0.0}
    clock = time.perf_counter
    for k in range(k_n):
        qm = enc(x[:2])
        c0 = clock()
        u = ctl.step(t[k], ts, qm, q_d[k], qd_d[k], qdd_d[k])
        split["controller"] += clock() - c0
        ui = np.clip(np.nan_to_num(u, nan=0.0), -lim, lim)
        ua = pwm(ui, lim, st.bits) if st.bits > 0 else ui
        qs[k], qms[k], us[k], uas[k] = x[:2], qm, u, ua
        c0 = clock()
        x = plant.advance(x, ts, ua)
        split["plant"] += clock() - c0
        if not (abs(x[2]) <= st.vmax and abs(x[3]) <= st.vmax):
            raise RuntimeError(f"NumPy loop diverged at t = {t[k] + ts} s")
    return t, qs, qms, us, uas, split


def agreement(st, label):
    """max |dq|, |du| between snarc.simulate() and the NumPy loop over the whole run."""
    run = snarc.simulate(st.scenario, "eq29")["eq29"]
    if not run.completed:
        raise RuntimeError(f"snarc run failed: {run.error}")
    w0 = time.perf_counter()
    t, q, qm, u, ua, _ = numpy_loop(st)
    wall = time.perf_counter() - w0
    dref = np.max(np.abs(reference(st.sd, t)[0] - run.q_d))
    dq, du, dua = (float(np.max(np.abs(a - b))) for a, b in ((q, run.q), (u, run.u_cmd), (ua, run.u_applied)))
    flips = int(np.count_nonzero(np.any(qm != run.q_meas, axis=1)))
    print(f"| {label} | {len(t)} | {dref:.1e} | {flips} | {dq:.1e} | {du:.1e} | {dua:.1e} |")
    return wall


def cli_times(cli, extra=()):
    """user + sys and wall (s) of one `snarc run` (no -o): the child's rusage, as /usr/bin/time
    reads it, but at its microsecond resolution (/usr/bin/time prints 10 ms, truncated)."""
    r0, w0 = resource.getrusage(resource.RUSAGE_CHILDREN), time.perf_counter()
    subprocess.run([cli, "run", "builtin:paper_scara", "--controller", "eq29", "--set", f"timing.duration={DURATION:g}", *extra],
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
    wall, r1 = time.perf_counter() - w0, resource.getrusage(resource.RUSAGE_CHILDREN)
    return r1.ru_utime - r0.ru_utime + r1.ru_stime - r0.ru_stime, wall


def main():
    build = sys.argv[1] if len(sys.argv) > 1 else "build/release"
    repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    cli = os.path.join(build, "bin", "snarc")
    print(f"load average at start: {os.getloadavg()}")
    print("\n| scenario (eq29, 20 s) | samples | max abs(q_d numpy - q_d snarc) rad | samples with another encoder count | max abs(dq) rad | max abs(du_cmd) V | max abs(du_applied) V |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    smooth_wall = agreement(Setup(SMOOTH), "smooth: pwm_bits 0, encoder 2^40 counts/rev")
    shipped = Setup()
    agreement(shipped, "shipped: 13-bit PWM, 200000 counts/rev")
    # Slow NumPy loop: time 2 s of simulated time and scale by 10 (stated in the table).
    sim_t = DURATION if smooth_wall <= 120 else DURATION / 10
    np_wall, np_cpu, py_wall, py_cpu, cli_cpu, cli_wall, shares = [], [], [], [], [], [], []
    dflt = snarc.load_scenario("builtin:paper_scara", [f"timing.duration={DURATION:g}"])
    dpy_wall, dpy_cpu, dcli_cpu, dcli_wall = [], [], [], []
    rk4_cli = [a for o in RK4 for a in ("--set", o)]
    for _ in range(repeats):
        w0, c0 = time.perf_counter(), time.process_time()
        split = numpy_loop(shipped, sim_t)[-1]
        w = time.perf_counter() - w0
        shares.append((split["controller"] / w, split["plant"] / w))
        np_wall.append(w * DURATION / sim_t)
        np_cpu.append((time.process_time() - c0) * DURATION / sim_t)
        w0, c0 = time.perf_counter(), time.process_time()
        r = snarc.simulate(shipped.scenario, "eq29", record_series=False)
        py_wall.append(time.perf_counter() - w0)
        py_cpu.append(time.process_time() - c0)
        assert r["eq29"].completed
        c, w = cli_times(cli, rk4_cli)
        cli_cpu.append(c)
        cli_wall.append(w)
        w0, c0 = time.perf_counter(), time.process_time()
        r = snarc.simulate(dflt, "eq29", record_series=False)
        dpy_wall.append(time.perf_counter() - w0)
        dpy_cpu.append(time.process_time() - c0)
        assert r["eq29"].completed
        c, w = cli_times(cli)
        dcli_cpu.append(c)
        dcli_wall.append(w)
    m = statistics.median
    note = "" if sim_t == DURATION else f" ({sim_t:g} s timed, x{DURATION / sim_t:g})"
    print(f"\n| shipped scenario, eq29, 20 s simulated, {repeats} alternating runs | CPU median | x real time (CPU) | wall median | x real time (wall) | NumPy CPU / this CPU |")
    print("|---|---:|---:|---:|---:|---:|")
    for name, cpu, wall in ((f"NumPy loop{note}", np_cpu, np_wall),
                            ('snarc.simulate(scenario, "eq29", record_series=False)', py_cpu, py_wall),
                            ("snarc run builtin:paper_scara --controller eq29 --set timing.duration=20 (no -o; user+sys)", cli_cpu, cli_wall),
                            ("snarc.simulate, the scenario's default integration (dopri5)", dpy_cpu, dpy_wall),
                            ("snarc run as above, default integration (dopri5)", dcli_cpu, dcli_wall)):
        print(f"| {name} | {m(cpu):.3f} s | {DURATION / m(cpu):.1f} | {m(wall):.3f} s | {DURATION / m(wall):.1f} | {m(np_cpu) / m(cpu):.0f} |")
    print(f"\nall runs (s): numpy cpu {np.round(np_cpu, 3).tolist()} wall {np.round(np_wall, 3).tolist()}; "
          f"simulate cpu {np.round(py_cpu, 3).tolist()} wall {np.round(py_wall, 3).tolist()}; "
          f"cli cpu {np.round(cli_cpu, 3).tolist()} wall {np.round(cli_wall, 3).tolist()}")
    print(f"NumPy loop wall time (medians): controller step {m(c for c, _ in shares):.0%}, plant RK4 {m(p for _, p in shares):.0%}, "
          f"the rest (encoder, limit, PWM, recording, reference) {1 - m(c + p for c, p in shares):.0%}")
    print(f"load average at end: {os.getloadavg()}")


if __name__ == "__main__":
    main()
