"""MuJoCo's numerical settings for one run.  Defaults are justified by benchmarks/convergence.py."""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass

from ...errors import InputError

#: Steps between contact checks (friction switching and slip detection), the default of
#: ``Numerics.control_interval``: the control loop's cadence, shared by the push (``loop``) and the settling and
#: pull-out (``insertion``).
CONTROL_INTERVAL = 20

#: The largest time step accepted: above it the explicit joint springs go unstable.
MAX_TIMESTEP = 5e-3
#: The most capsules accepted.  The chain nests one body per capsule: from about 900 MuJoCo's recursive
#: compiler overflows its stack (and its XML parser refuses the nesting at 1000), and a step costs
#: about nv² (2.8 ms at 400 against 61 µs at 60, measured), so 400 already takes a minute per run.
MAX_SEGMENTS = 400
#: What the pins may meet (``Numerics.pin_surface``).
PIN_SURFACES = ("arc", "facets")


@dataclass(frozen=True)
class Numerics:
    """Discretisation and integration (the loading is the scenario's, not the engine's).

    ``segments`` capsules in the chain (even); ``timestep`` in the time unit
    √(ρA R⁴/B); rotational ``armature`` and the root joints' ``damping`` (the shell's rigid motion) in units of
    R = B = 1; ``record_spacing`` is the ε interval between recorded samples.

    ``bending_damping`` β (time units) is the strip's: M = B(κ − κ₀ + β κ̇), so each hinge's damping is β times
    its stiffness and the chain is the same strip at every N (None: every hinge at ``damping``, as records from
    before it; doubling N then halved the strip's damping).  Above a threshold it stops a friction-driven
    vibration of the tips on the indenter while the corners slide in (at (0.35, 0.6), μ_e 0.1: period 0.38, the
    tips' force swinging 50-fold, F's band within a record 1.4-2.3 × F, the smoothed insertion peak 0.933 of the
    path at 2N with the old per-hinge 0.02).  β = 0.004 (0.05 at a hinge of N = 48, Φ̃ = 0.6) is above it at N = 48
    and 96; it moves the pinned F by ≤ 0.06 points and the post-slip figures by ≤ 0.05 (benchmarks/convergence.py,
    tests/test_strip_damping.py).
    ``contact_impedance`` is the obstacles' constant solimp d (dmin = dmax): at 0.99 the
    steady penetration of a loaded contact is ~0, and a contact whose surfaces slide
    crosses dist = 0 every ~15 steps, drops out for a step and comes back with a double
    impulse: a chatter of ±5-8 % in F once contacts slide (benchmarks/post_slip.py).
    At 0.9 the penetration stays ~2e-6 R and the chatter is gone.

    ``friction_timeconst`` is the time constant of the friction rows' reference (MJCF ``solreffriction``
    of the shell-obstacle pairs), ``impratio`` MuJoCo's friction-to-normal impedance ratio and
    ``noslip_iterations`` its noslip pass.  MuJoCo's convex contact lifts a sliding contact off its surface
    by about 2 μ v t_c²/t_f (t_c the normal rows' time constant, 2 dt; t_f this one;
    tests/test_contact_hover.py measures the closed form): with t_f = t_c that is 8e-6 R for a corner sliding
    inward at 0.0035 R per time unit, more than the 2-4e-6 R a loaded corner sinks in, and the contact
    dropped out for one step in three (issue 24).  At t_f = 0.4 the lift is 100 times smaller, and no corner
    drops out where it should carry load, sliding inward at folding points or into the cavity (t_f = 0.2
    still dropped 6 % of the records at (0.35, 0.9)).  A slow friction reference alone makes friction viscous
    inside the cone (a sliding contact then carries only ~0.55 μ F_n); the noslip pass with ``impratio`` 100
    restores Coulomb's law (F_t = μ F_n while sliding), and at 10 iterations holds a stuck corner's creep at
    1.9e-4 of the indenter speed, as before (1.8e-4), below a tenth of the corners' slip threshold (5
    iterations: 2.6e-4; 20: the same as 10).  benchmarks/contacts.py prints every figure.

    ``held_friction_steps`` is the cavity wall's pairs' friction time constant, in time steps, while a tip is held
    on the wall inside its cone (``wall_hold``; None: ``friction_timeconst`` always).  At t_f = 0.4 a held tip
    crept back up the wall at −R f / B, 2–5 % of a pull's speed (the tips are the chain's lightest links), and let go
    of locks a real tip keeps; at 2 steps it creeps at 4–6e-4 of it and a sliding tip keeps t_f (tests/
    test_wall_hold.py, benchmarks/extraction.py --creep).

    ``facets`` is how many capsules make each link's collision surface (odd: the corner touches the middle
    one's middle).  They follow the natural arc between the link's vertices, rigidly: a chord alone has one
    normal, and a corner sliding along it sees that normal off the smooth shell's by up to half the link's arc,
    which changes the corner's friction ratio by ±(h/2)(1 + μ²): at N = 60, Φ̃ = 0.6, μ = 0.2, ±0.033, and F
    by −9 to +13 % of the quasi-static path across each link during an insertion (benchmarks/contacts.py).
    Facets divide that by their number without adding a degree of freedom (the link's mass and inertia stay
    the chord capsule's).

    ``pin_surface`` is what the round pins (the hole's corners) meet: ``"arc"``, one convex mesh a link, its thick
    natural arc (``ARC_FACES`` faces, pins as balls), or ``"facets"``, the capsules above (as before the arc
    meshes).  A pin crossing from one capsule to the next is handed to a new contact, which MuJoCo makes with a
    normal tilted back and which takes most of the load in its first step: a kick at each kink, which drove the
    insertion's band within a record to 19-32 % and, at folding points, the shell's slowest swing (benchmarks/
    contacts.py, folding.py, tests/test_arc_pins.py).  On the arc a pin changes geom only at the links' joints, its
    depth follows the arc within the faces' sag and its normal within half a face's angle (h/512).  There it meets one
    link at a time, handed on at the control step after it crosses a joint, and its friction's couple about the
    centreline (τ F_t) is carried across the joints by a hat, so the joint's moment no longer steps by τ F_t when the
    pin crosses: the insertion's band within a record at the joints was 8.6-12.3 %, 2.5-2.9 % with it
    (``engines.mujoco.pins``, tests/test_contact_hover.py).  The indenter and the cavity's wall still meet the
    facets.

    ``control_interval`` is how many steps pass between control steps (the contacts measured, each contact's
    friction switched between static and kinetic, the load cell sampled); a record always gets a control step
    of its own.  At 20 (it was 10) a run costs 0.93 of what it did (1.12 times a bare mj_step loop at N = 60,
    1.17-1.19 at N = 48, whose steps are cheaper; benchmarks/bench_loop.py), and what a user is given moves by less
    than its tolerance: the slip onsets not at all, the pinned force by ≤ 0.13 %, the post-slip deviations by ≤ 0.1
    points (tests/test_convergence.py; 5, 10, 20, 40 measured there and in benchmarks/convergence.py).  At 40 the
    load cell has one or two samples a record: halving dt then moves F by 0.46 % (0.13 % at 20), and the post-slip
    deviation at kinetic 0.8 doubles (0.23 → 0.53 %), so 20 stays.

    ``segments`` and ``corner_link_ratio`` are the chain's resolution (issue 27, part 2).  The chain's error is
    O(h²), h the links' arc, and most of it comes from the corner: its force is a kink in the bending moment, and
    the hinges sample the compliance ∫ M m / B ds at the vertices (a trapezoid rule).  A kink at a link's middle
    (where the pin sits) costs (b − a)(h_c²/8 − h²/12) of it, with a, b the integrand's slopes either side and
    h_c the corner link's arc: zero at h_c = 0.82 h for equal neighbours (with equal links, N = 40 is 1.7 % stiff
    at (0.75, 0.15), ε = 0.05; with h_c = 0.82 h, 0.5 %).  A second O(h²) term grows with ε; with both, a corner
    link of 0.9 its neighbours' arc puts N = 48 within 0.43 % of the run's own quasi-static path at (0.75, 0.15),
    (0.6, 0.15) and (0.7, 0.25), pinned, over ε in [0.05, 0.3], where equal links at N = 60 are within 0.83 %
    (benchmarks/partition.py), at 0.68 of a run's cost.  Doubling N moves F by ≤ 0.32 % and no onset by more
    than 0.002 (benchmarks/convergence.py).
    """

    segments: int = 48
    timestep: float = 2e-3
    armature: float = 1e-4
    damping: float = 0.02
    record_spacing: float = 0.002
    contact_impedance: float = 0.9
    friction_timeconst: float = 0.4
    held_friction_steps: float | None = 2.0
    impratio: float = 100.0
    noslip_iterations: int = 10
    facets: int = 3
    control_interval: int = CONTROL_INTERVAL
    corner_link_ratio: float = 0.9
    bending_damping: float | None = 0.004
    pin_surface: str = "arc"

    def __post_init__(self) -> None:
        for name in ("segments", "noslip_iterations", "facets", "control_interval"):   # numpy integers; not a bool
            value = getattr(self, name)
            if isinstance(value, numbers.Integral) and not isinstance(value, bool):
                object.__setattr__(self, name, int(value))
            elif isinstance(value, bool):   # True is an int to isinstance, and facets=True would pass as 1
                raise InputError(name, value, "an integer, not a bool")
        if not (isinstance(self.segments, int) and 8 <= self.segments <= MAX_SEGMENTS and self.segments % 2 == 0):
            raise InputError("segments", self.segments, f"an even integer from 8 to {MAX_SEGMENTS}")
        for name in ("timestep", "record_spacing"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise InputError(name, value, f"{name} > 0")
        for name in ("armature", "damping"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0):
                raise InputError(name, value, f"{name} >= 0")
        beta = self.bending_damping
        if beta is not None and not (isinstance(beta, numbers.Real) and not isinstance(beta, bool)
                                     and math.isfinite(beta) and beta >= 0):
            raise InputError("bending_damping", self.bending_damping, "bending_damping >= 0 (time units), or None")
        if not (math.isfinite(self.contact_impedance) and 0.0 < self.contact_impedance < 1.0):
            raise InputError("contact_impedance", self.contact_impedance, "0 < contact_impedance < 1 (MuJoCo's solimp d)")
        if self.timestep > MAX_TIMESTEP:
            raise InputError("timestep", self.timestep, f"timestep <= {MAX_TIMESTEP:g} (explicit joint springs go unstable)")
        if not (math.isfinite(self.friction_timeconst) and self.friction_timeconst >= 2.0 * self.timestep):
            raise InputError("friction_timeconst", self.friction_timeconst,
                             f"friction_timeconst >= 2 timestep = {2.0 * self.timestep:g} (MuJoCo clamps it there)")
        held = self.held_friction_steps
        if held is not None and not (isinstance(held, numbers.Real) and not isinstance(held, bool)
                                     and math.isfinite(held) and held >= 2.0):
            raise InputError("held_friction_steps", held, "held_friction_steps >= 2 (time steps; MuJoCo clamps a "
                             "reference there), or None")
        if not (math.isfinite(self.impratio) and self.impratio >= 1.0):
            raise InputError("impratio", self.impratio, "impratio >= 1")
        if not (isinstance(self.facets, int) and 1 <= self.facets <= 15 and self.facets % 2 == 1):
            raise InputError("facets", self.facets, "an odd integer from 1 to 15")
        if self.pin_surface not in PIN_SURFACES:
            raise InputError("pin_surface", self.pin_surface, " or ".join(repr(p) for p in PIN_SURFACES))
        if not (isinstance(self.noslip_iterations, int) and 0 <= self.noslip_iterations <= 1000):
            raise InputError("noslip_iterations", self.noslip_iterations, "an integer from 0 to 1000")
        if not (math.isfinite(self.corner_link_ratio) and 0.25 <= self.corner_link_ratio <= 2.0):
            raise InputError("corner_link_ratio", self.corner_link_ratio, "0.25 <= corner_link_ratio <= 2 (the corner "
                             "link's arc over its neighbours')")
        if not (isinstance(self.control_interval, int) and 1 <= self.control_interval <= 1000):
            raise InputError("control_interval", self.control_interval, "an integer from 1 to 1000 (steps)")
