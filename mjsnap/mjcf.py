"""The MJCF generator: pure and deterministic (fixed float formatting), no mujoco import.

Units: length R, force B/R², linear mass density 1.  World frame = the theory's
frame: x from the symmetry axis, y up from the height of the mouth corners, z out
of the plane.  The unloaded arc's centre is at (0, cos Ψ).

The shell is a chain of ``segments`` capsules, each the chord of an arc of angle
about dθ = 2Φ/N (so every vertex lies on the arc), with hinge stiffness B/(R ΔS),
ΔS the arc a hinge stands for (B/(R dθ) for equal links).  The corner sits at the
middle of a link (see ``corner_centred_partition``).  Each child body is rotated
from its parent by the mean of the two links' arcs in the XML, with
ref = springref = 0, so the reset pose is exactly the stress-free arc.  The chain is rooted at its
middle vertex (s = 0) with planar rigid motion; the root body carries the first
right link and the first left link is its child.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .params import RunParams
from .partition import corner_centred_partition

#: Geom names the measurement code looks up.
INDENTER_LEFT, INDENTER_RIGHT = "indenter_left", "indenter_right"
PIN_LEFT, PIN_RIGHT = "pin_left", "pin_right"
OBSTACLES = (INDENTER_LEFT, INDENTER_RIGHT, PIN_LEFT, PIN_RIGHT)
INDENTER_HALF_HEIGHT = 0.05


def _f(x: float) -> str:
    """Fixed-precision float text, so the same parameters always give the same bytes."""
    text = f"{x:.12g}"
    return "0" if text == "-0" else text


def _v(*xs: float) -> str:
    return " ".join(_f(x) for x in xs)


@dataclass(frozen=True)
class ModelLayout:
    """Where things are in the generated model (units of R).

    ``link_angles`` are the arc angles of one side's links from the middle
    outward (both sides are mirror images); ``corner_link`` is the index of the
    link whose chord midpoint touches the pin in the reset pose.
    """

    segments: int
    link_angles: tuple[float, ...]
    corner_link: int
    capsule_radius: float
    tip_height: float          # centreline tip above the corners, Y/R
    indenter_face_start: float  # y of the indenter's face at ε = 0 (touching the tips' capsules)
    pin_x: float
    pin_y: float
    pin_radius: float
    indenter_half_width: float  # the box spans |x| <= this, beyond the tips at any ε

    @classmethod
    def of(cls, params: RunParams) -> "ModelLayout":
        op, n = params.opening, params.numerics.segments
        angles = corner_centred_partition(op.phi, op.psi, n // 2)
        corner_link = int(np.searchsorted(np.cumsum(angles), op.psi))
        r = params.material.half_thickness
        r_pin = params.numerics.pin_radius
        # The corner link's chord midpoint lies cos(h/2) from the arc centre at angle Ψ;
        # the pin centre is a capsule radius plus a pin radius beyond it.
        reach = math.cos(0.5 * angles[corner_link]) + r + r_pin
        return cls(
            segments=n, link_angles=angles, corner_link=corner_link, capsule_radius=r,
            tip_height=op.tip_height, indenter_face_start=op.tip_height + r,
            pin_x=reach * math.sin(op.psi), pin_y=math.cos(op.psi) - reach * math.cos(op.psi), pin_radius=r_pin,
            indenter_half_width=math.sin(op.phi) + 0.6,
        )

    @property
    def chords(self) -> np.ndarray:
        """Link lengths 2 sin(a/2), middle outward."""
        return 2.0 * np.sin(0.5 * np.asarray(self.link_angles))

    @property
    def link_starts(self) -> np.ndarray:
        """Arc angle (= arclength over R) of each link's inner vertex."""
        return np.concatenate([[0.0], np.cumsum(self.link_angles)[:-1]])

    def hinge_stiffness(self, k: int) -> float:
        """B over the arclength the hinge at link k's inner vertex stands for.

        The discrete bending energy B(Δθ − Δθ₀)²/(2ΔS), with ΔS the mean of the two
        links' arcs; the middle hinge joins the two mirror-image middle links.
        """
        a = self.link_angles
        return 2.0 / (a[k] + a[k - 1]) if k > 0 else 1.0 / a[0]

    def link_name(self, side: str, k: int) -> str:
        """Link k (0 at the middle) on side 'r' or 'l'."""
        return f"link_{side}{k}"


def _link_geom(layout: ModelLayout, name: str, k: int, indent: str) -> str:
    chord = float(layout.chords[k])
    return (f'{indent}<geom name="{name}" class="shell" fromto="{_v(0, 0, 0, chord, 0, 0)}" '
            f'mass="{_f(chord)}"/>\n')


def _hinge(layout: ModelLayout, side: str, k: int, indent: str) -> str:
    return f'{indent}<joint name="hinge_{side}{k}" class="bend" stiffness="{_f(layout.hinge_stiffness(k))}"/>\n'


