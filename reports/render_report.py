#!/usr/bin/env python3
"""Renders the nightly robustness report from REPORT_DIR/data/ (written by `smcbench report`).

Writes REPORT_DIR/index.html (figures beside it in figures/, no network needed), the same content
as REPORT_DIR/report.md for CI logs, and REPORT_DIR/verdict.txt (one sentence per scenario).

The page opens with one table (scenario × controller → failure rate by cause, and its movement
since the previous history entry) and the verdict sentences; each scenario's section then says
which requirement fails, for whom and where, and shows the distributions, the heat map, the
sensitivity of ρ, the paired comparisons, the nominal run, the worst runs and the trends.
"""
import html
import importlib
import json
import os
import re
import sys

try:
    import numpy as np
    import smcbench_style as style  # noqa: F401 - sets the matplotlib backend and style
    import report_figures as figures
    from plot_simulation import PAPER_FIGURES_OVERLAY, read_trajectory  # noqa: F401
    from report_data import (MetricTable, Scenario, load_json, read_runs,  # noqa: F401
                             requirement_margin, spearman)
    import report_text as text
    from report_text import fmt
except ImportError as error:  # pragma: no cover - depends on the machine
    sys.exit(f"render_report.py: {error}; install python3-matplotlib and python3-numpy")

# The distribution figures: the requirements' metrics and ρ first (their bounds drawn), then the
# disturbance effect and chattering (SPEC §6b), then tracking and effort.
DISTURBANCE_AND_CHATTER = ["dev_max_q1", "dev_max_q2", "chatter_rms_tau1", "chatter_rms_tau2"]
TRACKING_AND_EFFORT = ["rmse_q1", "settling_time_q1", "max_abs_tau1", "tv_tau1"]
PAIR_METRICS = ["dev_max_q1", "chatter_rms_tau1", "ss_max_err_q1"]


class Page:
    """Builds the HTML and the Markdown side by side."""

    def __init__(self, root):
        self.root, self.html, self.md = root, [], []

    def heading(self, text, level=2):
        self.html.append(f"<h{level}>{html.escape(text)}</h{level}>")
        self.md.append("#" * level + " " + text + "\n")

    def para(self, text, css=None):
        attr = f' class="{css}"' if css else ""
        self.html.append(f"<p{attr}>{html.escape(text)}</p>")
        self.md.append(text + "\n")

    def code(self, text):
        self.html.append(f"<pre>{html.escape(text)}</pre>")
        self.md.append("```\n" + text + "\n```\n")

    @staticmethod
    def _cell(value):
        """Escaped, with break opportunities after _ and . inside names (osmc_finite_horizon,
        disturbances.0.amplitude.0) so that a narrow window wraps a table instead of scrolling."""
        return re.sub(r"([_.])(?=[A-Za-z0-9])(?<![0-9]\.)", r"\1<wbr>", html.escape(str(value)))

    def table(self, header, rows):
        h = "".join(f"<th>{self._cell(c)}</th>" for c in header)
        body = "".join("<tr>" + "".join(f"<td>{self._cell(c)}</td>" for c in r) + "</tr>"
                       for r in rows)
        self.html.append(f"<table><tr>{h}</tr>{body}</table>")
        self.md.append("| " + " | ".join(map(str, header)) + " |")
        self.md.append("|" + "---|" * len(header))
        for r in rows:
            self.md.append("| " + " | ".join(str(c).replace("|", "\\|") for c in r) + " |")
        self.md.append("")

    def figure_path(self, filename):
        """REPORT/figures/<filename>, its folder made: where a section draws a figure."""
        folder = os.path.join(self.root, "figures")
        os.makedirs(folder, exist_ok=True)
        return os.path.join(folder, filename)

    def images(self, paths, caption=None):
        rel = [os.path.relpath(p, self.root) for p in paths]
        imgs = "".join(f'<img src="{html.escape(r)}" alt="{html.escape(os.path.basename(r))}">'
                       for r in rel)
        self.html.append(f'<div class="figs">{imgs}</div>')
        for r in rel:
            self.md.append(f"![{os.path.basename(r)}]({r})")
        if caption:
            self.html.append(f'<p class="caption">{html.escape(caption)}</p>')
            self.md.append(f"*{caption}*")
        self.md.append("")


