"""The simulated pull-out against its quasi-static theory (issue 24, part 3).

    python benchmarks/extraction.py [--quick] [--thin] [--variants] [--level] [--turned] [--kept] [--lock] [--creep]

For each point (Ψ̃, Φ̃, μ_e; μ_i = 0.2) and kinetic ratio (1, the paper's 0.8), pushes the shell into the cavity,
pulls it out by the hook at its middle and prints, beside the pull-out's quasi-static path
(``theory.extraction``):
- the extraction's ``smoothed_peak_force`` (F under a Hann window of 0.1 R of the hook's travel: the shell's
  ringing filtered out) over the path's peak, and over the path's own force under the same filter (target:
  within 5 %).  Where the tip leaves the wall for the corner the path's force has a cusp; where that cusp is
  the path's peak ((0.3, 0.6), (0.35, 0.55)) only the filtered path is a like-for-like comparison;
- how far dt/2, speed/2 and 2N move the smoothed peak (``--variants``; target: ≤ 3 %);
- the largest record over the path's peak: where the peak is the cusp and a snap follows ((0.35, 0.55)), the filter
  averages the ringing after the snap in, and the largest record before it is the measure, as at the insertion's snap;
- the path's release travel (where the corners let go) and how the simulated run ended.
``--thin`` runs the thin strip (t/R = 0.0026), the theory's limit; the default is the paper's strip (t/R = 0.026).
Each row prints the rest's tilt as the snap-in left it (``settled_tilt``: the right tip's height less the left's)
and where the hook takes hold (``rest_tilt``), after the run turned the rest level (``Scenario.level_rest``).
``--kept`` keeps the turn the snap-in left (``level_rest`` False), as every run did before 2026-12-25: the turn, a
state rounding sets, is what took the pull-out off its path at (0.3, 0.6), μ_e 0.4 (README, "The pull-out of a
turned rest").  ``--level`` runs ``LEVEL_POINTS`` instead, each pushed in at ``LEVEL_MU_E`` (kinetic 1) and pulled
at its own friction: at (0.35, 0.55), μ_e 0.4 the thin shell's own snap-in lodges in the mouth.  ``--turned`` turns
the level rest at (0.3, 0.6) by ``TURNS`` (``Scenario.rest_turn``) and pulls it at ``TURN_PULLS``.  ``--lock`` pulls
``LOCK_CASES`` out at half the speed and compares each that jams with the lock of a tip left behind
(``theory.quasistatic.lock``).  ``--creep`` pulls ``CREEP_CASES`` so, with the wall's pairs' friction reference as shipped
(2 dt while a tip is held, ``engines.mujoco.wall_hold``) and at t_f = 0.4 held or sliding (as before it, ``CREEPING``),
and prints how fast the tip left behind creeps while the lock holds it by its tip, against MuJoCo's regularised
friction's steady creep −R f / B (``engines.mujoco.contacts.friction_rows``).
``--wall-phase`` prints, instead, the pull while the tips slide up the wall (from 0.3 to 0.9 of the path's travel to
the vertex) over the path's, at equal travel and at equal height of the middle, thin strip, with and without
friction, and with the pins and the strip a fifth as thick.
"""

from __future__ import annotations

import argparse
import dataclasses
import functools
import math

from mjsnap.analysis.insertion import hook_rest_height, wall_phase_over_path
from mjsnap.engines.mujoco.layout import ModelLayout
from mjsnap.engines.mujoco.numerics import Numerics
from mjsnap.params import RunParams
from mjsnap.pipeline import run
from mjsnap.scenario import Friction, HoleCavity, Material, Opening
from mjsnap.theory.quasistatic.extraction import follow_extraction

#: Issue 24's grid, (Ψ̃, Φ̃, μ_e): (0.35, 0.6), (0.3, 0.6), (0.35, 0.55) at μ_e 0.2, 0.1, 0.4 (the first is --quick's)
POINTS = tuple((psi, phi, mu_e) for psi, phi in ((0.35, 0.6), (0.3, 0.6), (0.35, 0.55)) for mu_e in (0.2, 0.1, 0.4))
THIN = Material(thickness=5e-5)
#: The points whose pull-out misses its path after the thin shell's own snap-in, turned in the cavity or lodged in the
#: mouth (README, "The pull-out of a turned rest"): their pull-out is also run pushed in at ``LEVEL_MU_E``, kinetic 1,
#: and pulled at the point's μ_e and kinetic ratio (``Friction.pull_mu_e``), for a rest nearer the level one the
#: symmetric path starts from.
LEVEL_POINTS = ((0.3, 0.6, 0.4), (0.35, 0.55, 0.4))
#: Pushed in at this μ_e with kinetic 1 the thin shell rests level at (0.3, 0.6) (|rest_tilt| 0.0004–0.0028 R under
#: the four variants; its own snap-in at μ_e 0.4 left 0.0004–0.067 R, and the pull jammed from 0.0063 R up) and
#: comes to rest in the cavity at (0.35, 0.55), turned by 0.0028–0.022 R (its own snap-in at μ_e 0.4 lodges).
LEVEL_MU_E = 0.2


