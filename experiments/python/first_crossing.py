"""experiments/python/first_crossing.py — vbi from Python in a dozen lines (issue 20's snippet).

Purpose: load the Brushy Creek study, change a value by the keys and units of `vbi run --set`,
run one crossing in memory, read its channels as NumPy arrays (SI), the bridge's modes, and
name the effect a (SYNTHETIC, experiments/data/diagnosis/README.md) measured record carries.
Run:     PYTHONPATH=build/python /usr/bin/python3 experiments/python/first_crossing.py
         (from the repository root; docs/python.md)
Shows:   the peak tyre force over static at 3 % bridge damping, G1's peak deflection in mm, the
         bridge's first frequency (about 10 Hz) and `suspension_friction` named by the diagnosis
         (NRMSE 0.92 -> 0.03; the record hides leaf-spring friction).

The diagnosis runs on experiments/brushy_creek_diagnosis.toml, the set-up its record was made
for: brushy_creek.toml has no run "N_30mph" (its N runs at 30 mph are N_30mph_coupled,
N_30mph_one-way and N_30mph_forces-only; docs/python.md, "The issue's snippet").
"""
import argparse
import os

import vbi

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--out", default="out/python/first_crossing", help="folder for summary.txt")
args = parser.parse_args()

exp = vbi.load("experiments/brushy_creek.toml")            # bridge, vehicle, runs as objects
exp.set("bridge.damping.ratio", "3 %")                       # the same keys and units as --set
run = exp.run("N_30mph_coupled")                             # one crossing, in memory
g1, w1r, t = run["G1_defl"], run["W1R_force"], run.t         # NumPy arrays, SI; run.units
ratio = run.metrics["peak_wheel_force_ratio"]
modes = vbi.modes(exp.bridge)                                # frequencies, shapes as arrays

diagnosis = vbi.load("experiments/brushy_creek_diagnosis.toml")
d = vbi.diagnose(diagnosis, run="N_30mph",
                 measured={"N_30mph": "experiments/data/diagnosis/N_30mph.csv"})   # or a pandas table
print(d.effects, d.final_nrmse, d.updated_model)

lines = [
    "run %s: %d samples over %.3f s, channels %s" % (run.name, len(t), t[-1], ", ".join(run.channels[:6])),
    "peak tyre force / static %.3f (W1R peak %.1f kN)" % (ratio, w1r.max() / 1e3),
    "G1 peak deflection %.3f mm (%s in SI: %s)" % (g1.max() * 1e3, "G1_defl", run.units["G1_defl"]),
    "bridge modes: %s Hz" % ", ".join("%.2f" % f for f in modes.frequencies_hz[:4]),
    "diagnosis: %s, NRMSE %.4f -> %.4f, parameters %s"
    % (d.effect, d.baseline_nrmse, d.final_nrmse, d.parameters),
]
os.makedirs(args.out, exist_ok=True)
with open(os.path.join(args.out, "summary.txt"), "w") as f:
    f.write("\n".join(lines) + "\n")
print("\n".join(lines))
assert 9.0 < modes.frequencies_hz[0] < 11.0 and d.effect == "suspension_friction"
