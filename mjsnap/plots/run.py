"""Figures of one run: the force curve and the shell's shapes.  Functions return figures; none saves."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from ..scenario import Circle, Scene, Slab

_CONTACT_COLOURS = {"tip-left": "#1f77b4", "tip-right": "#17becf", "edge-left": "#d62728", "edge-right": "#ff7f0e"}
#: Colours of any other contact role, in the order its first event appears.
_OTHER_COLOURS = ("#2ca02c", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22")


def force_curve_figure(eps, force, events, *, linear_slope: float | None = None,
                       elastica: tuple[np.ndarray, np.ndarray] | None = None,
                       quasistatic: tuple[np.ndarray, np.ndarray] | None = None,
                       band: tuple[np.ndarray, np.ndarray] | None = None, force_unit_N: float | None = None,
                       title: str = "") -> Figure:
    """F_y(ε) with × at each contact's first slip and the linear slope dashed (the paper's Fig. 2).

    ``events`` are (eps, contact name, direction) tuples; ``elastica`` is the
    pinned elastica's (ε, F), ``quasistatic`` the quasi-static path with sliding contacts;
    ``band`` the (min, max) of F within each record interval, drawn where it is wider than the line.
    """
    fig = Figure(figsize=(6.0, 4.2), layout="constrained")
    ax = fig.add_subplot()
    if band is not None and len(eps):
        low, high = band
        wide = (high - low) > 0.004 * max(float(np.nanmax(force)), 1e-9)   # wider than the line (≈ 0.4 % of the axis)
        if wide.any():
            ax.fill_between(eps, low, high, where=wide, color="0.75", linewidth=0, label="min–max in each record")
    ax.plot(eps, force, color="k", linewidth=1.6, label="MuJoCo (mean over each record)" if band is not None else "MuJoCo")
    if quasistatic is not None:
        ax.plot(*quasistatic, color="tab:red", linestyle="-.", linewidth=1.3, label="quasi-static, sliding contacts")
    if elastica is not None:
        ax.plot(*elastica, color="0.5", linestyle=":", linewidth=1.4, label="elastica, pinned contacts")
    if linear_slope is not None:
        ax.plot(eps, linear_slope * np.asarray(eps), color="k", linestyle="--", linewidth=1.0,
                label=f"linear theory, slope {linear_slope:.3g}")
    seen = set()
    for e, contact, direction, *censored in events:
        if contact in seen:
            continue
        seen.add(contact)
        colour = _CONTACT_COLOURS.get(contact) or _OTHER_COLOURS[(len(seen) - 1) % len(_OTHER_COLOURS)]
        at = f"ε ≤ {e:.2f}" if censored and censored[0] else f"ε = {e:.3f}"
        ax.plot(e, np.interp(e, eps, force), "x", color=colour, markersize=10, mew=2,
                label=f"{contact} slips {direction} ({at})")
    ax.set_xlabel(r"$\varepsilon=\Delta_y/R$")
    ax.set_ylabel(r"$F_y R^2/B$")
    top = max(float(np.nanmax(force)) if len(force) else 1.0, 1e-9) * 1.15
    ax.set_ylim(min(0.0, float(np.nanmin(force))) if len(force) else 0.0, top)
    ax.set_xlim(0, max(float(eps[-1]), 1e-3) if len(eps) else 1)
    if force_unit_N:
        right = ax.secondary_yaxis("right", functions=(lambda f: f * force_unit_N, lambda n: n / force_unit_N))
        right.set_ylabel(r"$F_y$ [N]")
    ax.legend(fontsize=7, loc="upper left")
    ax.set_title(title, fontsize=9)
    return fig


def shapes_figure(vertices: np.ndarray, eps: np.ndarray, scene: Scene, *, title: str = "", count: int = 6) -> Figure:
    """Shell centrelines at ``count`` ε over the obstacles (the paper's Fig. 1b-d); lengths in units of R.

    Fixed primitives are drawn as they are, moving ones by their face at each ε (dashed), and the
    scene's walls filled behind.
    """
    from matplotlib import colormaps
    from matplotlib.patches import Circle as CirclePatch
    from matplotlib.patches import Polygon, Rectangle

    fig = Figure(figsize=(6.0, 4.6), layout="constrained")
    ax = fig.add_subplot()
    picks = np.unique(np.linspace(0, len(eps) - 1, count).round().astype(int)) if len(eps) else []
    cmap = colormaps["viridis"]
    x_extent = float(np.nanmax(np.abs(vertices[..., 0]))) + 0.2 if len(eps) else 1.0
    faces = sorted({p.face for p in scene.moving if isinstance(p, Slab)})
    for rank, k in enumerate(picks):
        colour = cmap(rank / max(len(picks) - 1, 1))
        ax.plot(vertices[k, :, 0], vertices[k, :, 1], color=colour, linewidth=max(1.0, scene.capsule_radius * 72 * 2),
                label=f"ε = {eps[k]:.3f}")
        for face in faces:
            ax.plot([-x_extent, x_extent], [face - eps[k]] * 2, color=colour, linewidth=0.8, linestyle="--")
    for primitive in scene.fixed:
        if isinstance(primitive, Circle):
            ax.add_patch(CirclePatch(primitive.centre, primitive.radius, color="0.3"))
        elif isinstance(primitive, Slab):
            (x, y), (hx, hy) = primitive.centre, primitive.half_size
            ax.add_patch(Rectangle((x - hx, y - hy), 2 * hx, 2 * hy, color="0.3"))
    for wall in scene.scenery:
        ax.add_patch(Polygon(wall.outline, closed=True, color=wall.colour[:3], zorder=0))
    ax.set_xlim(-1.05 * x_extent, 1.05 * x_extent)
    ax.autoscale_view(scalex=False)
    ax.set_aspect("equal")
    ax.set_xlabel("x / R")
    ax.set_ylabel("y / R")
    ax.set_title(title + "  (dashed: indenter face)", fontsize=9)
    ax.legend(fontsize=7, loc="lower left")
    return fig


def run_force_figure(result) -> Figure:
    """One run's force curve beside the linear slope and the pinned elastica."""
    p = result.params
    path = result.theory.path
    events = [(e.eps, e.contact, e.direction, e.censored) for e in result.events]
    mode = result.mode.value if result.mode else None
    title = (f"Φ/π = {p.opening.phi_over_pi:.3g}, Ψ/π = {p.opening.psi_over_pi:.3g}, "
             f"μ_i = {p.friction.mu_i:g}, μ_e = {p.friction.mu_e:g}: {mode}")
    sliding = result.theory.quasistatic
    curve = result.curve
    band = (curve.force_min, curve.force_max) if curve.force_min is not None else None
    return force_curve_figure(curve.eps, curve.force, events, linear_slope=result.theory.force_slope,
                              elastica=None if path is None else (path.eps, path.force),
                              quasistatic=None if sliding is None else (sliding["eps"], sliding["force"]),
                              band=band, force_unit_N=p.material.force_unit, title=title)


def run_shapes_figure(result, scene: Scene) -> Figure:
    """One run's shapes over the obstacles of ``scene``."""
    p = result.params
    mode = result.mode.value if result.mode else None
    title = f"Φ/π = {p.opening.phi_over_pi:.3g}, Ψ/π = {p.opening.psi_over_pi:.3g}: {mode}"
    return shapes_figure(result.curve.vertices, result.curve.eps, scene, title=title)