def params_at(psi, phi, mu_e, kinetic, material, numerics=Numerics(), speed=None, level=False, kept=False) -> RunParams:
    """The run at a point; ``level``: pushed in at LEVEL_MU_E, kinetic 1, and pulled at ``mu_e`` and ``kinetic``;
    ``kept``: the rest's turn kept (``Scenario.level_rest`` False)."""
    friction = (Friction(0.2, LEVEL_MU_E, None, pull_mu_e=mu_e, pull_kinetic_ratio=kinetic) if level
                else Friction(0.2, mu_e, kinetic))
    params = RunParams.of(Opening.from_over_pi(phi, psi), material=material, friction=friction,
                          until="extract", cavity_radius=1.0, numerics=numerics, level_rest=not kept).to_plate()
    return params if speed is None else params.with_changes(loading=dataclasses.replace(params.loading, speed=speed))


def variants(psi, phi, mu_e, kinetic, material, level=False, kept=False) -> dict[str, RunParams]:
    shipped = Numerics()
    at = functools.partial(params_at, psi, phi, mu_e, kinetic, material, level=level, kept=kept)
    base = at()
    return {"shipped": base, "dt/2": at(dataclasses.replace(shipped, timestep=shipped.timestep / 2)),
            "speed/2": at(speed=0.5 * base.loading.speed), "2N": at(dataclasses.replace(shipped, segments=2 * shipped.segments))}


def report(psi, phi, mu_e, kinetic, material, names, level=False, kept=False) -> None:
    label = f"({psi:g}, {phi:g}) mu_e {mu_e:g} kinetic {kinetic or 1:g}" + (" level" if level else "")
    base = None
    for name, params in variants(psi, phi, mu_e, kinetic, material, level, kept).items():
        if name not in names:
            continue
        result = run(params)
        theory = result.theory.extraction
        pulled = (result.to_dict().get("insertion") or {}).get("extraction")
        if pulled is None or pulled["smoothed_peak_force"] is None:
            print(f"  {label:<32} {name:<8} no extraction: {result.status.value} ({result.message})", flush=True)
            continue
        smooth = pulled["smoothed_peak_force"]
        base = smooth if name == "shipped" else base
        moved = f"{100 * (smooth / base - 1):+6.2f} %" if base and name != "shipped" else "      -  "
        # the simulated shell rests wedged on the wall, higher than the path's (on the wall's bottom): by height
        offset = pulled["rest_height"] - theory["rest_height"]
        print(f"  {label:<32} {name:<8} rest {offset:+.4f} R above the path's, tilt {pulled['settled_tilt']:+.4f} -> "
              f"{pulled['rest_tilt']:+.4f} R; peak at height "
              f"{pulled['rest_height'] + pulled['smoothed_peak_travel']:+.3f} / filtered path "
              f"{theory['rest_height'] + theory['smoothed_peak_travel']:+.3f} R", flush=True)
        print(f"  {label:<32} {name:<8} smoothed {smooth:.4f} at {pulled['smoothed_peak_travel']:.3f} R / path "
              f"{theory['peak_force']:.4f} at {theory['peak_travel']:.3f} R = {smooth / theory['peak_force']:.3f}, "
              f"/ filtered path {theory['smoothed_peak_force']:.4f} at {theory['smoothed_peak_travel']:.3f} R = "
              f"{smooth / theory['smoothed_peak_force']:.3f}  moved {moved}  largest record {pulled['peak_force']:.4f} "
              f"at {pulled['peak_travel']:.3f} R / path = {pulled['peak_force'] / theory['peak_force']:.3f}  "
              f"path {theory['status']} at "
              f"{theory['release_travel'] or float('nan'):.3f} R; run: {'pulled out' if pulled['extracted'] else 'held'}",
              flush=True)


