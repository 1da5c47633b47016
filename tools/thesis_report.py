#!/usr/bin/python3
"""The thesis's figures and tables from one run of cases/thesis.toml.

Usage: /usr/bin/python3 tools/thesis_report.py DIR

DIR is the run folder (summary.json with a `groups` table, groups/NAME/...).
Writes into DIR:
- thesis_fig4-1.png, H/d, L/d, u_p/u* of the v_TAU groups against
  tau*/tau*c with the regression band (validation-targets.md section 2);
- thesis_fig4-2.png, the same for the c1000/c3000/c6500 groups against the
  grain count (concentration), one curve per stress;
- thesis_fig4-3.png, share of the grains' time in free flight, bed collisions
  and grain-grain collisions by concentration (and without collisions);
- thesis_fig4-4.png, collisions per grain against concentration, with the
  thesis's Table 4-1 (its run length is not stated, so slopes are compared);
- thesis_fig4-20.png, intermediate-range gamma_x, gamma_z by stress and
  concentration, ours beside the thesis's Tables 4-3 and 4-5;
- thesis_report.md, every table with the thesis's numbers beside ours;
- the flow against MKM (tools/compare_mkm.py) when profiles.csv is there.
"""
import json
import subprocess
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from figures import concentration_panels, stress_panels  # noqa: E402

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STRESSES = [1.79, 1.87, 2.43, 2.50, 2.67]
COUNTS = [1000, 3000, 6500]
PERCENT = {1000: 0.7, 3000: 2.2, 6500: 4.8}  # the thesis's concentrations (% by volume)
# Thesis Tables 4-1 to 4-5 (seed thesis, chapter 4).
THESIS_COLLISIONS = {1000: 3500, 3000: 25000, 6500: 175000}
THESIS_GAMMA = {
    "gamma_x_local": {1000: [0.97815, 1.02195, 0.93105, 0.92605, 0.95145],
                      3000: [0.9668, 0.9416, 0.9221, 0.92345, 0.939],
                      6500: [0.9178, 0.93885, 0.95985, 0.95105, 0.89015]},
    "gamma_x_inter": {1000: [0.51125, 0.5177, 0.67575, 0.6456, 0.6183],
                      3000: [0.51125, 0.46455, 0.83335, 0.5751, 0.53755],
                      6500: [0.73365, 0.84585, 0.68945, 0.7105, 0.7711]},
    "gamma_z_local": {1000: [0.92155, 0.89925, 0.92465, 0.93065, 0.9383],
                      3000: [0.9033, 0.8845, 0.92495, 0.89605, 0.8755],
                      6500: [0.9796, 0.9603, 0.97815, 0.99335, 0.96185]},
    "gamma_z_inter": {1000: [0.6205, 0.5205, 0.3124, 0.4810, 0.44415],
                      3000: [0.52485, 0.4707, 0.4635, 0.6112, 0.42185],
                      6500: [0.63475, 0.4375, 0.4817, 0.4588, 0.2658]},
}
TABLE_OF = {"gamma_x_local": "4-2", "gamma_x_inter": "4-3", "gamma_z_local": "4-4",
            "gamma_z_inter": "4-5"}


def tag(tau):
    return f"{int(round(tau * 100))}"


def num(v):
    return float("nan") if v is None else float(v)


def load(d):
    summary = json.loads((d / "summary.json").read_text())
    if "groups" not in summary:
        sys.exit(f"{d}/summary.json has no groups: run cases/thesis.toml first")
    return summary, summary["groups"]


def fig41(d, groups, md):
    rows = [(t, groups[f"v_{tag(t)}"]) for t in STRESSES if f"v_{tag(t)}" in groups]
    if not rows:
        return
    tr = np.array([t for t, _ in rows])
    mean = {q: np.array([num(g[f"{q}_mean"]) for _, g in rows]) for q in ("H", "L", "up")}
    std = {q: np.array([num(g[f"{q}_std"]) for _, g in rows]) for q in ("H", "L", "up")}
    inside = stress_panels(tr, mean, std, "salto, live LES 590",
                           "Fig. 4-1 at Re_tau 590: grains without grain-grain collisions over "
                           "the rough bed", d / "thesis_fig4-1.png")
    md += ["## Fig. 4-1: saltation against stress (groups v_TAU, no grain-grain collisions)", "",
           "| tau*/tau*c | jumps | H/d | band | L/d | band | u_p/u* | band | U(1 d)/u* |",
           "|---|---|---|---|---|---|---|---|---|"]
    for k, (t, g) in enumerate(rows):
        cells = [f"{t:.2f}", f"{g['jumps']}"]
        for q in ("H", "L", "up"):
            m, lo, hi = inside[q][k]
            cells += [f"{m:.2f} {'in' if lo <= m <= hi else 'OUT'}", f"[{lo:.2f}, {hi:.2f}]"]
        cells.append(f"{num(g.get('u_fluid_1d')):.2f}")
        md.append("| " + " | ".join(cells) + " |")
    md.append("")


