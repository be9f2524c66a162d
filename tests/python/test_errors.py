"""Errors are Python exceptions of the product's two kinds: bikeofc.BadInput (a ValueError,
the command line's exit code 2) naming the field, the value and what is allowed, and
bikeofc.Failure (a RuntimeError, exit code 1)."""

import pytest

import bikeofc


@pytest.mark.parametrize(
    "keywords, words",
    [
        (dict(noise=-1.0), ["noise", "-1", "(0,"]),
        (dict(speed_fraction=0.0), ["speed_fraction", "0"]),
        (dict(speed_fraction="fast"), ["speed_fraction", "'fast'", "number"]),
        (dict(damping="loose"), ["damping", "loose", "literal", "critical"]),
        (dict(substeps=1.5), ["substeps", "integer"]),
        (dict(wheel=3), ["wheel", "not a parameter"]),
        (dict(controller="pd_delay", motor_fraction=0.5), ["motor_fraction", "pd_delay"]),
        (dict(trials=0), ["trials", "0", "[1, 1000000]"]),
        (dict(threads=300), ["threads", "300", "[1, 256]"]),
    ],
)
def test_bad_input_names_the_field_and_what_is_allowed(keywords, words):
    with pytest.raises(bikeofc.BadInput) as raised:
        bikeofc.trial(**keywords)
    message = str(raised.value)
    for word in words:
        assert word in message, message
    assert isinstance(raised.value, ValueError) and isinstance(raised.value, bikeofc.Error)
    assert not message.startswith("--")  # the keyword, not the command line's option


def test_every_point_function_validates_through_the_registry():
    for function in (bikeofc.stability, bikeofc.model, bikeofc.eigen):
        with pytest.raises(bikeofc.BadInput, match="gravity"):
            function(gravity=-9.81)
    with pytest.raises(bikeofc.BadInput, match="controller"):
        bikeofc.model(controller="pd_delay")
    with pytest.raises(bikeofc.BadInput, match="speeds"):
        bikeofc.eigen([3.0, 1.0])


def test_a_missing_database_is_a_failure(tmp_path):
    missing = tmp_path / "missing.db"
    with pytest.raises(bikeofc.Failure, match="does not exist") as raised:
        bikeofc.open(missing)
    assert isinstance(raised.value, RuntimeError)
    assert not missing.exists()  # read-only: never created


def test_an_unknown_experiment_or_point_is_bad_input(results_db):
    path, ids = results_db
    database = bikeofc.open(path)
    with pytest.raises(bikeofc.BadInput, match="no experiment 999"):
        database.experiment(999)
    with pytest.raises(bikeofc.BadInput, match="has points 0 to 2"):
        database.compare(f"{ids['quick']}:0", f"{ids['quick']}:7")
    with pytest.raises(bikeofc.BadInput, match="EXPERIMENT:POINT"):
        database.compare("one", f"{ids['quick']}:0")
    stability = database.experiment(ids["wyl-fig11-13-kb-plane-200ms"])
    with pytest.raises(bikeofc.BadInput, match="stability()"):
        stability.trials()
    with pytest.raises(bikeofc.BadInput, match="not a threshold experiment"):
        stability.thresholds()


def test_an_invalid_spec_is_bad_input_naming_the_field(tmp_path):
    spec = {"name": "bad", "model": "sdp", "trials": 0, "duration": 1, "seed": 1}
    with pytest.raises(bikeofc.BadInput, match="trials") as raised:
        bikeofc.run(spec, db=tmp_path / "bad.db", workers=1, progress=False)
    assert "0" in str(raised.value)
