"""The MJCF generator: pure and deterministic (fixed float formatting), no mujoco import.

Units: length R, force B/R², linear mass density 1.  World frame = the theory's
frame: x from the symmetry axis, y up from the height of the mouth corners, z out
of the plane.  The unloaded arc's centre is at (0, cos Ψ).

The shell is a chain of ``segments`` links, each the chord of an arc of angle
about dθ = 2Φ/N (so every vertex lies on the arc), with hinge stiffness B/(R ΔS),
ΔS the arc a hinge stands for (B/(R dθ) for equal links).  A link's mass is its chord
capsule's (class ``mass``, which touches nothing); what touches is ``Numerics.facets``
capsules along its natural arc (class ``shell``) and, for the pins, a convex mesh of that arc (class ``arc``,
``Numerics.pin_surface``).  The corner sits at the middle of a
link's middle facet (see ``corner_centred_partition``).  Each child body is rotated
from its parent by the mean of the two links' arcs in the XML, with
ref = springref = 0, so the reset pose is exactly the stress-free arc.  The chain is rooted at its
middle vertex (s = 0) with planar rigid motion; the root body carries the first
right link and the first left link is its child.
"""

from __future__ import annotations

import math

from ...params import RunParams
from ...scenario import Circle, Primitive, Rod, Side, Slab
from ...scenario.obstacles import CROWN_GEOM, DEPTH
from .layout import ARC_TURN, ModelLayout

#: The mocap body that carries the moving primitives (the indenter).
MOVING_BODY = "indenter"
#: The mocap body that pulls the shell out of the cavity by its middle (``until`` extract), and its constraint.
HOOK_BODY, HOOK = "hook", "hook"
#: The root link's joints to the world: its slides along x and y and its turn about z carry the whole chain.
ROOT_JOINTS = ("root_x", "root_y", "root_rz")


def _collision_bits(params: RunParams) -> tuple[int, int]:
    """The shell's contype and conaffinity.  Obstacles are (0, 1): the shell touches them, never they each other.

    With a cavity, and on the arch, the shell touches itself too (bit 2), frictionless: a long shell curls past
    its own ends on its way into the cavity, and an arch whose ends slide inward brings them together; without
    this its two ends pass through each other.  Without either, everything the shell meets is a ``<pair>``, and
    the shell takes no bits at all: MuJoCo's broadphase then has no body to sort (4 µs of a 60 µs step at
    (0.75, 0.15), for pairs it would never find; the run is bit-identical).
    """
    touches_itself = params.scenario.cavity_radius is not None or params.scenario.setup == "arch"
    return (3, 2) if touches_itself else (0, 0)


def _midphase(params: RunParams) -> str:
    """MuJoCo's midphase (a BVH over each body's geoms) pays only where a body holds many geoms: the cavity's wall
    of rods (110 µs a step with it, 181 without, at (0.6, 0.35)).  The pins and the indenter's two faces are four
    geoms, and there it costs more than it filters: 138 µs a step with it, 132 without, at (0.75, 0.15).  It only
    filters the candidate pairs, so the contacts and the run are the same (tests/test_simulate.py)."""
    return "enable" if params.scenario.cavity_radius is not None else "disable"


def _memory(params: RunParams) -> str:
    """MuJoCo's arena for one step's constraints.  Without the shell touching itself a step has four contacts (12
    rows); a shell curled in the cavity, or an arch whose ends meet, touches itself and the wall with its facets in
    hundreds (549 rows and 183 contacts at N = 120 overflowed 4 MB: the dense rows alone are ~nefc² doubles)."""
    return "64M" if _collision_bits(params)[1] else "4M"


#: MuJoCo's island discovery splits the constraint problem into independent groups of dofs.  Here the shell and
#: everything it touches are one island, so the search (5 µs of a 125 µs step at (0.75, 0.15)) finds nothing to
#: split; off, the solve is the same (tests/test_simulate.py: bit-identical) and a run 3.5 % faster.
ISLANDS = "disable"


