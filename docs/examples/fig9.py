#!/usr/bin/env python3
"""[M] Fig 9 (study 3, the internal model's speed misestimated) from a result database, with
the bikeofc package and matplotlib:

    bikeofc run schemas/examples/maris2023/study3-speed.json --db study3.db
    python3 docs/examples/fig9.py study3.db fig9.png

Per model (SDP, BDP): A, the trials with skid with their Wilson 95% interval; B, over the
trials without skid, the RMS combined-CoG lean angle (mean +- sd). The numbers are those of
`bikeofc results ID` (Experiment.points(): the command's own aggregates), so the means are
over the trials without skid, as [M] and `bikeofc plot` have them.
"""
import sys

import matplotlib

matplotlib.use("Agg")  # a file, no display
import matplotlib.pyplot as plt  # noqa: E402

import bikeofc  # noqa: E402


def fig9(path, out):
    database = bikeofc.open(path)
    experiments = database.experiments()
    study = experiments[experiments.name.str.startswith("maris2023-fig9-")]
    figure, axes = plt.subplots(2, len(study), figsize=(5 * len(study), 7), squeeze=False)
    for column, (_, row) in enumerate(study.iterrows()):
        points = database.experiment(row.id).points()
        x = points.speed_fraction
        skid, lean = axes[0][column], axes[1][column]
        # The Wilson interval's ends, as distances from the estimate (an end can sit a
        # rounding error inside 0% or 100%).
        below = (points.skid_pct - points.skid_ci_low).clip(lower=0)
        above = (points.skid_ci_high - points.skid_pct).clip(lower=0)
        skid.errorbar(x, points.skid_pct, yerr=[below, above], capsize=3, marker="o")
        skid.set(title=row["name"].removeprefix("maris2023-fig9-"), ylabel="trials with skid [%]",
                 ylim=(-3, 103))
        lean.errorbar(x, points.rms_cog_lean_mean, yerr=points.rms_cog_lean_sd, capsize=3,
                      marker="o")
        top = (points.rms_cog_lean_mean + points.rms_cog_lean_sd.fillna(0)).max()
        lean.set(xlabel="internal model speed / actual speed", ylim=(0, 1.15 * top),
                 ylabel="RMS combined-CoG lean [rad]\n(trials without skid, mean ± sd)")
        for ax in (skid, lean):
            ax.grid(alpha=0.3)
    figure.suptitle("[M] Fig 9: speed misestimation (bikeofc " + bikeofc.core_version + ")",
                    fontsize=10)
    figure.tight_layout()
    figure.savefig(out, dpi=100)
    return figure


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    fig9(sys.argv[1], sys.argv[2])
    print(sys.argv[2])
