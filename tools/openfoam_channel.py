#!/usr/bin/python3
"""Mean profiles of an OpenFOAM channel LES, written as a salto output folder.

Usage: /usr/bin/python3 tools/openfoam_channel.py CASE_DIR OUT_DIR --log LOG
           [--time T] [--average-from T0] [--nu NU] [--h H]

Reads the ASCII fields of time directory T (default: the latest) of an
OpenFOAM case on a structured channel mesh: UMean and UPrime2Mean (the
fieldAverage function object) and C (postProcess -func writeCellCentres).
Averages them over wall-parallel planes (cells sharing a centre y), folds the
two halves, and takes u_tau from the mean pressure gradient that
meanVelocityForce logs ("pressure gradient = ..."), averaged over the log's
steps from T0 on: u_tau^2 = h dP/dx. Writes OUT_DIR/profiles.csv and
OUT_DIR/summary.json in salto's format, so tools/compare_mkm.py scores it
like a salto run. Exits 2, naming the file, on missing or malformed input.
"""
import argparse
import json
import re
import sys
from pathlib import Path

import numpy as np

NUMBER = r"[-+0-9.eE]+"


def fail(message):
    print(f"openfoam_channel: {message}", file=sys.stderr)
    sys.exit(2)


def read_internal_field(path, width):
    """The internalField of an ASCII OpenFOAM field as an (n, width) array."""
    if not path.exists():
        fail(f"{path}: not found")
    text = path.read_text(errors="replace")
    if "FoamFile" not in text or "internalField" not in text:
        fail(f"{path}: not an OpenFOAM field file")
    m = re.search(r"internalField\s+nonuniform\s+List<\w+>\s*(\d+)\s*\(", text)
    if not m:
        fail(f"{path}: internalField is not a nonuniform ASCII list (binary or uniform?)")
    n = int(m.group(1))
    start = m.end()
    # The list ends with the first ")" alone on a line after the entries.
    end = text.find("\n)", start)
    body = text[start:end]
    values = np.array(re.findall(NUMBER, body), dtype=float)
    if values.size != n * width:
        fail(f"{path}: {values.size} numbers for {n} entries of {width}")
    return values.reshape(n, width)


def latest_time(case):
    times = [d for d in case.iterdir() if d.is_dir() and re.fullmatch(NUMBER, d.name)]
    times = [d for d in times if float(d.name) > 0]
    if not times:
        fail(f"{case}: no time directory after 0")
    return max(times, key=lambda d: float(d.name))


def pressure_gradient(log, t_from):
    """Mean of meanVelocityForce's pressure gradient over the steps at t >= t_from."""
    if not log.exists():
        fail(f"{log}: solver log not found")
    t, by_step = None, {}
    for line in log.read_text(errors="replace").splitlines():
        m = re.match(rf"^Time = ({NUMBER})\s*$", line)
        if m:
            t = float(m.group(1))
        m = re.search(rf"pressure gradient = ({NUMBER})", line)
        if m and t is not None and t >= t_from:
            by_step[t] = float(m.group(1))  # the last corrector's value of the step
    if not by_step:
        fail(f"{log}: no 'pressure gradient = ' lines after t = {t_from}")
    return float(np.mean(list(by_step.values()))), len(by_step)