def _hook(lay: ModelLayout, params: RunParams, bottom_y: float) -> tuple[str, str]:
    """The hook's mocap body at the middle vertex, and its (inactive) connect to the root link: (body, equality)."""
    if params.scenario.until != "extract":
        return "", ""
    body = f'    <body name="{HOOK_BODY}" mocap="true" pos="{_v(0, bottom_y, 0)}"/>\n'
    timeconst = 2.0 * params.numerics.timestep
    equality = (f'  <equality>\n    <connect name="{HOOK}" body1="{lay.link_name("r", 0)}" body2="{HOOK_BODY}" '
                f'anchor="0 0 0" active="false" solref="{_f(timeconst)} 1"/>\n  </equality>\n')
    return body, equality


def _f(x: float) -> str:
    """Fixed-precision float text, so the same parameters always give the same bytes."""
    text = f"{x:.12g}"
    return "0" if text == "-0" else text


def _v(*xs: float) -> str:
    return " ".join(_f(x) for x in xs)


def _link_geom(layout: ModelLayout, side: str, k: int, indent: str) -> str:
    """Link k's chord capsule, which carries its mass and touches nothing, and its collision facets.  A tip link's
    facets meet the cavity's wall through pairs (``_wall_pairs``), so they keep only the bit the shell touches
    itself with."""
    chord = float(layout.chords[k])
    name = layout.link_name(side, k)
    text = f'{indent}<geom name="{name}" class="mass" fromto="{_v(0, 0, 0, chord, 0, 0)}" mass="{_f(chord)}"/>\n'
    points = layout.facet_points(side, k)
    bits = ' contype="2"' if k == layout.segments // 2 - 1 and _wall_rods(layout) else ""
    for facet, (a, b) in zip(layout.facet_names(side, k), zip(points[:-1], points[1:])):
        text += f'{indent}<geom name="{facet}" class="shell" fromto="{_v(a[0], a[1], 0, b[0], b[1], 0)}"{bits}/>\n'
    if layout.on_arc:   # what the pins meet
        arc = layout.arc_name(side, k)
        turn = "" if ARC_TURN[side] is None else f' quat="{ARC_TURN[side]}"'
        text += f'{indent}<geom name="{arc}" class="arc" mesh="{layout.arc_mesh(k)}"{turn}/>\n'
    return text


