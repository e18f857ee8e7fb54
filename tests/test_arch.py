"""The arch on a frictional substrate (Yoshida & Wada 2024, arXiv:2311.11504), issue 16 part 1.

References: the two-hinged circular arch's closed form (Castigliano), the published
thresholds Φ_c ≈ 142° and μ_c ≈ 0.424, and the linear theory for the simulated modes."""

import json
import math

import numpy as np
import pytest

from mjsnap.cli import main
from mjsnap.params import RunParams
from mjsnap.pipeline import run
from mjsnap.scenario import DisplacementRamp, arch_scenario
from mjsnap.theory.arch import (
    PUBLISHED_MU_C,
    PUBLISHED_PHI_C_DEG,
    THRESHOLD_MU,
    limit_eta_i,
    predict_arch,
    threshold_phi,
    two_hinged_arch_eta,
)


def test_the_hole_theory_at_a_closed_mouth_is_the_two_hinged_arch():
    """The general linear theory (the paper's, re-derived) at Ψ → 0 against an independent closed form."""
    for phi in np.linspace(0.3 * math.pi, 0.999 * math.pi, 60):
        assert limit_eta_i(phi) == pytest.approx(two_hinged_arch_eta(phi), abs=1e-9)
    assert two_hinged_arch_eta(math.pi / 2) == pytest.approx(-2 / math.pi, abs=1e-12)   # Timoshenko: H = P/π


def test_the_thresholds_are_the_published_ones():
    phi_c = math.degrees(threshold_phi())
    assert abs(phi_c - PUBLISHED_PHI_C_DEG) < 0.6          # 141.55° against "≈ 142°"
    assert limit_eta_i(math.radians(phi_c)) == pytest.approx(0.0, abs=1e-9)
    # above Φ_c, η_i grows to its limit at Φ → π: μ_c = 4/(3π) = 0.4244 against "≈ 0.424"
    assert THRESHOLD_MU == pytest.approx(PUBLISHED_MU_C, abs=5e-4)
    assert limit_eta_i(0.99999 * math.pi) == pytest.approx(THRESHOLD_MU, abs=1e-4)
    above = np.linspace(threshold_phi(), 0.9999 * math.pi, 200)
    assert np.all(np.diff([limit_eta_i(p) for p in above]) > 0)   # the largest need is the limit


