"""The paper's Fig. 2: force curves at the canonical points for several μ_i."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure


def friction_force_figure(panels: list[dict]) -> Figure:
    """Fig. 2: F_y(ε) at each canonical point for several μ_i, with × at the first slip of each contact.

    Each panel: {"title", "slope", "elastica": (eps, F) or None, "curves": [(mu_i, eps, F, events, quasistatic)]},
    events being (eps, contact, direction) tuples and quasistatic the quasi-static path's (eps, F) or None.
    """
    from matplotlib import colormaps

    fig = Figure(figsize=(4.4 * len(panels), 4.0), layout="constrained")
    for k, panel in enumerate(panels):
        ax = fig.add_subplot(1, len(panels), k + 1)
        curves = panel["curves"]
        shades = colormaps["viridis"](np.linspace(0.15, 0.8, len(curves)))
        top = 1e-9
        for colour, (mu_i, eps, force, events, quasistatic) in zip(shades, curves):
            ax.plot(eps, force, color=colour, linewidth=1.5, label=rf"MuJoCo, $\mu_i={mu_i:g}$")
            if quasistatic is not None:
                ax.plot(*quasistatic, color=colour, linewidth=1.0, linestyle="-.",
                        label=rf"quasi-static, sliding contacts, $\mu_i={mu_i:g}$")
            seen = set()
            for e, contact, _direction in events:
                if contact not in seen:
                    seen.add(contact)
                    ax.plot(e, np.interp(e, eps, force), "x", color=colour, markersize=9, mew=2)
            top = max(top, float(np.nanmax(force)) if len(force) else top)
            span = eps
        if panel.get("elastica") is not None:
            ax.plot(*panel["elastica"], color="0.45", linestyle=":", linewidth=1.3, label="elastica, pinned")
        ax.plot(span, panel["slope"] * np.asarray(span), color="k", linestyle="--", linewidth=1.0,
                label=f"linear slope {panel['slope']:.3g}")
        ax.set_ylim(0, top * 1.2)
        ax.set_xlim(0, float(span[-1]))
        ax.set_xlabel(r"$\varepsilon=\Delta_y/R$")
        ax.set_ylabel(r"$F_y R^2/B$")
        ax.set_title(f"({'abcdefgh'[k]}) {panel['title']}" + ("\n× first slip of each contact" if k == 0 else ""),
                     fontsize=9)
        ax.legend(fontsize=7, loc="upper left")
    return fig
