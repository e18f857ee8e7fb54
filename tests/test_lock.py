"""The lock of a tip left behind at the pull-out's snap (issue 24, part 3; ``theory.quasistatic.lock``): the held
half, pinned at the hook and held by the wall, checked against an independent integration of its elastica, the
moment-free ends' closed form and virtual work; the statuses; the command line.  The slow run that locks is
compared with this theory in tests/test_turned_rest.py."""

import json
import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from mjsnap.cli import main
from mjsnap.scenario import Friction, Opening
from mjsnap.theory.quasistatic import LockStatus, follow_extraction, follow_lock
from mjsnap.theory.quasistatic.extraction_system import Cavity, EndContact, Reach
from mjsnap.theory.quasistatic.lock import LockContact, PinnedHalf

OPENING = Opening.from_over_pi(0.6, 0.3)
FRICTION = Friction(0.2, 0.4, None)


@pytest.fixture(scope="module")
def lock():
    return follow_lock(OPENING, FRICTION, path=follow_extraction(OPENING, FRICTION))


def _state(lock, contact: LockContact, near: float):
    return min((s for s in lock.states if s.contact is contact), key=lambda s: abs(s.travel - near))


def _integrated(system: PinnedHalf, z: np.ndarray):
    """The held half's elastica integrated from the hook by scipy's RK45: ϑ'' = P_x sin ϑ − P_y cos ϑ from ϑ(0)
    (the solver's) and ϑ'(0) = 1, the hook's moment-free end; returns the end's (x, y), tangent angle and ϑ'."""
    theta, p_x, p_y, length, y0 = system.split(z)

    def rhs(_, u):
        return [u[1], p_x * math.sin(u[0]) - p_y * math.cos(u[0]), math.cos(u[0]), math.sin(u[0])]

    end = solve_ivp(rhs, (0.0, float(length)), [float(theta[0]), 1.0, 0.0, float(y0)], rtol=1e-11, atol=1e-12).y[:, -1]
    return end[2], end[3], end[0], end[1]


@pytest.mark.parametrize(("contact", "near"), [(LockContact.TIP, 0.4), (LockContact.ALONG, 0.8)])
def test_the_held_half_is_its_elastica_moment_free_at_both_ends_on_the_wall(lock, contact, near):
    """Integrated on its own from the hook (moment-free there), the held half ends moment-free (ϑ' = 1) on the wall
    (the circle of radius R): at the tip, held at the corner's angle, or where it leaves the wall tangent to it, the
    rest of its arc along the wall to the tip at that angle.  And the internal force lies along the chord from the
    hook to there: with no moment at either end, (r(L) − r(0)) × P = M(L) − M(0) = 0."""
    state = _state(lock, contact, near)
    assert abs(state.travel - near) < 0.02
    cavity = Cavity.of(OPENING, 1.0)
    system = PinnedHalf(OPENING, cavity, along=contact is LockContact.ALONG)
    x, y, angle, curvature = _integrated(system, state.z)
    assert curvature == pytest.approx(1.0, abs=1e-7)
    radius = math.hypot(x, y - cavity.wall_y)
    assert radius == pytest.approx(1.0, abs=1e-7)
    alpha = 0.5 * math.pi + math.atan((y - cavity.wall_y) / x)
    assert alpha + state.along == pytest.approx(cavity.corner_angle, abs=1e-7)
    if contact is LockContact.ALONG:
        assert state.along > 0.1
        wall_tangent = math.atan2(x, -(y - cavity.wall_y))     # toward the corner
        assert math.sin(angle - wall_tangent) == pytest.approx(0.0, abs=1e-7)
    _, p_x, p_y, _, y0 = system.split(state.z)
    chord = np.array([x, y - float(y0)])
    assert abs(chord[0] * p_y - chord[1] * p_x) / (np.linalg.norm(chord) * math.hypot(p_x, p_y)) < 1e-7


def test_the_locks_pull_is_the_work_it_stores():
    """Held, nothing slides and the hook's horizontal force does no work (the hook rises straight), so the pull is
    dU/dtravel of the held half's bending energy: by central differences of ±1e-4 R, at a tip state and along the
    wall, to 1e-5 of the pull."""
    for near in (0.4, 0.8):
        lock = follow_lock(OPENING, FRICTION, path=follow_extraction(OPENING, FRICTION), travel_max=near)
        state, h = lock.states[-1], 1e-4
        contact = state.contact
        system = PinnedHalf(OPENING, Cavity.of(OPENING, 1.0), along=contact is LockContact.ALONG)
        y0 = float(system.split(state.z)[4])
        end = EndContact(Reach.WALL, 0, lock.held_angle)
        energies = []
        for dy in (-h, h):
            z, _, ok = system.solve(state.z, y0 + dy, end, 0.4)
            assert ok
            energies.append(system.bending_energy(z))
        assert (energies[1] - energies[0]) / (2 * h) == pytest.approx(state.pull, rel=1e-5)


