"""experiments/python/damping_study.py — a parameter study in a Python loop, with Matplotlib plots.

Purpose: how the bridge's damping ratio changes the Brushy Creek crossings over pattern N
(three 3/4-in boards) at 10-60 mph: peak tyre force over static and the dynamic amplification
of girder deflection at gauge G2, each damping ratio an experiment copy changed with the keys
of `vbi run --set`, the crossings run by two Python threads (vbi releases the GIL).
Run:     PYTHONPATH=build/python /usr/bin/python3 experiments/python/damping_study.py --out out/python/damping
Shows:   damping.png (peak force ratio and G2 DAF vs speed, one line per damping ratio) and
         deflection.png (G2 deflection at 30 mph); the tyre forces barely depend on the bridge's
         damping (the bumps drive them); the girder's amplification falls as damping grows
         (up to 50 mph).
"""
import argparse
import os
from concurrent.futures import ThreadPoolExecutor

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

import vbi  # noqa: E402

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--out", default="out/python/damping", help="output folder")
parser.add_argument("--threads", type=int, default=2)
args = parser.parse_args()

base = vbi.load("experiments/brushy_creek.toml")
ratios = ["1 %", "2 %", "4 %", "8 %"]
speeds = [10, 20, 30, 40, 50, 60]                     # mph, as the runs are named
models = {}
for r in ratios:                                      # one experiment per damping ratio
    models[r] = base.copy()
    models[r].set("bridge.damping.ratio", r)

jobs = [(r, s) for r in ratios for s in speeds]
with ThreadPoolExecutor(args.threads) as pool:        # crossings side by side
    runs = dict(zip(jobs, pool.map(lambda j: models[j[0]].run("N_%dmph_coupled" % j[1]), jobs)))

fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
for r in ratios:
    a.plot(speeds, [runs[r, s].metrics["peak_wheel_force_ratio"] for s in speeds], "o-", label="ζ = " + r)
    b.plot(speeds, [runs[r, s].metrics["gauge_daf"]["G2"] for s in speeds], "o-", label="ζ = " + r)
a.set(xlabel="speed [mph]", ylabel="peak tyre force / static [-]", title="tyre force")
b.set(xlabel="speed [mph]", ylabel="G2 peak / static crawl [-]", title="girder deflection (DAF)")
a.legend()
a.grid(alpha=0.3)
b.grid(alpha=0.3)
fig.tight_layout()
os.makedirs(args.out, exist_ok=True)
fig.savefig(os.path.join(args.out, "damping.png"), dpi=100)

fig, ax = plt.subplots(figsize=(10, 3.5))
for r in ratios:
    run = runs[r, 30]
    ax.plot(run.t, run["G2_defl"] * 1e3, lw=0.8, label="ζ = " + r)   # SI metres -> mm
ax.set(xlabel="time [s]", ylabel="G2 deflection [mm, down]", title="N, 30 mph, coupled")
ax.legend()
ax.grid(alpha=0.3)
fig.tight_layout()
fig.savefig(os.path.join(args.out, "deflection.png"), dpi=100)

for r in ratios:
    print("ζ = %-4s peak force/static %s   G2 DAF %s" % (
        r, " ".join("%.3f" % runs[r, s].metrics["peak_wheel_force_ratio"] for s in speeds),
        " ".join("%.3f" % runs[r, s].metrics["gauge_daf"]["G2"] for s in speeds)))
print("wrote", os.path.join(args.out, "damping.png"), "and deflection.png")
