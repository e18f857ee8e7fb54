"""The API's bad input (issue 28, item 14), as a table like the command line's (test_bad_input.py): each call
raises an ``InputError`` naming the parameter at fault, never a TypeError or AttributeError from deep inside."""

import numpy as np
import pytest

import mjsnap
from mjsnap.errors import InputError

CASES = [
    ("offset=None", lambda: mjsnap.run_params(phi=0.75, psi=0.15, offset=None), "offset"),
    ("corner_radius=None", lambda: mjsnap.run_params(phi=0.75, psi=0.15, corner_radius=None), "corner_radius"),
    ("cavity_radius='1'", lambda: mjsnap.run_params(phi=0.6, psi=0.35, until="snap", cavity_radius="1"), "cavity_radius"),
    ("material=dict", lambda: mjsnap.run_params(phi=0.75, psi=0.15, material={"thickness": 1e-3}), "material"),
    ("material={}", lambda: mjsnap.run_params(phi=0.75, psi=0.15, material={}), "material"),
    ("eps_max='a'", lambda: mjsnap.run_params(phi=0.75, psi=0.15, eps_max="a"), "eps_max"),
    ("speed='fast'", lambda: mjsnap.run_params(phi=0.75, psi=0.15, speed="fast"), "speed"),
    ("timestep=1e-12", lambda: mjsnap.run_params(phi=0.75, psi=0.15, timestep=1e-12), "timestep"),
    ("facets=2", lambda: mjsnap.run_params(phi=0.75, psi=0.15, facets=2), "facets"),
    ("facets=True", lambda: mjsnap.run_params(phi=0.75, psi=0.15, facets=True), "facets"),
    ("mu_i='0.2'", lambda: mjsnap.run_params(phi=0.75, psi=0.15, mu_i="0.2"), "mu_i"),
    ("mu_i=True", lambda: mjsnap.run_params(phi=0.75, psi=0.15, mu_i=True), "mu_i"),
    ("phi=[0.75]", lambda: mjsnap.run_params(phi=[0.75], psi=0.15), "phi"),
    ("phi=array", lambda: mjsnap.run_params(phi=np.array([0.75]), psi=0.15), "phi"),
    ("out=5", lambda: mjsnap.run(phi=0.75, psi=0.15, eps_max=0.01, out=5), "out"),
    ("quasistatic eps_max='x'", lambda: mjsnap.quasistatic(phi=0.75, psi=0.15, eps_max="x"), "eps_max"),
    ("sweep db=None", lambda: mjsnap.sweep(phi=0.75, psi=0.15, db=None), "db"),
    ("sweep phi with a bad unit", lambda: mjsnap.sweep(phi=["135deg", "x"], psi=0.15, db="unused.db"), "phi"),
    ("sweep mu_i=object", lambda: mjsnap.sweep(phi=0.75, psi=0.15, mu_i=object(), db="unused.db"), "mu_i"),
    ("sweep material=dict", lambda: mjsnap.sweep(phi=0.75, psi=0.15, db="unused.db", material={}), "material"),
    ("linear material=dict", lambda: mjsnap.linear(phi=0.75, psi=0.15, material={"thickness": 1e-3}), "material"),
    ("elastica corner_radius=-1", lambda: mjsnap.elastica(phi=0.75, psi=0.15, material=mjsnap.Material(),
                                                          corner_radius=-1), "corner_radius"),
    ("arch sides mu_e_left", lambda: mjsnap.run_params(scenario="arch", phi=0.9, sides={"mu_e_left": 0.3}), "sides"),
    ("arch sides mu_i_left=-1", lambda: mjsnap.run_params(scenario="arch", phi=0.9, sides={"mu_i_left": -1}),
     "mu_i_left"),
    ("load_sweep(5)", lambda: mjsnap.load_sweep(5), "db"),
    ("compare([1, 2, 3])", lambda: mjsnap.compare([1, 2, 3]), "results"),
    ("compare(None)", lambda: mjsnap.compare(None), "results"),
]


@pytest.mark.parametrize("label, call, parameter", CASES, ids=[c[0] for c in CASES])
def test_bad_api_input_names_its_parameter(label, call, parameter, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)    # nothing may be written, and nothing is: a refused sweep leaves no database
    with pytest.raises(InputError) as refused:
        call()
    assert refused.value.parameter == parameter, str(refused.value)
    assert "is not allowed" in str(refused.value) and "\n" not in str(refused.value)
    assert not (tmp_path / "unused.db").exists()


def test_a_sweep_takes_angles_with_units_in_a_list():
    """The grid's entries are angles as one point's are: "135deg" is Φ/π = 0.75."""
    from mjsnap.api_inputs import _axis

    assert _axis(["135deg", 0.8], "phi") == (0.75, 0.8)
