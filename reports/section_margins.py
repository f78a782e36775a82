"""The report's "Margins" section (SPEC §12): one `smcbench margins` output, as copied by
`smcbench report` into REPORT/data/analyses/margins/<scenario>/.

render(page, data_dir, scenario_name) adds a table per controller (per coordinate: nominal,
range, lower and upper boundary: simulated on the nonlinear loop, predicted by the spectral radius
of the loop linearised at its final equilibrium, and linearised: the status of the run that the
loop linearised along the nominal run predicts) and the bar figure of plot_margins.py.
"""
import os

from report_data import load_json

from plot_margins import margins_figure


def _fmt(v):
    return "none" if v is None else f"{v:.4g}"


def _lin(m, side):
    # A margins.json of before the linearised boundary has none; a law without a smooth final
    # equilibrium is not searched.
    if "linearised" not in m[side] or not (m.get("nominal_spectral_radius") or 0) < 1:
        return "—"
    return _fmt(m[side]["linearised"])


def render(page, data_dir, scenario_name):
    margins = load_json(os.path.join(data_dir, "margins.json"))
    if margins is None:
        return
    page.heading(f"Margins: {scenario_name}", 2)
    page.para("Along each swept parameter alone (the others nominal), the nearest value below and "
              "above the nominal one where the run stops being ok: simulated (bisection on the "
              "nonlinear loop, to a tolerance of "
              f"{margins.get('tol', 1e-4):g} of the range) and predicted (where the spectral "
              "radius of the closed loop linearised at its final equilibrium, every controller "
              "state included, crosses 1); linearised (where the run predicted by the loop "
              "linearised along the nominal run, its transient included, stops being ok). "
              "'none': no boundary in the range; '—': not searched (a law without a smooth "
              "final equilibrium).")
    for controller, coordinates in margins["controllers"].items():
        page.heading(controller, 3)
        rows = []
        for column, m in coordinates.items():
            lo, hi = m["range"]
            rows.append([column, _fmt(m["nominal"]), f"[{lo:.4g}, {hi:.4g}]",
                         _fmt(m["lower"]["simulated"]), _fmt(m["lower"]["predicted"]),
                         _lin(m, "lower"),
                         _fmt(m["upper"]["simulated"]), _fmt(m["upper"]["predicted"]),
                         _lin(m, "upper"),
                         m.get("nominal_status", ""), _fmt(m.get("nominal_spectral_radius"))])
        page.table(["parameter", "nominal", "range", "lower (simulated)", "lower (predicted)",
                    "lower (linearised)", "upper (simulated)", "upper (predicted)",
                    "upper (linearised)", "nominal status",
                    "spectral radius at nominal"], rows)
    figure = page.figure_path(f"margins_{scenario_name}.png")
    margins_figure(margins, figure)
    page.images([figure], "Each parameter's range (bar), its nominal value (|), the boundaries "
                "found (filled: simulated, open: predicted at the final equilibrium, cross: "
                "linearised along the run) and the interval where the run is ok.")
