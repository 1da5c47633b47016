#!/usr/bin/python3
"""The accuracy-cost ladder from the runs of studies/accuracy_cost.sh.

Usage: /usr/bin/python3 tools/accuracy_cost.py DIR

Reads DIR/flow/* (scored against MKM chan590 with tools/compare_mkm.py's
score), DIR/schemes180/* (against chan180; with DIR/flow/scheme_* the x-z
scheme rungs), DIR/pressure/* (petsc's velocity against fft's after the same steps),
DIR/particles/KNOB/results.csv (H, L, u_p and the dispersion exponents against
the finest setting of the knob) and DIR/interpolation (trilinear against
cubic), and writes DIR/accuracy_cost.csv, DIR/accuracy_cost.md and
DIR/accuracy_cost.png (error against wall time per simulated unit, both axes
logarithmic, one curve per knob) and DIR/accuracy_cost_schemes.png (the
U_bulk+ and w_rms+ errors of each scheme against its cost). A part that was
not run is left out.
"""
import csv
import json
import math
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from compare_mkm import score  # noqa: E402

# The finest setting of each particle knob: the reference of its rungs.
PARTICLE_REFERENCE = {"dt": "0.005", "basset_window": "512", "collisions": "true",
                      "forces": "all"}
FORCE_NAMES = ["weight", "drag", "lift", "basset", "magnus", "added_mass", "fluid_acceleration"]
FLOW_ORDER = ["grid", "cfl", "sgs", "cs"]
# What the knobs varied on the base grid hold there (cases/channel590.toml).
FLOW_BASE_LABELS = {"cfl": "1.0", "sgs": "smagorinsky", "cs": "0.1"}


def force_label(text):
    """['weight','drag',...] as 'all', 'all but X' or 'weight+drag'."""
    names = [n.strip().strip('"') for n in text.strip("[]").split(",") if n.strip()]
    missing = [n for n in FORCE_NAMES if n not in names]
    if not missing:
        return "all"
    if len(missing) == 1:
        return f"all but {missing[0]}"
    return "+".join(names)


def scored_rung(folder, dns_case):
    """A finished flow run scored against MKM: (its row without part, knob, setting,
    error and detail; the relative errors by quantity), or None."""
    if not (folder / "summary.json").exists():
        return None
    summary = json.loads((folder / "summary.json").read_text())
    if summary.get("status") != "ok" or summary["flow"]["averaging_time"] <= 0:
        return None
    _, _, r = score(folder, dns_case)
    q = r["quantities"]
    errors = {"U_bulk+": q["U_bulk+"]["relative_error"],
              "u_rms+ peak": q["peak u_rms+"]["relative_error"],
              "w_rms+ peak": q["max w_rms+"]["relative_error"], "L2(U+)": r["U_plus_relative_L2"]}
    simulated = summary["flow"]["time"] - summary["flow"]["start_time"]
    row = {"cost": summary["timing"]["flow_step_s"] / simulated,
           "cost_unit": f"wall s per h/u_tau on {summary['timing']['mpi_ranks']} ranks",
           "ns_per_cell_step": summary["timing"]["flow_ns_per_cell_step"],
           "grid": "x".join(str(v) for v in r["grid"]),
           "averaging_time": summary["flow"]["averaging_time"]}
    return row, errors


def error_detail(errors):
    return ", ".join(f"{k} {100 * v:.1f} %" if k == "L2(U+)" else f"{k} {100 * v:+.1f} %"
                     for k, v in errors.items())


def flow_rows(base):
    rows = []
    for folder in sorted((base / "flow").glob("*/")):
        rung = None if folder.name.startswith("scheme_") else scored_rung(folder, 590)
        if rung is None:
            continue
        row, errors = rung
        knob, _, setting = folder.name.partition("_")
        row.update(part="flow", knob=knob, setting=setting, detail=error_detail(errors),
                   error=max(abs(errors["U_bulk+"]), abs(errors["u_rms+ peak"]), errors["L2(U+)"]),
                   folder=str(folder.relative_to(base)))
        rows.append(row)
    # The base setting of the knobs varied on one grid is that grid's rung.
    for knob, label in FLOW_BASE_LABELS.items():
        grids = {r["grid"] for r in rows if r["knob"] == knob}
        for base in [r for r in rows if r["knob"] == "grid" and r["grid"] in grids]:
            rows.append(dict(base, knob=knob, setting=f"{label} (base)"))
    key = {k: i for i, k in enumerate(FLOW_ORDER)}
    rows.sort(key=lambda r: (key.get(r["knob"], 99), r["cost"]))
    return rows



