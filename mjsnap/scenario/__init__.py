"""The scenario layer: what is simulated (shell, obstacles, loading, friction, contact roles, modes).

It knows nothing of any engine and is shared by the theory, the engines and the analysis.
"""

from .friction import Friction
from .loading import DisplacementRamp, Loading
from .modes import MODE_OF_SLIP, Direction, Mode, Slip
from .obstacles import Circle, FlatIndenter, HoleCavity, HoleCorners, Obstacle, Primitive, Rod, Scene, ShellSurface, Slab, Wall
from .roles import ContactKind, ContactRole, Side, Tangent
from .scenario import ARCH_INDENTER_MU, ARCH_INDENTER_PSI, SETUPS, Scenario, arch_scenario
from .shell import CANONICAL_POINTS, PAPER_PHI_RANGE, PAPER_PSI_RANGE, Material, Opening

__all__ = [
    "CANONICAL_POINTS", "MODE_OF_SLIP", "PAPER_PHI_RANGE", "PAPER_PSI_RANGE", "Circle", "ContactKind", "ContactRole", "Direction",
    "DisplacementRamp", "FlatIndenter", "Friction", "HoleCavity", "HoleCorners", "Loading", "Material", "Mode", "Obstacle",
    "Opening", "Primitive", "Rod", "Scenario", "Scene", "ShellSurface", "Side", "Slab", "Slip", "Tangent", "Wall",
    "ARCH_INDENTER_MU", "ARCH_INDENTER_PSI", "SETUPS", "arch_scenario",
]
