#!/usr/bin/python3
"""Judges whether an LES was statistically steady over its averaging window.

Usage: /usr/bin/python3 tools/stationarity.py OUTPUT_DIR [--start T] [--png FILE]

Reads OUTPUT_DIR/history.csv (t, U_bulk+, the walls' instantaneous Re_tau) and
OUTPUT_DIR/summary.json. Over the window from --start (default: the run's
flow.stats.start_time) to the end, prints the mean of the walls' Re_tau and of
U_bulk in each half of the window and their linear drift per h/u_tau: a steady
flow has halves that agree to within their fluctuation and no drift.
"""
import argparse
import json
from pathlib import Path

import numpy as np


def halves(t, f):
    mid = 0.5 * (t[0] + t[-1])
    return float(np.mean(f[t < mid])), float(np.mean(f[t >= mid]))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run", type=Path)
    ap.add_argument("--start", type=float)
    ap.add_argument("--png", type=Path)
    args = ap.parse_args()
    h = np.genfromtxt(args.run / "history.csv", delimiter=",", names=True)
    summary = json.loads((args.run / "summary.json").read_text())
    start = args.start if args.start is not None else summary["case"]["flow"]["stats"]["start_time"]
    w = h["t"] >= start
    t, re_w, ub = h["t"][w], h["re_tau_wall"][w], h["u_bulk_plus"][w]
    if len(t) < 10:
        raise SystemExit(f"only {len(t)} history rows after t = {start}: nothing to judge")
    a, b = halves(t, re_w)
    ua, ub2 = halves(t, ub)
    drift = np.polyfit(t, re_w, 1)[0]
    print(f"window t = {t[0]:.2f}-{t[-1]:.2f} h/u_tau ({t[-1] - t[0]:.2f}), {len(t)} rows")
    print(f"walls' Re_tau: halves {a:.1f} / {b:.1f} (difference {100 * (b - a) / a:+.2f} %), "
          f"drift {drift:+.2f} per h/u_tau, rms {np.std(re_w):.1f}")
    print(f"U_bulk+ (nominal u_tau): halves {ua:.3f} / {ub2:.3f}")
    if args.png:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(2, 1, figsize=(7, 5), sharex=True)
        ax[0].plot(h["t"], h["re_tau_wall"], lw=0.6)
        ax[0].axhline(summary["case"]["flow"]["re_tau"], color="k", ls="--", lw=0.8)
        ax[0].axvspan(start, h["t"][-1], color="0.9")
        ax[0].set_ylabel("walls' Re_tau")
        ax[1].plot(h["t"], h["u_bulk_plus"], lw=0.8)
        ax[1].set_ylabel("U_bulk / u_tau,nominal")
        ax[1].set_xlabel("t u_tau / h")
        fig.tight_layout()
        fig.savefig(args.png, dpi=120)
        print(f"wrote {args.png}")


if __name__ == "__main__":
    main()
