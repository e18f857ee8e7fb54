"""The quasi-static engine (issue 27, part 3): a sweep's points from the theory's path, stored as simulations are.

References: the pinned elastica (another solver) for the engine's force, the simulation (MuJoCo) for its modes,
the elastica's Brent-refined onset for its first slip, the database read back with csv and sqlite3."""

import csv
import dataclasses
import json
import sqlite3

import numpy as np
import pytest

import mjsnap
from mjsnap.api import run_params
from mjsnap.cli import main
from mjsnap.pipeline import run
from mjsnap.scenario import Opening
from mjsnap.theory.elastica import follow_path


def _engine(**kw):
    return run(dataclasses.replace(run_params(**kw), engine="quasistatic"))


#: A strip (and pins) thin enough that the engine's path, which has the run's strip (``ContactOffsets``), is the thin
#: elastica's: τ = t/2R = 5e-7, and the strip's effect on F is first order in it (tests/test_thick_theory.py).
VANISHING = dict(material=mjsnap.Material(thickness=2e-8), corner_radius=1e-9)


def test_a_pinned_point_is_the_elastica():
    """(0.75, 0.15), μ 5 (nothing slips): the engine's force on every record is the pinned elastica's, a different
    solver of the same equations, to 1e-5 (a vanishing strip, τ = 5e-7: the elastica is thin)."""
    result = _engine(phi=0.75, psi=0.15, mu_i=5.0, mu_e=5.0, eps_max=0.2, **VANISHING)
    assert result.status == "completed" and result.mode.value == "pinning" and not result.events
    pinned = follow_path(Opening.from_over_pi(0.75, 0.15), 0.2, points=21)
    assert np.allclose(np.interp(pinned.eps, result.curve.eps, result.curve.force), pinned.force, rtol=1e-5, atol=1e-9)
    assert len(result.curve.eps) == 101                                    # a record every 0.002, as a run's


def test_its_first_slip_is_the_elastica_onset():
    """(0.15, 0.8), μ_i 0.18, corners held: the tips slip inward at the elastica's onset (0.059), to one record."""
    result = _engine(phi=0.8, psi=0.15, mu_i=0.18, mu_e=5.0, **VANISHING)
    first = result.events[0]
    assert first.slip.value == "tip-inward" and result.mode.value == "folding"
    assert first.eps == pytest.approx(result.theory.elastica_eps_first_slip, abs=0.002 + 1e-9)


@pytest.mark.parametrize("phi, psi, mu, mode", [(0.6, 0.15, 0.2, "unfolding"), (0.9, 0.35, 0.2, "folding"),
                                                (0.75, 0.15, 5.0, "pinning")])
def test_its_modes_are_the_simulations(phi, psi, mu, mode):
    """The paper's three canonical points: the engine's mode is the one MuJoCo simulates (thin strip)."""
    thin = mjsnap.Material(thickness=5e-5)
    simulated = mjsnap.run(phi=phi, psi=psi, mu_i=mu, mu_e=mu, eps_max=0.1, material=thin)
    engine = _engine(phi=phi, psi=psi, mu_i=mu, mu_e=mu, eps_max=0.1, material=thin)
    assert simulated.mode.value == engine.mode.value == mode
    # the same contacts slide, the same way, over the run
    assert {(e.contact, e.slip) for e in engine.events} == {(e.contact, e.slip) for e in simulated.events}


def test_a_sweep_on_it_is_a_sweep(tmp_path, capsys):
    """The whole chain on the engine's points: sweep, export (read back with csv), compare; the option set records
    the engine, so the same grid simulated is another option set, never a mix."""
    db = tmp_path / "q.db"
    grid = ["--phi", "0.6,0.75,0.9", "--psi", "0.15,0.35"]
    assert main(["sweep", *grid, "--engine", "quasistatic", "--db", str(db), "--jobs", "1", "--quiet"]) == 0
    assert main(["export", str(db), "--csv", str(tmp_path / "q.csv"), "--quiet"]) == 0
    rows = list(csv.DictReader(open(tmp_path / "q.csv")))
    assert len(rows) == 6 and {r["engine"] for r in rows} == {"quasistatic"}
    assert {(r["phi"], r["psi"], r["mode"]) for r in rows} >= {("0.6", "0.15", "unfolding"), ("0.9", "0.35", "folding")}
    with sqlite3.connect(db) as connection:
        options = [json.loads(o) for (o,) in connection.execute("SELECT options FROM option_sets")]
    assert [o.get("engine") for o in options] == ["quasistatic"]
    assert main(["compare", str(db), "--quiet"]) == 0
    capsys.readouterr()


def test_the_api_sweeps_on_it(tmp_path):
    report = mjsnap.sweep(phi=[0.6, 0.75], psi=0.15, db=tmp_path / "a.db", engine="quasistatic", progress=False)
    assert report.success
    points = mjsnap.load_sweep(tmp_path / "a.db")
    assert sorted(p.mode.value for p in points) == ["edge-outward", "unfolding"]
    assert {p.params.engine for p in points} == {"quasistatic"}            # read back with the engine it ran on
    with pytest.raises(mjsnap.InputError, match="engine"):
        mjsnap.sweep(phi=0.6, psi=0.15, db=tmp_path / "b.db", engine="quasistatic", offset=[0, 0.01], progress=False)


def test_its_estimate_is_its_own():
    """A sweep's estimate before it starts: the engine's points take no steps, so a slower loading (twice the
    simulated steps) leaves their estimate alone, and they cost less than a simulated point."""
    from mjsnap.batch.sweep import estimated_run_seconds

    simulated = run_params(phi=0.75, psi=0.15)
    slower = run_params(phi=0.75, psi=0.15, speed=0.0075)
    engine, engine_slower = (dataclasses.replace(p, engine="quasistatic") for p in (simulated, slower))
    assert estimated_run_seconds([engine_slower] * 100, 1) == estimated_run_seconds([engine] * 100, 1)
    assert estimated_run_seconds([slower] * 100, 1) > 1.5 * estimated_run_seconds([simulated] * 100, 1)
    assert estimated_run_seconds([engine] * 100, 1) < 0.5 * estimated_run_seconds([simulated] * 100, 1)
