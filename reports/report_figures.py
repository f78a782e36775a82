"""The report's figures: few of them (one per question, several panels each), one colour per
controller (smcbench_style.controller_color), legends outside the data, log axes where a metric
spans decades, torque's first second in its own panel."""
import numpy as np

import smcbench_style as style
import matplotlib.pyplot as plt
from matplotlib.colors import TwoSlopeNorm
from matplotlib.lines import Line2D
from matplotlib.ticker import NullLocator

BOUND_STYLE = {"color": "k", "linestyle": "--", "linewidth": 1.0}
VIOLATED_STYLE = {"marker": "x", "color": "k", "s": 16, "linewidths": 0.8}


def _figure(nrows, ncols, width, height, left=0.8, right=1.7, top=0.45, bottom=0.6,
            wspace=0.7, hspace=0.75, **kwargs):
    """A figure with margins and gaps in inches (no constrained layout, no tight bounding box:
    each figure is drawn once, which is most of the report's time). `right` leaves room for the
    legend outside the panels."""
    fig, axes = plt.subplots(nrows, ncols, figsize=(width, height), squeeze=False, **kwargs)
    inner_w = width - left - right
    inner_h = height - top - bottom
    axis_w = (inner_w - wspace * (ncols - 1)) / ncols
    axis_h = (inner_h - hspace * (nrows - 1)) / nrows
    fig.subplots_adjust(left=left / width, right=1 - right / width, bottom=bottom / height,
                        top=1 - top / height, wspace=wspace / axis_w, hspace=hspace / axis_h)
    fig._smcbench_legend_anchor = (1 - (right - 0.15) / width, 1 - top / height)
    return fig, axes


def _legend_right(fig, handles, labels=None, title=None):
    """A figure legend in the right margin, outside every panel."""
    if labels is None:
        labels = [h.get_label() for h in handles]
    fig.legend(handles, labels, loc="upper left", bbox_to_anchor=fig._smcbench_legend_anchor,
               fontsize=8, title=title, title_fontsize=8)


def _log(ax, axis="y"):
    """A log axis without minor ticks: their tick objects are most of a log panel's drawing time,
    and the axes where the report uses a log scale span several decades anyway."""
    if axis == "y":
        ax.set_yscale("log")
        ax.yaxis.set_minor_locator(NullLocator())
    else:
        ax.set_xscale("log")
        ax.xaxis.set_minor_locator(NullLocator())


def _controller_handles(names):
    return [Line2D([], [], color=style.controller_color(n), label=n) for n in names]


def _abs_error(data, column):
    v = np.abs(np.asarray(data[column], dtype=float))
    return np.where(v > 0, v, np.nan)  # log axis: an exact zero (t = 0) is not drawn


def _bound_of(requirements, metric):
    for r in requirements:
        if r["metric"] == metric:
            return r
    return None


def trajectory_figure(runs, path, requirements, steady_from, twins=None, title=None):
    """|e1|, |e2| on log axes (the steady-state requirement drawn over its window), and the applied
    torques τ1, τ2 split at t = 1 s. `runs` = {controller: trajectory}; `twins` the same, drawn
    dashed grey."""
    fig, axes = _figure(3, 2, 11.5, 8.2, gridspec_kw={"height_ratios": [1.3, 1, 1]},
                        top=0.6 if title else 0.35)
    for j, joint in enumerate((1, 2)):
        ax = axes[0, j]
        for name, data in runs.items():
            ax.plot(data["t"], _abs_error(data, f"x{joint}"), color=style.controller_color(name))
            if twins and name in twins:
                ax.plot(twins[name]["t"], _abs_error(twins[name], f"x{joint}"), color="0.45",
                        linestyle="--", linewidth=0.9)
        req = _bound_of(requirements, f"ss_max_err_q{joint}")
        if req is not None and req.get("kind", "max") == "max":
            t_end = max(float(d["t"][-1]) for d in runs.values())
            ax.hlines(req["bound"], steady_from, t_end, **BOUND_STYLE)
        _log(ax, "y")
        ax.set_xlabel("t [s]")
        ax.set_ylabel(f"|e{joint}| = |qd{joint} - q{joint}| [rad]")
        ax.set_title(f"joint-{joint} tracking error (log)")
        for row, (lo, hi, what) in enumerate([(0.0, 1.0, "first second"), (1.0, np.inf,
                                                                           "from t = 1 s")]):
            ax = axes[row + 1, j]
            for name, data in runs.items():
                t = np.asarray(data["t"])
                keep = (t >= lo) & (t <= hi)
                ax.plot(t[keep], data[f"tau{joint}"][keep], color=style.controller_color(name))
            ax.set_xlabel("t [s]")
            ax.set_ylabel(f"tau{joint} [N m]")
            ax.set_title(f"applied torque tau{joint}, {what}")
    handles = _controller_handles(runs)
    if twins:
        handles.append(Line2D([], [], color="0.45", linestyle="--", label="twin (unperturbed)"))
    if any(_bound_of(requirements, f"ss_max_err_q{j}") for j in (1, 2)):
        handles.append(Line2D([], [], label="requirement bound", **BOUND_STYLE))
    _legend_right(fig, handles)
    if title:
        fig.suptitle(title)
    style.save_atomically(fig, path)


