#!/usr/bin/python3
"""Table of medians and goal ratios from one snarc_bench JSON run (standard library only).

Usage: /usr/bin/python3 bench/bench_table.py build/bench/bench.json
Ratios use the median CPU time (the machine may be shared; wall time is shown alongside).
"""
import json
import subprocess
import sys

UNIT_NS = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}


def machine():
    """CPU model and core count from lscpu (falls back to the JSON context)."""
    info = {}
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True, check=True).stdout
        for line in out.splitlines():
            key, _, value = line.partition(":")
            info[key.strip()] = value.strip()
    except (OSError, subprocess.CalledProcessError):
        pass
    return info


def medians(doc):
    """run_name -> (real ns, cpu ns) of the median aggregate (or the plain run)."""
    med, plain = {}, {}
    for b in doc.get("benchmarks", []):
        scale = UNIT_NS[b.get("time_unit", "ns")]
        t = (b["real_time"] * scale, b["cpu_time"] * scale)
        name = b.get("run_name", b["name"])
        if b.get("run_type") == "aggregate":
            if b.get("aggregate_name") == "median":
                med[name] = t
        elif "error_occurred" not in b:
            plain.setdefault(name, t)
    for name, t in plain.items():
        med.setdefault(name, t)
    return med


def fmt(ns):
    if ns >= 1e6:
        return f"{ns / 1e6:.2f} ms"
    if ns >= 1e3:
        return f"{ns / 1e3:.2f} us"
    return f"{ns:.0f} ns"


def main():
    path = sys.argv[1] if len(sys.argv) > 1 else "build/bench/bench.json"
    with open(path, encoding="utf-8") as f:
        doc = json.load(f)
    ctx = doc.get("context", {})
    med = medians(doc)
    lc = machine()

    # Machine.
    model = lc.get("Model name", ctx.get("cpu_model", "unknown"))
    cores = lc.get("CPU(s)", str(ctx.get("num_cpus", "?")))
    print(f"Machine: {model}, {cores} CPU(s) "
          f"({lc.get('Core(s) per socket', '?')} core(s)/socket, "
          f"{lc.get('Thread(s) per core', '?')} thread(s)/core), "
          f"{ctx.get('mhz_per_cpu', '?')} MHz; load average at start "
          f"{', '.join(f'{x:.2f}' for x in ctx.get('load_avg', []))}")
    print(f"Run: {ctx.get('date', '?')}, {path}, library build {ctx.get('library_build_type', '?')}")
    print()

    # All medians.
    print("| benchmark | median CPU | median wall |")
    print("|---|---:|---:|")
    for name, (real, cpu) in med.items():
        print(f"| {name} | {fmt(cpu)} | {fmt(real)} |")
    print()

    # Goal ratios.
    def get(name):
        return med.get(name)

    rows = []

    def ratio(label, num, den, goal, ok):
        a, b = get(num), get(den)
        if a is None or b is None:
            rows.append((label, "n/a", "n/a", goal, "not run"))
            return
        r_cpu, r_wall = a[1] / b[1], a[0] / b[0]
        rows.append((label, f"{r_cpu:.2f}", f"{r_wall:.2f}", goal, "met" if ok(r_cpu) else "MISSED"))

    ratio("mj_step (2-DOF, MjStep RK4) / analytic RK4 step", "plant_step/mujoco2_mjstep_rk4",
          "plant_step/analytic2_rk4", ">= 10", lambda r: r >= 10)
    ratio("MujocoPlant<2> Rk4Stages step / analytic RK4 step", "plant_step/mujoco2_rk4stages",
          "plant_step/analytic2_rk4", ">= 10", lambda r: r >= 10)
    for ty in ("double", "float"):
        name = f"controller_step/{ty}/N2/L64"
        a, b = get(name), get("plant_step/mujoco2_mjstep_rk4")
        if a and b:
            r_cpu, r_wall = a[1] / (b[1] / 5), a[0] / (b[0] / 5)
            rows.append((f"controller {ty} N=2 l=64 / (mj_step 2-DOF / 5)", f"{r_cpu:.2f}", f"{r_wall:.2f}",
                         "< 1", "met" if r_cpu < 1 else "MISSED"))
        ratio(f"controller {ty} N=6 l=64 / mj_step 6-DOF (MjStep RK4)", f"controller_step/{ty}/N6/L64",
              "plant_step/mujoco6_mjstep_rk4", "< 1", lambda r: r < 1)
    for plant, goal in (("analytic", 1000.0), ("mujoco", None), ("analytic_rk4_h1e-4", None), ("analytic_rk4_h1e-3", None)):
        t = get(f"closed_loop_20s/{plant}")
        if t is None:
            continue
        x_cpu, x_wall = 20e9 / t[1], 20e9 / t[0]
        rows.append((f"closed loop 20 s ({plant}): simulated / elapsed", f"{x_cpu:.0f}x", f"{x_wall:.0f}x",
                     ">= 1000x" if goal else "(info)",
                     ("met" if x_cpu >= goal else "MISSED") if goal else "-"))

    setup, loop = get("closed_loop_setup/analytic"), get("closed_loop_20s/analytic")
    if setup and loop:
        rows.append(("construction share of the 20 s analytic run", f"{setup[1] / loop[1]:.1%}",
                     f"{setup[0] / loop[0]:.1%}", "(info)", "-"))

    print("| ratio | from CPU | from wall | goal | |")
    print("|---|---:|---:|---|---|")
    for r in rows:
        print("| " + " | ".join(r) + " |")


if __name__ == "__main__":
    main()
