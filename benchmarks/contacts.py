"""Contacts that hold while they slide (issue 24, part 1): the corners' drop-outs, before and after.

    python benchmarks/contacts.py   # part 4's targets at the folding points: benchmarks/folding.py

MuJoCo's convex contact lifts a sliding contact by about 2 μ v t_c²/t_f (tests/test_contact_hover.py measures
the closed form); with the friction rows' time constant t_f equal to the normal rows' t_c = 2 dt (the model
before issue 24) that lift exceeded a loaded corner's penetration wherever a corner slid inward.  Prints, for
the hard cases (corners sliding inward at folding points, the insertion into the cavity) and for the model
before (t_f = 2 dt, impratio 1) and the shipped one (with dt/2, speed/2 and 2N):
- the share of records in which a corner that should carry load has zero normal force (target < 1 %);
- the largest min-max band of F within a record, over F, where F is at least a quarter of its peak (target < 5 %);
- the left/right asymmetry of the corners' normal forces (issue 25: < 2 % where the symmetric path is stable);
then the insertion's F across each link against the collision facets per link, a held corner's creep (below a
tenth of the corners' slip threshold), the post-slip deviation at the folding
points against the loading speed (the inertial ringing, part 4), and the cost of a run.
"""

from __future__ import annotations

import dataclasses
import statistics
import time

import numpy as np

from mjsnap.analysis.postslip import post_slip_figures
from mjsnap.engines.mujoco.layout import ModelLayout
from mjsnap.engines.mujoco.loop import SLIP_SPEED_FRACTION, simulate
from mjsnap.engines.mujoco.numerics import Numerics
from mjsnap.params import RunParams
from mjsnap.pipeline import run
from mjsnap.scenario import ContactKind, Friction, Material, Opening
from mjsnap.theory.quasistatic import follow_quasistatic

THIN = Material(thickness=0.05e-3)
BEFORE = Numerics(friction_timeconst=2 * Numerics().timestep, impratio=1.0, noslip_iterations=5, facets=1,
                  pin_surface="facets")
#: 0.4.0 before the arc meshes: the pins on three facets a link.
FACETS = Numerics(pin_surface="facets")
SHIPPED = Numerics()


def folding(phi, psi, mu, numerics=SHIPPED, speed=None, material=THIN):
    params = RunParams.of(Opening.from_over_pi(phi, psi), friction=Friction(mu, mu, None), material=material,
                          numerics=numerics)
    return params if speed is None else params.with_changes(loading=dataclasses.replace(params.loading, speed=speed))


def insertion(numerics=SHIPPED, speed=None):
    params = RunParams.of(Opening.from_over_pi(0.6, 0.35), friction=Friction(0.2, 0.2, None), until="snap",
                          cavity_radius=1.0, numerics=numerics).to_plate()
    return params if speed is None else params.with_changes(loading=dataclasses.replace(params.loading, speed=speed))


def variants(make) -> dict[str, RunParams]:
    return {"before": make(numerics=BEFORE), "facets": make(numerics=FACETS), "shipped": make(),
            "dt/2": make(numerics=dataclasses.replace(
        SHIPPED, timestep=SHIPPED.timestep / 2)), "speed/2": make(speed=0.5 * make().loading.speed),
        "2N": make(numerics=dataclasses.replace(SHIPPED, segments=2 * SHIPPED.segments))}


