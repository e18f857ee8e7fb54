"""Rough edges a new user met (issues 26 and 28), each checked by what a user would see."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import mjsnap
from mjsnap.cli import main


def test_an_axis_that_starts_below_zero_is_a_value_not_an_option(tmp_path):
    """``sweep --offset -0.1:0.1:3``, the README's own form (argparse took -0.1:… for an option)."""
    db = tmp_path / "o.db"
    assert main(["sweep", "--phi", "0.75", "--psi", "0.15", "--offset", "-0.1:0.1:3", "--eps-max", "0.01",
                 "--db", str(db), "--quiet"]) == 0
    offsets = sorted(r.params.scenario.offset for r in mjsnap.load_sweep(db).results)
    assert offsets == pytest.approx([-0.1, 0.0, 0.1])


def test_json_holds_null_where_a_theory_has_no_number(capsys):
    """A degenerate opening (Ψ = 1e-9) has no finite ratios: the JSON says null, and no numpy warning leaks."""
    assert main(["quasistatic", "--phi", "0.6", "--psi", "1e-9", "--json"]) == 0
    captured = capsys.readouterr()
    record = json.loads(captured.out)   # json's default parser accepts NaN: refuse it here
    assert "NaN" not in captured.out and record["eta_i"][0] is None
    assert "invalid value" not in captured.err


@pytest.mark.skipif(not os.path.islink("/dev/stdout"), reason="needs /dev/stdout as the usual symlink")
def test_a_csv_to_standard_output_leaves_dev_alone(tmp_path):
    """``export --csv /dev/stdout > file``: /dev/stdout is then a regular file; the CSV goes into it whole, the
    report goes to stderr, nothing is written beside it in /dev, and /dev/stdout stays a link."""
    db = tmp_path / "e.db"
    assert main(["sweep", "--phi", "0.75", "--psi", "0.15", "--eps-max", "0.01", "--db", str(db), "--quiet"]) == 0
    with open(tmp_path / "out.csv", "w") as handle:
        done = subprocess.run([sys.executable, "-m", "mjsnap", "export", str(db), "--csv", "/dev/stdout"],
                              stdout=handle, stderr=subprocess.PIPE, text=True, timeout=120)
    assert done.returncode == 0
    assert (tmp_path / "out.csv").read_text().startswith("phi,psi,")
    assert "wrote /dev/stdout" in done.stderr
    assert not Path("/dev/stdout.columns.json").exists() and os.path.islink("/dev/stdout")


def test_the_api_takes_false_for_no_mcap_and_refuses_a_folder_before_the_run(tmp_path):
    assert mjsnap.run(phi=0.75, psi=0.15, eps_max=0.01, mcap=False).status.value == "completed"
    with pytest.raises(mjsnap.InputError, match="mcap"):
        mjsnap.run(phi=0.75, psi=0.15, eps_max=0.01, mcap=tmp_path)
    with pytest.raises(mjsnap.InputError, match="out"):
        mjsnap.run(phi=0.75, psi=0.15, eps_max=0.01, out=5)
    mjsnap.run(phi=0.75, psi=0.15, eps_max=0.01, out=tmp_path / "r", mcap=True)
    assert (tmp_path / "r" / "run.mcap").stat().st_size > 0


def test_run_json_lists_the_files_it_wrote(tmp_path, capsys):
    assert main(["run", "--phi", "0.75", "--psi", "0.15", "--eps-max", "0.01", "--out", str(tmp_path / "r"),
                 "--no-mcap", "--json"]) == 0
    written = json.loads(capsys.readouterr().out)["written"]
    assert sorted(Path(p).name for p in written) == sorted(p.name for p in (tmp_path / "r").iterdir())


def test_the_api_refuses_what_the_arch_does_not_use():
    for keyword, value in (("mu_e", -5), ("corner_radius", -1), ("sides", {"bogus": 1}), ("cavity_radius", 1.0)):
        with pytest.raises(mjsnap.InputError, match=keyword):
            mjsnap.run_params(phi=0.9, scenario="arch", **{keyword: value})


def test_every_result_has_a_short_repr(tmp_path):
    """A notebook echoes a result: a line or two, never the arrays (issue 26: 66,513 and 77,589 characters)."""
    results = [mjsnap.elastica(phi=0.75, psi=0.15), mjsnap.quasistatic(phi=0.75, psi=0.15),
               mjsnap.quasistatic(phi=0.6, psi=0.15, sides={"mu_i_left": 0.1}),
               mjsnap.quasistatic(phi=0.6, psi=0.35, until="extract"), mjsnap.linear(phi=0.75, psi=0.15)]
    runs = [mjsnap.run(phi=phi, psi=0.15, eps_max=0.01) for phi in (0.6, 0.75)]
    results += [*runs, mjsnap.compare(runs)]
    for result in results:
        assert len(repr(result)) < 300, (type(result).__name__, len(repr(result)))


