"""A run shown in MuJoCo's own viewer (``mjsnap view``): the model rebuilt from the run's parameters, and each
frame's shell set in it from the frame's vertices.

A run records the shell as its centreline's vertices, not as MuJoCo's qpos.  The chain is planar and every
joint turns about z, so a link's heading is its parent's plus its hinge's angle plus the turn its body frame
was built with: ``qpos_from_vertices`` reads each link's heading off its chord, subtracts the headings of the
unloaded arc (the model at qpos0), and gives the root's slides the middle vertex's displacement.  Forward
kinematics of that qpos gives the vertices back to rounding (tests/test_replay.py).
"""

from __future__ import annotations

import math
import os
import sys
import time

import mujoco
import numpy as np

from .build import MOVING_BODY, build_mjcf
from .layout import ModelLayout


def _link_bodies(model: mujoco.MjModel, layout: ModelLayout) -> tuple[list[int], list[int]]:
    half = layout.segments // 2
    return tuple([model.body(layout.link_name(side, k)).id for k in range(half)] for side in ("l", "r"))


def _headings(vertices: np.ndarray, half: int) -> tuple[np.ndarray, np.ndarray]:
    """Each link's chord heading (left links from the middle out, right links the same): its body's x axis."""
    middle = half
    left = vertices[middle - np.arange(half) - 1] - vertices[middle - np.arange(half)]
    right = vertices[middle + np.arange(half) + 1] - vertices[middle + np.arange(half)]
    return np.arctan2(left[:, 1], left[:, 0]), np.arctan2(right[:, 1], right[:, 0])


def _wrapped(angle: np.ndarray) -> np.ndarray:
    return (angle + math.pi) % (2 * math.pi) - math.pi


class ChainPose:
    """The unloaded chain's headings and middle vertex (the model at qpos0), to turn vertices into qpos."""

    def __init__(self, model: mujoco.MjModel, layout: ModelLayout) -> None:
        self.model, self.half = model, layout.segments // 2
        self.left, self.right = _link_bodies(model, layout)
        rest = mujoco.MjData(model)
        mujoco.mj_kinematics(model, rest)
        self.rest_left = np.arctan2(rest.xmat[self.left, 3], rest.xmat[self.left, 0])
        self.rest_right = np.arctan2(rest.xmat[self.right, 3], rest.xmat[self.right, 0])
        self.rest_middle = rest.xpos[self.right[0], :2].copy()
        # the root's slides act along their axes in the world (the root body is built turned), before its hinge
        self.slide_axes = rest.xaxis[:, :2].copy()

    def qpos(self, vertices: np.ndarray) -> np.ndarray:
        """The qpos whose chain passes through ``vertices`` ((N+1, 2), left tip to right tip)."""
        model = self.model
        left, right = _headings(np.asarray(vertices, float), self.half)
        turn = {}
        for bodies, now, rest, parent_of_first in ((self.right, right, self.rest_right, None),
                                                   (self.left, left, self.rest_left, (right[0], self.rest_right[0]))):
            for k, body in enumerate(bodies):
                if k:
                    parent_now, parent_rest = now[k - 1], rest[k - 1]
                elif parent_of_first is not None:
                    parent_now, parent_rest = parent_of_first
                else:
                    parent_now, parent_rest = 0.0, 0.0   # the root turns against the world
                turn[body] = float(_wrapped((now[k] - parent_now) - (rest[k] - parent_rest)))
        qpos = model.qpos0.copy()
        shift = np.asarray(vertices, float)[self.half] - self.rest_middle
        for joint in range(model.njnt):
            body, address = int(model.jnt_bodyid[joint]), int(model.jnt_qposadr[joint])
            if model.jnt_type[joint] == mujoco.mjtJoint.mjJNT_HINGE:
                qpos[address] = turn[body]
            elif model.jnt_type[joint] == mujoco.mjtJoint.mjJNT_SLIDE:
                qpos[address] = float(np.dot(self.slide_axes[joint], shift))
        return qpos


def display_available() -> bool:
    """A screen to open a window on: macOS and Windows have one; on Linux, X11 or Wayland must be set."""
    return sys.platform in ("darwin", "win32") or bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


class ViewerSink:
    """A pipeline sink that shows the run in ``mujoco.viewer`` as it is simulated, one frame per
    ``frame_interval`` of simulated time, at ``rate`` time units a second; the window stays until closed."""

    def __init__(self, frame_interval: float = 0.1, rate: float = 10.0) -> None:
        self.frame_interval, self.rate = frame_interval, rate
        self.written: list = []
        self.viewer = None

    def __enter__(self) -> "ViewerSink":
        return self

    def __exit__(self, *exc) -> None:
        if self.viewer is not None:
            self.viewer.close()

    def begin(self, params, scene) -> None:
        import mujoco.viewer

        self.model = mujoco.MjModel.from_xml_string(build_mjcf(params))
        self.data = mujoco.MjData(self.model)
        self.pose = ChainPose(self.model, ModelLayout.of(params))
        self.indenter = int(self.model.body(MOVING_BODY).mocapid[0])
        self.start_y = float(self.data.mocap_pos[self.indenter][1])
        self.viewer = mujoco.viewer.launch_passive(self.model, self.data)

    def frame(self, frame) -> None:
        self.data.qpos[:] = self.pose.qpos(frame.vertices)
        self.data.mocap_pos[self.indenter][1] = self.start_y - frame.indenter_travel
        mujoco.mj_forward(self.model, self.data)
        self.viewer.sync()
        time.sleep(self.frame_interval / self.rate)

    def finish(self, result) -> None:
        while self.viewer.is_running():   # the last frame stays on screen until the window is closed
            time.sleep(0.1)
