"""Issue 24's targets, parts 1–4, in one place: every figure beside its target, met or missed.

    python benchmarks/snapfit_targets.py [--quick] [--jobs N] [--part N ...]

- Part 1, contacts that hold while they slide (kinetic off; the folding points, thin, and the insertion, PETG): the
  share of records in which a corner that should carry load has zero normal force (< 1 %), the largest min–max
  band of F within a record over F (< 5 %), and the share in which an indenter's tip has none (< 1 %; over ε
  0.05–0.3, or where F is a quarter of its peak or more), at the shipped numerics and under dt/2, speed/2, 2N
  (``contacts.contact_figures``); and in the pull-out, the share of records in which a tip is held by neither the
  wall nor its corner while the path's tips slide up the wall (< 1 %, ``analysis.insertion.wall_held_share``).
- Part 2, the insertion (PETG, ``insertion.POINTS``, kinetic 1 and 0.8): the peak over the path's (< 5 %: the
  smoothed peak, or where the path ends in a snap the largest record, as benchmarks/README.md explains), how far
  dt/2, speed/2, 2N move it (≤ 3 %), the end against the path's (≤ 0.02 in ε: ``drop_eps`` against the path's
  snap, or ``release_eps`` against the path's own, read by the same criterion, where the path goes on past its
  peak to lose the indenter or to the plate) and the energy account's remainder (≤ 1 % of the work).
- Part 3, the pull-out (thin, ``extraction.POINTS``, kinetic 1 and 0.8): the smoothed peak over the filtered path's
  (< 5 %) and how far dt/2, speed/2, 2N move it (≤ 3 %), with each rest's tilt; the path is the one from the
  rest the run came to: the cavity's bottom, or the corners, where a shell squeezed between them is held by their
  friction (``theory.quasistatic.corner_rest``; "on the corners" beside the tilt); then the same at
  ``extraction.LEVEL_POINTS``, where the point's own snap-in turns the rest or leaves it in the mouth, pushed in at
  ``extraction.LEVEL_MU_E`` (kinetic 1; a level rest at (0.3, 0.6)) and pulled at the point's friction
  (``Friction.pull_mu_e``).  A variant whose pull jammed is printed against the lock of a tip left behind at the
  path's snap (``theory.quasistatic.lock``), not counted.
- Part 4, post-slip accuracy where the corners slide inward (kinetic off): max / median |F/F_qs − 1| over
  ε ∈ [0.05, 0.3] against the run's own path (thin 5 / 2 %, PETG 6 / 3 %), at the shipped numerics (printed: the
  inertial start and ringing miss there) and at ``--speed 0.00375`` (counted; benchmarks/folding.py
  prints its convergence and why).

Each line ends in ``met`` or ``MISSED``; a count per part closes the run.  ``--quick`` takes the first case of each part
at the shipped numerics only (about 2 minutes on one core); the whole run is about 100 runs (30–40 minutes on two).
The same figures, with more columns, come from benchmarks/contacts.py, insertion.py and extraction.py.
"""

from __future__ import annotations

import argparse
import functools
import itertools
from concurrent.futures import ProcessPoolExecutor

import contacts
import extraction
import folding
import insertion

from mjsnap.analysis.insertion import pull_reference, wall_held_share
from mjsnap.pipeline import run
from mjsnap.scenario import Material
from mjsnap.theory.quasistatic import follow_extraction

VARIANTS = ("shipped", "dt/2", "speed/2", "2N")
PEAK, MOVED, END, REMAINDER, ZERO, BAND = 0.05, 0.03, 0.02, 0.01, 0.01, 0.05


def _verdict(ok: bool) -> str:
    return "met" if ok else "MISSED"


def _contacts(case: str, name: str) -> tuple[float, float, float]:
    make = contacts.insertion if case == "insertion" else (lambda **kw: contacts.folding(*CONTACT_CASES[case], **kw))
    dropped, band, _, tips = contacts.contact_figures(contacts.variants(make)[name])
    return dropped, band, tips


