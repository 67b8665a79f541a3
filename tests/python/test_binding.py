"""tests/python/test_binding.py — the Python module against the command line it binds.

Run by ctest (tests/python/CMakeLists.txt: PYTHONPATH=build/python, VBI_CLI = the built vbi,
the working folder the repository root), or by hand:
    PYTHONPATH=build/python VBI_CLI=build/vbi /usr/bin/python3 -m pytest -q tests/python
Tolerances: CLI_CSV (the CLI writes time series with 6 significant digits) and EXACT (the same
doubles, computed by the same code).
"""
import csv
import os
import shutil
import subprocess
import threading
import time
from pathlib import Path

import numpy as np
import pytest

import vbi

ROOT = Path(__file__).resolve().parents[2]
EXPERIMENT = "experiments/brushy_creek.toml"
DIAGNOSIS = "experiments/brushy_creek_diagnosis.toml"
RECORD = "experiments/data/diagnosis/N_30mph.csv"
CLI_CSV = 1e-5   # relative: 6 significant digits in runs/*.csv and modes.csv's 10
EXACT = 1e-12


@pytest.fixture(autouse=True)
def at_root(monkeypatch):
    monkeypatch.chdir(ROOT)  # the shipped files by their repository paths, as the CLI examples


def cli(*args):
    exe = os.environ.get("VBI_CLI", str(ROOT / "build" / "vbi"))
    return subprocess.run([exe, *args], capture_output=True, text=True)


def cli_error(*args):
    """The message `vbi` prints (after "error: "; `vbi check` prints it bare)."""
    r = cli(*args)
    assert r.returncode == 2, r.stderr
    text = r.stderr.strip()
    return text[len("error: "):] if text.startswith("error: ") else text


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(line for line in f if not line.startswith("#")))
    return rows[0], np.array([[float(x) for x in r] for r in rows[1:]])


@pytest.fixture(scope="module")
def damped():
    exp = vbi.load(EXPERIMENT)
    exp.set("bridge.damping.ratio", "3 %")
    return exp, exp.run("N_30mph_coupled")


def test_set_and_run_give_what_vbi_run_set_writes(damped, tmp_path):
    exp, run = damped
    r = cli("run", EXPERIMENT, "--run", "N_30mph_coupled", "--set", "bridge.damping.ratio=3 %", "--units", "si",
            "--plots", "none", "--quiet", "--out", str(tmp_path / "cli"))
    assert r.returncode == 0, r.stderr
    header, values = read_csv(tmp_path / "cli" / "runs" / "N_30mph_coupled.csv")
    assert values.shape[0] == len(run.t)
    for column, stem, factor in [("t_s", "t", 1.0), ("G1_defl_mm", "G1_defl", 1e3),
                                 ("W1R_force_kN", "W1R_force", 1e-3), ("S2L_suspension_mm", "S2L_suspension", 1e3)]:
        cli_values = values[:, header.index(column)]
        np.testing.assert_allclose(run[stem] * factor, cli_values, rtol=CLI_CSV, atol=CLI_CSV * abs(cli_values).max())
    s_header, summary = read_csv_summary(tmp_path / "cli" / "summary.csv")
    assert float(summary["peak_wheel_force_ratio"]) == pytest.approx(run.metrics["peak_wheel_force_ratio"], rel=CLI_CSV)
    assert float(summary["peak_deflection_mm"]) == pytest.approx(run.metrics["peak_deflection"] * 1e3, rel=CLI_CSV)
    assert summary["peak_wheel"] == run.metrics["peak_wheel"]