def overlay_figures(runs, out_dir, prefix):
    """Fig. 2-9 with every controller overlaid; returns the PNG paths (kept for the sections)."""
    return PAPER_FIGURES_OVERLAY(runs, out_dir, prefix)


def ok_beyond_bounds(sc):
    """Per requirement, the ok runs whose metric lies beyond its bound (must be none: SPEC §9)."""
    out = {}
    for req in sc.requirements:
        n = 0
        for c in sc.controllers:
            t = sc.tables[c]
            if req["metric"] in t:
                margin = requirement_margin(t[req["metric"]][t["ok"]], req)
                n += int(np.sum(margin < 0))
        out[req["metric"]] = n
    return out


def distribution_section(page, sc, metric_table, figs):
    page.heading("Distributions over ok and violated runs", 3)
    bounds = {r["metric"]: r["bound"] for r in sc.requirements}
    first = [(r["metric"], r["bound"]) for r in sc.requirements]
    if any("robustness" in sc.tables[c] for c in sc.controllers):
        first.append(("robustness", 0.0))
    have = set(sc.metric_columns)
    groups = [("dist_requirements", first),
              ("dist_disturbance_chatter",
               [(m, bounds.get(m)) for m in DISTURBANCE_AND_CHATTER if m in have]),
              ("dist_tracking_effort",
               [(m, bounds.get(m)) for m in TRACKING_AND_EFFORT if m in have and m not in bounds])]
    paths = []
    for stem, panels in groups:
        if not panels:
            continue
        path = os.path.join(figs, stem + ".png")
        figures.distribution_figure(panels, sc.tables, sc.controllers, metric_table, path)
        paths.append(path)
    beyond = ok_beyond_bounds(sc)
    counts = ", ".join(f"{m} {n}" for m, n in beyond.items()) or "no requirement declared"
    total = {c: sc.counts(c) for c in sc.controllers}
    page.images(paths, "One row per controller: each ok run is a dot in the controller's colour, "
                       "each violated run a black x, the box spans both (diverged and failed runs "
                       "are left out: their metrics do not cover a whole run). Dashed: the "
                       "requirement's bound (0 for ρ). Log axes where the values span more than "
                       f"two decades. ok runs beyond a requirement bound: {counts}. Runs drawn: "
                       + ", ".join(f"{c} {total[c]['ok']} ok + {total[c]['violated']} violated"
                                   for c in sc.controllers) + ".")


def requirement_section(page, sc):
    page.heading("Failure rate by requirement: which fails, for whom, where", 3)
    reqs = "; ".join(f"{r['metric']} {'≤' if r.get('kind', 'max') == 'max' else '≥'} "
                     f"{fmt(r['bound'])} (scale {fmt(r.get('scale'))})" for r in sc.requirements)
    page.para("Requirements: " + (reqs or "none (divergence only)") + ". A run fails when it is "
              "not designable, diverges, or violates one of them (ρ < 0); a diverged run also "
              "counts against the requirements its recorded samples violate.")
    rows, clean = text.requirement_rows(sc)
    if rows:
        page.table(text.REQUIREMENT_HEADER, rows)
    never = [f"{label}: {', '.join(names)}" for label, names in clean.items() if names]
    if never:
        page.para("Never failed: " + "; ".join(never) + ".")


def sensitivity_section(page, sc):
    if not sc.columns or not any("robustness" in sc.tables[c] for c in sc.controllers):
        return
    page.heading("Sensitivity of ρ to the swept parameters (Spearman rank correlation)", 3)
    header, rows = text.sensitivity_rows(sc)
    page.table(header, rows)
    page.para("Over every run with a ρ (ok, violated and diverged). Negative: a larger value of "
              "the parameter lowers the margin. ◀ marks each controller's strongest parameter.")