CONTACT_CASES = {"(0.25, 0.85) mu 0.3, thin": (0.85, 0.25, 0.3), "(0.35, 0.9) mu 0.2, thin": (0.9, 0.35, 0.2),
                 "insertion": None}


def _wall(name: str) -> float:
    """The pull-out at (0.35, 0.55), μ_e 0.2, kinetic 1, thin, where the tips slide up the wall for long: the share of
    the wall phase's records in which both tips are held (``wall_held_share``)."""
    params = extraction.variants(0.35, 0.55, 0.2, None, extraction.THIN)[name]
    result = run(params)
    path = follow_extraction(params.opening, params.friction)
    return wall_held_share(result.insertion.extraction, result.curve.roles, path.vertex_travel)


def _insertion(point: tuple, kinetic: float | None, name: str) -> dict:
    result = run(insertion.variants(*point, kinetic)[name])
    theory, record = result.theory.insertion, result.to_dict()["insertion"]
    snapped = insertion.snaps_while_pushing(theory)
    energy = record["energy"]
    end, path_end = insertion.compared_ends(theory, record)
    return {"peak": record["peak_force" if snapped else "smoothed_peak_force"] / theory["peak_force"],
            "end": end, "path_end": path_end, "path_lost": theory["end_eps"],
            "path_kind": theory["end"],
            "remainder": abs(energy["unaccounted"]) / energy["work"], "snapped": snapped}


def _extraction(point: tuple, kinetic: float | None, name: str, level: bool = False) -> dict:
    record = run(extraction.variants(*point, kinetic, extraction.THIN, level)[name]).to_dict()
    pulled = record["insertion"].get("extraction") or {}
    # the path from the rest the run came to: the cavity's bottom, or the corners (theory.extraction.from_corners)
    rest, path = pull_reference(record)
    smooth = pulled.get("smoothed_peak_force")
    # a shell the indenter pushed to the plate without snapping in, as its insertion path does, has no pull-out
    never_in = record["status"] == "lodged" and record["theory"]["insertion"]["end"] == "reached"
    # a pull that jammed, against the lock of a tip left behind at the path's snap (theory.quasistatic.lock)
    lock = record["theory"]["extraction"]["lock"]["peak_force"]
    jammed = smooth / lock if smooth is not None and lock and pulled.get("extracted") is False else None
    return {"peak": None if smooth is None else smooth / path["smoothed_peak_force"], "never_in": never_in,
            "tilt": pulled.get("settled_tilt"), "status": record["status"], "rest": rest, "lock": jammed}


def _moved(figures: dict[str, dict], key: str = "peak") -> dict[str, float]:
    base = figures["shipped"][key]
    return {name: f[key] / base - 1 for name, f in figures.items() if name != "shipped" and base and f[key]}


def part1(pool, names, cases) -> list[bool]:
    print("part 1: contacts that hold while they slide (kinetic off): zero-force corner records (< 1 %), band (< 5 %), "
          "zero-force tip records (< 1 %)")
    verdicts = []
    jobs = {(case, name): pool.submit(_contacts, case, name) for case in cases for name in names}
    walls = {name: pool.submit(_wall, name) for name in names}
    for (case, name), job in jobs.items():
        zero, band, tips = job.result()
        ok = (zero < ZERO, band < BAND, tips < ZERO)
        verdicts += ok
        print(f"  {case:<28} {name:<8} zero {100 * zero:5.1f} % {_verdict(ok[0]):<7} band {100 * band:5.1f} % "
              f"{_verdict(ok[1]):<7} tips' zero {100 * tips:5.1f} % {_verdict(ok[2])}", flush=True)
    for name, job in walls.items():
        unloaded = 1.0 - job.result()
        verdicts.append(unloaded < ZERO)
        print(f"  {'pull-out, the tips on the wall':<28} {name:<8} zero {100 * unloaded:5.1f} % {_verdict(unloaded < ZERO)}"
              f"  ((0.35, 0.55), mu_e 0.2, thin: a tip held by neither wall nor corner)", flush=True)
    return verdicts


