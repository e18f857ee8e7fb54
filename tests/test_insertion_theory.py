"""The insertion in quasi-static theory (issue 24, part 2): the path followed to the plate, read as an insertion.

References: the energy balance (the indenter's work = bending energy + friction's dissipation along an
equilibrium path), the frictionless limit (nothing dissipates), the path's own resolution, and the run's
record and the command line that carry it.
"""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest

from mjsnap.cli import main
from mjsnap.params import RunParams
from mjsnap.pipeline import theory_at
from mjsnap.scenario import Friction, Opening
from mjsnap.theory.quasistatic import InsertionEnd, follow_quasistatic, insertion_theory


def path_to_plate(phi, psi, friction, points=121):
    opening = Opening.from_over_pi(phi, psi)
    return follow_quasistatic(opening, friction, 0.96 * opening.tip_height, points=points)


@pytest.mark.parametrize("phi, psi, kinetic", [(0.6, 0.35, None), (0.6, 0.35, 0.8), (0.55, 0.35, None)])
def test_the_insertion_work_is_bending_energy_plus_friction(phi, psi, kinetic):
    insertion = insertion_theory(path_to_plate(phi, psi, Friction(0.2, 0.2, kinetic)))
    assert insertion.end is InsertionEnd.INDENTER_LOST    # it goes in by itself from there: the snap-in
    assert insertion.dissipated > 0.5 * insertion.work     # most of the work goes to friction at mu = 0.2
    assert abs(insertion.unaccounted) < 1e-3 * insertion.work


def test_a_frictionless_insertion_stores_all_its_work():
    insertion = insertion_theory(path_to_plate(0.6, 0.35, Friction(0.0, 0.0, None)))
    assert insertion.dissipated == 0.0
    assert insertion.work == pytest.approx(insertion.elastic, rel=1e-3)


def test_the_peak_and_the_end_are_resolved_by_the_path():
    coarse, fine = (insertion_theory(path_to_plate(0.6, 0.35, Friction(0.2, 0.2, None), points=n)) for n in (121, 481))
    assert coarse.peak_force == pytest.approx(fine.peak_force, rel=1e-3)
    assert coarse.end_eps == pytest.approx(fine.end_eps, abs=1e-3)
    assert coarse.work == pytest.approx(fine.work, rel=2e-3)


def test_a_snapfit_run_carries_the_insertion_theory_to_the_plate():
    params = RunParams.of(Opening.from_over_pi(0.6, 0.35), friction=Friction(0.2, 0.2, None), until="snap",
                          cavity_radius=1.0).to_plate()
    theory = theory_at(params)
    insertion = theory.insertion
    assert insertion["end"] == "indenter_lost" and 0 < insertion["end_eps"] < params.loading.eps_max
    assert insertion["peak_force"] == pytest.approx(max(theory.quasistatic["force"]))
    assert json.loads(json.dumps(theory.to_dict()))["insertion"]["peak_eps"] == insertion["peak_eps"]


def test_the_paths_release_is_read_by_the_load_cells_criterion():
    """``release_eps``: the first ε past the peak from which F stays below 2 % of it for 0.02, as the simulated
    record is read (``analysis.insertion.release_eps``), here on made curves with a known crossing."""
    from mjsnap.analysis.insertion import release_eps as record_release
    from mjsnap.theory.quasistatic.insertion import RELEASE_FRACTION, release_eps

    eps = np.linspace(0.0, 0.6, 301)
    tail = np.clip(1.0 - ((eps - 0.1) / 0.4) ** 2, 0.0, None)         # peak 1 at 0.1, zero from 0.5
    crossing = 0.1 + 0.4 * np.sqrt(1.0 - RELEASE_FRACTION)
    assert release_eps(eps, tail, indenter_lost=False) == pytest.approx(crossing, abs=1e-4)
    assert record_release(eps, tail) == pytest.approx(crossing, abs=0.002)     # the same criterion, on records
    # a dip below 2 % that rises again within 0.02 is no release: the later crossing is
    dipped = np.where(np.abs(eps - 0.3) < 0.005, 0.0, tail)
    assert release_eps(eps, dipped, indenter_lost=False) == pytest.approx(crossing, abs=1e-4)
    # a path that ends within 0.02 of the crossing releases only if it lost the indenter there (F = 0 beyond)
    short = eps <= crossing + 0.01
    assert release_eps(eps[short], tail[short], indenter_lost=True) == pytest.approx(crossing, abs=1e-4)
    assert release_eps(eps[short], tail[short], indenter_lost=False) is None
    assert release_eps(eps, 1.0 + tail, indenter_lost=False) is None           # never below 2 % of its peak


