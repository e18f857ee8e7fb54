"""An offset shell in the whole shell's theory (issue 25, part 1): the shell's axis 0.03 R to the right of the hole's.

The shell first rests on the corner nearer its axis; the far corner is a gap below it (open) until the shell comes
down on it (a ``touch`` event).  References: the aligned path as the offset vanishes, the simulation (thin strip),
and, where the near corner cannot hold the shell, Coulomb's law in closed form."""

from __future__ import annotations

import json
import math
import subprocess
import sys

import numpy as np
import pytest

from mjsnap.scenario import Friction, Opening
from mjsnap.theory.quasistatic import EventKind
from mjsnap.theory.quasistatic.whole import follow_whole
from mjsnap.theory.quasistatic.whole_system import Corners, WholeShell

OPENING = Opening.from_over_pi(0.75, 0.15)
HELD = Friction(0.2, 5.0, 0.8)   # the corners held, the tips at μ_i 0.2 (they hold too)
OFFSET = 0.03
THIN = 5e-5


def test_as_the_offset_vanishes_the_path_is_the_aligned_one():
    """The far corner's gap goes with the offset, and the path goes to the aligned one at first order: the largest
    difference in F falls tenfold (to 1e-3) with the offset from 1e-6 to 1e-7 R (measured 10.00005 held, 10.00001 at
    μ 0.2), through the corners' slips at μ 0.2 and with the corners held, with the same events past ε = 1e-4 and
    the same contacts' states at the end."""
    for friction in (HELD, Friction(0.2, 0.2, 0.8)):
        aligned = follow_whole(OPENING, friction, 0.3)
        differences = []
        for offset in (1e-6, 1e-7):
            nudged = follow_whole(OPENING, friction, 0.3, offset=offset)
            assert nudged.status == aligned.status
            # at ε ~ offset the near corner alone may slip and stick before the far one touches; later, the same
            assert [(e.contact, e.kind) for e in nudged.events if e.eps > 1e-4] == \
                [(e.contact, e.kind) for e in aligned.events if e.eps > 1e-4]
            assert [c.name for c in nudged.states[-1].states] == [c.name for c in aligned.states[-1].states]
            differences.append(np.abs(nudged.force - aligned.force).max())
        assert differences[0] / differences[1] == pytest.approx(10.0, rel=1e-3)
        assert differences[1] < 1e-5


def test_the_far_corner_starts_open_at_the_gap_the_geometry_gives():
    """At ε = 0 the near corner touches the unloaded centreline and the far one is below it by the arc's rise between
    them: cos-law geometry of the unit circle, in closed form."""
    corners = Corners.of(OPENING, OFFSET)
    system = WholeShell(OPENING, 20, corners)
    z0 = system.unloaded()
    half = math.sin(OPENING.psi)
    near, far = half - OFFSET, half + OFFSET
    # the far corner's distance to the unit circle through the near one, along the radius
    centre = math.sqrt(1 - near**2)
    expected = 1.0 - math.hypot(far, centre)
    assert system.gap(z0, "edge-right") == pytest.approx(0.0, abs=1e-12)
    assert system.gap(z0, "edge-left") == pytest.approx(-expected, rel=1e-9)
    path = follow_whole(OPENING, HELD, 0.3)
    assert path.states[0].states[1].open is False   # aligned: both corners touch from the start
    assert follow_whole(OPENING, HELD, 0.01, offset=OFFSET).states[-1].states[1].open


@pytest.fixture(scope="module")
def held_run():
    import mjsnap

    return mjsnap.run(phi=0.75, psi=0.15, mu_i=0.2, mu_e=5.0, offset=OFFSET, material=mjsnap.Material(thickness=THIN))