def heatmap_section(page, sc, figs):
    grid = sc.meta.get("grid")
    if not grid or not all("robustness" in sc.tables[c] for c in sc.controllers):
        return
    page.heading("Heat map over the grid", 3)
    path = os.path.join(figs, "heatmap_robustness.png")
    # The scenario's `smcbench margins` output, when the report was given one.
    margins = load_json(os.path.join(page.root, "data", "analyses", "margins",
                                     sc.meta.get("scenario", sc.name), "margins.json"))
    figures.heatmap_figure(grid, sc.tables, sc.controllers, path, margins)
    caption = ("Robustness ρ of each grid cell (blue: every requirement met, red: one fails); "
               "V = violated, D = diverged, F = not designable.")
    if margins:
        caption += (" Lines: the boundaries `smcbench margins` finds along each axis with the "
                    "other parameter nominal — dashed, where the spectral radius of the loop "
                    "linearised at its final equilibrium crosses 1; dash-dot, where the run "
                    "predicted by the loop linearised along the nominal run stops being ok; "
                    "dotted, by bisection on the nonlinear loop.")
    page.images([path], caption)


def pair_section(page, sc, metric_table):
    if not sc.summary.get("pairs"):
        return
    page.heading("Paired comparisons (common random numbers)", 3)
    metrics = [m for m in PAIR_METRICS if m in sc.metric_columns]
    page.table(["pair", "requirements met by only a / only b (McNemar p)"] +
               [f"{m} [{metric_table.unit(m)}]" for m in metrics],
               text.pair_rows(sc, metric_table, metrics))
    page.para("Each run applies the same plant, disturbance and noise draws to every controller, "
              "so runs pair up. Metric cells: who had the lower value in what share of the runs "
              "both completed, the median difference b − a with its 95 % bootstrap interval, and "
              "the Wilcoxon signed-rank p.")


def nominal_section(page, sc, figs):
    page.heading("Nominal run", 3)
    nominal = {}
    for c in sc.controllers:
        path = os.path.join(sc.data, "nominal", c + ".csv")
        if os.path.exists(path):
            nominal[c] = read_trajectory(path)
    if not nominal:
        page.para("No nominal trajectory was written.")
        return
    path = os.path.join(figs, "nominal.png")
    figures.trajectory_figure(nominal, path, sc.requirements, sc.steady_state_from())
    page.images([path], "The scenario without the sweep's perturbations: tracking errors on log "
                        "axes (dashed: the steady-state requirement over its window), and the "
                        "applied torques with the first second apart.")


def worst_section(page, sc, figs):
    by = "robustness ρ" if sc.requirements else "ss_max_err_q1"
    page.heading(f"Worst run per controller (lowest {by} among runs that ran to the end), against "
                 f"its twin", 3)
    worst, replays = [], []
    for c in sc.controllers:
        info = sc.meta.get("controllers", {}).get(c, {}).get("worst")
        if not info:
            page.para(f"{c}: no run ran to the end.")
            continue
        t = sc.tables[c]
        k = np.flatnonzero(t["run"] == info["run"])
        violated = ";".join(t["violated"][k[0]]) if len(k) else ""
        title = f"{c} run {info['run']} ({info.get('status', 'ok')}, {info['metric']} = " \
                f"{fmt(info['value'])})"
        page.para(title + (f", violates {violated}" if violated else "") + ".")
        replays.append(f"# {c}, run {info['run']}\n{info['replay']}")
        path_csv = os.path.join(sc.data, "worst", c + ".csv")
        if os.path.exists(path_csv):
            twin_csv = path_csv[:-4] + ".twin.csv"
            twin = read_trajectory(twin_csv) if os.path.exists(twin_csv) else None
            worst.append((c, read_trajectory(path_csv), twin, title))
    if worst:
        path = os.path.join(figs, "worst.png")
        figures.worst_figure(worst, path, sc.requirements, sc.steady_state_from())
        page.images([path], "Solid: the worst run; dashed grey: its twin (the same controller on "
                            "the model plant without disturbance or noise), so the gap is what "
                            "the perturbations cause.")
    if replays:
        page.para("Replay (--run reuses that run's random draws):")
        page.code("\n".join(replays))


