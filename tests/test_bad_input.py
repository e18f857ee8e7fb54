"""Bad input, across every subcommand: exit 2, one line naming the parameter, the value and what is
allowed, no traceback, nothing written.  Then a fuzz test of the validation behind it."""

import contextlib
import io
import math
import shutil
import sqlite3
import subprocess
import sys
from argparse import Namespace
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from mjsnap.batch.grid import parse_axis
from mjsnap.cli import args as cli_args
from mjsnap.errors import InputError
from mjsnap.io.sweepdb import SweepWriter

GEOMETRY = ["--phi", "0.75", "--psi", "0.15"]
GRID = ["--phi", "0.6,0.75", "--psi", "0.15"]

#: (arguments, the parameter the message must name, the value it must quote or None).
#: {tmp} is a fresh folder holding the fixtures made by ``fixtures``; {db} a valid sweep database.
BAD = [
    # angles out of range or in the wrong order, non-numbers, NaN, inf
    (["theory", "--phi", "0.2", "--psi", "0.3"], "psi", "0.3"),
    (["theory", "--phi", "0.3", "--psi", "0.3"], "psi", "0.3"),
    (["theory", "--phi", "1.0", "--psi", "0.1"], "phi", "1.0"),
    (["theory", "--phi", "0.7", "--psi", "0"], "psi", "0"),
    (["theory", "--phi", "0.7", "--psi", "-0.1"], "psi", "-0.1"),
    (["theory", "--phi", "abc", "--psi", "0.1"], "phi", "abc"),
    (["theory", "--phi", "0.7", "--psi", "12furlongs"], "psi", "12furlongs"),
    (["theory", "--phi", "nan", "--psi", "0.1"], "phi", "nan"),
    (["run", "--phi", "inf", "--psi", "0.15", "--out", "{tmp}/out"], "phi", "inf"),
    (["run", "--phi", "0.3", "--psi", "0.5", "--out", "{tmp}/out"], "psi", "0.5"),
    (["run", "--psi", "0.15", "--out", "{tmp}/out"], "geometry", "None"),
    (["run", "--length-mm", "40", "--mouth-mm", "25", "--out", "{tmp}/out"], "W", "0.025"),
    # friction
    (["theory", *GEOMETRY, "--mu-i", "-0.1"], "mu_i", "-0.1"),
    (["theory", *GEOMETRY, "--mu-i", "lots"], "mu-i", "lots"),
    (["elastica", *GEOMETRY, "--mu-e", "-1"], "mu_e", "-1"),
    (["canonical", "--mu-i", "nan"], "mu_i", "nan"),
    (["run", *GEOMETRY, "--mu-e", "-0.1", "--out", "{tmp}/out"], "mu_e", "-0.1"),
    (["run", *GEOMETRY, "--kinetic-ratio", "1.5", "--out", "{tmp}/out"], "kinetic_ratio", "1.5"),
    (["sweep", *GRID, "--mu-i", "0.1,-0.2", "--db", "{tmp}/new.db"], "mu_i", "-0.2"),
    # discretisation, loading and ε_max
    (["run", *GEOMETRY, "--segments", "7", "--out", "{tmp}/out"], "segments", "7"),
    (["run", *GEOMETRY, "--segments", "4", "--out", "{tmp}/out"], "segments", "4"),
    (["run", *GEOMETRY, "--facets", "4", "--out", "{tmp}/out"], "facets", "4"),
    (["run", *GEOMETRY, "--pin-surface", "mesh", "--out", "{tmp}/out"], "pin-surface", "mesh"),
    (["sweep", "--phi", "0.75", "--psi", "0.15", "--facets", "0", "--db", "{tmp}/s.db"], "facets", "0"),
    (["model", *GEOMETRY, "--segments", "x", "-o", "{tmp}/m.xml"], "segments", "x"),
    (["run", *GEOMETRY, "--speed", "0", "--out", "{tmp}/out"], "speed", "0"),
    (["run", *GEOMETRY, "--speed", "-1", "--out", "{tmp}/out"], "speed", "-1"),
    (["run", *GEOMETRY, "--timestep", "0", "--out", "{tmp}/out"], "timestep", "0"),
    (["run", *GEOMETRY, "--timestep=-1e-3", "--out", "{tmp}/out"], "timestep", "-0.001"),
    (["run", *GEOMETRY, "--timestep", "0.1", "--out", "{tmp}/out"], "timestep", "0.1"),
    (["run", *GEOMETRY, "--eps-max", "2", "--out", "{tmp}/out"], "eps_max", "2"),
    (["run", *GEOMETRY, "--speed", "1e-9", "--out", "{tmp}/out"], "speed", "1e-09"),     # would never end
    (["elastica", "--phi", "0.6", "--psi", "0.35", "--eps-max", "0.77"], "eps_max", "0.77"),  # Y/R ≈ 0.763
    (["elastica", *GEOMETRY, "--eps-max", "0"], "eps_max", "0"),
    (["elastica", *GEOMETRY, "--points", "1"], "points", "1"),
    (["run", *GEOMETRY, "--frame-interval", "0", "--out", "{tmp}/out"], "frame_interval", "0"),
    (["figures", "--out", "{tmp}/figs", "--resolution", "2"], "resolution", "2"),
    (["sweep", *GRID, "--eps-max", "0", "--db", "{tmp}/new.db"], "eps_max", "0"),
    # the quasi-static engine follows the symmetric hole to eps_max, with no frames
    (["sweep", *GRID, "--engine", "quasistatic", "--offset", "0:0.02:2", "--db", "{tmp}/new.db"], "engine", "quasistatic"),
    (["sweep", *GRID, "--engine", "quasistatic", "--mu-i-left", "0.1", "--db", "{tmp}/new.db"], "engine", "quasistatic"),
    (["sweep", *GRID, "--engine", "quasistatic", "--mcap", "{tmp}/m", "--db", "{tmp}/new.db"], "engine", "quasistatic"),
    (["sweep", *GRID, "--engine", "quasistatic", "--until", "snap", "--db", "{tmp}/new.db"], "engine", "quasistatic"),
    # grid specs and execution
    (["sweep", "--phi", "0.5:0.4:x", "--psi", "0.15", "--db", "{tmp}/new.db"], "phi", "0.5:0.4:x"),
    (["sweep", "--phi", "0.6:0.9:0", "--psi", "0.15", "--db", "{tmp}/new.db"], "phi", "0.6:0.9:0"),
    (["sweep", "--phi", "0.9:0.6:3", "--psi", "0.15", "--db", "{tmp}/new.db"], "phi", "0.9:0.6:3"),
    (["sweep", "--phi", "0.6,1.2", "--psi", "0.15", "--db", "{tmp}/new.db"], "phi", "1.2"),
    (["sweep", "--phi", "0.6", "--psi", "0.1:nan:3", "--db", "{tmp}/new.db"], "psi", "0.1:nan:3"),
    (["sweep", "--phi", "0.3", "--psi", "0.35", "--db", "{tmp}/new.db"], "grid", "0.3"),
    (["sweep", *GRID, "--jobs", "0", "--db", "{tmp}/new.db"], "jobs", "0"),
    (["sweep", *GRID, "--scheduler", "tcp://x:1", "--db", "{tmp}/new.db"], "scheduler", "tcp://x:1"),
    (["sweep", *GRID, "--executor", "slurm", "--db", "{tmp}/new.db"], "executor", "slurm"),
    # unwritable outputs
    (["run", *GEOMETRY, "--out", "{tmp}/blocker/sub"], "out", "blocker/sub"),
    (["model", *GEOMETRY, "-o", "{tmp}/blocker/m.xml"], "output", "blocker"),
    (["layout", "-o", "{tmp}/blocker/l.json"], "output", "blocker"),
    (["quasistatic", "--phi", "0.3", "--psi", "0.5"], "psi", "0.5"),
    (["quasistatic", "--phi", "0.6", "--psi", "0.15", "--kinetic-ratio", "2"], "kinetic_ratio", "2"),
    (["quasistatic", "--phi", "0.6", "--psi", "0.15", "--mu-e", "-1"], "mu_e", "-1"),
    (["quasistatic", "--phi", "0.6", "--psi", "0.15", "--eps-max", "5"], "eps_max", "5"),
    (["quasistatic", "--phi", "0.6", "--psi", "0.15", "--points", "1"], "points", "1"),
    (["quasistatic", "--phi", "0.6", "--psi", "0.15", "--thickness-mm", "-1"], "thickness_mm", "-1"),
    (["quasistatic", "--phi", "0.6"], "psi", "None"),
    (["quasistatic", "--psi", "0.15"], "phi", "None"),
    (["quasistatic", "--scenario", "arch", "--phi", "0.6", "--psi", "0.1"], "psi", "0.1"),
    (["quasistatic", "--scenario", "arch", "--phi", "0.6", "--mu-e", "0.5"], "mu_e", "0.5"),
    (["quasistatic", "--scenario", "arch", "--phi", "0.6", "--offset", "0.1"], "offset", "0.1"),
    (["quasistatic", "--scenario", "arch", "--phi", "0.6", "--eps-max", "5"], "eps_max", "5"),
    (["quasistatic", "--phi", "0.6", "--psi", "0.15", "--corner-radius", "0.01"], "corner_radius", "0.01"),
    (["quasistatic", "--phi", "0.6", "--psi", "0.15", "--thickness-mm", "0.5", "--corner-radius", "2"], "corner_radius",
     "2"),
    (["quasistatic", "--phi", "0.75", "--psi", "0.15", "--offset", "5"], "offset", "5"),
    (["quasistatic", "--phi", "0.75", "--psi", "0.15", "--offset", "0.1", "--until", "extract"], "offset", "0.1"),
    # issue 28: contradictory options, bounds
    (["quasistatic", "--phi", "0.6", "--psi", "0.15", "--kinetic-ratio", "0.5", "--no-kinetic"], "kinetic_ratio", "0.5"),
    (["run", *GEOMETRY, "--kinetic-ratio", "0.5", "--no-kinetic", "--out", "{tmp}/out"], "kinetic_ratio", "0.5"),
    (["run", "--phi", "0.6", "--psi", "0.35", "--until", "snap", "--cavity-radius", "0.95", "--eps-max", "0.762",
      "--out", "{tmp}/out"], "eps_max", "0.762"),
    (["run", *GEOMETRY, "--corner-radius", "100", "--out", "{tmp}/out"], "corner_radius", "100"),
    (["run", *GEOMETRY, "--pull-mu-e", "0.4", "--out", "{tmp}/out"], "pull_mu_e", "0.4"),   # nothing pulls
    (["run", *GEOMETRY, "--until", "extract", "--pull-mu-e", "-1", "--out", "{tmp}/out"], "pull_mu_e", "-1"),
    (["run", *GEOMETRY, "--until", "extract", "--pull-kinetic-ratio", "0", "--out", "{tmp}/out"], "pull_kinetic_ratio",
     "0"),
    (["run", *GEOMETRY, "--rest-turn", "0.01", "--out", "{tmp}/out"], "rest_turn", "0.01"),   # nothing pulls
    (["run", *GEOMETRY, "--until", "extract", "--rest-turn", "1", "--out", "{tmp}/out"], "rest_turn", "1"),
    (["run", "--scenario", "arch", "--phi", "0.9", "--pull-mu-e", "0.3", "--out", "{tmp}/out"], "pull_mu_e", "0.3"),
    (["run", *GEOMETRY, "--no-level-rest", "--out", "{tmp}/out"], "level_rest", "False"),   # nothing pulls
    (["run", "--scenario", "arch", "--phi", "0.9", "--no-level-rest", "--out", "{tmp}/out"], "level_rest", "False"),
    (["quasistatic", "--phi", "0.6", "--psi", "0.15", "--points", "100000000"], "points", "100000000"),
    (["elastica", *GEOMETRY, "--points", "100000"], "points", "100000"),
    # the strip's thickness in the linear theory and the elastica (issue 25, part 3)
    (["theory", *GEOMETRY, "--thickness-mm", "-1"], "thickness_mm", "-1"),
    (["theory", *GEOMETRY, "--corner-radius", "0.01"], "corner_radius", "0.01"),
    (["elastica", *GEOMETRY, "--thickness-mm", "0"], "thickness_mm", "0"),
    (["elastica", *GEOMETRY, "--thickness-mm", "0.5", "--radius-mm", "nan"], "radius_mm", "nan"),
    (["theory", "--scenario", "arch", "--phi", "0.9", "--thickness-mm", "0.5"], "thickness_mm", "0.5"),
    # the arch's per-end friction: its ends only
    (["quasistatic", "--scenario", "arch", "--phi", "0.9", "--mu-e-right", "0.3"], "sides", "mu_e_right"),
    (["quasistatic", "--scenario", "arch", "--phi", "0.9", "--mu-i-left", "-1"], "mu_i_left", "-1"),
    (["snapfit", "--phi", "0.6", "--speed", "-1", "--out", "{tmp}/sf"], "speed", "-1"),
    (["snapfit", "--phi", "0.6", "--facets", "4", "--out", "{tmp}/sf"], "facets", "4"),
    (["snapfit", "--phi", "0.6", "--psi", "0.3:0.35:1000", "--mu-e", "0:0.4:1000", "--out", "{tmp}/sf"], "psi",
     "0.3:0.35:1000"),
    (["theory", "--scenario", "arch", "--phi", "1e-6"], "phi", "1e-06"),
    (["theory", "--scenario", "arch", "--phi", "0.001"], "phi", "0.001"),
    (["quasistatic", "--phi", "0.6", "--psi", "0.35", "--from-corners"], "from_corners", "True"),
    (["quasistatic", "--phi", "0.6", "--psi", "0.35", "--until", "extract", "--cavity-radius", "0.5"], "cavity_radius",
     "0.5"),
    (["quasistatic", "--phi", "0.6", "--psi", "0.35", "--until", "extract", "--mu-i-left", "0.1"], "sides", "mu_i_left"),
    (["figures", "--out", "{tmp}/blocker/figs", "--no-elastica"], "out", "blocker/figs"),
    (["paper", "--out", "{tmp}/blocker/paper", "--quick"], "out", "blocker/paper"),
    (["sweep", *GRID, "--db", "{tmp}/blocker/s.db"], "db", "blocker/s.db"),
    (["sweep", *GRID, "--db", "{db}", "--mcap", "{tmp}/blocker/m"], "mcap", "blocker/m"),
    (["export", "{db}", "--csv", "{tmp}/blocker/p.csv"], "csv", "blocker"),
    # databases that are not mjsnap's, or not this version's
    (["sweep", *GRID, "--db", "{tmp}/text.db"], "db", "text.db"),
    (["sweep", *GRID, "--db", "{tmp}/foreign.db"], "db", "foreign.db"),
    (["sweep", *GRID, "--db", "{tmp}/future.db"], "db", "future.db"),
    (["sweep", *GRID, "--db", "{tmp}"], "db", "{tmp}"),
    (["export", "{tmp}/text.db", "--csv", "{tmp}/p.csv"], "db", "text.db"),
    (["export", "{tmp}/missing.db", "--csv", "{tmp}/p.csv"], "db", "missing.db"),
    (["compare", "{tmp}/future.db"], "db", "future.db"),
    (["compare", "{tmp}/foreign.db"], "db", "foreign.db"),
    (["compare", "{db}", "--options", "nosuchset"], "options", "nosuchset"),
    (["compare", "{db}", "--near", "-1"], "near", "-1"),
    # MCAP files that are truncated or not MCAP at all
    (["inspect", "{tmp}/text.db"], "mcap", "text.db"),
    (["inspect", "{tmp}/truncated.mcap"], "mcap", "truncated.mcap"),
    (["inspect", "{tmp}/missing.mcap"], "mcap", "missing.mcap"),
    (["paper", "--out", "{tmp}/p", "--jobs", "0"], "jobs", "0"),
    # issue 15: outputs that are inputs, folders, or empty names
    (["export", "{db}", "--csv", "{db}"], "csv", "valid.db"),
    (["export", "{db}", "--csv", "{tmp}/p.csv", "--curves", "{db}"], "curves", "valid.db"),
    # issue 28, 17: the message names what the clash is with (it said "the input" for --csv's file)
    (["export", "{db}", "--csv", "{tmp}/p.csv", "--curves", "{tmp}/p.csv"], "curves", "other than --csv's"),
    (["inspect", "{tmp}/run/run.mcap", "--csv", "{tmp}/run/run.mcap"], "csv", "run.mcap"),
    (["export", "{db}", "--csv", "{tmp}"], "csv", "{tmp}"),
    (["export", "{db}", "--csv", "{tmp}/p.csv", "--curves", "{tmp}"], "curves", "{tmp}"),
    (["inspect", "{tmp}/run/run.mcap", "--csv", "{tmp}"], "csv", "{tmp}"),
    (["model", *GEOMETRY, "-o", "{tmp}"], "output", "{tmp}"),
    (["layout", "-o", "{tmp}"], "output", "{tmp}"),
    (["run", *GEOMETRY, "--out", ""], "out", "''"),
    (["figures", "--out", " ", "--no-elastica"], "out", "' '"),
    (["paper", "--out", "", "--quick"], "out", "''"),
    (["compare", "{db}", "--out", ""], "out", "''"),
    (["export", "{db}", "--csv", ""], "csv", "''"),
    (["sweep", *GRID, "--db", "{tmp}/new.db", "--mcap", ""], "mcap", "''"),
    # issue 15: values that passed validation and then crashed
    (["run", *GEOMETRY, "--segments", "900", "--out", "{tmp}/out"], "segments", "900"),
    (["run", *GEOMETRY, "--segments", "1000", "--out", "{tmp}/out"], "segments", "1000"),
    (["run", *GEOMETRY, "--thickness-mm", "1e-6", "--out", "{tmp}/out"], "thickness", "1e-09"),
    (["run", *GEOMETRY, "--mu-e", "1e308", "--out", "{tmp}/out"], "mu_e", "1e+308"),
    (["run", *GEOMETRY, "--mu-i", "1e200", "--out", "{tmp}/out"], "mu_i", "1e+200"),
    (["sweep", *GRID, "--mu-e", "1e308", "--db", "{tmp}/new.db"], "mu_e", "1e+308"),
    (["run", *GEOMETRY, "--youngs-gpa", "1e300", "--out", "{tmp}/out"], "youngs_gpa", "1e+300"),
    (["run", "--phi", "0.75", "--psi", "0.749", "--eps-max", "0.001", "--out", "{tmp}/out"], "psi", "0.749"),
    (["sweep", "--phi", "0.55:0.9:10000000", "--psi", "0.15", "--db", "{tmp}/new.db"], "phi", "10000000"),
    (["sweep", "--phi", "0.55:0.9:1000000000000", "--psi", "0.15", "--db", "{tmp}/new.db"], "phi", "1000000000000"),
    (["sweep", "--phi", "0.55:0.9:1000", "--psi", "0.1:0.3:1000", "--db", "{tmp}/new.db"], "grid", "1000000 points"),
    (["sweep", *GRID, "--db", "/dev/full"], "db", "not a regular file"),
    (["sweep", *GRID, "--executor", "dask", "--scheduler", "not-an-address", "--db", "{tmp}/new.db"], "scheduler",
     "not-an-address"),
    (["sweep", *GRID, "--executor", "dask", "--scheduler", "tcp://127.0.0.1:1", "--db", "{tmp}/new.db"], "scheduler",
     "Connection refused"),
    # issue 15: damaged databases (made by ``fixtures``): one line naming what is wrong and what is readable
    (["export", "{tmp}/damaged_column.db", "--csv", "{tmp}/p.csv"], "db", "lacks column reason"),
    (["compare", "{tmp}/damaged_table.db"], "db", "no table curves"),
    (["sweep", *GRID, "--db", "{tmp}/damaged_table.db"], "db", "no table curves"),
    (["export", "{tmp}/damaged_options.db", "--csv", "{tmp}/p.csv"], "db", "0 of 1 points are readable"),
    (["compare", "{tmp}/damaged_phi.db"], "db", "phi is str"),
    (["compare", "{tmp}/damaged_blob.db"], "db", "phi is bytes"),
    (["export", "{tmp}/damaged_mode.db", "--csv", "{tmp}/p.csv"], "db", "unknown mode 'wobbling'"),
    (["export", "{tmp}/damaged_events.db", "--csv", "{tmp}/p.csv"], "db", "slip_events is not valid JSON"),
    (["sweep", *GRID, "--db", "{tmp}/damaged_summary.db"], "db", "summary cannot be read"),
    (["compare", "{tmp}/damaged_options_empty.db"], "db", "options lack numerics"),
    # issue 16: new scenarios and per-side friction
    (["theory", "--scenario", "ring", "--phi", "0.7"], "scenario", "ring"),
    (["run", "--scenario", "ring", *GEOMETRY, "--out", "{tmp}/out"], "scenario", "ring"),
    (["run", "--scenario", "arch", "--phi", "0.9", "--psi", "0.1", "--out", "{tmp}/out"], "psi", "0.1"),
    (["run", "--scenario", "arch", "--phi", "0.9", "--mu-i", "-0.1", "--out", "{tmp}/out"], "mu_i", "-0.1"),
    (["theory", "--scenario", "arch", "--phi", "1.2"], "phi", "1.2"),
    (["run", *GEOMETRY, "--mu-i-left", "-0.1", "--out", "{tmp}/out"], "mu_i_left", "-0.1"),
    (["run", *GEOMETRY, "--mu-e-right", "nan", "--out", "{tmp}/out"], "mu_e_right", "nan"),
    (["sweep", *GRID, "--mu-i-left", "0.1,-0.2", "--db", "{tmp}/new.db"], "mu_i_left", "-0.2"),
    (["sweep", *GRID, "--mu-e-right", "0.1:x:3", "--db", "{tmp}/new.db"], "mu_e_right", "0.1:x:3"),
    # a corner off the shell: at (0.75, 0.15) the far corner leaves the shell's side beyond |offset| = 0.55
    (["run", *GEOMETRY, "--offset", "0.6", "--out", "{tmp}/out"], "offset", "0.6"),
    (["run", *GEOMETRY, "--offset", "-0.6", "--out", "{tmp}/out"], "offset", "-0.6"),
    (["run", *GEOMETRY, "--offset", "nan", "--out", "{tmp}/out"], "offset", "nan"),
    (["run", *GEOMETRY, "--offset-mm", "20", "--out", "{tmp}/out"], "offset", "1.05"),
    (["run", *GEOMETRY, "--offset", "0.1", "--offset-mm", "1", "--out", "{tmp}/out"], "offset", "offset_mm=1"),
    (["run", "--scenario", "arch", "--phi", "0.9", "--offset", "0.1", "--out", "{tmp}/out"], "offset", "0.1"),
    (["sweep", *GRID, "--offset", "0.7", "--db", "{tmp}/new.db"], "offset", "0.7"),   # no point can take it
    # the cavity and the run until the snap
    (["run", *GEOMETRY, "--until", "sideways", "--out", "{tmp}/out"], "until", "sideways"),
    (["run", "--phi", "0.6", "--psi", "0.35", "--cavity-radius", "0.5", "--out", "{tmp}/out"], "cavity_radius", "0.5"),
    (["run", *GEOMETRY, "--cavity-radius", "nan", "--out", "{tmp}/out"], "cavity_radius", "nan"),
    (["run", *GEOMETRY, "--corner-radius", "-1", "--out", "{tmp}/out"], "corner_radius", "-1"),
    (["run", "--scenario", "arch", "--phi", "0.9", "--until", "snap", "--out", "{tmp}/out"], "until", "snap"),
    # issue 28: what the arch does not use is refused, named by itself
    (["run", "--scenario", "arch", "--phi", "0.9", "--cavity-radius", "1", "--out", "{tmp}/out"], "cavity_radius", "1"),
    (["run", "--scenario", "arch", "--phi", "0.9", "--mu-e-left", "0.1", "--out", "{tmp}/out"], "mu_e_left", "0.1"),
    (["run", "--scenario", "arch", "--phi", "0.9", "--mu-i-left", "-0.1", "--out", "{tmp}/out"], "mu_i_left", "-0.1"),
    (["run", "--scenario", "arch", "--phi", "0.9", "--mu-e", "0.5", "--out", "{tmp}/out"], "mu_e", "0.5"),
    (["run", "--scenario", "arch", "--phi", "0.9", "--corner-radius", "0.01", "--out", "{tmp}/out"], "corner_radius",
     "0.01"),
    (["run", *GEOMETRY, "--until", "snap", "--eps-max", "2", "--out", "{tmp}/out"], "eps_max", "2"),
    (["sweep", *GRID, "--until", "snap", "--eps-max", "0.5", "--db", "{tmp}/new.db"], "eps_max", "0.5"),
]