def wall_phase(psi: float, phi: float, mu_e: float, thickness: float = 5e-5, corner_radius: float = 0.005) -> None:
    """The mean pull while the tips slide up the wall, over the path's (``wall_phase_over_path``): at equal travel,
    and at equal height of the middle, the run's rest taken against the natural one the path starts from."""
    opening, friction = Opening.from_over_pi(phi, psi), Friction(0.2, mu_e, None)
    params = RunParams.of(opening, material=Material(thickness=thickness), friction=friction, until="extract",
                          cavity_radius=1.0, corner_radius=corner_radius).to_plate()
    pulled, path = run(params).insertion.extraction, follow_extraction(opening, friction)
    layout = ModelLayout.of(params)
    cavity = next(o for o in params.scenario.obstacles if isinstance(o, HoleCavity))
    raised = hook_rest_height(pulled) - cavity.rest_height(layout)
    by_travel, by_height = (wall_phase_over_path(pulled, path.travel, path.force, path.vertex_travel, shift)
                            for shift in (0.0, raised))
    print(f"  ({psi:g}, {phi:g}) mu_e {mu_e:g}, t/R {thickness / 0.019:.4f}, pins {corner_radius:g} R: rest {raised:+.4f} R "
          f"above the natural one; over the path at equal travel {by_travel:.3f}, at equal height {by_height:.3f}",
          flush=True)


#: The level rest's turns (rad) and the pull-out frictions (μ_e, kinetic ratio) of ``--turned``.
TURNS = (0.0, 0.001, 0.002, 0.003, 0.004, 0.005, 0.01)
TURN_PULLS = ((0.2, None), (0.3, None), (0.4, None), (0.4, 0.8))


def _turned(case: tuple) -> str:
    (mu_e, kinetic), turn = case
    params = params_at(0.3, 0.6, mu_e, kinetic, THIN, level=True).with_changes(rest_turn=turn)
    record = run(params).to_dict()
    pulled, path = record["insertion"]["extraction"], record["theory"]["extraction"]
    return (f"  pulled at mu_e {mu_e:g} kinetic {kinetic or 1:g}  turn {turn:.3f} rad  tilt {pulled['rest_tilt']:+.4f} R  "
            f"smoothed {pulled['smoothed_peak_force'] / path['smoothed_peak_force']:.3f} of the filtered path  "
            f"{'pulled out' if pulled['extracted'] else 'held'}")


def turned(jobs: int) -> None:
    """(0.3, 0.6), thin, pushed in level at LEVEL_MU_E (kinetic 1), the rest turned by each of TURNS about the cavity's
    centre (``Scenario.rest_turn``), pulled at each of TURN_PULLS: how far the seat may be turned before the pull-out
    leaves its path."""
    from concurrent.futures import ProcessPoolExecutor

    print("the pull-out of a turned rest, (0.3, 0.6), thin, pushed in at mu_e 0.2 (kinetic 1): smoothed peak over the "
          "filtered path")
    with ProcessPoolExecutor(jobs) as pool:
        for line in pool.map(_turned, [(pull, turn) for pull in TURN_PULLS for turn in TURNS]):
            print(line, flush=True)


#: The slow pull-outs of ``--lock`` ((Ψ̃, Φ̃), μ_e while pulling, kinetic 1): where the lock's window opens at the
#: path's snap or just past it, and where it opens 0.17–0.46 R past it.
LOCK_CASES = (((0.3, 0.6), 0.4), ((0.25, 0.6), 0.4), ((0.3, 0.55), 0.4), ((0.3, 0.6), 0.5), ((0.3, 0.6), 0.3),
              ((0.35, 0.55), 0.4), ((0.35, 0.6), 0.4))


def _locked(case: tuple, speed: float = 0.5) -> str:
    (psi, phi), mu_e = case
    params = params_at(psi, phi, mu_e, None, THIN, level=True)
    result = run(params.with_changes(loading=dataclasses.replace(params.loading, speed=speed * params.loading.speed)))
    return _against_the_lock(result, psi, phi, mu_e)


#: A pull "locked" where its smoothed peak lies inside the lock's window with one tip alone on the wall and reaches
#: this fraction of the lock held where the run's tip is (the jams measured read 1.004-1.008 of it; a tip that crept
#: over its corner first, at t_f 0.4, 0.6).
LOCKED_WITHIN = 0.9


@functools.lru_cache(maxsize=None)
def _lock_at(psi: float, phi: float, mu_e: float):
    """The symmetric pull-out path at a point (μ_i 0.2, kinetic 1) and its lock, with the tip at the corner: computed
    once a point in each process, for the run's comparison and the creep's window."""
    from mjsnap.theory.quasistatic.lock import follow_lock

    opening, friction = Opening.from_over_pi(phi, psi), Friction(0.2, mu_e, None)
    path = follow_extraction(opening, friction)
    return path, follow_lock(opening, friction, path=path)


