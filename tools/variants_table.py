#!/usr/bin/python3
"""One Markdown table of the log-law saltation sweep under several model
variants: H/d, L/d, u_p/u* (in or out of the band), the fluid speed 1 d and 2 d
above the crests and u_p over the fluid speed at the mean hop's apex.

Usage: /usr/bin/python3 tools/variants_table.py FOLDER [FOLDER ...]
(each a `salto sweep cases/saltation_validation.toml` output; its name labels
the rows). studies/saltation_variants.sh makes the folders.
"""
import csv
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from saltation_reference import band  # noqa: E402


def cell(value, tau_ratio, quantity):
    lo, hi = band(tau_ratio, quantity)
    return f"{value:.2f} {'in' if lo <= value <= hi else 'OUT'}"


def main():
    print("| variant | tau*/tau*c | H/d | L/d | u_p/u* | U(1d)/u* | U(2d)/u* | u_p/U(hop) |")
    print("|---|---|---|---|---|---|---|---|")
    for folder in map(Path, sys.argv[1:]):
        rows = sorted(csv.DictReader(open(folder / "results.csv")),
                      key=lambda r: float(r["particles.tau_ratio"]))
        for r in rows:
            t = float(r["particles.tau_ratio"])
            print(f"| {folder.name} | {t:.2f} | {cell(float(r['H_mean']), t, 'H')} "
                  f"| {cell(float(r['L_mean']), t, 'L')} | {cell(float(r['up_mean']), t, 'up')} "
                  f"| {float(r['u_fluid_1d']):.2f} | {float(r['u_fluid_2d']):.2f} "
                  f"| {float(r['up_over_u_hop']):.2f} |")


if __name__ == "__main__":
    main()