@pytest.mark.parametrize("mu_e, kinetic", [(0.2, None), (0.4, 0.8)])
def test_where_the_path_loses_the_indenter_it_has_released_the_shell_before(mu_e, kinetic):
    """F approaches zero slowly where the path loses the indenter: it is below 2 % of its peak for 0.01-0.05 in
    ε before ``end_eps`` at (0.35, 0.6) (0.022 here at μ_e 0.2, 0.046 at 0.4), which a load cell ringing by ±2 % of the
    peak cannot resolve; the release is before it."""
    insertion = insertion_theory(path_to_plate(0.6, 0.35, Friction(0.2, mu_e, kinetic)))
    assert insertion.end is InsertionEnd.INDENTER_LOST
    assert insertion.peak_eps < insertion.release_eps < insertion.end_eps


def test_quasistatic_json_gives_the_insertion(capsys):
    assert main(["quasistatic", "--phi", "0.6", "--psi", "0.35", "--eps-max", "0.7", "--no-kinetic", "--json"]) == 0
    record = json.loads(capsys.readouterr().out)
    insertion = record["insertion"]
    assert insertion["peak_force"] == pytest.approx(max(record["force"]))
    assert insertion["peak_eps"] == record["eps"][int(np.argmax(record["force"]))]
    assert insertion["end"] == "indenter_lost" and insertion["units"]["work"] == "B/R"


def test_a_tip_that_can_neither_hold_nor_slide_ends_the_insertion_where_it_reaches_its_cone():
    """(0.3, 0.6), μ 0.2, kinetic 0.8: the corner slides in from the first touch and the tip holds, until the tip
    reaches its static cone; sliding at kinetic friction its slide would reverse, so the shell snaps there.  The
    corner never stops before: its own slide does not reverse (a held branch with both contacts where they were is
    admitted by Coulomb's law, and the path took it once, F rising 8 % within 2e-4 of ε; the simulation below
    does not)."""
    path = path_to_plate(0.6, 0.3, Friction(0.2, 0.2, 0.8))
    insertion = insertion_theory(path)
    assert insertion.end is InsertionEnd.SNAP
    last = path.states[-1]
    assert not last.tip.sliding and last.edge.sliding
    assert abs(last.eta_i) == pytest.approx(0.2, abs=1e-3)
    assert not any(not s.tip.sliding and not s.edge.sliding for s in path.states[1:])
    assert insertion.peak_force == pytest.approx(last.force)


def test_the_shipped_insertion_ends_at_the_snap_and_leaves_out_the_blow_after_it():
    """At the shipped speed, kinetic 0.8, (0.3, 0.6), μ_e 0.2: the way in peaks within 5 % of the path's peak
    (measured 1.028) and F drops within 0.02 of the path's snap (0.062 against 0.0559).  Past the snap the indenter
    has lost the shell (F = 0 from ε 0.064 to 0.074), and when it catches up it strikes it: that record reads 1.116 of
    the path's peak, and was the run's "peak" before the way in ended where the indenter lost the shell
    (``insertion_end``)."""
    from mjsnap.pipeline import run

    params = RunParams.of(Opening.from_over_pi(0.6, 0.3), friction=Friction(0.2, 0.2, 0.8), until="snap",
                          cavity_radius=1.0).to_plate()
    result = run(params)
    theory, record, curve = result.theory.insertion, result.to_dict()["insertion"], result.curve
    assert theory["end"] == "snap"
    assert record["peak_force"] == pytest.approx(theory["peak_force"], rel=0.05)
    assert record["drop_eps"] == pytest.approx(theory["end_eps"], abs=0.02)
    whole = int(np.nanargmax(curve.force))
    if curve.force[whole] > record["peak_force"]:   # what the way in leaves out follows a stretch without contact
        between = (curve.eps > record["drop_eps"]) & (np.arange(len(curve.eps)) < whole)
        assert (curve.force[between] == 0.0).any()


