"""The public Python API as a notebook user meets it: keyword-only, validated, typed results."""

import json
import re
import sys
from pathlib import Path

import numpy as np
import pytest

import mjsnap
from mjsnap.errors import InputError
from mjsnap.scenario import Mode
from mjsnap.theory.linear import linear_response

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def short_run():
    return mjsnap.run(phi=0.75, psi=0.15, eps_max=0.05)


def test_theory_takes_phi_and_psi_by_name_in_either_order():
    """The old trap: predict(psi, phi) took Ψ first.  By name the order cannot be wrong."""
    reference = linear_response(0.15 * np.pi, 0.75 * np.pi)   # Ψ = 0.15π, Φ = 0.75π, straight from the closed form
    for prediction in (mjsnap.linear(phi=0.75, psi=0.15), mjsnap.linear(psi=0.15, phi=0.75),
                       mjsnap.linear(phi="135deg", psi="27deg")):
        assert prediction.eta_e == pytest.approx(float(reference.eta_e), rel=1e-12)
        assert prediction.k_y == pytest.approx(float(reference.k_y), rel=1e-12)
    assert round(mjsnap.linear(phi=0.75, psi=0.15).eta_e, 4) == -1.1631   # the number


@pytest.mark.parametrize("call", [
    lambda: mjsnap.linear(0.75, 0.15),
    lambda: mjsnap.elastica(0.75, 0.15),
    lambda: mjsnap.run(0.75, 0.15),
    lambda: mjsnap.run_params(0.75, 0.15),
    lambda: mjsnap.sweep(0.75, 0.15, db="x.db"),
])
def test_angles_passed_positionally_are_a_type_error(call):
    with pytest.raises(TypeError):
        call()


@pytest.mark.parametrize("kwargs, parameter", [
    (dict(phi=0.15, psi=0.75), "psi"), (dict(phi=1.2, psi=0.1), "phi"), (dict(phi="lots", psi=0.1), "phi"),
    (dict(phi=0.75, psi=0.15, mu_i=-1.0), "mu_i"), (dict(phi=0.75, psi=0.15, mu_e=float("nan")), "mu_e"),
])
def test_bad_values_raise_the_documented_error_naming_the_parameter(kwargs, parameter):
    with pytest.raises(InputError) as error:
        mjsnap.linear(**kwargs)
    assert error.value.parameter == parameter and "is not allowed" in str(error.value)


def test_elastica_at_small_eps_tends_to_the_linear_slope():
    """F/ε → dF/dε of the linear theory as ε → 0, with an error linear in ε (the next order)."""
    prediction = mjsnap.elastica(phi=0.75, psi=0.15, eps_max=4e-4, points=3)
    slope = mjsnap.linear(phi=0.75, psi=0.15).force_slope
    error = prediction.path.force[1:] / prediction.path.eps[1:] / slope - 1
    assert abs(error[0]) < 1e-3 and error[1] / error[0] == pytest.approx(2.0, rel=0.05)
    assert json.loads(json.dumps(prediction.to_dict()))["status"] == "complete"


def test_run_result_is_typed_short_and_serialisable(short_run):
    r = short_run
    assert r.success and r.status == "completed" and r.mode is Mode.EDGE_OUTWARD   # linear η_e = −1.16 < −μ_e
    assert str(r.mode) == "edge-outward"
    assert len(r.curve.eps) == len(r.curve.force) == 26 and r.curve.eps[-1] == pytest.approx(0.05)
    assert len(repr(r)) < 300 and len(repr(r.curve)) < 200
    record = json.loads(json.dumps(r.to_dict(), allow_nan=False))
    assert record["mode"] == "edge-outward" and record["theory"]["linear_mode"] == "pinning"
    with pytest.raises(AttributeError):
        r.message = "changed"   # frozen


def test_a_result_read_back_from_its_record_says_the_same(short_run):
    back = mjsnap.RunResult.from_dict(json.loads(json.dumps(short_run.to_dict())), short_run.curve)
    assert back.to_dict() == short_run.to_dict()


