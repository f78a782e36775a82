#!/usr/bin/env bash
# `smcbench report`: two sweeps (a grid, for the heat map, and one with diverged runs) rendered to
# index.html, report.md and verdict.txt, appended twice to a history database; bad input exits 2
# and writes nothing; then the page is opened in headless Chromium, which must load every figure
# without a console error (skipped, with a message, where Chromium is not installed).
set -euo pipefail
bin=$1 src=$2 work=$3
if ! /usr/bin/python3 -c "import matplotlib, numpy" 2>/dev/null; then
  echo "SKIP: needs python3-matplotlib and python3-numpy"; exit 0
fi
rm -rf "$work"; mkdir -p "$work"
"$bin" sweep "$src/scenarios/grid_mass_disturbance.yaml" --out "$work/sweeps/grid" \
  --set 'sweep.parameters.plant.m2={dist: grid, values: [0.9, 1.5]}' 2>/dev/null
"$bin" sweep "$src/scenarios/inertia_sweep.yaml" --runs 12 --out "$work/sweeps/inertia" 2>/dev/null
# A small Google Benchmark JSON, as bench/run writes it, for the benchmark section.
cat > "$work/bench.json" <<'JSON'
{"context": {}, "benchmarks": [
 {"name": "BM_Step_csmc_median", "run_name": "BM_Step_csmc", "run_type": "aggregate",
  "aggregate_name": "median", "real_time": 18.5, "cpu_time": 18.4, "time_unit": "ns"},
 {"name": "BM_Dare_sda_median", "run_name": "BM_Dare_sda", "run_type": "aggregate",
  "aggregate_name": "median", "real_time": 5800, "cpu_time": 5790, "time_unit": "ns"}]}
JSON
for night in 1 2; do
  "$bin" report "$work/sweeps" --out "$work/report" --history "$work/history.sqlite" \
    --benchmarks "$work/bench.json" 2>/dev/null
done
grep -q "## Benchmarks" "$work/report/report.md"
grep -q "benchmark_trends.png" "$work/report/report.md"
for f in index.html report.md verdict.txt; do
  [ -s "$work/report/$f" ] || { echo "missing $f"; exit 1; }
done
grep -q "Failure rate" "$work/report/report.md"
grep -q "had lower" "$work/report/report.md"
grep -q "Heat map over the grid" "$work/report/report.md"
grep -q "simulate .* --run [0-9]* " "$work/report/report.md"   # a replay line
grep -q "Trends over the last 2 history entries" "$work/report/report.md"
grep -q "most robust" "$work/report/verdict.txt"
# Every image the page names exists.
grep -o 'src="[^"]*"' "$work/report/index.html" | cut -d'"' -f2 | while read -r img; do
  [ -s "$work/report/$img" ] || { echo "missing image $img"; exit 1; }
done
# A replay line reproduces its run's divergence (same time as in the sweep).
replay=$(/usr/bin/python3 -c "
import json, sys
m = json.load(open('$work/report/data/inertia_sweep/report.json'))
for c, v in m['controllers'].items():
    if v['diverged_replays']:
        print(c, v['diverged_replays'][0]['run'], v['diverged_replays'][0]['replay']); break")
if [ -n "$replay" ]; then
  read -r controller run command <<< "$replay"
  (cd "$work" && eval "$command --no-figures" 2>/dev/null)
  /usr/bin/python3 - "$work" "$controller" "$run" <<'PY'
import json, sys
work, controller, run = sys.argv[1], sys.argv[2], int(sys.argv[3])
summary = json.load(open(f"{work}/report/data/inertia_sweep/summary.json"))
expected = [d for d in summary["controllers"][controller]["diverged_runs"] if d["run"] == run][0]
got = json.load(open(f"{work}/replay_{run}/metrics.json"))["controllers"][controller]
assert got["status"] == "diverged", got["status"]
assert got["diverged_at"] == expected["diverged_at"], (got["diverged_at"], expected["diverged_at"])
PY
fi
# Bad input: not a run directory → exit 2, nothing written.
set +e
"$bin" report "$work/does_not_exist" --out "$work/bad_report" 2>/dev/null; rc=$?
set -e
[ "$rc" -eq 2 ] || { echo "report of a missing dir: exit $rc"; exit 1; }
[ ! -e "$work/bad_report" ] || { echo "bad report wrote output"; exit 1; }
mkdir -p "$work/empty"
set +e
"$bin" report "$work/empty" --out "$work/bad_report" 2>/dev/null; rc=$?
set -e
[ "$rc" -eq 2 ] || { echo "report of a non-run dir: exit $rc"; exit 1; }

chrome=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$chrome" ]; then
  echo "SKIP: report rendered and checked; the browser check needs Chromium (apt-get install chromium)"
  exit 0
fi
flags=(--headless --no-sandbox --disable-gpu --disable-quic --no-first-run
       --disable-background-networking --disable-component-update --disable-sync
       --user-data-dir="$work/chrome-profile" --virtual-time-budget=5000)
"$chrome" "${flags[@]}" --enable-logging=stderr --v=0 --dump-dom "file://$work/report/index.html" \
  > "$work/dom.html" 2> "$work/console.log" || true
grep -q "<title>smcbench report: all figures loaded</title>" "$work/dom.html" || {
  grep -o "<title>[^<]*</title>" "$work/dom.html"; echo "the browser did not load every figure"; exit 1; }
if grep -E "CONSOLE.*(Error|Uncaught)|Failed to load resource" "$work/console.log"; then
  echo "console errors in the report page"; exit 1
fi
"$chrome" "${flags[@]}" --window-size=1280,2000 --screenshot="$work/screenshot.png" \
  "file://$work/report/index.html" 2>/dev/null || true
[ -s "$work/screenshot.png" ] || { echo "no screenshot"; exit 1; }
echo "report: rendered, history appended, opened in Chromium (screenshot $work/screenshot.png)"
