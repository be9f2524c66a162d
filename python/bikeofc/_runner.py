"""Sweeps from Python through the `bikeofc` program: `run` (embedded: a coordinator and local
workers, as `bikeofc run`), and `submit`, `status`, `cancel` against a deployment. The
program is run as a child process, so that a sweep from Python is exactly the command's
(resume, progress, Ctrl-C, exit codes)."""

import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import threading

import pandas as pd

from . import _bikeofc

_EXIT_USAGE = 2
_EXIT_INTERRUPTED = 130


def executable():
    """The `bikeofc` program the sweeps run: $BIKEOFC_EXECUTABLE, else the build tree's (for the
    package in a build directory), else the one installed beside this package (PREFIX/bin),
    else `bikeofc` on the PATH. Raises bikeofc.Failure when there is none."""
    candidates = [os.environ.get("BIKEOFC_EXECUTABLE")]
    try:
        from . import _build_paths  # written into a build tree only

        candidates.append(_build_paths.BIKEOFC_EXECUTABLE)
    except ImportError:
        pass
    here = os.path.dirname(os.path.abspath(__file__))
    # PREFIX/lib/python3/dist-packages/bikeofc -> PREFIX/bin/bikeofc
    candidates.append(os.path.join(here, "..", "..", "..", "..", "bin", "bikeofc"))
    candidates.append(shutil.which("bikeofc"))
    for candidate in candidates:
        if candidate and os.path.isfile(candidate) and os.access(candidate, os.X_OK):
            return os.path.normpath(candidate)
    raise _bikeofc.Failure(
        "no bikeofc program found (set BIKEOFC_EXECUTABLE, or put bikeofc on the PATH)"
    )


def _json_records(text):
    """The records of a --format json output: one JSON document (an object or an array) or
    one object per line."""
    text = text.strip()
    if not text:
        return []
    try:
        document = json.loads(text)
    except json.JSONDecodeError:
        return [json.loads(line) for line in text.splitlines() if line.strip()]
    return document if isinstance(document, list) else [document]


def _raise_for(code, command, message):
    message = message.strip() or f"bikeofc {command} exited with code {code}"
    if message.startswith("error: "):
        message = message[len("error: ") :]
    if code == _EXIT_USAGE:
        raise _bikeofc.BadInput(message)
    if code == _EXIT_INTERRUPTED:
        raise KeyboardInterrupt(message)
    raise _bikeofc.Failure(message)


def _spec_file(spec, directory):
    """The path of the spec: a path as given, a dict written to a file in `directory`."""
    if isinstance(spec, (str, os.PathLike)):
        return os.fspath(spec)
    if isinstance(spec, dict):
        path = os.path.join(directory, "spec.json")
        with open(path, "w") as out:
            json.dump(spec, out)
        return path
    raise _bikeofc.BadInput(f"spec = {spec!r}: must be a path or a dict (an experiment spec)")


def _forward(stream, sink, lines):
    for line in iter(stream.readline, ""):
        lines.append(line)
        if sink is not None:
            sink.write(line)
            sink.flush()


def _call(command, arguments, show_progress=False):
    """Runs `bikeofc COMMAND ARGUMENTS...`, returns its standard output. Its standard error
    (progress, messages) goes to sys.stderr when show_progress; on Ctrl-C the child is
    interrupted too, left to stop cleanly, and KeyboardInterrupt raised."""
    # A process group of its own: a terminal's Ctrl-C reaches this process alone, which
    # passes it on to the child alone (below), so that `bikeofc run` stops its own services
    # in order; SIGINT to the whole group would reach its coordinator and workers at once.
    child = subprocess.Popen(
        [executable(), command, *arguments],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
    )
    errors = []
    relay = threading.Thread(
        target=_forward, args=(child.stderr, sys.stderr if show_progress else None, errors)
    )
    relay.daemon = True
    relay.start()
    try:
        output = child.stdout.read()
        child.wait()
    except KeyboardInterrupt:
        child.send_signal(signal.SIGINT)
        child.wait()
        relay.join()
        raise
    relay.join()
    if child.returncode != 0:
        _raise_for(child.returncode, command, "".join(errors))
    return output


def run(spec, db="bikeofc.db", workers=None, threads_per_worker=None, new=False, progress=True):
    """Runs the experiments of `spec` (a path, or a dict: one experiment, or {"experiments":
    [...]}) with a local coordinator and workers, as `bikeofc run SPEC --db DB` does: into the
    result database `db`, continuing an unfinished experiment of the same spec, and returning
    a done one's summary without running it ("already done"), unless new=True. Progress goes to sys.stderr unless progress=False. Ctrl-C stops the run
    cleanly (the same call continues it later) and raises KeyboardInterrupt.

    Returns the summary of each experiment (dicts with id, name, status, results_done, ...:
    `bikeofc run --format json`); open(db).experiment(id) reads its results. Raises
    bikeofc.BadInput for an invalid spec (naming the field), bikeofc.Failure when an
    experiment failed or was cancelled."""
    with tempfile.TemporaryDirectory(prefix="bikeofc-spec-") as directory:
        arguments = [_spec_file(spec, directory), "--db", os.fspath(db), "--format", "json"]
        if workers is not None:
            arguments += ["--workers", str(int(workers))]
        if threads_per_worker is not None:
            arguments += ["--threads-per-worker", str(int(threads_per_worker))]
        if new:
            arguments.append("--new")
        if not progress:
            arguments.append("--quiet")
        return _json_records(_call("run", arguments, show_progress=progress))


def _deployment_arguments(deployment, domain):
    arguments = []
    if deployment is not None:
        arguments += ["--deployment", str(deployment)]
    if domain is not None:
        arguments += ["--domain", str(int(domain))]
    return arguments


def submit(spec, deployment=None, domain=None):
    """Submits `spec` (a path or a dict) to the deployment's coordinator, as `bikeofc submit`
    (the deployment: as given, else from the environment, docs in README "Deployments").
    Returns the new experiments' ids."""
    with tempfile.TemporaryDirectory(prefix="bikeofc-spec-") as directory:
        arguments = [_spec_file(spec, directory), "--format", "json"]
        output = _call("submit", arguments + _deployment_arguments(deployment, domain))
    records = _json_records(output)
    return list(records[0]["experiments"]) if records else []


def status(id=None, deployment=None, domain=None, db=None):
    """The progress of the experiments (all, or `id`), as `bikeofc status --format json`: from
    the deployment's coordinator, or read from the database `db`. A DataFrame, one row per
    experiment."""
    arguments = [] if id is None else [str(int(id))]
    arguments += ["--format", "json"]
    if db is not None:
        arguments += ["--db", os.fspath(db)]
    else:
        arguments += _deployment_arguments(deployment, domain)
    return pd.DataFrame(_json_records(_call("status", arguments)))


def cancel(id, deployment=None, domain=None):
    """Cancels the running experiment `id`, as `bikeofc cancel ID --format json`; returns the
    command's answer (a dict)."""
    arguments = [str(int(id)), "--format", "json"]
    records = _json_records(_call("cancel", arguments + _deployment_arguments(deployment, domain)))
    return records[0] if records else {}
