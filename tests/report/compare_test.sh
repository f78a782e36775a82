#!/usr/bin/env bash
# The robustness gate: identical sweeps pass; a candidate whose OSMC has a deliberately weaker
# LQR weight (Q = 6 I instead of 60 I) fails on OSMC's tracking metrics and only on those; a policy
# restricting the metrics passes it; unusable input exits 2.
set -euo pipefail
bin=$1 src=$2 work=$3
rm -rf "$work"; mkdir -p "$work"
scenario="$src/scenarios/mass_sweep.yaml"
"$bin" sweep "$scenario" --runs 60 --out "$work/base" 2>/dev/null
"$bin" sweep "$scenario" --runs 60 --out "$work/worse" --set 'controllers.1.Q=[6,6,6,6]' 2>/dev/null
run() { set +e; "$bin" compare "$@" > "$work/out.txt" 2>&1; rc=$?; set -e; }

run "$work/base" "$work/base"
[ "$rc" -eq 0 ] || { cat "$work/out.txt"; echo "identical sweeps: exit $rc"; exit 1; }
! grep -q REGRESSION "$work/out.txt"

run "$work/base" "$work/worse"
[ "$rc" -eq 1 ] || { cat "$work/out.txt"; echo "worse gain: exit $rc, expected 1"; exit 1; }
grep -q "osmc .* rmse_q1 .*REGRESSION" "$work/out.txt" || { cat "$work/out.txt"; exit 1; }
grep -q "osmc .* ss_max_err_q1 .*REGRESSION" "$work/out.txt" || { cat "$work/out.txt"; exit 1; }
if grep "REGRESSION" "$work/out.txt" | grep -qv " osmc "; then
  cat "$work/out.txt"; echo "a controller other than osmc was flagged"; exit 1
fi
grep -q "osmc .* failure_rate .* ok" "$work/out.txt" || { cat "$work/out.txt"; exit 1; }
grep -q "warning: scenario mass_sweep: the two sweeps ran different scenario files" "$work/out.txt"

printf 'metrics: [tv_tau1, tv_tau2]\ntolerance: 0.05\n' > "$work/policy.yaml"
run "$work/base" "$work/worse" --policy "$work/policy.yaml"
[ "$rc" -eq 0 ] || { cat "$work/out.txt"; echo "policy on tv only: exit $rc"; exit 1; }
printf 'tolerances: {rmse_q1: 0.5, bogus: 1}\n' > "$work/bad_policy.yaml"
run "$work/base" "$work/worse" --policy "$work/bad_policy.yaml"
[ "$rc" -eq 2 ] || { cat "$work/out.txt"; echo "bad policy: exit $rc"; exit 1; }

run "$work/base" "$work/missing"
[ "$rc" -eq 2 ] || { echo "missing candidate: exit $rc"; exit 1; }
mkdir -p "$work/empty"
run "$work/base" "$work/empty"
[ "$rc" -eq 2 ] || { echo "not a sweep: exit $rc"; exit 1; }
grep -q "is not a sweep output .* and holds none" "$work/out.txt"
echo "compare: identical pass, worse OSMC gain fails on OSMC only"
