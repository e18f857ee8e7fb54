"""The command line as a user meets it: contracts, units, and one-line errors with exit 2."""

import json
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

from mjsnap.cli import main
from mjsnap.theory.linear import linear_response


def run(*args):
    return subprocess.run([sys.executable, "-m", "mjsnap.cli", *args], capture_output=True, text=True, timeout=120)


def run_json(capsys, *args):
    assert main(list(args)) == 0
    return json.loads(capsys.readouterr().out)


COMMANDS = ("theory", "elastica", "quasistatic", "canonical", "figures", "model", "run", "layout", "inspect",
            "sweep", "export", "compare", "snapfit", "paper", "view")


def test_help_lists_every_subcommand():
    result = run("--help")
    assert result.returncode == 0
    listed = [line.split()[0] for line in result.stdout.splitlines() if line.startswith("    ") and line.split()
              and not line.startswith("     ")]
    assert sorted(listed) == sorted(COMMANDS)


@pytest.mark.parametrize("command", COMMANDS)
def test_every_subcommand_has_help(capsys, command):
    with pytest.raises(SystemExit) as stopped:
        main([command, "--help"])
    assert stopped.value.code == 0
    assert f"usage: mjsnap {command}" in capsys.readouterr().out


def test_theory_json_contract(capsys):
    out = run_json(capsys, "theory", "--phi", "0.75", "--psi", "0.15", "--json")
    for key in ("phi", "psi", "phi_rad", "psi_rad", "kbar_x", "k_x", "k_y", "eta_i", "eta_e", "mode", "slip"):
        assert key in out
    assert out["phi_rad"] == pytest.approx(0.75 * np.pi) and out["psi"] == pytest.approx(0.15)
    # the numbers are the theory's at those angles, computed independently of the CLI's parsing
    reference = linear_response(0.15 * np.pi, 0.75 * np.pi)
    assert out["k_y"] == pytest.approx(float(reference.k_y), rel=1e-12)
    assert out["mode"] in ("folding", "pinning", "unfolding")
    assert out["slip"] in (None, "tip-inward", "tip-outward", "edge-inward", "edge-outward")


def test_angle_units_are_equivalent(capsys):
    over_pi = run_json(capsys, "theory", "--phi", "0.75", "--psi", "0.15", "--json")
    degrees = run_json(capsys, "theory", "--phi", "135deg", "--psi", "27deg", "--json")
    radians = run_json(capsys, "theory", "--phi", f"{0.75 * np.pi}rad", "--psi", f"{0.15 * np.pi}rad", "--json")
    for other in (degrees, radians):
        assert other["eta_i"] == pytest.approx(over_pi["eta_i"], rel=1e-12)


def test_theory_table_is_readable(capsys):
    assert main(["theory", "--phi", "0.9", "--psi", "0.35"]) == 0
    text = capsys.readouterr().out
    assert "mode (paper's rule)" in text and "folding" in text


def test_elastica_json_contract(capsys):
    out = run_json(capsys, "elastica", "--phi", "0.78", "--psi", "0.2", "--mu-e", "5", "--json")
    assert len(out["eps"]) == 31 and out["eps"][-1] == pytest.approx(0.3)
    assert len(out["force"]) == len(out["eta_i"]) == len(out["eta_e"]) == 31
    assert out["status"] == "complete"
    onset = out["slip_onset"]
    assert onset["where"] == "tip" and onset["direction"] == "inward" and 0 < onset["eps"] < 0.3
    # the force's initial slope is the linear theory's 2 k_y
    slope = out["force"][1] / out["eps"][1]
    assert slope == pytest.approx(out["linear"]["force_slope"], rel=0.05)


# Bad input for every subcommand: tests/test_bad_input.py.


def test_outside_paper_range_warns_but_runs():
    result = run("theory", "--phi", "0.95", "--psi", "0.05", "--json")
    assert result.returncode == 0
    assert "warning" in result.stderr and "outside the paper's range" in result.stderr
    assert json.loads(result.stdout)["phi"] == pytest.approx(0.95)


def test_figures_are_written_and_readable(tmp_path, capsys):
    assert main(["figures", "--out", str(tmp_path), "--resolution", "5", "--quiet"]) == 0
    names = sorted(p.name for p in tmp_path.iterdir())
    assert names == ["arch_phase.png", "fig3a_linear_phase.png", "fig4ab_ratio_surfaces.png", "fig4cde_friction.png",
                     "phase_elastica_vs_linear.png"]
    for name in names:
        with Image.open(tmp_path / name) as image:  # read back by a different library
            assert image.format == "PNG" and image.width > 400


def test_figures_in_svg(tmp_path):
    assert main(["figures", "--out", str(tmp_path), "--format", "svg", "--no-elastica", "--quiet"]) == 0
    text = (tmp_path / "fig3a_linear_phase.svg").read_text()
    assert text.lstrip().startswith("<?xml") and "<svg" in text


@pytest.mark.parametrize("command", [["elastica", "--phi", "0.75", "--psi", "0.15", "--json"], ["canonical"]])
def test_a_closed_pipe_ends_quietly(command):
    """`mjsnap ... | head -c 20`: the reader has closed the pipe; mjsnap ends with status 0 and says nothing."""
    import os

    read_end, write_end = os.pipe()
    os.close(read_end)   # as after head has read its 20 bytes and gone: every write now fails with EPIPE
    writer = subprocess.run([sys.executable, "-m", "mjsnap", *command], stdout=write_end, stderr=subprocess.PIPE,
                            text=True, timeout=120)
    os.close(write_end)
    assert writer.returncode == 0 and writer.stderr == "", writer.stderr