def read_csv_summary(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return list(rows[0]), rows[0]


def test_channels_are_views_of_the_history_in_si(damped):
    _, run = damped
    g1 = run["G1_defl"]
    assert np.shares_memory(g1, run.data) and np.shares_memory(run.t, run.data)
    assert not g1.flags.writeable
    with pytest.raises(ValueError):
        g1[0] = 1.0
    assert run.data.shape == (len(run), len(run.channels))
    np.testing.assert_array_equal(run.data[:, run.channels.index("G1_defl")], g1)
    assert run.units["t"] == "s" and run.units["G1_defl"] == "m" and run.units["W1R_force"] == "N"
    assert run.units["G1_moment"] == "N*m" and run.units["G1_accel"] == "m/s^2"
    assert np.all(np.diff(run.t) > 0)
    # A view outlives the Run object that made it (it holds the run's memory).
    view = vbi.load(EXPERIMENT).run("L_30mph_coupled")["W2R_force"]
    assert view.max() > 1e4 and view.base is not None
    assert "G1_defl" in run and "G1_deflection" not in run
    df = run.to_pandas()
    assert list(df.columns) == run.channels and df["G1_defl"].iloc[-1] == g1[-1]


def test_metrics_are_the_histories_numbers(damped):
    exp, run = damped
    m = run.metrics
    gauges = [g.name for g in exp.bridge.gauges]
    assert m["peak_deflection"] == pytest.approx(max(run[g + "_defl"].max() for g in gauges), rel=EXACT)
    assert m["gauge_peak"][m["peak_gauge"]] == m["peak_deflection"]
    assert m["peak_wheel_force"] == pytest.approx(run["W" + m["peak_wheel"] + "_force"].max(), rel=EXACT)
    static = dict(zip(exp.vehicle.tyres, exp.vehicle.static_loads))
    assert m["peak_wheel_force_ratio"] == pytest.approx(m["peak_wheel_force"] / static[m["peak_wheel"]], rel=1e-9)
    assert set(m["wheel_impact"]) == set(exp.vehicle.tyres)
    # (run.peak_force_ratio is tracked at every step, the metrics over the recorded rows)
    assert m["peak_wheel_force_ratio"] <= run.peak_force_ratio


def test_set_errors_are_the_clis_and_change_nothing():
    exp = vbi.load(EXPERIMENT)
    exp.set("bridge.damping.ratio", "3 %")
    for key, value in [("bridge.damping.ratio", "-3 %"), ("bridge.damping.ratioo", "3 %"),
                       ("bridge.damping..ratio", "3 %"), ("experiment.run[0].speed", 30),
                       ("vehicle.axle[1].tyre_stiffness", "4500 lbf")]:
        with pytest.raises(vbi.InputError) as e:
            exp.set(key, value)
        assert str(e.value) == cli_error("check", EXPERIMENT, "--set", "%s=%s" % (key, value))
    assert exp.overlay == [("bridge.damping.ratio", "3 %")]  # the failed ones left no trace
    assert exp.run("K_10mph_coupled").metrics["peak_wheel_force_ratio"] > 1
    with pytest.raises(TypeError):
        exp.set("bridge.damping.ratio", [3])
    with pytest.raises(TypeError):
        exp.set("bridge.damping.ratio")
    with pytest.raises(vbi.InputError, match="must be finite"):
        exp.set("bridge.damping.ratio", float("nan"))


def test_values_numbers_and_dicts_and_unset():
    exp = vbi.load(EXPERIMENT, set={"bridge.damping.ratio": "3 %"})
    exp.set({"experiment.solver.time_step": "1 ms", "experiment.solver.output_every": 1})
    assert ("experiment.solver.output_every", "1") in exp.overlay
    run = exp.run("N_30mph_coupled")
    assert run.t[1] - run.t[0] == pytest.approx(1e-3, rel=1e-9)
    exp.unset("experiment.solver.output_every")
    assert ("experiment.solver.output_every", None) in exp.overlay
    copy = exp.copy()
    copy.set("bridge.damping.ratio", "5 %")
    assert exp.bridge.damping_ratio == pytest.approx(0.03) and copy.bridge.damping_ratio == pytest.approx(0.05)


def test_load_errors_are_located_and_never_crash(tmp_path):
    assert issubclass(vbi.InputError, ValueError) and issubclass(vbi.SolverError, RuntimeError)
    with pytest.raises(TypeError):
        vbi.Experiment()  # made by vbi.load only
    with pytest.raises(vbi.InputError, match="no_such.toml: file does not exist"):
        vbi.load("no_such.toml")
    with pytest.raises(vbi.InputError, match="is a folder"):
        vbi.load("experiments")
    for folder in ("bridges", "vehicles"):
        (tmp_path / folder).symlink_to(ROOT / folder)
    (tmp_path / "experiments").mkdir()
    bad = tmp_path / "experiments" / "bad.toml"
    bad.write_text(Path(EXPERIMENT).read_text().replace('time_step = "0.5 ms"', 'time_step = "0.5"'))
    with pytest.raises(vbi.InputError) as e:
        vbi.load(bad)
    line = next(i for i, l in enumerate(bad.read_text().splitlines(), 1) if 'time_step = "0.5"' in l)
    assert "bad.toml:%d: solver.time_step" % line in str(e.value)
    assert str(e.value) == cli_error("check", str(bad))
    exp = vbi.load(EXPERIMENT)
    with pytest.raises(vbi.InputError) as e:
        exp.run("N_31mph_coupled")
    assert 'run "N_31mph_coupled": no such run; the runs are: smooth_30mph_coupled, K_10mph_coupled' in str(e.value)
    with pytest.raises(KeyError, match="no channel .G7_defl.; its channels are: t, front_station"):
        exp.run("N_30mph_coupled")["G7_defl"]
    with pytest.raises(vbi.InputError, match="record=False"):
        exp.run("N_30mph_coupled", record=False)["G1_defl"]
    with pytest.raises(vbi.InputError, match="file does not exist"):
        vbi.load(EXPERIMENT, overlay="no_overlay.toml")


@pytest.mark.parametrize("experiment", sorted(str(p.relative_to(ROOT)) for p in (ROOT / "experiments").glob("*.toml")))
def test_every_shipped_experiment_loads(experiment):
    """Each, with its studies (the plug-ins registered in the module too: IH-35, approach bumps)."""
    exp = vbi.load(experiment)
    assert exp.runs and exp.name and exp.vehicle.ndof > 0


def test_an_overlay_file_loads_its_experiment(tmp_path):
    overlay = tmp_path / "damped.toml"
    overlay.write_text('schema = 1\nkind = "overlay"\nexperiment = "%s"\n[set]\n"bridge.damping.ratio" = "4 %%"\n'
                       % (ROOT / EXPERIMENT))
    exp = vbi.load(overlay)
    assert exp.bridge.damping_ratio == pytest.approx(0.04)
    assert vbi.load(EXPERIMENT, overlay=overlay).bridge.damping_ratio == pytest.approx(0.04)


def test_models_as_numpy():
    exp = vbi.load(EXPERIMENT)
    v = exp.vehicle
    assert v.M.shape == v.K.shape == v.C.shape == (v.ndof, v.ndof) and len(v.dof_names) == v.ndof
    assert np.all(np.linalg.eigvalsh(v.M) > 0) and not v.M.flags.writeable
    assert v.static_loads.sum() == pytest.approx(24000 * 4.4482216152605, rel=0.01)  # the 24-kip truck
    M, C, K = exp.bridge_matrices
    assert M.shape == K.shape == (58, 58) and exp.bridge_model.startswith("FE, 30 elements")
    modal = vbi.load(EXPERIMENT, set={"experiment.solver.bridge_form": "modal"})
    M, C, K = modal.bridge_matrices
    # modal form: M = I, K = diag(omega^2) at the modes' frequencies
    np.testing.assert_allclose(M.toarray(), np.eye(10), atol=1e-12)
    np.testing.assert_allclose(np.sqrt(K.diagonal()) / (2 * np.pi), vbi.modes(modal.bridge).frequencies_hz, rtol=1e-9)
    assert exp.bridge.length == pytest.approx(sum(s.length for s in exp.bridge.spans))
    assert [round(g.station, 6) for g in exp.bridge.gauges] == [round(g.station, 6) for g in vbi.load_bridge("bridges/brushy_creek.toml").gauges]


def test_modes_are_what_vbi_modes_writes(tmp_path):
    exp = vbi.load(EXPERIMENT)
    modes = vbi.modes(exp.bridge)
    assert cli("modes", "bridges/brushy_creek.toml", "--out", str(tmp_path / "m")).returncode == 0
    header, table = read_csv(tmp_path / "m" / "modes.csv")
    np.testing.assert_allclose(modes.frequencies_hz, table[:, header.index("frequency_hz")], rtol=1e-9)
    np.testing.assert_allclose(modes.periods_s, table[:, header.index("period_s")], rtol=1e-9)
    header, shapes = read_csv(tmp_path / "m" / "mode_shapes.csv")
    np.testing.assert_allclose(modes.stations, shapes[:, header.index("station_m")], rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(modes.shapes, shapes[:, 2:], atol=1e-7)
    assert modes.shapes.shape == (len(modes.stations), len(modes))
    assert len(vbi.modes("bridges/brushy_creek.toml", n=3)) == 3
    with pytest.raises(vbi.InputError):
        vbi.modes(exp.bridge, n=100000)


def test_diagnose_from_a_table_is_the_diagnosis_from_its_file():
    import pandas as pd

    exp = vbi.load(DIAGNOSIS)
    only = ["suspension_friction"]
    from_file = vbi.diagnose(exp, run="N_30mph", measured={"N_30mph": RECORD}, candidates=only)
    table = pd.read_csv(RECORD, comment="#")
    from_table = vbi.diagnose(exp, run="N_30mph", measured=table, candidates=only)
    assert from_file.effects == from_table.effects == ["suspension_friction"]
    assert from_table.final_nrmse == pytest.approx(from_file.final_nrmse, rel=1e-6)
    as_dict = vbi.diagnose(exp, measured={"N_30mph": {c: table[c].to_numpy() for c in table.columns}}, candidates=only)
    assert as_dict.final_nrmse == pytest.approx(from_file.final_nrmse, rel=1e-6)
    assert from_file.final_nrmse < 0.05 < from_file.baseline_nrmse
    assert from_file.suggested is None  # named: nothing merely suggested
    assert from_file.updated_model.overlay == from_file.updated_overlay
    assert '"effect": "suspension_friction"' in from_file.json()
    # A table's problem is located in the table, as a file's is in the file.
    table.iloc[5, 1] = 1e9
    with pytest.raises(vbi.InputError, match=r'^measured\["N_30mph"\] \(table; .*\):7: G1\[mm\] = 1e\+09: beyond 10 m'):
        vbi.diagnose(exp, run="N_30mph", measured=table, candidates=only)
    with pytest.raises(vbi.InputError, match="is not a candidate"):
        vbi.diagnose(exp, run="N_30mph", measured=RECORD, candidates=["friction"])
    with pytest.raises(vbi.InputError, match='no run "N_31mph"'):
        vbi.diagnose(exp, run="N_31mph", measured=RECORD)
    with pytest.raises(TypeError):
        vbi.diagnose(exp, run="N_30mph", measured=42)


def test_crossings_release_the_gil():
    """While one thread runs a crossing, the interpreter goes on: the longest pause of a Python
    loop in the main thread is far shorter than the crossing (with the GIL held it would be
    the whole crossing)."""
    exp = vbi.load(EXPERIMENT, set={"experiment.solver.time_step": "0.25 ms"})
    for attempt in range(3):  # a loaded machine may pause the loop itself: try again
        result = {}
        t = threading.Thread(target=lambda: result.update(run=exp.run("N_30mph_coupled")))
        last, longest = time.perf_counter(), 0.0
        t.start()
        while t.is_alive():
            now = time.perf_counter()
            longest, last = max(longest, now - last), now
        t.join()
        crossing = result["run"].wall_seconds
        if longest < 0.25 * crossing:
            break
    assert crossing > 0.05 and longest < 0.25 * crossing, (longest, crossing)


def test_threads_and_run_many_give_the_runs_alone():
    exp = vbi.load(EXPERIMENT)
    names = ["N_30mph_coupled", "L_30mph_coupled", "K_60mph_coupled"]
    alone = {n: exp.run(n).metrics["peak_wheel_force_ratio"] for n in names}
    many = exp.run_many(names, threads=2)
    assert [r.name for r in many] == names
    assert [r.metrics["peak_wheel_force_ratio"] for r in many] == [alone[n] for n in names]
    assert [r.name for r in exp.run_many("N_*0mph_coupled")] == ["N_%d0mph_coupled" % s for s in range(1, 7)]
    from concurrent.futures import ThreadPoolExecutor

    with ThreadPoolExecutor(2) as pool:
        threaded = list(pool.map(lambda n: exp.run(n).metrics["peak_wheel_force_ratio"], names))
    assert threaded == [alone[n] for n in names]


ISSUE_SNIPPET = """
import vbi
exp = vbi.load("experiments/brushy_creek.toml")            # bridge, vehicle, runs as objects
exp.set("bridge.damping.ratio", "3 %")                       # the same keys and units as --set
run = exp.run("N_30mph_coupled")                             # one crossing, in memory
run["G1_defl"], run["W1R_force"], run.t                      # NumPy arrays, SI; run.units
run.metrics["peak_wheel_force_ratio"]
modes = vbi.modes(exp.bridge)                                # frequencies, shapes as arrays
d = vbi.diagnose(exp, run="N_30mph", measured={"N_30mph": "data.csv"})   # or a NumPy/pandas table
d.effects, d.final_nrmse, d.updated_model
"""


def test_the_issue_snippet_as_written(tmp_path, monkeypatch):
    """Issue 20's snippet, verbatim, in a folder holding the shipped files and a data.csv (the
    shipped N_30mph record): everything up to the diagnosis runs; the diagnosis is refused with
    the located message, because brushy_creek.toml has no run "N_30mph" (the record is of
    brushy_creek_diagnosis.toml's; experiments/python/first_crossing.py runs it there)."""
    for folder in ("experiments", "bridges", "vehicles"):
        (tmp_path / folder).symlink_to(ROOT / folder)
    shutil.copy(ROOT / RECORD, tmp_path / "data.csv")
    monkeypatch.chdir(tmp_path)
    lines = ISSUE_SNIPPET.strip().splitlines()
    scope = {}
    exec("\n".join(lines[:7]), scope)
    assert scope["run"]["G1_defl"].max() > 0 and scope["modes"].frequencies_hz[0] == pytest.approx(10.0, abs=0.5)
    with pytest.raises(vbi.InputError, match=r'^experiments/brushy_creek.toml: no run "N_30mph"; its runs are: smooth_30mph_coupled K_10mph'):
        exec("\n".join(lines[7:]), scope)
