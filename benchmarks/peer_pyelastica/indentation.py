"""The pinned-contact indentation in PyElastica, the peer mjsnap is measured against.

The same problem as mjsnap's with corners held (μ_e = 5) and a sticky indenter (μ_i = 5):
a naturally curved rod of radius R = 1 and half angle Φ, bending stiffness B = 1 and linear
density 1 (so the units of length, force and time are mjsnap's), held at the two corner points
(±sin Ψ, 0) and pressed at its tips by a flat indenter that moves down with mjsnap's loading
ramp (speed 0.02, smoothed over the same ramp time).

The rod (PyElastica's documented practice):
- ``CosseratRod.straight_rod`` given the arc's node positions and directors, then
  ``rest_kappa`` set to the curvature of that configuration, so the arc is stress-free (as in
  PyElastica's curved-rod examples);
- E from B = E π r⁴/4, shear modulus from ν = 0.5 (the default), density from ρ π r² = 1;
- the corner nodes fixed in position with ``GeneralConstraint``, free to rotate (a pin);
- ``AnalyticalLinearDamper`` with a uniform damping constant; ``PositionVerlet``; the time
  step a fraction of the explicit stability limit (``critical_step``).

PyElastica has no moving plane with friction, so ``FlatIndenter`` is the smallest faithful
contact: at each tip node, a one-sided penalty spring normal to the plane (stiffness
``k_n``), and a tangential stick spring to where the tip first touched, capped at μ times the
normal force (Coulomb: beyond the cap the anchor follows the tip, so it slides).  No moment is
applied: the tip contact is moment-free, as in the elastica.  The indenter force F_y is the sum
of the two normal forces.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import elastica as ea
import numpy as np
from elastica.rod.cosserat_rod import _compute_bending_twist_strains

from mjsnap.scenario import DisplacementRamp


@dataclass(frozen=True)
class PeerSettings:
    elements: int = 60            # a multiple of 10, so that Ψ/Φ = 0.2 puts a node on each corner
    courant: float = 0.9          # dt = courant * critical_step(rod_radius, dx); halving it changes F by < 1e-3
    rod_radius: float = 0.05      # r/R: sets the stretch and shear stiffness, and the stable time step
    damping: float = 0.5          # uniform damping constant [1/time unit]
    contact_stiffness: float = 1e4
    friction: float = 5.0
    speed: float = 0.02
    ramp_time: float = DisplacementRamp().ramp_time   # mjsnap's loading, exactly


@dataclass(frozen=True)
class PeerResult:
    eps: np.ndarray
    force: np.ndarray
    wall_s: float
    steps: int
    dt: float


class FlatIndenter(ea.NoForces):
    """A flat indenter face y = face0 − travel(t) touching the two tip nodes (see the module doc)."""

    def __init__(self, face0: float, settings: PeerSettings, tips: tuple[int, int]) -> None:
        super().__init__()
        self.face0, self.settings, self.tips = face0, settings, tips
        self.anchor = {tip: None for tip in tips}
        self.normal_force = 0.0

    def apply_forces(self, system, time: np.float64 = np.float64(0.0)) -> None:
        s = self.settings
        face = self.face0 - DisplacementRamp(s.speed, s.ramp_time).travel(float(time))
        total = 0.0
        for tip in self.tips:
            x, y = system.position_collection[0, tip], system.position_collection[1, tip]
            depth = y - face
            if depth <= 0.0:
                self.anchor[tip] = None
                continue
            normal = s.contact_stiffness * depth
            if self.anchor[tip] is None:
                self.anchor[tip] = x
            tangential = -s.contact_stiffness * (x - self.anchor[tip])
            cap = s.friction * normal
            if abs(tangential) > cap:                     # sliding: the anchor follows the tip
                tangential = math.copysign(cap, tangential)
                self.anchor[tip] = x + tangential / s.contact_stiffness
            system.external_forces[1, tip] -= normal
            system.external_forces[0, tip] += tangential
            total += normal
        self.normal_force = total


class _Indentation(ea.BaseSystemCollection, ea.Constraints, ea.Forcing, ea.Damping, ea.CallBacks):
    pass


class _Record(ea.CallBackBaseClass):
    def __init__(self, indenter: FlatIndenter, every: int, samples: list) -> None:
        super().__init__()
        self.indenter, self.every, self.samples = indenter, every, samples

    def make_callback(self, system, time: float, current_step: int) -> None:
        if current_step % self.every == 0:
            s = self.indenter.settings
            self.samples.append((DisplacementRamp(s.speed, s.ramp_time).travel(float(time)), self.indenter.normal_force))


def _arc_rod(phi: float, psi: float, settings: PeerSettings) -> ea.CosseratRod:
    n = settings.elements
    s_nodes = np.linspace(-phi, phi, n + 1)
    position = np.zeros((3, n + 1))
    position[0], position[1] = np.sin(s_nodes), math.cos(psi) - np.cos(s_nodes)
    chords = np.diff(position, axis=1)
    tangent = chords / np.linalg.norm(chords, axis=0)
    directors = np.zeros((3, 3, n))
    directors[0, 2, :] = 1.0                               # d1 = z: bending in the plane is about d1
    directors[2] = tangent                                 # d3 = tangent
    directors[1] = np.cross(tangent.T, directors[0].T).T   # d2 = d3 x d1
    r = settings.rod_radius
    youngs = 4.0 / (math.pi * r**4)                        # B = E π r⁴ / 4 = 1
    rod = ea.CosseratRod.straight_rod(
        n, position[:, 0], tangent[:, 0], directors[0, :, 0], base_length=float(np.sum(np.linalg.norm(chords, axis=0))),
        base_radius=r, density=1.0 / (math.pi * r**2), youngs_modulus=youngs, position=position, directors=directors)
    rod.rest_lengths[:] = np.linalg.norm(chords, axis=0)
    _compute_bending_twist_strains(rod.director_collection, rod.rest_voronoi_lengths, rod.kappa)
    rod.rest_kappa[:] = rod.kappa                          # the arc is the rest shape
    return rod


def run_peer(phi_over_pi: float = 0.75, psi_over_pi: float = 0.15, eps_max: float = 0.2,
             settings: PeerSettings = PeerSettings(), samples_per_unit_eps: int = 500) -> PeerResult:
    """Indent to ``eps_max``; returns the F_y(ε) samples and the wall time of the time stepping."""
    phi, psi = math.pi * phi_over_pi, math.pi * psi_over_pi
    n = settings.elements
    corner = round(psi / phi * n / 2)
    if not math.isclose(corner, psi / phi * n / 2):
        raise ValueError(f"elements = {n}: no node on the corner (Ψ/Φ · n/2 = {psi / phi * n / 2:g})")
    rod = _arc_rod(phi, psi, settings)
    r = settings.rod_radius
    dx = 2 * phi / n
    dt = settings.courant * critical_step(r, dx)
    sim = _Indentation()
    sim.append(rod)
    sim.constrain(rod).using(ea.GeneralConstraint, constrained_position_idx=(n // 2 - corner, n // 2 + corner),
                             translational_constraint_selector=np.array([True, True, True]),
                             rotational_constraint_selector=np.array([False, False, False]))
    tip_height = math.cos(psi) - math.cos(phi)
    indenter = FlatIndenter(tip_height, settings, (0, n))
    _attach(sim, rod, indenter)
    sim.dampen(rod).using(ea.AnalyticalLinearDamper, uniform_damping_constant=settings.damping, time_step=dt)
    final_time = _time_of(eps_max, settings)
    steps = int(math.ceil(final_time / dt))
    samples: list = []
    every = max(1, int(round(1.0 / (samples_per_unit_eps * settings.speed * dt))))
    sim.collect_diagnostics(rod).using(_Record, indenter=indenter, every=every, samples=samples)
    sim.finalize()
    started = time.perf_counter()
    ea.integrate(ea.PositionVerlet(), sim, final_time, steps, progress_bar=False)
    wall = time.perf_counter() - started
    data = np.array(samples)
    return PeerResult(data[:, 0], data[:, 1], wall, steps, dt)


def _attach(sim, rod, indenter: FlatIndenter) -> None:
    """PyElastica builds forcing objects from a class and its arguments; hand it this instance."""
    sim.add_forcing_to(rod).using(_Same, instance=indenter)


class _Same(ea.NoForces):
    def __init__(self, instance: FlatIndenter) -> None:
        super().__init__()
        self.instance = instance

    def apply_forces(self, system, time: np.float64 = np.float64(0.0)) -> None:
        self.instance.apply_forces(system, time)


def critical_step(rod_radius: float, dx: float) -> float:
    """The explicit step's stability limit, set by the stiffest mode: shear against rotary inertia.

    With B = 1 and linear density 1, G/ρ = 4/(3 r²) (ν = 0.5) and A/I = 4/r², so that mode's
    frequency is about √(G/ρ) √(A/I) / dx = 2.3/(r² dx), and Verlet needs dt < 2/ω ≈ 0.87 r² dx.
    (The axial wave, dx r/2, and bending, are slower for r < dx.)
    """
    return 0.87 * rod_radius**2 * dx


def _time_of(eps: float, settings: PeerSettings) -> float:
    return eps / settings.speed + 0.5 * settings.ramp_time
