#!/usr/bin/python3
"""Scores a salto run's profiles.csv against the MKM (1999) DNS and plots them.

Usage: /usr/bin/python3 tools/compare_mkm.py OUTPUT_DIR [--dns 180|395|590] [--png FILE]

Scoring (../shared/docs/validation-targets.md): relative errors of U_bulk+ and
U_centre+, relative L2 error of U+ over 1 <= y+ <= Re_tau (LES interpolated to
the DNS points), relative errors of the rms peaks and of min <u'v'>+, and the
shift of the u_rms+ peak. Prints a Markdown table and writes validation.json.
"""
import argparse
import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from reference_data import load_mkm, load_openfoam_re180_smagorinsky  # noqa: E402


def trapezoid(y, f):
    return float(np.sum(0.5 * (f[1:] + f[:-1]) * np.diff(y)))


def score(run_dir, dns_case):
    prof = np.genfromtxt(run_dir / "profiles.csv", delimiter=",", names=True)
    summary = json.loads((run_dir / "summary.json").read_text())
    dns = load_mkm(dns_case)
    re_tau_dns = dns["y_plus"][-1] / dns["y"][-1]
    les = {k: prof[k] for k in prof.dtype.names}
    re_tau = summary["flow"]["re_tau"]
    mask = (dns["y_plus"] >= 1.0) & (dns["y_plus"] <= min(re_tau, les["y_plus"][-1]))
    U_les = np.interp(dns["y_plus"][mask], les["y_plus"], les["U_plus"])
    U_dns = dns["U"][mask]
    l2 = float(np.sqrt(np.sum((U_les - U_dns) ** 2) / np.sum(U_dns ** 2)))
    ub_dns = trapezoid(dns["y"], dns["U"])
    uc_dns = float(dns["U"][-1])
    ipk_l, ipk_d = int(np.argmax(les["urms_plus"])), int(np.argmax(dns["urms"]))

    def rel(a, b):
        return (a - b) / b

    rows = {
        "U_bulk+": (summary["flow"]["u_bulk_plus"], ub_dns),
        "U_centre+": (summary["flow"]["u_centre_plus"], uc_dns),
        "peak u_rms+": (float(les["urms_plus"][ipk_l]), float(dns["urms"][ipk_d])),
        "max v_rms+": (float(np.max(les["vrms_plus"])), float(np.max(dns["vrms"]))),
        "max w_rms+": (float(np.max(les["wrms_plus"])), float(np.max(dns["wrms"]))),
        "min <u'v'>+": (float(np.min(les["uv_plus"])), float(np.min(dns["uv"]))),
    }
    result = {
        "dns_case": f"chan{dns_case}", "re_tau_dns": re_tau_dns, "re_tau_les": re_tau,
        "averaging_time": summary["flow"]["averaging_time"],
        "samples": summary["flow"]["stats_samples"],
        "grid": [summary["case"]["flow"]["grid"][k] for k in ("nx", "ny", "nz")],
        "cs": summary["case"]["flow"]["sgs"]["cs"], "sgs": summary["case"]["flow"]["sgs"]["model"],
        "U_plus_relative_L2": l2,
        "u_rms_peak_y_plus": [float(les["y_plus"][ipk_l]), float(dns["y_plus"][ipk_d])],
        "quantities": {k: {"les": a, "dns": b, "relative_error": rel(a, b)}
                       for k, (a, b) in rows.items()},
    }
    return les, dns, result


def print_table(r, name="salto"):
    print(f"{name} vs MKM {r['dns_case']} (Re_tau DNS {r['re_tau_dns']:.2f}, LES {r['re_tau_les']:.2f}; "
          f"grid {r['grid']}, {r['sgs']} Cs={r['cs']}, averaged over {r['averaging_time']:.1f} h/u_tau, "
          f"{r['samples']} samples)\n")
    print(f"| quantity | {name} | MKM | relative error |\n|---|---|---|---|")
    for k, q in r["quantities"].items():
        print(f"| {k} | {q['les']:.3f} | {q['dns']:.3f} | {100 * q['relative_error']:+.1f} % |")
    print(f"| U+ relative L2 (1 <= y+ <= Re_tau) | | | {100 * r['U_plus_relative_L2']:.1f} % |")
    pk = r["u_rms_peak_y_plus"]
    print(f"| y+ of the u_rms+ peak | {pk[0]:.1f} | {pk[1]:.1f} | shift {pk[0] - pk[1]:+.1f} |")


