# Grains in a replay of an OpenFOAM case (flow.replay.file = the case folder):
# a synthetic structured channel mesh with ASCII U and C in two time
# directories, lengths in metres (h = 0.5 m, u_tau = 0.02 m/s); the replay runs
# on 1 and 2 ranks with the same jumps, and bad OpenFOAM input exits 2 naming
# the file, leaving the output folder untouched.
source "$(dirname "$0")/common.sh"
FOAM=$WORK/foam
/usr/bin/python3 - "$FOAM" <<'PY'
import math, os, sys
root = sys.argv[1]
nx, ny, nz, h, u_tau = 16, 24, 12, 0.5, 0.02
def field(path, name, rows):
    with open(path, "w") as f:
        f.write("FoamFile\n{\n    version     2.0;\n    format      ascii;\n"
                f"    class       volVectorField;\n    object      {name};\n}}\n\n"
                f"internalField   nonuniform List<vector> \n{len(rows)}\n(\n")
        f.writelines(f"({a:.9g} {b:.9g} {c:.9g})\n" for a, b, c in rows)
        f.write(")\n;\n\nboundaryField\n{\n}\n")
os.makedirs(f"{root}/system")
open(f"{root}/system/controlDict", "w").write("FoamFile\n{\n}\n")
for t, phase in (("100", 0.0), ("101", 0.4), ("102", 0.8)):
    os.makedirs(f"{root}/{t}")
    c, u = [], []
    for k in range(nz):
        for j in range(ny):
            for i in range(nx):
                eta = -1 + 2 * (j + 0.5) / ny
                y = 1 + math.tanh(1.8 * eta) / math.tanh(1.8)
                x, z = (i + 0.5) * 4.0 / nx, (k + 0.5) * 2.0 / nz
                wall = min(y, 2 - y)
                ux = 18 * math.tanh(8 * wall) + 2 * math.sin(math.pi * z + phase) * wall
                c.append((x * h, y * h, z * h))
                u.append((ux * u_tau, 0.0, 0.5 * math.sin(math.pi * x / 2 + phase) * wall * u_tau))
    field(f"{root}/{t}/U", "U", u)
    if t == "100":
        field(f"{root}/{t}/C", "C", c)
PY
QS=$SRC/cases/quickstart.toml
KEYS=(--set flow.mode=replay --set "flow.replay.file=\"$FOAM\"" --set flow.replay.openfoam_u_tau=0.02
      --set flow.replay.openfoam_h=0.5 --set flow.grid.nx=24 --set flow.grid.ny=32 --set flow.grid.nz=16
      --set flow.grid.lx=4.0 --set flow.grid.lz=2.0 --set particles.count=40 --set particles.end_time=60
      --set particles.collisions=false)
"$SALTO" run "$QS" -o "$WORK/one" "${KEYS[@]}" -q
$MPIRUN -np 2 "$SALTO" run "$QS" -o "$WORK/two" "${KEYS[@]}" -q
jumps=$(($(wc -l < "$WORK/one/jumps.csv") - 1))
[ "$jumps" -gt 20 ] || fail "only $jumps jumps in the OpenFOAM replay"
cmp "$WORK/one/jumps.csv" "$WORK/two/jumps.csv" || fail "1 and 2 ranks differ in the OpenFOAM replay"
echo "OpenFOAM replay: $jumps jumps, identical on 1 and 2 ranks"
# Only finite decimal names are times: "inf" and "0x65" (which strtod reads
# as numbers) holding a good U change nothing; the first directory's uniform
# U (an initial condition) is left out and said so.
for odd in inf 0x65 nan; do mkdir "$FOAM/$odd" && cp "$FOAM/101/U" "$FOAM/$odd/U"; done
mkdir "$FOAM/0"
printf 'FoamFile\n{\n    format      ascii;\n    object      U;\n}\n\ninternalField   uniform (0 0 0);\n\nboundaryField\n{\n}\n' > "$FOAM/0/U"
"$SALTO" run "$QS" -o "$WORK/odd" "${KEYS[@]}" -q 2> "$WORK/odd.err"
cmp "$WORK/one/jumps.csv" "$WORK/odd/jumps.csv" || fail "time folders inf/0x65/nan changed the replay"
grep -qF "$FOAM/0/U holds a uniform U (the initial condition): left out" "$WORK/odd.err" ||
  fail "the initial condition's uniform U was left out without a word: $(cat "$WORK/odd.err")"
rm -r "$FOAM/inf" "$FOAM/0x65" "$FOAM/nan"
# Bad input: exit 2, the file named, the output folder as it was (common.sh).
bad() { expect_bad "$1" "$2" "$QS" "${KEYS[@]}" "${@:3}"; }
bad "no u_tau" "openfoam_u_tau" --set flow.replay.openfoam_u_tau=0
bad "another box" "$FOAM/100/C" --set flow.grid.lx=6.0
bad "wrong h" "openfoam_h" --set flow.replay.openfoam_h=1.0
sed -i 's/format      ascii/format      binary/' "$FOAM/101/U"
bad "binary U" "$FOAM/101/U"
sed -i 's/format      binary/format      ascii/' "$FOAM/101/U"
cp "$FOAM/101/U" "$WORK/U_good"
sed -i '0,/^(\([-0-9.e]*\) /s//(nan /' "$FOAM/101/U" # the first vector's x becomes nan
bad "NaN in U" "$FOAM/101/U: entry 0 holds a non-finite value"
mv "$WORK/U_good" "$FOAM/101/U"
head -c 5000 "$FOAM/102/U" > "$WORK/cut" && mv "$WORK/cut" "$FOAM/102/U"
bad "truncated U" "$FOAM/102/U"
mkdir "$FOAM/103" && cp "$FOAM/0/U" "$FOAM/103/U"
bad "a uniform U after the first time" "$FOAM/103/U: a uniform U in a time directory after the first"
rm "$FOAM/103/U"
bad "a time directory without U" "$FOAM/103/U: missing"
rm -r "$FOAM/103"
rm "$FOAM/100/C"
bad "no cell centres" "writeCellCentres"
echo "test_openfoam_replay: every check passed"
