"""`mjsnap run`, `model` and `inspect` as a user meets them, with every file read back by another library."""

import csv
import json
import math
import subprocess
import sys
from pathlib import Path

import mujoco
import numpy as np
import pytest
from mcap.reader import make_reader
from PIL import Image

from mjsnap.engines.mujoco.build import build_mjcf
from mjsnap.io.mcap_writer import McapSink
from mjsnap.io.runfolder import RunFolder
from mjsnap.params import RunParams
from mjsnap.pipeline import run as simulate
from mjsnap.scenario import Opening

ROOT = Path(__file__).resolve().parents[1]


def cli(*args, timeout=300):
    return subprocess.run([sys.executable, "-m", "mjsnap.cli", *args], capture_output=True, text=True, timeout=timeout)


@pytest.fixture(scope="module")
def run_folder(tmp_path_factory):
    folder = tmp_path_factory.mktemp("run")
    result = cli("run", "--phi", "0.6", "--psi", "0.15", "--out", str(folder))   # no bar: stderr is not a terminal
    assert result.returncode == 0, result.stderr
    assert result.stderr == ""
    return folder, result.stdout


def test_run_writes_the_contracted_files(run_folder):
    folder, stdout = run_folder
    summary = json.loads((folder / "summary.json").read_text())
    for key in ("mode", "status", "slip_events", "eps_first_slip", "peak_force", "params"):
        assert key in summary
    assert summary["mode"] == "unfolding" and summary["status"] == "completed"  # the linear theory's η_i = −0.24
    assert all(set(e) == {"eps", "contact", "direction", "censored"} for e in summary["slip_events"])
    assert {e["contact"] for e in summary["slip_events"]} <= {"tip-left", "tip-right", "edge-left", "edge-right"}
    assert "mode: unfolding" in stdout
    with (folder / "curve.csv").open() as handle:
        rows = list(csv.DictReader(handle))
    eps = np.array([float(r["eps"]) for r in rows])
    force = np.array([float(r["force"]) for r in rows])
    force_n = np.array([float(r["force_N"]) for r in rows])
    assert eps[-1] == pytest.approx(0.3) and np.all(np.diff(eps) > 0)
    assert max(force) == pytest.approx(summary["peak_force"], rel=1e-12)
    # SI: F [N] = F R²/B × B/R², with B = E t³ b / 12 of the paper's PETG strip
    b_over_r2 = 2.2e9 * 0.5e-3**3 * 9e-3 / 12 / 19e-3**2
    assert np.allclose(force_n, force * b_over_r2, rtol=1e-12)
    assert "ratio_tip_left" in rows[0] and "ratio_edge_right" in rows[0]
    for name in ("force.png", "shapes.png"):
        with Image.open(folder / name) as image:
            assert image.format == "PNG" and image.size[0] > 400


