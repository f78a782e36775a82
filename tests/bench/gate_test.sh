#!/usr/bin/env bash
# The performance gate on synthetic benchmark JSON: a benchmark made 2x slower must fail the gate,
# noise of the same size on both sides must not, a small (10 %) slowdown stays under the 25 %
# threshold, and a regression in wall time is read from the real_time field.
set -euo pipefail
src=$1 work=$2
py=/usr/bin/python3
if ! "$py" -c "import scipy" 2>/dev/null || [ ! -f /usr/share/benchmark/compare.py ]; then
  echo "SKIP: needs python3-scipy and libbenchmark-tools"
  exit 0
fi
rm -rf "$work"; mkdir -p "$work"
"$py" - "$work" <<'PY'
import json, random, sys
work = sys.argv[1]
rng = random.Random(12)
def bench(name, base_ns, factor, n=12, noise=0.04):
    out = []
    for i in range(n):
        t = base_ns * factor * (1 + rng.gauss(0, noise))
        out.append({"name": name, "run_name": name, "run_type": "iteration", "repetitions": n,
                    "repetition_index": i, "threads": 1, "iterations": 1000000,
                    "real_time": t, "cpu_time": t, "time_unit": "ns"})
    return out
context = {"date": "x", "host_name": "x", "executable": "x", "num_cpus": 2, "mhz_per_cpu": 1,
           "caches": [], "load_avg": [], "library_build_type": "release"}
def write(path, benches):
    with open(path, "w") as f:
        json.dump({"context": context, "benchmarks": benches}, f)
names = ["BM_Step_csmc", "BM_Step_osmc_equivalent", "BM_Dare_sda"]
write(f"{work}/base.json", sum((bench(n, 20.0, 1.0) for n in names), []))
write(f"{work}/noise.json", sum((bench(n, 20.0, 1.0) for n in names), []))
write(f"{work}/slow.json", bench(names[0], 20.0, 2.0) + sum((bench(n, 20.0, 1.0) for n in names[1:]), []))
write(f"{work}/slight.json", sum((bench(n, 20.0, 1.10) for n in names), []))
PY
gate() { set +e; "$py" "$src/bench/gate.py" "$@" > "$work/out.txt" 2>&1; rc=$?; set -e; }
gate "$work/base.json" "$work/slow.json" --report "$work/slow_verdict.json"
[ "$rc" -eq 1 ] || { cat "$work/out.txt"; echo "a 2x slowdown passed the gate"; exit 1; }
grep -q "BM_Step_csmc .*REGRESSION" "$work/out.txt" || { cat "$work/out.txt"; exit 1; }
[ "$(grep -c REGRESSION "$work/out.txt")" -eq 1 ] || { cat "$work/out.txt"; echo "only BM_Step_csmc regressed"; exit 1; }
gate "$work/base.json" "$work/noise.json"
[ "$rc" -eq 0 ] || { cat "$work/out.txt"; echo "noise failed the gate"; exit 1; }
gate "$work/base.json" "$work/slight.json"
[ "$rc" -eq 0 ] || { cat "$work/out.txt"; echo "a 10% slowdown failed a 25% gate"; exit 1; }
gate "$work/base.json" "$work/slight.json" --threshold 0.05
[ "$rc" -eq 1 ] || { cat "$work/out.txt"; echo "a 10% slowdown passed a 5% gate"; exit 1; }
gate "$work/base.json" "$work/missing.json"
[ "$rc" -eq 2 ] || { echo "missing input: exit $rc, expected 2"; exit 1; }
echo "gate: 2x slowdown fails, noise passes"
