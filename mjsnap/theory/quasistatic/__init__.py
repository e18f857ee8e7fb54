"""The quasi-static path past the first slip: contacts that hold or slide by Coulomb's law; the insertion read
off it, the pull-out's own path (``extraction``), and the lock a tip left behind at its snap comes to (``lock``)."""

from .extraction import ExtractionPath, ExtractionStatus, follow_extraction
from .insertion import InsertionEnd, InsertionTheory, insertion_theory
from .lock import LockPath, LockStatus, follow_lock
from .path import EventKind, QuasiStaticEvent, QuasiStaticPath, QuasiStaticState, QuasiStaticStatus, follow_quasistatic
from .system import ContactState, HalfShell

__all__ = ["ContactState", "EventKind", "ExtractionPath", "ExtractionStatus", "HalfShell", "InsertionEnd",
           "InsertionTheory", "LockPath", "LockStatus", "QuasiStaticEvent", "QuasiStaticPath", "QuasiStaticState",
           "QuasiStaticStatus", "follow_extraction", "follow_lock", "follow_quasistatic", "insertion_theory"]