@pytest.mark.parametrize("call, keywords, parameter", [
    ("linear", {"phi": None, "psi": 0.15}, "phi"),
    ("linear", {"phi": [0.75], "psi": 0.15}, "phi"),
    ("linear", {"phi": 0.75, "psi": 0.15, "mu_i": "0.2"}, "mu_i"),
    ("linear", {"phi": 0.75, "psi": 0.15, "mu_e": True}, "mu_e"),
    ("run_params", {"phi": 0.75, "psi": 0.15, "segments": True}, "segments"),
    ("quasistatic", {"phi": 0.75, "psi": 0.15, "points": 10**9}, "points"),
    ("quasistatic", {"phi": 0.75, "psi": 0.15, "sides": {"bogus": 1}}, "sides"),
])
def test_the_apis_bad_input_names_the_parameter(call, keywords, parameter):
    with pytest.raises(mjsnap.InputError, match=f"^{parameter} = "):
        getattr(mjsnap, call)(**keywords)


def test_numpy_numbers_are_numbers():
    import numpy as np

    assert mjsnap.linear(phi=np.float32(0.75), psi=np.float64(0.15)).mode == mjsnap.linear(phi=0.75, psi=0.15).mode
    assert mjsnap.run_params(phi=0.75, psi=0.15, segments=np.int64(20)).numerics.segments == 20
    assert len(mjsnap.elastica(phi=0.75, psi=0.15, points=np.int64(5)).path.states) == 5


#: The command line's options that the API spells another way (keyword: how), and those that are about output.
API_SPELLING = {"mu_i_left": "sides", "mu_i_right": "sides", "mu_e_left": "sides", "mu_e_right": "sides",
                "no_kinetic": "kinetic_ratio", "no_mcap": "mcap", "radius_mm": "material", "thickness_mm": "material",
                "width_mm": "material", "youngs_gpa": "material", "pull_mu_e": "pull", "pull_kinetic_ratio": "pull"}
OUTPUT_ONLY = {"json", "quiet", "progress", "help"}


@pytest.mark.parametrize("command", ["run", "sweep"])
def test_every_command_line_option_has_its_api_keyword(command):
    """Walks the parser: each option of ``run`` and ``sweep`` is a keyword of ``mjsnap.run`` / ``mjsnap.sweep``, or is
    spelled through one (``sides``, ``material``), or is the command line's own output (issue 26)."""
    import inspect

    from mjsnap.cli import build_parser

    parser = build_parser()
    commands = next(a for a in parser._actions if a.__class__.__name__ == "_SubParsersAction").choices
    keywords = set(inspect.signature(getattr(mjsnap, command)).parameters)
    for action in commands[command]._actions:
        if action.dest in OUTPUT_ONLY:
            continue
        assert action.dest in keywords or API_SPELLING.get(action.dest) in keywords, action.dest


def test_the_api_runs_what_the_command_line_runs(tmp_path):
    """The SI geometry and offset, and a sweep over the offset with per-side friction, as the command line."""
    si = mjsnap.run_params(length_mm=45.0, mouth_mm=8.6, offset_mm=0.5)
    assert si.opening.phi_over_pi == pytest.approx(45.0 / 19.0 / np.pi)
    assert si.scenario.offset == pytest.approx(0.5 / 19.0)
    report = mjsnap.sweep(phi=0.75, psi=0.15, db=tmp_path / "s.db", eps_max=0.01, offset="-0.05,0.05",
                          sides={"mu_i_left": [0.1, 0.3]})
    assert report.outcome.ran == 4
    with pytest.raises(mjsnap.InputError, match="^geometry"):
        mjsnap.run_params(phi=0.75, length_mm=25.0, mouth_mm=8.6)


def test_a_sweep_from_python_shows_progress_unless_asked_not_to(tmp_path, capsys):
    mjsnap.sweep(phi=[0.6, 0.75], psi=0.15, db=tmp_path / "a.db", eps_max=0.01)
    assert "2/2" in capsys.readouterr().err            # tqdm's count, on stderr
    mjsnap.sweep(phi=[0.6, 0.75], psi=0.15, db=tmp_path / "b.db", eps_max=0.01, progress=False)
    assert "mjsnap.sweep" not in capsys.readouterr().err


