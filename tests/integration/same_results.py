"""Two output folders of the same run hold the same results: every file a run
appends or writes at its end (jumps, dispersion, trajectories, history,
profiles, results.toml) byte for byte, and summary.json's results (its case,
timing, status and this run's own start time aside) value for value.
Usage: same_results.py FOLDER_A FOLDER_B"""
import json
import os
import sys

COMPARED = ("jumps.csv", "dispersion.csv", "trajectories.csv", "history.csv", "profiles.csv",
            "results.toml")
# Lines of those that are timings, not results.
TIMINGS = (b"particle_ns_per_particle_step",)
IGNORED = ("case", "timing", "status", "start_time", "folder")


def results(value):
    """summary.json without what says how and when the run was made."""
    if isinstance(value, dict):
        return {k: results(v) for k, v in value.items() if k not in IGNORED}
    return value


def content(path):
    return [line for line in open(path, "rb") if not line.startswith(TIMINGS)]


def main(a, b):
    faults, seen = [], 0
    for root, _, files in os.walk(a):
        for name in files:
            path_a = os.path.join(root, name)
            path_b = os.path.join(b, os.path.relpath(path_a, a))
            if name in COMPARED:
                seen += 1
                if not os.path.exists(path_b):
                    faults.append(f"{path_b} is missing")
                elif content(path_a) != content(path_b):
                    faults.append(f"{path_a} and {path_b} differ")
            elif name == "summary.json":
                seen += 1
                ra, rb = (results(json.load(open(p))) for p in (path_a, path_b))
                if ra != rb:
                    keys = sorted(k for k in set(ra) | set(rb) if ra.get(k) != rb.get(k))
                    faults.append(f"{path_a} and {path_b} differ in {keys}")
    if seen == 0:
        faults.append(f"{a} holds no outputs to compare")
    for f in faults:
        print("FAIL:", f)
    print(f"{seen} outputs compared, {len(faults)} differ")
    return 1 if faults else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
