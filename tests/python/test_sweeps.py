"""Sweeps from Python: bikeofc.run with a dict or a path, a database read while a sweep
writes it, Ctrl-C, and submit / status / cancel against a real deployment (a coordinator
and a worker on a DDS domain of this test's own)."""

import contextlib
import fcntl
import os
import random
import signal
import subprocess
import sys
import threading
import time

import pytest

import bikeofc
from conftest import EXAMPLES, cli_records, shipped


def test_run_with_a_path_resumes_and_is_read_back(tmp_path):
    path = tmp_path / "quick.db"
    (summary,) = bikeofc.run(os.path.join(EXAMPLES, "quick.json"), db=path, workers=1,
                             progress=False)
    assert summary["status"] == "done" and summary["results_done"] == 24
    points = bikeofc.open(path).experiment(summary["id"]).points()
    assert points.trials.tolist() == [8, 8, 8]
    # The same spec again: nothing unfinished to resume, so a fresh copy only with new=True.
    (again,) = bikeofc.run(os.path.join(EXAMPLES, "quick.json"), db=path, workers=1,
                           progress=False, new=True)
    assert again["id"] != summary["id"]


def test_a_database_reads_consistently_while_a_sweep_writes_it(tmp_path):
    spec = shipped("quick.json")
    spec.update(name="quick-longer", trials=1000, duration=60)  # seconds of work
    path = tmp_path / "live.db"
    outcome = {}
    runner = threading.Thread(
        target=lambda: outcome.update(summaries=bikeofc.run(spec, db=path, workers=1,
                                                            threads_per_worker=1,
                                                            progress=False))
    )
    runner.start()
    reads, seen_partial = 0, False
    try:
        while runner.is_alive():
            if not path.exists():
                time.sleep(0.05)
                continue
            try:
                database = bikeofc.open(path)
                experiments = database.experiments()
            except bikeofc.Failure:  # the schema is not written yet
                time.sleep(0.05)
                continue
            if experiments.empty:
                continue
            experiment = database.experiment(int(experiments.id.iloc[0]))
            points = experiment.points()
            trials = experiment.trials()
            reads += 1
            # Each read is a consistent snapshot: within bounds, and the trials (read after
            # the points) hold at least what the points counted.
            assert (points.trials <= 1000).all() and len(trials) <= 3000
            stored = trials.groupby("point").size()
            for _, point in points.iterrows():
                assert stored.get(point.point, 0) >= point.trials
            seen_partial |= 0 < len(trials) < 3000
            time.sleep(0.02)
    finally:
        runner.join()
    assert outcome["summaries"][0]["status"] == "done"
    assert reads > 0
    assert seen_partial, "no read fell inside the sweep"
    final = bikeofc.open(path).experiment(outcome["summaries"][0]["id"])
    assert final.points().trials.tolist() == [1000, 1000, 1000]


def test_ctrl_c_stops_a_run_cleanly(tmp_path):
    spec = shipped("quick.json")
    spec.update(name="interrupted", trials=20000, duration=60)  # a minute of work
    path = tmp_path / "interrupted.db"
    script = (
        "import sys, bikeofc\n"
        "try:\n"
        f"    bikeofc.run({spec!r}, db={str(path)!r}, workers=1, progress=False)\n"
        "except KeyboardInterrupt:\n"
        "    sys.exit(42)\n"
    )
    child = subprocess.Popen([sys.executable, "-c", script], start_new_session=True)
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        time.sleep(0.2)
        if path.exists():
            with contextlib.suppress(bikeofc.Error):
                experiments = bikeofc.open(path).experiments()
                if not experiments.empty and experiments.results_done.iloc[0] > 0:
                    break
    interrupted = time.monotonic()
    os.killpg(child.pid, signal.SIGINT)  # as a terminal's Ctrl-C: the whole process group
    assert child.wait(timeout=60) == 42  # KeyboardInterrupt raised by bikeofc.run
    assert time.monotonic() - interrupted < 10  # stopped, not waited out
    (row,) = bikeofc.open(path).experiments().to_dict("records")
    # Left resumable (not done, not failed), and with nothing running it, interrupted: the
    # same call continues it.
    assert row["status"] == "interrupted" and 0 < row["results_done"] < 60000


@contextlib.contextmanager
def domain_lease():
    """A DDS domain id no other test holds (the lock files of tests/runner/runner_harness)."""
    for domain in random.sample(range(1, 231), 230):
        lock = open(f"/tmp/bikeofc-test-domain-{domain}.lock", "w")
        try:
            fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            lock.close()
            continue
        try:
            yield domain
        finally:
            lock.close()
        return
    raise RuntimeError("no free DDS domain id")


def test_submit_status_and_cancel_against_a_deployment(tmp_path):
    program = bikeofc.executable()
    directory = os.path.dirname(os.path.dirname(program))
    coordinator = os.path.join(directory, "coordinator", "bikeofc-coordinator")
    worker = os.path.join(directory, "worker", "bikeofc-worker")
    if not os.path.exists(coordinator):  # an installed tree
        coordinator = os.path.join(os.path.dirname(program), "bikeofc-coordinator")
        worker = os.path.join(os.path.dirname(program), "bikeofc-worker")
    with domain_lease() as domain:
        database = tmp_path / "service.db"
        log = open(tmp_path / "services.log", "w")
        services = [
            subprocess.Popen([coordinator, "--db", str(database), "--domain", str(domain)],
                             stdout=log, stderr=log),
            subprocess.Popen([worker, "--threads", "1", "--domain", str(domain)],
                             stdout=log, stderr=log),
        ]
        try:
            quick = shipped("quick.json")
            (done_id,) = bikeofc.submit(quick, domain=domain)
            long = dict(quick, name="long", trials=5000, duration=60)
            (long_id,) = bikeofc.submit(long, domain=domain)
            deadline = time.monotonic() + 90
            while time.monotonic() < deadline:
                status = bikeofc.status(done_id, domain=domain)
                if status.status.iloc[0] == "done":
                    break
                time.sleep(0.3)
            assert status.status.iloc[0] == "done"
            answer = bikeofc.cancel(long_id, domain=domain)
            assert answer
            everything = bikeofc.status(domain=domain)
            by_id = dict(zip(everything.id, everything.status))
            assert by_id[done_id] == "done" and by_id[long_id] == "cancelled"
            # The database as `status --db` reads it, and the package's own reading.
            assert bikeofc.status(db=database).set_index("id").status[long_id] == "cancelled"
            assert bikeofc.open(database).experiment(done_id).points().trials.sum() == 24
            with pytest.raises(bikeofc.BadInput):
                bikeofc.cancel(long_id, domain=domain)  # no longer running
        finally:
            for service in services:
                service.send_signal(signal.SIGTERM)
            for service in services:
                try:
                    service.wait(timeout=20)
                except subprocess.TimeoutExpired:
                    service.kill()
                    service.wait()
            log.close()
