"""What an engine returns: the recorded curve, frames for playback, and the run's status.

Engine-neutral data (no mujoco import): the MuJoCo engine fills it, and so could
any other.  Lengths are in units of R, forces in B/R², time in √(ρA R⁴/B).
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, field, fields

import numpy as np

from ..results import dataframe
from ..scenario import ContactRole


class RunStatus(enum.StrEnum):
    COMPLETED = "completed"
    SNAPPED_IN = "snapped_in"
    #: Pushed until the snap, the shell was pressed onto the plate instead (``Obstacle.squashed``).
    SQUASHED = "squashed"
    #: Pushed until the snap, the shell came to rest held in the mouth or above it, not in the cavity.
    LODGED = "lodged"
    #: Pushed until the snap, the shell was still moving when the wait for rest ran out.
    UNSETTLED = "unsettled"
    #: The arch only: the shell left the plate (no end touches it), so nothing pushes on it any more.
    RELEASED = "released"
    DIVERGED = "diverged"


#: Arrays of a Curve that hold one column per contact role.
PER_CONTACT = ("active", "position", "arclength", "normal_force", "tangential_force", "ratio",
               "tangential_velocity", "slipping")


@dataclass(frozen=True, repr=False)
class Curve:
    """Samples at a fixed ε spacing: n samples; per-contact arrays are (n, k), one column per role.

    ``force`` is F_y R²/B on the indenter (both tips), as a load cell records it: the mean over
    the record interval, whose extremes are ``force_min`` and ``force_max``; ``ratio`` is the signed
    F_t / (μ_static F_n) (so ±1 is the static cone); ``vertices`` (n, N+1, 2) is the
    shell's centreline polygon, left tip to right tip.  A curve read back from a
    sweep database has ``eps`` and ``force`` only (the other fields are None).
    """

    eps: np.ndarray
    force: np.ndarray
    roles: tuple[ContactRole, ...] = ()
    time: np.ndarray | None = None
    force_min: np.ndarray | None = None
    force_max: np.ndarray | None = None
    tip_left: np.ndarray | None = None
    tip_right: np.ndarray | None = None
    vertices: np.ndarray | None = None
    active: np.ndarray | None = None
    position: np.ndarray | None = None
    arclength: np.ndarray | None = None
    normal_force: np.ndarray | None = None
    tangential_force: np.ndarray | None = None
    ratio: np.ndarray | None = None
    tangential_velocity: np.ndarray | None = None
    slipping: np.ndarray | None = None

    def __len__(self) -> int:
        return len(self.eps)

    def __repr__(self) -> str:
        span = f"eps {self.eps[0]:.3g}..{self.eps[-1]:.3g}" if len(self.eps) else "empty"
        return f"Curve({len(self.eps)} samples, {span}, contacts {[r.name for r in self.roles]})"

    @property
    def complete(self) -> bool:
        """Whether the per-contact records are there (not only ε and F)."""
        return self.slipping is not None

    def columns(self) -> dict[str, np.ndarray]:
        """The samples as named columns (units of R and B/R²); per contact keyed by its role."""
        columns = {"eps": self.eps, "force": self.force}
        if not self.complete:
            return columns
        columns |= {"force_min": self.force_min, "force_max": self.force_max,
                    "tip_left_x": self.tip_left[:, 0], "tip_left_y": self.tip_left[:, 1],
                    "tip_right_x": self.tip_right[:, 0], "tip_right_y": self.tip_right[:, 1]}
        for k, role in enumerate(self.roles):
            columns[f"ratio_{role.key}"] = self.ratio[:, k]
            columns[f"normal_{role.key}"] = self.normal_force[:, k]
            columns[f"tangential_{role.key}"] = self.tangential_force[:, k]
            columns[f"velocity_{role.key}"] = self.tangential_velocity[:, k]
            columns[f"arclength_{role.key}"] = self.arclength[:, k]
            columns[f"slip_{role.key}"] = self.slipping[:, k].astype(int)
        return columns

    def to_pandas(self):
        """The columns as a pandas DataFrame (pandas is the optional extra ``mjsnap[pandas]``)."""
        return dataframe(self.columns())


@dataclass(frozen=True)
class Frame:
    """The state at one instant, for playback; per-contact arrays (k,) or (k, 2) in role order."""

    time: float
    eps: float
    force: float
    vertices: np.ndarray      # (N+1, 2) centreline, left tip to right tip
    indenter_travel: float    # how far the moving obstacles have gone down since ε = 0
    active: np.ndarray
    position: np.ndarray
    normal_force: np.ndarray
    tangential_force: np.ndarray
    normal: np.ndarray        # unit in-plane normal, obstacle into shell
    tangent: np.ndarray       # unit in-plane tangent of the role's convention
    slipping: np.ndarray


@dataclass(frozen=True)
class Extraction:
    """The pull-out by the hook at the shell's middle: ``travel`` up (R) and the ``force`` it pulls with
    (B/R², up on the shell), one sample per record spacing of travel, with the shell's ``vertices``
    (n, N+1, 2) then; ``extracted``: the whole shell came out; ``energy``: the pull-out's own account
    (``engines.mujoco.energy``: the hook's work, the change of the energy held, what was dissipated, B/R);
    ``normal_force`` (n, roles): each contact role's normal force (B/R², the run's ``Curve.roles``) at the record's
    control step: which of the corners and the wall hold the shell back."""

    travel: np.ndarray
    force: np.ndarray
    vertices: np.ndarray
    extracted: bool
    message: str
    energy: dict[str, float] | None = None
    normal_force: np.ndarray | None = None


@dataclass(frozen=True)
class Insertion:
    """A run until the snap (``Scenario.until``): what came after the push.

    ``snap_eps``: the indentation at which the shell snapped in: where both tips passed the mouth
    during the push (``during_push``), or the deepest the indenter went, if it snapped in on release;
    None if it did not snap in.
    ``at_rest``: the shell then came to rest in the cavity, ``settle_time`` (time units) after the indenter
    began to withdraw (the withdrawal itself takes RETREAT / speed); ``final_vertices`` (N+1, 2) is its shape
    then.  ``energy``: the account at the end of the settling (``engines.mujoco.energy``, B/R); ``extraction``
    if the scenario pulls it out.
    """

    snap_eps: float | None
    at_rest: bool
    settle_time: float | None
    final_vertices: np.ndarray | None
    energy: dict
    extraction: Extraction | None = None
    during_push: bool = False


@dataclass(frozen=True)
class EngineRun:
    """One engine run: its recorded curve and status.  ``model_text`` is the engine's model (MJCF)."""

    curve: Curve
    status: RunStatus
    message: str
    steps: int
    wall_time: float = field(compare=False)
    model_text: str = field(repr=False, compare=False)
    #: No slip is detected before this ε (the contacts are forming): a slip in the first record after
    #: it began earlier, at an ε the run cannot tell (censored).
    slip_detected_from: float = 0.0
    #: What came after the push, for a run until the snap.
    insertion: Insertion | None = field(default=None, compare=False)


