"""Figures of one run: the force curve and the shell's shapes.  Functions return figures; none saves."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from ..scenario import Circle, Rod, Scene, Slab

_CONTACT_COLOURS = {"tip-left": "#1f77b4", "tip-right": "#17becf", "edge-left": "#d62728", "edge-right": "#ff7f0e"}
#: Colours of any other contact role, in the order its first event appears.
_OTHER_COLOURS = ("#2ca02c", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22")
#: The min–max band is drawn when at least this share of the records is wider than the line.
BAND_SHOWN = 0.02
#: Markers of first slips that fall on the same point (the left and right contacts of a symmetric run at once):
#: each its own shape, so that the second does not hide the first.
_FIRST_SLIP_MARKERS = ("x", "+", "1", "2", "3", "4")


def force_curve_figure(eps, force, events, *, linear_slope: float | None = None,
                       elastica: tuple[np.ndarray, np.ndarray] | None = None,
                       quasistatic: tuple[np.ndarray, np.ndarray] | None = None,
                       band: tuple[np.ndarray, np.ndarray] | None = None, force_unit_N: float | None = None,
                       title: str = "", path_events: list[tuple[float, str]] = ()) -> Figure:
    """F_y(ε) with × at each contact's first slip and the linear slope dashed (the paper's Fig. 2).

    Every later slip is a tick on a rug along the bottom, in its contact's colour, so that
    thirty events of a stick-slip run stay visible without hiding the curve.  The legend sits
    below the axes, off the data.

    ``events`` are (eps, contact name, direction) tuples; ``elastica`` is the
    pinned elastica's (ε, F), ``quasistatic`` the quasi-static path with sliding contacts;
    ``band`` the (min, max) of F within each record interval, drawn where it is wider than the line;
    ``path_events`` the quasi-static path's (ε, kind) where it snaps or turns singular (a bifurcation, a limit): a
    vertical line each, where the simulation should drop or leave the symmetric path.
    """
    fig = Figure(figsize=(6.0, 4.8), layout="constrained")
    ax = fig.add_subplot()
    if band is not None and len(eps):
        low, high = band
        wide = (high - low) > 0.004 * max(float(np.nanmax(force)), 1e-9)   # wider than the line (≈ 0.4 % of the axis)
        if wide.mean() >= BAND_SHOWN:   # a few slivers are not a band anyone sees: no legend entry for them
            ax.fill_between(eps, low, high, where=wide, color="0.75", linewidth=0, label="min–max in each record")
    ax.plot(eps, force, color="k", linewidth=1.6, label="MuJoCo (mean over each record)" if band is not None else "MuJoCo")
    if quasistatic is not None:
        ax.plot(*quasistatic, color="tab:red", linestyle="-.", linewidth=1.3, label="quasi-static, sliding contacts")
    if elastica is not None:
        ax.plot(*elastica, color="0.5", linestyle=":", linewidth=1.4, label="elastica, pinned contacts")
    if linear_slope is not None:
        ax.plot(eps, linear_slope * np.asarray(eps), color="k", linestyle="--", linewidth=1.0,
                label=f"linear theory, slope {linear_slope:.3g}")
    _draw_slips(ax, eps, force, events)
    for kind in dict.fromkeys(kind for _, kind in path_events):   # one legend entry a kind, in order of appearance
        for k, (where, _) in enumerate(e for e in path_events if e[1] == kind):
            ax.axvline(where, color="tab:red", linestyle=":", linewidth=1.0, label=f"quasi-static {kind}" if k == 0 else None)
    ax.set_xlabel(r"$\varepsilon=\Delta_y/R$")
    ax.set_ylabel(r"$F_y R^2/B$")
    top = max(float(np.nanmax(force)) if len(force) else 1.0, 1e-9) * 1.15
    ax.set_ylim(min(0.0, float(np.nanmin(force))) if len(force) else 0.0, top)
    ax.set_xlim(0, max(float(eps[-1]), 1e-3) if len(eps) else 1)
    if force_unit_N:
        right = ax.secondary_yaxis("right", functions=(lambda f: f * force_unit_N, lambda n: n / force_unit_N))
        right.set_ylabel(r"$F_y$ [N]")
    fig.legend(*ax.get_legend_handles_labels(), loc="outside lower center", ncols=2, fontsize=7, frameon=False)
    ax.set_title(title, fontsize=9)
    return fig


def _contact_colour(contact: str, order: list[str]) -> str:
    if contact in _CONTACT_COLOURS:
        return _CONTACT_COLOURS[contact]
    return _OTHER_COLOURS[order.index(contact) % len(_OTHER_COLOURS)]


def _draw_slips(ax, eps, force, events) -> None:
    """× at each contact's first slip (labelled); a rug tick at the bottom for every slip, first ones included."""
    from matplotlib.transforms import blended_transform_factory

    rug = blended_transform_factory(ax.transData, ax.transAxes)   # x in ε, y in axes fraction
    order: list[str] = []
    placed: list[float] = []   # the ε of each first-slip marker so far
    for e, contact, direction, *censored in events:
        if contact not in order:
            order.append(contact)
            colour = _contact_colour(contact, order)
            at = rf"$\varepsilon\leq{e:.2f}$" if censored and censored[0] else rf"$\varepsilon={e:.3f}$"
            marker = _FIRST_SLIP_MARKERS[sum(abs(e - p) < 1e-9 for p in placed) % len(_FIRST_SLIP_MARKERS)]
            placed.append(e)
            ax.plot(e, np.interp(e, eps, force), marker, color=colour, markersize=10, mew=2,
                    label=f"first slip: {contact} {direction} ({at})")
        ax.plot([e, e], [0.0, 0.035], color=_contact_colour(contact, order), linewidth=1.0, transform=rug,
                solid_capstyle="butt")
    if len(events) > len(order):
        ax.plot([], [], color="0.3", linewidth=1.0, label=f"ticks: all {len(events)} slip events")


