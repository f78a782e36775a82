"""One figure style for every smcbench figure (simulate and report)."""
import os
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLORS = ["#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2",
          "#7f7f7f", "#bcbd22", "#17becf"]

plt.rcParams.update({
    "figure.dpi": 100, "savefig.dpi": 100, "font.size": 9, "axes.grid": True,
    "grid.alpha": 0.3, "axes.spines.top": False, "axes.spines.right": False,
    "legend.frameon": False, "lines.linewidth": 1.2,
})

# Paper figures 2-9: (file stem, column, y label, reference column or None).
PAPER_FIGURES = [
    ("fig2_x1", "x1", "x1 = qd1 - q1 [rad]", None),
    ("fig3_x2", "x2", "x2 = qd2 - q2 [rad]", None),
    ("fig4_x3", "x3", "x3 = dqd1 - dq1 [rad/s]", None),
    ("fig5_x4", "x4", "x4 = dqd2 - dq2 [rad/s]", None),
    ("fig6_q1", "q1", "q1 [rad]", "qd1"),
    ("fig7_q2", "q2", "q2 [rad]", "qd2"),
    ("fig8_u1", "u1", "u1 = taud1 - tau1 [N m]", None),
    ("fig9_u2", "u2", "u2 = taud2 - tau2 [N m]", None),
]


def save_atomically(fig, path):
    """Write a figure to a temporary sibling, then rename it into place."""
    directory = os.path.dirname(path) or "."
    fd, tmp = tempfile.mkstemp(prefix=".tmp.", suffix=".png", dir=directory)
    os.close(fd)
    try:
        fig.savefig(tmp, format="png")
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
    plt.close(fig)
