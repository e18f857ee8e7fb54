"""Full insertion into the hole's cavity, snapping in, and extraction (issue 16, part 3).

References: the run without the cavity (before the shell touches it, the cavity must change nothing);
the cavity's geometry (a shell that snaps in must end inside it, at rest); the energy (the indenter's
work is at least what the shell holds at the end: the rest was dissipated, and friction's share goes
with μ); the bending energy computed from the final shape by hand against MuJoCo's spring energy; and
Hooke's law for the hook's force reading.
"""

import math
import re

import mujoco
import numpy as np
import pytest

from mjsnap.engines.mujoco.insertion import hook_force
from mjsnap.engines.mujoco.layout import ModelLayout
from mjsnap.params import RunParams
from mjsnap.pipeline import run, scene
from mjsnap.scenario import DisplacementRamp, Friction, HoleCavity, Opening, Scenario

FOLDING = Opening.from_over_pi(0.6, 0.35)   # folds in (linear theory at μ = 0.2); Φ < π − Ψ: it fits the cavity


def _until(until: str, opening: Opening = FOLDING, **scenario) -> RunParams:
    deepest = Scenario(opening, until=until, **scenario).plate_eps
    return RunParams.of(opening, until=until, loading=DisplacementRamp(eps_max=deepest), **scenario)


@pytest.mark.parametrize("phi, psi", [(0.75, 0.15), (0.6, 0.35)])
def test_the_cavity_changes_nothing_before_the_shell_touches_it(phi, psi):
    opening = Opening.from_over_pi(phi, psi)
    plain, cavity = run(RunParams.of(opening)), run(RunParams.of(opening, cavity_radius=1.0))
    walls = [k for k, role in enumerate(cavity.curve.roles) if role.kind == "wall"]
    assert not cavity.curve.active[:, walls].any()        # it never touched the wall up to ε = 0.3 ...
    assert np.array_equal(plain.curve.force, cavity.curve.force)          # ... and nothing changed, bit for bit
    assert np.array_equal(plain.curve.vertices, cavity.curve.vertices)
    assert plain.events == cavity.events


def test_the_wall_is_a_circle_through_the_corners_within_its_sag():
    params = RunParams.of(FOLDING, cavity_radius=1.0)
    layout = ModelLayout.of(params)
    cavity = next(o for o in params.scenario.obstacles if isinstance(o, HoleCavity))
    (cx, cy), radius = cavity.circle(layout)
    assert radius == pytest.approx(1.0 + params.scenario.corner_radius)
    for x, y in cavity.centres(layout):
        assert math.hypot(x - cx, y - cy) == pytest.approx(radius, abs=1e-12)
    rods = [p for p in layout.primitives if p.role.kind == "wall"]
    for rod in rods:
        for x, y in (rod.start, rod.end):
            assert math.hypot(x - cx, y - cy) == pytest.approx(radius, abs=1e-12)
        middle = math.hypot(rod.centre[0] - cx, rod.centre[1] - cy)
        assert 0 < radius - middle <= HoleCavity.MAX_SAG


@pytest.fixture(scope="module")
def snapped():
    return run(_until("snap"))


def test_a_folding_shell_snaps_in_and_comes_to_rest_inside_the_cavity(snapped):
    record = snapped.to_dict()
    assert snapped.status.value == "snapped_in" and record["mode"] == "folding"
    inserted = record["insertion"]
    assert inserted["snapped_in"] and inserted["at_rest"]
    assert 0 < inserted["peak_eps"] < inserted["snap_eps"] <= snapped.params.loading.eps_max
    assert inserted["peak_force"] == pytest.approx(float(np.max(snapped.curve.force)))
    assert RunParams.from_dict(record["params"]) == snapped.params        # the record says how to run it again
    final = snapped.insertion.final_vertices
    layout = ModelLayout.of(snapped.params)
    cavity = next(o for o in snapped.params.scenario.obstacles if isinstance(o, HoleCavity))
    (cx, cy), radius = cavity.circle(layout)
    mouth = cavity.centres(layout)[0][1]
    assert np.all(final[[0, -1], 1] < mouth)                                 # both tips below the mouth
    assert np.all(np.hypot(final[:, 0] - cx, final[:, 1] - cy) < radius)     # and all of it in the cavity


