"""The snap-fit's curves: the insertion force over the push, and the extraction force over the hook's travel."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from ..analysis.insertion import EXTRACTION_SMOOTHING, hann_smoothed, pull_out_end, pull_reference


def insertion_figure(result) -> Figure:
    """One run until the snap: F(ε) on the way in, the snap marked, and (if it was pulled out) F(travel) on the
    way out, with the ratio of the two peaks."""
    full = result.to_dict()
    record = full["insertion"]
    p = result.params
    extraction = result.insertion.extraction
    fig = Figure(figsize=(10.0 if extraction is not None else 6.4, 4.4), layout="constrained")
    axes = fig.subplots(1, 2 if extraction is not None else 1, squeeze=False)[0]
    curve = result.curve
    ax = axes[0]
    ax.plot(curve.eps, curve.force, color="C0", linewidth=1.2, label="insertion force")
    path_in = (result.theory.quasistatic if result.theory is not None else None) or {}
    if "eps" in path_in and result.theory.insertion is not None:
        ax.plot(path_in["eps"], path_in["force"], color="k", linestyle="--", linewidth=1.0,
                label=rf"quasi-static path (peak {result.theory.insertion['peak_force']:.3g})")
    if record["peak_force"] is not None:
        ax.plot([record["peak_eps"]], [record["peak_force"]], "v", color="C0", markersize=7,
                label=rf"peak {record['peak_force']:.3g} $B/R^2$ at $\varepsilon$ = {record['peak_eps']:.3g}")
    if record["snap_eps"] is not None:
        how = "passed the mouth" if record["snap_during_push"] else "indenter withdrawn, snapped in"
        ax.axvline(record["snap_eps"], color="C3", linestyle="--", linewidth=1.0, label=f"{how} ($\\varepsilon$ = "
                   f"{record['snap_eps']:.3g})")
    ax.set_xlabel(r"$\varepsilon = \Delta_y / R$")
    ax.set_ylabel(r"$F_y R^2 / B$")
    ax.set_title(f"in: work {record['work']:.3g} $B/R$, {result.status.value.replace('_', ' ')}", fontsize=9)
    ax.legend(fontsize=7, loc="best", frameon=False)
    if extraction is not None:
        out = record["extraction"]
        ax = axes[1]
        ax.plot(extraction.travel, extraction.force, color="C2", linewidth=0.6, alpha=0.45, label="pull on the hook")
        if out["smoothed_peak_force"] is not None:
            ax.plot(extraction.travel, hann_smoothed(extraction.travel, extraction.force, EXTRACTION_SMOOTHING),
                    color="C2", linewidth=1.4, label=f"smoothed (Hann, {EXTRACTION_SMOOTHING:g} R)")
            ratio = f", {out['ratio']:.3g}× the insertion's" if out["ratio"] is not None else ""
            ax.plot([out["smoothed_peak_travel"]], [out["smoothed_peak_force"]], "^", color="C2", markersize=7,
                    label=rf"peak {out['smoothed_peak_force']:.3g} $B/R^2${ratio}")
        # the path from the rest the run came to: the cavity's bottom, or the corners
        rest, path = pull_reference(full)
        if path is not None and path.get("peak_force") is not None:
            where = " from the corners" if rest == "corners" else ""
            ax.plot(path["travel"], path["hook_force"], color="k", linestyle="--", linewidth=1.0,
                    label=rf"quasi-static path{where} (peak {path['peak_force']:.3g})")
        lock = (full["theory"].get("extraction") or {}).get("lock") or {}
        if not out["extracted"] and lock.get("peak_force") is not None:   # a jam: the lock of a tip left behind
            ax.plot(lock["travel"], lock["hook_force"], color="k", linestyle=":", linewidth=1.2,
                    label=f"lock of a tip left behind (peak {lock['peak_force']:.3g})")
        ax.axhline(0.0, color="0.6", linewidth=0.6)
        ax.set_xlabel(r"hook travel / $R$")
        ax.set_ylabel(r"$F_y R^2 / B$ (up, on the shell)")
        ax.set_title("out: " + pull_out_end(out), fontsize=9)
        ax.legend(fontsize=7, loc="best", frameon=False)
    fig.suptitle(rf"$\Phi/\pi={p.opening.phi_over_pi:.3g}$, $\Psi/\pi={p.opening.psi_over_pi:.3g}$, "
                 rf"$\mu_i={p.friction.mu_i:g}$, $\mu_e={p.friction.mu_e:g}$, cavity $R_h={p.scenario.cavity_radius:g}R$",
                 fontsize=10)
    return fig


def extraction_ratio_figure(rows) -> Figure:
    """``rows``: (Ψ/π, μ_e, ratio, extracted, the quasi-static paths' ratio[, the lock's ratio]) per run: the
    extraction's peak over the insertion's against μ_e, one line per Ψ, the paths' ratio dashed beside it, and a
    star where a slow pull may lock (the lock's peak over the insertion path's); runs whose shell was held by the
    hole are hollow (their ratio is a lower bound)."""
    fig = Figure(figsize=(6.4, 4.4), layout="constrained")
    ax = fig.add_subplot()
    rows = [tuple(r) + (None,) * (6 - len(r)) for r in rows]
    locks = False
    for k, psi in enumerate(sorted({r[0] for r in rows})):
        points = sorted((mu, ratio, out) for p, mu, ratio, out, _, _ in rows if p == psi and ratio is not None)
        paths = sorted((mu, theory) for p, mu, _, _, theory, _ in rows if p == psi and theory is not None)
        locked = sorted((mu, lock) for p, mu, _, _, _, lock in rows if p == psi and lock is not None)
        if locked:
            locks = True
            ax.scatter(*zip(*locked), color=f"C{k}", marker="*", s=90, zorder=4)
        if paths:
            ax.plot(*zip(*paths), color=f"C{k}", linewidth=1.0, linestyle="--", marker="x", markersize=5,
                    label=rf"$\Psi/\pi$ = {psi:g}, quasi-static paths")
        if not points:
            continue
        mu, ratio, out = (np.array(v) for v in zip(*points))
        ax.plot(mu, ratio, color=f"C{k}", linewidth=1.0, label=rf"$\Psi/\pi$ = {psi:g}, simulated")
        ax.scatter(mu, ratio, color=[f"C{k}" if o else "white" for o in out], edgecolors=f"C{k}", zorder=3, s=36)
    ax.axhline(1.0, color="0.5", linestyle="--", linewidth=0.8, label="out as hard as in")
    ax.scatter([], [], color="white", edgecolors="k", label="held by the hole (ratio at least this)")
    if locks:
        ax.scatter([], [], color="k", marker="*", s=90, label="a slow pull may lock: the lock's peak")
    ax.set_xlabel(r"$\mu_e$ at the hole")
    ax.set_ylabel("extraction peak / insertion peak")
    ax.set_yscale("log")
    fig.legend(loc="outside right upper", fontsize=7, frameon=False)
    return fig
