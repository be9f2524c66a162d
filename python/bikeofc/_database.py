"""A result database, read-only: the tables of `bikeofc experiments`, `results` and `compare`
as DataFrames. Every row is computed by the command line's own code (the native module links
it), so a DataFrame holds exactly the numbers `bikeofc results --format json` prints."""

import json
import os

import pandas as pd

from . import _bikeofc


def _frame(table):
    """A table of the native module as a DataFrame. A column with no value at all (JSON null in
    every row: skid_time without skids, the means of a point whose trials all skidded) is a
    number column of NaN, as pandas has missing numbers, not one of None objects."""
    frame = pd.DataFrame(table["data"], columns=table["columns"])
    for column in frame.columns:
        if frame[column].dtype == object and frame[column].isna().all():
            frame[column] = frame[column].astype(float)
    return frame


def open(path):  # noqa: A001 (the package's entry point reads as bikeofc.open)
    """Opens the result database at `path` read-only (it must exist; nothing is ever written,
    so reading while a coordinator or `bikeofc run` writes is safe).

    Raises bikeofc.Failure if the file is missing or is not a bikeofc database."""
    return Database(path)


def _point_label(experiment, point):
    if isinstance(point, str):
        return point
    if isinstance(point, tuple) and len(point) == 2:
        return f"{int(point[0])}:{int(point[1])}"
    if experiment is not None and isinstance(point, int) and not isinstance(point, bool):
        return f"{experiment}:{point}"
    raise _bikeofc.BadInput(
        f"point = {point!r}: a point is 'EXPERIMENT:POINT', (experiment, point)"
        + (", or a point index of this experiment" if experiment is not None else "")
    )


class Database:
    """A bikeofc result database opened read-only (see bikeofc.open)."""

    def __init__(self, path):
        self._native = _bikeofc.Database(os.fspath(path))

    @property
    def path(self):
        return self._native.path

    def experiments(self):
        """One row per experiment, as `bikeofc experiments --format json` (id, name, status,
        kind, results, results_done, results_total, results_failed, created_at, updated_at,
        core_version, spec_hash, axes) with its seed and spec text."""
        rows = self._native.experiments()
        columns = {}  # every key of every row, in order ("message" only where there is one)
        for row in rows:
            columns.update(dict.fromkeys(row))
        return pd.DataFrame(rows, columns=list(columns) or ["id", "name", "status", "kind"])

    def experiment(self, id):
        """The experiment `id` (bikeofc.BadInput if there is none)."""
        return Experiment(self, self._native.experiment(int(id)))

    __getitem__ = experiment

    def compare(self, a, b, confidence=0.95):
        """`bikeofc compare A B --format json`: the difference between two sweep points
        ('EXPERIMENT:POINT' or (experiment, point)), paired when both use common random
        numbers. A dict with the command's keys."""
        return self._native.compare(_point_label(None, a), _point_label(None, b), float(confidence))

    def close(self):
        self._native = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __repr__(self):
        return f"bikeofc.Database({self.path!r})"


class Experiment:
    """One stored experiment: its row of experiments() as attributes (id, name, status, kind,
    axes, seed, spec, ...) and its results as DataFrames. The attributes are read when the
    experiment is taken from the database; refresh() reads them again."""

    def __init__(self, database, row):
        self._database = database
        self._row = row

    def __getattr__(self, name):
        row = self.__dict__.get("_row", {})
        if name in row:
            return row[name]
        raise AttributeError(name)

    @property
    def spec(self):
        """The experiment's spec as stored (a dict)."""
        return json.loads(self._row["spec"])

    def refresh(self):
        self._row = self._database._native.experiment(self.id)
        return self

    def points(self):
        """`bikeofc results ID --format json`: one row per point, with its swept values, trials,
        skids, skid_pct with its Wilson 95% interval (skid_ci_low, skid_ci_high, in %), and over
        the trials without skid (steady_trials of them) the mean and sd of rms_cog_lean and
        max_curvature and the mean of max_steer_rate (NaN where there are none)."""
        return _frame(self._database._native.points(self.id))

    def trials(self, point=None, parameters=False):
        """`bikeofc results ID --trials --format json`: one row per stored trial (of `point`
        only, if given), with its point's swept values as columns, its seed (the experiment's:
        a trial's random stream is keyed by seed, point and trial), every result field, the
        worker, its run time and core version. parameters=True: also every parameter of the
        point (parameters()), after those columns."""
        trials = _frame(self._database._native.trials(self.id, point))
        if not parameters:
            return trials
        every = self.parameters()
        every = every.drop(columns=[c for c in every.columns if c in trials.columns and c != "point"])
        return trials.merge(every, on="point", how="left")

    def parameters(self):
        """One row per point of a trials or stability experiment with every parameter it ran
        with (the database's points table: the swept ones and those the experiment fixes)."""
        return _frame(self._database._native.point_parameters(self.id))

    def failed_jobs(self):
        """The jobs that failed for good: why results are missing."""
        rows = self._database._native.failed_jobs(self.id)
        return pd.DataFrame(rows, columns=["point", "first_trial", "count", "error", "failed_at"])

    def compare(self, a, b, confidence=0.95):
        """compare() of two points of this experiment (point indices) or of any two points."""
        return self._database.compare(
            _point_label(self.id, a), _point_label(self.id, b), confidence
        )

    def __repr__(self):
        return (
            f"bikeofc.Experiment(id={self.id}, name={self.name!r}, kind={self.kind!r}, "
            f"status={self.status!r})"
        )


def _kind_table(method, doc):
    """Experiment's method `method`: the rows of its kind's own table, `results ID --format
    json`'s (the native module's method of that name)."""

    def table(self):
        return _frame(getattr(self._database._native, method)(self.id))

    table.__name__ = method
    table.__qualname__ = "Experiment." + method
    table.__doc__ = doc
    return table


# Each kind's own table (stability, thresholds, boundaries), as the kinds' reports name it
# (kinds/<kind>/report/<kind>_report.hpp's kPythonTable), in the kinds' order.
for _method, _doc in _bikeofc.kind_tables:
    setattr(Experiment, _method, _kind_table(_method, _doc))
