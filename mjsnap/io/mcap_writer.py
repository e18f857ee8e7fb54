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
- ``/events`` (JSON ``mjsnap.Event``): the slip events, the quasi-static path's snaps and singular points beside
  them (``path_snap``, ``path_bifurcation``, ``path_limit``), the end of the run, the mode.
- metadata ``mjsnap``: parameters, versions, the MJCF, the summary.

The file is written under a temporary name and renamed when it is complete.
"""

from __future__ import annotations

import io
import json
import math
from pathlib import Path

import foxglove
import numpy as np
from foxglove.channels import SceneUpdateChannel
from foxglove.messages import (
    ArrowPrimitive,
    Color,
    CubePrimitive,
    CylinderPrimitive,
    LinePrimitive,
    LinePrimitiveLineType,
    Point3,
    Pose,
    Quaternion,
    SceneEntity,
    SceneUpdate,
    SpherePrimitive,
    Timestamp,
    Vector3,
)

from ..engines.recording import Frame
from ..scenario import Circle, Rod, Scene, Slab
from ..scenario.obstacles import DEPTH
from .files import write_bytes

FRAME_ID = "world"
_STICK = Color(r=0.1, g=0.7, b=0.2, a=1.0)
_SLIP = Color(r=0.9, g=0.1, b=0.1, a=1.0)
_SHELL = Color(r=0.95, g=0.55, b=0.15, a=1.0)
_IDENTITY = Quaternion(x=0.0, y=0.0, z=0.0, w=1.0)
#: Arrow length per unit force (B/R²), in R.
ARROW_SCALE = 0.05

# One type per field: Foxglove's JSON-schema parser (and Lichtblick's) accepts no type lists and drops a
# topic whose schema has one.  A missing value is an absent field (``_present``), never null.
_NUMBER = {"type": "number"}
_STRING = {"type": "string"}
INDENTER_SCHEMA = {
    "title": "mjsnap.Indenter", "type": "object",
    "properties": {k: _NUMBER for k in ("time", "eps", "displacement_mm", "force", "force_N", "force_min", "force_max")},
}
_CONTACT_SCHEMA = {
    "type": "object",
    "properties": {k: _NUMBER for k in ("normal", "tangential", "ratio", "velocity", "x", "y", "arclength")}
    | {"active": {"type": "boolean"}, "slipping": {"type": "boolean"}},
}


def contacts_schema(roles) -> dict:
    """One object per contact role, keyed by the role's key, so Plot paths such as /contacts.tip_right.ratio work."""
    return {"title": "mjsnap.Contacts", "type": "object",
            "properties": {"eps": _NUMBER} | {role.key: _CONTACT_SCHEMA for role in roles}}
EVENT_SCHEMA = {
    "title": "mjsnap.Event", "type": "object",
    "properties": {"kind": _STRING, "eps": _NUMBER, "contact": _STRING, "direction": _STRING,
                   "censored": {"type": "boolean"}, "mode": _STRING, "status": _STRING, "message": _STRING},
}


def _schema(spec: dict) -> foxglove.Schema:
    return foxglove.Schema(name=spec["title"], encoding="jsonschema", data=json.dumps(spec).encode())


def _ns(time_: float) -> int:
    return int(round(time_ * 1e9))


def _num(x) -> float | None:
    x = float(x)
    return x if math.isfinite(x) else None


def _present(record: dict) -> dict:
    """The record without its missing (None) values: an absent field is how a JSON message says 'no value'."""
    return {k: _present(v) if isinstance(v, dict) else v for k, v in record.items() if v is not None}


def _path_events(result) -> list[tuple[float, str, str]]:
    """The quasi-static path's snaps and singular points beside the run: (ε, kind, what it says)."""
    path = result.theory.quasistatic if result.theory is not None else None
    if path is None:
        return []
    return [(e["eps"], e["kind"], f"the quasi-static path: {e['kind']}" + (f" ({e['direction']})" if e["direction"] else "")
             + (f"; {path['message']}" if e["kind"] == "snap" else ""))
            for e in path["events"] if e["kind"] in ("snap", "bifurcation", "limit")]


def _point(x: float, y: float, scale: float) -> Point3:
    return Point3(x=float(x) * scale, y=float(y) * scale, z=0.0)


