"""The shell at rest on the corners (issue 24, part 3; ``theory.quasistatic.corner_rest``): squeezed between them,
its tips caught on them, held by their friction.  At (Ψ̃, Φ̃) = (0.35, 0.55), μ_e 0.4, kinetic 0.8, the thin shell's
own snap-in (on the indenter's withdrawal) leaves it there, 0.25 R above its natural rest, and its pull-out read
0.814 of the path from the natural rest; from the rest on the corners it follows that rest's own path.

Tested against independent references: the rest's shape against the elastica's first integral under a horizontal end
load (a closed form), its height against virtual work (the hook's force is the bending energy's slope), the path's
energy account, and the simulation: its rest on the corners against the theory's (height and shape), its pull against
the path from there, a shell lodged in the mouth against the same squeezed family with the corners just below its
tips, and at μ_e 0.2, below the friction the rest needs, a shell that does not rest there."""

import math

import numpy as np
import pytest

from mjsnap.analysis.insertion import pull_reference
from mjsnap.errors import InputError
from mjsnap.params import RunParams
from mjsnap.pipeline import run
from mjsnap.scenario import Friction, Material, Opening
from mjsnap.theory.quasistatic.corner_rest import CornerRest, corner_rest, rest_on_corners
from mjsnap.theory.quasistatic.extraction import DEFAULT_POINTS, follow_extraction
from mjsnap.theory.quasistatic.extraction_system import Cavity, EndContact, HangingHalf, Reach

OPENING = Opening.from_over_pi(0.55, 0.35)
THIN = Material(thickness=5e-5)
#: Part 3's target: the smoothed pull-out peak within 5 % of the filtered path's.
PEAK = 0.05


def _held_at_tip(system: HangingHalf, y0: float, guess: np.ndarray) -> np.ndarray:
    z, _, ok = system.solve(guess, y0, EndContact(Reach.CORNER, 0, OPENING.phi), 0.4)
    assert ok
    return z


def test_the_rest_is_an_elastica_under_a_horizontal_squeeze():
    """With P = (P_x, 0) the half shell's ϑ'' = P_x sin ϑ has the first integral ½ϑ'² + P_x cos ϑ = const, and its tip is
    moment-free (ϑ' = 1): so the middle's curvature is √(1 + 2|P_x|(1 − cos ϑ_tip)) (P_x < 0, squeezed), and the tip is at
    the corner.  The friction the rest needs is P's ratio in the shell's frame there, −cot ϑ_tip for a horizontal P."""
    rest = rest_on_corners(OPENING, 0.4)
    cavity = Cavity.of(OPENING, 1.0)
    system = HangingHalf(OPENING, cavity)
    theta, p_x, p_y, length, _ = system.split(rest.z)
    h = 0.5 * float(length)
    middle = float((theta @ system.d1.T)[0]) / h
    x, y, tip_angle = (float(v) for v in system.end_point(rest.z))
    assert abs(float(p_y)) < 1e-10 and float(p_x) < 0.0 and rest.squeeze == pytest.approx(-float(p_x))
    assert middle == pytest.approx(math.sqrt(1.0 + 2.0 * rest.squeeze * (1.0 - math.cos(tip_angle))), rel=1e-6)
    assert (x, y) == (pytest.approx(cavity.corner_x, abs=1e-10), pytest.approx(0.0, abs=1e-10))
    assert float(length) == pytest.approx(OPENING.phi)
    assert rest.needed_ratio == pytest.approx(-1.0 / math.tan(tip_angle), rel=1e-9)
    # 0.25 R above the natural rest on the cavity's bottom, held at 0.4 and not at 0.2
    assert 0.2 < rest.height - (cavity.wall_y - cavity.radius) < 0.3
    assert rest.held and not rest_on_corners(OPENING, 0.2).held


def test_the_rests_height_is_where_the_bending_energy_is_least():
    """Virtual work: with the tip held on the corner the hook's pull is the slope of the bending energy in the
    middle's height, H = dU/dy₀, so the rest (H = 0) is where U(y₀) is least: its central difference vanishes there
    to O(Δ²) while H itself is ±0.2 B/R² at 0.005 R either side (measured)."""
    rest = rest_on_corners(OPENING, 0.4)
    system = HangingHalf(OPENING, Cavity.of(OPENING, 1.0))
    step = 1e-4

    def energy_and_pull(y0: float) -> tuple[float, float]:
        z = _held_at_tip(system, y0, rest.z)
        return 2.0 * system.bending_energy(z), -2.0 * float(system.split(z)[2])

    for offset in (-0.005, 0.0, 0.005):
        y0 = rest.height + offset
        (up, _), (down, _), (_, pull) = energy_and_pull(y0 + step), energy_and_pull(y0 - step), energy_and_pull(y0)
        slope = (up - down) / (2.0 * step)
        assert slope == pytest.approx(pull, abs=1e-5)
        assert abs(pull) < 1e-9 if offset == 0.0 else abs(pull) > 0.1