def _arc_meshes(layout: ModelLayout) -> str:
    """The links' arc meshes (``ModelLayout.arc_vertices``), one for each distinct arc, where the pins meet the arc;
    else nothing."""
    if not layout.on_arc:
        return ""
    links = {layout.arc_mesh(k): k for k in range(layout.segments // 2)}   # any link of that arc
    # nine digits: MuJoCo keeps a mesh's vertices in single precision
    rows = [f'    <mesh name="{mesh}" vertex="{" ".join(_f(float(f"{x:.9g}")) for x in layout.arc_vertices(k).ravel())}"/>\n'
            for mesh, k in sorted(links.items())]
    return "  <asset>\n" + "".join(rows) + "  </asset>\n"


def _crown_bead(layout: ModelLayout, indent: str) -> str:
    """The arch's crown: a ball of the strip's half thickness at the middle vertex, the one geom its indenter meets
    (``PointIndenter``); nothing in a set-up without that indenter."""
    if not any(getattr(p, "touches", None) == CROWN_GEOM for p in layout.primitives):
        return ""
    return f'{indent}<geom name="{CROWN_GEOM}" class="shell" type="sphere" size="{_f(layout.capsule_radius)}" pos="0 0 0"/>\n'


def _hinge(layout: ModelLayout, side: str, k: int, indent: str, bending_damping: float | None) -> str:
    """The hinge at link k's inner vertex; with ``bending_damping`` β its damping is β times its stiffness (a
    Kelvin–Voigt strip, M = B(κ − κ₀ + β κ̇): the same strip at every N and Φ), else the class's per-joint one."""
    stiffness = layout.hinge_stiffness(k)
    damping = "" if bending_damping is None else f' damping="{_f(bending_damping * stiffness)}"'
    return f'{indent}<joint name="hinge_{side}{k}" class="bend" stiffness="{_f(stiffness)}"{damping}/>\n'


def _chain(layout: ModelLayout, side: str, start: int, sign: float, depth: int, bending_damping: float | None) -> str:
    """Links start .. N/2−1 of one side, each a child of the last, turned by the mean of the two arcs."""
    if start >= layout.segments // 2:
        return ""
    indent = "  " * depth
    name = layout.link_name(side, start)
    a = layout.link_angles
    turn = sign * 0.5 * (a[start - 1] + a[start])
    return (
        f'{indent}<body name="{name}" pos="{_v(layout.chords[start - 1], 0, 0)}" euler="{_v(0, 0, turn)}">\n'
        + _hinge(layout, side, start, indent + "  ", bending_damping)
        + _link_geom(layout, side, start, indent + "  ")
        + _chain(layout, side, start + 1, sign, depth + 1, bending_damping)
        + f"{indent}</body>\n"
    )


def paired(primitive: Primitive) -> bool:
    """Whether the primitive meets the shell through explicit ``<pair>`` elements (the pins and the indenter's
    faces: four geoms), which carry the friction rows' own reference (``Numerics.friction_timeconst``).  The
    cavity's wall is a couple of hundred rods; a pair for each rod and link would be 10^4 pairs tested every
    step, so the wall keeps MuJoCo's automatic contacts (contype/conaffinity), but for the tips (``_wall_pairs``)."""
    return not isinstance(primitive, Rod)


def _side_facets(layout: ModelLayout, sides: tuple[str, ...]) -> list[str]:
    return [f for side in sides for k in range(layout.segments // 2) for f in layout.facet_names(side, k)]


def _partners(layout: ModelLayout, primitive: Primitive) -> list[str]:
    """The shell geoms a paired primitive meets.  The arch's crown pin meets its bead only.  Each face of the
    indenter is a plane (``_obstacle_geom``) and meets its own side's facets: an infinite plane would meet the
    other side's too, two contacts where the slab had one.  The pins meet every facet, or on the arc meshes the
    arc of the link under them (the pair is re-aimed as they slide: ``engines.mujoco.pins``)."""
    touches = getattr(primitive, "touches", None)
    if touches:
        return [touches]
    if isinstance(primitive, Slab):
        return _side_facets(layout, ("r" if primitive.role.side is Side.RIGHT else "l",))
    if layout.on_arc:   # one arc at a time, the one it is over (``engines.mujoco.pins`` hands it on)
        return [layout.arc_name(*layout.link_under(*primitive.centre))]
    return [g for side in ("r", "l") for k in range(layout.segments // 2) for g in layout.pin_partners(side, k)]


def _obstacle_geom(primitive: Primitive, mu: float, indent: str, origin_y: float = 0.0, on_arc: bool = False) -> str:
    """One primitive as an MJCF geom; a moving one is placed relative to its body at height ``origin_y``.
    A paired one collides through its pairs only (class ``paired``: contype = conaffinity = 0).  A pin that meets
    the links' arc meshes (``on_arc``) is a ball in the shell's plane: MuJoCo's capsule-mesh contact along the
    mesh's depth lost the corners in 11 % of the records (the ball's in-plane contact is the capsule's)."""
    colour = f'rgba="{_v(*primitive.colour)}"'
    # a paired geom's friction is its pairs' (_pairs): the geom's own would be read by nothing
    contact = 'class="paired"' if paired(primitive) else f'friction="{_v(mu, 0, 0)}"'
    if isinstance(primitive, Circle) and on_arc and not getattr(primitive, "touches", None):
        x, y = primitive.centre
        return (f'{indent}<geom name="{primitive.name}" type="sphere" size="{_f(primitive.radius)}" '
                f'pos="{_v(x, y, 0)}" {contact} {colour}/>\n')
    if isinstance(primitive, Circle):
        x, y = primitive.centre
        return (f'{indent}<geom name="{primitive.name}" type="capsule" size="{_f(primitive.radius)}"\n'
                f'{indent}      fromto="{_v(x, y, -DEPTH, x, y, DEPTH)}" {contact} {colour}/>\n')
    if isinstance(primitive, Rod):
        (ax, ay), (bx, by) = primitive.start, primitive.end
        return (f'{indent}<geom name="{primitive.name}" class="obstacle" type="capsule" size="{_f(primitive.radius)}"\n'
                f'{indent}      fromto="{_v(ax, ay, 0, bx, by, 0)}" {contact} {colour}/>\n')
    if isinstance(primitive, Slab):
        # Its face only, as a plane (normal -y: the solid is above it, drawn as the slab's face).  A box's bounding
        # sphere is as wide as the slab, so MuJoCo ran the capsule-box test on every facet every step (40 µs of a
        # 105 µs step at (0.75, 0.15)); a plane's filter drops each facet not within its own radius of the face.
        # The face is where the box's was, and no tip reaches the slab's ends (``FlatIndenter.reach_for``): runs
        # agree with the box's to round-off (max |ΔF| 0.06 % of the peak at a folding point, 0 at pinned ones).
        x, y = primitive.centre
        hx, hy = primitive.half_size
        return (f'{indent}<geom name="{primitive.name}" type="plane" pos="{_v(x, y - hy - origin_y, 0)}" '
                f'zaxis="0 -1 0"\n{indent}      size="{_v(hx, DEPTH, 0.1)}" {contact} {colour}/>\n')
    raise TypeError(f"no MJCF for obstacle primitive {type(primitive).__name__}")


def _obstacles(layout: ModelLayout, params: RunParams) -> str:
    """The fixed primitives in the world body, then one mocap body with the moving ones."""
    static = params.friction.static
    fixed = [p for p in layout.primitives if not p.moving]
    moving = [p for p in layout.primitives if p.moving]
    text = "".join(_obstacle_geom(p, static(p.role), "    ", on_arc=layout.on_arc) for p in fixed)
    if moving:
        origin_y = moving[0].centre[1]
        text += (f'    <body name="{MOVING_BODY}" mocap="true" pos="{_v(0, origin_y, 0)}">\n'
                 + "".join(_obstacle_geom(p, static(p.role), "      ", origin_y, layout.on_arc) for p in moving)
                 + "    </body>\n")
    return text


def _wall_rods(layout: ModelLayout) -> list[Rod]:
    return [p for p in layout.primitives if isinstance(p, Rod)]


def _wall_pairs(layout: ModelLayout) -> list[tuple[Primitive, str]]:
    """The tips and the cavity's wall: each rod and the tip link's facets on its side.  A tip slides along the wall
    while the hook pulls, and an automatic contact's friction rows share the normal rows' time constant, which
    lifts a sliding contact off by about 2 μ v t_c (``Numerics.friction_timeconst``): the tips touched the wall in
    only 36–40 % of the control steps at μ_e 0.2.  A pair carries the pins' friction reference.  The rest of the
    shell keeps automatic contacts with the wall (a pair for every facet and rod cost 4.3 times a step)."""
    tip = layout.segments // 2 - 1
    return [(rod, facet) for rod in _wall_rods(layout)
            for facet in layout.facet_names("r" if rod.role.side is Side.RIGHT else "l", tip)]


def _pairs(layout: ModelLayout, params: RunParams) -> str:
    """A ``<pair>`` for every paired primitive and each shell geom it meets (``_partners``), primitive by
    primitive, the right links then the left; then the tips' with the wall (``_wall_pairs``)."""
    static = params.friction.static
    meetings = [(p, link) for p in layout.primitives if paired(p) for link in _partners(layout, p)]
    rows = []
    for primitive, link in meetings + _wall_pairs(layout):
        mu = _f(static(primitive.role))
        rows.append(f'    <pair geom1="{primitive.name}" geom2="{link}" friction="{mu} {mu} 0 0 0"/>\n')
    return "  <contact>\n" + "".join(rows) + "  </contact>\n" if rows else ""


def build_mjcf(params: RunParams) -> str:
    """The MJCF text of one run.  The same ``params`` always give the same string."""
    lay = ModelLayout.of(params)
    num = params.numerics
    op = params.opening
    bottom_y = math.cos(op.psi) - 1.0
    contact_timeconst = 2.0 * num.timestep
    solimp = _v(num.contact_impedance, num.contact_impedance, 0.0001)
    middle = lay.link_angles[0]
    contype, conaffinity = _collision_bits(params)
    hook_body, hook_equality = _hook(lay, params, bottom_y)
    right_chain = _chain(lay, "r", 1, 1.0, 3, num.bending_damping)
    left_start = (
        f'      <body name="{lay.link_name("l", 0)}" pos="0 0 0" euler="{_v(0, 0, math.pi - middle)}">\n'
        + _hinge(lay, "l", 0, "        ", num.bending_damping)
        + _link_geom(lay, "l", 0, "        ")
        + _chain(lay, "l", 1, -1.0, 5, num.bending_damping)
        + "      </body>\n"
    )
    return f"""<mujoco model="mjsnap phi={_f(op.phi_over_pi)} psi={_f(op.psi_over_pi)} N={lay.segments}">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="{_f(num.timestep)}" gravity="0 0 0" integrator="Euler" cone="elliptic"
          impratio="{_f(num.impratio)}" solver="Newton" iterations="100" tolerance="1e-10"
          noslip_iterations="{num.noslip_iterations}" noslip_tolerance="1e-10">
    <flag midphase="{_midphase(params)}" island="{ISLANDS}"/>
  </option>
  <size memory="{_memory(params)}"/>
  <default>
    <pair condim="3" solref="{_f(contact_timeconst)} 1" solimp="{solimp}" solreffriction="{_f(num.friction_timeconst)} 1"/>
    <default class="shell">
      <geom type="capsule" size="{_f(lay.capsule_radius)}" contype="{contype}" conaffinity="{conaffinity}" condim="3"
            friction="0 0 0" mass="0" rgba="0.95 0.55 0.15 1"/>
    </default>
    <default class="arc">
      <geom type="mesh" contype="0" conaffinity="0" condim="3" friction="0 0 0" mass="0" group="3"
            rgba="0.95 0.55 0.15 0.3"/>
    </default>
    <default class="mass">
      <geom type="capsule" size="{_f(lay.capsule_radius)}" contype="0" conaffinity="0" friction="0 0 0" group="3"/>
    </default>
    <default class="bend">
      <joint type="hinge" axis="0 0 1" springref="0" ref="0"
             armature="{_f(num.armature)}" damping="{_f(num.damping)}"/>
    </default>
    <default class="obstacle">
      <geom contype="0" conaffinity="1" condim="3" priority="1" solref="{_f(contact_timeconst)} 1"
            solimp="{solimp}"/>
    </default>
    <default class="paired">
      <geom contype="0" conaffinity="0"/>
    </default>
  </default>
{_arc_meshes(lay)}  <worldbody>
{_obstacles(lay, params)}{hook_body}    <body name="{lay.link_name("r", 0)}" pos="{_v(0, bottom_y, 0)}" \
euler="{_v(0, 0, 0.5 * middle)}">
      <joint name="{ROOT_JOINTS[0]}" type="slide" axis="1 0 0" damping="{_f(num.damping)}"/>
      <joint name="{ROOT_JOINTS[1]}" type="slide" axis="0 1 0" damping="{_f(num.damping)}"/>
      <joint name="{ROOT_JOINTS[2]}" type="hinge" axis="0 0 1" damping="{_f(num.damping)}"/>
{_link_geom(lay, "r", 0, "      ")}{_crown_bead(lay, "      ")}{right_chain}{left_start}    </body>
  </worldbody>
{_pairs(lay, params)}{hook_equality}{_indenter_sensor(params)}</mujoco>
"""


#: The sensor of the force the indenter exerts on the shell, every step (world frame): the energy account's work.
INDENTER_FORCE = "indenter_force"


def _indenter_sensor(params: RunParams) -> str:
    """MuJoCo's contact sensor on the indenter, for a run with an energy account (``until`` past the push): it
    sums the indenter's contacts in C every step, where reading them from Python cost 65 µs a step."""
    if params.scenario.until == "eps_max":
        return ""
    return (f'  <sensor>\n    <contact name="{INDENTER_FORCE}" body1="{MOVING_BODY}" data="force" reduce="netforce"/>\n'
            f'  </sensor>\n')
