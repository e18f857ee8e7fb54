"""Figures.  Every function takes results and returns a matplotlib Figure; none saves or shows."""

from .asymmetry import asymmetry_figure
from .insertion import extraction_ratio_figure, insertion_figure
from .paper import friction_force_figure
from .phase import (
           arch_phase_figure,
           elastica_phase_figure,
           friction_panels_figure,
           linear_phase_figure,
           ratio_surfaces_figure,
           sim_phase_figure,
)
from .run import force_curve_figure, run_force_figure, run_shapes_figure, shapes_figure

__all__ = ["arch_phase_figure", "asymmetry_figure", "elastica_phase_figure", "extraction_ratio_figure",
           "force_curve_figure", "friction_force_figure", "friction_panels_figure", "insertion_figure",
           "linear_phase_figure", "ratio_surfaces_figure", "run_force_figure", "run_shapes_figure", "shapes_figure",
           "sim_phase_figure"]
