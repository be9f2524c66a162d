"""One point through the C++ core: trials (the batched kernel, bit for bit what a worker
stores), its time series, its linear stability, the OFC's LQG design, the plant's
eigenvalues. Every parameter of the registry (bikeofc.parameters()) is a keyword, with the
registry's default, range and errors (bikeofc.BadInput naming the keyword)."""

from dataclasses import dataclass

import numpy as np
import pandas as pd

from . import _bikeofc


def parameters():
    """The parameter registry: one dict per parameter (name, type, unit, range, choices,
    default, help, convention, sweepable, shorthand, controller_only), in the order in which a
    point applies them."""
    return _bikeofc.parameters()


def trial(*, trials=1, seed=1, point=0, threads=1, trace=False, trace_trial=0, **parameters):
    """Runs `trials` closed-loop trials of one point, as `bikeofc trial --json` does: trial k
    has the random stream of (seed, point, k), the one a sweep's point `point` of an
    experiment of seed `seed` gives its trial k, so the results equal the stored rows bit for
    bit. Returns a DataFrame, one row per trial: trial and every result field (skid, fell,
    skid_time, rms_cog_lean, max_curvature, max_steer_rate, rms_steer, rms_upper_lean,
    balance_metric, intervals; balance_metric, [W]'s BM, is NaN off the bikebot). With
    trace=True, returns (trials, trace): trace is trial `trace_trial`'s time
    series, one row per control interval (the columns of `bikeofc trial --trace`).

    trials in [1, 1000000]; threads in [1, 256] (changes no result)."""
    results = pd.DataFrame(
        _bikeofc.run_trials(parameters, int(trials), int(seed), int(point), int(threads))
    )
    results["skid_time"] = results["skid_time"].astype(float)  # NaN without skid
    results["balance_metric"] = results["balance_metric"].astype(float)  # NaN off the bikebot
    if not trace:
        return results
    series = _bikeofc.trace(parameters, int(seed), int(point), int(trace_trial))
    return results, pd.DataFrame(series["data"], columns=series["columns"])


def stability(**parameters):
    """The linear stability of the point's sampled closed loop (and, for the PD rider, of its
    continuous loop), without simulation: the fields a "kind": "stability" experiment stores
    (spectral_radius, stable, dimension, control_interval; spectral_abscissa,
    rightmost_frequency, continuous_stable, residual, None for the OFC) and the delays in
    control intervals (motor_intervals, sensory_intervals)."""
    return _bikeofc.stability(parameters)


def model(**parameters):
    """The OFC's internal model and LQG design at the point, as `bikeofc model --json`: a dict
    of numpy arrays A, B (continuous internal model), Ah, Bh (one control interval), Sigma_h,
    Psi_h (learned noise covariances), Q, R (costs), P, lqr_gain (M, u = -M xhat), S,
    kalman_gain, the DARE residuals, and model, speed, model_speed, control_interval."""
    return _bikeofc.model(parameters)


@dataclass
class Eigenvalues:
    """The uncontrolled plant's eigenvalues against speed (bikeofc.eigen)."""

    speeds: np.ndarray  # [m/s]
    eigenvalues: np.ndarray  # complex, one row per speed, real part descending
    changes: pd.DataFrame  # speed, stabilising, oscillatory: where the stability changes

    def frame(self):
        """speed, re1, im1, re2, im2, ... (`bikeofc eigen --format csv`)."""
        columns = {"speed": self.speeds}
        for k in range(self.eigenvalues.shape[1]):
            columns[f"re{k + 1}"] = self.eigenvalues[:, k].real
            columns[f"im{k + 1}"] = self.eigenvalues[:, k].imag
        return pd.DataFrame(columns)


def eigen(speeds=None, *, bicycle="bdp", upper_body=True, **parameters):
    """The uncontrolled plant's eigenvalues at each speed (ascending, in [0, 20] m/s; default
    0 to 10 m/s in 101 steps), as `bikeofc eigen`, with the speeds at which its stability
    changes (bisected to 1e-10 m/s). The plant is the point's model (model, gravity,
    damping, damping_ratio, time_constant, hip_torque, ...); bicycle: the BDP's, "bdp" ([M]'s)
    or "meijaard2007" ([MP] Table 1); upper_body=False: the BDP's bicycle alone."""
    if bicycle not in ("bdp", "meijaard2007"):
        raise _bikeofc.BadInput(f"bicycle = {bicycle!r}: must be one of bdp, meijaard2007")
    # The default as `bikeofc eigen`'s, linspace:0:10:101 spelled as it computes it.
    grid = np.array([10.0 * i / 100 for i in range(101)]) if speeds is None else (
        np.asarray(speeds, dtype=float)
    )
    out = _bikeofc.eigen(parameters, list(grid), bicycle, not upper_body)
    changes = pd.DataFrame(out["changes"], columns=["speed", "stabilising", "oscillatory"])
    return Eigenvalues(grid, out["eigenvalues"], changes)


def _parameters_doc():
    lines = ["", "Parameters of the point (keywords; bikeofc.parameters()):", ""]
    for p in _bikeofc.parameters():
        if p["type"] == "choice":
            allowed = "one of " + ", ".join(p["choices"])
        else:
            allowed = ("an integer in " if p["type"] == "integer" else "a number in ") + p["range"]
        unit = f" [{p['unit']}]" if p["unit"] else ""
        lines.append(f"    {p['name']}: {p['help']} {allowed}{unit}; default {p['default']!r}.")
    return "\n".join(lines)


_PARAMETERS_DOC = _parameters_doc()
for _function in (trial, stability, model, eigen):
    _function.__doc__ += "\n" + _PARAMETERS_DOC
