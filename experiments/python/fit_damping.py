"""experiments/python/fit_damping.py — a SciPy fit of one model parameter to a record.

Purpose: recover the bridge's damping ratio from a girder-deflection record with SciPy, each
evaluation one crossing run in memory (no files written or parsed). The record is SYNTHETIC and
made here: the Brushy Creek crossing over pattern N at 30 mph with a hidden damping ratio of
4.5 % (the file says 2 %), plus Gaussian noise of 3 % of its RMS (seeded).
Run:     PYTHONPATH=build/python /usr/bin/python3 experiments/python/fit_damping.py --out out/python/fit
Shows:   the fitted ratio within 0.2 %-points of the hidden 4.5 % in about 10 crossings, the
         misfit curve (fit.png: NRMSE vs damping ratio, the evaluations marked) and fit.txt.
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from scipy.optimize import minimize_scalar  # noqa: E402

import vbi  # noqa: E402

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--out", default="out/python/fit", help="output folder")
args = parser.parse_args()

RUN, CHANNEL, HIDDEN = "N_30mph_coupled", "G2_defl", 4.5   # damping ratio [%]

# The synthetic record: the model with the hidden value, plus seeded noise (SI: metres).
truth = vbi.load("experiments/brushy_creek.toml", set={"bridge.damping.ratio": "%g %%" % HIDDEN})
clean = truth.run(RUN)[CHANNEL]
rng = np.random.default_rng(20)
measured = clean + rng.normal(0.0, 0.03 * np.sqrt(np.mean(clean ** 2)), clean.size)

model = vbi.load("experiments/brushy_creek.toml")
evaluations = []


def nrmse(ratio_percent):
    """RMS(model − record) / RMS(record) at a damping ratio [%]: one crossing."""
    model.set("bridge.damping.ratio", "%.6g %%" % ratio_percent)
    g = model.run(RUN)[CHANNEL]           # a view of the run's history, SI
    e = np.sqrt(np.mean((g - measured) ** 2)) / np.sqrt(np.mean(measured ** 2))
    evaluations.append((ratio_percent, e))
    return e


fit = minimize_scalar(nrmse, bounds=(0.5, 10.0), method="bounded", options={"xatol": 0.01})
text = ("damping ratio: fitted %.3f %% (hidden %.1f %%, the file's 2 %%), NRMSE %.4f, %d crossings"
        % (fit.x, HIDDEN, fit.fun, len(evaluations)))
print(text)

os.makedirs(args.out, exist_ok=True)
with open(os.path.join(args.out, "fit.txt"), "w") as f:
    f.write(text + "\n")
x, e = zip(*sorted(evaluations))
fig, ax = plt.subplots(figsize=(6, 4))
ax.plot(x, e, "o-", ms=4)
ax.axvline(HIDDEN, color="k", ls="--", lw=0.8, label="hidden %.1f %%" % HIDDEN)
ax.axvline(fit.x, color="r", lw=0.8, label="fitted %.2f %%" % fit.x)
ax.set(xlabel="bridge damping ratio [%]", ylabel="NRMSE of %s [-]" % CHANNEL, title="SciPy bounded fit")
ax.legend()
ax.grid(alpha=0.3)
fig.tight_layout()
fig.savefig(os.path.join(args.out, "fit.png"), dpi=100)
if abs(fit.x - HIDDEN) > 0.2:
    raise SystemExit("the fit missed the hidden damping ratio by more than 0.2 %-points")