def plot(les, dns, result, png, openfoam=None, other=None):
    """other: (label, profiles, result) of a second LES in salto's format, drawn dashed."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    ax[0].semilogx(dns["y_plus"][1:], dns["U"][1:], "k-", label=f"MKM DNS {result['dns_case']}")
    ax[0].semilogx(les["y_plus"], les["U_plus"], "o", ms=3, color="C0", label="salto LES")
    if openfoam is not None:
        ax[0].semilogx(openfoam["y_plus"], openfoam["U"], "--", color="C3",
                       label="OpenFOAM LES (Smag.+vD)")
    if other is not None:
        ax[0].semilogx(other[1]["y_plus"], other[1]["U_plus"], "--", color="C3", label=other[0])
    ax[0].set_xlabel("$y^+$")
    ax[0].set_ylabel("$U^+$")
    ax[0].legend()
    ax[0].grid(alpha=0.3)
    for key, lkey, c, name in (("urms", "urms_plus", "C0", "u"), ("vrms", "vrms_plus", "C1", "v"),
                               ("wrms", "wrms_plus", "C2", "w")):
        ax[1].plot(dns["y_plus"], dns[key], "-", color=c, label=f"${name}'_{{rms}}$ DNS")
        ax[1].plot(les["y_plus"], les[lkey], "o", ms=3, color=c, label=f"${name}'_{{rms}}$ salto")
    ax[1].plot(dns["y_plus"], dns["uv"], "k-", label="$<u'v'>$ DNS")
    ax[1].plot(les["y_plus"], les["uv_plus"], "ko", ms=3, label="$<u'v'>$ salto")
    if other is not None:
        for lkey, c in (("urms_plus", "C0"), ("vrms_plus", "C1"), ("wrms_plus", "C2"),
                        ("uv_plus", "k")):
            ax[1].plot(other[1]["y_plus"], other[1][lkey], "--", color=c, lw=1)
        ax[1].plot([], [], "k--", lw=1, label=other[0])
    ax[1].set_xlim(0, result["re_tau_dns"])
    ax[1].set_xlabel("$y^+$")
    ax[1].set_ylabel("wall units")
    ax[1].legend(fontsize=7, ncol=2)
    ax[1].grid(alpha=0.3)
    fig.suptitle(f"salto LES, grid {result['grid']}, averaged {result['averaging_time']:.0f} $h/u_\\tau$")
    fig.tight_layout()
    fig.savefig(png, dpi=120)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir", type=Path)
    ap.add_argument("--dns", default=None, choices=["180", "395", "590"])
    ap.add_argument("--png", type=Path, default=None)
    ap.add_argument("--with", dest="other", type=Path, default=None,
                    help="a second LES folder in salto's format (tools/openfoam_channel.py), "
                         "scored and drawn beside")
    ap.add_argument("--with-label", default="OpenFOAM LES")
    args = ap.parse_args()
    if not (args.run_dir / "profiles.csv").exists():
        sys.exit(f"{args.run_dir}: no profiles.csv (is it a salto output folder?)")
    summary = json.loads((args.run_dir / "summary.json").read_text())
    dns_case = args.dns or min(("180", "395", "590"),
                               key=lambda c: abs(float(c) - summary["case"]["flow"]["re_tau"]))
    les, dns, result = score(args.run_dir, dns_case)
    print_table(result)
    (args.run_dir / "validation.json").write_text(json.dumps(result, indent=2))
    other = None
    if args.other is not None:
        if not (args.other / "profiles.csv").exists():
            sys.exit(f"{args.other}: no profiles.csv")
        other_les, _, other_result = score(args.other, dns_case)
        print()
        print_table(other_result, args.with_label)
        (args.other / "validation.json").write_text(json.dumps(other_result, indent=2))
        other = (args.with_label, other_les, other_result)
    png = args.png or (args.run_dir / f"profiles_vs_mkm{dns_case}.png")
    reference = load_openfoam_re180_smagorinsky() if dns_case == "180" and other is None else None
    plot(les, dns, result, png, reference, other)
    print(f"\nfigure: {png}")


if __name__ == "__main__":
    main()
