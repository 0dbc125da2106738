"""A parameter sweep from Python: trajectory speed x supply voltage of joint 1, every controller
on each cell, then heat maps of e_f of joint 1. Run: python3 sweep_heatmap.py [--omega 0.5:2:4]"""
import argparse

import snarc
import snarc.plot

ap = argparse.ArgumentParser()
ap.add_argument("--out", default="sweep_heatmap.png")
ap.add_argument("--omega", default="0.5:2:4", help="trajectory.omega grid, rad/s")
ap.add_argument("--u-max", default="[18,24,30]", help="plant.joints[0].motor.u_max grid, V")
ap.add_argument("--duration", type=float, default=20.0, help="s")
a = ap.parse_args()

sw = snarc.sweep("builtin:paper_scara", [f"trajectory.omega={a.omega}", f"plant.joints[0].motor.u_max={a.u_max}"],
                 overrides=[f"timing.duration={a.duration}", f"timing.final_window={min(2.0, a.duration / 2)}"],
                 threads=0, progress=lambda done, total: print(f"\r{done}/{total} cells", end="", flush=True))
print()
print(sw.table)
print("e_f of joint 1 (mrad), eq29, omega along rows:\n", (sw.grid("e_f", "eq29", joint=0) * 1e3).round(3))
snarc.plot.sweep_heatmap(sw, "e_f", controllers=["eq29", "tanh", "pd", "computed_torque"]).savefig(a.out, dpi=100)
print("wrote", a.out)