def _against_the_lock(result, psi: float, phi: float, mu_e: float) -> str:
    """A slow pull-out's result against the lock: its smoothed peak over the lock's, with the tip at the corner and
    where the run's is held, and where it lets go."""
    import numpy as np

    from mjsnap.analysis.insertion import EXTRACTION_SMOOTHING, hann_smoothed, held_tip_angle
    from mjsnap.theory.quasistatic.extraction_system import Cavity
    from mjsnap.theory.quasistatic.lock import follow_lock

    opening, friction = Opening.from_over_pi(phi, psi), Friction(0.2, mu_e, None)
    path, lock = _lock_at(psi, phi, mu_e)
    pulled, roles = result.insertion.extraction, [role.name for role in result.curve.roles]
    head = (f"  ({psi:g}, {phi:g}) mu_e {mu_e:g}: snap {lock.snap_travel:.3f}, window {lock.opens:.3f}-{lock.closes:.3f} R "
            f"({lock.opens - lock.snap_travel:.3f} past the snap), lock's peak {lock.peak[0]:.4f};")
    smooth = hann_smoothed(pulled.travel, pulled.force, EXTRACTION_SMOOTHING)
    k = int(np.nanargmax(smooth))
    held = held_tip_angle(pulled, roles, k, opening)
    ended = "pulled out" if pulled.extracted else "jammed"
    # locked: the pull peaks inside the lock's window with one tip alone on the wall (and near the lock's force,
    # below), however the pull-out ended
    if held is None or not lock.opens < pulled.travel[k] < (lock.closes or math.inf):
        return f"{head} {ended}, no lock: smoothed peak {smooth[k] / path.peak[0]:.3f} of the path's peak"
    cavity = Cavity.of(opening, 1.0)
    at_tip = follow_lock(opening, friction, path=path, held_angle=held)
    let_go = pulled.travel[k + int(np.argmax(pulled.force[k:] < 0.25 * lock.peak[0]))]
    if smooth[k] < LOCKED_WITHIN * at_tip.peak[0]:    # held by its tip for a while, and over its corner before the lock
        return (f"{head} {ended}, no lock: held by its tip up to {let_go:.3f} R, its pull peaking at "
                f"{smooth[k] / at_tip.peak[0]:.3f} of the lock held there ({smooth[k] / path.peak[0]:.3f} of the path's peak)")
    return (f"{head} locked ({ended}): smoothed peak {smooth[k]:.4f} at {pulled.travel[k]:.3f} R, "
            f"{smooth[k] / lock.peak[0]:.3f} of the lock's; its tip held {held - cavity.corner_angle:+.4f} rad from the "
            f"corner, and the lock held there {smooth[k] / at_tip.peak[0]:.3f}; let go at {let_go:.3f} R (the window "
            f"closes at {at_tip.closes:.3f})")


def locked(jobs: int, speed: float = 0.5) -> None:
    """The slow pull-outs of LOCK_CASES (thin, ``speed`` times the shipped speed, pushed in level at LEVEL_MU_E, kinetic
    1) against the lock of a tip left behind (``theory.quasistatic.lock``)."""
    from concurrent.futures import ProcessPoolExecutor

    print(f"slow pull-outs (thin, {speed:g} of the speed, pushed in at mu_e 0.2, kinetic 1) against the lock of a tip "
          "left behind")
    with ProcessPoolExecutor(jobs) as pool:
        for line in pool.map(functools.partial(_locked, speed=speed), LOCK_CASES):
            print(line, flush=True)


#: The tip left behind held (0.25, 0.6) and crept back over its corner (0.3, 0.55) at half the speed at t_f = 0.4.
CREEP_CASES = (((0.25, 0.6), "shipped"), ((0.25, 0.6), "creeping"), ((0.3, 0.55), "shipped"), ((0.3, 0.55), "creeping"))
#: The wall's friction reference as it was before ``wall_hold``: t_f = 0.4 whether a tip is held or slides.
CREEPING = dataclasses.replace(Numerics(), held_friction_steps=None)