def diverged_section(page, sc):
    page.heading("Diverged and not designable runs", 3)
    listed = False
    for c in sc.controllers:
        runs = sc.summary["controllers"][c].get("diverged_runs", [])
        if not runs:
            continue
        listed = True
        times = [d["diverged_at"] for d in runs if d.get("diverged_at") is not None]
        when = (f", diverged between t = {fmt(min(times))} s and {fmt(max(times))} s"
                if times else "")
        page.para(f"{c}: {len(runs)} runs{when}; where they lie: the failure table above.")
        replays = sc.meta.get("controllers", {}).get(c, {}).get("diverged_replays", [])
        if replays:
            page.code(f"# {c}, run {replays[0]['run']} ({replays[0]['status']})\n"
                      f"{replays[0]['replay']}")
    if not listed:
        page.para("No run diverged or failed to be designed.")


def trend_section(page, sc, figs):
    if not sc.history:
        return
    page.heading(f"Trends over the last {len(sc.history)} history entries", 3)
    path = os.path.join(figs, "trends.png")
    figures.trend_figure(sc.history, sc.controllers, path)
    page.images([path])


def scenario_section(page, root, sc, metric_table):
    figs = os.path.join(root, "figures", sc.name)
    os.makedirs(figs, exist_ok=True)
    scenario = sc.manifest.get("scenario", {})
    page.heading(f"Scenario {sc.name}: {text.designs_label(sc)}")
    page.para(f"{sc.runs} runs, sampler {scenario.get('sweep', {}).get('sampler', '?')}, seed "
              f"{sc.manifest.get('seed', '?')}, git {sc.manifest.get('git_revision', '?')}; swept: "
              f"{', '.join(sc.columns) if sc.columns else 'nothing'}.")
    requirement_section(page, sc)
    distribution_section(page, sc, metric_table, figs)
    heatmap_section(page, sc, figs)
    sensitivity_section(page, sc)
    pair_section(page, sc, metric_table)
    nominal_section(page, sc, figs)
    worst_section(page, sc, figs)
    diverged_section(page, sc)
    trend_section(page, sc, figs)


TREND_BENCHMARKS = ["BM_Step_csmc", "BM_Step_osmc_equivalent", "BM_Dare_sda",
                    "BM_ClosedLoopRun_csmc", "BM_PlantOnlyRun", "BM_Sweep/threads:2/real_time"]


def benchmark_section(page, root):
    data = load_json(os.path.join(root, "data", "benchmarks.json"))
    if not data:
        return
    page.heading("Benchmarks", 2)
    page.para("Medians of tonight's short benchmark run (bench/run). These machines are shared: "
              "read ratios between benchmarks of the same run, and trends, not single numbers.")
    rows = [[name, fmt(b["cpu_time"], 4), fmt(b["real_time"], 4), b["time_unit"]]
            for name, b in sorted(data["current"].items())]
    page.table(["benchmark", "CPU time", "wall time", "unit"], rows)
    history = data.get("history", [])
    if len(history) >= 1:
        figs = os.path.join(root, "figures")
        os.makedirs(figs, exist_ok=True)
        path = os.path.join(figs, "benchmark_trends.png")
        figures.benchmark_figure(history, TREND_BENCHMARKS, path)
        page.images([path])


def verdict(scenarios, metric_table):
    """One sentence per scenario, then one per held-out check (also verdict.txt, one per line)."""
    return ([text.verdict_sentence(sc, metric_table) for sc in scenarios] +
            text.heldout_sentences(scenarios))


# The analyses beyond Monte Carlo (SPEC §12), each rendered by its own module
# reports/section_<kind>.py: render(page, data_dir, scenario_name) for every
# data/analyses/<kind>/<scenario>/ the report copied.
ANALYSIS_KINDS = ["tune", "pareto", "margins", "falsify", "estimate"]


