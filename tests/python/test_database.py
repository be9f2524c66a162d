"""The result database from Python equals the command line's own output: every column of
every DataFrame against `bikeofc results --format json`, `results --trials`, `experiments`
and `compare`, on real runs of shipped specs (conftest.results_spec)."""

import pytest

import bikeofc
from conftest import assert_frame_matches, cli_records, same_value


def test_experiments_are_the_command_lines(results_db):
    path, ids = results_db
    frame = bikeofc.open(path).experiments()
    expected = cli_records("experiments", "--db", path, "--format", "json")
    assert len(frame) == len(expected) == len(ids)
    for i, row in enumerate(expected):
        for key, value in row.items():
            assert same_value(frame[key].iloc[i], value), key


@pytest.mark.parametrize(
    "name", ["quick", "crn-study3-speed-independent", "crn-study3-speed-common"]
)
def test_points_are_the_results_commands(results_db, name):
    path, ids = results_db
    experiment = bikeofc.open(path).experiment(ids[name])
    points = experiment.points()
    assert_frame_matches(points, cli_records("results", ids[name], "--db", path, "--format", "json"))
    # The conventions of `results`: the means are over the trials without skid.
    trials = experiment.trials()
    for _, point in points.iterrows():
        steady = trials[(trials.point == point.point) & ~trials.skid]
        assert point.steady_trials == len(steady)
        if len(steady) > 0:
            assert point.rms_cog_lean_mean == pytest.approx(steady.rms_cog_lean.mean(), rel=1e-12)


@pytest.mark.parametrize("name", ["quick", "crn-study3-speed-common", "sdp-noise-threshold"])
def test_trials_are_the_results_commands_trials(results_db, name):
    path, ids = results_db
    trials = bikeofc.open(path).experiment(ids[name]).trials()
    expected = cli_records("results", ids[name], "--db", path, "--trials", "--format", "json")
    assert_frame_matches(trials, expected)
    assert trials.skid.dtype == bool


def test_a_summary_experiments_points_are_its_trials_aggregates(results_db):
    path, ids = results_db
    database = bikeofc.open(path)
    summary = database.experiment(ids["quick-summary"])
    points = summary.points()
    assert_frame_matches(
        points, cli_records("results", ids["quick-summary"], "--db", path, "--format", "json")
    )
    # The same trials stored as rows (quick): counts exact, means and sds within 1e-12.
    rows = database.experiment(ids["quick"]).points()
    for column in points.columns:
        for a, b in zip(points[column], rows[column]):
            if isinstance(b, float) and b == b:
                assert a == pytest.approx(b, rel=1e-12), column
            else:
                assert same_value(a, b), column
    with pytest.raises(bikeofc.BadInput, match="stores summaries"):
        summary.trials()


def test_trials_of_one_point(results_db):
    path, ids = results_db
    experiment = bikeofc.open(path).experiment(ids["quick"])
    one = experiment.trials(point=1)
    assert set(one.point) == {1} and len(one) == 8
    assert one.speed_fraction.unique().tolist() == [1.0]


def test_stability_is_the_results_commands(results_db):
    path, ids = results_db
    name = "wyl-fig11-13-kb-plane-200ms"
    frame = bikeofc.open(path).experiment(ids[name]).stability()
    assert_frame_matches(frame, cli_records("results", ids[name], "--db", path, "--format", "json"))
    assert len(frame) == 12 and frame.analysed.all()


def test_thresholds_are_the_results_commands(results_db):
    path, ids = results_db
    name = "sdp-noise-threshold"
    frame = bikeofc.open(path).experiment(ids[name]).thresholds()
    assert_frame_matches(frame, cli_records("results", ids[name], "--db", path, "--format", "json"))


def test_boundaries_are_the_results_commands(results_db):
    path, ids = results_db
    name = "wyl-kb-plane-bikebot-boundary"
    frame = bikeofc.open(path).experiment(ids[name]).boundaries()
    assert_frame_matches(frame, cli_records("results", ids[name], "--db", path, "--format", "json"))


@pytest.mark.parametrize(
    "a, b",
    [
        (("crn-study3-speed-common", 0), ("crn-study3-speed-common", 1)),
        (("crn-study3-speed-independent", 1), ("crn-study3-speed-independent", 2)),
        (("crn-study3-speed-common", 2), ("crn-study3-speed-independent", 2)),
    ],
)
def test_compare_is_the_compare_commands(results_db, a, b):
    path, ids = results_db
    first, second = f"{ids[a[0]]}:{a[1]}", f"{ids[b[0]]}:{b[1]}"
    database = bikeofc.open(path)
    ours = database.compare(first, second)
    (expected,) = cli_records("compare", first, second, "--db", path, "--format", "json")
    assert list(ours) == list(expected)
    assert same_value(ours, expected)
    assert ours["paired"] == (a[0] == b[0] == "crn-study3-speed-common")
    # The same through an experiment's point indices and (experiment, point) tuples.
    if a[0] == b[0]:
        assert database.experiment(ids[a[0]]).compare(a[1], b[1]) == ours
    assert database.compare((ids[a[0]], a[1]), (ids[b[0]], b[1]), confidence=0.9) == (
        database.compare(first, second, 0.9)
    )


def test_every_parameter_of_a_point_is_a_column(results_db):
    path, ids = results_db
    experiment = bikeofc.open(path).experiment(ids["quick"])
    every = experiment.parameters()
    assert every.point.tolist() == [0, 1, 2]
    assert every.speed_fraction.tolist() == [0.9, 1.0, 1.1]
    assert (every.noise_steer == 0.015).all() and (every.damping == "literal").all()
    assert (every.duration == 10).all() and (every.model == "sdp").all()
    trials = experiment.trials(parameters=True)
    plain = experiment.trials()
    assert list(trials.columns[: len(plain.columns)]) == list(plain.columns)
    assert (trials.groupby("point").speed_fraction.first() == [0.9, 1.0, 1.1]).all()
    assert "kb1" not in every.columns  # the PD rider's gains: not an OFC point's