def shapes_figure(vertices: np.ndarray, eps: np.ndarray, scene: Scene, *, title: str = "", count: int = 6,
                  at_rest: np.ndarray | None = None) -> Figure:
    """Shell centrelines at ``count`` ε over the obstacles (the paper's Fig. 1b-d); lengths in units of R.

    Fixed primitives are drawn as they are, moving ones by their face at each ε (dashed), and the
    scene's walls filled behind.
    """
    from matplotlib import colormaps

    fig = Figure(figsize=(6.4, 5.0), layout="constrained")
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
    draw_fixed_obstacles(ax, scene)
    if at_rest is not None:   # a run until the snap: where the shell came to rest once the indenter withdrew
        ax.plot(at_rest[:, 0], at_rest[:, 1], color="k", linestyle=":", linewidth=1.6, label="at rest, indenter withdrawn")
    ax.set_xlim(-1.05 * x_extent, 1.05 * x_extent)
    ax.autoscale_view(scalex=False)
    ax.set_aspect("equal")
    ax.set_xlabel("x / R")
    ax.set_ylabel("y / R")
    ax.set_title(title, fontsize=9)
    if faces:
        ax.plot([], [], color="0.4", linewidth=0.8, linestyle="--", label="indenter face")
    fig.legend(*ax.get_legend_handles_labels(), loc="outside lower center", ncols=3, fontsize=7, frameon=False)
    return fig


def draw_fixed_obstacles(ax, scene: Scene) -> None:
    """The scene's fixed obstacles as the shapes figure and the movie show them: the walls filled behind, the
    plates, the cavity's wall as a dark line, and the corner pins marked at a size one can see (each labelled
    once, for a legend)."""
    from matplotlib.patches import Circle as CirclePatch
    from matplotlib.patches import Polygon, Rectangle

    pins = [p for p in scene.fixed if isinstance(p, Circle)]
    for primitive in pins:
        ax.add_patch(CirclePatch(primitive.centre, primitive.radius, color="0.3"))
    if pins:   # a pin of r = 0.005 R is below a pixel: mark where it is, at a size one can see
        ax.plot([p.centre[0] for p in pins], [p.centre[1] for p in pins], "o", markersize=5, color="k",
                markerfacecolor="white", markeredgewidth=1.2, zorder=5,
                label=f"corner pin (r = {pins[0].radius:g} R, marked enlarged)")
    rods = [p for p in scene.fixed if isinstance(p, Rod)]
    for rank, rod in enumerate(rods):   # the cavity's wall: a dark line, so the hole reads apart from the plate
        ax.plot(*zip(rod.start, rod.end), color="0.15", linewidth=1.2, solid_capstyle="round", zorder=1,
                label="cavity wall" if rank == 0 else None)
    for primitive in scene.fixed:
        if isinstance(primitive, Slab):
            (x, y), (hx, hy) = primitive.centre, primitive.half_size
            ax.add_patch(Rectangle((x - hx, y - hy), 2 * hx, 2 * hy, color="0.3"))
    for wall in scene.scenery:
        ax.add_patch(Polygon(wall.outline, closed=True, color=wall.colour[:3], zorder=0))


def run_title(result, *, friction: bool) -> str:
    """The run's set-up in the title: the hole's angles and friction, or the arch's Φ and substrate μ
    (its indenter's pins at Ψ_a and their μ are not the user's parameters)."""
    from ..analysis.result import mode_name

    p = result.params
    mode = mode_name(result.mode, p.scenario.setup)
    if p.scenario.setup == "arch":
        return rf"arch, $\Phi/\pi={p.opening.phi_over_pi:.3g}$" + (rf", $\mu={p.friction.mu_i:g}$" if friction else "") + \
            f": {mode}"
    return (rf"$\Phi/\pi={p.opening.phi_over_pi:.3g}$, $\Psi/\pi={p.opening.psi_over_pi:.3g}$"
            + (rf", $\mu_i={p.friction.mu_i:g}$, $\mu_e={p.friction.mu_e:g}$" if friction else "") + f": {mode}")


def run_force_figure(result) -> Figure:
    """One run's force curve beside the linear slope and the pinned elastica."""
    p = result.params
    path = result.theory.path
    events = [(e.eps, e.contact, e.direction, e.censored) for e in result.events]
    title = run_title(result, friction=True)
    sliding = result.theory.quasistatic
    curve = result.curve
    band = (curve.force_min, curve.force_max) if curve.force_min is not None else None
    singular = [] if sliding is None else [(e["eps"], e["kind"]) for e in sliding["events"]
                                            if e["kind"] in ("snap", "bifurcation", "limit")]
    return force_curve_figure(curve.eps, curve.force, events, linear_slope=result.theory.force_slope,
                              elastica=None if path is None else (path.eps, path.force),
                              quasistatic=None if sliding is None else (sliding["eps"], sliding["force"]),
                              band=band, force_unit_N=p.material.force_unit, title=title, path_events=singular)


def run_shapes_figure(result, scene: Scene) -> Figure:
    """One run's shapes over the obstacles of ``scene``."""
    title = run_title(result, friction=False)
    at_rest = result.insertion.final_vertices if result.insertion is not None else None
    return shapes_figure(result.curve.vertices, result.curve.eps, scene, title=title, at_rest=at_rest)