def _paired(pool, worker, points, kinetics, names):
    jobs = {(p, k, n): pool.submit(worker, p, k, n) for p in points for k in kinetics for n in names}
    for p in points:
        for k in kinetics:
            yield p, k, {n: jobs[(p, k, n)].result() for n in names}


def part2(pool, names, points, kinetics) -> list[bool]:
    print("part 2: the insertion (PETG): peak / path (< 5 %), moved by dt/2, speed/2, 2N (<= 3 %), end (<= 0.02), "
          "remainder (<= 1 %)")
    verdicts = []
    for point, kinetic, figures in _paired(pool, _insertion, points, kinetics, names):
        shipped = figures["shipped"]
        label = f"({point[0]:g}, {point[1]:g}) mu_e {point[2]:g} kinetic {kinetic or 1:g}"
        measure = "largest record" if shipped["snapped"] else "smoothed peak"
        ends = [f["end"] for f in figures.values()]
        reference = shipped["path_end"]
        if reference is None and shipped["path_kind"] == "reached":   # the path pushes to the plate: no release
            ok_end = all(e is None for e in ends)
        else:
            ok_end = reference is not None and all(e is not None and abs(e - reference) <= END for e in ends)
        ok_remainder = max(f["remainder"] for f in figures.values()) <= REMAINDER
        ok_peak = abs(shipped["peak"] - 1) < PEAK
        moved = _moved(figures)
        ok_moved = all(abs(m) <= MOVED for m in moved.values())
        verdicts += [ok_peak, ok_end, ok_remainder] + ([ok_moved] if moved else [])
        moves = ", ".join(f"{n} {100 * m:+.2f} %" for n, m in moved.items())
        lost = "" if shipped["snapped"] else (f" (pushed to the plate at {shipped['path_lost']:.3f})"
                                              if shipped["path_kind"] == "reached" else
                                              f" (its F reaches 0 at {shipped['path_lost']:.3f})")
        print(f"  {label:<32} {measure} {shipped['peak']:.3f} {_verdict(ok_peak):<7} moved [{moves}] "
              f"{_verdict(ok_moved) if moved else '-':<7} end {', '.join('never' if e is None else f'{e:.3f}' for e in ends)}"
              f" / path {insertion.eps_text(reference)}{lost} {_verdict(ok_end):<7} remainder "
              f"{100 * max(f['remainder'] for f in figures.values()):.3f} % {_verdict(ok_remainder)}", flush=True)
    return verdicts


def _tilts(figures: dict[str, dict]) -> str:
    """Each variant's rest tilt as the snap-in left it (R; the run then turns it level: ``Scenario.level_rest``),
    or its status where it did not come to rest in the cavity; "on the corners" where it rested there, and the row
    compares it with the path from there (``analysis.insertion.pull_reference``)."""
    return ", ".join(f"{f['status']}" if f["tilt"] is None else
                     f"{f['tilt']:+.4f}" + (" on the corners" if f["rest"] == "corners" else "") for f in figures.values())