def analysis_sections(page, root):
    base = os.path.join(root, "data", "analyses")
    for kind in ANALYSIS_KINDS:
        kind_dir = os.path.join(base, kind)
        if not os.path.isdir(kind_dir):
            continue
        try:
            module = importlib.import_module(f"section_{kind}")
        except ModuleNotFoundError:
            sys.exit(f"render_report.py: no renderer reports/section_{kind}.py for {kind_dir}")
        for name in sorted(os.listdir(kind_dir)):
            if os.path.isdir(os.path.join(kind_dir, name)):
                module.render(page, os.path.join(kind_dir, name), name)


STYLE = """
body { font-family: sans-serif; max-width: 1200px; margin: 1.5em auto; padding: 0 1em;
       color: #222; overflow-wrap: break-word; }
table { border-collapse: collapse; margin: 0.5em 0; font-size: 0.85em; max-width: 100%; }
td, th { border: 1px solid #ccc; padding: 2px 6px; vertical-align: top; }
th { background: #f0f0f0; }
.figs img { max-width: 100%; height: auto; display: block; margin: 0.4em 0; }
pre { background: #f4f4f4; padding: 0.5em; white-space: pre-wrap; word-break: break-all;
      font-size: 0.8em; }
.verdict { font-size: 1.05em; border-left: 4px solid #1f77b4; padding-left: 0.6em; }
.caption { font-style: italic; font-size: 0.85em; }
"""

# The browser check: the title says whether every figure loaded and whether the page fits the
# window's width (no horizontal scrolling).
CHECK = """
window.addEventListener("load", function () {
  var missing = Array.prototype.filter.call(document.images,
      function (img) { return !img.complete || img.naturalWidth === 0; });
  var width = document.documentElement.scrollWidth, inner = window.innerWidth;
  document.title = "smcbench report: " +
      (missing.length === 0 ? "all figures loaded" : "MISSING " + missing.length) + ", " +
      (width <= inner ? "fits the window"
                      : "WIDER than the window (" + width + " > " + inner + ")");
});
"""


def write_atomically(path, content):
    with open(path + ".tmp", "w", encoding="utf-8") as f:
        f.write(content)
    os.replace(path + ".tmp", path)


def main(argv):
    if len(argv) != 2:
        sys.exit("usage: render_report.py REPORT_DIR")
    root = argv[1]
    names = sorted(d for d in os.listdir(os.path.join(root, "data"))  # one folder per sweep
                   if os.path.isfile(os.path.join(root, "data", d, "summary.json")))
    # In the order the sweeps were given (`smcbench report` writes it): the nightly job gives the
    # fair comparison first, so the report leads with it.
    order_path = os.path.join(root, "data", "scenarios.json")
    if os.path.exists(order_path):
        with open(order_path, encoding="utf-8") as f:
            order = [n for n in json.load(f) if n in names]
        names = order + [n for n in names if n not in order]
    metric_table = MetricTable(root)
    scenarios = [Scenario(root, name) for name in names]
    page = Page(root)
    page.heading("smcbench robustness report", 1)
    if scenarios:
        page.table(text.OVERVIEW_HEADER, text.overview_rows(scenarios))
        page.para("Failure rate = (violated + diverged + not designable) / runs, with its 95 % "
                  "Clopper–Pearson interval; ▲/▼: moved since the previous history entry of the "
                  "same scenario.", "caption")
    sentences = verdict(scenarios, metric_table)
    for sentence in sentences:
        page.para(sentence, "verdict")
    for sc in scenarios:
        scenario_section(page, root, sc, metric_table)
    analysis_sections(page, root)
    benchmark_section(page, root)
    body = "\n".join(page.html)
    document = f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>smcbench robustness report</title>
<style>{STYLE}</style>
<script>{CHECK}</script></head><body>
{body}
</body></html>
"""
    write_atomically(os.path.join(root, "index.html"), document)
    write_atomically(os.path.join(root, "report.md"), "\n".join(page.md) + "\n")
    write_atomically(os.path.join(root, "verdict.txt"),
                     "\n".join(sentences) + ("\n" if sentences else "No sweep in this report.\n"))


if __name__ == "__main__":
    main(sys.argv)
