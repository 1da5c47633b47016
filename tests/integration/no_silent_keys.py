"""No silent no-ops: every key of the schema (salto keys --tsv), set to another
value than its default, in every flow mode (live LES, replay, log law, still
water), must be refused (exit 2, naming the key or its table), warned about
as having no effect (and then change no result), or change the results. A key
that does none of these is a silent no-op, and fails the test; so does a key
warned about whose results changed.

The runs are tiny (a 16 x 24 x 16 channel, a dozen grains with every force and
collisions); what a run's results are is same_results.py's: its outputs byte
for byte, summary.json without timings, and which files it wrote.

Usage: no_silent_keys.py SALTO SOURCE_DIR WORK_DIR"""
import json
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

sys.path.insert(0, os.path.dirname(__file__))
from same_results import COMPARED, content, results  # noqa: E402

# Keys that schedule or report, and so change no result by design (the same
# list as may_change_on_restart in src/app/run_checkpoint.cpp, less the end
# times and step counts, which do change results).
SCHEDULE_ONLY = {"case.name", "run.progress_interval_s", "run.checkpoint_interval",
                 "run.checkpoint_wall_interval"}

GRAINS = ["particles.count=12", "particles.release_time=0.0", "particles.tau_ratio=2.0",
          "particles.rp=73.0", "particles.dt=0.01", "particles.collisions=true",
          "particles.seed_height=2.0", "particles.trace_count=2", "particles.audit_interval=2",
          "particles.stats.sample_interval=0.02",
          'particles.forces=["weight","drag","lift","basset","magnus","added_mass",'
          '"fluid_acceleration"]']
# Every mode's scene is tiny as a live LES too, so that a run switched to one stays short.
SMALL = ["flow.grid.nx=16", "flow.grid.ny=24", "flow.grid.nz=16", "flow.stats.start_time=0.0",
         "flow.time.fixed_dt=0.002", "run.end_time=0.3"]
# Values that bind in runs this short (a larger cap, a later rest, a longer lag
# than the run reaches would change nothing while the key works), and what a
# key needs beside it to act (both the base and the changed run get it).
BINDING = {"run.steps": "3", "particles.stats.max_lag": "5", "particles.stats.discard_jumps": "0",
           "particles.rest_speed": "5.0", "particles.rest_time": "0.5"}
CONTEXT = {"particles.rest_time": ["particles.rest_speed=5.0"]}


def keys(salto):
    out = subprocess.run([salto, "keys", "--tsv"], check=True, capture_output=True, text=True)
    rows = []
    for line in out.stdout.splitlines():
        key, kind, default, lo, hi, choices = line.split("\t")
        rows.append((key, kind, default, float(lo), float(hi), choices.split(",") if choices else []))
    return rows


def other_value(key, kind, default, lo, hi, choices):
    """A valid value other than the default, as --set text."""
    if kind == "boolean":
        return "false" if default == "true" else "true"
    if kind == "integer":
        d = int(default)
        return str(d + 1 if d + 1 <= hi else d - 1)
    if kind == "float":
        d = float(default)
        for v in (d * 0.5, d * 1.5, 0.5, lo + 0.5, (lo + hi) / 2):
            if lo <= v <= hi and v != d:
                return repr(v)
        return repr(lo)
    if kind == "string_list":
        return '["weight","drag"]'
    if choices:
        return '"%s"' % next(c for c in choices if '"%s"' % c != default)
    return {"case.name": '"renamed"', "flow.pressure.petsc_options": '"-ksp_type cg"'}.get(
        key, '"/nonexistent/file.h5"')


def run(salto, case, folder, sets):
    args = [salto, "run", case, "-o", folder, "-q"]
    for s in sets:
        args += ["--set", s]
    p = subprocess.run(args, capture_output=True, text=True)
    return p.returncode, p.stderr


