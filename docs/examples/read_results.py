#!/usr/bin/env python3
"""Loads one experiment's per-point and per-trial tables from a bikeofc result database.

    python3 docs/examples/read_results.py bikeofc.db [EXPERIMENT_ID]

Standard library only (sqlite3, json); with pandas installed it also builds DataFrames.
The database is opened read-only, as `bikeofc results` opens it. Columns: docs/DATABASE.md.

The bikeofc Python package (docs/PYTHON.md) gives the same tables in one call each, computed
by the command line's own code: bikeofc.open(path).experiment(id).points() and .trials().
Computing aggregates yourself, keep `results`' convention: skid % over all trials, the means
and sds of rms_cog_lean, max_curvature and max_steer_rate over the trials WITHOUT skid (a
skidded trial's RMS lean covers only the seconds before its skid and is no comparable
measure).
"""
import json
import sqlite3
import sys


def connect(path):
    db = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    db.row_factory = sqlite3.Row
    return db


def per_point(db, experiment_id):
    """point_summary rows, each with its swept values as columns (values_json unpacked)."""
    rows = []
    for row in db.execute(
        "SELECT * FROM point_summary WHERE experiment_id = ? ORDER BY point", (experiment_id,)
    ):
        record = dict(row)
        record.update(json.loads(record.pop("values_json")))
        rows.append(record)
    return rows


def per_trial(db, experiment_id):
    """trials rows joined with their point's swept values; skid and fell as booleans."""
    rows = []
    for row in db.execute(
        "SELECT t.*, p.values_json FROM trials t JOIN points p "
        "ON p.experiment_id = t.experiment_id AND p.point = t.point "
        "WHERE t.experiment_id = ? ORDER BY t.point, t.trial",
        (experiment_id,),
    ):
        record = dict(row)
        record.update(json.loads(record.pop("values_json")))
        record["skid"] = bool(record["skid"])
        record["fell"] = bool(record["fell"])
        rows.append(record)
    return rows


def main():
    path = sys.argv[1] if len(sys.argv) > 1 else "bikeofc.db"
    db = connect(path)
    if len(sys.argv) > 2:
        experiment_id = int(sys.argv[2])
    else:
        experiment_id = db.execute("SELECT MAX(id) FROM experiments WHERE kind = 'trials'").fetchone()[0]
    name, axes = db.execute(
        "SELECT name, axes_json FROM experiments WHERE id = ?", (experiment_id,)
    ).fetchone()
    axes = json.loads(axes)
    points = per_point(db, experiment_id)
    trials = per_trial(db, experiment_id)
    print(f"experiment {experiment_id} {name!r}: {len(points)} points, {len(trials)} trials")
    for p in points:
        swept = ", ".join(f"{axis} = {p[axis]}" for axis in axes)
        print(f"  point {p['point']} ({swept}): {p['skid_pct']:.1f}% skid "
              f"[{p['skid_ci_low']:.1f}, {p['skid_ci_high']:.1f}] of {p['trials']} trials")
    try:
        import pandas as pd
    except ImportError:
        return
    points_frame = pd.DataFrame(points)
    trials_frame = pd.DataFrame(trials)
    print(points_frame[["point", *axes, "skid_pct", "rms_cog_lean_mean"]].to_string(index=False))
    # Over the trials without skid, as point_summary's rms_cog_lean_mean (and `results`).
    steady = trials_frame[~trials_frame["skid"]]
    print(steady.groupby(axes)["rms_cog_lean"].describe())


if __name__ == "__main__":
    main()
