"""Table rows of the benchmark and study scripts, from the summaries the runs wrote.

Each subcommand reads one run's (or one folder of runs') summary.json and
prints Markdown table rows; the shell scripts in bench/ and studies/ print the
table heads and call these. Run with Debian's /usr/bin/python3.

    bench_tables.py flow SUMMARY SOLVER RANKS       # bench/run_flow_bench.sh
    bench_tables.py sgs SUMMARY MODEL               # bench/run_flow_bench.sh
    bench_tables.py scheme SUMMARY SCHEME RANKS     # bench/run_scheme_bench.sh
    bench_tables.py particles SUMMARY LABEL         # bench/run_particle_bench.sh
    bench_tables.py scaling FOLDER RANKS...         # bench/run_scaling.sh
    bench_tables.py pressure FOLDER MACHINE         # bench/run_pressure_bench.sh
    bench_tables.py cfl RUN_FOLDER CFL              # studies/cfl_study.sh
    bench_tables.py grains WORK                     # studies/openfoam_channel395.sh
    bench_tables.py grain_run SUMMARY RUN LABEL     # bench/run_grain_targets.sh
    bench_tables.py gbench JSON RUN                 # bench/run_grain_targets.sh
"""
import csv
import glob
import json
import os
import sys


def load(path):
    with open(path) as f:
        return json.load(f)


def phases_per(timing, per):
    """The phases, largest first, each as ns per `per` (cells x steps, or grains x steps)."""
    ranked = sorted(timing["phases_s"].items(), key=lambda kv: -kv[1])
    return ranked, [(k, v / per * 1e9) for k, v in ranked]


def flow_row(summary, solver, ranks):
    d = load(summary)
    t = d["timing"]
    per = d["flow"]["cells"] * t["timed_steps"]
    _, phases = phases_per(t, per)
    ph = ", ".join(f"{k} {v:.1f}" for k, v in phases)
    print(f"| {solver} | {ranks} | {t['flow_ns_per_cell_step']:.1f} | {ph} |")


def sgs_row(summary, model):
    d = load(summary)
    t = d["timing"]
    per = d["flow"]["cells"] * t["timed_steps"]
    sgs = t["phases_s"].get("sgs_viscosity", 0.0) / per * 1e9
    print(f"| {model} | {t['flow_ns_per_cell_step']:.1f} | {sgs:.1f} |")


def scheme_row(summary, scheme, ranks):
    """Cost per step and per simulated h/u_tau of one flow.scheme."""
    d = load(summary)
    t, f = d["timing"], d["flow"]
    per = f["cells"] * t["timed_steps"]
    _, phases = phases_per(t, per)
    ph = ", ".join(f"{k} {v:.0f}" for k, v in phases[:4])
    steps = f["steps"]
    dt = (f["time"] - f["start_time"]) / steps if steps else float("nan")
    per_time = t["flow_step_s"] / t["timed_steps"] / dt if t["timed_steps"] else float("nan")
    print(f"| {scheme} | {ranks} | {t['flow_ns_per_cell_step']:.0f} | {dt:.2e} | "
          f"{per_time:.0f} | {f['max_divergence']:.1e} | {ph} |")


def grain_run_row(summary, run, label):
    """One run's grain cost per grain and step (every group's particle step)."""
    t = load(summary)["timing"]
    print(f"| {run} | {label} | {t['particle_ns_per_particle_step']:.0f} |")


def gbench_rows(path, run):
    """Google Benchmark's JSON: a grain kernel's ns per grain step, or a machine limit."""
    for b in load(path)["benchmarks"]:
        name = b["name"].removesuffix("/min_time:2.000")
        if "ns_per_grain_step" in b or "ns_per_particle_step" in b:
            ns = b.get("ns_per_grain_step", b.get("ns_per_particle_step")) * 1e9
            print(f"| {run} | {name} ({b.get('label', '')}) | {ns:.0f} |")
        elif "bytes_per_second" in b:
            print(f"| {run} | {name} ({b.get('label', '')}) | {b['bytes_per_second'] / 1e9:.1f} GB/s |")
        elif "ns_per_line" in b:
            print(f"| {run} | {name} ({b.get('label', '')}) | {b['ns_per_line'] * 1e9:.2f} ns per line |")
        elif "flops" in b:
            print(f"| {run} | {name} ({b.get('label', '')}) | {b['flops'] / 1e9:.1f} GFLOP/s |")


def particle_row(summary, label):
    d = load(summary)
    t, p = d["timing"], d["particles"]
    _, phases = phases_per(t, p["count"] * p["steps"])
    ph = ", ".join(f"{k} {v:.0f}" for k, v in phases)
    print(f"| {label} | {p['count']} | {t['particle_ns_per_particle_step']:.0f} | "
          f"{p['collisions_per_particle']:.2f} | {ph} |")