def test_the_window_and_the_peak(lock):
    """(0.3, 0.6), μ_e 0.4: the window opens 0.051 R past the path's snap and closes at 1.383 R, where the tip needs
    more than μ_e toward the bottom (the ratio crosses +0.4 there, −0.4 where it opens); the pull peaks inside it with
    the end along the wall.  A held lock's pull is friction's to hold, not to set: at μ_e 0.5 the same to 1e-9."""
    assert lock.status is LockStatus.SLIPS and "slips down the wall" in lock.message
    assert 0.0 < lock.opens - lock.snap_travel < 0.1 and lock.closes > 1.3
    held = lock.held()
    ratios = np.array([s.ratio for s in lock.states])
    assert np.all(np.abs(ratios[held]) <= 0.4) and ratios[0] < -0.4 and ratios[-1] > 0.4
    peak, where = lock.peak
    assert lock.opens < where < lock.closes
    assert _state(lock, LockContact.ALONG, where).travel == pytest.approx(where, abs=1e-9)
    grippier = follow_lock(OPENING, Friction(0.2, 0.5, None), path=follow_extraction(OPENING, FRICTION))
    assert grippier.peak[0] == pytest.approx(peak, rel=1e-9)
    assert grippier.opens < lock.opens and grippier.closes > lock.closes


def _over_the_walls_centre(lock, opening: Opening) -> tuple[np.ndarray, np.ndarray]:
    """Each state's hook height above the wall's centre (R), and whether its end lies along the wall."""
    centre = Cavity.of(opening, 1.0).wall_y
    return (np.array([s.z[-1] for s in lock.states]) - centre,
            np.array([s.contact is LockContact.ALONG for s in lock.states]))


def test_with_its_end_along_the_wall_the_held_half_depends_on_phi_plus_psi_alone(lock):
    """Where the held half's end lies along the wall, that part fits the wall unloaded, so only the loaded part
    counts: its length L and the angle β where it leaves the wall, tangent to it, with the tip at the corner,
    α_h = π − Ψ from the wall's bottom: β = α_h − (Φ − L), so L − β = Φ + Ψ − π.  At a given hook height above the
    wall's centre the state is then the same for every opening with the same Φ + Ψ: the pull of (0.35, 0.55) and
    (0.25, 0.65) is (0.3, 0.6)'s there (measured within 1.2e-4, the interpolation's error at the travel step), and
    so is the lock's peak, which lies along the wall (1.09173, 1.09176, 1.09175).  With the tip alone on the wall
    the openings differ (by up to 53 and 60 % here)."""
    height, along = _over_the_walls_centre(lock, OPENING)
    assert along.sum() > 20
    for phi, psi in ((0.55, 0.35), (0.65, 0.25)):
        opening = Opening.from_over_pi(phi, psi)
        other = follow_lock(opening, FRICTION, path=follow_extraction(opening, FRICTION))
        their_height, their_along = _over_the_walls_centre(other, opening)
        assert Cavity.of(opening, 1.0).corner_angle == pytest.approx(math.pi - opening.psi, abs=1e-12)
        shared = their_along & (their_height > height[along].min()) & (their_height < height[along].max())
        assert shared.sum() > 20
        theirs = np.interp(their_height[shared], height, lock.pull)
        assert np.max(np.abs(other.pull[shared] / theirs - 1.0)) < 1e-3
        assert other.peak[0] == pytest.approx(lock.peak[0], rel=1e-3)
        tip = ~their_along & (their_height > height.min()) & (their_height < height.max())
        assert np.max(np.abs(other.pull[tip] / np.interp(their_height[tip], height, lock.pull) - 1.0)) > 0.05


