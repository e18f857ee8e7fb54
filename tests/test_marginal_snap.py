"""A marginal fit (issue 24, part 3): at (Ψ̃, Φ̃) = (0.35, 0.55), μ_e 0.4, kinetic off, the thin shell's insertion
path reaches a limit point (the shell snaps) 0.004–0.008 in ε before the indenter's deepest, one strip thickness
above the plate, with the corner a few hundredths of R of arc from the tip; the run goes as deep without
snapping and comes to rest in the mouth.  Not the run's inertia: at half the default speed it follows the path
to within 1.5 % there and lodges just the same, its tips under a hundredth of R above the corners."""

import dataclasses

import numpy as np

import mjsnap
from mjsnap.engines.mujoco.insertion import tips_below_corners
from mjsnap.engines.mujoco.layout import ModelLayout
from mjsnap.params import RunParams
from mjsnap.pipeline import run
from mjsnap.scenario import ContactKind, Friction, Material, Opening
from mjsnap.scenario.loading import default_speed

THIN = Material(thickness=5e-5)


def test_the_thin_shell_follows_its_path_to_the_plate_and_stops_just_short_of_the_snap():
    params = RunParams.of(Opening.from_over_pi(0.55, 0.35), material=THIN, friction=Friction(0.2, 0.4, None),
                          until="snap", cavity_radius=1.0).to_plate()
    slow = params.with_changes(loading=dataclasses.replace(params.loading, speed=0.5 * default_speed("snap")))
    result = run(slow)
    deepest = slow.loading.eps_max
    path = mjsnap.quasistatic(phi=0.55, psi=0.35, mu_e=0.4, kinetic_ratio=None, eps_max=deepest, points=301,
                              material=THIN)
    # the path's limit point: before the plate, by less than part 2's 0.02 in ε, with the corner near the tip's end
    assert path.status.value == "snapped"
    snap = path.events[-1]
    assert 0.0 < deepest - snap.eps < 0.02
    assert 0.0 < params.opening.phi - path.states[-1].s_c < 0.05
    # the run follows it over the corners' slide in (thin strip: part 4's 5 % / 2 %), to the last records before it
    curve = result.curve
    along = (curve.eps >= 0.35) & (curve.eps <= snap.eps - 0.001)
    off = np.abs(curve.force[along] / np.interp(curve.eps[along], path.eps, path.force) - 1.0)
    assert off.max() < 0.05 and np.median(off) < 0.02
    # and rests in the mouth, its tips just above the corners: it went as deep as the plate lets it without the snap
    assert result.status.value == "lodged"
    corner = max(p.centre[1] for p in ModelLayout.of(slow).primitives if p.role.kind is ContactKind.EDGE)
    below = np.array(tips_below_corners(result.insertion.final_vertices, corner))
    assert np.all((below < 0.0) & (below > -0.01))
