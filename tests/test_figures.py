"""Figures fit for a paper: every text inside the canvas, legends off the data, no file paths
or implementation notes in the text, and mathtext for symbols.

Each figure is rendered with matplotlib's Agg backend and its artists' extents are measured
in the rendered canvas: what matplotlib itself reports as drawn.
"""

import re

import numpy as np
import pytest
from matplotlib.axis import Axis
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.legend import Legend
from matplotlib.text import Text

from mjsnap import plots
from mjsnap.analysis.compare import compare, phase_panels
from mjsnap.params import RunParams
from mjsnap.pipeline import run, scene
from mjsnap.plots.asymmetry import OFFSET_AXES
from mjsnap.scenario import DisplacementRamp, Opening
from mjsnap.studies.arch import arch_figure
from mjsnap.theory.phase import elastica_phase_map, linear_phase_map


@pytest.fixture(scope="module")
def results():
    short = DisplacementRamp(eps_max=0.06)
    return [run(RunParams.of(Opening.from_over_pi(phi, psi), loading=short)) for phi, psi in ((0.6, 0.15), (0.9, 0.35))]


def _figures(results):
    base = linear_phase_map(np.linspace(0.1, 0.35, 40), np.linspace(0.55, 0.9, 40), 0.2, 0.2)
    nonlinear = elastica_phase_map(np.linspace(0.1, 0.35, 4), np.linspace(0.55, 0.9, 4), 0.2, 0.2, 0.1)
    first = results[0]
    panel = {"title": r"folding: $\Psi/\pi=0.15$, $\Phi/\pi=0.6$, $\mu_e=0.2$", "slope": first.theory.force_slope,
             "elastica": None,
             "curves": [(mu, r.curve.eps, r.curve.force, [(e.eps, e.contact, e.direction) for e in r.events], None)
                        for mu, r in zip((0.1, 0.3), results)]}
    return {
        "force": plots.run_force_figure(first),
        "shapes": plots.run_shapes_figure(first, scene(first.params)),
        "fig2": plots.friction_force_figure([panel, panel]),
        "fig3a": plots.linear_phase_figure(base),
        "fig4ab": plots.ratio_surfaces_figure(linear_phase_map(np.linspace(0.1, 0.35, 20),
                                                               np.linspace(0.55, 0.9, 20), 0.2, 0.2)),
        "fig4cde": plots.friction_panels_figure([base, base, base]),
        "elastica": plots.elastica_phase_figure(nonlinear, base),
        "sim_phase": plots.sim_phase_figure(phase_panels(compare(results).points), title="simulated modes"),
        "asymmetry": plots.asymmetry_figure([(0.1, 0.3, "outward", "held", False), (0.3, 0.1, "held", "outward", True),
                                             (0.1, 0.1, "outward", "outward", False), (0.3, 0.3, "held", "held", False)],
                                            title=r"$\Phi/\pi=0.6$"),
        "asymmetry_offset": plots.asymmetry_figure([(-0.05, 0.2, "held", "outward", False),
                                                    (0.05, -0.2, "outward", "held", True), (0.0, 0.0, "held", "held", False)],
                                                   title=r"$\Phi/\pi=0.6$", axes=OFFSET_AXES),
        "extraction_ratio": plots.extraction_ratio_figure([(0.3, 0.1, 0.17, True, 0.13), (0.3, 0.3, 0.07, True, 0.09),
                                                           (0.35, 0.1, 0.49, True, 0.52), (0.35, 0.3, 2.5, False, None),
                                                           (0.3, 0.4, 0.15, True, 0.12, 0.36)]),
        "arch": arch_figure([(0.7, 0.05, "outward"), (0.9, 0.1, "inward"), (0.9, 0.5, "held")]),
    }


def _texts(fig):
    """Titles, labels, legend entries and annotations.  Tick labels are left to the tight bbox: an axis
    keeps labels for ticks beyond its limits that it does not draw."""
    ticks = {id(t) for axis in fig.findobj(Axis) for t in axis.get_ticklabels(which="both") + [axis.get_offset_text()]}
    return [t for t in fig.findobj(Text) if t.get_visible() and t.get_text().strip() and id(t) not in ticks]


def test_every_figure_keeps_its_text_inside_the_canvas_and_its_legends_off_the_data(results):
    for name, fig in _figures(results).items():
        FigureCanvasAgg(fig)
        fig.canvas.draw()
        renderer = fig.canvas.get_renderer()
        canvas = fig.bbox
        for text in _texts(fig):
            box = text.get_window_extent(renderer)
            inside = (box.x0 >= canvas.x0 - 1 and box.y0 >= canvas.y0 - 1 and box.x1 <= canvas.x1 + 1
                      and box.y1 <= canvas.y1 + 1)
            assert inside, f"{name}: {text.get_text()!r} at {box.bounds} is outside the canvas {canvas.bounds}"
            words = text.get_text()
            assert "clipped" not in words and ".db" not in words, f"{name}: {words!r}"
            assert not re.search(r"(?<!\\)\bmu_|μ_", words), f"{name}: {words!r} (mathtext: $\\mu_e$)"
        tight = fig.get_tightbbox(renderer)
        assert tight.x0 >= -0.02 and tight.y0 >= -0.02, name
        assert tight.x1 <= fig.get_figwidth() + 0.02 and tight.y1 <= fig.get_figheight() + 0.02, name
        flat_axes = [ax for ax in fig.axes if ax.name == "rectangular" and ax.get_label() != "<colorbar>"]
        for legend in fig.findobj(Legend):
            box = legend.get_window_extent(renderer)
            for ax in flat_axes:
                assert not box.overlaps(ax.get_window_extent(renderer)), f"{name}: a legend covers an axes"