def contact_figures(params: RunParams) -> tuple[float, float, float, float]:
    """The corners' zero-force share, F's band within a record, the corners' left/right asymmetry, and the indenter's
    tips' zero-force share (over ε 0.05–0.3, or past 0.05 where F is a quarter of its peak or more: the corners'
    window takes only the records in which both tips press, so a tip's own drop-out is counted here)."""
    curve = simulate(params).curve
    tips = [k for k, role in enumerate(curve.roles) if role.kind is ContactKind.TIP]
    corners = [k for k, role in enumerate(curve.roles) if role.kind is ContactKind.EDGE]
    span = (curve.eps >= 0.05) & ((curve.eps <= 0.3) if params.scenario.until == "eps_max" else True)
    window = span if params.scenario.until == "eps_max" else span & (np.nan_to_num(curve.force)
                                                                     >= 0.25 * np.nanmax(curve.force))
    tips_dropped = float((curve.normal_force[window][:, tips] <= 0).mean())
    pressed = span & (curve.normal_force[:, tips].min(axis=1) > 0)
    fn = curve.normal_force[pressed][:, corners]
    dropped = float((fn <= 0).mean())
    # the band where F is a quarter of its peak or more: past the insertion's peak F falls to ~0, and a band over ~0 says nothing
    loaded = pressed & (curve.force >= 0.25 * np.nanmax(curve.force[pressed]))
    band = float(np.max((curve.force_max - curve.force_min)[loaded] / curve.force[loaded]))
    both = fn.min(axis=1) > 0
    asymmetry = float(np.median(np.abs(fn[both, 0] - fn[both, 1]) / fn[both].mean(axis=1))) if both.any() else np.nan
    return dropped, band, asymmetry, tips_dropped


def drop_outs() -> None:
    print("corners that should carry load: zero-force records, the band within a record, left/right asymmetry (median)")
    cases = {"(0.25, 0.85) mu 0.3, thin": lambda **k: folding(0.85, 0.25, 0.3, **k),
             "(0.35, 0.9) mu 0.2, thin": lambda **k: folding(0.9, 0.35, 0.2, **k),
             "insertion (0.35, 0.6)": insertion}
    for label, make in cases.items():
        for name, params in variants(make).items():
            dropped, band, asymmetry, tips = contact_figures(params)
            print(f"  {label:<28} {name:<8} zero {100 * dropped:5.1f} %  band max {100 * band:6.1f} %  "
                  f"asymmetry {100 * asymmetry:5.2f} %  tips' zero {100 * tips:5.1f} %", flush=True)


def facet_phase() -> None:
    """Where along its link the sliding corner is, against F/F_qs − 1: a chord's normal is off the smooth shell's by
    up to half the link's arc, so with one capsule a link F follows the corner across each link (issue 24)."""
    print("the insertion's F against where the corner is along its link (thin strip, (0.35, 0.6), kinetic off, "
          "speed 0.00375): mean F/F_qs - 1 in the link's inner, middle and outer fifths, and the predicted swing")
    for facets, surface in ((1, "facets"), (3, "facets"), (5, "facets"), (3, "arc")):
        params = insertion(numerics=dataclasses.replace(SHIPPED, facets=facets, pin_surface=surface), speed=0.00375)
        params = params.with_changes(material=THIN).to_plate()
        result = run(params)
        curve, path = result.curve, result.theory.quasistatic
        layout = ModelLayout.of(params)
        starts, arcs = layout.link_starts, np.asarray(layout.link_angles)
        right = [k for k, role in enumerate(curve.roles) if role.kind is ContactKind.EDGE][1]
        chosen = (curve.eps > 0.02) & (curve.eps < 0.4) & curve.active[:, right]
        s = np.abs(curve.arclength[chosen, right])
        k = np.searchsorted(starts, s, side="right") - 1
        phase = (s - starts[k]) / arcs[k]
        error = curve.force[chosen] / np.interp(curve.eps[chosen], path["eps"], path["force"]) - 1
        fifths = [100 * float(np.mean(error[(phase >= lo) & (phase < lo + 0.2)])) for lo in (0.0, 0.4, 0.8)]
        name = "the arc" if surface == "arc" else f"facets {facets}"
        print(f"  {name}: inner {fifths[0]:+6.2f} %  middle {fifths[1]:+6.2f} %  outer {fifths[2]:+6.2f} %  "
              f"(corr with the phase {np.corrcoef(phase, error)[0, 1]:+.2f})", flush=True)


