#!/usr/bin/env python3
"""Thresholds estimated from a grid experiment's stored trials with the adaptive experiments'
own model, prior and interval (docs/ADAPTIVE.md: the grid posterior of
analysis/threshold_posterior.cpp, logistic link, default prior, 95% equal-tailed interval),
so that a grid and an adaptive experiment are compared interval against interval. Python
standard library only.

    grid_edges.py DB EXPERIMENT_ID AXIS LOW HIGH [--inside X] [--target P] [--falling] [--log]
                  [--at NAME=VALUE ...] [--slope-points N] [--slope MIN MAX]

One-sided (rising unless --falling) on [LOW, HIGH]; with --inside, a window: the falling lower
edge on [LOW, X] and the rising upper edge on [X, HIGH]. --log: u is measured on a log axis. --at: only the points with these
values of the other axes.
Prints each threshold's posterior median, interval and width, and the trials of its levels.
"""
import argparse
import json
import math
import sqlite3


def posterior(counts, to_unit, falling, target, slopes=64, slope_min=2.0, slope_max=300.0):
    """counts: [(x, skids, trials)]. Returns (median, lower, upper) as u in [0, 1]."""
    cells, lapses = 201, 3
    slope_values = [slope_min * (slope_max / slope_min) ** (i / max(slopes - 1, 1))
                    for i in range(slopes)]
    lapse_values = [0.02 * i / (lapses - 1) for i in range(lapses)]
    offset = math.log(target / (1.0 - target))
    sign = -1.0 if falling else 1.0
    units = [(to_unit(x), s, n) for x, s, n in counts]
    marginal = []
    log_post = []
    for c in range(cells):
        t = (c + 0.5) / cells
        for b in slope_values:
            for lapse in lapse_values:
                total = 0.0
                for u, s, n in units:
                    z = sign * b * (u - t) + offset
                    p = lapse + (1.0 - 2.0 * lapse) / (1.0 + math.exp(-z))
                    p = min(max(p, 1e-9), 1.0 - 1e-9)
                    total += s * math.log(p) + (n - s) * math.log(1.0 - p)
                log_post.append(total)
    top = max(log_post)
    per_cell = slopes * lapses
    marginal = [sum(math.exp(v - top) for v in log_post[c * per_cell:(c + 1) * per_cell])
                for c in range(cells)]
    norm = sum(marginal)
    marginal = [m / norm for m in marginal]

    def quantile(q):
        below = 0.0
        for i, m in enumerate(marginal):
            if below + m >= q and m > 0.0:
                return (i + (q - below) / m) / cells
            below += m
        return 1.0

    return quantile(0.5), quantile(0.025), quantile(0.975)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("db")
    parser.add_argument("experiment", type=int)
    parser.add_argument("axis")
    parser.add_argument("low", type=float)
    parser.add_argument("high", type=float)
    parser.add_argument("--inside", type=float)
    parser.add_argument("--target", type=float, default=0.5)
    parser.add_argument("--falling", action="store_true")
    parser.add_argument("--log", action="store_true")
    parser.add_argument("--at", action="append", default=[])
    parser.add_argument("--slope-points", type=int, default=64,
                        help="the prior's slope_points (default 64, as the spec's default)")
    parser.add_argument("--slope", type=float, nargs=2, default=[2.0, 300.0],
                        metavar=("MIN", "MAX"), help="the prior's slope range (default 2 300)")
    args = parser.parse_args()
    rows = sqlite3.connect(args.db).execute(
        "SELECT p.values_json, COUNT(t.trial), COALESCE(SUM(t.skid), 0) FROM points p "
        "LEFT JOIN trials t ON t.experiment_id = p.experiment_id AND t.point = p.point "
        "WHERE p.experiment_id = ? GROUP BY p.point ORDER BY p.point",
        (args.experiment,)).fetchall()
    def axis_value(text):  # a number, or an option's name (e.g. delay_compensation=naive)
        try:
            return float(text)
        except ValueError:
            return text

    def same(value, wanted):
        if isinstance(wanted, str):
            return value == wanted
        return isinstance(value, (int, float)) and abs(value - wanted) < 1e-9

    at = {name: axis_value(value) for name, value in (item.split("=") for item in args.at)}
    counts = []
    for values_json, n, s in rows:
        values = json.loads(values_json)
        if n > 0 and all(same(values.get(k), v) for k, v in at.items()):
            counts.append((values[args.axis], s, n))
    if args.inside is None:
        edges = [("single", args.low, args.high, args.falling)]
    else:
        edges = [("lower", args.low, args.inside, True), ("upper", args.inside, args.high, False)]
    for name, a, b, falling in edges:
        if args.log:
            to_unit = lambda x: math.log(x / a) / math.log(b / a)
            from_unit = lambda u: a * (b / a) ** u
        else:
            to_unit = lambda x: (x - a) / (b - a)
            from_unit = lambda u: a + u * (b - a)
        side = [(x, s, n) for x, s, n in counts if a * (1 - 1e-12) <= x <= b * (1 + 1e-12)]
        median, lower, upper = (from_unit(u) for u in posterior(
            side, to_unit, falling, args.target, args.slope_points, *args.slope))
        print(f"{name}: {median:.5g} [{lower:.5g}, {upper:.5g}] width {upper - lower:.5g}, "
              f"{sum(n for _, _, n in side)} trials at {len(side)} levels")


if __name__ == "__main__":
    main()
