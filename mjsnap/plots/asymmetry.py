"""The asymmetry map: which tip slides, over the two tips' friction coefficients."""

from __future__ import annotations

from matplotlib.figure import Figure
from matplotlib.lines import Line2D

#: (left tip slides, right tip slides) -> (label, colour)
_CATEGORIES = {(False, False): ("both tips held", "#f0a0a0"), (True, False): ("left tip slides, right held", "#8fb3e8"),
               (False, True): ("right tip slides, left held", "#f2c36b"), (True, True): ("both tips slide", "#9fd89f")}


def asymmetry_figure(points, *, title: str = "") -> Figure:
    """``points``: (μ_i left, μ_i right, left outcome, right outcome, rolling) per run; outcomes are
    ``inward``, ``outward`` or ``held``.  Rolling runs are ringed."""
    fig = Figure(figsize=(8.4, 5.0), layout="constrained")
    ax = fig.add_subplot()
    for left, right, left_outcome, right_outcome, rolling in points:
        label, colour = _CATEGORIES[(left_outcome != "held", right_outcome != "held")]
        ax.scatter([left], [right], s=260, marker="s", color=colour, edgecolors="k", linewidths=0.5, zorder=2)
        arrows = {"inward": "←", "outward": "→", "held": "·"}
        ax.annotate(f"{arrows[left_outcome]}{arrows[right_outcome]}", (left, right), ha="center", va="center",
                    fontsize=8, zorder=3)
        if rolling:
            ax.scatter([left], [right], s=520, marker="o", facecolors="none", edgecolors="k", linewidths=1.2, zorder=4)
    values = [p[0] for p in points] + [p[1] for p in points]
    if values:
        low, high = min(values), max(values)
        pad = 0.08 * (high - low or 1.0)
        ax.plot([low - pad, high + pad], [low - pad, high + pad], color="0.5", linestyle="--", linewidth=0.8, zorder=1)
        ax.set_xlim(low - pad, high + pad)
        ax.set_ylim(low - pad, high + pad)
    ax.set_aspect("equal")
    ax.set_xlabel(r"$\mu_i$ at the left tip")
    ax.set_ylabel(r"$\mu_i$ at the right tip")
    if title:
        ax.set_title(title, fontsize=10)
    handles = [Line2D([], [], marker="s", color=c, markeredgecolor="k", linestyle="none", markersize=10, label=lab)
               for lab, c in _CATEGORIES.values()]
    handles += [Line2D([], [], marker="o", markerfacecolor="none", markeredgecolor="k", linestyle="none",
                       markersize=12, label="the shell rolls (> 1°)"),
                Line2D([], [], color="0.5", linestyle="--", label="equal friction"),
                Line2D([], [], linestyle="none", label="symbols: left, right tip (→ out, ← in, · held)")]
    fig.legend(handles=handles, loc="outside right upper", fontsize=7, frameon=False)
    return fig
