#!/usr/bin/env bash
# A sweep interrupted by SIGINT (exit 130) or SIGTERM (143) and resumed, and a sweep run as three
# shards and merged, end with the same runs.csv and summary.json as one uninterrupted run.
set -euo pipefail
bin=$1 src=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
scenario="$src/scenarios/mass_sweep.yaml"
runs=${SMCBENCH_RESUME_RUNS:-300}  # fewer in the slower sanitizer builds
"$bin" sweep "$scenario" --runs "$runs" --out "$work/full" 2>/dev/null

for sig in INT TERM; do
  "$bin" sweep "$scenario" --runs "$runs" --out "$work/$sig" --threads 2 2>/dev/null &
  pid=$!
  # Interrupt once some runs are done (the checkpoint appears after the first interval at the
  # latest; here we wait a fixed short time and accept a run that finished first).
  sleep 0.4
  kill -"$sig" "$pid" 2>/dev/null || true
  set +e
  wait "$pid"
  rc=$?
  set -e
  if [ "$rc" -ne 0 ]; then
    want=$([ "$sig" = INT ] && echo 130 || echo 143)
    [ "$rc" -eq "$want" ] || { echo "SIG$sig: exit $rc, expected $want"; exit 1; }
    [ -f "$work/$sig/checkpoint.json" ] || { echo "SIG$sig: no checkpoint"; exit 1; }
    [ ! -f "$work/$sig/runs.csv" ] || { echo "SIG$sig: runs.csv written by an interrupted sweep"; exit 1; }
    "$bin" sweep "$scenario" --runs "$runs" --out "$work/$sig" --resume 2>/dev/null
  fi
  cmp "$work/full/runs.csv" "$work/$sig/runs.csv"
  cmp "$work/full/summary.json" "$work/$sig/summary.json"
  [ ! -f "$work/$sig/checkpoint.json" ] || { echo "checkpoint left behind"; exit 1; }
done

# A checkpoint from another scenario is refused with exit 2.
"$bin" sweep "$scenario" --runs "$runs" --out "$work/other" --shard 0/2 2>/dev/null
set +e
"$bin" sweep "$scenario" --runs "$((runs - 1))" --out "$work/other" --resume 2>/dev/null
rc=$?
set -e
[ "$rc" -eq 2 ] || { echo "resume with another scenario: exit $rc, expected 2"; exit 1; }

for i in 0 1 2; do "$bin" sweep "$scenario" --runs "$runs" --out "$work/shard$i" --shard "$i/3" 2>/dev/null; done
"$bin" merge "$work/shard0" "$work/shard1" "$work/shard2" --out "$work/merged" 2>/dev/null
cmp "$work/full/runs.csv" "$work/merged/runs.csv"
cmp "$work/full/summary.json" "$work/merged/summary.json"
set +e
"$bin" merge "$work/shard0" "$work/shard2" --out "$work/incomplete" 2>/dev/null
rc=$?
set -e
[ "$rc" -eq 2 ] || { echo "merge of missing shards: exit $rc, expected 2"; exit 1; }
[ ! -e "$work/incomplete" ] || { echo "incomplete merge wrote output"; exit 1; }
echo "resume, shard and merge: identical"
