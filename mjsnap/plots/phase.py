"""Phase maps: the linear theory, the elastica, and simulated modes over them."""

from __future__ import annotations

import numpy as np
from matplotlib.colors import BoundaryNorm, ListedColormap
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from ..theory.phase import EDGE_OUTWARD_CODE, ElasticaPhaseMap, LinearPhaseMap, phase_boundaries

#: The paper's colours: Folding blue, Pinning red, Unfolding green.
MODE_COLOURS = {0: "#8fb3e8", 1: "#f0a0a0", 2: "#9fd89f"}
MODE_NAMES = {0: "Folding", 1: "Pinning", 2: "Unfolding"}
#: Line styles of the paper's Fig. 3a, plus the boundary the paper does not draw.
BOUNDARY_STYLES = {
    "tip-inward": dict(color="k", linestyle="-", linewidth=1.6),
    "tip-outward": dict(color="k", linestyle="-.", linewidth=1.6),
    "edge-inward": dict(color="k", linestyle=":", linewidth=2.0),
    "edge-outward": dict(color="#7a3da8", linestyle="--", linewidth=1.4),
}
BOUNDARY_LABELS = {
    "tip-inward": r"$\eta_i=+\mu_i$ (tip closes)",
    "tip-outward": r"$\eta_i=-\mu_i$ (tip opens)",
    "edge-inward": r"$\eta_e=+\mu_e$ (into hole)",
    "edge-outward": r"$\eta_e=-\mu_e$ (out of hole; not in paper)",
}

_MODE_CMAP = ListedColormap([MODE_COLOURS[0], MODE_COLOURS[1], MODE_COLOURS[2]])
_MODE_NORM = BoundaryNorm([-0.5, 0.5, 1.5, 2.5], 3)


def _draw_linear_phase(ax, phase_map: LinearPhaseMap, *, edge_outward: bool = True, legend: bool = True) -> None:
    ax.pcolormesh(phase_map.psi, phase_map.phi, np.ma.masked_invalid(phase_map.mode.astype(float)),
                  cmap=_MODE_CMAP, norm=_MODE_NORM, shading="nearest", rasterized=True)
    if edge_outward:
        ax.contourf(phase_map.psi, phase_map.phi, phase_map.edge_outward.astype(float), levels=[0.5, 1.5],
                    colors="none", hatches=["///"])
    for boundary in phase_boundaries(phase_map):
        if boundary.name == "edge-outward" and not edge_outward:
            continue
        for line in boundary.lines:
            ax.plot(line[:, 0], line[:, 1], **BOUNDARY_STYLES[boundary.name])
    ax.set_xlim(phase_map.psi[0], phase_map.psi[-1])
    ax.set_ylim(phase_map.phi[0], phase_map.phi[-1])
    ax.set_xlabel(r"$\tilde\Psi=\Psi/\pi$")
    ax.set_ylabel(r"$\tilde\Phi=\Phi/\pi$")
    if legend:
        handles = [Patch(facecolor=MODE_COLOURS[c], label=MODE_NAMES[c]) for c in (0, 1, 2)]
        handles += [Line2D([], [], label=BOUNDARY_LABELS[name], **style) for name, style in BOUNDARY_STYLES.items()
                    if edge_outward or name != "edge-outward"]
        if edge_outward:
            handles.append(Patch(facecolor="none", edgecolor="k", hatch="///", label=r"corner needs $|\eta_e|>\mu_e$ outward"))
        ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=7, borderaxespad=0.0)


def linear_phase_figure(phase_map: LinearPhaseMap) -> Figure:
    """Fig. 3a's background: the linear theory's modes and boundaries."""
    fig = Figure(figsize=(8.2, 5.0), layout="constrained")
    ax = fig.add_subplot()
    _draw_linear_phase(ax, phase_map)
    ax.set_title(rf"Linear theory, $\mu_i={phase_map.mu_i:g}$, $\mu_e={phase_map.mu_e:g}$")
    return fig