def worst_figure(worst, path, requirements, steady_from):
    """One row per controller: its worst run by ρ (colour) against the run's twin (dashed grey):
    |e1|, |e2| on log axes with the requirement bound, τ1 and τ2 in the first second and after.
    `worst` = [(controller, trajectory, twin or None, row title)]."""
    n = len(worst)
    fig, axes = _figure(n, 4, 11.5, 2.15 * n + 0.8, wspace=0.85, hspace=0.75, top=0.45,
                        right=1.9,
                        gridspec_kw={"width_ratios": [1.2, 1.2, 0.8, 1.2]})
    for i, (name, run, twin, title) in enumerate(worst):
        color = style.controller_color(name)
        t_end = float(run["t"][-1])
        axes[i, 0].text(0.0, 1.08, title, transform=axes[i, 0].transAxes, fontsize=9,
                        ha="left", va="bottom", color=color, fontweight="bold")
        for j, joint in enumerate((1, 2)):
            ax = axes[i, j]
            ax.plot(run["t"], _abs_error(run, f"x{joint}"), color=color)
            if twin is not None:
                ax.plot(twin["t"], _abs_error(twin, f"x{joint}"), color="0.45", linestyle="--",
                        linewidth=0.9)
            req = _bound_of(requirements, f"ss_max_err_q{joint}")
            if req is not None and req.get("kind", "max") == "max":
                ax.hlines(req["bound"], steady_from, t_end, **BOUND_STYLE)
            _log(ax, "y")
            ax.set_ylabel(f"|e{joint}| [rad]")
        t = np.asarray(run["t"])
        for k, (keep, what) in enumerate([(t <= 1.0, "tau, t < 1 s"),
                                          (t >= 1.0, "tau, t ≥ 1 s")]):
            ax = axes[i, 2 + k]
            ax.plot(t[keep], run["tau1"][keep], color=color, label="tau1")
            ax.plot(t[keep], run["tau2"][keep], color=color, linestyle=":", label="tau2")
            ax.set_ylabel(f"{what} [N m]")
            ax.ticklabel_format(axis="y", style="sci", scilimits=(-3, 4))
        if i == n - 1:
            for ax in axes[i]:
                ax.set_xlabel("t [s]")
    handles = _controller_handles([w[0] for w in worst])
    handles += [Line2D([], [], color="0.45", linestyle="--", label="twin (unperturbed)"),
                Line2D([], [], label="requirement bound", **BOUND_STYLE),
                Line2D([], [], color="0.3", label="tau1 (solid)"),
                Line2D([], [], color="0.3", linestyle=":", label="tau2 (dotted)")]
    _legend_right(fig, handles)
    style.save_atomically(fig, path)