def test_an_offset_shell_against_the_simulation(held_run):
    """Thin strip, corners held: F within 1 % of the path (median; measured 0.30 %) over ε ∈ [0.05, 0.3] away from
    the far corner's touch, where the simulated shell hits the corner and rings (3.4 % right after it at the default
    speed; the next test shows it is inertia); the touch at the same ε (within the records' 0.002); the chord's
    turn within 0.1°."""
    path = follow_whole(OPENING, HELD, 0.3, points=121, offset=OFFSET)
    (touch,) = path.events
    assert (touch.contact, touch.kind) == ("edge-left", EventKind.TOUCH)
    curve = held_run.curve
    eps, force = curve.eps, curve.force
    window = (eps >= 0.05) & (eps <= 0.3)
    eps, force = eps[window], force[window]
    error = force / np.interp(eps, path.eps, path.force) - 1.0
    away = (eps < touch.eps) | (eps > touch.eps + 0.03)
    assert np.median(np.abs(error)) < 0.01
    assert np.abs(error[away]).max() < 0.02
    eps = curve.eps
    left = [r.name for r in curve.roles].index("edge-left")
    first_touch = eps[np.argmax(curve.normal_force[:, left] > 0)]
    assert abs(first_touch - touch.eps) < 0.003
    theory_turn = WholeShell(OPENING, 20, Corners.of(OPENING, OFFSET)).chord_rotation_deg(path.states[-1].z)
    assert abs(held_run.to_dict()["sides"]["rotation_deg"] - theory_turn) < 0.1
    # the run's own theory is this path
    assert held_run.to_dict()["theory"]["quasistatic"]["events"][0]["kind"] == "touch"


def test_the_overshoot_after_the_touch_is_inertia(held_run):
    """Right after the far corner's touch the simulated force overshoots the path; at half the loading speed the
    overshoot is less than half (measured 3.4 % → 1.2 %): the shell's momentum as it comes down on the corner."""
    import mjsnap

    path = follow_whole(OPENING, HELD, 0.12, points=49, offset=OFFSET)
    touch = path.events[0].eps
    slow = mjsnap.run(phi=0.75, psi=0.15, mu_i=0.2, mu_e=5.0, offset=OFFSET, material=mjsnap.Material(thickness=THIN),
                      eps_max=0.12, speed=0.0075)

    def overshoot(curve) -> float:
        window = (curve.eps > touch) & (curve.eps < touch + 0.03)
        return float(np.abs(curve.force[window] / np.interp(curve.eps[window], path.eps, path.force) - 1).max())

    assert overshoot(slow.curve) < 0.5 * overshoot(held_run.curve)


def test_a_near_corner_that_cannot_hold_the_shell_lets_it_slide_over():
    """μ 0.2 everywhere: held, the near corner needs a ratio above 0.2; sliding, it pushes the shell sideways harder
    than both tips' friction can hold (Coulomb in closed form at the contact's angle): no equilibrium, the path says
    the shell slides as a rigid body at once.  The simulated shell does slide over: its far corner is met at
    ε ≈ 0.024, a third of the ε of the held shell's touch."""
    import mjsnap

    mu = 0.2
    near = math.sin(OPENING.psi) - OFFSET
    angle = math.asin(near)            # the shell's tangent at the near corner, unloaded
    # the corner's push per unit normal force, sliding inward at the kinetic μ (friction on the shell along +t)
    kinetic = 0.8 * mu
    sideways = math.sin(angle) - kinetic * math.cos(angle)
    down = math.cos(angle) + kinetic * math.sin(angle)
    assert sideways / down > mu        # more than the tips' friction, μ_i times their pushes, can balance
    path = follow_whole(OPENING, Friction(mu, mu, 0.8), 0.3, offset=OFFSET)
    assert path.status.value == "snapped" and "rigid body" in path.message
    run = mjsnap.run(phi=0.75, psi=0.15, mu_i=mu, mu_e=mu, offset=OFFSET, material=mjsnap.Material(thickness=THIN),
                     eps_max=0.05)
    left = [r.name for r in run.curve.roles].index("edge-left")
    first_touch = run.curve.eps[np.argmax(run.curve.normal_force[:, left] > 0)]
    held_touch = follow_whole(OPENING, HELD, 0.1, offset=OFFSET).events[0].eps
    assert first_touch < 0.5 * held_touch


def test_quasistatic_takes_the_offset():
    out = subprocess.run([sys.executable, "-m", "mjsnap", "quasistatic", "--phi", "0.75", "--psi", "0.15", "--mu-e", "5",
                          "--offset", "0.03", "--json"], capture_output=True, text=True, check=True).stdout
    record = json.loads(out)
    assert record["whole_shell"] and record["offset"] == 0.03
    assert [e["kind"] for e in record["events"]] == ["touch"]
    assert abs(record["normal_edge_left"][1]) < 1e-12 and record["normal_edge_left"][-1] > 0
