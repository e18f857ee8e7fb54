"""The ``view`` command: a run folder's run replayed in MuJoCo's own viewer (issue 26)."""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path
from typing import TextIO

from ..errors import InputError, OutputError
from . import args as a


def cmd_view(args: argparse.Namespace, out: TextIO) -> int:
    from ..engines.mujoco.replay import ViewerSink, display_available
    from ..params import RunParams
    from ..pipeline import run

    summary = Path(args.folder) / "summary.json"
    try:
        record = json.loads(summary.read_text(encoding="utf-8"))
        params = RunParams.from_dict(record["params"])
    except (OSError, ValueError, KeyError, TypeError):
        raise InputError("folder", args.folder, "a run folder written by 'mjsnap run' (its summary.json)") from None
    if not (math.isfinite(args.rate) and args.rate > 0):
        raise InputError("rate", args.rate, "rate > 0 (time units a second)")
    if not display_available():
        raise OutputError("no screen to open MuJoCo's viewer on (DISPLAY is not set): replay the run in Foxglove "
                          f"from {Path(args.folder) / 'run.mcap'}, or as a GIF with 'mjsnap run ... --movie'")
    # the run is simulated again (runs are deterministic: the same parameters give the same bytes) and each
    # frame is shown as it comes
    run(params, sinks=[ViewerSink(frame_interval=args.frame_interval, rate=args.rate)])
    return 0


def add_commands(commands) -> None:
    view = commands.add_parser(
        "view", help="replay a run in MuJoCo's viewer",
        description=("Simulate a run folder's run again (the same parameters give the same run) and show it in "
                     "MuJoCo's viewer (mujoco.viewer), frame by frame; the window stays until closed. Needs a "
                     "screen; without one, replay run.mcap in Foxglove or make a GIF with 'mjsnap run --movie'."))
    view.add_argument("folder", metavar="DIR", help="a run folder written by 'mjsnap run' (its summary.json)")
    view.add_argument("--rate", type=a.number, default=10.0, metavar="R",
                      help="simulated time units shown per second (default 10)")
    view.add_argument("--frame-interval", type=a.number, default=0.1, metavar="T",
                      help="simulated time between frames shown (default 0.1)")
    a.add_output(view, json_help="(prints nothing: the viewer is the output)")
    view.set_defaults(handler=cmd_view)