def ratio_surfaces_figure(phase_map: LinearPhaseMap) -> Figure:
    """Fig. 4a, b: the surfaces η_i and η_e over (Ψ̃, Φ̃), with their thresholds ±μ as lines.

    The paper draws the thresholds as planes; translucent planes hide the lines where the surface
    crosses them, so the crossings are drawn on the surface and again on the floor, and each
    threshold level is a line on the back walls.  Values beyond the z range are held at its edge.
    """
    fig = Figure(figsize=(11.0, 5.2), layout="constrained")
    psi, phi = np.meshgrid(phase_map.psi, phase_map.phi)
    panels = (
        (r"$\eta_i=f_{Lx}/f_{Ly}$", phase_map.eta_i, (phase_map.mu_i, -phase_map.mu_i), "(a)", (-1.0, 1.0)),
        (r"$\eta_e=f_{c,t}/f_{c,n}$", phase_map.eta_e, (phase_map.mu_e, -phase_map.mu_e), "(b)", (-3.0, 1.5)),
    )
    for k, (label, field, planes, tag, clip) in enumerate(panels, start=1):
        # computed_zorder off: the threshold lines are drawn over the surface they lie on, not hidden in it
        ax = fig.add_subplot(1, 2, k, projection="3d", computed_zorder=False)
        shown = np.clip(field, *clip)
        ax.plot_surface(psi, phi, shown, cmap="viridis", linewidth=0, antialiased=True, alpha=0.9, zorder=1)
        for level, colour in zip(planes, ("tab:red", "tab:orange")):
            ax.contour(psi, phi, field, levels=[level], colors=colour, linewidths=2.4, zorder=3)  # on the surface
            ax.contour(psi, phi, field, levels=[level], colors=colour, linewidths=1.4, offset=clip[0],
                       zorder=0)                                                                   # on the floor
            ax.plot([psi.min(), psi.max()], [phi.max()] * 2, [level] * 2, color=colour, linewidth=1.0,
                    linestyle="--")
        ax.set_xlabel(r"$\tilde\Psi$")
        ax.set_ylabel(r"$\tilde\Phi$")
        ax.zaxis.set_rotate_label(False)   # matplotlib turns it with the view: at this azimuth it read upside down
        ax.set_zlabel(label, labelpad=10, rotation=90)
        ax.set_zlim(*clip)
        ax.set_box_aspect(None, zoom=0.82)   # room for the z label inside the figure
        sign = "+" if planes[0] >= 0 else ""
        ax.set_title(f"{tag} {label}; red {sign}{planes[0]:g}, orange {planes[1]:g}", fontsize=9)
        ax.view_init(elev=24, azim=-130)
    return fig


def friction_panels_figure(phase_maps: list[LinearPhaseMap]) -> Figure:
    """Fig. 4c–e: linear phase diagrams for several (μ_i, μ_e)."""
    fig = Figure(figsize=(4.0 * len(phase_maps) + 2.4, 4.2), layout="constrained")
    for k, phase_map in enumerate(phase_maps):
        ax = fig.add_subplot(1, len(phase_maps), k + 1)
        _draw_linear_phase(ax, phase_map, edge_outward=False, legend=(k == 0))
        ax.set_title(f"({'cdefgh'[k]}) $\\mu_i={phase_map.mu_i:g}$, $\\mu_e={phase_map.mu_e:g}$")
    return fig