def plane_profiles(y, mean, prime2, h):
    """Plane averages by centre y, folded about the centreline: y/h in (0, 1]."""
    keys = np.round(y / h, 8)
    levels = np.unique(keys)
    prof = []
    for lv in levels:
        sel = keys == lv
        prof.append(np.concatenate(([lv], mean[sel].mean(0), prime2[sel].mean(0))))
    prof = np.array(prof)
    lower = prof[prof[:, 0] < 1.0]
    upper = prof[prof[:, 0] > 1.0][::-1]
    if len(lower) != len(upper):
        fail("the mesh's y levels are not symmetric about the centreline")
    folded = lower.copy()
    # Mirror: y -> 2h - y flips the sign of v and of the uv, vz shear stresses.
    sign = np.array([1, 1, -1, 1, 1, -1, 1, 1, -1, 1])
    folded[:, 1:] = 0.5 * (lower[:, 1:] + sign[1:] * upper[:, 1:])
    return folded


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case", type=Path)
    ap.add_argument("out", type=Path)
    ap.add_argument("--log", type=Path, required=True)
    ap.add_argument("--time", default=None)
    ap.add_argument("--average-from", type=float, default=0.0)
    ap.add_argument("--nu", type=float, default=2e-5)
    ap.add_argument("--h", type=float, default=1.0)
    ap.add_argument("--grid", default="40,50,30")
    ap.add_argument("--wall-s", type=float, default=0.0, help="solver wall time, for summary.json")
    args = ap.parse_args()
    if not args.case.is_dir():
        fail(f"{args.case}: not an OpenFOAM case folder")
    tdir = args.case / args.time if args.time else latest_time(args.case)
    c = read_internal_field(tdir / "C", 3)
    mean = read_internal_field(tdir / "UMean", 3)
    prime2 = read_internal_field(tdir / "UPrime2Mean", 6)
    if not (len(c) == len(mean) == len(prime2)):
        fail(f"{tdir}: C, UMean and UPrime2Mean have different cell counts")
    dpdx, n_steps = pressure_gradient(args.log, args.average_from)
    u_tau = float(np.sqrt(dpdx * args.h))
    re_tau = u_tau * args.h / args.nu
    prof = plane_profiles(c[:, 1], mean, prime2, args.h)
    y = prof[:, 0]
    U = prof[:, 1] / u_tau
    rxx, rxy, ryy, rzz = prof[:, 4], prof[:, 5], prof[:, 7], prof[:, 9]
    y_plus = y * re_tau
    args.out.mkdir(parents=True, exist_ok=True)
    with open(args.out / "profiles.csv", "w") as f:
        f.write("y_plus,U_plus,urms_plus,vrms_plus,wrms_plus,uv_plus,nut_over_nu\n")
        for row in zip(y_plus, U, np.sqrt(np.maximum(rxx, 0)) / u_tau,
                       np.sqrt(np.maximum(ryy, 0)) / u_tau, np.sqrt(np.maximum(rzz, 0)) / u_tau,
                       rxy / u_tau ** 2):
            f.write(",".join(f"{v:.10g}" for v in row) + ",0\n")
    # Bulk and centre velocity: cell-height weights from the folded centres.
    faces = np.concatenate(([0.0], 0.5 * (y[1:] + y[:-1]), [1.0]))
    u_bulk = float(np.sum(U * np.diff(faces)))
    t_end = float(tdir.name)
    nx, ny, nz = (int(v) for v in args.grid.split(","))
    summary = {
        "case": {"flow": {"grid": {"nx": nx, "ny": ny, "nz": nz},
                          "sgs": {"model": "OpenFOAM WALE", "cs": 0.0}, "re_tau": re_tau}},
        "flow": {"re_tau": re_tau, "u_tau": u_tau, "u_bulk_plus": u_bulk,
                 "u_centre_plus": float(U[-1]),
                 "averaging_time": (t_end - args.average_from) * u_tau / args.h,
                 "stats_samples": n_steps, "time": t_end * u_tau / args.h},
        "timing": {"wall_s": args.wall_s},
        "status": "ok",
        "source": f"OpenFOAM case {args.case}, time {tdir.name}",
    }
    (args.out / "summary.json").write_text(json.dumps(summary, indent=2))
    print(f"openfoam_channel: Re_tau {re_tau:.1f} (u_tau {u_tau:.5g} from {n_steps} steps' "
          f"pressure gradient), U_bulk+ {u_bulk:.3f}; profiles in {args.out}")


if __name__ == "__main__":
    main()
