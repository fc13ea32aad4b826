#!/usr/bin/env python3
"""Compares OWSC time series (test_3d_owsc_*.csv) against the first one given.

For each signal, from --from seconds on: the rms difference of the two signals once each is
smoothed over --window samples (a centred moving average, which takes out the acoustic noise of
SPH pressures and forces), as a percentage of the first signal's smoothed range, and the mean of
the smoothed signal's largest value in each wave period (--period seconds).

    python3 compare_runs.py whole.csv half.csv [more.csv ...] --from 5
"""
import argparse
import csv
import math


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise SystemExit(f"compare_runs: {path} has no rows")
    return {name: [float(row[name]) for row in rows] for name in rows[0]}


def smoothed(values, window):
    half = window // 2
    out = []
    for i in range(len(values)):
        part = values[max(0, i - half): i + half + 1]
        out.append(sum(part) / len(part))
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("reference")
    parser.add_argument("others", nargs="+")
    parser.add_argument("--from", dest="start", type=float, default=5.0, help="first time compared, s")
    parser.add_argument("--window", type=int, default=11, help="samples of the moving average")
    parser.add_argument("--period", type=float, default=2.0, help="wave period, s")
    args = parser.parse_args()

    reference = read(args.reference)
    runs = [(path, read(path)) for path in args.others]
    rows = min(len(reference["time"]), *(len(run["time"]) for _, run in runs))
    times = reference["time"][:rows]
    for _, run in runs:
        if any(abs(a - b) > 1e-9 for a, b in zip(times, run["time"][:rows])):
            raise SystemExit("compare_runs: the runs were not sampled at the same times")
    used = [i for i in range(rows) if times[i] >= args.start]
    periods = []
    t = args.start
    while t + args.period <= times[rows - 1] + 1e-9:
        periods.append([i for i in used if t <= times[i] < t + args.period])
        t += args.period

    def period_peak(signal):
        return sum(max(signal[i] for i in period) for period in periods) / len(periods)

    print(f"from {args.start} s to {times[rows - 1]} s, {len(periods)} periods; reference {args.reference}")
    header = f"{'signal':>17} {'mean peak':>10}"
    for path, _ in runs:
        header += f" | {path}: rms difference (% of range), mean peak"
    print(header)
    for name in reference:
        if name == "time" or any(name not in run for _, run in runs):
            continue
        a = smoothed(reference[name][:rows], args.window)
        span = max(a[i] for i in used) - min(a[i] for i in used)
        line = f"{name:>17} {period_peak(a):10.4g}"
        for _, run in runs:
            b = smoothed(run[name][:rows], args.window)
            rms = math.sqrt(sum((a[i] - b[i]) ** 2 for i in used) / len(used))
            line += f" | {100.0 * rms / span if span > 0 else 0.0:5.1f} % {period_peak(b):10.4g}"
        print(line)


if __name__ == "__main__":
    main()
