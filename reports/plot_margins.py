#!/usr/bin/env python3
"""The figure of one `smcbench margins` output directory (SPEC §12).

Writes DIR/margins.png: for every analysed coordinate, its range as a bar, the nominal value,
and each controller's lower and upper boundaries: simulated (filled marker), predicted by the
final-equilibrium linearisation (open marker) and by the loop linearised along the nominal run
(cross). The section module of the report draws the same figure.
"""
import json
import os
import sys

try:
    import smcbench_style as style
    import matplotlib.pyplot as plt
except ImportError as error:  # pragma: no cover - depends on the machine
    sys.exit(f"plot_margins.py: {error}; install python3-matplotlib and python3-numpy")


def margins_figure(margins, path):
    """Draws margins.json's content (a dict) into the PNG `path`."""
    controllers = list(margins["controllers"])
    columns = []
    for c in controllers:
        for column in margins["controllers"][c]:
            if column not in columns:
                columns.append(column)
    fig, axes = plt.subplots(len(columns), 1, figsize=(7, 0.6 + 1.1 * len(columns) * max(1, len(controllers)) / 2 + 0.6),
                             layout="constrained", squeeze=False)
    for ax, column in zip(axes[:, 0], columns):
        first = next(margins["controllers"][c][column] for c in controllers
                     if column in margins["controllers"][c])
        lo, hi = first["range"]
        rows = [c for c in controllers if column in margins["controllers"][c]]
        for i, c in enumerate(rows):
            m = margins["controllers"][c][column]
            y = len(rows) - 1 - i
            color = style.COLORS[i % len(style.COLORS)]
            ax.barh(y, hi - lo, left=lo, height=0.5, color="#dddddd", edgecolor="#999999")
            ax.plot([m["nominal"]], [y], marker="|", markersize=16, color="black")
            for side in ("lower", "upper"):
                sim, pred = m[side]["simulated"], m[side]["predicted"]
                lin = m[side].get("linearised")
                if sim is not None:
                    ax.plot([sim], [y], marker="o", color=color, linestyle="none",
                            label="simulated" if side == "lower" else None)
                if pred is not None:
                    ax.plot([pred], [y], marker="D", markerfacecolor="none", markersize=9,
                            color=color, linestyle="none",
                            label="predicted (final equilibrium)" if side == "lower" else None)
                if lin is not None:
                    ax.plot([lin], [y], marker="x", markersize=9, color=color, linestyle="none",
                            label="linearised along the run" if side == "lower" else None)
            # The ok interval along the bar (simulated boundaries, else the range's ends).
            a = m["lower"]["simulated"] if m["lower"]["simulated"] is not None else lo
            b = m["upper"]["simulated"] if m["upper"]["simulated"] is not None else hi
            if m.get("nominal_status", "ok") == "ok":
                ax.plot([a, b], [y, y], color=color, linewidth=3, alpha=0.6)
        ax.set_yticks(range(len(rows)))
        ax.set_yticklabels(list(reversed(rows)))
        ax.set_ylim(-0.6, len(rows) - 0.4)
        ax.set_xlim(lo - 0.02 * (hi - lo), hi + 0.02 * (hi - lo))
        ax.set_xlabel(column)
        ax.grid(axis="y", visible=False)
    from matplotlib.lines import Line2D
    handles = [Line2D([], [], marker="o", color="#444444", linestyle="none", label="simulated"),
               Line2D([], [], marker="D", markerfacecolor="none", markersize=9, color="#444444",
                      linestyle="none", label="predicted (final equilibrium)"),
               Line2D([], [], marker="x", markersize=9, color="#444444", linestyle="none",
                      label="linearised along the run")]
    axes[0, 0].legend(handles=handles, loc="upper left", fontsize=8, bbox_to_anchor=(0.0, 1.45),
                      ncol=3)
    fig.suptitle(f"Margins: {margins['scenario'].get('name', '')} (bar: range, |: nominal, "
                 "line: ok interval)", fontsize=9)
    style.save_atomically(fig, path)


def main(directory):
    with open(os.path.join(directory, "margins.json"), encoding="utf-8") as f:
        margins = json.load(f)
    margins_figure(margins, os.path.join(directory, "margins.png"))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plot_margins.py MARGINS_DIR")
    main(sys.argv[1])