def test_summary_json_is_reproducible_apart_from_timing(tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    for folder in (a, b):
        assert cli("run", "--phi", "0.9", "--psi", "0.35", "--eps-max", "0.1", "--out", str(folder), "--quiet",
                   "--no-mcap").returncode == 0
    assert (a / "curve.csv").read_bytes() == (b / "curve.csv").read_bytes()
    sa, sb = (json.loads((f / "summary.json").read_text()) for f in (a, b))
    sa.pop("timing"), sb.pop("timing")
    assert sa == sb
    assert not (a / "run.mcap").exists()


def test_run_in_si_units_is_the_same_run_as_over_pi(tmp_path):
    """L = Φ R and W = R sin Ψ give the same model as Φ/π, Ψ/π."""
    R = 19.0
    length, mouth = 0.75 * math.pi * R, R * math.sin(0.15 * math.pi)
    target_si, target_pi = tmp_path / "si.xml", tmp_path / "pi.xml"
    assert cli("model", "--length-mm", repr(length), "--mouth-mm", repr(mouth), "-o", str(target_si)).returncode == 0
    assert cli("model", "--phi", "0.75", "--psi", "0.15", "-o", str(target_pi)).returncode == 0
    model_si = mujoco.MjModel.from_xml_path(str(target_si))
    model_pi = mujoco.MjModel.from_xml_path(str(target_pi))
    assert np.allclose(model_si.body_pos, model_pi.body_pos, atol=1e-9)
    assert np.allclose(model_si.geom_pos, model_pi.geom_pos, atol=1e-9)


@pytest.mark.parametrize("path", sorted((ROOT / "models").glob("*.xml")), ids=lambda p: p.name)
def test_shipped_models_match_the_generator(path):
    phi, psi = (float(part[3:]) for part in path.stem.split("_"))
    assert path.read_text() == build_mjcf(RunParams.of(Opening.from_over_pi(phi, psi)))
    mujoco.MjModel.from_xml_path(str(path))  # and MuJoCo compiles it


def test_the_three_canonical_models_are_shipped():
    assert sorted(p.name for p in (ROOT / "models").glob("*.xml")) == [
        "phi0.6_psi0.15.xml", "phi0.75_psi0.15.xml", "phi0.9_psi0.35.xml"]


# ----------------------------------------------------------------------------- MCAP

def test_mcap_passes_an_independent_structural_check(run_folder):
    folder, _ = run_folder
    with (folder / "run.mcap").open("rb") as stream:
        reader = make_reader(stream, validate_crcs=True)
        summary = reader.get_summary()
        counts = {}
        for _, channel, _ in reader.iter_messages():
            counts[channel.id] = counts.get(channel.id, 0) + 1
    assert summary.chunk_indexes, "chunked, with chunk indexes"
    assert dict(summary.statistics.channel_message_counts) == counts
    assert summary.statistics.message_count == sum(counts.values())
    schemas = {ch.topic: summary.schemas[ch.schema_id].name for ch in summary.channels.values()}
    assert schemas["/scene"] == "foxglove.SceneUpdate"
    assert all(schemas[t] for t in ("/indenter", "/contacts", "/events"))


def test_mcap_curve_round_trips_exactly(tmp_path):
    params = RunParams.of(Opening.from_over_pi(0.75, 0.15))
    target = tmp_path / "run.mcap"
    run = simulate(params, sinks=[McapSink(target)])
    from mjsnap.io.mcap_reader import read_run

    back = read_run(target)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["run.mcap"]  # no temporary file left beside it
    assert np.array_equal(back.curve["eps"], run.curve.eps)
    assert np.array_equal(back.curve["force"], run.curve.force)
    assert back.mode == run.mode.value and back.params == json.loads(json.dumps(params.to_dict()))
    assert mujoco.MjModel.from_xml_string(back.mjcf).nbody == mujoco.MjModel.from_xml_string(run.model_text).nbody


def test_inspect_reads_the_run_and_exports_the_curve(run_folder, tmp_path):
    folder, _ = run_folder
    result = cli("inspect", str(folder / "run.mcap"), "--json", "--csv", str(tmp_path / "c.csv"))
    assert result.returncode == 0, result.stderr
    info = json.loads(result.stdout)
    assert info["mode"] == "unfolding" and info["topics"]["/indenter"]["messages"] > 100
    exported = np.genfromtxt(tmp_path / "c.csv", delimiter=",", names=True)
    original = np.genfromtxt(folder / "curve.csv", delimiter=",", names=True)
    assert np.array_equal(exported["force"], original["force"])


@pytest.mark.parametrize("content", [b"not an mcap file at all", None])
def test_inspect_refuses_a_file_that_is_not_a_complete_mcap(run_folder, tmp_path, content):
    folder, _ = run_folder
    bad = tmp_path / "bad.mcap"
    bad.write_bytes(content if content is not None else (folder / "run.mcap").read_bytes()[:5000])
    result = cli("inspect", str(bad))
    assert result.returncode == 2
    assert result.stderr.count("\n") == 1 and "mcap" in result.stderr and "Traceback" not in result.stderr


def test_a_diverged_run_still_writes_a_valid_mcap_with_the_failure_as_an_event(tmp_path):
    """No armature at the largest allowed time step diverges (see test_simulate)."""
    from mjsnap.engines.mujoco.numerics import Numerics
    from mjsnap.io.mcap_reader import read_run
    diverging = Numerics(segments=60, timestep=5e-3, armature=0.0, bending_damping=0.0)   # tests/test_simulate.py
    params = RunParams.of(Opening.from_over_pi(0.75, 0.15), numerics=diverging)
    summary = simulate(params, sinks=[RunFolder(tmp_path), McapSink(tmp_path / "run.mcap")]).to_dict()
    assert summary["status"] == "diverged" and summary["mode"] is None
    back = read_run(tmp_path / "run.mcap")
    assert back.status == "diverged" and back.mode is None
    assert sorted(p.name for p in tmp_path.iterdir()) == ["curve.columns.json", "curve.csv", "force.png", "run.mcap",
                                                          "shapes.png", "summary.json"]