def test_curve_to_pandas_has_the_csv_columns(short_run):
    pandas = pytest.importorskip("pandas")
    frame = short_run.curve.to_pandas()
    assert isinstance(frame, pandas.DataFrame) and len(frame) == 26
    assert {"eps", "force", "ratio_tip_left", "slip_edge_right"} <= set(frame.columns)
    assert np.array_equal(frame["force"].to_numpy(), short_run.curve.force)


def test_without_pandas_to_pandas_says_how_to_get_it(short_run, monkeypatch):
    monkeypatch.setitem(sys.modules, "pandas", None)   # import pandas now raises ImportError
    with pytest.raises(ImportError, match=r"mjsnap\[pandas\]"):
        short_run.curve.to_pandas()
    assert set(short_run.curve.columns()) >= {"eps", "force"}   # the same table, as numpy arrays


def test_sweep_load_and_compare_from_python(tmp_path):
    db = tmp_path / "s.db"
    report = mjsnap.sweep(phi=[0.6, 0.9], psi=0.15, mu_i=0.2, mu_e=0.2, db=db, eps_max=0.03)
    assert report.outcome.ran == 2 and not report.outcome.failures
    stored = mjsnap.load_sweep(db)
    assert len(stored) == 2 and all(isinstance(r, mjsnap.RunResult) for r in stored.results)
    comparison = mjsnap.compare(stored)
    assert comparison.to_dict() == mjsnap.compare(db).to_dict()   # a path or the loaded results: the same
    fresh = mjsnap.run(phi=0.6, psi=0.15, eps_max=0.03)
    again = next(r for r in stored.results if r.params.opening.phi_over_pi == pytest.approx(0.6))
    assert again.mode == fresh.mode and np.array_equal(again.curve.force, fresh.curve.force)
    pytest.importorskip("pandas")
    assert list(stored.to_pandas()["phi"]) == [0.6, 0.9]


def test_the_readme_python_example_runs(tmp_path, monkeypatch):
    text = (ROOT / "README.md").read_text()
    section = text.split("## Python API", 1)[1]
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    monkeypatch.chdir(tmp_path)
    exec(compile(code, "README.md", "exec"), {})


def test_the_new_scenarios_from_python():
    """The arch and per-side friction as a notebook user reaches them, against the theory."""
    import math

    from mjsnap.theory.arch import two_hinged_arch_eta

    arch = mjsnap.arch(phi=0.9, mu=0.1)
    assert arch.eta_i == pytest.approx(two_hinged_arch_eta(0.9 * math.pi)) and arch.mode == "inward"
    assert mjsnap.run(phi=0.9, scenario="arch", mu_i=0.1, eps_max=0.03).to_dict()["mode"] == arch.mode
    sided = mjsnap.run(phi=0.6, psi=0.15, mu_e=10, sides={"mu_i_left": 0.1, "mu_i_right": 0.3}, eps_max=0.05)
    assert sided.first_event.contact == "tip-left" and sided.sides["tip_right"] == "held"
    for kwargs, parameter in (({"phi": 0.9, "psi": 0.1, "scenario": "arch"}, "psi"),
                              ({"phi": 0.9, "scenario": "ring"}, "scenario"),
                              ({"phi": 0.6, "psi": 0.15, "sides": {"mu_i_middle": 0.1}}, "sides"),
                              ({"phi": 0.6}, "psi")):
        with pytest.raises(InputError) as refused:
            mjsnap.run_params(**kwargs)
        assert refused.value.parameter == parameter


def test_the_linear_theory_is_a_plain_function_and_the_callable_package_is_deprecated():
    """``help(mjsnap.linear)`` shows its parameters (the callable module's help showed the package's docstring);
    ``mjsnap.theory(...)`` still works for a release, with a DeprecationWarning naming its successor."""
    import inspect
    import pydoc

    assert list(inspect.signature(mjsnap.linear).parameters) == ["phi", "psi", "mu_i", "mu_e", "material", "corner_radius"]
    assert "mu_e" in pydoc.render_doc(mjsnap.linear) and "LinearPrediction" in pydoc.render_doc(mjsnap.linear)
    with pytest.warns(DeprecationWarning, match="mjsnap.linear"):
        old = mjsnap.theory(phi=0.75, psi=0.15)
    assert old == mjsnap.linear(phi=0.75, psi=0.15)
    from mjsnap.theory.linear import predict  # the layer's modules are where they were

    assert callable(predict)