def _bending_energy(vertices: np.ndarray, layout: ModelLayout) -> float:
    """Σ ½ k (Δθ − Δθ₀)² over the hinges, from the polygon's turning angles (the reset pose is the natural arc)."""
    segments = np.diff(vertices, axis=0)
    heading = np.unwrap(np.arctan2(segments[:, 1], segments[:, 0]))
    turning = np.diff(heading)                              # left tip to right tip: N − 1 hinges
    angles = np.asarray(layout.link_angles)
    arcs = np.concatenate([angles[::-1], angles])           # the links from the left tip to the right tip
    natural = 0.5 * (arcs[1:] + arcs[:-1])                  # the unloaded arc turns by the mean of two links
    half = layout.segments // 2
    stiffness = [layout.hinge_stiffness(k) for k in range(half - 1, 0, -1)] + [layout.hinge_stiffness(0)] + \
                [layout.hinge_stiffness(k) for k in range(1, half)]
    # down from the left tip, along the bottom and up to the right tip: it turns anticlockwise
    return float(np.sum(0.5 * np.asarray(stiffness) * (turning - natural) ** 2))


def test_the_work_of_insertion_pays_for_the_final_energy_the_rest_dissipated(snapped):
    """Work = energy held + friction + the contacts' softness + damping, step by step: what is left is the
    integrator's error, within the 1 % target (0.02 % here: benchmarks/insertion.py prints every variant)."""
    energy = snapped.to_dict()["insertion"]["energy"]
    held = energy["elastic"] + energy["kinetic"]
    assert energy["work"] > 0 and energy["work"] >= held                      # the second law
    for name in ("friction_dissipated", "contact_dissipated", "damping_dissipated"):
        assert energy[name] > 0                                              # each one takes energy out
    assert abs(energy["unaccounted"]) <= 0.01 * energy["work"]
    # MuJoCo's spring energy is the bending energy of the final shape, computed here from its turning angles
    layout = ModelLayout.of(snapped.params)
    assert energy["elastic"] == pytest.approx(_bending_energy(snapped.insertion.final_vertices, layout), rel=1e-6)


def test_friction_is_what_makes_the_insertion_cost_more():
    """Without friction nothing is lost to it, the whole push costs less work, and the snap comes earlier."""
    frictionless = run(_until("snap", friction=Friction(0.0, 0.0)))
    with_friction = run(_until("snap"))
    plain, rough = (r.to_dict()["insertion"] for r in (frictionless, with_friction))
    assert plain["snapped_in"] and rough["snapped_in"]
    assert plain["energy"]["friction_dissipated"] < 1e-3 * rough["energy"]["friction_dissipated"]
    assert plain["work"] < rough["work"] and plain["snap_eps"] < rough["snap_eps"]
    assert plain["work"] >= plain["energy"]["elastic"] + plain["energy"]["kinetic"]


def test_the_hook_force_is_hookes_law_on_a_spring():
    """A body on a spring of stiffness k along y, hooked and held d higher: the hook pulls up with k d."""
    xml = """<mujoco><option timestep="0.002" gravity="0 0 0"/><worldbody>
      <body name="hook" mocap="true" pos="0 0 0"/>
      <body name="mass" pos="0 0 0"><joint name="y" type="slide" axis="0 1 0" stiffness="2" damping="1"/>
        <geom type="sphere" size="0.05" mass="1" contype="0" conaffinity="0"/></body>
      </worldbody><equality><connect name="hook" body1="mass" body2="hook" anchor="0 0 0" solref="0.004 1"/></equality>
      </mujoco>"""
    model = mujoco.MjModel.from_xml_string(xml)
    data = mujoco.MjData(model)
    data.mocap_pos[0] = (0.0, 0.1, 0.0)
    for _ in range(5000):
        mujoco.mj_step(model, data)
    assert data.qpos[0] == pytest.approx(0.1, abs=1e-4)
    assert hook_force(model, data, 0) == pytest.approx(2.0 * data.qpos[0], rel=1e-3)


