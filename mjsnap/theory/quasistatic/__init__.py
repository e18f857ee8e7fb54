"""The quasi-static path past the first slip: contacts that hold or slide by Coulomb's law."""

from .insertion import InsertionEnd, InsertionTheory, insertion_theory
from .path import EventKind, QuasiStaticEvent, QuasiStaticPath, QuasiStaticState, QuasiStaticStatus, follow_quasistatic
from .system import ContactState, HalfShell

__all__ = ["ContactState", "EventKind", "HalfShell", "InsertionEnd", "InsertionTheory", "QuasiStaticEvent",
           "QuasiStaticPath", "QuasiStaticState", "QuasiStaticStatus", "follow_quasistatic", "insertion_theory"]