def elastica_phase_figure(nonlinear: ElasticaPhaseMap, linear: LinearPhaseMap) -> Figure:
    """Beyond the paper: the elastica's first slip up to eps_max, over the linear boundaries."""
    fig = Figure(figsize=(9.0, 5.2), layout="constrained")
    ax = fig.add_subplot()
    colours = ["#dddddd", MODE_COLOURS[0], MODE_COLOURS[1], MODE_COLOURS[2], "#c9a6e4"]
    cmap = ListedColormap(colours)
    norm = BoundaryNorm([-1.5, -0.5, 0.5, 1.5, 2.5, 3.5], 5)
    # Cells underneath; each outcome's region contoured over them, so a coarse grid gives smooth
    # boundaries (half-way between cells) rather than stairs.
    ax.pcolormesh(nonlinear.psi, nonlinear.phi, nonlinear.code, cmap=cmap, norm=norm, shading="nearest",
                  rasterized=True)
    for code, colour in zip(range(-1, 4), colours):
        inside = (nonlinear.code == code).astype(float)
        if inside.any() and not inside.all():
            ax.contourf(nonlinear.psi, nonlinear.phi, inside, levels=[0.5, 1.5], colors=[colour])
    delayed = np.isfinite(nonlinear.onset_eps) & (nonlinear.onset_eps > 0)
    if delayed.any():
        psi, phi = np.meshgrid(nonlinear.psi, nonlinear.phi)
        points = ax.scatter(psi[delayed], phi[delayed], c=nonlinear.onset_eps[delayed], cmap="magma_r",
                            vmin=0, vmax=nonlinear.eps_max, s=18, edgecolors="k", linewidths=0.3, zorder=3)
        fig.colorbar(points, ax=ax, label=r"slip onset $\varepsilon^*$ (where $>0$)", shrink=0.8)
    for boundary in phase_boundaries(linear):
        for line in boundary.lines:
            ax.plot(line[:, 0], line[:, 1], **BOUNDARY_STYLES[boundary.name])
    handles = [Patch(facecolor=colours[c + 1], label=name) for c, name in
               ((0, "Folding"), (1, "Pinning to " + rf"$\varepsilon={nonlinear.eps_max:g}$"), (2, "Unfolding"),
                (EDGE_OUTWARD_CODE, "corner slips out first"))]
    handles += [Line2D([], [], label="linear: " + BOUNDARY_LABELS[n], **s) for n, s in BOUNDARY_STYLES.items()]
    fig.legend(handles=handles, loc="outside right upper", fontsize=7, frameon=False)
    ax.set_xlim(linear.psi[0], linear.psi[-1])
    ax.set_ylim(linear.phi[0], linear.phi[-1])
    ax.set_xlabel(r"$\tilde\Psi=\Psi/\pi$")
    ax.set_ylabel(r"$\tilde\Phi=\Phi/\pi$")
    ax.set_title(rf"Nonlinear elastica first slip, $\mu_i={nonlinear.mu_i:g}$, $\mu_e={nonlinear.mu_e:g}$")
    return fig


# ----------------------------------------------------------------------------- sweeps over theory

#: Simulated modes as open symbols (the paper's Fig. 3a), plus the two outcomes the paper has not.
SIM_MARKERS = {
    "folding": dict(marker="v", color="#1f4fa8"),
    "pinning": dict(marker="o", color="#b22222"),
    "unfolding": dict(marker="^", color="#1e7a1e"),
    "edge-outward": dict(marker="s", color="#7a3da8"),
    "diverged": dict(marker="x", color="k"),
}


def _draw_sim_points(ax, points, *, size: float = 34.0) -> None:
    for mode, style in SIM_MARKERS.items():
        chosen = [p for p in points if p.sim == mode]
        if not chosen:
            continue
        # open symbols for the modes; "x" is a line marker, coloured by c (an edgecolor would be ignored, with a warning)
        colours = dict(c=style["color"]) if mode == "diverged" else dict(facecolors="none", edgecolors=style["color"])
        # clip_on off: a point on the grid's edge is drawn whole, not cut by the axes
        ax.scatter([p.psi for p in chosen], [p.phi for p in chosen], s=size, marker=style["marker"], linewidths=1.4,
                   label=f"simulation: {mode}", zorder=4, clip_on=False, **colours)
    wrong = [p for p in points if p.sim != p.linear]
    if wrong:
        ax.scatter([p.psi for p in wrong], [p.phi for p in wrong], s=size * 3.2, marker="o", facecolors="none",
                   edgecolors="k", linewidths=0.6, linestyle=":", label="differs from the paper's rule", zorder=3,
                   clip_on=False)


def _panel_handles(axes) -> list:
    """The legend handles of all ``axes``, each label once, in the order they first appear."""
    seen: dict[str, object] = {}
    for ax in axes:
        for handle, label in zip(*ax.get_legend_handles_labels()):
            seen.setdefault(label, handle)
    # the simulated modes together, then the rest (a mode met first in a later panel would come after them)
    return sorted(seen.values(), key=lambda handle: not handle.get_label().startswith("simulation:"))


