"""Work on a spare core (``mjsnap.beside``): the answer is the one computed here, wherever it was computed."""

import dataclasses
import functools
import os
import subprocess
import sys
import threading
from pathlib import Path

import numpy as np
import pytest

from mjsnap.beside import Beside, spare_cores
from mjsnap.params import RunParams
from mjsnap.pipeline import theory_at
from mjsnap.scenario import Friction, Opening

needs_a_spare_core = pytest.mark.skipif(spare_cores() < 1 or not hasattr(os, "fork"), reason="no spare core to fork onto")
PARENT = os.getpid()


def in_a_process_of_its_own(test):
    """Run a test that must see Beside fork where no other thread is alive.  Beside rightly does not fork beside
    another thread, and a test process that other tests shared may hold one (a pytest-xdist worker after a test
    that left a library's thread behind): the test then runs in a fresh interpreter, as it would alone."""
    @functools.wraps(test)
    def wrapper():
        if threading.active_count() == 1:
            return test()
        # imported under a name of its own (in sys.modules), so that its functions pickle to a ready child
        code = ("import importlib.util, sys\n"
                f"spec = importlib.util.spec_from_file_location('beside_tests', {str(Path(__file__))!r})\n"
                "module = sys.modules['beside_tests'] = importlib.util.module_from_spec(spec)\n"
                "spec.loader.exec_module(module)\n"
                f"module.{test.__name__}.__wrapped__()\n")
        done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
        assert done.returncode == 0, done.stderr
    return wrapper


def _pid_and_square(x):
    return os.getpid(), x * x


def _refuse(x):
    raise ValueError(f"no {x}")


def _die_in_a_child(x):
    if os.getpid() != PARENT:
        os._exit(3)   # a child killed before it answers
    return x + 1


@needs_a_spare_core
@in_a_process_of_its_own
def test_the_work_runs_in_another_process_and_its_value_comes_back():
    beside = Beside(_pid_and_square, 7)
    assert beside.forked
    pid, value = beside.result()
    assert value == 49 and pid != os.getpid()


@needs_a_spare_core
def test_an_exception_in_the_child_is_raised_by_result():
    with pytest.raises(ValueError, match="no cake"):
        Beside(_refuse, "cake").result()


@needs_a_spare_core
def test_a_child_that_dies_gets_its_work_done_here():
    assert Beside(_die_in_a_child, 41).result() == 42


def test_closed_without_asking_leaves_no_process():
    with Beside(_pid_and_square, 3) as beside:
        process = beside._process
    assert process is None or not process.is_alive()


@needs_a_spare_core
@pytest.mark.parametrize("friction", [Friction(0.2, 0.2), Friction(0.2, 5.0)])
def test_the_theory_beside_a_run_is_the_theory_computed_here(friction):
    params = RunParams.of(Opening.from_over_pi(0.6, 0.15), friction=friction)
    here, there = theory_at(params), Beside(theory_at, params).result()
    fields = [f.name for f in dataclasses.fields(here) if f.name != "path"]
    assert [getattr(here, f) for f in fields] == [getattr(there, f) for f in fields]
    assert np.array_equal(here.path.eps, there.path.eps) and np.array_equal(here.path.force, there.path.force)


PREPARED = []


def _prepare():
    PREPARED.append(os.getpid())


def _prepared_in(x):
    return PREPARED[:], os.getpid(), x


@needs_a_spare_core
@in_a_process_of_its_own
def test_a_ready_child_prepares_first_then_does_the_work_handed_to_it():
    beside = Beside.ready(_prepare)
    beside.submit(_prepared_in, "late")
    prepared, pid, value = beside.result()
    assert value == "late" and prepared == [pid] and pid != os.getpid()
    assert PREPARED == []   # the preparation ran in the child, not here


def test_without_a_spare_core_the_work_is_done_here(monkeypatch):
    import mjsnap.beside as beside_module

    monkeypatch.setattr(beside_module, "spare_cores", lambda: 0)
    beside = Beside.ready(_prepare)
    assert not beside.forked
    beside.submit(_pid_and_square, 5)
    assert beside.result() == (os.getpid(), 25)
    with pytest.raises(RuntimeError):
        beside.submit(_pid_and_square, 6)   # one piece of work each


def _hang_in_a_child(x):
    if os.getpid() != PARENT:
        import time

        time.sleep(60)
    return x * 2


@needs_a_spare_core
@in_a_process_of_its_own
def test_a_stuck_child_is_stopped_and_its_work_done_here():
    import mjsnap.beside as beside_module

    waited, beside_module.WAIT_LIMIT = beside_module.WAIT_LIMIT, 0.5
    try:
        beside = Beside(_hang_in_a_child, 21)
        process = beside._process
        assert beside.result() == 42
        assert not process.is_alive()
    finally:
        beside_module.WAIT_LIMIT = waited