def warned_keys(stderr):
    """The keys salto's "no effect" warnings name."""
    named = set()
    for line in stderr.splitlines():
        if line.startswith("salto: warning: no effect") and ": " in line[16:]:
            listed = line.rsplit(": ", 1)[1].removesuffix(" (left out of the run)")
            named.update(k.strip() for k in listed.split(", "))
    return named


def outcome(folder):
    """What a run produced: its files' names and contents, its summary's results."""
    files = {}
    for root, _, names in os.walk(folder):
        for name in names:
            path = os.path.join(root, name)
            rel = os.path.relpath(path, folder)
            if name in COMPARED:
                files[rel] = content(path)
            elif name == "summary.json":
                files[rel] = results(json.load(open(path)))
            elif not name.endswith(".tmp"):
                files[rel] = None  # its presence
    return files


def judge(salto, base_case, work, mode, sets, base, row):
    """One key in one mode: its verdict, and the fault when it is one."""
    key, kind, default, lo, hi, choices = row
    given = dict(x.split("=", 1) for x in sets)
    value = BINDING.get(key) or other_value(key, kind, given.get(key, default), lo, hi, choices)
    folder = os.path.join(work, mode, key)
    context = CONTEXT.get(key, [])
    reference = base
    if context:
        rc, err = run(salto, base_case, folder + ".base", sets + context)
        assert rc == 0, f"{mode} base run for {key}: {err}"
        reference = outcome(folder + ".base")
    rc, err = run(salto, base_case, folder, sets + context + [f"{key}={value}"])
    if rc == 2:  # refused, with its message: never silent
        return "refused", None
    warned = key in warned_keys(err)
    changed = rc != 0 or outcome(folder) != reference
    if warned and changed:
        return "faulty", f"{mode}: {key} = {value} is warned about but changed the run"
    if warned:
        return "warned", None
    if changed:
        return "changed", None
    if key in SCHEDULE_ONLY:
        return "schedule", None
    return "silent", f"{mode}: {key} = {value} changed nothing, and no warning said so"


def main(salto, src, work):
    base_case = os.path.join(src, "cases", "channel180.toml")
    stored = os.path.join(work, "stored")
    rc, err = run(salto, base_case, stored, SMALL + ["run.end_time=0.024",
                                                     "run.snapshot_interval=2"])
    assert rc == 0, err
    modes = {
        "les": SMALL + GRAINS,
        "replay": SMALL + GRAINS + ['flow.mode="replay"', "particles.end_time=3.0",
                                   f'flow.replay.file="{stored}/snapshots.h5"'],
        "loglaw": SMALL + GRAINS + ['flow.mode="loglaw"', "particles.end_time=3.0",
                            "particles.lx=20.0", "particles.lz=10.0"],
        "quiescent": SMALL + GRAINS + ['flow.mode="quiescent"', "particles.end_time=3.0",
                               "particles.lx=20.0", "particles.lz=10.0"],
    }
    faults, tally = [], {"refused": 0, "warned": 0, "changed": 0, "schedule": 0}
    bases = {}
    for mode, sets in modes.items():
        folder = os.path.join(work, mode, "base")
        rc, err = run(salto, base_case, folder, sets)
        assert rc == 0, f"{mode} base run: {err}"
        bases[mode] = outcome(folder)
    pairs = [(mode, row) for mode in modes for row in keys(salto)]
    with ThreadPoolExecutor(max_workers=2) as pool:  # the machine's two cores
        verdicts = pool.map(lambda p: judge(salto, base_case, work, p[0], modes[p[0]],
                                            bases[p[0]], p[1]), pairs)
        for verdict, fault in verdicts:
            tally[verdict] = tally.get(verdict, 0) + 1
            if fault:
                faults.append(fault)
    for f in faults:
        print("FAIL:", f)
    print(f"{sum(tally.values())} key-mode pairs: {tally}; {len(faults)} faults")
    return 1 if faults else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:4]))
