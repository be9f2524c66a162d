"""bikeofc from Python: result databases as pandas DataFrames, single points through the C++
core, and sweeps, with the numbers the command line prints (docs/PYTHON.md).

    import bikeofc
    db = bikeofc.open("bikeofc.db")
    db.experiments()                       # `bikeofc experiments`
    e = db.experiment(1)
    e.points()                             # `bikeofc results 1`: aggregates and intervals
    e.trials()                             # `bikeofc results 1 --trials`, tidy
    db.compare("2:6", "2:7")               # `bikeofc compare 2:6 2:7`
    bikeofc.trial(model="sdp", noise=0.015, trials=100, seed=1)   # `bikeofc trial --json`
    bikeofc.run("schemas/examples/quick.json", db="quick.db")    # `bikeofc run`

Errors are bikeofc.BadInput (a ValueError naming the field, the value and what is allowed;
the command line's exit code 2) or bikeofc.Failure (a RuntimeError: what the command line
reports with exit code 1). Both are bikeofc.Error.
"""

from ._bikeofc import BadInput, Error, Failure, build_flags, core_semantic_version, core_version
from ._database import Database, Experiment, open
from ._points import Eigenvalues, eigen, model, parameters, stability, trial
from ._runner import cancel, executable, run, status, submit

__version__ = core_semantic_version

__all__ = [
    "BadInput",
    "Database",
    "Eigenvalues",
    "Error",
    "Experiment",
    "Failure",
    "build_flags",
    "cancel",
    "core_version",
    "eigen",
    "executable",
    "model",
    "open",
    "parameters",
    "run",
    "stability",
    "status",
    "submit",
    "trial",
]
