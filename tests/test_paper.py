"""`mjsnap paper --quick`: every figure and the report, with numbers that recount from the database."""

import json
import sqlite3
import subprocess
import sys
import time

import pytest
from PIL import Image

from mjsnap.studies.paper import PaperPlan

FIGURES = ("fig2_force_curves.png", "fig2_caption_point.png", "fig3a_phase_sim.png", "fig4ab_ratio_surfaces.png",
           "fig4cde_friction_sim.png")


@pytest.fixture(scope="module")
def paper(tmp_path_factory):
    folder = tmp_path_factory.mktemp("paper")
    started = time.perf_counter()
    done = subprocess.run([sys.executable, "-m", "mjsnap.cli", "paper", "--out", str(folder), "--quick", "--quiet"],
                          capture_output=True, text=True, timeout=600)
    print(f"mjsnap paper --quick: {time.perf_counter() - started:.1f} s")
    assert done.returncode == 0, done.stderr
    return folder


def test_every_figure_is_a_real_image(paper):
    for name in FIGURES:
        with Image.open(paper / name) as image:
            assert image.size[0] > 800 and image.size[1] > 300


def test_no_point_of_the_plan_is_missing_or_doubled(paper):
    expected = {(round(r.opening.phi_over_pi, 9), round(r.opening.psi_over_pi, 9), r.friction.mu_i, r.friction.mu_e)
                for _, grid in PaperPlan.quick().grids() for r in grid.points()[0]}
    with sqlite3.connect(paper / "paper.db") as connection:
        stored = connection.execute("SELECT round(phi, 9), round(psi, 9), mu_i, mu_e FROM points").fetchall()
    assert len(stored) == len(set(stored)) == len(expected)
    assert set(stored) == expected


def test_reported_agreement_recounts_from_the_stored_theory(paper):
    # The run stored the paper's rule as computed by the theory package at run time; compare recomputes it.
    with sqlite3.connect(paper / "paper.db") as connection:
        agree, compared = connection.execute(
            "SELECT sum(mode = linear_mode), count(*) FROM points WHERE mu_i = 0.2 AND mu_e = 0.2 AND mode IS NOT NULL"
        ).fetchone()
    reported = json.loads((paper / "comparison.json").read_text())["mu_i=0.2,mu_e=0.2"]["agreement"]["linear"]["all"]
    assert (reported["agree"], reported["compared"]) == (agree, compared)


def test_report_gives_a_verdict_for_every_claim(paper):
    report = (paper / "report.md").read_text()
    claims = [line for line in report.splitlines() if line.startswith("| Fig.")]
    assert len(claims) >= 6
    assert all(any(v in line for v in ("**agrees**", "**disagrees**")) for line in claims)
