# `salto sweep` expands the [sweep] table into runs and gathers results.csv;
# a bad sweep value is rejected before anything runs.
source "$(dirname "$0")/common.sh"
"$SALTO" sweep "$SRC/cases/saltation_validation.toml" -o "$WORK/sw" -j 2 \
  --set particles.end_time=300 2> "$WORK/sweep.log" || fail "sweep failed: $(cat "$WORK/sweep.log")"
head -1 "$WORK/sw/results.csv" | grep -q '^particles.tau_ratio,folder,H_mean,H_std,L_mean,L_std,up_mean,up_std,jumps,collisions_per_particle,gamma_x_local,gamma_x_inter,gamma_z_local,gamma_z_inter,particle_ns_per_particle_step' ||
  fail "results.csv header: $(head -1 "$WORK/sw/results.csv")"
rows=$(($(wc -l < "$WORK/sw/results.csv") - 1))
[ $rows -eq 5 ] || fail "$rows rows, expected 5"
# H must grow with the stress, as in the experiments.
/usr/bin/python3 - "$WORK/sw/results.csv" <<'PY' || fail "H_mean does not grow with tau*/tau*c"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
h = [float(r["H_mean"]) for r in sorted(rows, key=lambda r: float(r["particles.tau_ratio"]))]
print("H_mean:", h)
sys.exit(0 if h[-1] > h[0] else 1)
PY
# A swept list (the force set) is one quoted CSV field, read back whole.
printf '[flow]\nmode = "loglaw"\n[particles]\ncount = 2\nend_time = 50.0\n[sweep]\n"particles.forces" = [["weight", "drag"], ["weight", "drag", "lift"]]\n' > "$WORK/lists.toml"
"$SALTO" sweep "$WORK/lists.toml" -o "$WORK/lists" 2> "$WORK/lists.log" || fail "list sweep failed: $(cat "$WORK/lists.log")"
/usr/bin/python3 - "$WORK/lists/results.csv" <<'PY' || fail "a swept list breaks results.csv: $(cat "$WORK/lists/results.csv")"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert [r["particles.forces"] for r in rows] == ['["weight","drag"]', '["weight","drag","lift"]'], rows
assert all(r["folder"].startswith("run_") and r["exit_code"] == "0" for r in rows), rows
PY
# Beyond one machine: --list names the members, --member I runs one (a job
# array's task), --gather writes the results.csv the sweep run here wrote
# (all but the timing column, which no two runs share).
"$SALTO" sweep "$WORK/lists.toml" --list > "$WORK/members.txt"
[ "$(wc -l < "$WORK/members.txt")" -eq 2 ] || fail "--list: $(cat "$WORK/members.txt")"
grep -qP "^1\trun_001\t'particles.forces=\[\"weight\",\"drag\",\"lift\"\]'$" "$WORK/members.txt" ||
  fail "--list does not name member 1's keys: $(cat "$WORK/members.txt")"
for i in 1 0; do
  "$SALTO" sweep "$WORK/lists.toml" -o "$WORK/spread" --member $i -q 2> /dev/null || fail "--member $i"
done
"$SALTO" sweep "$WORK/lists.toml" -o "$WORK/spread" --gather 2> /dev/null || fail "--gather"
untimed() { /usr/bin/python3 -c "
import csv, sys
for r in csv.DictReader(open(sys.argv[1])):
    r.pop('particle_ns_per_particle_step'); print(sorted(r.items()))" "$1"; }
[ "$(untimed "$WORK/lists/results.csv")" = "$(untimed "$WORK/spread/results.csv")" ] ||
  fail "--gather differs from the sweep run here: $(cat "$WORK/spread/results.csv")"
rm "$WORK/spread/run_001/exit_code"
set +e; "$SALTO" sweep "$WORK/lists.toml" -o "$WORK/spread" --gather 2> "$WORK/gather.log"; rc=$?; set -e
[ $rc -eq 1 ] || fail "--gather with a member not ended exited $rc"
grep -q ',-1$' "$WORK/spread/results.csv" || fail "a member not ended is not -1: $(cat "$WORK/spread/results.csv")"
set +e; "$SALTO" sweep "$WORK/lists.toml" -o "$WORK/spread" --member 2 2> "$WORK/member.log"; rc=$?; set -e
[ $rc -eq 2 ] && grep -q "the sweep has 2 members" "$WORK/member.log" || fail "--member 2 of 2: $rc"
printf '[flow]\nmode = "loglaw"\n[particles]\ncount = 1\n[sweep]\n"particles.tau_ratio" = [1.5, -3.0]\n' > "$WORK/bad.toml"
set +e; "$SALTO" sweep "$WORK/bad.toml" -o "$WORK/bad" 2> "$WORK/bad.log"; rc=$?; set -e
[ $rc -eq 2 ] || fail "bad sweep value exited $rc"
grep -q "particles.tau_ratio" "$WORK/bad.log" || fail "message does not name the key: $(cat "$WORK/bad.log")"
[ ! -e "$WORK/bad" ] || fail "a rejected sweep wrote its folder"
echo "test_sweep: every check passed"
