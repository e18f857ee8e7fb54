"""The one path from parameters to a result: engine, analysis, and sinks for the outputs.

``run(params, sinks=...)`` is what the CLI, sweeps, ``paper`` and the public API all
call.  A sink (``Sink``) is told the scene before the run, receives frames during
it if it wants them, and the finished ``RunResult`` at the end; files are sinks,
so stepping never knows about files.
"""

from __future__ import annotations

import contextlib
from pathlib import Path
from typing import Callable, Protocol, Sequence

from .analysis.classify import classify
from .analysis.result import RunResult
from .analysis.theory import TheoryAtPoint
from .engines.recording import EngineRun, Frame
from .params import RunParams
from .scenario import Scene
from .theory.quasistatic import QuasiStaticPath
from .theory.quasistatic.system import ContactOffsets

#: The theory of a run until the snap goes to this indentation: the paper's (Fig. 2 ends at 0.3).
THEORY_EPS_MAX = 0.3


class Sink(Protocol):
    """An output of a run.  Used as a context manager around it, so a failed run leaves nothing half-written.

    ``frame_interval`` is the simulated time between the frames it wants (None: none).
    ``written`` lists the files it wrote, after ``finish``.
    """

    frame_interval: float | None
    written: list[Path]

    def __enter__(self) -> "Sink": ...
    def __exit__(self, *exc) -> bool | None: ...
    def begin(self, params: RunParams, scene: Scene) -> None: ...
    def frame(self, frame: Frame) -> None: ...
    def finish(self, result: RunResult) -> None: ...


def theory_at(params: RunParams, quasistatic: QuasiStaticPath | None = None) -> TheoryAtPoint:
    """The theory beside a run: it depends on the parameters only, never on the engine's run.  ``quasistatic``: the
    run's quasi-static path where it was already followed (the quasi-static engine's, at the records' spacing)."""
    # The symmetric theories hold up to the first slip, which is on the weaker side; past it, the quasi-static
    # path: the half shell's on a symmetric set-up, the whole shell's with per-side friction or an offset.
    # A run until the snap goes far past where the corners-only theories mean anything (the cavity): its theory
    # is the pinned one up to the first slip, to the paper's indentation.
    # The quasi-static path of a symmetric run until the snap goes as deep as the run: it is the insertion's theory.
    scenario = params.scenario
    # the run's own strip: its contacts on the surface, the pins' radius, the tip's round end (ContactOffsets)
    offsets = ContactOffsets.of(params.material, scenario.corner_radius)
    if scenario.until == "eps_max":
        # per-side friction or an offset: the whole shell's path is the reference past the first slip
        whole = None if scenario.symmetric else params.friction
        return TheoryAtPoint.of(params.opening, params.friction.weakest, params.loading.eps_max,
                                sliding=scenario.symmetric, whole=whole, offset=scenario.offset,
                                arch=scenario.setup == "arch", offsets=offsets, quasistatic=quasistatic)
    # ... and a run until extract has the pull-out's path beside its extraction
    pulled = scenario.symmetric and scenario.until == "extract"
    return TheoryAtPoint.of(params.opening, params.friction.weakest, min(params.loading.eps_max, THEORY_EPS_MAX),
                            sliding=False, insertion_eps=params.loading.eps_max if scenario.symmetric else None,
                            cavity_radius=scenario.cavity_radius if pulled else None, offsets=offsets)


def analyse(params: RunParams, engine_run: EngineRun, theory: TheoryAtPoint | None = None) -> RunResult:
    """Classify an engine's run and put the theory at its parameters beside it (computed here unless given)."""
    classification = classify(engine_run.curve, engine_run.status, engine_run.message,
                              engine_run.slip_detected_from)
    if theory is None:
        theory = theory_at(params)
    return RunResult(params, engine_run.status, engine_run.message, classification, engine_run.curve, theory,
                     engine_run.steps, engine_run.wall_time, engine_run.model_text, engine_run.insertion)


def scene(params: RunParams) -> Scene:
    """The obstacles as the MuJoCo engine places them against its shell."""
    from .engines.mujoco.layout import ModelLayout

    return ModelLayout.of(params).scene


def run(params: RunParams, *, sinks: Sequence[Sink] = (), progress: Callable[[float], None] | None = None,
        theory_beside: bool = False) -> RunResult:
    """Simulate ``params`` with MuJoCo, analyse it, and hand the result to every sink.

    ``progress`` is called with ε at each recorded sample.  ``theory_beside``: compute the theory on a spare
    core while MuJoCo steps (``Beside``), for a single run; a sweep's workers already fill every core.
    Physical failure is a result (``status``); an exception means misuse or a bug.
    """
    from .beside import Beside

    if params.engine == "quasistatic":
        return _run_quasistatic(params, sinks)
    from .engines.mujoco.loop import simulate

    intervals = [s.frame_interval for s in sinks if s.frame_interval is not None]
    wanting = [s for s in sinks if s.frame_interval is not None]

    def on_frame(frame: Frame) -> None:
        for sink in wanting:
            sink.frame(frame)

    with contextlib.ExitStack() as stack:
        theory = stack.enter_context(Beside(theory_at, params)) if theory_beside else None
        placed = scene(params) if sinks else None
        for sink in sinks:
            stack.enter_context(sink)
            sink.begin(params, placed)
        engine_run = simulate(params, progress=progress, on_frame=on_frame if wanting else None,
                              frame_interval=min(intervals) if intervals else 0.1)
        result = analyse(params, engine_run, theory.result() if theory is not None else None)
        for sink in sinks:
            sink.finish(result)
    return result


def _run_quasistatic(params: RunParams, sinks: Sequence[Sink]) -> RunResult:
    """The quasi-static engine's run: the path as a curve, analysed as a simulation is (no frames, no files)."""
    from .engines import quasistatic
    from .errors import InputError

    if sinks:
        raise InputError("engine", params.engine, "mujoco for a run that writes files (MCAP, a run folder): the "
                                                  "quasi-static engine has no frames to play back")
    engine_run, path = quasistatic.simulate(params)   # its path is the theory's too: followed once
    return analyse(params, engine_run, theory_at(params, quasistatic=path))