#: A damaged copy of the valid database per case: (file name, the SQL that damages it).
DAMAGE = {
    "damaged_column.db": "ALTER TABLE points DROP COLUMN reason",
    "damaged_table.db": "ALTER TABLE curves RENAME TO curves_old",
    "damaged_options.db": "UPDATE option_sets SET options = '{not json'",
    "damaged_options_empty.db": "UPDATE option_sets SET options = '{}'",
    "damaged_phi.db": "UPDATE points SET phi = 'abc'",
    "damaged_blob.db": "UPDATE points SET phi = x'0102'",
    "damaged_mode.db": "UPDATE points SET mode = 'wobbling'",
    "damaged_events.db": "UPDATE points SET slip_events = '[oops'",
    "damaged_summary.db": "UPDATE points SET summary = '{}'",
}


@pytest.fixture(scope="module")
def fixtures(tmp_path_factory):
    """A folder of bad files (made once), and a valid one-point sweep database."""
    root = tmp_path_factory.mktemp("fixtures")
    (root / "blocker").write_text("a file where a folder is wanted")
    (root / "text.db").write_text("not a database\n" * 20)
    with sqlite3.connect(root / "foreign.db") as connection:
        connection.execute("CREATE TABLE t (x)")
    with SweepWriter(root / "future.db") as writer:
        writer.connection.execute("PRAGMA user_version = 99")
    done = subprocess.run([sys.executable, "-m", "mjsnap.cli", "sweep", "--phi", "0.75", "--psi", "0.15",
                           "--eps-max", "0.02", "--db", str(root / "valid.db"), "--jobs", "1", "--quiet"],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    run = subprocess.run([sys.executable, "-m", "mjsnap.cli", "run", "--phi", "0.75", "--psi", "0.15", "--eps-max",
                          "0.02", "--out", str(root / "run"), "--quiet"], capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr
    data = (root / "run" / "run.mcap").read_bytes()
    (root / "truncated.mcap").write_bytes(data[: len(data) // 2])
    for name, damage in DAMAGE.items():
        shutil.copy(root / "valid.db", root / name)
        with contextlib.closing(sqlite3.connect(root / name)) as connection:
            connection.execute(damage)
            connection.commit()
    return root


def _listing(folder: Path) -> dict[str, tuple[int, int]]:
    return {str(p.relative_to(folder)): (p.stat().st_size, p.stat().st_mtime_ns)
            for p in sorted(folder.rglob("*"))}


def test_the_table_is_broad():
    assert len(BAD) >= 25
    assert {args[0] for args, _, _ in BAD} == {"theory", "elastica", "quasistatic", "canonical", "figures", "model", "run",
                                               "layout", "sweep", "export", "compare", "inspect", "paper", "snapfit"}


def _main_in_process(argv: list[str], capsys) -> tuple[int, str, str]:
    """``main(argv)`` as the console script runs it: argparse's own errors exit through SystemExit."""
    from mjsnap.cli import main

    out = io.StringIO()
    try:
        code = main(argv, out=out)
    except SystemExit as stopped:
        code = stopped.code
    return code, out.getvalue(), capsys.readouterr().err


@pytest.mark.parametrize("args, parameter, value", BAD, ids=[f"{a[0]}-{p}-{k}" for k, (a, p, _) in enumerate(BAD)])
def test_bad_input_is_one_line_exit_2_and_writes_nothing(fixtures, capsys, args, parameter, value):
    tmp = str(fixtures)
    argv = [a.replace("{tmp}", tmp).replace("{db}", str(fixtures / "valid.db")) for a in args]
    before = _listing(fixtures)
    quiet = args[0] in ("run", "figures", "paper", "sweep")
    code, stdout, stderr = _main_in_process([*argv, "--quiet"] if quiet else argv, capsys)
    assert code == 2, stderr
    lines = stderr.strip().splitlines()
    assert len(lines) == 1, stderr
    line = lines[0]
    assert "Traceback" not in stderr and stdout == ""
    assert line.startswith(f"mjsnap {args[0]}: error: ")
    assert parameter in line and value.replace("{tmp}", tmp) in line
    assert "not allowed" in line or "choose from" in line
    assert _listing(fixtures) == before


@pytest.mark.parametrize("argv", [["theory", "--phi", "0.3", "--psi", "0.5"], ["run", "--phi", "1.2", "--psi", "0.1",
                                                                             "--out", "x", "--quiet"]])
def test_the_console_script_itself_exits_2_with_one_line(argv, tmp_path):
    """The in-process table above stands for the real process: same exit status, one line, no traceback."""
    done = subprocess.run([sys.executable, "-m", "mjsnap", *argv], capture_output=True, text=True, timeout=120,
                          cwd=tmp_path)
    assert done.returncode == 2 and done.stderr.count("\n") == 1 and "Traceback" not in done.stderr
    assert list(tmp_path.iterdir()) == []


# ----------------------------------------------------------------------------- fuzz

_ANY_NUMBER = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.integers(-10, 10).map(float),
                        st.sampled_from([0.0, -0.0, 1e-300, 5e-3, 0.02, 0.3, 0.75, 0.15]))


def _namespace(phi, psi, mu_i, mu_e, segments, timestep, speed, eps_max, thickness) -> Namespace:
    return Namespace(phi=str(phi), psi=str(psi), length_mm=None, mouth_mm=None, radius_mm=19.0,
                     thickness_mm=thickness, width_mm=9.0, youngs_gpa=2.2, mu_i=mu_i, mu_e=mu_e, kinetic_ratio=0.8,
                     no_kinetic=False, segments=segments, timestep=timestep, speed=speed, eps_max=eps_max)


@settings(max_examples=400, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(phi=_ANY_NUMBER, psi=_ANY_NUMBER, mu_i=_ANY_NUMBER, mu_e=_ANY_NUMBER,
       segments=st.integers(-5, 200), timestep=_ANY_NUMBER, speed=_ANY_NUMBER, eps_max=_ANY_NUMBER,
       thickness=_ANY_NUMBER)
def test_run_parameters_either_validate_or_raise_the_documented_error(phi, psi, mu_i, mu_e, segments, timestep, speed,
                                                                      eps_max, thickness):
    import warnings

    args = _namespace(phi, psi, mu_i, mu_e, segments, timestep, speed, eps_max, thickness)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            params = cli_args.run_params(args)
        except InputError as error:
            assert error.parameter and str(error).count("\n") == 0 and "is not allowed" in str(error)
            return
    # Whatever validated is a model the simulator can take: every number finite, in its range.
    o, n, f, load = params.opening, params.numerics, params.friction, params.loading
    assert 0 < o.psi < o.phi < math.pi
    assert 0 < load.eps_max < o.tip_height
    assert 0 < n.timestep <= 5e-3 and load.speed > 0 and n.segments >= 8 and n.segments % 2 == 0
    assert math.isfinite(f.mu_i) and f.mu_i >= 0 and math.isfinite(f.mu_e) and f.mu_e >= 0
    assert 0 < params.material.thickness < 0.2 * params.material.radius


@settings(max_examples=400, deadline=None)
@given(st.one_of(st.text(max_size=20), st.builds(lambda a, b, c: f"{a}:{b}:{c}", _ANY_NUMBER, _ANY_NUMBER,
                                                 st.integers(-3, 50))))
def test_grid_specs_either_parse_to_finite_values_or_raise_the_documented_error(text):
    try:
        values = parse_axis(text, "phi")
    except InputError as error:
        assert error.parameter == "phi" and "is not allowed" in str(error)
        return
    assert values and all(math.isfinite(v) for v in values) and len(set(values)) == len(values)


# Wide but plausible values (the test above covers the bad ones): some combinations are still refused
# (psi >= phi, eps_max above the tips); the rest must run.  Speeds and steps are kept large enough for
# short runs: a valid but tiny speed is a run of hours (bounded by params.MAX_STEPS, not by a test).
@settings(max_examples=20, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(phi=st.floats(0.3, 0.98), psi=st.floats(0.02, 0.6), mu_i=st.floats(0.0, 3.0), mu_e=st.floats(0.0, 3.0),
       segments=st.integers(4, 20).map(lambda k: 2 * k), timestep=st.floats(1e-3, 5e-3),
       speed=st.floats(0.01, 1.0), thickness=st.floats(0.05, 3.0))
def test_random_parameters_either_run_to_a_status_or_raise_the_documented_error(phi, psi, mu_i, mu_e, segments,
                                                                                timestep, speed, thickness):
    """Whatever validates must also run: a short indentation ends with a status, never an exception."""
    import warnings

    from mjsnap.engines.recording import RunStatus
    from mjsnap.pipeline import run as simulate

    args = _namespace(phi, psi, mu_i, mu_e, segments, timestep, speed, 0.004, thickness)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            params = cli_args.run_params(args)
        except InputError:
            return
        run = simulate(params)
    assert run.status in tuple(RunStatus) and run.message
    result = run.classification
    assert (result.mode is None) == (run.status is RunStatus.DIVERGED)