def scheme_rows(base):
    """The x-z scheme rungs: Re_tau = 180 (base/schemes180/SCHEME-N) and 590
    (base/flow/scheme_SCHEME-N); error: the larger of the U_bulk+ and w_rms+ errors."""
    rows = []
    folders = [(f, 180) for f in sorted((base / "schemes180").glob("*-*/"))]
    folders += [(f, 590) for f in sorted((base / "flow").glob("scheme_*/"))]
    for folder, re_tau in folders:
        rung = scored_rung(folder, re_tau)
        if rung is None:
            continue
        row, errors = rung
        scheme, _, points = folder.name.removeprefix("scheme_").partition("-")
        row.update(part="scheme", knob=f"{scheme}, Re_tau {re_tau}", setting=row["grid"],
                   scheme=scheme, re_tau=re_tau, detail=error_detail(errors),
                   error=max(abs(errors["U_bulk+"]), abs(errors["w_rms+ peak"])),
                   error_u_bulk=abs(errors["U_bulk+"]), error_w_rms=abs(errors["w_rms+ peak"]),
                   folder=str(folder.relative_to(base)))
        rows.append(row)
    rows.sort(key=lambda r: (r["re_tau"], r["scheme"], r["cost"]))
    return rows


def plot_schemes(rows, png):
    """|U_bulk+ error| and |w_rms+ peak error| against cost, a curve per scheme and
    Reynolds number (circles 180, squares 590)."""
    sel = [r for r in rows if r["part"] == "scheme"]
    if not sel:
        return
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    colours = {"fd2": "C0", "spectral": "C1", "compact6": "C2"}
    fig, axes = plt.subplots(1, 2, figsize=(10.4, 4.3))
    for ax, key, title in ((axes[0], "error_u_bulk", "U_bulk+ (the drag)"),
                           (axes[1], "error_w_rms", "w_rms+ peak")):
        for label in dict.fromkeys(r["knob"] for r in sel):
            pts = sorted((r for r in sel if r["knob"] == label), key=lambda r: r["cost"])
            xs, ys = [r["cost"] for r in pts], [max(r[key], 1e-4) for r in pts]
            marker = "o-" if pts[0]["re_tau"] == 180 else "s--"
            ax.loglog(xs, ys, marker, color=colours.get(pts[0]["scheme"], "C3"), label=label)
            for r, x, y in zip(pts, xs, ys):
                ax.annotate(r["grid"], (x, y), fontsize=6, xytext=(3, 3), textcoords="offset points")
        finish_panel(ax, sel[0]["cost_unit"], "|relative error| against MKM", title, 7)
    fig.tight_layout()
    fig.savefig(png, dpi=120)


