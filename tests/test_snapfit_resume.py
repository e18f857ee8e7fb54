"""``mjsnap snapfit`` keeps its work (issue 28, item 1): each point is saved as it finishes, Ctrl-C keeps what
finished and says how to resume, the same command then runs only what is missing, and a second snapfit into a
folder in use is refused.  Coarse numerics (N = 16, dt = 0.004): these check the bookkeeping, not the physics."""

import json
import os
import signal
import subprocess
import sys
import time

from mjsnap.cli import main
from mjsnap.io.pointstore import POINTS_FOLDER
from mjsnap.io.runfolder import lock_folder

SNAPFIT = ["snapfit", "--phi", "0.6", "--psi", "0.3,0.35", "--mu-e", "0.2", "--segments", "16", "--timestep", "0.004",
           "--jobs", "1"]


def _saved(folder) -> list:
    points = folder / POINTS_FOLDER
    return sorted(points.glob("*.json")) if points.exists() else []


def test_ctrl_c_keeps_the_finished_points_and_the_same_command_resumes(tmp_path):
    out = tmp_path / "study"
    process = subprocess.Popen([sys.executable, "-m", "mjsnap.cli", *SNAPFIT, "--out", str(out)],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True,
                               preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    deadline = time.monotonic() + 240
    while not _saved(out) and process.poll() is None and time.monotonic() < deadline:
        time.sleep(0.2)
    first = _saved(out)
    assert len(first) == 1, process.communicate()
    kept = first[0].stat().st_mtime_ns
    os.killpg(process.pid, signal.SIGINT)       # what Ctrl-C in a terminal does
    _, stderr = process.communicate(timeout=120)
    assert process.returncode == 130, stderr
    message = stderr.strip().splitlines()[-1]
    assert "interrupted: 1 of 2 points are saved" in message and "run the same command again to resume" in message
    assert not (out / "snapfit.json").exists()  # the study's tables are written once every point is in

    done = subprocess.run([sys.executable, "-m", "mjsnap.cli", *SNAPFIT, "--out", str(out), "--json"],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert "1 of 2 already finished" in done.stderr and "1 point to run, roughly" in done.stderr
    assert first[0].stat().st_mtime_ns == kept  # the saved point was read back, not run again
    rows = json.loads((out / "snapfit.json").read_text())["points"]
    assert [r["psi"] for r in rows] == [0.3, 0.35] and len(_saved(out)) == 2
    saved = {json.loads(p.read_text())["row"]["psi"]: json.loads(p.read_text())["row"] for p in _saved(out)}
    assert rows == [saved[0.3], saved[0.35]]    # the table is the saved points, whichever run computed them


def test_a_second_snapfit_into_a_folder_in_use_is_refused(tmp_path, capsys):
    out = tmp_path / "busy"
    out.mkdir()
    held = lock_folder(out)                     # as a running snapfit holds it
    try:
        assert main([*SNAPFIT, "--out", str(out)]) == 2
    finally:
        os.close(held)
    error = capsys.readouterr().err
    assert error.count("\n") == 1 and "out = " in error and "no other mjsnap run is writing into" in error
    assert _saved(out) == []


def test_the_numerics_a_snapfit_is_given_are_its_points_and_key_them(tmp_path):
    """``--speed``, ``--pin-surface`` (and ``--facets``) reach every point's run, as its saved parameters say, and a
    point run at another speed is not taken for it on resuming (README: halve the speed to check a figure)."""
    out = tmp_path / "study"
    one = ["snapfit", "--phi", "0.6", "--psi", "0.35", "--mu-e", "0.2", "--segments", "16", "--timestep", "0.004",
           "--jobs", "1", "--out", str(out), "--quiet"]
    assert main([*one, "--speed", "0.015", "--pin-surface", "facets"]) == 0
    (saved,) = _saved(out)
    params = json.loads(saved.read_text())["params"]
    assert params["loading"]["speed"] == 0.015 and params["numerics"]["pin_surface"] == "facets"
    assert main([*one, "--speed", "0.0075", "--pin-surface", "facets"]) == 0
    assert len(_saved(out)) == 2    # the slower point ran: a new key, the first point kept