def test_theory_command_for_the_arch(capsys):
    assert main(["theory", "--scenario", "arch", "--phi", "0.9", "--json"]) == 0
    record = json.loads(capsys.readouterr().out)
    assert record["mode"] == "inward" and record["eta_i"] == pytest.approx(two_hinged_arch_eta(0.9 * math.pi))
    assert main(["theory", "--scenario", "arch", "--phi", "0.9", "--mu-i", "0.5", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["mode"] == "held"


#: (Φ/π, μ): both sides of Φ_c at small μ, and μ above μ_c where the theory holds every end.
POINTS = [(0.70, 0.05), (0.76, 0.02), (0.82, 0.02), (0.90, 0.10), (0.90, 0.50), (0.97, 0.45)]


@pytest.mark.parametrize("phi, mu", POINTS)
def test_the_simulated_arch_does_what_the_linear_theory_says(phi, mu):
    params = RunParams(arch_scenario(phi, mu, loading=DisplacementRamp(eps_max=0.05)))
    result = run(params)
    expected = predict_arch(math.pi * phi, mu).mode
    assert result.to_dict()["mode"] == expected
    assert {e.contact for e in result.events} <= {"tip-left", "tip-right"}   # the indenter holds the crown


def test_run_command_for_the_arch_writes_its_summary(tmp_path, capsys):
    folder = tmp_path / "arch"
    assert main(["run", "--scenario", "arch", "--phi", "0.9", "--mu-i", "0.1", "--eps-max", "0.03", "--out",
                 str(folder), "--no-mcap", "--quiet"]) == 0
    summary = json.loads((folder / "summary.json").read_text())
    assert summary["mode"] == "inward" and summary["params"]["setup"] == "arch"
    assert main(["run", "--scenario", "arch", "--phi", "0.9", "--psi", "0.1", "--out", str(tmp_path / "x")]) == 2


def test_the_arch_ends_meet_and_do_not_pass_through_each_other():
    """Φ = 0.9π, μ = 0.1: the ends slide inward (Φ > Φ_c) until they meet at the middle (ε ≈ 0.24).  The shell
    touches itself, so the ends then press on each other, one strip thickness apart (their round caps touch),
    instead of passing through each other as they did without the self-contact.  (Pushed further, near
    ε = 0.7, one end rides over the other and the shell leaves the substrate: README.)

    The ride-over's onset, past ε ≈ 0.5, is a knife-edge: two runs whose substrates differ only in length (a
    round-off difference in the box's collision) agree to 1e-6 in F up to ε = 0.5, then the ends' closest
    approach is 0.98 t in one and 0.88 t in the other (issue 25's longer plate).  The claim is checked where it
    is made, while the ends press on each other before that."""
    params = RunParams(arch_scenario(0.9, 0.1, loading=DisplacementRamp(eps_max=0.6)))
    curve = run(params).curve
    gap = curve.tip_right[:, 0] - curve.tip_left[:, 0]
    thickness = params.material.thickness / params.material.radius
    met = gap < 1.1 * thickness
    assert met.any() and curve.eps[met].min() < 0.3                 # they met early ...
    pressing = curve.eps <= 0.5
    assert gap[pressing].min() > 0.9 * thickness                     # ... and did not overlap while pressing
    assert np.all(met[np.argmax(met):])                              # they stay together


def test_the_arch_ends_stay_on_the_plate_as_far_as_they_can_slide():
    """At (0.7, μ 0.1) the ends slide out past x = 1.42, where the old plate (0.6 R past the tips) ended and the
    force fell to zero (issue 25).  The plate now reaches past x = Φ, the half arc laid flat: no end can leave it."""
    result = run(RunParams(arch_scenario(0.7, 0.1, loading=DisplacementRamp(eps_max=0.45))))
    late = result.curve.eps > 0.32
    assert result.curve.tip_right[late, 0].max() > 1.45      # beyond where the old plate ended
    assert result.curve.force[late].min() > 0.8              # and still pushing on the plate


def test_an_arch_that_leaves_its_plate_ends_released():
    """(0.9, μ 0.1) pushed on past the ride-over (ε ≈ 0.69): the shell is off the plate, no end touches it, and
    the run ends there with status released, not completed with a zero force to eps_max."""
    result = run(RunParams(arch_scenario(0.9, 0.1, loading=DisplacementRamp(eps_max=0.9))))
    assert result.status == "released" and result.success
    assert 0.6 < result.curve.eps[-1] < 0.8                       # it stopped where it left, not at eps_max
    assert result.curve.force[result.curve.eps < 0.6].min() > 0   # pressed on until then
    assert not result.curve.active[-5:, :2].any()                 # and the ends are off the plate at the end


@pytest.mark.parametrize("phi, mu", [(0.5, 5.0), (0.6, 0.1), (0.9, 0.1), (0.75, 0.3), (0.3, 0.2)])
def test_the_arch_stiffness_is_the_two_hinged_arch(phi, mu):
    """The single-point arch's crown stiffness (``theory --scenario arch --json``'s force_slope, total load over the
    crown's deflection): the hole's linear theory at Ψ → 0, pinned or with the ends sliding by Coulomb's law,
    against the two-hinged arch's closed form (unit load on the arch released at one end: 2/(J − I1²/I2) held,
    2/(J − μ|I1|) sliding), to 1e-10; 52.79 at 90°, the issue's figure."""
    from mjsnap.theory.arch import two_hinged_arch_stiffness

    prediction = predict_arch(math.pi * phi, mu)
    record = prediction.to_dict()
    closed = two_hinged_arch_stiffness(math.pi * phi, None if prediction.mode == "held" else mu)
    assert record["force_slope"] == pytest.approx(closed, rel=1e-10)
    assert record["force_slope_closed_form"] == closed and record["k_y"] == pytest.approx(0.5 * closed, rel=1e-10)
    assert prediction.force_slope_pinned == pytest.approx(two_hinged_arch_stiffness(math.pi * phi), rel=1e-10)
    if prediction.mode == "held":
        assert record["force_slope_sliding"] is None
    if phi == 0.5:
        assert record["force_slope"] == pytest.approx(52.79, abs=0.005)