def finish_panel(ax, xlabel, ylabel, title, legend_size):
    """Labels, title, grid and legend of one log-log panel."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=legend_size)


def velocity(path):
    import h5py
    with h5py.File(path, "r") as f:
        return [np.asarray(f[c]) for c in ("u", "v", "w")]


def pressure_rows(base):
    rows = []
    ref_dir = base / "pressure" / "fft"
    if not (ref_dir / "checkpoint.h5").exists():
        return rows
    ref = velocity(ref_dir / "checkpoint.h5")
    norm = math.sqrt(sum(float(np.sum(c * c)) for c in ref))
    for folder in sorted((base / "pressure").glob("*/")):
        if not (folder / "checkpoint.h5").exists():
            continue
        summary = json.loads((folder / "summary.json").read_text())
        vel = velocity(folder / "checkpoint.h5")
        diff = math.sqrt(sum(float(np.sum((a - b) ** 2)) for a, b in zip(vel, ref))) / norm
        timing = summary["timing"]
        solve = timing["phases_s"].get("pressure_solve", 0.0)
        rows.append({
            "part": "pressure", "knob": "solver", "setting": folder.name,
            "error": diff,
            "detail": f"pressure solve {100 * solve / max(timing['flow_step_s'], 1e-30):.0f} % "
                      f"of the step, {summary['flow']['pressure_iterations_last']} iterations",
            "cost": timing["flow_ns_per_cell_step"], "cost_unit": "ns/cell/step",
            "ns_per_cell_step": timing["flow_ns_per_cell_step"],
            "folder": str(folder.relative_to(base)),
        })
    return rows


def read_results(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def particle_errors(row, ref):
    def rel(k):
        a, b = float(row[k]), float(ref[k])
        return abs(a - b) / abs(b) if b else float("nan")
    e = {k: rel(k) for k in ("H_mean", "L_mean", "up_mean")}
    g = {k: abs(float(row[k]) - float(ref[k])) for k in ("gamma_x_local", "gamma_z_local")
         if row.get(k) not in (None, "") and ref.get(k) not in (None, "")}
    # Sampling noise of the means: the reference's standard errors.
    jumps = max(float(ref["jumps"]), 1.0)
    noise = max(float(ref[s]) / float(ref[m]) for m, s in
                (("H_mean", "H_std"), ("L_mean", "L_std"), ("up_mean", "up_std"))) / math.sqrt(jumps)
    return e, g, noise


def bed_impact_rate(folder):
    """Bed impacts per grain per d/u* of a run: each splits a grain's step."""
    summary = json.loads((folder / "summary.json").read_text())["particles"]
    return summary["bed_impacts"] / max(summary["count"] * summary["time"], 1e-30)


def particle_row(base, knob, setting, result, ref, dt, folder, context=None):
    """A particle rung: H, L, u_p (and the dispersion exponents) against the knob's
    reference, cost per simulated d/u*. context: a note in place of the bed-impact rate
    (the live-LES rungs), whose noise then stays out of the figure's noise floor."""
    e, g, noise = particle_errors(result, ref)
    ns = float(result["particle_ns_per_particle_step"])
    detail = (f"H {100 * e['H_mean']:.1f} %, L {100 * e['L_mean']:.1f} %, "
              f"u_p {100 * e['up_mean']:.1f} %")
    row = {"part": "particles", "knob": knob, "setting": setting, "error": max(e.values()),
           "cost": ns / dt, "cost_unit": "ns per grain per d/u*", "ns_per_grain_step": ns,
           "folder": str(folder.relative_to(base))}
    if context is not None:
        row["detail"] = detail + f" ({context}; noise {100 * noise:.1f} %)"
        return row
    impacts = bed_impact_rate(folder)
    row["detail"] = (detail + "".join(f", {k.split('_')[1]} exponent {v:.2f}" for k, v in g.items())
                     + f" (noise {100 * noise:.1f} %); {impacts:.3f} bed impacts per grain per d/u*")
    row.update(bed_impacts_per_grain_time=impacts, noise=noise)
    return row


def particle_rows(base):
    rows = []
    for knob, reference in PARTICLE_REFERENCE.items():
        path = base / "particles" / knob / "results.csv"
        if not path.exists():
            continue
        runs = [r for r in read_results(path) if r.get("exit_code") == "0"]
        if not runs:
            print(f"accuracy_cost: {path}: no finished run, left out", file=sys.stderr)
            continue
        key = next(k for k in runs[0] if k.startswith("particles."))
        label = (lambda r: force_label(r[key])) if knob == "forces" else (lambda r: r[key])
        ref = next((r for r in runs if label(r) == reference), None)
        if ref is None:
            continue
        for r in runs:
            dt = float(r[key]) if knob == "dt" else 0.02
            rows.append(particle_row(base, knob, label(r), r, ref, dt, path.parent / r["folder"]))
    folder = base / "interpolation" / "run" / "groups"
    if (folder / "cubic" / "results.toml").exists():
        import tomllib
        names = [n for n in ("trilinear", "single", "cubic") if (folder / n / "results.toml").exists()]
        res = {n: {k: str(v) for k, v in tomllib.loads((folder / n / "results.toml").read_text()).items()}
               for n in names}
        for n in names:
            rows.append(particle_row(base, "interpolation", n, res[n], res["cubic"], 0.02,
                                     folder / n, "live LES 180"))
    return rows