def test_the_pull_from_the_corners_releases_with_its_energy_accounted():
    """The path from the rest on the corners: no pull at its start, the corners slip toward the middle and let the shell
    go, and the hook's work is the bending energy's change and the corners' friction's to the natural rest's path's
    2e-3 of the work at the shipped step, the remainder falling at least fourfold with the step halved (measured:
    1.4e-4 → 1.0e-5 with kinetic 1, 1.5e-3 → 2.4e-4 with 0.8); below the friction the rest needs there is no such
    path, and it says why."""
    for kinetic in (None, 0.8):
        path = follow_extraction(OPENING, Friction(0.2, 0.4, kinetic), from_corners=True)
        finer = follow_extraction(OPENING, Friction(0.2, 0.4, kinetic), from_corners=True, points=2 * DEFAULT_POINTS - 1)
        assert path.status.value == "released" and path.force[0] == pytest.approx(0.0, abs=1e-9)
        assert [e.kind for e in path.events] == ["slip", "release"]
        assert abs(path.unaccounted) < 2e-3 * path.work
        assert abs(finer.unaccounted) / finer.work < 0.25 * abs(path.unaccounted) / path.work
    low = follow_extraction(OPENING, Friction(0.2, 0.2, None), from_corners=True)
    assert low.status.value == "not_modelled" and "friction ratio of 0.268" in low.message


def test_the_api_and_the_command_line_give_the_path_from_the_corners(capsys):
    """``mjsnap.quasistatic(until="extract", from_corners=True)`` and ``mjsnap quasistatic --until extract
    --from-corners --json``: the same path, starting at the corner rest's height with no pull; the command's record
    says the friction the rest needs.  ``from_corners`` anywhere but the pull-out is refused, naming it."""
    import json

    import mjsnap
    from mjsnap.cli import main

    path = mjsnap.quasistatic(phi=0.55, psi=0.35, mu_e=0.4, until="extract", from_corners=True)
    rest = rest_on_corners(OPENING, 0.4)
    assert path.states[0].y0 == pytest.approx(rest.height) and path.force[0] == pytest.approx(0.0, abs=1e-9)
    assert main(["quasistatic", "--phi", "0.55", "--psi", "0.35", "--mu-e", "0.4", "--until", "extract",
                 "--from-corners", "--json"]) == 0
    record = json.loads(capsys.readouterr().out)
    assert record["extraction"]["peak_force"] == pytest.approx(path.peak[0])
    assert record["corner_rest"]["needed_ratio"] == pytest.approx(rest.needed_ratio) and record["corner_rest"]["held"]
    for bad in ({"from_corners": True}, {"until": "extract", "from_corners": "yes"}):
        with pytest.raises(InputError, match="from_corners"):
            mjsnap.quasistatic(phi=0.55, psi=0.35, **bad)


@pytest.fixture(scope="module")
def runs():
    def pulled(mu_e: float, kinetic):
        params = RunParams.of(OPENING, material=THIN, friction=Friction(0.2, mu_e, kinetic), until="extract",
                              cavity_radius=1.0).to_plate()
        result = run(params)
        pulled_out = result.insertion.extraction
        return params, result.to_dict(), (pulled_out.vertices[0] if pulled_out is not None else result.insertion.final_vertices)

    return {"held": pulled(0.4, 0.8), "slides in": pulled(0.2, 0.8), "lodged": pulled(0.4, None)}


def test_a_snap_in_leaves_the_shell_on_the_corners_and_it_pulls_out_along_that_rests_path(runs):
    """μ_e 0.4, kinetic 0.8: the run rests on the corners (measured: the middle 0.0037 R below the theory's rest, the
    tips 0.0034 R below the corners' centres: within the pins' radius and the strip's half thickness that the thin
    theory leaves out); its smoothed pull within part 3's 5 % of the path from there (measured 1.009; 0.814 of the path from
    the natural rest), and its peak at the path's travel within 0.02 R (0.130 against 0.128)."""
    params, record, _ = runs["held"]
    rest, path = pull_reference(record)
    pulled = record["insertion"]["extraction"]
    assert record["status"] == "snapped_in" and rest == "corners"
    theory = path["corner_rest"]
    contact_size = params.scenario.corner_radius + 0.5 * params.material.thickness / params.material.radius
    assert abs(pulled["rest_height"] - theory["height"]) < contact_size
    assert abs(pulled["smoothed_peak_force"] / path["smoothed_peak_force"] - 1.0) < PEAK
    assert abs(pulled["smoothed_peak_travel"] - path["smoothed_peak_travel"]) < 0.02
    natural = record["theory"]["extraction"]
    assert pulled["smoothed_peak_force"] / natural["smoothed_peak_force"] < 1.0 - PEAK   # the natural rest's path misses