def test_the_force_figure_marks_each_contacts_first_slip_and_ticks_every_slip(results):
    from matplotlib.lines import Line2D

    first = results[0]
    fig = plots.run_force_figure(first)
    ax = fig.axes[0]
    firsts = [line for line in ax.get_lines() if str(line.get_label()).startswith("first slip")]
    contacts = {e.contact for e in first.events}
    assert len(firsts) == len(contacts) >= 1
    by_point: dict = {}
    for line in firsts:   # first slips on the same point (left and right at once) get shapes of their own
        by_point.setdefault((float(line.get_xdata()[0]), float(line.get_ydata()[0])), []).append(line.get_marker())
    assert all(len(set(markers)) == len(markers) for markers in by_point.values())
    ticks = [line for line in ax.get_lines() if isinstance(line, Line2D) and len(line.get_xdata()) == 2
             and list(line.get_ydata()) == [0.0, 0.035]]
    assert len(ticks) == len(first.events)


def test_the_shapes_figure_shows_the_pins(results):
    first = results[0]
    fig = plots.run_shapes_figure(first, scene(first.params))
    FigureCanvasAgg(fig)
    fig.canvas.draw()
    ax = fig.axes[0]
    markers = [line for line in ax.get_lines() if line.get_marker() == "o"]
    assert markers and markers[0].get_markersize() >= 4      # a pin is drawn at least 4 points wide


def test_the_simulated_phase_legend_lists_every_mode_any_panel_shows():
    """Fig. 4c-e: a mode simulated in one panel only is in the legend (it was taken from the last panel), and
    the symbols are not cut at the axes' edges."""
    from matplotlib.collections import PathCollection

    from mjsnap.analysis.compare import PointComparison

    base = linear_phase_map(np.linspace(0.1, 0.35, 10), np.linspace(0.55, 0.9, 10), 0.2, 0.2)
    def point(mode: str, psi: float) -> PointComparison:
        return PointComparison(phi=0.9, psi=psi, mu_i=0.2, mu_e=0.2, sim=mode, linear="folding",
                               linear_extended="folding", elastica="folding", quasistatic="folding", observable=mode,
                               boundary_distance=0.1, nearest_boundary="", evidence={})

    panels = [(base, [point("unfolding", 0.35)]), (base, [point("folding", 0.1)])]   # corners of the grid
    fig = plots.sim_phase_figure(panels)
    labels = [t.get_text() for legend in fig.findobj(Legend) for t in legend.get_texts()]
    assert "simulation: unfolding" in labels and "simulation: folding" in labels
    symbols = [c for ax in fig.axes for c in ax.collections if isinstance(c, PathCollection)]
    assert symbols and not any(c.get_clip_on() for c in symbols)


def test_the_ratio_surfaces_z_label_reads_upright():
    fig = plots.ratio_surfaces_figure(linear_phase_map(np.linspace(0.1, 0.35, 8), np.linspace(0.55, 0.9, 8), 0.2, 0.2))
    FigureCanvasAgg(fig)
    fig.canvas.draw()
    for ax in fig.axes:
        assert ax.zaxis.label.get_rotation() == 90   # as drawn: reading upward, whatever the view


def test_a_band_too_thin_to_see_is_not_drawn_nor_in_the_legend():
    eps = np.linspace(0, 0.3, 151)
    force = eps.copy()
    low, high = force.copy(), force.copy()
    high[10] += 0.05                                   # one wide record in 151: a sliver
    thin = plots.force_curve_figure(eps, force, [], band=(low, high))
    high[10:40] += 0.05                                # 30 records: a band one sees
    wide = plots.force_curve_figure(eps, force, [], band=(low, high))
    def entries(fig):
        return [t.get_text() for legend in fig.findobj(Legend) for t in legend.get_texts()]
    assert "min–max in each record" not in entries(thin) and "min–max in each record" in entries(wide)


def test_a_cavity_runs_shapes_draw_the_cavity_wall():
    params = RunParams.of(Opening.from_over_pi(0.6, 0.35), until="snap", cavity_radius=1.0)
    placed = scene(params)
    vertices = np.zeros((1, params.numerics.segments + 1, 2))
    fig = plots.shapes_figure(vertices, np.zeros(1), placed)
    walls = [line for line in fig.axes[0].get_lines() if line.get_color() == "0.15"]
    assert len(walls) == sum(p.role.kind == "wall" for p in placed.fixed)
    assert any(line.get_label() == "cavity wall" for line in walls)