def write_csv(rows, path):
    cols = ["part", "knob", "setting", "error", "detail", "cost", "cost_unit", "ns_per_cell_step",
            "ns_per_grain_step", "bed_impacts_per_grain_time", "grid", "averaging_time", "folder"]
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=cols, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in r.items()})


def write_markdown(rows, path, machine):
    lines = [f"Accuracy against cost ({machine})", ""]
    for part, title, err in (("flow", "Flow (smooth Re_tau = 590 against MKM chan590)",
                              "error: largest of U_bulk+, u_rms+ peak, L2(U+)"),
                             ("scheme", "x-z scheme (Re_tau = 180 and 590 against MKM)",
                              "error: larger of U_bulk+, w_rms+ peak"),
                             ("pressure", "Pressure solver (velocity against fft's after the same steps)",
                              "relative L2 difference"),
                             ("particles", "Particles (against the finest setting of each knob)",
                              "error: largest of H, L, u_p")):
        sel = [r for r in rows if r["part"] == part]
        if not sel:
            continue
        lines += [f"### {title}", "", f"| knob | setting | {err} | details | cost |",
                  "|---|---|---|---|---|"]
        for r in sel:
            lines.append(f"| {r['knob']} | {r['setting']} | {100 * r['error']:.2g} % | {r['detail']} "
                         f"| {r['cost']:.3g} {r['cost_unit']} |")
        lines.append("")
    Path(path).write_text("\n".join(lines))


def plot(rows, png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    panels = [("flow", "flow: error against MKM 590"), ("pressure", "pressure: against fft"),
              ("particles", "particles: error against the finest setting")]
    panels = [p for p in panels if any(r["part"] == p[0] for r in rows)]
    if not panels:
        return
    fig, axes = plt.subplots(1, len(panels), figsize=(5.2 * len(panels), 4.3), squeeze=False)
    for ax, (part, title) in zip(axes[0], panels):
        sel = [r for r in rows if r["part"] == part]
        for i, knob in enumerate(dict.fromkeys(r["knob"] for r in sel)):
            pts = sorted((r for r in sel if r["knob"] == knob), key=lambda r: r["cost"])
            floor = 1e-4 if part != "pressure" else 1e-16
            xs = [r["cost"] for r in pts]
            ys = [max(r["error"], floor) for r in pts]
            ax.loglog(xs, ys, "-", color=f"C{i}", label=knob)
            for r, x, y in zip(pts, xs, ys):
                # The reference of a knob (error 0) sits on the floor, hollow.
                ref = r["error"] == 0.0 and part != "flow"
                ax.plot([x], [y], "o", color=f"C{i}", mfc="white" if ref else f"C{i}")
                ax.annotate(r["setting"] + (" (ref.)" if ref else ""), (x, y), fontsize=7,
                            xytext=(3, 3), textcoords="offset points")
        noise = [r["noise"] for r in sel if "noise" in r]
        if noise:
            ax.axhline(max(noise), color="grey", ls=":", lw=1)
            ax.text(ax.get_xlim()[0], max(noise), " sampling noise", fontsize=7, color="grey",
                    va="bottom")
        finish_panel(ax, sel[0]["cost_unit"], "relative error", title, 8)
    fig.tight_layout()
    fig.savefig(png, dpi=120)


def main():
    if len(sys.argv) != 2:
        raise SystemExit("usage: tools/accuracy_cost.py DIR")
    base = Path(sys.argv[1])
    if not base.is_dir():
        raise SystemExit(f"{base}: not a folder of studies/accuracy_cost.sh runs")
    rows = flow_rows(base) + scheme_rows(base) + pressure_rows(base) + particle_rows(base)
    if not rows:
        raise SystemExit(f"{base}: no finished rungs found")
    machine = (base / "machine.txt").read_text().strip() if (base / "machine.txt").exists() else ""
    write_csv(rows, base / "accuracy_cost.csv")
    write_markdown(rows, base / "accuracy_cost.md", machine)
    plot([r for r in rows if r["part"] != "scheme"], base / "accuracy_cost.png")
    plot_schemes(rows, base / "accuracy_cost_schemes.png")
    print((base / "accuracy_cost.md").read_text())
    print(f"written: {base / 'accuracy_cost.csv'}, accuracy_cost.md, accuracy_cost.png, "
          "accuracy_cost_schemes.png")


if __name__ == "__main__":
    main()
