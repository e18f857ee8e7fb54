"""The simulated insertion against its quasi-static theory (issue 24, part 2).

    python benchmarks/insertion.py [--quick] [--speeds] [--snap-links]

For each point (Ψ̃, Φ̃, μ_e; μ_i = 0.2) and kinetic ratio (1, the paper's 0.8), pushes the shell until it snaps
into the cavity and prints, beside the quasi-static path followed to the plate (``theory.insertion``):
- the insertion peak over the path's: the largest record (the load cell's mean over a record), and the peak of F
  averaged over 0.02 in ε (``smoothed_peak_force``: the ringing averaged out), with its value (target: within 5 %);
- the end against the path's (target: within 0.02): where the path goes on past its peak to lose the indenter (the
  shell goes in by itself) or to the plate, where the indenter lets the shell go (``release_eps``: the first ε
  past the peak from which F stays below 2 % of the peak for 0.02, read alike off the records and off the path);
  where the path ends in a snap (a limit point, or a contact that can neither hold nor slide), where F first falls
  below half its peak (``drop_eps``) against the snap's ``end_eps``.  The path's own end (``end_eps``, where its F
  reaches zero) is printed too: it lies 0.01–0.05 past its release, in a tail where F is within the load cell's
  ringing of zero;
- the energy account's remainder over the work (target: ≤ 1 %), with what friction and the contacts' softness
  (the impacts: the snap into the cavity) took;
each for the shipped numerics and under dt/2, speed/2 and 2N (target: each moves the smoothed peak by ≤ 3 %).
``--speeds`` prints the peaks and ends at 1, 1/2 and 1/4 of the shipped speed instead (the speed study in
benchmarks/README.md); ``--snap-links`` the overshoot past the early snap at (0.3, 0.6), μ_e 0.1 at N 48, 96, 144.
"""

from __future__ import annotations

import argparse
import dataclasses

from mjsnap.engines.mujoco.numerics import Numerics
from mjsnap.params import RunParams
from mjsnap.pipeline import run
from mjsnap.scenario import Friction, Opening

#: Issue 24's grid, (Ψ̃, Φ̃, μ_e): (0.35, 0.6), (0.3, 0.6), (0.35, 0.55) at μ_e 0.2, 0.1, 0.4 (the first is --quick's)
POINTS = tuple((psi, phi, mu_e) for psi, phi in ((0.35, 0.6), (0.3, 0.6), (0.35, 0.55)) for mu_e in (0.2, 0.1, 0.4))


def params_at(psi, phi, mu_e, kinetic, numerics=Numerics(), speed=None) -> RunParams:
    params = RunParams.of(Opening.from_over_pi(phi, psi), friction=Friction(0.2, mu_e, kinetic), until="snap",
                          cavity_radius=1.0, numerics=numerics).to_plate()
    return params if speed is None else params.with_changes(loading=dataclasses.replace(params.loading, speed=speed))


def variants(psi, phi, mu_e, kinetic) -> dict[str, RunParams]:
    shipped = Numerics()
    return {"shipped": params_at(psi, phi, mu_e, kinetic),
            "dt/2": params_at(psi, phi, mu_e, kinetic, dataclasses.replace(shipped, timestep=shipped.timestep / 2)),
            "speed/2": params_at(psi, phi, mu_e, kinetic, speed=0.5 * params_at(psi, phi, mu_e, kinetic).loading.speed),
            "2N": params_at(psi, phi, mu_e, kinetic, dataclasses.replace(shipped, segments=2 * shipped.segments))}


def snaps_while_pushing(theory: dict) -> bool:
    """Whether the path ends in a snap with the indenter still pushing (F above the release's 2 % of its peak):
    then the load cell's ``drop_eps`` is its counterpart, else the release (a path that snaps only after its F
    has fallen so far has let the shell go before)."""
    return theory["end"] == "snap" and theory["release_eps"] is None


def compared_ends(theory: dict, record: dict) -> tuple[float | None, float | None]:
    """(the run's end, the path's) as the targets compare them: ``drop_eps`` against the snap's ``end_eps`` where the
    path snaps while pushing, else the run's ``release_eps`` against the path's."""
    if snaps_while_pushing(theory):
        return record["drop_eps"], theory["end_eps"]
    return record["release_eps"], theory["release_eps"]


def eps_text(value: float | None) -> str:
    return "never" if value is None else f"{value:.3f}"


