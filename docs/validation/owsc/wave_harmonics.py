#!/usr/bin/env python3
"""The waves of OWSC runs by harmonics: for each CSV and probe, a least-squares fit of a mean and
the first three harmonics of the wave period over whole periods, and from it the first harmonic's
height (2 |a1|), the second's share (|a2| / |a1|) and the fit's crest-to-trough height, against
the raw crest-to-trough height the case reports. The probe's particle noise (the fit's residual,
printed) adds to a raw crest and deepens a raw trough; the fit leaves it out.

    python3 docs/validation/owsc/wave_harmonics.py RUN.csv [RUN.csv ...] [--from 5.19] [--periods 2]

The default window is the case's for the empty tank: two periods from when the steady wave train
reaches WP04 (5.19 s with 1 s of settling)."""
import argparse
import csv
import math

import numpy as np


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("csv", nargs="+")
    parser.add_argument("--from", dest="start", type=float, default=5.1878)
    parser.add_argument("--periods", type=int, default=2)
    parser.add_argument("--period", type=float, default=2.0)
    parser.add_argument("--probes", default="WP00,WP04")
    args = parser.parse_args()
    omega = 2.0 * math.pi / args.period
    end = args.start + args.periods * args.period
    for path in args.csv:
        with open(path) as f:
            rows = list(csv.DictReader(f))
        if not rows:
            raise SystemExit(f"{path}: no rows")
        t = np.array([float(r["time"]) for r in rows])
        if t[-1] < end - 1e-9:
            raise SystemExit(f"{path}: ends at {t[-1]} s, before the window's end {end} s")
        window = (t >= args.start - 1e-9) & (t <= end + 1e-9)
        print(path)
        for probe in args.probes.split(","):
            v = np.array([float(r[probe]) for r in rows])[window]
            tt = t[window]
            if not np.all(np.isfinite(v)):
                raise SystemExit(f"{path}: {probe} is not finite in the window")
            columns = [np.ones_like(tt)]
            for k in (1, 2, 3):
                columns += [np.cos(k * omega * tt), np.sin(k * omega * tt)]
            A = np.column_stack(columns)
            x = np.linalg.lstsq(A, v, rcond=None)[0]
            fit = A @ x
            a1, a2 = math.hypot(x[1], x[2]), math.hypot(x[3], x[4])
            print(f"  {probe}: first harmonic {2 * a1:.4f} m, second / first {a2 / a1:.3f}, "
                  f"fit crest to trough {fit.max() - fit.min():.4f} m, raw {v.max() - v.min():.4f} m, "
                  f"noise {np.std(v - fit):.4f} m rms")


if __name__ == "__main__":
    main()
