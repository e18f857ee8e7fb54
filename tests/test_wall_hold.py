"""The cavity wall's friction reference, fast while a tip is held inside its cone and slow while it slides
(``engines.mujoco.wall_hold``; issue 24, part 3).  Tested: the switch follows the contact's state (a tip sliding up the
wall keeps the slow reference, which keeps it on the wall), a sliding pull-out is the one it was without the switch,
and the lock it lets a slow pull keep is the theory's whatever the switch's threshold (``HELD_CONE_FRACTION``)."""

import dataclasses

import numpy as np
import pytest
from pullouts import THIN, against_the_lock_held_where_the_run_holds, slow_pull

from mjsnap.engines.mujoco import wall_hold
from mjsnap.engines.mujoco.contacts import friction_rows
from mjsnap.engines.mujoco.layout import ModelLayout
from mjsnap.engines.mujoco.loop import simulate
from mjsnap.engines.mujoco.numerics import Numerics
from mjsnap.params import RunParams
from mjsnap.pipeline import analyse
from mjsnap.scenario import Friction, Opening, Rod


class _ReferenceProbe:
    """Per control step of the pull-out, each of the tips' paired wall contacts' friction ratio |F_t|/F_n
    (``contacts.friction_rows``) and its pair's reference t_f (the rest of the shell keeps automatic contacts)."""

    def __init__(self, params: RunParams) -> None:
        self.rods = [p.name for p in ModelLayout.of(params).primitives if isinstance(p, Rod)]
        self.samples: list[tuple[float, float, float]] = []
        self._wall, self._pair_of = frozenset(), {}   # looked up in the first model it sees

    def __call__(self, model, data, travel: float) -> None:
        if not self._wall:
            self._wall = frozenset(model.geom(name).id for name in self.rods)
            self._pair_of = {(int(g1), int(g2)): k for k, (g1, g2) in enumerate(zip(model.pair_geom1, model.pair_geom2))}
        for row in friction_rows(data, self._wall):
            pair = self._pair_of.get(row.geoms, self._pair_of.get(row.geoms[::-1]))
            if pair is not None:
                ratio = np.linalg.norm(row.force) / row.normal_force if row.normal_force > 0 else 0.0
                self.samples.append((travel, ratio, float(model.pair_solreffriction[pair, 0])))


def _sliding_pull(numerics: Numerics = Numerics()):
    """(0.35, 0.55), μ_e 0.2, thin, the shipped speed: the tips slide up the wall for long (tests/test_extraction_sim)."""
    params = RunParams.of(Opening.from_over_pi(0.55, 0.35), material=THIN, friction=Friction(0.2, 0.2, None),
                          until="extract", cavity_radius=1.0, numerics=numerics).to_plate()
    probe = _ReferenceProbe(params)
    return params, analyse(params, simulate(params, on_pull=probe)), probe


def test_a_tip_sliding_up_the_wall_keeps_the_slow_reference_and_its_pull():
    """Where a tip's wall contact is on its cone (sliding: |F_t| = μ F_n by the noslip pass) its pairs carry the
    pins' slow t_f = 0.4 (the switch reads the previous control step, so a few samples at a slide's start are
    held fast); well inside it, 2 dt.  Measured: all 1788 sliding samples slow, 20 of the 21 held ones fast (the
    pull's start, before the tips slip; the other is the control step after).  The pull while the tips slide is the
    one without the switch (``held_friction_steps`` None): the smoothed peak within 0.5 % (measured 0.14302 against
    0.14303)."""
    params, result, probe = _sliding_pull()
    travel, ratio, timeconst = np.array(probe.samples).T
    mu = 0.2
    sliding, held = ratio > 0.99 * mu, ratio < 0.8 * mu
    assert sliding.sum() > 1000 and held.sum() > 10
    shipped = params.numerics
    assert np.mean(timeconst[sliding] == shipped.friction_timeconst) > 0.99
    assert np.mean(timeconst[held] == shipped.held_friction_steps * shipped.timestep) > 0.9
    _, creeping, _ = _sliding_pull(dataclasses.replace(Numerics(), held_friction_steps=None))
    peak = result.to_dict()["insertion"]["extraction"]["smoothed_peak_force"]
    assert peak == pytest.approx(creeping.to_dict()["insertion"]["extraction"]["smoothed_peak_force"], rel=0.005)


@pytest.mark.parametrize("fraction", [0.8, 0.95])
def test_the_lock_it_keeps_is_the_theorys_whatever_the_threshold(fraction, monkeypatch):
    """(0.25, 0.6), pushed in at μ_e 0.2, levelled and pulled at 0.4 at half the speed (tests/test_turned_rest.py runs
    the shipped 0.9): with a tip counted held below 0.8 or 0.95 of its cone the pull jams as the lock says, its
    smoothed peak within 1 % of the lock held where the run's tip is (measured 1.0054, 1.0054 and 1.0055 at 0.8, 0.9
    and 0.95; the tip held 0.032–0.043 rad below its corner)."""
    monkeypatch.setattr(wall_hold, "HELD_CONE_FRACTION", fraction)
    opening = Opening.from_over_pi(0.6, 0.25)
    _, result, _ = slow_pull(opening)
    smooth, k, lock, _ = against_the_lock_held_where_the_run_holds(result, opening)
    pulled = result.insertion.extraction
    assert not pulled.extracted
    assert lock.opens < pulled.travel[k] < lock.closes
    assert smooth[k] / lock.peak[0] == pytest.approx(1.0, abs=0.01)
