"""MCAP logging of one run for playback in Foxglove, written with foxglove-sdk.

Topics (``log_time`` = simulated time in ns; one simulated time unit, √(ρA R⁴/B),
is shown as one second):
- ``/scene`` (foxglove.SceneUpdate), every ``frame_interval`` of simulated time:
  the shell as a line strip of its thickness, the indenter, the pins, and the
  contacts with force arrows, green while sticking and red while slipping.
  Lengths in metres.
- ``/indenter`` (JSON ``mjsnap.Indenter``), at every recorded sample: ε,
  displacement [mm], F_y rescaled and [N].  This is the force curve, exactly.
- ``/contacts`` (JSON ``mjsnap.Contacts``), at every recorded sample: one object
  per contact, keyed by its stable name, so Plot paths such as
  ``/contacts.tip_right.ratio`` are continuous.
- ``/events`` (JSON ``mjsnap.Event``): the slip events, the end of the run, the mode.
- metadata ``mjsnap``: parameters, versions, the MJCF, the summary.

The file is written under a temporary name and renamed when it is complete.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import foxglove
import numpy as np
from foxglove.channels import SceneUpdateChannel
from foxglove.messages import (
    ArrowPrimitive, Color, CubePrimitive, CylinderPrimitive, LinePrimitive, LinePrimitiveLineType, Point3, Pose,
    Quaternion, SceneEntity, SceneUpdate, SpherePrimitive, Timestamp, Vector3,
)

from .classify import Classification
from .contacts import CONTACT_NAMES
from .mjcf import INDENTER_HALF_HEIGHT, ModelLayout
from .output import atomic_path
from .params import RunParams
from .simulate import Frame, RunOutput

FRAME_ID = "world"
_STICK = Color(r=0.1, g=0.7, b=0.2, a=1.0)
_SLIP = Color(r=0.9, g=0.1, b=0.1, a=1.0)
_SHELL = Color(r=0.95, g=0.55, b=0.15, a=1.0)
_STEEL = Color(r=0.35, g=0.35, b=0.4, a=1.0)
_GLASS = Color(r=0.5, g=0.7, b=0.9, a=0.5)
_IDENTITY = Quaternion(x=0.0, y=0.0, z=0.0, w=1.0)
#: Arrow length per unit force (B/R²), in R.
ARROW_SCALE = 0.05

_NUMBER = {"type": ["number", "null"]}
INDENTER_SCHEMA = {
    "title": "mjsnap.Indenter", "type": "object",
    "properties": {"time": _NUMBER, "eps": _NUMBER, "displacement_mm": _NUMBER, "force": _NUMBER, "force_N": _NUMBER},
}
_CONTACT_SCHEMA = {
    "type": "object",
    "properties": {k: _NUMBER for k in ("normal", "tangential", "ratio", "velocity", "x", "y", "arclength")}
    | {"active": {"type": "boolean"}, "slipping": {"type": "boolean"}},
}
CONTACTS_SCHEMA = {
    "title": "mjsnap.Contacts", "type": "object",
    "properties": {"eps": _NUMBER} | {name.replace("-", "_"): _CONTACT_SCHEMA for name in CONTACT_NAMES},
}
EVENT_SCHEMA = {
    "title": "mjsnap.Event", "type": "object",
    "properties": {"kind": {"type": "string"}, "eps": _NUMBER, "contact": {"type": ["string", "null"]},
                   "direction": {"type": ["string", "null"]}, "mode": {"type": ["string", "null"]},
                   "status": {"type": ["string", "null"]}, "message": {"type": ["string", "null"]}},
}


def _schema(spec: dict) -> foxglove.Schema:
    return foxglove.Schema(name=spec["title"], encoding="jsonschema", data=json.dumps(spec).encode())


def _ns(time_: float) -> int:
    return int(round(time_ * 1e9))


def _num(x) -> float | None:
    x = float(x)
    return x if math.isfinite(x) else None


def _point(x: float, y: float, scale: float) -> Point3:
    return Point3(x=float(x) * scale, y=float(y) * scale, z=0.0)


def _pose(x: float, y: float, scale: float, orientation: Quaternion = _IDENTITY) -> Pose:
    return Pose(position=Vector3(x=float(x) * scale, y=float(y) * scale, z=0.0), orientation=orientation)


def _arrow_pose(x: float, y: float, fx: float, fy: float, scale: float) -> Pose:
    """An arrow along (fx, fy) in the x-y plane (Foxglove arrows point along +x)."""
    angle = math.atan2(fy, fx)
    return _pose(x, y, scale, Quaternion(x=0.0, y=0.0, z=math.sin(0.5 * angle), w=math.cos(0.5 * angle)))


class McapRecorder:
    """Streams one run into ``target`` (via a temporary file); use as a context manager."""

    def __init__(self, params: RunParams, target: Path, *, frame_interval: float = 0.1) -> None:
        self.params = params
        self.target = Path(target)
        self.frame_interval = frame_interval
        self.layout = ModelLayout.of(params)
        self.scale = params.material.radius  # R in metres
        self._atomic = atomic_path(self.target)
        # the pins and the indenter's size do not change: built once, not per frame
        s, lay = self.scale, self.layout
        self._indenter_size = Vector3(x=2 * lay.indenter_half_width * s, y=2 * INDENTER_HALF_HEIGHT * s, z=0.3 * s)
        self._pins = [CylinderPrimitive(pose=_pose(x, lay.pin_y, s),
                                        size=Vector3(x=2 * lay.pin_radius * s, y=2 * lay.pin_radius * s, z=0.3 * s),
                                        color=_STEEL) for x in (-lay.pin_x, lay.pin_x)]

    def __enter__(self) -> "McapRecorder":
        temporary = self._atomic.__enter__()
        self.context = foxglove.Context()
        self.writer = foxglove.open_mcap(temporary, allow_overwrite=True, context=self.context)
        self.scene = SceneUpdateChannel("/scene", context=self.context)
        self.indenter = foxglove.Channel("/indenter", schema=_schema(INDENTER_SCHEMA), message_encoding="json",
                                         context=self.context)
        self.contacts = foxglove.Channel("/contacts", schema=_schema(CONTACTS_SCHEMA), message_encoding="json",
                                         context=self.context)
        self.events = foxglove.Channel("/events", schema=_schema(EVENT_SCHEMA), message_encoding="json",
                                       context=self.context)
        return self

    def __exit__(self, kind, value, traceback) -> bool:
        try:
            self.writer.close()
        finally:
            self._atomic.__exit__(kind, value, traceback)
        return False

    # ------------------------------------------------------------------ during the run

    def frame(self, frame: Frame) -> None:
        self.scene.log(self._scene(frame), log_time=_ns(frame.time))

    def _scene(self, frame: Frame) -> SceneUpdate:
        s, lay = self.scale, self.layout
        stamp = Timestamp(sec=int(frame.time), nsec=int(round((frame.time % 1.0) * 1e9)) % 1_000_000_000)
        shell = LinePrimitive(type=LinePrimitiveLineType.LineStrip, thickness=2 * lay.capsule_radius * s,
                              points=[_point(x, y, s) for x, y in frame.vertices], color=_SHELL)
        indenter = CubePrimitive(pose=_pose(0.0, frame.indenter_face + INDENTER_HALF_HEIGHT, s),
                                 size=self._indenter_size, color=_GLASS)
        spheres, arrows = [], []
        c = frame.contacts
        for k in range(len(CONTACT_NAMES)):
            if not c.active[k]:
                continue
            colour = _SLIP if frame.slipping[k] else _STICK
            x, y = c.position[k]
            spheres.append(SpherePrimitive(pose=_pose(x, y, s), size=Vector3(x=0.02 * s, y=0.02 * s, z=0.02 * s),
                                           color=colour))
            fn, ft = c.normal_force[k], c.tangential_force[k]
            magnitude = math.hypot(fn, ft)
            if magnitude > 0:
                fx, fy = self._force_direction(frame, k)
                arrows.append(ArrowPrimitive(pose=_arrow_pose(x, y, fx, fy, s), shaft_length=ARROW_SCALE * magnitude * s,
                                             shaft_diameter=0.006 * s, head_length=0.015 * s, head_diameter=0.015 * s,
                                             color=colour))
        entities = [
            SceneEntity(timestamp=stamp, frame_id=FRAME_ID, id="shell", lines=[shell]),
            SceneEntity(timestamp=stamp, frame_id=FRAME_ID, id="indenter", cubes=[indenter]),
            SceneEntity(timestamp=stamp, frame_id=FRAME_ID, id="pins", cylinders=self._pins),
            SceneEntity(timestamp=stamp, frame_id=FRAME_ID, id="contacts", spheres=spheres, arrows=arrows),
        ]
        return SceneUpdate(entities=entities)

    def _force_direction(self, frame: Frame, k: int) -> tuple[float, float]:
        """World direction of the force on the shell at contact k, from its normal and tangential parts."""
        c = frame.contacts
        x, y = c.position[k]
        if k < 2:  # tips: normal is down (the indenter pushes), tangent outward
            n = (0.0, -1.0)
            t = (1.0 if x > 0 else -1.0, 0.0)
        else:      # corners: normal from the pin to the contact point, tangent toward the tip
            px = self.layout.pin_x if x > 0 else -self.layout.pin_x
            dx, dy = x - px, y - self.layout.pin_y
            norm = math.hypot(dx, dy) or 1.0
            n = (dx / norm, dy / norm)
            t = (n[1], -n[0]) if x > 0 else (-n[1], n[0])
        fn, ft = c.normal_force[k], c.tangential_force[k]
        return fn * n[0] + ft * t[0], fn * n[1] + ft * t[1]

    # ------------------------------------------------------------------ after the run

    def finish(self, run: RunOutput, result: Classification, record: dict) -> Path:
        """Log the recorded curve, per-contact records, events and metadata; returns the target path."""
        rec = run.recording
        m = run.params.material
        for i in range(len(rec.eps)):
            t = _ns(rec.time[i])
            self.indenter.log({"time": float(rec.time[i]), "eps": float(rec.eps[i]),
                               "displacement_mm": float(rec.eps[i] * m.radius * 1e3), "force": float(rec.force[i]),
                               "force_N": float(rec.force[i] * m.force_unit)}, log_time=t)
            contacts = {"eps": float(rec.eps[i])}
            for k, name in enumerate(CONTACT_NAMES):
                contacts[name.replace("-", "_")] = {
                    "active": bool(rec.active[i, k]), "slipping": bool(rec.slipping[i, k]),
                    "normal": _num(rec.normal_force[i, k]), "tangential": _num(rec.tangential_force[i, k]),
                    "ratio": _num(rec.ratio[i, k]), "velocity": _num(rec.tangential_velocity[i, k]),
                    "x": _num(rec.position[i, k, 0]), "y": _num(rec.position[i, k, 1]),
                    "arclength": _num(rec.arclength[i, k]),
                }
            self.contacts.log(contacts, log_time=t)
        for event in result.events:
            i = int(np.searchsorted(rec.eps, event.eps))
            self.events.log({"kind": "slip", **event.to_dict(), "mode": None, "status": None, "message": None},
                            log_time=_ns(rec.time[min(i, len(rec.time) - 1)]))
        end = _ns(rec.time[-1]) if len(rec.time) else 0
        self.events.log({"kind": "end", "eps": _num(rec.eps[-1]) if len(rec.eps) else None, "contact": None,
                         "direction": None, "mode": result.mode.value if result.mode else None, "status": run.status.value,
                         "message": run.message}, log_time=end)
        self.writer.write_metadata("mjsnap", {
            "params": json.dumps(run.params.to_dict()),
            "versions": json.dumps(record["versions"]),
            "summary": json.dumps(record),
            "mjcf": run.mjcf,
        })
        return self.target
