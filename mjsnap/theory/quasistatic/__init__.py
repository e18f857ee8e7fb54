"""The quasi-static path past the first slip: contacts that hold or slide by Coulomb's law; the insertion read
off it, and the pull-out's own path (``extraction``)."""

from .extraction import ExtractionPath, ExtractionStatus, follow_extraction
from .insertion import InsertionEnd, InsertionTheory, insertion_theory
from .path import EventKind, QuasiStaticEvent, QuasiStaticPath, QuasiStaticState, QuasiStaticStatus, follow_quasistatic
from .system import ContactState, HalfShell

__all__ = ["ContactState", "EventKind", "ExtractionPath", "ExtractionStatus", "HalfShell", "InsertionEnd",
           "InsertionTheory", "QuasiStaticEvent", "QuasiStaticPath", "QuasiStaticState", "QuasiStaticStatus",
           "follow_extraction", "follow_quasistatic", "insertion_theory"]