def test_a_script_that_starts_workers_without_a_main_guard_is_told_at_once(tmp_path):
    """Spawned workers import the script again: unguarded, every point was lost after minutes (issue 26)."""
    unguarded = tmp_path / "unguarded.py"
    unguarded.write_text("import mjsnap\nmjsnap.sweep(phi=[0.6, 0.75], psi=0.15, db='u.db', eps_max=0.01, jobs=2, "
                         "progress=False)\n")
    guarded = tmp_path / "guarded.py"
    guarded.write_text("import mjsnap\nif __name__ == '__main__':\n    r = mjsnap.sweep(phi=[0.6, 0.75], psi=0.15, "
                       "db='g.db', eps_max=0.01, jobs=2, progress=False)\n    print(r.outcome.ran)\n")
    done = subprocess.run([sys.executable, str(unguarded)], cwd=tmp_path, capture_output=True, text=True, timeout=120)
    assert done.returncode == 1 and 'if __name__ == "__main__":' in done.stderr.splitlines()[-1]
    done = subprocess.run([sys.executable, str(guarded)], cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0 and done.stdout.strip() == "2"


def test_a_run_with_another_thread_alive_does_not_fork(tmp_path):
    """In a Jupyter kernel other threads are alive: forking then may deadlock (Python 3.12 warns); the figures are
    drawn in the process instead, and the run is the same."""
    import threading
    import warnings

    stop = threading.Event()
    thread = threading.Thread(target=stop.wait, daemon=True)
    thread.start()
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error", DeprecationWarning)   # 3.12's fork-with-threads warning
            result = mjsnap.run(phi=0.75, psi=0.15, eps_max=0.01, out=tmp_path / "t")
    finally:
        stop.set()
    assert result.status.value == "completed" and (tmp_path / "t" / "force.png").stat().st_size > 0


def test_progress_bars_leave_no_thread_behind(tmp_path):
    """tqdm's monitor thread would keep every later run in the process from drawing its figures beside it."""
    import threading

    before = set(threading.enumerate())   # a thread an earlier test left may end meanwhile: only new ones count
    mjsnap.sweep(phi=0.75, psi=0.15, db=tmp_path / "m.db", eps_max=0.01)
    assert main(["run", "--phi", "0.75", "--psi", "0.15", "--eps-max", "0.01", "--out", str(tmp_path / "r"),
                 "--no-mcap", "--progress"]) == 0
    assert set(threading.enumerate()) - before == set()


def test_a_sweep_skips_and_lists_an_offset_one_geometry_cannot_take(tmp_path, capsys):
    """Issue 28: one geometry's offset bound refused the whole grid, while Ψ ≥ Φ combinations are skipped."""
    assert main(["sweep", "--phi", "0.6,0.75", "--psi", "0.15,0.35", "--offset", "0,0.3", "--eps-max", "0.01",
                 "--db", str(tmp_path / "k.db"), "--json"]) == 0
    record = json.loads(capsys.readouterr().out)
    assert record["ran"] + len(record["skipped"]) == 8 and record["skipped"]
    assert all("offset = 0.3" in s and "needs |offset| <" in s for s in record["skipped"])


def test_out_of_memory_is_one_line_and_no_spin():
    """Under a 250 MB address-space limit (issue 28): OpenBLAS's thread pool spun forever, or a raw ImportError."""
    def limit() -> None:
        import resource

        resource.setrlimit(resource.RLIMIT_AS, (250_000_000, 250_000_000))

    done = subprocess.run([sys.executable, "-m", "mjsnap", "quasistatic", "--phi", "0.75", "--psi", "0.15"],
                          capture_output=True, text=True, timeout=120, preexec_fn=limit,
                          env={k: v for k, v in os.environ.items() if not k.endswith("_NUM_THREADS")})
    assert done.returncode in (0, 1)
    if done.returncode == 1:
        assert len(done.stderr.strip().splitlines()) == 1 and "out of memory" in done.stderr


def test_the_command_line_loads_numpy_only_when_a_command_runs():
    """Its BLAS thread count is set on import, which works only while nothing imported there loads numpy."""
    code = "import sys, mjsnap.cli; print('numpy' in sys.modules)"
    assert subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.strip() == "False"


def test_facets_reach_the_model_from_the_command_line_and_the_api(tmp_path):
    """``--facets`` / ``facets=`` (issue 24, part 4: 11 keeps a slow folding run within its targets): MuJoCo's compiled
    model has that many collision capsules on each link, and a sweep's points are run with it."""
    import mujoco

    from mjsnap.cli import main
    from mjsnap.engines.mujoco.build import build_mjcf

    for facets in (3, 11):
        model = mujoco.MjModel.from_xml_string(build_mjcf(mjsnap.run_params(phi=0.9, psi=0.35, facets=facets)))
        names = [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g) or "" for g in range(model.ngeom)]
        assert sum(name.startswith("link_l0_f") for name in names) == facets
    assert main(["run", "--phi", "0.75", "--psi", "0.15", "--eps-max", "0.01", "--facets", "5", "--no-mcap",
                 "--quiet", "--out", str(tmp_path / "run")]) == 0
    summary = json.loads((tmp_path / "run" / "summary.json").read_text())
    assert summary["params"]["numerics"]["facets"] == 5
    mjsnap.sweep(phi=0.75, psi=0.15, db=tmp_path / "f.db", eps_max=0.01, facets=7, progress=False)
    assert {p.params.numerics.facets for p in mjsnap.load_sweep(tmp_path / "f.db")} == {7}