def _theory_at_the_runs_tips(vertices: np.ndarray) -> tuple[HangingHalf, CornerRest, float]:
    """The theory's squeezed shell with its contact placed where the run's is: on the corners, the corner at the run's
    tip; lodged, the corner moved and the contact set below the tip so that the theory's tip lands on the run's.  The
    thin theory's corner is a point; the run's is a pin 0.005 R round touching the strip's surface, so where the
    contact sits is the run's, to be matched, not predicted.  Returns the system, the rest, and its height in the
    run's frame."""
    from scipy.optimize import root

    cavity = Cavity.of(OPENING, 1.0)
    tip_x, tip_y = 0.5 * (vertices[-1][0] - vertices[0][0]), 0.5 * (vertices[-1][1] + vertices[0][1])

    def member(moved: float, below: float):
        system = HangingHalf(OPENING, Cavity(cavity.corner_x + moved, cavity.wall_y, cavity.radius))
        rest = corner_rest(system, 0.4, cavity.wall_y - cavity.radius, below_tip=below)
        x, _, angle = (float(v) for v in system.end_point(rest.z))
        free = OPENING.phi - float(system.split(rest.z)[3])
        return system, rest, (x + math.sin(angle + free) - math.sin(angle), rest.tip_height)

    if tip_y <= 0.0:   # on the corners: the tip is the contact, the run's frame lower by its depth
        system, rest, _ = member(tip_x - cavity.corner_x, 0.0)
        return system, rest, rest.height + tip_y
    fit = root(lambda p: np.subtract(member(*p)[2], (tip_x, tip_y)), [0.0, tip_y], tol=1e-12)
    assert fit.success
    system, rest, _ = member(*fit.x)
    return system, rest, rest.height


def _moments_over_theory(vertices: np.ndarray, system: HangingHalf, z: np.ndarray) -> np.ndarray:
    """The run's bending moment κ − 1 at each joint of its right half but the two at the tip, over the theory's at the
    same arc length (κ the turn over the mean of its two links: the partition's links are not of one length)."""
    theta, *_, length, _ = system.split(z)
    half = 0.5 * float(length)
    arc, order = half * (system.xi + 1.0), np.argsort(system.xi)
    curvature = (theta @ system.d1.T) / half
    segments = np.diff(vertices, axis=0)
    links = np.hypot(*segments.T)
    turn = np.diff(np.unwrap(np.arctan2(segments[:, 1], segments[:, 0])))
    simulated = turn / (0.5 * (links[1:] + links[:-1]))
    joint_arc = np.abs(np.cumsum(links)[:-1] - 0.5 * links.sum())
    theory = np.interp(joint_arc, arc[order], curvature[order])
    right_half = slice(len(turn) // 2, len(turn) - 2)
    return (simulated[right_half] - 1.0) / (theory[right_half] - 1.0)


def _matches_the_theory(params, vertices: np.ndarray) -> CornerRest:
    """The run's rest against the theory's at its tips: the middle's height within the strip's half thickness (the
    offset of the corner force's line off the centreline, which the thin theory leaves out) and the bending moment
    within 2 % along the half shell."""
    system, rest, height = _theory_at_the_runs_tips(vertices)
    assert abs(vertices[len(vertices) // 2][1] - height) < 0.5 * params.material.thickness / params.material.radius
    assert np.all(np.abs(_moments_over_theory(vertices, system, rest.z) - 1.0) < 0.02)
    return rest


def test_the_rests_shape_is_the_theorys(runs):
    """The squeeze, read off the run's rest on the corners where the hook takes hold, against the theory with its
    corner at the run's tip (0.0008 R inside the nominal corner, 0.0034 R below it: measured): the middle's height
    to 5e-5 R, the bending moment within 0.3–0.9 % along the half shell (measured; with the nominal corner 1.1–1.6 %,
    the moment moving 1 % per 0.001 R of the corner's place)."""
    params, _, vertices = runs["held"]
    assert _matches_the_theory(params, vertices).held


def test_a_shell_lodged_in_the_mouth_is_the_same_squeezed_family_held_by_the_corners(runs):
    """Kinetic 1: the shell does not snap in (the indenter reaches the plate 0.0037 in ε past the path's snap, within
    part 2's 0.02) and, withdrawn, lodges in the mouth, its tips' centreline 0.0026 R above the corners (measured).
    The theory's squeezed shell with the corners on its outer surface just below the tips (0.0027 R of arc, fitted
    to the run's tips): the middle's height to 8e-5 R and the moment within 0.4 % (measured), and held at μ_e 0.4,
    needing less friction than on the corners."""
    params, record, vertices = runs["lodged"]
    assert record["status"] == "lodged" and record["theory"]["insertion"]["end"] == "snap"
    assert 0.0 < 0.5 * (vertices[0][1] + vertices[-1][1]) < 0.02
    lodged = _matches_the_theory(params, vertices)
    assert lodged.held and lodged.needed_ratio < rest_on_corners(OPENING, 0.4).needed_ratio


def test_below_the_friction_the_rest_needs_the_shell_rests_in_the_cavity(runs):
    """μ_e 0.2 < 0.268, the friction the rest on the corners needs: the theory has no such rest, and the run comes to
    rest on the cavity's bottom and is compared with the natural rest's path."""
    _, record, _ = runs["slides in"]
    rest, path = pull_reference(record)
    assert record["status"] == "snapped_in" and rest == "cavity"
    assert record["theory"]["extraction"]["from_corners"]["status"] == "not_modelled"
    assert abs(record["insertion"]["extraction"]["rest_height"] - path["rest_height"]) < 0.01