def distribution_figure(panels, tables, controllers, metric_table, path):
    """Strip plots, one panel per metric, one row per controller: every ok run (a dot in the
    controller's colour) and every violated run (a black x), a box over both, and the
    requirement's bound (dashed). `panels` = [(metric, bound or None)]. Log axis where the
    values span more than two decades (non-positive values are then counted, not drawn); a
    signed metric with a long tail (ρ) gets a symmetric log axis."""
    ncols = 2
    nrows = (len(panels) + ncols - 1) // ncols
    height = 0.28 * len(controllers) + 1.1
    fig, axes = _figure(nrows, ncols, 11.5, height * nrows + 0.4, left=1.35, right=1.9,
                        wspace=1.45, hspace=0.8, top=0.3)
    rng = np.random.default_rng(0)  # jitter only
    for ax in axes.flat[len(panels):]:
        ax.set_visible(False)
    for ax, (metric, bound) in zip(axes.flat, panels):
        all_values = np.concatenate([tables[c][metric][tables[c]["completed"]]
                                     for c in controllers if metric in tables[c]] or [[]])
        extra = [] if bound is None else [bound]
        finite = all_values[np.isfinite(all_values)]
        # Log only for a non-negative metric spanning decades (ρ, say, can be negative).
        log = (len(finite) > 0 and finite.min() >= 0 and
               style.spans_decades(np.concatenate([finite, extra])))
        hidden = 0
        box_data, positions = [], []
        for row, c in enumerate(controllers):
            t = tables[c]
            if metric not in t:
                continue
            y = len(controllers) - 1 - row
            for mask, ok in ((t["ok"], True), (t["status"] == "violated", False)):
                v = t[metric][mask]
                v = v[np.isfinite(v)]
                if log:
                    hidden += int(np.sum(v <= 0))
                    v = v[v > 0]
                jitter = y + rng.uniform(-0.25, 0.25, len(v))
                if ok:
                    ax.scatter(v, jitter, s=7, color=style.controller_color(c), alpha=0.55,
                               linewidths=0, zorder=3)
                else:
                    ax.scatter(v, jitter, zorder=4, **VIOLATED_STYLE)
            v = t[metric][t["completed"]]
            v = v[np.isfinite(v) & ((v > 0) if log else True)]
            if len(v):
                box_data.append(v)
                positions.append(y)
        if box_data:
            ax.boxplot(box_data, positions=positions, vert=False, widths=0.6, showfliers=False,
                       manage_ticks=False, zorder=2,
                       boxprops={"color": "0.5"}, whiskerprops={"color": "0.5"},
                       capprops={"color": "0.5"}, medianprops={"color": "k"})
        if bound is not None:
            ax.axvline(bound, **BOUND_STYLE)
        symlog = False
        if log:
            _log(ax, "x")
        elif len(finite) and finite.min() < 0:
            # A signed metric (ρ) with a long tail: linear near 0, logarithmic beyond.
            scale = float(np.median(np.abs(finite)))
            top = float(np.abs(finite).max())
            if scale > 0 and top > 20 * scale:
                scale = 10.0 ** np.floor(np.log10(scale))
                ax.set_xscale("symlog", linthresh=scale)
                decades = int(np.ceil(np.log10(top / scale))) + 1
                powers = [scale * 10.0 ** k for k in range(decades)]
                ticks = sorted([-p for p in powers if p <= -finite.min() * 1.0001] + [0.0] +
                               [p for p in powers if p / 10 < max(finite.max(), scale)])
                ax.set_xticks(ticks, [f"{t:g}" for t in ticks])
                ax.xaxis.set_minor_locator(NullLocator())
                symlog = True
        ax.set_yticks(range(len(controllers)), list(reversed(controllers)), fontsize=7)
        ax.set_ylim(-0.6, len(controllers) - 0.4)
        ax.set_xlabel(metric_table.axis_label(metric) +
                      (" (log)" if log else " (linear near 0, log beyond)" if symlog else ""))
        title = metric_table.label(metric)
        if hidden:
            title += f" ({hidden} runs at 0 not drawn)"
        ax.set_title(title, fontsize=8, loc="left")
        ax.grid(axis="y", visible=False)
    handles = [Line2D([], [], marker="o", linestyle="", color="0.4", label="ok run"),
               Line2D([], [], marker="x", linestyle="", color="k", label="violated run")]
    if any(bound is not None for _, bound in panels):
        handles.append(Line2D([], [], label="requirement bound", **BOUND_STYLE))
    _legend_right(fig, handles)
    style.save_atomically(fig, path)


def _cell_position(value, values):
    """Where `value` falls on an axis of heat-map cells at `values` (cell k centred at k,
    linear between cell centres), or None outside them."""
    if value is None or not values or value < min(values) or value > max(values):
        return None
    order = np.argsort(values)
    return float(np.interp(value, np.asarray(values, float)[order], np.arange(len(values))[order]))


