"""The one result pattern (issue 26, ``mjsnap.results``): every result of the API has ``status``, ``message``,
``success`` and ``to_dict()``; every result with arrays has ``columns()`` and ``to_pandas()`` (units in
``attrs``), the same numbers ``to_dict()`` gives; ``success`` is False only where the computation failed."""

import warnings

import numpy as np
import pytest

import mjsnap


@pytest.fixture(scope="module")
def results():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return {
            "linear": mjsnap.linear(phi=0.75, psi=0.15),
            "arch": mjsnap.arch(phi=0.8),
            "elastica": mjsnap.elastica(phi=0.75, psi=0.15, eps_max=0.05, points=5),
            "quasistatic": mjsnap.quasistatic(phi=0.6, psi=0.15, eps_max=0.05),
            "extraction": mjsnap.quasistatic(phi=0.6, psi=0.35, until="extract"),
            "run": mjsnap.run(phi=0.75, psi=0.15, eps_max=0.02),
        }


@pytest.mark.parametrize("name", ["linear", "arch", "elastica", "quasistatic", "extraction", "run"])
def test_every_result_says_its_status_message_and_success(results, name):
    result = results[name]
    assert isinstance(str(result.status), str) and str(result.status)
    assert isinstance(result.message, str) and result.message
    assert result.success is True
    assert isinstance(result.to_dict(), dict)


@pytest.mark.parametrize("name, first", [("elastica", "eps"), ("quasistatic", "eps"), ("extraction", "travel"),
                                         ("run", "eps")])
def test_results_with_arrays_give_columns_and_a_dataframe_with_units(results, name, first):
    pytest.importorskip("pandas")
    result = results[name]
    columns = result.columns()
    frame = result.to_pandas()
    assert list(frame.columns) == list(columns) and len(frame) == len(columns[first]) > 1
    assert frame.attrs["units"][first] and frame.attrs["units"]["force"]
    record = result.to_dict()
    reference = record.get(first, record.get("curve", {}).get(first)) if name != "run" else None
    if reference is not None:   # the same numbers to_dict() gives
        assert np.array_equal(np.asarray(reference, float), frame[first].to_numpy())


def test_success_is_false_where_the_computation_failed():
    """A pull-out the model cannot start (a cavity narrower than R) is not a success; its message says why."""
    path = mjsnap.quasistatic(phi=0.6, psi=0.35, until="extract", cavity_radius=0.9)
    assert path.status == "not_modelled" and path.success is False and "cavity" in path.message


def test_sweep_rows_say_when_the_first_slip_is_censored(tmp_path):
    """A first slip before detection (ε ≤ 0.01) has no eps_first_slip to give: the row says it was censored, so
    that None there never reads as "nothing slipped"."""
    mjsnap.sweep(phi="0.6,0.75", psi=0.15, db=tmp_path / "s.db", eps_max=0.05, progress=False)
    rows = mjsnap.load_sweep(tmp_path / "s.db").rows()
    assert len(rows) == 2
    for row in rows:
        assert isinstance(row["first_slip_censored"], bool)
        if row["first_slip_censored"]:
            assert row["eps_first_slip"] is None and row["first_slip_contact"] is not None
        elif row["eps_first_slip"] is None:
            assert row["first_slip_contact"] is None                  # nothing slipped
    assert any(row["first_slip_censored"] for row in rows)   # (0.6, 0.15): the tips slide out at once