def creep() -> None:
    threshold = SLIP_SPEED_FRACTION[ContactKind.EDGE]
    for name, numerics in (("before", BEFORE), ("shipped", SHIPPED)):
        held = run(RunParams.of(Opening.from_over_pi(0.75, 0.10), friction=Friction(0.2, 5.0), numerics=numerics))
        rec = held.curve
        corners = [k for k, role in enumerate(rec.roles) if role.kind is ContactKind.EDGE]
        late = rec.active[:, corners] & (rec.eps[:, None] > 0.02)
        fastest = float(np.max(np.abs(rec.tangential_velocity[:, corners][late]))) / held.params.loading.speed
        print(f"a held corner's creep, (0.10, 0.75), mu_e = 5, {name}: {fastest:.3g} of the indenter speed "
              f"({'ok' if fastest < threshold / 10 else 'MISSED'}: below {threshold / 10:g})", flush=True)


def ringing() -> None:
    print("post-slip F against the quasi-static path at folding points, eps in [0.05, 0.3], thin strip, kinetic off: "
          "max / median |F/F_qs - 1| (targets 5 % / 2 %)")
    for phi, psi, mu in ((0.85, 0.25, 0.3), (0.85, 0.25, 0.2), (0.9, 0.35, 0.2), (0.9, 0.35, 0.3)):
        path = follow_quasistatic(Opening.from_over_pi(phi, psi), Friction(mu, mu, None), 0.32, points=161)
        base = folding(phi, psi, mu)
        rows = {f"speed {s:g}": folding(phi, psi, mu, speed=s) for s in (0.015, 0.0075, 0.00375)}
        rows["dt/2"] = base.with_changes(numerics=dataclasses.replace(SHIPPED, timestep=SHIPPED.timestep / 2))
        rows["2N"] = base.with_changes(numerics=dataclasses.replace(SHIPPED, segments=2 * SHIPPED.segments))
        for name, params in rows.items():
            curve = simulate(params).curve
            inside = (curve.eps >= 0.05) & (curve.eps <= 0.3)
            error = np.abs(curve.force[inside] / np.interp(curve.eps[inside], path.eps, path.force) - 1)
            print(f"  ({psi:g}, {phi:g}) mu {mu:g} {name:<14} max {100 * error.max():5.2f} %  median "
                  f"{100 * np.median(error):5.2f} %", flush=True)


def cost(repeats: int = 5) -> None:
    walls = {"before": [], "facets": [], "shipped": []}
    for _ in range(repeats):   # A/B interleaved
        for name, numerics in (("before", BEFORE), ("facets", FACETS), ("shipped", SHIPPED)):
            params = RunParams.of(Opening.from_over_pi(0.75, 0.15), numerics=numerics)
            start = time.perf_counter()
            simulate(params)
            walls[name].append(time.perf_counter() - start)
    b, f, s = (statistics.median(walls[k]) for k in ("before", "facets", "shipped"))
    print(f"simulate() at (0.15, 0.75), median of {repeats}: before {b:.2f} s, facets {f:.2f} s, shipped {s:.2f} s "
          f"({s / f:.3f} x the facets)")


def post_slip_points() -> None:
    print("the post-slip benchmark's points (benchmarks/post_slip.py), thin strip: max |F/F_qs - 1|, before -> shipped")
    for phi, psi, kinetic in ((0.6, 0.15, None), (0.75, 0.15, 0.8)):
        friction = Friction(0.2, 0.2, kinetic)
        path = follow_quasistatic(Opening.from_over_pi(phi, psi), friction, 0.32, points=161)
        figures = []
        for numerics in (BEFORE, SHIPPED):
            curve = simulate(RunParams.of(Opening.from_over_pi(phi, psi), friction=friction, material=THIN,
                                          numerics=numerics)).curve
            figures.append(post_slip_figures(curve.eps, curve.force, path.eps, path.force).deviation)
        print(f"  ({psi:g}, {phi:g}) kinetic {kinetic or 1:g}: {100 * figures[0]:.2f} % -> {100 * figures[1]:.2f} %",
              flush=True)


def main() -> None:
    facet_phase()
    drop_outs()
    creep()
    post_slip_points()
    ringing()
    cost()


if __name__ == "__main__":
    main()
