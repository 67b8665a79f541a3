"""bench/python_bench.py — the cost of a crossing from Python beside the same crossing from C++,
and how a loop of crossings in Python threads scales (issue 20; figures in docs/performance.md).

    PYTHONPATH=build/python /usr/bin/python3 bench/python_bench.py overhead [--repeat 40]
    PYTHONPATH=build/python /usr/bin/python3 bench/python_bench.py scaling [--crossings 1000]

overhead: the benchmark crossing (experiments/brushy_creek.toml, N_30mph_coupled, solve only:
record=False, as `vbi bench`) timed in rounds that alternate `vbi bench --repeat R` (C++: the
integration's wall time, RunOne) and R calls of exp.run(name, record=False) (Python: the whole
call, run lookup, crossing set-up and binding included), modal and FE forms; best and median of
the rounds' means. scaling: N recorded crossings (exp.run with metrics, modal form) by a
ThreadPoolExecutor of 1 and of 2 threads; speed-up and efficiency = t1 / (2 t2), and the CPU
time (user + system) each loop took: equal CPU times mean the threads do not slow each other
(no lock, no GIL held), whatever else runs on the machine.
"""
import argparse
import os
import re
import statistics
import subprocess
import time
from concurrent.futures import ThreadPoolExecutor

import vbi

EXPERIMENT, RUN = "experiments/brushy_creek.toml", "N_30mph_coupled"


def overhead(args):
    cli = os.environ.get("VBI_CLI", "build/vbi")
    for form in ("modal", "fe"):
        exp = vbi.load(EXPERIMENT, set={"experiment.solver.bridge_form": form})
        cpp, py = [], []
        for _ in range(args.rounds):
            out = subprocess.run([cli, "bench", EXPERIMENT, "--run", RUN, "--bridge-form", form,
                                  "--repeat", str(args.repeat)], capture_output=True, text=True, check=True).stdout
            cpp.append(float(re.search(r"mean ([0-9.]+) ms", out).group(1)))
            t = []
            for _ in range(args.repeat):
                t0 = time.perf_counter()
                exp.run(RUN, record=False)
                t.append(time.perf_counter() - t0)
            py.append(1e3 * statistics.mean(t))
        print("%-5s C++ vbi bench: best round %.3f ms, median %.3f ms | Python exp.run: best %.3f ms, "
              "median %.3f ms | overhead best %+.1f %%, median %+.1f %%"
              % (form, min(cpp), statistics.median(cpp), min(py), statistics.median(py),
                 100 * (min(py) / min(cpp) - 1), 100 * (statistics.median(py) / statistics.median(cpp) - 1)))


def scaling(args):
    exp = vbi.load(EXPERIMENT, set={"experiment.solver.bridge_form": "modal"})
    exp.run(RUN)  # warm
    times, load = {}, os.getloadavg()
    for threads in (1, 2):
        c0, t0 = os.times(), time.perf_counter()
        with ThreadPoolExecutor(threads) as pool:
            peaks = list(pool.map(lambda _: exp.run(RUN, record=args.record).peak_force_ratio, range(args.crossings)))
        times[threads] = time.perf_counter() - t0
        c1 = os.times()
        cpu = c1.user - c0.user + c1.system - c0.system
        assert len(set(peaks)) == 1  # every crossing the same
        print("%d thread%s: %d crossings in %.2f s (%.2f ms each), CPU %.2f s (system %.2f s)"
              % (threads, "" if threads == 1 else "s", args.crossings, times[threads],
                 1e3 * times[threads] / args.crossings, cpu, c1.system - c0.system))
    s = times[1] / times[2]
    print("speed-up %.2f, efficiency %.0f %% (load average before: %.2f %.2f %.2f)" % ((s, 50 * s) + load))


parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("what", choices=["overhead", "scaling"])
parser.add_argument("--repeat", type=int, default=40)
parser.add_argument("--rounds", type=int, default=5)
parser.add_argument("--crossings", type=int, default=1000)
parser.add_argument("--solve-only", dest="record", action="store_false", help="scaling: record=False")
a = parser.parse_args()
overhead(a) if a.what == "overhead" else scaling(a)
