"""bench/python_bench.py — the cost of a crossing from Python beside the same crossing from C++,
and how a loop of crossings in Python threads scales (issue 20; figures in docs/performance.md).

    PYTHONPATH=build/python /usr/bin/python3 bench/python_bench.py overhead [--repeat 40]
    PYTHONPATH=build/python /usr/bin/python3 bench/python_bench.py scaling [--crossings 1000]

overhead: the benchmark crossing (experiments/brushy_creek.toml, N_30mph_coupled, solve only:
record=False, as `vbi bench`) timed in rounds that alternate `vbi bench --repeat R` (C++: the
integration's wall time, RunOne) and R calls of exp.run(name, record=False) (Python: the whole
call, run lookup, crossing set-up and binding included), modal and FE forms; best and median of
the rounds' means. scaling: N crossings (modal form; recorded with metrics, or --solve-only) by a
ThreadPoolExecutor of 1 and of 2 threads, in interleaved blocks (so that both see the machine's
other jobs alike); efficiency = t1 / (2 t2) over the whole loops and over the best blocks, and
the CPU time (user + system) of each: equal CPU times mean the threads do not slow each other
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
    load = os.getloadavg()
    block = args.crossings // args.blocks
    wall, cpu, best = {1: 0.0, 2: 0.0}, {1: 0.0, 2: 0.0}, {1: 1e300, 2: 1e300}
    peaks = set()
    for _ in range(args.blocks):  # 1 and 2 threads interleaved: both see the machine's other jobs alike
        for threads in (1, 2):
            c0, t0 = os.times(), time.perf_counter()
            with ThreadPoolExecutor(threads) as pool:
                peaks |= set(pool.map(lambda _: exp.run(RUN, record=args.record).peak_force_ratio, range(block)))
            dt, c1 = time.perf_counter() - t0, os.times()
            wall[threads] += dt
            best[threads] = min(best[threads], dt)
            cpu[threads] += c1.user - c0.user + c1.system - c0.system
    assert len(peaks) == 1  # every crossing the same
    for threads in (1, 2):
        print("%d thread%s: %d crossings (%s) in %.2f s, best block of %d %.3f s, CPU %.2f s"
              % (threads, "" if threads == 1 else "s", block * args.blocks, "recorded" if args.record else "solve only",
                 wall[threads], block, best[threads], cpu[threads]))
    print("efficiency t1/(2 t2): whole loops %.0f %%, best blocks %.0f %%; CPU time 2 threads / 1 thread %.3f "
          "(load average before: %.2f %.2f %.2f)"
          % ((50 * wall[1] / wall[2], 50 * best[1] / best[2], cpu[2] / cpu[1]) + load))


parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("what", choices=["overhead", "scaling"])
parser.add_argument("--repeat", type=int, default=40)
parser.add_argument("--rounds", type=int, default=5)
parser.add_argument("--crossings", type=int, default=1000)
parser.add_argument("--blocks", type=int, default=10, help="scaling: interleaved blocks")
parser.add_argument("--solve-only", dest="record", action="store_false", help="scaling: record=False")
a = parser.parse_args()
overhead(a) if a.what == "overhead" else scaling(a)