def _pose(x: float, y: float, scale: float, orientation: Quaternion = _IDENTITY) -> Pose:
    return Pose(position=Vector3(x=float(x) * scale, y=float(y) * scale, z=0.0), orientation=orientation)


def _arrow_pose(x: float, y: float, fx: float, fy: float, scale: float) -> Pose:
    """An arrow along (fx, fy) in the x-y plane (Foxglove arrows point along +x)."""
    angle = math.atan2(fy, fx)
    return _pose(x, y, scale, Quaternion(x=0.0, y=0.0, z=math.sin(0.5 * angle), w=math.cos(0.5 * angle)))


def _colour(rgba: tuple[float, float, float, float]) -> Color:
    return Color(r=rgba[0], g=rgba[1], b=rgba[2], a=rgba[3])


class McapSink:
    """Records one run and writes it to ``target``: a sink of the pipeline, used as a context manager.

    The SDK writes into memory (a run's MCAP is about 1 MB) and the file is written by Python,
    atomically, when the run is done: a full disk or a file size limit then raises the OSError
    that says so, where the SDK's own file writer only says "I/O error", and a killed run
    leaves no partial file.
    """

    def __init__(self, target: Path, *, frame_interval: float = 0.1) -> None:
        self.target = Path(target)
        self.frame_interval = frame_interval
        self.written: list[Path] = []

    def __enter__(self) -> "McapSink":
        self._buffer = io.BytesIO()
        self.context = foxglove.Context()
        self.writer = foxglove.open_mcap(self._buffer, context=self.context)
        return self

    def __exit__(self, kind, value, traceback) -> bool:
        self.writer.close()
        if kind is None:
            write_bytes(self.target, self._buffer.getvalue())
        return False

    def begin(self, params, scene: Scene) -> None:
        self.scale = params.material.radius  # R in metres
        self.scene = scene
        self.roles = params.scenario.roles
        self.channels = {
            "/scene": SceneUpdateChannel("/scene", context=self.context),
            "/indenter": foxglove.Channel("/indenter", schema=_schema(INDENTER_SCHEMA), message_encoding="json",
                                          context=self.context),
            "/contacts": foxglove.Channel("/contacts", schema=_schema(contacts_schema(self.roles)),
                                          message_encoding="json", context=self.context),
            "/events": foxglove.Channel("/events", schema=_schema(EVENT_SCHEMA), message_encoding="json",
                                        context=self.context),
        }
        # the fixed obstacles do not change: built once, not per frame
        self._fixed = self._primitives(scene.fixed, 0.0)

    # ------------------------------------------------------------------ during the run

    def _primitives(self, primitives, travel: float) -> dict[str, list]:
        """Cubes and cylinders of the primitives, moving ones lowered by ``travel``."""
        s = self.scale
        cubes, cylinders = [], []
        for p in primitives:
            x, y = p.centre[0], p.centre[1] - (travel if p.moving else 0.0)
            if isinstance(p, Slab):
                cubes.append(CubePrimitive(pose=_pose(x, y, s), color=_colour(p.colour), size=Vector3(
                    x=2 * p.half_size[0] * s, y=2 * p.half_size[1] * s, z=2 * DEPTH * s)))
            elif isinstance(p, Circle):
                cylinders.append(CylinderPrimitive(pose=_pose(x, y, s), color=_colour(p.colour), size=Vector3(
                    x=2 * p.radius * s, y=2 * p.radius * s, z=2 * DEPTH * s)))
            elif isinstance(p, Rod):   # a piece of the cavity's wall: a slab along the rod, turned about z
                dx, dy = p.end[0] - p.start[0], p.end[1] - p.start[1]
                half_turn = 0.5 * math.atan2(dy, dx)
                turn = Quaternion(x=0.0, y=0.0, z=math.sin(half_turn), w=math.cos(half_turn))
                cubes.append(CubePrimitive(pose=_pose(x, y, s, turn), color=_colour(p.colour), size=Vector3(
                    x=math.hypot(dx, dy) * s, y=2 * p.radius * s, z=2 * DEPTH * s)))
        return {"cubes": cubes, "cylinders": cylinders}

    def frame(self, frame: Frame) -> None:
        self.channels["/scene"].log(self._scene(frame), log_time=_ns(frame.time))

    def _scene(self, frame: Frame) -> SceneUpdate:
        s = self.scale
        stamp = Timestamp(sec=int(frame.time), nsec=int(round((frame.time % 1.0) * 1e9)) % 1_000_000_000)
        shell = LinePrimitive(type=LinePrimitiveLineType.LineStrip, thickness=2 * self.scene.capsule_radius * s,
                              points=[_point(x, y, s) for x, y in frame.vertices], color=_SHELL)
        spheres, arrows = [], []
        for k in range(len(self.roles)):
            if not frame.active[k]:
                continue
            colour = _SLIP if frame.slipping[k] else _STICK
            x, y = frame.position[k]
            spheres.append(SpherePrimitive(pose=_pose(x, y, s), size=Vector3(x=0.02 * s, y=0.02 * s, z=0.02 * s),
                                           color=colour))
            fn, ft = frame.normal_force[k], frame.tangential_force[k]
            magnitude = math.hypot(fn, ft)
            if magnitude > 0:
                fx, fy = fn * frame.normal[k] + ft * frame.tangent[k]
                arrows.append(ArrowPrimitive(pose=_arrow_pose(x, y, fx, fy, s), shaft_length=ARROW_SCALE * magnitude * s,
                                             shaft_diameter=0.006 * s, head_length=0.015 * s, head_diameter=0.015 * s,
                                             color=colour))
        entities = [
            SceneEntity(timestamp=stamp, frame_id=FRAME_ID, id="shell", lines=[shell]),
            SceneEntity(timestamp=stamp, frame_id=FRAME_ID, id="indenter",
                        **self._primitives(self.scene.moving, frame.indenter_travel)),
            SceneEntity(timestamp=stamp, frame_id=FRAME_ID, id="pins", **self._fixed),
            SceneEntity(timestamp=stamp, frame_id=FRAME_ID, id="contacts", spheres=spheres, arrows=arrows),
        ]
        return SceneUpdate(entities=entities)

    # ------------------------------------------------------------------ after the run

    def finish(self, result) -> None:
        """Log the recorded curve, per-contact records, events and metadata."""
        curve = result.curve
        m = result.params.material
        for i in range(len(curve.eps)):
            t = _ns(curve.time[i])
            self.channels["/indenter"].log(_present({
                "time": _num(curve.time[i]), "eps": _num(curve.eps[i]), "displacement_mm": _num(curve.eps[i] * m.radius * 1e3),
                "force": _num(curve.force[i]), "force_N": _num(curve.force[i] * m.force_unit),
                "force_min": _num(curve.force_min[i]), "force_max": _num(curve.force_max[i])}), log_time=t)
            contacts = {"eps": float(curve.eps[i])}
            for k, role in enumerate(curve.roles):
                contacts[role.key] = {
                    "active": bool(curve.active[i, k]), "slipping": bool(curve.slipping[i, k]),
                    "normal": _num(curve.normal_force[i, k]), "tangential": _num(curve.tangential_force[i, k]),
                    "ratio": _num(curve.ratio[i, k]), "velocity": _num(curve.tangential_velocity[i, k]),
                    "x": _num(curve.position[i, k, 0]), "y": _num(curve.position[i, k, 1]),
                    "arclength": _num(curve.arclength[i, k]),
                }
            self.channels["/contacts"].log(_present(contacts), log_time=t)
        for event in result.events:
            i = int(np.searchsorted(curve.eps, event.eps))
            self.channels["/events"].log({"kind": "slip", **event.to_dict()},
                                         log_time=_ns(curve.time[min(i, len(curve.time) - 1)]))
        for where, kind, message in _path_events(result):   # where the theory says the run should drop or lean
            i = int(np.searchsorted(curve.eps, where))
            if i < len(curve.eps):
                self.channels["/events"].log({"kind": f"path_{kind}", "eps": float(where), "message": message},
                                             log_time=_ns(curve.time[i]))
        end = _ns(curve.time[-1]) if len(curve.time) else 0
        self.channels["/events"].log(_present({"kind": "end", "eps": _num(curve.eps[-1]) if len(curve.eps) else None,
                                               "mode": result.mode.value if result.mode else None,
                                               "status": result.status.value, "message": result.message}),
                                     log_time=end)
        record = result.to_dict()
        self.writer.write_metadata("mjsnap", {
            "params": json.dumps(result.params.to_dict()),
            "versions": json.dumps(record["versions"]),
            "summary": json.dumps(record),
            "mjcf": result.model_text,
        })
        self.written = [self.target]
