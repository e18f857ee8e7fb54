"""The one result pattern (issue 26), as scipy's ``OptimizeResult``: every result of the API says ``status`` (a
short word), ``message`` (a sentence) and ``success`` (False only where the computation itself failed: a run
that diverged, a path Newton could not follow, a state the model leaves out; a contact that is lost or a shell
that snaps is a result, and a success), and gives ``to_dict()`` for JSON.  A result with arrays also gives
``columns()`` (name → 1-D numpy array) and ``to_pandas()``: the same table, its units in
``DataFrame.attrs["units"]``.  Engine-free: the theory's results use it as the simulation's do.
"""

from __future__ import annotations

import numpy as np


def dataframe(columns: dict, units: dict[str, str] | None = None):
    """A pandas DataFrame of ``columns`` (units, where given, in ``attrs["units"]``); ImportError saying how to
    get pandas if it is missing."""
    try:
        import pandas
    except ImportError:
        raise ImportError("to_pandas() needs pandas, an optional extra: pip install 'mjsnap[pandas]' "
                          "(without it, .columns() gives the same table as a dict of numpy arrays)") from None
    frame = pandas.DataFrame(columns)
    if units:
        frame.attrs["units"] = {name: unit for name, unit in units.items() if name in frame.columns}
    return frame


class Tabular:
    """A result with arrays: ``columns()`` (subclasses define it) and ``to_pandas()`` with ``UNITS``."""

    UNITS: dict[str, str] = {}

    def columns(self) -> dict[str, np.ndarray]:   # pragma: no cover - every subclass defines it
        raise NotImplementedError

    def to_pandas(self):
        """``columns()`` as a pandas DataFrame (pandas is the optional extra ``mjsnap[pandas]``)."""
        return dataframe(self.columns(), self.UNITS)


class ClosedForm:
    """A result computed in closed form: it cannot fail."""

    status = "closed_form"
    success = True

    @property
    def message(self) -> str:
        return f"{type(self).__name__}: the closed form at this point"
