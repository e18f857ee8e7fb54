"""The paper's Fig. 2: force curves at the canonical points for several μ_i."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure
from matplotlib.lines import Line2D


def friction_force_figure(panels: list[dict]) -> Figure:
    """Fig. 2: F_y(ε) at each canonical point for several μ_i, with × at the first slip of each contact.

    Each panel: {"title", "slope", "elastica": (eps, F) or None, "curves": [(mu_i, eps, F, events, quasistatic)]},
    events being (eps, contact, direction) tuples and quasistatic the quasi-static path's (eps, F) or None.
    One legend for the figure, below the panels: colour is μ_i, line style is the model.
    """
    from matplotlib import colormaps

    fig = Figure(figsize=(4.4 * len(panels), 4.4), layout="constrained")
    frictions: dict[float, tuple] = {}
    styles = {"MuJoCo": dict(color="k", linewidth=1.5)}
    for k, panel in enumerate(panels):
        ax = fig.add_subplot(1, len(panels), k + 1)
        curves = panel["curves"]
        shades = colormaps["viridis"](np.linspace(0.15, 0.8, len(curves)))
        top = 1e-9
        span = np.zeros(1)
        for colour, (mu_i, eps, force, events, quasistatic) in zip(shades, curves):
            frictions.setdefault(mu_i, tuple(colour))
            ax.plot(eps, force, color=colour, linewidth=1.5)
            if quasistatic is not None:
                ax.plot(*quasistatic, color=colour, linewidth=1.0, linestyle="-.")
                styles["quasi-static, sliding contacts"] = dict(color="k", linewidth=1.0, linestyle="-.")
            seen = set()
            for e, contact, _direction in events:
                if contact not in seen:
                    seen.add(contact)
                    ax.plot(e, np.interp(e, eps, force), "x", color=colour, markersize=9, mew=2)
                    styles["first slip of each contact"] = dict(color="k", marker="x", linestyle="none",
                                                                markersize=8, mew=2)
            top = max(top, float(np.nanmax(force)) if len(force) else top)
            span = eps
        if panel.get("elastica") is not None:
            ax.plot(*panel["elastica"], color="0.45", linestyle=":", linewidth=1.3)
            styles["elastica, pinned contacts"] = dict(color="0.45", linestyle=":", linewidth=1.3)
        ax.plot(span, panel["slope"] * np.asarray(span), color="k", linestyle="--", linewidth=1.0,
                label=f"linear slope {panel['slope']:.3g}")
        styles["linear theory, pinned"] = dict(color="k", linestyle="--", linewidth=1.0)
        ax.set_ylim(0, top * 1.2)
        ax.set_xlim(0, float(span[-1]) if len(span) else 1.0)
        ax.set_xlabel(r"$\varepsilon=\Delta_y/R$")
        ax.set_ylabel(r"$F_y R^2/B$")
        ax.set_title(f"({'abcdefgh'[k]}) {panel['title']}", fontsize=9)
    handles = [Line2D([], [], color=c, linewidth=2.5, label=rf"$\mu_i={mu:g}$") for mu, c in sorted(frictions.items())]
    handles += [Line2D([], [], label=name, **style) for name, style in styles.items()]
    fig.legend(handles=handles, loc="outside lower center", ncols=min(len(handles), 4), fontsize=8, frameon=False)
    return fig