def test_the_way_in_ends_where_the_indenter_first_loses_the_shell():
    from mjsnap.analysis.insertion import drop_eps, insertion_end, release_eps

    eps = np.arange(0.0, 0.3, 0.002)
    rise = np.where(eps < 0.1, 20.0 * eps, 0.0)                 # a snap at 0.1: F from 2 to 0
    blow = np.where(np.abs(eps - 0.16) < 1e-3, 5.0, 0.0)        # then the indenter strikes the shell
    force = rise * (1.0 + 0.15 * np.sin(eps / 0.004)) + blow    # ringing of ±15 %
    end = insertion_end(force)
    assert eps[end] == pytest.approx(0.1, abs=0.003) and np.all(force[end:end + 10] == 0.0)
    assert force[:end].max() < 2.4
    assert drop_eps(eps, force) == pytest.approx(0.1, abs=0.003)
    assert release_eps(eps, force) == pytest.approx(0.1, abs=0.003)   # 2 % of the way in's peak, not of the blow
    # a stick-slip's drop is no end: F falls to a fifth at the first slip and then rises past it, always pressed
    stick_slip = np.where(eps < 0.01, 27.0 * eps, 0.05 + 3.0 * (eps - 0.01))
    assert insertion_end(stick_slip) == len(eps)
    assert drop_eps(eps, stick_slip) is None
    late = np.r_[np.zeros(5), stick_slip[:-5]]                  # a gap before the first touch is no end either
    assert insertion_end(late) == len(eps)


@pytest.mark.parametrize("kinetic", [0.8, None])
def test_the_slow_simulated_insertion_snaps_where_its_path_does(kinetic):
    """The simulation as the independent reference of a snap (issue 24, part 2): at a quarter of the paper's speed the
    load cell's largest record is within 5 % of the path's peak (measured 0.981 with kinetic 0.8, 0.984 without; 0.906
    against the held branch's peak of the last paragraph), and F falls below half of it within 0.02 of the path's
    snap (measured 0.056 against 0.0559 and 0.076 against 0.068)."""
    from mjsnap.pipeline import run

    params = RunParams.of(Opening.from_over_pi(0.6, 0.3), friction=Friction(0.2, 0.2, kinetic), until="snap",
                          cavity_radius=1.0).to_plate()
    params = params.with_changes(loading=dataclasses.replace(params.loading, speed=0.00375))
    result = run(params)
    theory, record = result.theory.insertion, result.to_dict()["insertion"]
    assert theory["end"] == "snap"
    assert record["peak_force"] == pytest.approx(theory["peak_force"], rel=0.05)
    assert record["drop_eps"] == pytest.approx(theory["end_eps"], abs=0.02)


def _tips_dropped(result, low: float, high: float) -> float:
    """The share of records over ε in [low, high] in which an indenter tip's normal force is zero."""
    curve = result.curve
    tips = [j for j, role in enumerate(curve.roles) if role.name in ("tip-left", "tip-right")]
    window = (curve.eps > low) & (curve.eps < high)
    return float(np.mean(curve.normal_force[window][:, tips] == 0.0))


def test_the_release_at_light_load_is_the_paths_once_the_indenters_tips_hold():
    """Part 2's release miss, explained (PETG, (0.35, 0.6), μ_e 0.4, kinetic 1): the path lets the shell go at ε 0.699,
    where F falls below 2 % of its peak on a tail that falls by 0.12 B/R² per unit ε, so 0.02 in ε is 0.6 % of the
    peak.  At the default speed the indenter's tips chatter on that tail (zero normal force in 12.7 % of the records
    over ε 0.55–0.70, measured; 10.7 % at dt/2) and the run lets go at 0.690 (0.678 at dt/2, the miss); at half the
    speed they hold in every record and it lets go at 0.700 (at a quarter 0.700 too; at 2N they hold, 0.694): the
    light load's chatter, not the release's mechanics, moved it."""
    from mjsnap.pipeline import run

    params = RunParams.of(Opening.from_over_pi(0.6, 0.35), friction=Friction(0.2, 0.4, None), until="snap",
                          cavity_radius=1.0).to_plate()
    slow = params.with_changes(loading=dataclasses.replace(params.loading, speed=0.5 * params.loading.speed))
    shipped, halved = run(params), run(slow)
    path_release = shipped.theory.insertion["release_eps"]
    assert 0.6 < path_release < 0.72
    assert _tips_dropped(shipped, 0.55, path_release) > 0.05
    assert _tips_dropped(halved, 0.55, path_release) < 0.01
    assert halved.to_dict()["insertion"]["release_eps"] == pytest.approx(path_release, abs=0.005)