def scaling_table(out, counts):
    counts = [int(c) for c in counts]
    rows = {}
    for n in counts:
        d = load(f"{out}/np{n}/summary.json")
        t = d["timing"]
        steps = t["timed_steps"]
        grains = d["particles"]["count"] if "particles" in d else 0
        grain_s = t.get("particles_with_sampling_s", 0.0)
        rows[n] = dict(step=(t["flow_step_s"] + grain_s) / steps, flow=t["flow_ns_per_cell_step"],
                       grain=grain_s / steps / max(grains, 1) * 1e9)
    base = counts[0]
    print("\n| ranks | wall s/step | speed-up | efficiency | flow ns/cell/step | grains ns/grain/step |")
    print("|---|---|---|---|---|---|")
    for n in counts:
        r = rows[n]
        s = rows[base]["step"] / r["step"]
        print(f"| {n} | {r['step']:.3f} | {s:.2f} | {s / (n / base):.2f} | {r['flow']:.0f} | "
              f"{r['grain']:.0f} |")


def pressure_table(out, machine):
    """The fastest of the repeats of each (ranks, solver) under OUT/runs; writes
    OUT/pressure_bench.md and .csv too."""
    best = {}
    for path in glob.glob(f"{out}/runs/*/summary.json"):
        name = os.path.basename(os.path.dirname(path))
        ranks, label = name.split("_", 1)
        label = label.rsplit("_", 1)[0].replace("_", " ")
        d = load(path)
        key = (int(ranks[2:]), label)
        row = dict(ns=d["timing"]["flow_ns_per_cell_step"],
                   its=d["flow"]["pressure_iterations_last"], div=d["flow"]["max_divergence"])
        if key not in best or row["ns"] < best[key]["ns"]:
            best[key] = row

    def order(key):
        n, label = key
        tol = -float(label.split()[-1]) if label != "fft" else 0
        return (n, label != "fft", label.startswith("GAMG"), tol)

    lines = [f"Machine: {machine}; thesis grid 120 x 110 x 100, fastest of the repeats.", "",
             "| ranks | solver | ns/cell/step | x fft | CG iterations | max div u (u_tau/h) |",
             "|---|---|---|---|---|---|"]
    table = ["ranks,solver,ns_per_cell_step,ratio_to_fft,iterations,max_divergence"]
    for key in sorted(best, key=order):
        n, label = key
        r, fft = best[key], best[(n, "fft")]["ns"]
        lines.append(f"| {n} | {label} | {r['ns']:.0f} | {r['ns'] / fft:.1f} | {r['its']} | "
                     f"{r['div']:.1e} |")
        table.append(f"{n},{label},{r['ns']:.1f},{r['ns'] / fft:.3f},{r['its']},{r['div']:.3e}")
    with open(f"{out}/pressure_bench.md", "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(f"{out}/pressure_bench.csv", "w") as f:
        f.write("\n".join(table) + "\n")
    print("\n".join(lines))


def cfl_row(run, cfl):
    """One CFL target's run against MKM (tools/compare_mkm.py wrote validation.json)."""
    s = load(run + "/summary.json")
    validation = load(run + "/validation.json")
    v, l2 = validation["quantities"], validation["U_plus_relative_L2"]
    with open(run + "/history.csv") as f:
        rows = list(csv.DictReader(f))
    t0 = float(s["case"]["flow"]["stats"]["start_time"])
    rows = [r for r in rows if float(r["t"]) > t0]
    top = max(float(r["cfl"]) for r in rows)
    dt = sum(float(r["dt"]) for r in rows) / len(rows)
    ns = s["timing"]["flow_ns_per_cell_step"]

    def err(k):
        return f"{100 * v[k]['relative_error']:+.1f} %"

    print(f"| {cfl} | 0 | {top:.2f} | {dt:.2e} | {ns:.0f} | {ns / dt:.3g} | {err('U_bulk+')} | "
          f"{err('peak u_rms+')} | {err('max v_rms+')} | {err('max w_rms+')} | {100 * l2:.1f} % |")


def grains_table(work):
    """Grains driven by salto's LES and by a replay of OpenFOAM's (their results.toml)."""
    import tomllib
    res = {}
    for n in ("salto", "openfoam"):
        with open(f"{work}/grains_{n}/results.toml", "rb") as f:
            res[n] = tomllib.load(f)
    print("\n| grains (tau*/tau*c = 2.43, Rp = 73) driven by | H/d | L/d | u_p/u* | jumps |")
    print("|---|---|---|---|---|")
    for n, label in (("salto", "salto LES"), ("openfoam", "OpenFOAM LES (replay of its U)")):
        r = res[n]
        print(f"| {label} | {r['H_mean']:.3f} | {r['L_mean']:.2f} | {r['up_mean']:.2f} | "
              f"{r['jumps']} |")


COMMANDS = {"flow": flow_row, "sgs": sgs_row, "scheme": scheme_row, "particles": particle_row, "pressure": pressure_table,
            "cfl": cfl_row, "grains": grains_table, "grain_run": grain_run_row, "gbench": gbench_rows}

if __name__ == "__main__":
    if len(sys.argv) < 3 or (sys.argv[1] not in COMMANDS and sys.argv[1] != "scaling"):
        sys.exit(__doc__)
    if sys.argv[1] == "scaling":
        scaling_table(sys.argv[2], sys.argv[3:])
    else:
        COMMANDS[sys.argv[1]](*sys.argv[2:])