class LoadCell:
    """The indenter force as a load cell records it: each record's mean, min and max over a window of ε.

    The window is centred on the record's ε (half the record spacing either side), so the mean
    has no lag: a trailing window would put F(ε − Δ/2) at ε, 5 % low at ε = 0.02 with Δ = 0.002.
    A record is complete once the indenter has passed its window's far end (or the run has ended).
    """

    def __init__(self, half_width: float) -> None:
        self.half_width = half_width
        self.samples: list[tuple[float, float]] = []
        self.pending: list[tuple[int, float]] = []

    def expect(self, index: int, eps: float) -> None:
        self.pending.append((index, eps))

    def sample(self, eps: float, force: float) -> list[tuple[int, float, float, float]]:
        """Add a sample; returns the records it completes: (index, mean, min, max)."""
        self.samples.append((eps, force))
        done = [(i, c) for i, c in self.pending if eps >= c + self.half_width - 1e-12]
        return self._complete(done)

    def flush(self) -> list[tuple[int, float, float, float]]:
        return self._complete(list(self.pending))

    def _complete(self, done: list[tuple[int, float]]) -> list[tuple[int, float, float, float]]:
        out = []
        for index, centre in done:
            window = [f for e, f in self.samples if abs(e - centre) <= self.half_width + 1e-12] or [self.samples[-1][1]]
            out.append((index, sum(window) / len(window), min(window), max(window)))
            self.pending.remove((index, centre))
        if self.pending:
            start = self.pending[0][1] - self.half_width - 1e-12
            self.samples = [(e, f) for e, f in self.samples if e >= start]
        return out


class CurveRecorder:
    """Collects samples and freezes them into a Curve."""

    def __init__(self, roles: tuple[ContactRole, ...]) -> None:
        self.roles = roles
        self.rows: dict[str, list] = {f.name: [] for f in fields(Curve) if f.name != "roles"}

    def __len__(self) -> int:
        return len(self.rows["eps"])

    def add(self, **values) -> None:
        for key, value in values.items():
            self.rows[key].append(value)

    def set_force(self, records: list[tuple[int, float, float, float]]) -> None:
        """Fill in the load cell's completed records."""
        for index, mean, low, high in records:
            self.rows["force"][index], self.rows["force_min"][index], self.rows["force_max"][index] = mean, low, high

    def freeze(self) -> Curve:
        arrays = {k: np.array(v, dtype=bool if k in ("active", "slipping") else float) for k, v in self.rows.items()}
        if not len(self):   # a run that failed before its first record: empty arrays of the usual ranks
            k = len(self.roles)
            shapes = {name: (0, k) for name in PER_CONTACT} | {"position": (0, k, 2), "tip_left": (0, 2),
                                                                "tip_right": (0, 2), "vertices": (0, 0, 2)}
            arrays |= {name: np.zeros(shape, dtype=arrays[name].dtype) for name, shape in shapes.items()}
        return Curve(roles=self.roles, **arrays)
