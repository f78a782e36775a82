#!/usr/bin/env python3
"""Performance regression gate over Google Benchmark's compare.py.

    gate.py BASELINE.json CANDIDATE.json [--threshold 0.25] [--alpha 0.05] [--report OUT.json]

Both inputs hold repetitions of the same benchmarks (--benchmark_repetitions >= 9). compare.py
(Debian's libbenchmark-tools, /usr/share/benchmark/compare.py) computes the two-sided
Mann-Whitney U test per benchmark; its own exit code does not gate anything, so this script parses
its JSON: a benchmark regresses when its median time is slower by more than THRESHOLD *and* the
U test gives p < ALPHA. CPU time is compared, or wall time for benchmarks measured with
UseRealTime (their names end in /real_time). Exit 1 on a regression, 0 otherwise, 2 on bad input.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

COMPARE = os.environ.get("SMCBENCH_COMPARE_PY", "/usr/share/benchmark/compare.py")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("baseline")
    parser.add_argument("candidate")
    parser.add_argument("--threshold", type=float, default=0.25)
    parser.add_argument("--alpha", type=float, default=0.05)
    parser.add_argument("--report", help="write the verdicts as JSON here")
    args = parser.parse_args()
    if not os.path.exists(COMPARE):
        print(f"gate: {COMPARE} not found (apt-get install libbenchmark-tools)", file=sys.stderr)
        return 2
    for path in (args.baseline, args.candidate):
        if not os.path.exists(path):
            print(f"gate: {path} does not exist", file=sys.stderr)
            return 2
    with tempfile.TemporaryDirectory() as tmp:
        dump = os.path.join(tmp, "comparison.json")
        run = subprocess.run([sys.executable, COMPARE, "--no-color", "-d", dump, "benchmarks",
                              args.baseline, args.candidate], capture_output=True, text=True)
        if run.returncode != 0 or not os.path.exists(dump):
            print("gate: compare.py failed:\n" + run.stdout + run.stderr, file=sys.stderr)
            return 2
        with open(dump, encoding="utf-8") as f:
            comparison = json.load(f)

    verdicts, regressions = [], 0
    for entry in comparison:
        if entry.get("run_type") != "iteration" or not entry.get("utest"):
            continue
        wall = entry["name"].endswith("/real_time")
        key = "real_time" if wall else "cpu_time"
        base = [m[key] for m in entry["measurements"]]
        cand = [m[key + "_other"] for m in entry["measurements"]]
        ratio = statistics.median(cand) / statistics.median(base)
        p = entry["utest"]["time_pvalue" if wall else "cpu_pvalue"]
        enough = entry["utest"].get("have_optimal_repetitions", False)
        regressed = ratio > 1.0 + args.threshold and p < args.alpha
        regressions += regressed
        verdicts.append({"name": entry["name"], "time": "wall" if wall else "cpu",
                         "baseline_median": statistics.median(base),
                         "candidate_median": statistics.median(cand), "ratio": ratio,
                         "utest_p": p, "enough_repetitions": enough, "regression": regressed})
    if not verdicts:
        print("gate: no benchmark with repetitions in both files (use --benchmark_repetitions=9)",
              file=sys.stderr)
        return 2
    width = max(len(v["name"]) for v in verdicts)
    print(f"{'benchmark':<{width}}  {'base':>12}  {'cand':>12}  {'ratio':>7}  {'p':>8}  verdict")
    for v in verdicts:
        verdict = "REGRESSION" if v["regression"] else "ok"
        if not v["enough_repetitions"]:
            verdict += " (too few repetitions for the U test)"
        print(f"{v['name']:<{width}}  {v['baseline_median']:>12.4g}  {v['candidate_median']:>12.4g}"
              f"  {v['ratio']:>7.3f}  {v['utest_p']:>8.2g}  {verdict}")
    print(f"gate: {regressions} regression(s) at threshold {args.threshold:.0%}, alpha {args.alpha}")
    if args.report:
        with open(args.report + ".tmp", "w", encoding="utf-8") as f:
            json.dump({"threshold": args.threshold, "alpha": args.alpha, "benchmarks": verdicts}, f,
                      indent=2)
        os.replace(args.report + ".tmp", args.report)
    return 1 if regressions else 0


if __name__ == "__main__":
    try:
        import scipy  # noqa: F401  (compare.py's U test)
    except ImportError:
        print("gate: needs SciPy (apt-get install python3-scipy; run with /usr/bin/python3)",
              file=sys.stderr)
        sys.exit(2)
    sys.exit(main())