def concentration(d, groups, md):
    have = {(n, t): groups[f"c{n}_{tag(t)}"] for n in COUNTS for t in STRESSES
            if f"c{n}_{tag(t)}" in groups}
    if not have:
        return
    curves = []
    for t in STRESSES:
        ns = [n for n in COUNTS if (n, t) in have]
        curves.append((t, [PERCENT[n] for n in ns],
                       {q: [num(have[(n, t)][f"{q}_mean"]) for n in ns] for q in ("H", "L", "up")}))
    concentration_panels(curves, "concentration (% by volume, thesis's)",
                         "Fig. 4-2 at Re_tau 590: saltation against concentration (with collisions)",
                         d / "thesis_fig4-2.png")
    md += ["## Fig. 4-2: saltation against concentration (groups cN_TAU, with collisions)", "",
           "| tau*/tau*c | " + " | ".join(f"H/d ({n})" for n in COUNTS) + " | " +
           " | ".join(f"L/d ({n})" for n in COUNTS) + " | " +
           " | ".join(f"u_p/u* ({n})" for n in COUNTS) + " |",
           "|---|" + "---|" * 9]
    for t in STRESSES:
        cells = [f"{t:.2f}"]
        for q, f in (("H", "{:.2f}"), ("L", "{:.1f}"), ("up", "{:.2f}")):
            cells += [f.format(num(have[(n, t)][f"{q}_mean"])) if (n, t) in have else "-"
                      for n in COUNTS]
        md.append("| " + " | ".join(cells) + " |")
    md.append("")
    collisions(d, have, md)
    dispersion(d, have, md)
    time_split(d, groups, have, md)


def per_100(g):
    """Grain-grain collisions per grain per 100 d/u* of the run."""
    return 100.0 * num(g["collisions_per_particle"]) / max(num(g["time"]), 1e-30)


def collisions(d, have, md):
    fig, a = plt.subplots(figsize=(5.5, 4))
    md += ["## Table 4-1 / Fig. 4-4: grain-grain collisions per grain", "",
           "Collisions per grain per 100 d/u*; the thesis gives totals over its run, whose length "
           "it does not state, so the comparable figure is the growth with concentration "
           "(log-log slope).", "",
           "| tau*/tau*c | " + " | ".join(f"{n} ({PERCENT[n]} %)" for n in COUNTS) +
           " | slope (ours) | slope (thesis) |", "|---|" + "---|" * (len(COUNTS) + 2)]
    tn = np.array(COUNTS, float)
    tc = np.array([THESIS_COLLISIONS[n] for n in COUNTS], float)
    thesis_slope = np.polyfit(np.log(tn), np.log(tc), 1)[0]
    for t in STRESSES:
        ns = [n for n in COUNTS if (n, t) in have]
        c = np.array([per_100(have[(n, t)]) for n in ns])
        slope = np.polyfit(np.log(ns), np.log(c), 1)[0] if len(ns) >= 2 and (c > 0).all() else np.nan
        a.loglog([PERCENT[n] for n in ns], c, "o-", label=f"{t:.2f}")
        md.append(f"| {t:.2f} | " + " | ".join(f"{x:.0f}" for x in c) +
                  f" | {slope:.2f} | {thesis_slope:.2f} |")
    scale = np.nanmean([per_100(have[(COUNTS[0], t)]) for t in STRESSES if (COUNTS[0], t) in have])
    a.loglog([PERCENT[n] for n in COUNTS], tc / tc[0] * scale, "k--",
             label="thesis Table 4-1 (scaled to ours at 0.7 %)")
    a.set_xlabel("concentration (% by volume)")
    a.set_ylabel(r"collisions per grain per 100 $d/u_*$")
    a.grid(alpha=0.3, which="both")
    a.legend(title=r"$\tau_*/\tau_{*c}$", fontsize=7)
    fig.tight_layout()
    fig.savefig(d / "thesis_fig4-4.png", dpi=120)
    md.append("")


