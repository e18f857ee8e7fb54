"""The quasi-static engine (issue 27, part 3): a run's curve from the theory's quasi-static path, not from MuJoCo.

A phase map over many points is a map of first slips, and the half shell's path gives a point's whole curve,
its slips and sticks and its mode in a fraction of a second (``theory.quasistatic``), where a simulated point
takes tens of seconds.  This engine returns the path as an ``EngineRun``: one record per ``record_spacing`` in ε,
each contact's force, ratio, place and slide as the simulator records them (the left half the mirror of the
right), so classification, the sweep database, ``export``, ``compare`` and the phase figures use it unchanged.

Its mode is read from its records as a simulation's is (``analysis.classify``: what slides over several
records), so where the path's first slip is undone at once (a tip slips at ε = 0 and its slide reverses at the
same ε, while the corner goes on sliding: (0.85, 0.1) and (0.8, 0.2) at μ 0.2) the mode is the corner's, where
the theory's ``quasistatic_mode`` names the first event.  A path that snaps before any slip (a contact that can
neither hold nor slide) ends there, pinned until then, and says so in its message.

What it is not: a simulation.  It has the path's physics (an inertia-free, symmetric shell, its strip's thickness
and the pins' radius as ``ContactOffsets`` has them; no cavity), so it takes the symmetric hole to ``eps_max``
only; the rest is refused where the parameters are made (``RunParams``).  No mujoco here.
"""

from __future__ import annotations

import time

import numpy as np

from ...params import RunParams
from ...scenario import ContactKind
from ...theory.quasistatic import QuasiStaticPath, QuasiStaticStatus, follow_quasistatic
from ...theory.quasistatic.path import EventKind
from ...theory.quasistatic.system import ContactOffsets
from ..recording import Curve, EngineRun, RunStatus

#: The engine's name in ``RunParams.engine`` and on the command line.
NAME = "quasistatic"


def simulate(params: RunParams) -> tuple[EngineRun, QuasiStaticPath]:
    """The quasi-static path at ``params`` as an engine's run, one record per ``record_spacing``, and the path itself
    (the theory beside the run is the same path: ``pipeline`` does not follow it twice)."""
    started = time.perf_counter()
    load = params.loading
    offsets = ContactOffsets.of(params.material, params.scenario.corner_radius)   # the run's strip
    path = follow_quasistatic(params.opening, params.friction.weakest, load.eps_max, points=_records(params),
                              offsets=offsets)
    curve = _curve(params, _on_grid(path, np.linspace(0.0, load.eps_max, _records(params))), _slipping_at_zero(path))
    status, message = _status(path)
    return EngineRun(curve, status, message, len(path.states), time.perf_counter() - started, ""), path


def _records(params: RunParams) -> int:
    return int(round(params.loading.eps_max / params.numerics.record_spacing)) + 1


def _on_grid(path: QuasiStaticPath, grid: np.ndarray) -> list:
    """The path's states at the grid's ε (it adds states between them where it refines a step: left out)."""
    by_eps = {round(float(s.eps), 12): s for s in path.states}
    return [by_eps[key] for key in (round(float(e), 12) for e in grid) if key in by_eps]


def _slipping_at_zero(path: QuasiStaticPath) -> set[str]:
    """The contact that slides from ε = 0 (the linear theory's cone is exceeded at once): the path's first state is
    the unloaded shell, held, and its slip is an event at ε = 0 whose slide the next state carries.  Only the
    path's first event: where tip and corner both slip at ε = 0 the path names the one that slips first (the
    linear theory's precedence), and the other's slide is recorded from the next record, so that the run's first
    slip, and its mode, are the path's."""
    first = next((e for e in path.events if e.kind is EventKind.SLIP), None)
    return {first.contact} if first is not None and first.eps == 0.0 else set()


def _status(path: QuasiStaticPath) -> tuple[RunStatus, str]:
    # a path that snaps or loses a contact has done what a run that slips dynamically does: it is a result
    if path.status is QuasiStaticStatus.NOT_CONVERGED:
        return RunStatus.DIVERGED, f"the quasi-static path did not converge: {path.message}"
    return RunStatus.COMPLETED, f"the quasi-static path: {path.message}"


def _velocity(values: np.ndarray, eps: np.ndarray, speed: float) -> np.ndarray:
    """d(values)/dt at the indenter's speed (one-sided at the ends); zeros for a single state."""
    if len(eps) < 2:
        return np.zeros_like(values)
    return np.gradient(values, eps) * speed


def _curve(params: RunParams, states: list, from_zero: set[str]) -> Curve:
    opening, speed = params.opening, params.loading.speed
    eps = np.array([s.eps for s in states])
    tip_x = np.array([s.tip_x for s in states])
    tip_y = np.cos(opening.psi) - np.cos(opening.phi) - eps   # above the corners (the path's frame)
    s_c = np.array([s.s_c for s in states])
    # the tip's tangent points away from the axis; the corner's toward the tip, along which the shell passes the
    # corner as its contact point moves toward the middle (s_c falls): each positive when sliding outward
    tip_velocity, edge_velocity = _velocity(tip_x, eps, speed), -_velocity(s_c, eps, speed)
    tip_normal = np.array([s.f_ly for s in states])
    edge_normal = np.array([s.edge_normal for s in states])
    per_kind = {
        ContactKind.TIP: dict(x=tip_x, y=tip_y, arclength=np.full(len(eps), opening.phi), normal=tip_normal,
                              tangential=np.array([s.eta_i for s in states]) * tip_normal, velocity=tip_velocity,
                              sliding=np.array([s.tip.sliding for s in states]), mu=params.friction.weakest.mu_i),
        ContactKind.EDGE: dict(x=np.full(len(eps), np.sin(opening.psi)), y=np.zeros(len(eps)), arclength=s_c,
                               normal=edge_normal,
                               tangential=np.array([s.eta_e for s in states]) * edge_normal, velocity=edge_velocity,
                               sliding=np.array([s.edge.sliding for s in states]), mu=params.friction.weakest.mu_e),
    }
    for kind, name in ((ContactKind.TIP, "tip"), (ContactKind.EDGE, "edge")):
        if name in from_zero and len(states) > 1:
            per_kind[kind]["sliding"][0] = True
    roles = params.scenario.roles
    columns = [per_kind[role.kind] for role in roles]

    def stack(name: str) -> np.ndarray:
        return np.stack([c[name] for c in columns], axis=1)

    side = np.array([float(role.side) for role in roles])   # x and arclength from the middle: negative on the left
    position = np.stack([side * stack("x"), stack("y")], axis=-1)
    normal, tangential = stack("normal"), stack("tangential")
    mu = np.array([c["mu"] for c in columns])
    force = np.array([s.force for s in states])
    return Curve(eps=eps, force=force, roles=roles, time=eps / speed, force_min=force, force_max=force,
                 tip_left=np.stack([-tip_x, tip_y], axis=1), tip_right=np.stack([tip_x, tip_y], axis=1),
                 vertices=None, active=normal > 0, position=position, arclength=side * stack("arclength"),
                 normal_force=normal, tangential_force=tangential,
                 ratio=np.divide(tangential, mu * normal, out=np.full(normal.shape, np.nan), where=(mu * normal) > 0),
                 tangential_velocity=stack("velocity"), slipping=stack("sliding"))


__all__ = ["NAME", "simulate"]