def test_the_snapped_shell_is_pulled_out_by_its_middle(tmp_path):
    """``mjsnap snapfit`` at one point (in a worker process) against the same run through the Python API."""
    import csv
    import json

    import mjsnap
    from mjsnap.cli import main

    assert main(["snapfit", "--phi", "0.6", "--psi", "0.35", "--mu-e", "0.2", "--jobs", "1", "--out",
                 str(tmp_path / "out"), "--quiet"]) == 0
    row = json.loads((tmp_path / "out" / "snapfit.json").read_text())["points"][0]
    result = mjsnap.run(phi=0.6, psi=0.35, until="extract", out=tmp_path / "run")
    record = result.to_dict()
    pulled = record["insertion"]["extraction"]
    assert record["status"] == "snapped_in" and pulled["extracted"]
    assert pulled["peak_force"] > 0 and pulled["ratio"] == pytest.approx(
        pulled["smoothed_peak_force"] / record["insertion"]["smoothed_peak_force"])
    assert row["extraction_peak_force"] == pulled["peak_force"] and row["snap_eps"] == record["insertion"]["snap_eps"]
    # the pull-out's quasi-static path (benchmarks/extraction.py: the paper's strip 1.9-2.0 % above it here, the
    # thin strip 0.4-1.1 %): the target is 5 %
    # the pull-out's own energy account: the hook's work, step by step from its connect's force, against the
    # load cell's records of that force integrated over the travel (a different sampling of the same force)
    account = pulled["energy"]
    assert account["hook_work"] == pytest.approx(pulled["work"], rel=0.01) and account["indenter_work"] == 0
    assert abs(account["unaccounted"]) <= 0.01 * account["work"]
    assert account["contact_dissipated"] < 0.01 * account["friction_dissipated"]   # it slides out: no impacts
    path = record["theory"]["extraction"]
    assert path["status"] == "released"
    assert pulled["smoothed_peak_force"] == pytest.approx(path["smoothed_peak_force"], rel=0.05)
    assert row["theory_extraction_ratio"] == pytest.approx(path["peak_force"] / record["theory"]["insertion"]["peak_force"])
    with open(tmp_path / "out" / "snapfit.csv", newline="") as handle:
        assert float(next(csv.DictReader(handle))["extraction_ratio"]) == pytest.approx(pulled["ratio"])
    for name in ("insertion.png", "extraction.csv", "extraction.columns.json"):
        assert (tmp_path / "run" / name).stat().st_size > 0
    # each contact's normal force during the pull-out, read back by the csv module: while the hook pulls hardest the
    # corners hold the shell back from below, and once it is out nothing touches it
    with open(tmp_path / "run" / "extraction.csv", newline="") as handle:
        rows = list(csv.DictReader(handle))
    hardest = min(rows, key=lambda r: abs(float(r["hook_travel"]) - pulled["smoothed_peak_travel"]))
    assert float(hardest["normal_edge_left"]) > 0 and float(hardest["normal_edge_right"]) > 0
    assert all(float(rows[-1][f"normal_{side}"]) == 0 for side in ("edge_left", "edge_right", "wall_left", "wall_right"))
    described = json.loads((tmp_path / "run" / "extraction.columns.json").read_text())["columns"]
    assert {c["name"]: c["unit"] for c in described}["normal_wall_left"] == "B/R²"
    assert (tmp_path / "out" / "extraction_ratio.png").stat().st_size > 10_000
    assert (tmp_path / "out" / "insertion_psi0.35_mue0.2.png").stat().st_size > 10_000
    report = (tmp_path / "out" / "report.md").read_text()
    assert "(insertion_psi0.35_mue0.2.png)" in report and f"{row['theory_extraction_ratio']:.3g}" in report


def test_scene_draws_the_cavity_as_a_plate_with_a_round_hole():
    params = _until("snap")
    placed = scene(params)
    assert len(placed.scenery) == 2
    rods = [p for p in placed.primitives if p.role.kind == "wall"]
    assert len(rods) > 100 and all(p.radius == params.scenario.corner_radius for p in rods)


def test_a_cavity_run_logs_a_valid_mcap_with_its_wall(tmp_path):
    """The wall's rods go into the scene; the file passes the mcap library's CRC checks and reads back."""
    from mcap.reader import make_reader

    from mjsnap.io.mcap_reader import read_run
    from mjsnap.io.mcap_writer import McapSink

    params = RunParams.of(FOLDING, cavity_radius=1.0, loading=DisplacementRamp(eps_max=0.03))
    target = tmp_path / "run.mcap"
    run(params, sinks=[McapSink(target)])
    with target.open("rb") as stream:
        reader = make_reader(stream, validate_crcs=True)
        scenes = sum(1 for _, channel, _ in reader.iter_messages(topics=["/scene"]))
    assert scenes > 0
    back = read_run(target)
    assert back.params["obstacles"][1]["kind"] == "hole-cavity" and back.params["obstacles"][1]["cavity_radius"] == 1.0
    assert RunParams.from_dict(back.params) == params