def dispersion(d, have, md):
    for key, table in TABLE_OF.items():
        md += [f"## Table {table}: {key} (ours / thesis)", "",
               "| grains | " + " | ".join(f"{t:.2f}" for t in STRESSES) + " |",
               "|---|" + "---|" * len(STRESSES)]
        for n in COUNTS:
            cells = []
            for k, t in enumerate(STRESSES):
                ours = num(have[(n, t)].get(key)) if (n, t) in have else np.nan
                cells.append(f"{ours:.2f} / {THESIS_GAMMA[key][n][k]:.2f}")
            md.append(f"| {n} ({PERCENT[n]} %) | " + " | ".join(cells) + " |")
        md.append("")
    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    for a, key in zip(ax, ("gamma_x_inter", "gamma_z_inter")):
        for k, n in enumerate(COUNTS):
            ours = [num(have[(n, t)].get(key)) if (n, t) in have else np.nan for t in STRESSES]
            a.plot(STRESSES, ours, "o-", color=f"C{k}", label=f"salto {PERCENT[n]} %")
            a.plot(STRESSES, THESIS_GAMMA[key][n], "s--", color=f"C{k}", mfc="none",
                   label=f"thesis {PERCENT[n]} %")
        a.axhline(0.5, color="0.6", lw=0.8)
        a.set_xlabel(r"$\tau_*/\tau_{*c}$")
        a.set_ylabel(r"$\gamma_" + key[6] + "$ (intermediate range)")
        a.grid(alpha=0.3)
    ax[0].legend(fontsize=7)
    fig.suptitle("Fig. 4-20 at Re_tau 590: intermediate-range dispersion exponents")
    fig.tight_layout()
    fig.savefig(d / "thesis_fig4-20.png", dpi=120)


def time_split(d, groups, have, md):
    names = ("free_flight", "bed_collision", "particle_collision")
    cases = []
    for n in COUNTS:
        phases = [have[(n, t)]["timing"]["particle_phases_s"] for t in STRESSES if (n, t) in have]
        cases.append((f"{PERCENT[n]} %", phases))
    free = [groups[f"v_{tag(t)}"]["timing"]["particle_phases_s"] for t in STRESSES
            if f"v_{tag(t)}" in groups]
    if free:
        cases.append(("no grain\ncollisions", free))
    shares = []
    for _, phases in cases:
        tot = {k: sum(p.get(k, 0.0) for p in phases) for k in names}
        s = sum(tot.values()) or 1.0
        shares.append([tot[k] / s for k in names])
    shares = np.array(shares)
    fig, a = plt.subplots(figsize=(6, 4))
    bottom = np.zeros(len(cases))
    for k, name in enumerate(names):
        a.bar(range(len(cases)), shares[:, k], bottom=bottom, label=name.replace("_", " "))
        bottom += shares[:, k]
    a.set_xticks(range(len(cases)))
    a.set_xticklabels([c for c, _ in cases])
    a.set_ylabel("share of the grains' time")
    a.legend(fontsize=7)
    fig.suptitle("Fig. 4-3 at Re_tau 590: where the grains' time goes")
    fig.tight_layout()
    fig.savefig(d / "thesis_fig4-3.png", dpi=120)
    md += ["## Fig. 4-3: share of the grains' time (all five stresses together)", "",
           "| case | free flight | bed collisions | grain-grain collisions |", "|---|---|---|---|"]
    for (c, _), s in zip(cases, shares):
        md.append(f"| {c.replace(chr(10), ' ')} | " + " | ".join(f"{100 * x:.0f} %" for x in s) + " |")
    md.append("")


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    d = Path(sys.argv[1])
    summary, groups = load(d)
    flow, timing = summary["flow"], summary["timing"]
    grains = sum(int(g["count"]) for g in groups.values())
    md = ["# The thesis at Re_tau 590, one LES carrying every group", "",
          f"Run: {summary['case']['case']['name']}, {timing['mpi_ranks']} rank(s), "
          f"wall {timing['wall_s'] / 60:.1f} min; flow t = {flow['time']:.2f} h/u_tau "
          f"({flow['steps']} steps in all), Re_tau = {flow['re_tau']:.1f}, "
          f"U_bulk+ = {flow['u_bulk_plus']:.2f}; {len(groups)} groups, {grains} grains; "
          f"flow {timing['flow_ns_per_cell_step']:.0f} ns/cell/step, grains "
          f"{1e9 * timing.get('particle_step_s_all_groups', 0.0) / max(1, sum(g['steps'] * int(g['count']) for g in groups.values())):.0f}"
          " ns/grain/step (wall, all ranks together).", ""]
    fig41(d, groups, md)
    concentration(d, groups, md)
    (d / "thesis_report.md").write_text("\n".join(md) + "\n")
    print("\n".join(md))
    if (d / "profiles.csv").exists():
        subprocess.run([sys.executable, str(Path(__file__).parent / "compare_mkm.py"), str(d)],
                       check=False)
    print(f"figures and thesis_report.md in {d}")


if __name__ == "__main__":
    main()