def sim_phase_figure(panels: list[tuple[LinearPhaseMap, list]], *, title: str = "") -> Figure:
    """Fig. 3a style: the linear theory as background and boundaries, simulated modes as symbols.

    ``panels``: (linear phase map, point comparisons at that map's μ_i, μ_e) per panel.
    """
    count = len(panels)
    fig = Figure(figsize=(4.6 * count + 3.2, 4.8), layout="constrained")
    for k, (phase_map, points) in enumerate(panels):
        ax = fig.add_subplot(1, count, k + 1)
        _draw_linear_phase(ax, phase_map, legend=False)
        _draw_sim_points(ax, points)
        ax.set_title(rf"$\mu_i={phase_map.mu_i:g}$, $\mu_e={phase_map.mu_e:g}$", fontsize=10)
        if k == count - 1:
            handles = _panel_handles(fig.axes)   # every panel's symbols: a mode may appear in one panel only
            handles += [Patch(facecolor=MODE_COLOURS[c], label=f"linear theory: {MODE_NAMES[c]}") for c in (0, 1, 2)]
            handles += [Line2D([], [], label=BOUNDARY_LABELS[n], **s) for n, s in BOUNDARY_STYLES.items()]
            handles.append(Patch(facecolor="none", edgecolor="k", hatch="///",
                                 label=r"corner needs $|\eta_e|>\mu_e$ outward"))
            ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=7, borderaxespad=0.0)
    if title:
        fig.suptitle(title, fontsize=10)
    return fig


def arch_phase_figure(phi_over_pi: np.ndarray, mu: np.ndarray, eta_i: np.ndarray, *, phi_c: float, mu_c: float,
                      published: tuple[float, float], points=()) -> Figure:
    """The arch on a substrate: where its ends slide inward, outward, or hold, over (Φ, μ).

    ``eta_i`` is the linear theory's η_i at each Φ; ``phi_c`` (over π) and ``mu_c`` its thresholds,
    ``published`` Yoshida & Wada's (Φ_c over π, μ_c); ``points`` simulated (phi, mu, mode) to overlay.
    """
    fig = Figure(figsize=(7.6, 4.6), layout="constrained")
    ax = fig.add_subplot()
    need = eta_i[None, :]
    code = np.where(need > mu[:, None], 0, np.where(need < -mu[:, None], 2, 1))
    ax.pcolormesh(phi_over_pi, mu, code, cmap=_MODE_CMAP, norm=_MODE_NORM, shading="nearest", rasterized=True)
    ax.plot(phi_over_pi, np.abs(eta_i), color="k", linewidth=1.4)
    ax.axvline(phi_c, color="k", linestyle="--", linewidth=1.0)
    ax.axhline(mu_c, color="k", linestyle=":", linewidth=1.2)
    ax.plot([published[0]], [published[1]], "D", color="#7a3da8", markersize=7, zorder=4)
    markers = {"inward": "v", "held": "o", "outward": "^"}
    for mode, marker in markers.items():
        chosen = [(p, m) for p, m, seen in points if seen == mode]
        if chosen:
            ax.scatter(*zip(*chosen), marker=marker, facecolors="none", edgecolors="k", s=50, linewidths=1.3, zorder=5)
    ax.set_xlim(phi_over_pi[0], phi_over_pi[-1])
    ax.set_ylim(mu[0], mu[-1])
    ax.set_xlabel(r"$\Phi/\pi$ (arch half opening angle)")
    ax.set_ylabel(r"substrate friction $\mu$")
    ax.set_title("Arch on a frictional substrate: the ends' first slip (linear theory)", fontsize=10)
    handles = [Patch(facecolor=MODE_COLOURS[0], label="ends slide inward"),
               Patch(facecolor=MODE_COLOURS[1], label="ends held"),
               Patch(facecolor=MODE_COLOURS[2], label="ends slide outward"),
               Line2D([], [], color="k", linewidth=1.4, label=r"$\mu=|\eta_i|$"),
               Line2D([], [], color="k", linestyle="--", label=rf"$\Phi_c={phi_c * 180:.1f}^\circ$"),
               Line2D([], [], color="k", linestyle=":", label=rf"$\mu_c=4/(3\pi)={mu_c:.3f}$"),
               Line2D([], [], color="#7a3da8", marker="D", linestyle="none",
                      label=rf"published: ${published[0] * 180:.0f}^\circ$, ${published[1]:.3f}$")]
    handles += [Line2D([], [], color="k", marker=m, markerfacecolor="none", linestyle="none",
                       label=f"MuJoCo: {mode}") for mode, m in markers.items() if any(s == mode for *_, s in points)]
    fig.legend(handles=handles, loc="outside right upper", fontsize=7, frameon=False)
    return fig