def _chain(layout: ModelLayout, side: str, start: int, sign: float, depth: int) -> str:
    """Links start .. N/2−1 of one side, each a child of the last, turned by the mean of the two arcs."""
    if start >= layout.segments // 2:
        return ""
    indent = "  " * depth
    name = layout.link_name(side, start)
    a = layout.link_angles
    turn = sign * 0.5 * (a[start - 1] + a[start])
    return (
        f'{indent}<body name="{name}" pos="{_v(layout.chords[start - 1], 0, 0)}" euler="{_v(0, 0, turn)}">\n'
        + _hinge(layout, side, start, indent + "  ")
        + _link_geom(layout, name, start, indent + "  ")
        + _chain(layout, side, start + 1, sign, depth + 1)
        + f"{indent}</body>\n"
    )


def build_mjcf(params: RunParams) -> str:
    """The MJCF text of one run.  The same ``params`` always give the same string."""
    lay = ModelLayout.of(params)
    num, fr = params.numerics, params.friction
    op = params.opening
    bottom_y = math.cos(op.psi) - 1.0
    half_width = lay.indenter_half_width
    contact_timeconst = 2.0 * num.timestep
    middle = lay.link_angles[0]
    left_start = (
        f'      <body name="{lay.link_name("l", 0)}" pos="0 0 0" euler="{_v(0, 0, math.pi - middle)}">\n'
        + _hinge(lay, "l", 0, "        ")
        + _link_geom(lay, lay.link_name("l", 0), 0, "        ")
        + _chain(lay, "l", 1, -1.0, 5)
        + "      </body>\n"
    )
    return f"""<mujoco model="mjsnap phi={_f(op.phi_over_pi)} psi={_f(op.psi_over_pi)} N={lay.segments}">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="{_f(num.timestep)}" gravity="0 0 0" integrator="Euler" cone="elliptic"
          solver="Newton" iterations="100" tolerance="1e-10" noslip_iterations="5" noslip_tolerance="1e-10"/>
  <size memory="4M"/>
  <default>
    <default class="shell">
      <geom type="capsule" size="{_f(lay.capsule_radius)}" contype="1" conaffinity="0" condim="3"
            friction="0 0 0" rgba="0.95 0.55 0.15 1"/>
    </default>
    <default class="bend">
      <joint type="hinge" axis="0 0 1" springref="0" ref="0"
             armature="{_f(num.armature)}" damping="{_f(num.damping)}"/>
    </default>
    <default class="obstacle">
      <geom contype="0" conaffinity="1" condim="3" priority="1" solref="{_f(contact_timeconst)} 1"
            solimp="0.99 0.99 0.0001"/>
    </default>
  </default>
  <worldbody>
    <geom name="{PIN_LEFT}" class="obstacle" type="capsule" size="{_f(lay.pin_radius)}"
          fromto="{_v(-lay.pin_x, lay.pin_y, -0.3, -lay.pin_x, lay.pin_y, 0.3)}" friction="{_v(fr.mu_e, 0, 0)}" rgba="0.3 0.3 0.35 1"/>
    <geom name="{PIN_RIGHT}" class="obstacle" type="capsule" size="{_f(lay.pin_radius)}"
          fromto="{_v(lay.pin_x, lay.pin_y, -0.3, lay.pin_x, lay.pin_y, 0.3)}" friction="{_v(fr.mu_e, 0, 0)}" rgba="0.3 0.3 0.35 1"/>
    <body name="indenter" mocap="true" pos="{_v(0, lay.indenter_face_start + INDENTER_HALF_HEIGHT, 0)}">
      <geom name="{INDENTER_LEFT}" class="obstacle" type="box" pos="{_v(-0.5 * half_width, 0, 0)}"
            size="{_v(0.5 * half_width, INDENTER_HALF_HEIGHT, 0.3)}" friction="{_v(fr.mu_i, 0, 0)}" rgba="0.5 0.7 0.9 0.6"/>
      <geom name="{INDENTER_RIGHT}" class="obstacle" type="box" pos="{_v(0.5 * half_width, 0, 0)}"
            size="{_v(0.5 * half_width, INDENTER_HALF_HEIGHT, 0.3)}" friction="{_v(fr.mu_i, 0, 0)}" rgba="0.5 0.7 0.9 0.6"/>
    </body>
    <body name="{lay.link_name("r", 0)}" pos="{_v(0, bottom_y, 0)}" euler="{_v(0, 0, 0.5 * middle)}">
      <joint name="root_x" type="slide" axis="1 0 0" damping="{_f(num.damping)}"/>
      <joint name="root_y" type="slide" axis="0 1 0" damping="{_f(num.damping)}"/>
      <joint name="root_rz" type="hinge" axis="0 0 1" damping="{_f(num.damping)}"/>
{_link_geom(lay, lay.link_name("r", 0), 0, "      ")}{_chain(lay, "r", 1, 1.0, 3)}{left_start}    </body>
  </worldbody>
</mujoco>
"""
