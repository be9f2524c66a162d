"""What every test of the Python package shares: the build's `bikeofc` program, a result
database of real runs of shipped specs (shrunk where the shipped one is a paper's study),
and the command line's JSON output to compare the package with.

The environment comes from ctest (tests/python/CMakeLists.txt): PYTHONPATH names the build's
package, BIKEOFC_EXECUTABLE its program, BIKEOFC_SOURCE_DIR the tree, CYCLONEDDS_URI the
loopback configuration."""

import copy
import json
import math
import os
import subprocess

import pytest

import bikeofc

SOURCE = os.environ.get("BIKEOFC_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
EXAMPLES = os.path.join(SOURCE, "schemas", "examples")


def shipped(relative):
    with open(os.path.join(EXAMPLES, relative)) as spec:
        return json.load(spec)


def cli(*arguments, check=True):
    """Runs the build's `bikeofc` with `arguments`; its completed process."""
    done = subprocess.run(
        [bikeofc.executable(), *map(str, arguments)], capture_output=True, text=True
    )
    if check and done.returncode != 0:
        raise AssertionError(f"bikeofc {' '.join(map(str, arguments))}: {done.stderr}")
    return done


def records(text):
    """The records of a --format json output: one JSON document (an array or an object), or
    JSON Lines (one object per line)."""
    text = text.strip()
    if not text:
        return []
    try:
        document = json.loads(text)
    except json.JSONDecodeError:
        return [json.loads(line) for line in text.splitlines() if line.strip()]
    return document if isinstance(document, list) else [document]


def cli_records(*arguments):
    return records(cli(*arguments).stdout)


def same_value(a, b):
    """Equal as the command line and the package give them: NaN and None both stand for the
    JSON null; numbers exactly equal (no tolerance: the same double)."""
    missing = lambda v: v is None or (isinstance(v, float) and math.isnan(v))  # noqa: E731
    if missing(a) or missing(b):
        return missing(a) and missing(b)
    if isinstance(a, (list, tuple)) or isinstance(b, (list, tuple)):
        return len(a) == len(b) and all(same_value(x, y) for x, y in zip(a, b))
    if isinstance(a, dict) or isinstance(b, dict):
        return a.keys() == b.keys() and all(same_value(a[k], b[k]) for k in a)
    if hasattr(a, "item"):  # a numpy scalar
        a = a.item()
    if hasattr(b, "item"):
        b = b.item()
    if isinstance(a, bool) or isinstance(b, bool):
        return bool(a) == bool(b) and type(a) is type(b)
    return a == b


def assert_frame_matches(frame, expected):
    """Every column of `frame`, in order, and every cell equals the command line's records."""
    assert len(expected) > 0, "the command line printed no rows to compare with"
    assert list(frame.columns) == list(expected[0].keys())
    assert len(frame) == len(expected)
    for i, row in enumerate(expected):
        for column, value in row.items():
            cell = frame[column].iloc[i]
            assert same_value(cell, value), f"row {i} column {column}: {cell!r} != {value!r}"


def results_spec():
    """One run of several kinds: quick.json as shipped; paired/crn-variance.json,
    delays/pd-rider-maps.json (the 200 ms plane), adaptive/sdp-noise-threshold.json and
    bikebot/kb-plane-boundary.json shrunk to seconds of work; quick.json as summary blocks."""
    quick = shipped("quick.json")
    paired = shipped("paired/crn-variance.json")["experiments"]
    for experiment in paired:
        experiment.update(trials=16, duration=5)
        experiment["sweep"] = {"speed_fraction": [0.9, 0.95, 1.0]}
    stability = copy.deepcopy(shipped("delays/pd-rider-maps.json")["experiments"][0])
    stability["sweep"] = [{"kb1": {"linspace": [0, 30, 4]}}, {"kb2": {"linspace": [0, 10, 3]}}]
    threshold = shipped("adaptive/sdp-noise-threshold.json")
    threshold.update(duration=5)
    threshold["sweep"] = {"speed_fraction": [1.0]}
    threshold["threshold"].update(trial_budget=48, levels=9)
    boundary = shipped("bikebot/kb-plane-boundary.json")
    boundary["boundary"].update(coarse_points=5, levels=1)
    # quick.json's trials again, stored as summary blocks ("store": "summary").
    summary = dict(quick, name="quick-summary", store="summary")
    return {"experiments": [quick, *paired, stability, threshold, boundary, summary]}


@pytest.fixture(scope="session")
def results_db(tmp_path_factory):
    """The database of results_spec(), run by bikeofc.run; (path, {name: experiment id})."""
    path = tmp_path_factory.mktemp("results") / "results.db"
    summaries = bikeofc.run(results_spec(), db=path, workers=2, progress=False)
    ids = {summary["name"]: summary["id"] for summary in summaries}
    assert all(summary["status"] == "done" for summary in summaries), summaries
    return str(path), ids