def _margin_lines(ax, margins, controller, axes_meta):
    """The `smcbench margins` boundaries of `controller` along each heat-map axis (the other
    parameters nominal): predicted at the final equilibrium (dashed), linearised along the
    nominal run (dash-dot), simulated (dotted). Returns whether any was drawn."""
    found = (margins or {}).get("controllers", {}).get(controller, {})
    drawn = False
    for axis, meta in zip("xy", axes_meta):
        m = found.get(meta["column"])
        if not m:
            continue
        for side in ("lower", "upper"):
            for kind, linestyle in (("predicted", "--"), ("linearised", "-."), ("simulated", ":")):
                pos = _cell_position(m[side].get(kind), meta["values"])
                if pos is None:
                    continue
                line = ax.axvline if axis == "x" else ax.axhline
                line(pos, color="k", linestyle=linestyle, linewidth=1.4)
                drawn = True
    return drawn


def heatmap_figure(grid, tables, controllers, path, margins=None):
    """ρ per grid cell for each controller (red < 0 = a requirement fails, blue ≥ 0), with the
    cell's status letter (V violated, D diverged, F failed) or its ρ; with `margins` (the
    scenario's margins.json), its boundaries along each axis drawn on top."""
    (a, b) = grid
    xs, ys = a["values"], b["values"]
    ncols = min(3, len(controllers))
    nrows = (len(controllers) + ncols - 1) // ncols
    cell = 0.42
    width = min(11.5, ncols * (cell * len(xs) + 1.3) + 2.6)
    legend_room = 0.35 if margins else 0.0  # a row below the panels for the margins' legend
    fig, axes = _figure(nrows, ncols, width,
                        nrows * (cell * len(ys) + 1.4) + 0.3 + legend_room, left=1.0,
                        right=1.6, wspace=1.1, hspace=1.1, top=0.35, bottom=0.8 + legend_room)
    rho_all = []
    grids = {}
    for c in controllers:
        t = tables[c]
        rho = np.full((len(ys), len(xs)), np.nan)
        status = np.full((len(ys), len(xs)), "", dtype=object)
        for k in range(len(t["run"])):
            x, y = t[a["column"]][k], t[b["column"]][k]
            if x not in xs or y not in ys:
                continue
            ix, iy = xs.index(x), ys.index(y)
            rho[iy, ix] = t["robustness"][k] if "robustness" in t else np.nan
            status[iy, ix] = t["status"][k]
        grids[c] = (rho, status)
        rho_all.append(rho[np.isfinite(rho)])
    finite = np.concatenate(rho_all) if rho_all else np.array([])
    lo = min(-1.0, float(finite.min())) if len(finite) else -1.0
    hi = max(0.1, float(finite.max())) if len(finite) else 1.0
    norm = TwoSlopeNorm(vmin=max(lo, -2.0), vcenter=0.0, vmax=hi)
    image = None
    for ax in axes.flat[len(controllers):]:
        ax.set_visible(False)
    any_margin = False
    for ax, c in zip(axes.flat, controllers):
        rho, status = grids[c]
        image = ax.imshow(np.clip(rho, -2.0, None), origin="lower", aspect="auto", cmap="RdBu",
                          norm=norm)
        ax.grid(False)
        for iy in range(len(ys)):
            for ix in range(len(xs)):
                s = status[iy, ix]
                text = {"violated": "V", "diverged": "D", "failed": "F"}.get(s)
                if text is None:
                    text = "" if not np.isfinite(rho[iy, ix]) else f"{rho[iy, ix]:.2f}"
                value = rho[iy, ix]
                dark = np.isfinite(value) and abs(float(norm(max(value, -2.0))) - 0.5) > 0.3
                ax.text(ix, iy, text, ha="center", va="center", fontsize=6,
                        color="w" if dark else "k")
        ax.set_xticks(range(len(xs)), [f"{x:g}" for x in xs], rotation=45, fontsize=7)
        ax.set_yticks(range(len(ys)), [f"{y:g}" for y in ys], fontsize=7)
        ax.set_xlabel(a["column"])
        ax.set_ylabel(b["column"])
        ax.set_title(c, color=style.controller_color(c))
        any_margin = _margin_lines(ax, margins, c, (a, b)) or any_margin
    if any_margin:
        fig.legend(handles=[Line2D([], [], color="k", linestyle="--",
                                   label="predicted (final equilibrium)"),
                            Line2D([], [], color="k", linestyle="-.",
                                   label="linearised along the run"),
                            Line2D([], [], color="k", linestyle=":",
                                   label="simulated (bisection)")],
                   loc="lower center", bbox_to_anchor=(0.5, 0.0), ncol=3, fontsize=8)
    if image is not None:
        w, h = fig.get_size_inches()
        x0 = fig._smcbench_legend_anchor[0]
        bar = fig.add_axes([x0 + 0.1 / w, 0.8 / h, 0.15 / w, 1 - 1.15 / h])
        fig.colorbar(image, cax=bar,
                     label="robustness ρ (clipped at -2; < 0: a requirement fails)")
    style.save_atomically(fig, path)


