"""Does batching the steps pay?  Steps per second of one run's physics, four ways.

- ``python loop``: one ``mj_step`` per Python iteration (what ``simulate`` does);
- ``rollout x10``: ``mujoco.rollout`` in chunks of CONTROL_INTERVAL steps, the loop's control
  logic (friction switching, slip detection) running between chunks; with the warm start carried
  over, this trajectory is the Python loop's bit for bit (checked when this was measured);
- ``rollout whole``: one rollout call for the whole run: the ceiling of C stepping, but it
  cannot switch friction or detect slip, so it is not a simulator;
- ``rollout 2 models``: two models (different Φ) in one call on two threads, aggregate steps/s.

Measured (2-core machine, 2026-12-14): loop 13.6k, x10 chunks 13.3k, whole 13.8k, two models on
two threads 22.2k steps/s (x1.63). The step itself dominates (~73 µs for N = 60 with Newton and
noslip), so batching steps saves nothing, and a process pool gets closer to x2 than two rollout
threads. The sweep therefore runs one model per process.

The indenter follows the simulator's loading ramp; the model is the canonical (0.75, 0.15).
Medians over ``--repeats``, the variants interleaved so that machine noise hits all alike.

    python benchmarks/bench_batch.py --repeats 5
"""

from __future__ import annotations

import argparse
import statistics
import time

import mujoco
import numpy as np
from mujoco import rollout

from mjsnap.engines.mujoco.build import build_mjcf
from mjsnap.engines.mujoco.loop import CONTROL_INTERVAL
from mjsnap.params import RunParams
from mjsnap.scenario import Opening

FULL = mujoco.mjtState.mjSTATE_FULLPHYSICS
MOCAP = mujoco.mjtState.mjSTATE_MOCAP_POS


def _model(phi: float) -> tuple[mujoco.MjModel, RunParams]:
    params = RunParams.of(Opening.from_over_pi(phi, 0.15))
    return mujoco.MjModel.from_xml_string(build_mjcf(params)), params


def _mocap_path(model: mujoco.MjModel, params: RunParams, steps: int) -> np.ndarray:
    data = mujoco.MjData(model)
    clock = np.cumsum(np.full(steps, model.opt.timestep))
    path = np.tile(data.mocap_pos[0], (steps, 1))
    path[:, 1] -= [params.loading.travel(t) for t in clock]
    return path


def python_loop(model, path) -> float:
    data = mujoco.MjData(model)
    started = time.perf_counter()
    for row in path:
        data.mocap_pos[0] = row
        mujoco.mj_step(model, data)
    return len(path) / (time.perf_counter() - started)


def rollout_chunks(model, path, chunk: int) -> float:
    data = mujoco.MjData(model)
    state = np.empty((1, mujoco.mj_stateSize(model, FULL)))
    runner = rollout.Rollout(nthread=0)
    started = time.perf_counter()
    for k in range(0, len(path), chunk):
        mujoco.mj_getState(model, data, state[0], FULL)
        runner.rollout(model, data, state, path[None, k:k + chunk], control_spec=MOCAP,
                       initial_warmstart=data.qacc_warmstart[None].copy())
    return len(path) / (time.perf_counter() - started)


def rollout_pair(models, paths) -> float:
    datas = [mujoco.MjData(m) for m in models]
    state = np.empty((len(models), mujoco.mj_stateSize(models[0], FULL)))
    for k, (m, d) in enumerate(zip(models, datas)):
        mujoco.mj_getState(m, d, state[k], FULL)
    with rollout.Rollout(nthread=len(models)) as runner:
        started = time.perf_counter()
        runner.rollout(models, datas, state, np.stack(paths), control_spec=MOCAP)
        elapsed = time.perf_counter() - started
    return sum(len(p) for p in paths) / elapsed


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--steps", type=int, default=8750, help="steps per run (8750 = the default run to eps 0.3)")
    args = parser.parse_args()
    model, params = _model(0.75)
    other, other_params = _model(0.7)
    path, other_path = _mocap_path(model, params, args.steps), _mocap_path(other, other_params, args.steps)
    variants = {
        "python loop": lambda: python_loop(model, path),
        f"rollout x{CONTROL_INTERVAL}": lambda: rollout_chunks(model, path, CONTROL_INTERVAL),
        "rollout whole": lambda: rollout_chunks(model, path, len(path)),
        "rollout 2 models, 2 threads": lambda: rollout_pair([model, other], [path, other_path]),
    }
    samples: dict[str, list[float]] = {name: [] for name in variants}
    for _ in range(args.repeats):
        for name, variant in variants.items():
            samples[name].append(variant())
    base = statistics.median(samples["python loop"])
    print(f"{args.steps} steps, N = {params.numerics.segments}, median of {args.repeats} (min-max), steps/s:")
    for name, values in samples.items():
        median = statistics.median(values)
        print(f"  {name:<28} {median:8.0f}  ({min(values):.0f}-{max(values):.0f})  x{median / base:.2f}")


if __name__ == "__main__":
    main()
