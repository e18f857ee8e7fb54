"""The asymmetry map: which tip slides, over the two tips' friction coefficients, or over (offset, Δμ_i)."""

from __future__ import annotations

from matplotlib.figure import Figure
from matplotlib.lines import Line2D

#: (left tip slides, right tip slides) -> (label, colour)
_CATEGORIES = {(False, False): ("both tips held", "#f0a0a0"), (True, False): ("left tip slides, right held", "#8fb3e8"),
               (False, True): ("right tip slides, left held", "#f2c36b"), (True, True): ("both tips slide", "#9fd89f")}


#: The two maps: (x label, y label, the diagonal means equal friction).
FRICTION_AXES = (r"$\mu_i$ at the left tip", r"$\mu_i$ at the right tip", True)
OFFSET_AXES = (r"offset of the shell's axis / $R$", r"$\mu_i^{\mathrm{right}} - \mu_i^{\mathrm{left}}$", False)


def asymmetry_figure(points, *, title: str = "", axes=FRICTION_AXES) -> Figure:
    """``points``: (x, y, left outcome, right outcome, rolling) per run, over ``axes`` (``FRICTION_AXES``:
    the two tips' μ_i; ``OFFSET_AXES``: the offset and Δμ_i); outcomes are ``inward``, ``outward`` or
    ``held``.  Rolling runs are ringed."""
    xlabel, ylabel, diagonal = axes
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
    if diagonal and points:
        values = [p[0] for p in points] + [p[1] for p in points]
        low, high = min(values), max(values)
        pad = 0.08 * (high - low or 1.0)
        ax.plot([low - pad, high + pad], [low - pad, high + pad], color="0.5", linestyle="--", linewidth=0.8, zorder=1)
        ax.set_xlim(low - pad, high + pad)
        ax.set_ylim(low - pad, high + pad)
        ax.set_aspect("equal")
    elif points:
        for index, set_limits in ((0, ax.set_xlim), (1, ax.set_ylim)):
            low, high = min(p[index] for p in points), max(p[index] for p in points)
            pad = 0.12 * (high - low or 1.0)
            set_limits(low - pad, high + pad)
        ax.axhline(0, color="0.5", linestyle="--", linewidth=0.8, zorder=1)
        ax.axvline(0, color="0.5", linestyle=":", linewidth=0.8, zorder=1)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title, fontsize=10)
    handles = [Line2D([], [], marker="s", color=c, markeredgecolor="k", linestyle="none", markersize=10, label=lab)
               for lab, c in _CATEGORIES.values()]
    handles += [Line2D([], [], marker="o", markerfacecolor="none", markeredgecolor="k", linestyle="none",
                       markersize=12, label="the shell rolls (> 1°)"),
                Line2D([], [], color="0.5", linestyle="--", label="equal friction"),
                *([] if diagonal else [Line2D([], [], color="0.5", linestyle=":", label="aligned")]),
                Line2D([], [], linestyle="none", label="symbols: left, right tip (→ out, ← in, · held)")]
    fig.legend(handles=handles, loc="outside right upper", fontsize=7, frameon=False)
    return fig
