"""A run in MuJoCo's own viewer (issue 26): the recorded vertices turned back into MuJoCo's qpos, checked by
forward kinematics against the vertices themselves and against the qpos the simulation had; and ``mjsnap view``
without a screen says so in one line."""

import json

import mujoco
import numpy as np
import pytest

from mjsnap.cli import main
from mjsnap.engines.mujoco.build import build_mjcf
from mjsnap.engines.mujoco.layout import ModelLayout
from mjsnap.engines.mujoco.loop import _ChainIndex, _vertices
from mjsnap.engines.mujoco.replay import ChainPose
from mjsnap.params import RunParams
from mjsnap.scenario import Opening


@pytest.mark.parametrize("phi, psi", [(0.75, 0.15), (0.6, 0.35)])
def test_the_vertices_give_back_the_qpos_they_came_from(phi, psi):
    """Bend the shell by pushing it (MuJoCo's own dynamics), read its vertices as the recorder does, rebuild the
    qpos from them: it is the simulation's qpos, and its forward kinematics the same vertices."""
    params = RunParams.of(Opening.from_over_pi(phi, psi))
    model = mujoco.MjModel.from_xml_string(build_mjcf(params))
    data = mujoco.MjData(model)
    layout = ModelLayout.of(params)
    half = layout.segments // 2
    chain = [[model.body(layout.link_name(side, k)).id for k in range(half)] for side in ("l", "r")]
    index = _ChainIndex(chain, float(layout.chords[-1]))
    for _ in range(4000):                       # the indenter down by 0.12 R: slips, a bent and shifted shell
        data.mocap_pos[0][1] -= 3e-5
        mujoco.mj_step(model, data)
    mujoco.mj_kinematics(model, data)         # the bodies where qpos puts them (a step leaves them one step behind)
    vertices = _vertices(data, index)
    rebuilt = ChainPose(model, layout).qpos(vertices)
    assert np.allclose(rebuilt, data.qpos, atol=1e-9)
    shown = mujoco.MjData(model)
    shown.qpos[:] = rebuilt
    mujoco.mj_kinematics(model, shown)
    assert np.allclose(_vertices(shown, index), vertices, atol=1e-9)


def test_view_without_a_screen_says_so(tmp_path, monkeypatch, capsys):
    assert main(["run", "--phi", "0.75", "--psi", "0.15", "--eps-max", "0.02", "--out", str(tmp_path), "--no-mcap",
                 "--quiet"]) == 0
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    assert main(["view", str(tmp_path)]) == 1
    error = capsys.readouterr().err
    assert error.count("\n") == 1 and "no screen" in error and "run.mcap" in error


def test_view_replays_the_run_into_the_viewer(tmp_path, monkeypatch):
    """With a stand-in for mujoco.viewer's window: every frame is shown, and the last one is the run's last
    recorded shape."""
    import mujoco.viewer

    class Window:
        def __init__(self, model, data):
            self.model, self.data, self.synced = model, data, 0

        def sync(self):
            self.synced += 1

        def is_running(self):
            return False

        def close(self):
            pass

    opened = []
    monkeypatch.setattr(mujoco.viewer, "launch_passive", lambda m, d: opened.append(Window(m, d)) or opened[-1])
    monkeypatch.setenv("DISPLAY", ":99")
    assert main(["run", "--phi", "0.75", "--psi", "0.15", "--eps-max", "0.02", "--out", str(tmp_path), "--no-mcap",
                 "--quiet"]) == 0
    assert main(["view", str(tmp_path), "--rate", "1e6"]) == 0
    window = opened[0]
    assert window.synced > 5
    record = json.loads((tmp_path / "summary.json").read_text())
    layout = ModelLayout.of(RunParams.from_dict(record["params"]))
    half = layout.segments // 2
    chain = [[window.model.body(layout.link_name(side, k)).id for k in range(half)] for side in ("l", "r")]
    shown = _vertices(window.data, _ChainIndex(chain, float(layout.chords[-1])))
    assert shown[:, 1].min() < 0.05      # the shell has been pushed into the hole, as the run did
