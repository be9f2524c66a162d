"""One point from Python through the C++ core: trials bit for bit those of `bikeofc trial
--json` and those a sweep stores, the trace, the stability, the LQG design and the plant's
eigenvalues equal to the command line's."""

import struct

import numpy as np
import pytest

import bikeofc
from conftest import cli_records, shipped

RESULT_FIELDS = [
    "skid",
    "fell",
    "skid_time",
    "rms_cog_lean",
    "max_curvature",
    "max_steer_rate",
    "rms_steer",
    "rms_upper_lean",
    "balance_metric",
    "intervals",
]


def bits(value):
    """A double's bits, absent (JSON null, None or NaN: skid_time without skid) as None:
    equality of these is equality bit for bit."""
    if value is None or value != value:
        return None
    if isinstance(value, float):
        return struct.pack("<d", value).hex()
    return value


def assert_bitwise_equal(frame, expected, fields=RESULT_FIELDS):
    assert len(frame) == len(expected)
    for i, row in enumerate(expected):
        for field in fields:
            ours = frame[field].iloc[i]
            ours = ours.item() if hasattr(ours, "item") else ours
            assert bits(ours) == bits(row[field]), f"trial {i} {field}: {ours!r} != {row[field]!r}"


def test_trials_equal_the_trial_commands_bit_for_bit():
    options = dict(model="bdp", noise=0.1944, integrator="rk4", duration=5, speed_fraction=0.95)
    frame = bikeofc.trial(trials=20, seed=7, point=3, threads=2, **options)
    assert list(frame.columns) == ["trial", *RESULT_FIELDS]
    arguments = ["trial", "--trials", 20, "--seed", 7, "--point", 3, "--json"]
    for name, value in options.items():
        arguments += ["--" + name.replace("_", "-"), value]
    expected = cli_records(*arguments)
    assert frame.trial.tolist() == [row["trial"] for row in expected]
    assert_bitwise_equal(frame, expected)


def test_bikebot_trials_have_the_balance_metric_of_the_trial_command():
    # [W]'s BM: present on the bikebot (bit for bit the command's), NaN on the SDP and BDP.
    options = dict(model="bikebot", controller="pd_delay", subject="C", speed=2.0, dt=0.005,
                   duration=10, steering_actuation_delay=0.08)
    frame = bikeofc.trial(trials=4, seed=3, **options)
    arguments = ["trial", "--trials", 4, "--seed", 3, "--json"]
    for name, value in options.items():
        arguments += ["--" + name.replace("_", "-"), value]
    assert_bitwise_equal(frame, cli_records(*arguments))
    assert (frame.balance_metric > 0).all()
    assert bikeofc.trial(trials=2, duration=1).balance_metric.isna().all()


def test_trials_equal_the_stored_rows_bit_for_bit(results_db):
    path, ids = results_db
    spec = shipped("quick.json")
    stored = bikeofc.open(path).experiment(ids["quick"]).trials()
    for point, speed_fraction in enumerate(spec["sweep"]["speed_fraction"]):
        ours = bikeofc.trial(
            trials=spec["trials"],
            seed=spec["seed"],
            point=point,
            model=spec["model"],
            duration=spec["duration"],
            dt=spec["dt"],
            speed_fraction=speed_fraction,
            **spec["parameters"],
        )
        rows = stored[stored.point == point].to_dict("records")
        assert [row["trial"] for row in rows] == ours.trial.tolist()
        assert_bitwise_equal(ours, rows)


def test_threads_change_no_result():
    one = bikeofc.trial(trials=70, duration=2, noise=0.05, threads=1)
    four = bikeofc.trial(trials=70, duration=2, noise=0.05, threads=4)
    assert one.equals(four)


def test_trace_is_trial_zeros_time_series():
    trials, trace = bikeofc.trial(trials=2, duration=2, trace=True)
    assert list(trace.columns)[:4] == ["t", "delta", "phi1", "phi2"]
    assert list(trace.columns)[-2:] == ["curvature", "cog_lean"]
    assert len(trace) == trials.intervals.iloc[0] + 1  # k = 0 is the initial state
    assert trace.t.iloc[-1] == pytest.approx(2.0)
    rms = float(np.sqrt(np.mean(trace.cog_lean.iloc[1:] ** 2)))
    assert rms == pytest.approx(trials.rms_cog_lean.iloc[0], rel=1e-9)


def test_model_is_the_model_commands():
    ours = bikeofc.model(model="sdp", speed_fraction=0.95)
    (expected,) = cli_records("model", "--model", "sdp", "--speed-fraction", 0.95, "--json")
    for name in ["A", "B", "Ah", "Bh", "lqr_gain", "kalman_gain"]:
        assert isinstance(ours[name], np.ndarray)
        assert np.array_equal(ours[name], np.array(expected[name])), name
    assert ours["lqr_dare_residual"] == expected["lqr_dare_residual"]
    assert ours["model_speed"] == expected["model_speed"]
    # The design's own identity: M = (R + Bh^T P Bh)^-1 Bh^T P Ah (relative 1e-9).
    Ah, Bh, P, R = ours["Ah"], ours["Bh"], ours["P"], ours["R"]
    M = np.linalg.solve(R + Bh.T @ P @ Bh, Bh.T @ P @ Ah)
    assert np.allclose(M, ours["lqr_gain"], rtol=1e-9, atol=1e-12)


@pytest.mark.parametrize(
    "options",
    [
        dict(model="sdp", motor_delay=0.08, delay_compensation="predictive"),
        dict(controller="pd_delay", subject="A", speed=2.0, dt=0.005),
    ],
)
def test_stability_is_the_stability_commands(options):
    ours = bikeofc.stability(**options)
    arguments = ["stability", "--json"]
    for name, value in options.items():
        arguments += ["--" + name.replace("_", "-"), value]
    (expected,) = cli_records(*arguments)
    assert ours["spectral_radius"] == expected["spectral_radius"]
    assert ours["stable"] == expected["stable"]
    assert ours["dimension"] == expected["augmented_dimension"]
    if "spectral_abscissa" in expected and ours["spectral_abscissa"] is not None:
        assert ours["spectral_abscissa"] == expected["spectral_abscissa"]
        assert ours["continuous_stable"] == expected["continuous_stable"]


def test_eigen_is_the_eigen_commands_with_the_benchmark_speeds():
    result = bikeofc.eigen(model="bdp", bicycle="meijaard2007", upper_body=False)  # 0 to 10 m/s
    (expected,) = cli_records(
        "eigen", "--model", "bdp", "--bicycle", "meijaard2007", "--no-upper-body", "--format",
        "json",
    )
    for i, row in enumerate(expected["speeds"]):
        assert result.speeds[i] == row["speed"]
        values = [complex(re, im) for re, im in row["eigenvalues"]]
        assert np.array_equal(result.eigenvalues[i], np.array(values))
    assert [c["speed"] for c in expected["changes"]] == result.changes.speed.tolist()
    # [MP] Table 2: weave 4.292 m/s, capsize 6.024 m/s.
    assert result.changes.speed.tolist() == pytest.approx([4.2924, 6.0243], abs=1e-4)
    assert result.frame().columns[:3].tolist() == ["speed", "re1", "im1"]


def test_docstrings_come_from_the_registry():
    registry = bikeofc.parameters()
    noise = next(p for p in registry if p["name"] == "noise")
    assert noise["help"] in bikeofc.trial.__doc__
    assert all(f"    {p['name']}: " in bikeofc.trial.__doc__ for p in registry)
