"""Benchmarks of the Python bindings (not run in CI): bash scripts/python-bench.sh, or
  PYTHONPATH=build/release/python /usr/bin/python3 bench/python_bench.py build/release

1. Controller.step from Python (N = 2, l = 32, float64) per call, beside the C++ call
   (snarc_py_reference bench: the same parameters and inputs) and beside a pure-NumPy
   implementation of the same step (checked equal to 1e-9 first). Thread CPU time, medians.
2. snarc.simulate() of the 60 s paper scenario beside `snarc run builtin:paper_scara` (no -o):
   CPU time (user + sys) and wall time, medians.
Goals (issue 14): Python call overhead <= 1.5 us; >= 50x faster than NumPy; simulate within 5 %.
"""
import os
import resource
import statistics
import subprocess
import sys
import time

import numpy as np

import snarc
from numpy_step import NumpyStep  # bench/numpy_step.py (the script's folder is on sys.path)

build = sys.argv[1] if len(sys.argv) > 1 else "build/release"
REF = os.path.join(build, "python", "snarc_py_reference")
CLI = os.path.join(build, "bin", "snarc")
N, L = 2, 32


def controller():
    k = np.arange(L)[:, None]
    j = np.arange(3 * N)[None, :]
    c = snarc.Controller(N, L, network={"centres": ((7 * k + 3 * j) % 11 - 5) / 5.0, "width": 0.7, "gain": 0.5})
    c.configure()
    return c


def inputs(k):
    q = np.full(N, 0.001 * (k % 7))
    return q


def median_per_call(fn, calls, repeats):
    per = []
    for _ in range(repeats):
        t0 = time.thread_time_ns()
        fn(calls)
        per.append((time.thread_time_ns() - t0) / calls)
    return statistics.median(per)


def bench_step():
    c = controller()
    ref = NumpyStep(c.params)
    z = np.zeros(N)
    # The NumPy step is the same step: equal commands along 2000 samples of a moving input.
    c.reset(z)
    ref.reset(z)
    worst = 0.0
    for k in range(2000):
        t = 1e-3 * k
        q = np.array([0.2 * np.cos(3 * t), -0.1 * np.sin(2 * t)])
        qd = np.array([0.5 * np.sin(t), 0.4 * np.cos(1.3 * t)])
        a = c.step(t, 1e-3, q, qd, z, z)
        b = ref.step(t, 1e-3, q, qd, z, z)
        worst = max(worst, float(np.max(np.abs(a - b))))
    assert worst < 1e-9, worst
    qs = [inputs(k) for k in range(7)]
    u = np.empty(N)

    def py_out(n):
        c.reset(z)
        step = c.step
        for k in range(n):
            step(0.001 * k, 0.001, qs[k % 7], z, z, z, u)

    def py_alloc(n):
        c.reset(z)
        step = c.step
        for k in range(n):
            step(0.001 * k, 0.001, qs[k % 7], z, z, z)

    def npy(n):
        ref.reset(z)
        for k in range(n):
            ref.step(0.001 * k, 0.001, qs[k % 7], z, z, z)

    cpp = float(subprocess.run([REF, "bench", "float64", "2", "32", "20000"], capture_output=True, text=True,
                               check=True).stdout)
    t_out = median_per_call(py_out, 20000, 21)
    t_alloc = median_per_call(py_alloc, 20000, 21)
    t_np = median_per_call(npy, 2000, 11)
    print(f"max |u_python - u_numpy| over 2000 steps: {worst:.2e}")
    print("| call (N = 2, l = 32, float64) | median CPU time per call |")
    print("|---|---|")
    print(f"| C++ Controller::step | {cpp:.0f} ns |")
    print(f"| Python Controller.step(..., u) (into u) | {t_out:.0f} ns (overhead {t_out - cpp:.0f} ns) |")
    print(f"| Python Controller.step(...) (new u array) | {t_alloc:.0f} ns (overhead {t_alloc - cpp:.0f} ns) |")
    print(f"| pure NumPy step | {t_np / 1e3:.1f} us ({t_np / t_alloc:.0f}x the Python call) |")


def cpu_children():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def cpu_self():
    r = resource.getrusage(resource.RUSAGE_SELF)
    return r.ru_utime + r.ru_stime


def bench_simulate(repeats=3):
    cli_cpu, cli_wall, py_cpu, py_wall = [], [], [], []
    for _ in range(repeats):
        c0, w0 = cpu_children(), time.perf_counter()
        subprocess.run([CLI, "run", "builtin:paper_scara"], stdout=subprocess.DEVNULL, check=True)
        cli_wall.append(time.perf_counter() - w0)
        cli_cpu.append(cpu_children() - c0)
        c0, w0 = cpu_self(), time.perf_counter()
        r = snarc.simulate(snarc.load_scenario("builtin:paper_scara"))
        r.table()
        py_wall.append(time.perf_counter() - w0)
        py_cpu.append(cpu_self() - c0)
        del r
    m = statistics.median
    print("| 60 s paper scenario, 6 controllers | CPU median | wall median |")
    print("|---|---|---|")
    print(f"| snarc run builtin:paper_scara (no -o) | {m(cli_cpu):.2f} s | {m(cli_wall):.2f} s |")
    print(f"| snarc.simulate(load_scenario(...)) + table() | {m(py_cpu):.2f} s ({100 * (m(py_cpu) / m(cli_cpu) - 1):+.1f} %) "
          f"| {m(py_wall):.2f} s ({100 * (m(py_wall) / m(cli_wall) - 1):+.1f} %) |")


if __name__ == "__main__":
    print(f"load average at start: {os.getloadavg()}")
    bench_step()
    bench_simulate()
    print(f"load average at end: {os.getloadavg()}")