def test_a_sweep_until_the_snap_exports_each_points_insertion(tmp_path):
    """One option set for points of different plate depths; export gives each point's insertion and depth."""
    import csv

    from mjsnap.cli import main

    db = tmp_path / "snap.db"
    assert main(["sweep", "--phi", "0.6", "--psi", "0.35", "--until", "snap", "--db", str(db), "--jobs", "1",
                 "--quiet"]) == 0
    assert main(["export", str(db), "--csv", str(tmp_path / "snap.csv"), "--quiet"]) == 0
    with open(tmp_path / "snap.csv", newline="") as handle:
        row = next(csv.DictReader(handle))
    plate = Scenario(FOLDING, until="snap").plate_eps
    assert row["status"] == "snapped_in" and float(row["eps_max"]) == pytest.approx(plate)
    assert 0 < float(row["insertion_peak_eps"]) < float(row["snap_eps"]) <= plate
    assert float(row["insertion_work"]) > 0 and row["extracted"] == ""      # until snap: no extraction


def test_a_shell_that_cannot_lie_below_the_corners_is_lodged_and_says_where_its_tips_are():
    """(0.35, 0.7): longer than the wall below the mouth (Φ + Ψ > π) and, curled into a ring of its own length
    (radius Φ/π = 0.7 R), about as deep as the cavity is below the corners: it comes to rest in the mouth."""
    lodged = run(_until("extract", Opening.from_over_pi(0.7, 0.35)))
    assert lodged.status.value == "lodged" and lodged.success
    assert "not pulled out: it never snapped in" in lodged.message
    final = lodged.insertion.final_vertices
    layout = ModelLayout.of(lodged.params)
    cavity = next(o for o in lodged.params.scenario.obstacles if isinstance(o, HoleCavity))
    corner = cavity.centres(layout)[0][1]
    depths = re.search(r"its tips ([-+\d.e]+) R and ([-+\d.e]+) R below the corners", lodged.message).groups()
    assert [float(d) for d in depths] == pytest.approx(list(corner - final[[0, -1], 1]), abs=1e-3)
    assert "extraction" not in lodged.to_dict()["insertion"]


def test_the_insertions_smoothed_peak_and_release_follow_the_quasistatic_path(snapped):
    """The quasi-static path to the plate is the insertion's reference (issue 24, part 2): F averaged over 0.02 in
    ε peaks within 5 % of the path's peak (the largest single record rides on the ringing of the sliding shell),
    and the indenter lets the shell go within 0.02 in ε of where the path does, by the same criterion (kinetic 0.8;
    the path then loses the indenter a little further on)."""
    record = snapped.to_dict()["insertion"]
    theory = snapped.theory.insertion
    assert theory["end"] == "indenter_lost"
    assert record["smoothed_peak_force"] == pytest.approx(theory["peak_force"], rel=0.05)
    assert record["smoothed_peak_force"] <= record["peak_force"]
    assert record["release_eps"] == pytest.approx(theory["release_eps"], abs=0.02)
    assert theory["release_eps"] < theory["end_eps"]


def test_smoothing_removes_a_ringing_faster_than_its_window_and_keeps_a_slope():
    from mjsnap.analysis.insertion import SMOOTHING_EPS, release_eps, smoothed

    eps = np.arange(0.0, 0.6, 0.002)
    trend = 0.2 - (eps - 0.1) ** 2
    window = (int(round(SMOOTHING_EPS / 0.002)) | 1) * 0.002            # 11 samples: odd, so centred
    ringing = 0.03 * np.sin(2 * np.pi * eps / (window / 2))              # exactly two periods in a window: mean 0
    inside = slice(20, -20)
    assert np.max(np.abs(smoothed(eps, trend + ringing) - trend)[inside]) < 1e-4
    assert np.max(np.abs(smoothed(eps, trend) - trend)[inside]) < 1e-4           # a parabola loses h² F''/24
    force = np.clip(trend, 0.0, None)                                            # F reaches 0 at ε = 0.547
    assert release_eps(eps, force) == pytest.approx(0.1 + np.sqrt(0.2 * 0.98), abs=0.003)
    assert release_eps(eps, trend + 1.0) is None