def trend_figure(history, controllers, path):
    """Failure rate (with its 95 % interval) and median dev_max_q1 per history entry."""
    x = np.arange(len(history))
    labels = [e["created_at"][5:16].replace("T", " ") for e in history]
    fig, axes = _figure(1, 2, 11.5, 3.6, bottom=1.1, top=0.35)
    rate, dev = axes[0]
    for k, name in enumerate(controllers):
        color = style.controller_color(name)
        dodge = (k - (len(controllers) - 1) / 2) * min(0.08, 0.4 / max(len(controllers), 1))
        r, lo, hi, d = [], [], [], []
        for e in history:
            c = e["controllers"].get(name, {})
            f = c.get("failure_rate")
            ci = c.get("failure_ci95") or [np.nan, np.nan]
            r.append(np.nan if f is None else 100 * f)
            lo.append(np.nan if ci[0] is None else 100 * ci[0])
            hi.append(np.nan if ci[1] is None else 100 * ci[1])
            v = c.get("p50", {}).get("dev_max_q1")
            d.append(np.nan if v is None else v)
        r, lo, hi = np.array(r), np.array(lo), np.array(hi)
        rate.errorbar(x + dodge, r, yerr=[np.maximum(r - lo, 0), np.maximum(hi - r, 0)], fmt="o-",
                      color=color, capsize=2, markersize=3)
        dev.plot(x, d, "o-", color=color, markersize=3)
    for ax in (rate, dev):
        ax.set_xticks(x, labels, rotation=45, fontsize=7)
        ax.set_xlabel("history entry (UTC)")
    rate.set_ylabel("failure rate [%]")
    rate.set_title("failure rate with its 95 % interval")
    dev.set_ylabel("median dev_max_q1 [rad]")
    dev.set_title("disturbance effect (median over ok runs)")
    values = [e["controllers"].get(n, {}).get("p50", {}).get("dev_max_q1") for e in history
              for n in controllers]
    if style.spans_decades([v for v in values if v is not None]):
        _log(dev, "y")
    _legend_right(fig, _controller_handles(controllers))
    style.save_atomically(fig, path)


def benchmark_figure(history, names, path):
    fig, axes = _figure(1, 1, 10.5, 3.8, right=2.6, bottom=1.1, top=0.35)
    ax = axes[0, 0]
    x = np.arange(len(history))
    for i, name in enumerate(names):
        ys = [h["benchmarks"].get(name, {}).get("cpu_time_ns") for h in history]
        ys = np.array([np.nan if y is None else y for y in ys], dtype=float)
        if np.all(np.isnan(ys)):
            continue
        first = ys[np.isfinite(ys)][0]
        ax.plot(x, ys / first, "o-", color=style.COLORS[i % len(style.COLORS)], label=name)
    ax.axhline(1.25, color="k", linestyle=":", linewidth=0.8, label="+25 % (gate threshold)")
    ax.set_xticks(x, [h["created_at"][5:16] for h in history], rotation=45, fontsize=7)
    ax.set_xlabel("benchmark run (UTC)")
    ax.set_ylabel("CPU time / first run [-]")
    ax.set_title(f"benchmark trends over the last {len(history)} runs")
    _legend_right(fig, ax.get_legend_handles_labels()[0])
    style.save_atomically(fig, path)
