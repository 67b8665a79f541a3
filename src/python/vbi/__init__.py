"""vbi — coupled vehicle–bridge interaction from Python (docs/python.md).

    import vbi
    exp = vbi.load("experiments/brushy_creek.toml")   # bridge, vehicle, runs as objects
    exp.set("bridge.damping.ratio", "3 %")             # the keys and units of `vbi run --set`
    run = exp.run("N_30mph_coupled")                   # one crossing, in memory
    run["G1_defl"], run.t, run.units                   # NumPy views of the SI history
    run.metrics["peak_wheel_force_ratio"]
    modes = vbi.modes(exp.bridge)                      # frequencies [Hz], shapes
    d = vbi.diagnose(exp2, run="N_30mph", measured={"N_30mph": "N_30mph.csv"})

Everything is SI (s, m, N, N*m, m/s^2, kg); inputs are texts with units, as in the files.
Errors are vbi.InputError (a ValueError) with the message the command line prints, located by
file, line and key or by the setting that caused it; vbi.SolverError when a run fails.
Crossings release the GIL: Python threads run them side by side.
"""

import os
import tempfile

from ._vbi import (  # noqa: F401  (the compiled part: src/python/*.cpp)
    Bridge,
    Diagnosis,
    Experiment,
    Gauge,
    InputError,
    InternalError,
    Modes,
    Run,
    SolverError,
    Span,
    Vehicle,
    load,
    load_bridge,
    modes,
)
from . import _vbi

for _c in (Bridge, Diagnosis, Experiment, Gauge, InputError, InternalError, Modes, Run, SolverError, Span, Vehicle):
    _c.__module__ = "vbi"  # tracebacks say vbi.InputError

__all__ = [
    "Bridge", "Diagnosis", "Experiment", "Gauge", "InputError", "InternalError", "Modes", "Run",
    "SolverError", "Span", "Vehicle", "diagnose", "load", "load_bridge", "modes",
]


def _run_to_pandas(self):
    """The history as a pandas DataFrame (a copy), columns named by channel, SI."""
    import pandas

    return pandas.DataFrame(self.data.copy(), columns=self.channels)


Run.to_pandas = _run_to_pandas


def _is_path(x):
    return isinstance(x, (str, bytes, os.PathLike))


def _table_columns(table):
    """(header, 2-D float array) of a pandas DataFrame, a dict of columns or a NumPy
    structured array; the first column is the time, as in a measured CSV file."""
    import numpy

    if hasattr(table, "columns") and hasattr(table, "to_numpy"):  # pandas.DataFrame
        header = [str(c) for c in table.columns]
        values = table.to_numpy(dtype=float)
    elif isinstance(table, dict):
        header = [str(c) for c in table]
        values = numpy.column_stack([numpy.asarray(v, dtype=float) for v in table.values()])
    elif getattr(getattr(table, "dtype", None), "names", None):  # structured array
        header = list(table.dtype.names)
        values = numpy.column_stack([numpy.asarray(table[n], dtype=float) for n in header])
    else:
        raise TypeError(
            "a measured record is a CSV file name, a pandas DataFrame, a dict of columns or a NumPy "
            "structured array whose first column is the time (t_s, ...), not %s" % type(table).__name__)
    if values.ndim != 2 or values.shape[1] != len(header):
        raise InputError("a measured table must have one column per name (%d names, shape %s)"
                         % (len(header), values.shape))
    return header, values


def diagnose(experiment, run=None, measured=None, candidates=None, max_iterations=0):
    """Names the effect the model misses from measured records (`vbi diagnose`,
    docs/diagnose.md), on `experiment` with the overlay set on it.

    measured: {run name: record} or one record for `run`; a record is a measured CSV file
    (docs/diagnose.md's format), or a table — a pandas DataFrame, a dict of columns or a NumPy
    structured array — with the file's columns (first the time: `t_s`, then channels such as
    `G1[mm]`, `S1_mm`). `run`: a run name (or list), paired with `measured` when it is one
    record, else the measured runs to use (default: all of them). candidates: names to try
    (default: all). Returns a vbi.Diagnosis (effect, effects, parameters, final_nrmse,
    updated_model, ...). The crossings run with the GIL released.
    """
    if measured is None:
        raise InputError("vbi.diagnose needs measured={run: record} (a CSV file or a table)")
    runs = [run] if isinstance(run, str) else list(run) if run is not None else None
    if not isinstance(measured, dict):
        if runs is None or len(runs) != 1:
            raise InputError("vbi.diagnose: measured is one record; name its run with run=\"...\"")
        measured = {runs[0]: measured}
    elif runs is not None:
        for r in runs:
            if r not in measured:
                raise InputError("vbi.diagnose: run \"%s\" has no measured record (measured names: %s)"
                                 % (r, ", ".join(measured)))
        measured = {r: measured[r] for r in runs}
    pairs, written = [], {}
    with tempfile.TemporaryDirectory(prefix="vbi-measured-") as folder:
        for i, (name, record) in enumerate(measured.items()):
            if _is_path(record):
                pairs.append((name, os.fsdecode(record)))
                continue
            import numpy

            header, values = _table_columns(record)
            path = os.path.join(folder, "measured_%d.csv" % i)
            with open(path, "w") as f:
                f.write(",".join(header) + "\n")
                numpy.savetxt(f, values, delimiter=",", fmt="%.17g")
            written[path] = name
            pairs.append((name, path))
        try:
            return _vbi._diagnose(experiment, pairs, list(candidates or []), max_iterations)
        except InputError as e:
            # A table's problems name the table, not the scratch file it was written to.
            text = str(e)
            for path, name in written.items():
                text = text.replace(path, 'measured["%s"] (table; line 1 = its header, line k+2 = row k)' % name)
            raise InputError(text) from None