def _crept(case: tuple) -> str:
    """One slow pull of CREEP_CASES: the held tip's creep (``contacts.WallFrictionProbe``), with the wall's friction
    reference as shipped or ``CREEPING``."""
    import numpy as np

    from mjsnap.engines.mujoco.contacts import WallFrictionProbe
    from mjsnap.engines.mujoco.loop import simulate
    from mjsnap.pipeline import analyse

    (psi, phi), reference = case
    params = params_at(psi, phi, 0.4, None, THIN, CREEPING if reference == "creeping" else Numerics(), level=True)
    params = params.with_changes(loading=dataclasses.replace(params.loading, speed=0.5 * params.loading.speed))
    probe = WallFrictionProbe(ModelLayout.of(params))
    result = analyse(params, simulate(params, on_pull=probe))
    _, lock = _lock_at(psi, phi, 0.4)
    along_from = min((s.travel for s in lock.states if s.contact.value != "tip"), default=lock.states[-1].travel)
    travel, ratio, velocity, creep = probe.held_alone(lock.opens + 0.02, along_from).T
    inside = (ratio > 0.1) & (ratio < 0.32)      # held, with a friction force to creep under (tests/test_turned_rest)
    head = f"  ({psi:g}, {phi:g}), wall reference {'held at 2 dt (shipped)' if reference == 'shipped' else 't_f 0.4'}:"
    if inside.sum() < 10:
        return f"{head} the tip left behind was not held on the wall past the window's opening"
    return (f"{head} held by its tip over {travel[0]:.3f}-{travel[-1]:.3f} R ({inside.sum()} samples inside the cone): "
            f"creep {np.median(np.abs(velocity[inside])) / params.loading.speed:.2e} of the pull's speed (median), "
            f"against -R f / B within {np.median(np.abs(velocity[inside] / creep[inside] - 1.0)):.3f} (median)\n  "
            f"{_against_the_lock(result, psi, phi, 0.4)}")


def creeps(jobs: int) -> None:
    from concurrent.futures import ProcessPoolExecutor

    print("the tip left behind, held on the wall (thin, half the speed, pushed in at mu_e 0.2, pulled at 0.4, kinetic 1)")
    with ProcessPoolExecutor(jobs) as pool:
        for line in pool.map(_crept, CREEP_CASES):
            print(line, flush=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="the first point, kinetic 1, shipped numerics only")
    parser.add_argument("--thin", action="store_true", help="the thin strip (t/R = 0.0026) instead of the paper's")
    parser.add_argument("--variants", action="store_true", help="dt/2, speed/2 and 2N too")
    parser.add_argument("--wall-phase", action="store_true", help="the pull while the tips slide up the wall, instead")
    parser.add_argument("--turned", action="store_true", help="the level rest turned by TURNS, pulled at TURN_PULLS, "
                                                              "instead (two processes)")
    parser.add_argument("--kept", action="store_true", help="the rest's turn kept as the snap-in left it "
                                                            "(level_rest False)")
    parser.add_argument("--level", action="store_true", help="LEVEL_POINTS pushed in at LEVEL_MU_E (kinetic 1), pulled at "
                                                             "their own friction, instead")
    parser.add_argument("--lock", action="store_true", help="slow pull-outs of LOCK_CASES against the lock of a tip left "
                                                            "behind, instead (two processes)")
    parser.add_argument("--lock-speed", type=float, default=0.5, help="with --lock: the speed over the shipped one "
                                                                        "(default 0.5)")
    parser.add_argument("--creep", action="store_true", help="the tip left behind's creep against MuJoCo's regularised "
                                                             "friction, instead (two processes)")
    args = parser.parse_args()
    if args.creep:
        creeps(2)
        return
    if args.lock:
        locked(2, args.lock_speed)
        return
    if args.turned:
        turned(2)
        return
    if args.wall_phase:
        print("the wall phase (thin strip, kinetic 1, the default speed): the mean pull over the path's")
        for psi, phi in ((0.35, 0.55), (0.35, 0.6)):
            for mu_e in (0.0, 0.2):
                wall_phase(psi, phi, mu_e)
                wall_phase(psi, phi, mu_e, thickness=1e-5, corner_radius=0.001)
        return
    points = (LEVEL_POINTS if args.level else POINTS)[:1 if args.quick else None]
    names = ("shipped", "dt/2", "speed/2", "2N") if args.variants else ("shipped",)
    material = THIN if args.thin else Material()
    print(f"extraction ({'thin strip' if args.thin else 'paper strip'}): simulated against the pull-out's "
          "quasi-static path (targets: smoothed peak within 5 %, moved <= 3 %)")
    for psi, phi, mu_e in points:
        for kinetic in ((None,) if args.quick else (None, 0.8)):
            report(psi, phi, mu_e, kinetic, material, names, args.level, args.kept)


if __name__ == "__main__":
    main()
