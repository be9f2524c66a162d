"""The worked example docs/examples/fig9.py reproduces [M] Fig 9 from a database of the
shipped study-3 spec, run as shipped (2 x 13 points of 100 trials of 60 s), and draws the
numbers of `bikeofc results`. Its figure is left in $BIKEOFC_FIGURE_DIR (build/python/)."""

import importlib.util
import os
import subprocess
import sys

import numpy as np
import pytest

import bikeofc
from conftest import EXAMPLES, SOURCE

EXAMPLE = os.path.join(SOURCE, "docs", "examples", "fig9.py")


@pytest.fixture(scope="module")
def study3_db(tmp_path_factory):
    path = tmp_path_factory.mktemp("study3") / "study3.db"
    summaries = bikeofc.run(os.path.join(EXAMPLES, "maris2023", "study3-speed.json"), db=path,
                            workers=2, progress=False)
    assert [s["status"] for s in summaries] == ["done", "done"]
    return path


def test_the_example_draws_fig9_from_the_results_numbers(study3_db, tmp_path):
    out = os.path.join(os.environ.get("BIKEOFC_FIGURE_DIR", str(tmp_path)), "fig9.png")
    done = subprocess.run([sys.executable, EXAMPLE, str(study3_db), out], capture_output=True,
                          text=True)
    assert done.returncode == 0, done.stderr
    with open(out, "rb") as png:
        assert png.read(8) == b"\x89PNG\r\n\x1a\n"

    spec = importlib.util.spec_from_file_location("fig9", EXAMPLE)
    example = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(example)
    figure = example.fig9(str(study3_db), str(tmp_path / "again.png"))
    database = bikeofc.open(study3_db)
    for column, row in enumerate(database.experiments().itertuples()):
        points = database.experiment(row.id).points()
        skid, lean = figure.axes[2 * 0 + column], figure.axes[2 + column]
        np.testing.assert_array_equal(np.asarray(skid.lines[0].get_ydata(), float), points.skid_pct)
        np.testing.assert_array_equal(np.asarray(lean.lines[0].get_ydata(), float),
                                      points.rms_cog_lean_mean)
    # [M] study 3 on the SDP: no skid at the true speed, every trial skids at 0.9 and 1.1.
    sdp = database.experiment(1).points().set_index("speed_fraction")
    assert sdp.skid_pct[1.0] == 0 and sdp.skid_pct[0.9] == 100 and sdp.skid_pct[1.1] == 100