def report(psi, phi, mu_e, kinetic, names) -> None:
    label = f"({psi:g}, {phi:g}) mu_e {mu_e:g} kinetic {kinetic or 1:g}"
    base = None
    for name, params in variants(psi, phi, mu_e, kinetic).items():
        if name not in names:
            continue
        result = run(params)
        theory = result.theory.insertion
        record = result.to_dict()["insertion"]
        energy = record["energy"]
        snapped = snaps_while_pushing(theory)
        lost, reference = compared_ends(theory, record)
        peak, smooth = record["peak_force"], record["smoothed_peak_force"]
        base = smooth if name == "shipped" else base
        moved = f"{100 * (smooth / base - 1):+6.2f} %" if base and name != "shipped" else "      -  "
        lost_text = eps_text(lost)
        print(f"  {label:<32} {name:<8} peak {peak / theory['peak_force']:.3f}, smoothed {smooth:.4f} / path "
              f"{theory['peak_force']:.4f} = {smooth / theory['peak_force']:.3f}  moved {moved}  "
              f"{'F drops' if snapped else 'released'} at {lost_text} / path {eps_text(reference)} (the path's end: "
              f"{theory['end']} at {theory['end_eps']:.3f})"
              f"  remainder {100 * energy['unaccounted'] / energy['work']:+6.3f} % "
              f"(friction {100 * energy['friction_dissipated'] / energy['work']:.1f} %, contacts' softness "
              f"{100 * energy['contact_dissipated'] / energy['work']:.1f} %)"
              f"  {result.status.value}", flush=True)


def speeds(psi, phi, mu_e, kinetic) -> None:
    """The peaks and the end at the shipped speed, half and a quarter of it."""
    label = f"({psi:g}, {phi:g}) mu_e {mu_e:g} kinetic {kinetic or 1:g}"
    shipped = params_at(psi, phi, mu_e, kinetic).loading.speed
    for fraction in (1.0, 0.5, 0.25):
        result = run(params_at(psi, phi, mu_e, kinetic, speed=fraction * shipped))
        theory, record = result.theory.insertion, result.to_dict()["insertion"]
        end, reference = compared_ends(theory, record)
        print(f"  {label:<32} speed {fraction * shipped:<8g} largest {record['peak_force'] / theory['peak_force']:.3f}"
              f"  smoothed {record['smoothed_peak_force'] / theory['peak_force']:.3f}  end "
              f"{eps_text(end)} / path {eps_text(reference)} ({theory['end']} at {theory['end_eps']:.3f})", flush=True)


#: The early snap whose overshoot moves with N: (Ψ̃, Φ̃, μ_e), kinetic 1, pushed to ``SNAP_EPS_MAX`` only.
EARLY_SNAP, SNAP_EPS_MAX = (0.3, 0.6, 0.1), 0.06


def snap_links(links=(48, 96, 144)) -> None:
    """At the early snap, the largest record over the path's snap force and how long after the path's snap it
    comes (time units), against the number of links, at the shipped speed."""
    psi, phi, mu_e = EARLY_SNAP
    for segments in links:
        params = params_at(psi, phi, mu_e, None, numerics=dataclasses.replace(Numerics(), segments=segments))
        result = run(params.with_changes(loading=dataclasses.replace(params.loading, eps_max=SNAP_EPS_MAX)))
        theory, curve = result.theory.insertion, result.curve
        k = int(curve.force.argmax())
        delay = (curve.eps[k] - theory["end_eps"]) / params.loading.speed
        print(f"  ({psi:g}, {phi:g}) mu_e {mu_e:g} N {segments:<4} largest {curve.force[k] / theory['peak_force']:.4f} "
              f"at eps {curve.eps[k]:.4f} (path's snap {theory['end_eps']:.4f}: {delay:.2f} time units later)", flush=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="the first point, shipped numerics only")
    parser.add_argument("--speeds", action="store_true", help="the speed study: 1, 1/2 and 1/4 of the shipped speed")
    parser.add_argument("--snap-links", action="store_true", help="the early snap's overshoot at N 48, 96, 144")
    args = parser.parse_args()
    if args.snap_links:
        print("insertion: the overshoot past the early snap against the number of links (kinetic off)")
        snap_links()
        return
    if args.speeds:
        print("insertion: the peaks over the path's and the end, against the loading speed")
        for psi, phi, mu_e in POINTS:
            for kinetic in (None, 0.8):
                speeds(psi, phi, mu_e, kinetic)
        return
    points = POINTS[:1] if args.quick else POINTS
    names = ("shipped",) if args.quick else ("shipped", "dt/2", "speed/2", "2N")
    print("insertion: simulated against the quasi-static path to the plate (targets: peak within 5 %, "
          "moved <= 3 %, indenter lost within 0.02, remainder <= 1 %)")
    for psi, phi, mu_e in points:
        for kinetic in (None, 0.8):
            report(psi, phi, mu_e, kinetic, names)


if __name__ == "__main__":
    main()