@pytest.mark.filterwarnings("ignore:phi = 0.5 is outside")
def test_no_lock_without_a_snap_over_the_corners_or_on_a_wider_wall():
    """(0.2, 0.5), μ_e 0.4 snaps by a limit point with the corner on the shell, no tip left on the wall: no lock.
    A cavity wider than the shell: the held half's end cannot lie along its wall, which the model needs."""
    opening = Opening.from_over_pi(0.5, 0.2)
    path = follow_extraction(opening, FRICTION)
    assert path.status.value == "snapped"
    assert follow_lock(opening, FRICTION, path=path).status is LockStatus.NO_LOCK
    wider = follow_lock(OPENING, FRICTION, path=follow_extraction(OPENING, FRICTION, cavity_radius=1.1),
                        cavity_radius=1.1)
    assert wider.status is LockStatus.NOT_MODELLED and "cavity_radius = 1.1" in wider.message


def test_the_command_line_gives_the_lock(lock, capsys):
    """``mjsnap quasistatic --until extract``: the lock in the text and under ``lock`` in --json, the theory's."""
    args = ["quasistatic", "--phi", "0.6", "--psi", "0.3", "--mu-e", "0.4", "--no-kinetic", "--until", "extract"]
    assert main(args) == 0
    text = capsys.readouterr().out
    assert f"its pull peaks at {lock.peak[0]:.4g} B/R²" in text and "a slow pull may lock here" in text
    assert main(args + ["--json"]) == 0
    record = json.loads(capsys.readouterr().out)["lock"]
    assert record["peak_force"] == pytest.approx(lock.peak[0], rel=1e-12)
    assert record["closes"] == pytest.approx(lock.closes, rel=1e-12)


def test_the_locks_step_and_nodes_are_converged(lock):
    """The shipped travel step (0.01 R) against a tenth of it, with twice the Chebyshev nodes: the peak to 1e-4 of
    itself, the window's ends to 1e-4 R (measured 4.2e-5, 4.9e-6 and 9.2e-6 R); the nodes alone to 1e-8."""
    from mjsnap.theory.quasistatic.lock import TRAVEL_STEP

    finer = follow_lock(OPENING, FRICTION, path=follow_extraction(OPENING, FRICTION, nodes=48), step=0.1 * TRAVEL_STEP)
    assert lock.peak[0] == pytest.approx(finer.peak[0], rel=1e-4)
    assert lock.opens == pytest.approx(finer.opens, abs=1e-4) and lock.closes == pytest.approx(finer.closes, abs=1e-4)
    noded = follow_lock(OPENING, FRICTION, path=follow_extraction(OPENING, FRICTION, nodes=48))
    assert noded.peak[0] == pytest.approx(lock.peak[0], rel=1e-8)


def test_the_api_gives_the_lock_as_a_result(lock):
    """``mjsnap.quasistatic(until="extract").lock()``: the same lock, with the results' pattern (``success``,
    ``to_dict()`` that JSON takes, ``columns()``); a wider cavity is not modelled and says so (``success`` False)."""
    import mjsnap

    path = mjsnap.quasistatic(phi=0.6, psi=0.3, mu_e=0.4, kinetic_ratio=None, until="extract")
    again = path.lock()
    assert again.success and again.peak == lock.peak and again.closes == lock.closes
    record = json.loads(json.dumps(again.to_dict()))
    assert record["peak_force"] == lock.peak[0] and len(record["hook_force"]) == len(lock.states)
    assert np.array_equal(again.columns()["force"], lock.pull)
    wider = mjsnap.quasistatic(phi=0.6, psi=0.3, mu_e=0.4, until="extract", cavity_radius=1.2).lock()
    assert not wider.success and "cavity_radius" in wider.message


def test_a_slow_pull_may_lock_where_a_sliding_tip_can_stop_soon_after_the_snap(lock):
    """``may_lock``: where a sliding tip left behind can stop within ``MAY_LOCK_WITHIN`` of the snap.  At (0.3, 0.6),
    μ_e 0.4 that is 0.051 R past it with kinetic 1 (the slow run jams) and 0.304 R with kinetic 0.8 (the tip goes
    over its corner first and the shell comes out): both runs are in tests/test_turned_rest.py."""
    assert lock.may_lock and lock.delay == pytest.approx(0.051, abs=0.001)
    kinetic = Friction(0.2, 0.4, 0.8)
    sliding = follow_lock(OPENING, kinetic, path=follow_extraction(OPENING, kinetic))
    assert not sliding.may_lock and sliding.delay == pytest.approx(0.304, abs=0.001)
    assert sliding.summary()["may_lock"] is False and lock.summary()["delay"] == lock.delay
