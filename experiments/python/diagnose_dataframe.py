"""experiments/python/diagnose_dataframe.py — a diagnosis from a pandas DataFrame.

Purpose: name the effect the nominal Brushy Creek model misses from a record held as a table
in memory (a DataFrame a notebook has cleaned, resampled or pulled from a logger), not a file:
the SYNTHETIC record of experiments/data/diagnosis/N_30mph.csv (hidden leaf-spring friction;
its README) read with pandas, its axle-frame channels converted from mm to inches to show that
the column names carry the units, and handed to vbi.diagnose.
Run:     PYTHONPATH=build/python /usr/bin/python3 experiments/python/diagnose_dataframe.py --out out/python/diagnose
Shows:   `suspension_friction` named among three candidates (NRMSE 0.92 -> 0.03), the fitted
         friction, and channels.png (NRMSE per channel before and after).
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

import vbi  # noqa: E402

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--out", default="out/python/diagnose", help="output folder")
args = parser.parse_args()

record = pd.read_csv("experiments/data/diagnosis/N_30mph.csv", comment="#")
for c in ("S1", "S2"):                                  # any unit the CSV reader knows
    record[c + "[in]"] = record.pop(c + "[mm]") / 25.4

exp = vbi.load("experiments/brushy_creek_diagnosis.toml")
d = vbi.diagnose(exp, run="N_30mph", measured=record,
                 candidates=["suspension_friction", "bridge_damping", "gauge_compliance"])

candidates = pd.DataFrame([{k: c[k] for k in ("effect", "nrmse", "bic", "crossings")} for c in d.candidates])
print(candidates.to_string(index=False))
print("named:", d.effects, "NRMSE %.4f -> %.4f" % (d.baseline_nrmse, d.final_nrmse))
for name, p in d.parameters.items():
    print("  %s = %.4g ± %.2g %s" % (name, p["value"], p["uncertainty"], p["unit"]))
print("updated model:", d.updated_model.overlay)

channels = pd.DataFrame(d.channels)
os.makedirs(args.out, exist_ok=True)
ax = channels.plot.bar(x="channel", y=["before", "after"], figsize=(6, 3.5), rot=0)
ax.set(ylabel="NRMSE [-]", title="N_30mph: the model before and with %s" % d.effect)
ax.figure.tight_layout()
ax.figure.savefig(os.path.join(args.out, "channels.png"), dpi=100)
candidates.to_csv(os.path.join(args.out, "candidates.csv"), index=False)
if d.effect != "suspension_friction":
    raise SystemExit("expected suspension_friction, got " + d.effect)