def part3(pool, names, points, kinetics, level_points=()) -> list[bool]:
    """The pull-out at each point after its own snap-in, then at ``level_points`` pushed in at
    ``extraction.LEVEL_MU_E`` (kinetic 1): both are counted; the rest's tilt is printed beside each row."""
    print("part 3: the pull-out (thin): smoothed peak / filtered path (< 5 %), moved by dt/2, speed/2, 2N (<= 3 %); "
          "the rests' tilts as the snap-in left them (R; levelled before the pull)")
    pushed = f", pushed in at mu_e {extraction.LEVEL_MU_E:g} kinetic 1"
    rows = itertools.chain(((point, kinetic, figures, "") for point, kinetic, figures
                            in _paired(pool, _extraction, points, kinetics, names)),
                           ((point, kinetic, figures, pushed) for point, kinetic, figures
                            in _paired(pool, functools.partial(_extraction, level=True), level_points, kinetics, names)))
    verdicts = []
    for point, kinetic, figures, rest in rows:
        label = f"({point[0]:g}, {point[1]:g}) mu_e {point[2]:g} kinetic {kinetic or 1:g}{rest}"
        peak = figures["shipped"]["peak"]
        if peak is None and figures["shipped"]["never_in"]:   # not counted: no pull-out to compare, in either
            print(f"  {label:<32} not in the cavity: pushed to the plate and lodged in the mouth, as its insertion path "
                  "(not counted)", flush=True)
            continue
        ok_peak = peak is not None and abs(peak - 1) < PEAK
        moved = _moved(figures) if peak is not None else {}
        ok_moved = len(moved) == len(names) - 1 and all(abs(m) <= MOVED for m in moved.values())
        verdicts += [ok_peak] + ([ok_moved] if len(names) > 1 else [])
        moves = ", ".join(f"{n} {100 * m:+.2f} %" for n, m in moved.items())
        print(f"  {label:<60} {'none' if peak is None else f'{peak:.3f}'} {_verdict(ok_peak):<7} moved [{moves}] "
              f"{_verdict(ok_moved) if len(names) > 1 else '-'}  tilts [{_tilts(figures)}]", flush=True)
        locks = ", ".join(f"{n} {f['lock']:.3f}" for n, f in figures.items() if f["lock"] is not None)
        if locks:
            print(f"  {'':<60} jammed: the smoothed peak over the lock's, a tip left behind [{locks}] (not counted)",
                  flush=True)
    return verdicts


def part4(pool, points, strips) -> list[bool]:
    """At the shipped numerics, which miss (the inertial start and ringing: benchmarks/folding.py),
    and at the slow setting a user asks for where the post-slip curve matters (``folding.SLOW``), which is counted."""
    print("part 4: folding points, kinetic off: max / median |F/F_qs - 1| over eps 0.05-0.3 (thin 5 / 2 %, PETG 6 / 3 %); "
          "counted at --speed 0.00375")
    verdicts = []
    settings = {"shipped": {}, "slow": folding.SLOW}
    jobs = {(name, p, m): pool.submit(folding.figures, *p, m, **s) for name, s in settings.items() for p in points
            for m in strips}
    for (name, p, m), job in jobs.items():
        worst, median = job.result()
        ok = folding.met(m, worst, median)
        if name == "slow":
            verdicts.append(ok)
        print(f"  {name:<8} ({p[1]:g}, {p[0]:g}) mu {p[2]:g} {'thin' if m is folding.THIN else 'PETG':<5} "
              f"max {100 * worst:5.1f} %  median {100 * median:4.1f} %  {_verdict(ok)}", flush=True)
    return verdicts


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="the first case of each part, shipped numerics only")
    parser.add_argument("--jobs", type=int, default=2, help="worker processes (default 2)")
    parser.add_argument("--part", type=int, action="append", choices=(1, 2, 3, 4),
                        help="only this part (repeatable; default: all four)")
    args = parser.parse_args()
    names = ("shipped",) if args.quick else VARIANTS
    kinetics = (None,) if args.quick else (None, 0.8)
    first = (lambda cases: cases[:1]) if args.quick else (lambda cases: cases)
    parts = {
        1: lambda pool: part1(pool, names, first(list(CONTACT_CASES))),
        2: lambda pool: part2(pool, names, first(insertion.POINTS), kinetics),
        3: lambda pool: part3(pool, names, first(extraction.POINTS), kinetics, first(extraction.LEVEL_POINTS)),
        4: lambda pool: part4(pool, first(folding.POINTS), first((folding.THIN, Material()))),
    }
    with ProcessPoolExecutor(max_workers=args.jobs) as pool:
        counts = {f"part {n}": parts[n](pool) for n in sorted(set(args.part or parts))}
    for part, verdicts in counts.items():
        print(f"{part}: {sum(verdicts)} of {len(verdicts)} targets met")


if __name__ == "__main__":
    main()
