#!/usr/bin/env bash
# `smcbench margins` and `smcbench falsify` at the command line (SPEC §12):
#  - bad input: exit 2, one line on stderr naming the culprit, nothing written;
#  - every point falsify.json reports replays with its own `smcbench simulate … --set …` line to
#    the same robustness (1e-9);
#  - both outputs are byte-identical for 1 and 2 threads.
set -euo pipefail
bin=$1 src=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
data="$src/tests/data/analysis"
inertia="$src/scenarios/inertia_sweep.yaml"
failures=0

expect_bad() {  # REGEX ARGS…
  local regex=$1 rc
  shift
  set +e
  "$bin" "$@" >/dev/null 2>"$work/err"
  rc=$?
  set -e
  if [ "$rc" -ne 2 ] || [ "$(grep -c . "$work/err")" -ne 1 ] || ! grep -qE -- "$regex" "$work/err"; then
    echo "FAIL (exit $rc): smcbench $*"; cat "$work/err"; failures=$((failures + 1))
  fi
  if [ -e "$work/never" ]; then
    echo "FAIL (wrote $work/never): smcbench $*"; failures=$((failures + 1)); rm -rf "$work/never"
  fi
}

for cmd in margins falsify; do
  expect_bad "sweep.parameters: the analysis needs" $cmd "$data/no_parameters.yaml" --out "$work/never" --no-figures
  expect_bad "plant.J1 has no range" $cmd "$data/grid_one_value.yaml" --out "$work/never" --no-figures
  expect_bad "--controllers: no controller 'cmsc'" $cmd "$inertia" --controllers cmsc --out "$work/never" --no-figures
  expect_bad "--threads 0" $cmd "$inertia" --threads 0 --out "$work/never" --no-figures
done
expect_bad "requirements: \[\] leaves nothing to falsify" falsify "$data/no_requirements.yaml" --out "$work/never" --no-figures
expect_bad "--budget 0" falsify "$inertia" --budget 0 --out "$work/never" --no-figures
expect_bad "--repeats 0" falsify "$inertia" --repeats 0 --out "$work/never" --no-figures
expect_bad "--parameters: 'plant.J3' is not a swept coordinate" margins "$inertia" --parameters plant.J3 --out "$work/never" --no-figures
expect_bad "--tol 0" margins "$inertia" --tol 0 --out "$work/never" --no-figures

# falsify: small, on 1 and 2 threads; then every reported point replayed.
"$bin" falsify "$inertia" --budget 30 --repeats 2 --seed 3 --set sweep.seed=11 --threads 1 \
  --out "$work/f1" --no-figures 2>/dev/null
"$bin" falsify "$inertia" --budget 30 --repeats 2 --seed 3 --set sweep.seed=11 --threads 2 \
  --out "$work/f2" --no-figures 2>/dev/null
cmp "$work/f1/falsify.json" "$work/f2/falsify.json" || { echo "FAIL: falsify.json differs between 1 and 2 threads"; failures=$((failures + 1)); }
python3 - "$work/f1/falsify.json" >"$work/replays.txt" <<'PY'
import json, sys
f = json.load(open(sys.argv[1]))
for name, e in f["controllers"].items():
    for rep in e["runs"] + e["random"]["runs"]:
        print(name, repr(rep["robustness"]), rep["replay"])
PY
n=0
while read -r name rho replay; do
  n=$((n + 1))
  # The replay line is "smcbench simulate SCENARIO --set '…' …": run it with this binary.
  eval "\"$bin\" ${replay#smcbench } --out \"$work/replay_$n\" --no-figures" 2>/dev/null
  python3 - "$work/replay_$n/metrics.json" "$name" "$rho" <<'PY' || failures=$((failures + 1))
import json, sys
m = json.load(open(sys.argv[1]))
got, want = m["controllers"][sys.argv[2]]["robustness"], float(sys.argv[3])
if got is None or abs(got - want) > 1e-9:
    sys.exit(f"FAIL: replay of {sys.argv[2]} gave robustness {got}, falsify.json says {want}")
PY
done <"$work/replays.txt"
[ "$n" -ge 8 ] || { echo "FAIL: only $n replays"; failures=$((failures + 1)); }

# margins: one coordinate, coarse tolerance, 1 and 2 threads.
"$bin" margins "$inertia" --parameters plant.J1 --tol 1e-3 --controllers csmc --threads 1 \
  --out "$work/m1" --no-figures 2>/dev/null
"$bin" margins "$inertia" --parameters plant.J1 --tol 1e-3 --controllers csmc --threads 2 \
  --out "$work/m2" --no-figures 2>/dev/null
cmp "$work/m1/margins.json" "$work/m2/margins.json" || { echo "FAIL: margins.json differs between 1 and 2 threads"; failures=$((failures + 1)); }
python3 - "$work/m1/margins.json" <<'PY' || failures=$((failures + 1))
import json, sys
m = json.load(open(sys.argv[1]))
assert m["format"] == "smcbench-margins-1" and m["scenario"]["name"] == "inertia_sweep", m.keys()
e = m["controllers"]["csmc"]["plant.J1"]
assert set(["nominal", "range", "lower", "upper"]) <= set(e), e
assert e["lower"]["simulated"] is not None and e["lower"]["predicted"] is not None, e
assert e["lower"]["linearised"] is not None and e["nominal_linearised_status"] == "ok", e
PY

echo "$n replays checked, $failures failures"
[ "$failures" -eq 0 ]
