"""Locates the reference data (MKM DNS, OpenFOAM LES) at run time.

Order: $SALTO_REFERENCE_DIR, then ../shared/reference beside the repository,
then tools/reference_data (filled by tools/fetch_reference.sh).
"""
import os
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parent.parent


def reference_dir():
    candidates = []
    if os.environ.get("SALTO_REFERENCE_DIR"):
        candidates.append(Path(os.environ["SALTO_REFERENCE_DIR"]))
    candidates += [REPO.parent / "shared" / "reference", REPO / "tools" / "reference_data"]
    for c in candidates:
        if (c / "mkm1999").is_dir():
            return c
    raise SystemExit(
        "reference data not found: set SALTO_REFERENCE_DIR or run tools/fetch_reference.sh "
        f"(looked in {', '.join(str(c) for c in candidates)})")


def load_mkm(re_tau_case):
    """MKM profiles: dict of arrays y, y_plus, U, urms, vrms, wrms, uv (wall units)."""
    base = reference_dir() / "mkm1999"
    means = np.loadtxt(base / f"chan{re_tau_case}.means", comments="#")
    rey = np.loadtxt(base / f"chan{re_tau_case}.reystress", comments="#")
    return {
        "y": means[:, 0], "y_plus": means[:, 1], "U": means[:, 2],
        "urms": np.sqrt(rey[:, 2]), "vrms": np.sqrt(rey[:, 3]), "wrms": np.sqrt(rey[:, 4]),
        "uv": rey[:, 5],
    }


def load_openfoam_re180_smagorinsky():
    """OpenFOAM v2306 LES (Smagorinsky + van Driest) at Re_tau ~ 180, in bulk units,
    converted to wall units with u_tau estimated from the first point (an estimate)."""
    base = (reference_dir() / "openfoam_les_mukha" / "re180_simulations" / "M1_re180_smag" /
            "graphs" / "1850")
    if not base.is_dir():
        return None
    nu = 3.5e-4
    u = np.loadtxt(base / "uxMean.xy")
    half = u[:, 0] <= 1.0
    y, U = u[half, 0], u[half, 1]
    u_tau = np.sqrt(nu * U[0] / y[0])
    out = {"y_plus": y * u_tau / nu, "U": U / u_tau, "u_tau": u_tau}
    for name, key in (("uxRMS.xy", "urms"), ("uyRMS.xy", "vrms"), ("uzRMS.xy", "wrms")):
        f = base / name
        if f.exists():
            d = np.loadtxt(f)
            out[key] = d[d[:, 0] <= 1.0, 1] / u_tau
    return out
