"""``mjsnap paper``: the simulations behind the paper's Figs. 2, 3a and 4, the figures, and a report.

Every simulation goes through the sweep machinery into DIR/paper.db, so the command
is resumable and its numbers can be exported like any sweep's.  The report tests
the paper's claims one by one against these simulations and says which hold.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np

from .. import plots
from ..analysis.compare import Comparison, compare, format_confusion_rows, phase_panels
from ..analysis.result import RunResult
from ..batch.grid import SweepGrid, options_id
from ..io.files import save_figure, write_json, write_text
from ..io.sweepdb import open_existing, results
from ..io.versions import versions
from ..params import RunParams
from ..scenario import CANONICAL_POINTS as CANONICAL
from ..scenario import PAPER_PHI_RANGE, PAPER_PSI_RANGE, Friction, Opening
from ..theory.elastica import follow_path
from ..theory.phase import linear_phase_map
from .thin_theory import thickness_text

FIG2_MU_I = (0.18, 0.20, 0.22)
BASE_MU = 0.2
FIG4_FRICTIONS = ((0.1, 0.3), (0.3, 0.3), (0.5, 0.3))
#: Fig. 2's caption puts folding at (Ψ̃, Φ̃) = (0.15, 0.80), against its text (physics notes, pitfall 2).
#: There the corner cannot stay pinned with μ_e = 0.2 (η_e = −1.25); the paper's corner springs hold it,
#: so the claim "a larger μ_i needs a larger ε to fold" is also tested with the corners held (μ_e = 5).
CAPTION_FOLDING = (0.15, 0.80)
HELD_MU_E = 5.0


def _axis(low: float, high: float, count: int) -> tuple[float, ...]:
    return tuple(float(round(v, 12)) for v in np.linspace(low, high, count))


@dataclass(frozen=True)
class PaperPlan:
    """Grid sizes: (Φ̃ count, Ψ̃ count) for Fig. 3a and for each Fig. 4c-e panel."""

    fig3a: tuple[int, int]
    fig4: tuple[int, int]
    template: RunParams

    @classmethod
    def default(cls, engine: str = "mujoco") -> "PaperPlan":
        return cls((22, 16), (15, 11), _template(engine))

    @classmethod
    def quick(cls, engine: str = "mujoco") -> "PaperPlan":
        return cls((5, 4), (3, 3), _template(engine))

    def grids(self) -> list[tuple[str, SweepGrid]]:
        t = self.template
        grids = [(f"Fig. 2, {psi:g}/{phi:g}", SweepGrid((phi,), (psi,), FIG2_MU_I, (BASE_MU,), t))
                 for psi, phi in CANONICAL]
        psi, phi = CAPTION_FOLDING
        grids.append(("Fig. 2, caption's folding point", SweepGrid((phi,), (psi,), FIG2_MU_I, (BASE_MU, HELD_MU_E), t)))
        grids.append(("Fig. 3a", SweepGrid(_axis(*PAPER_PHI_RANGE, self.fig3a[0]), _axis(*PAPER_PSI_RANGE, self.fig3a[1]),
                                          (BASE_MU,), (BASE_MU,), t)))
        for mu_i, mu_e in FIG4_FRICTIONS:
            grids.append((f"Fig. 4, mu {mu_i:g}/{mu_e:g}",
                          SweepGrid(_axis(*PAPER_PHI_RANGE, self.fig4[0]), _axis(*PAPER_PSI_RANGE, self.fig4[1]),
                                    (mu_i,), (mu_e,), t)))
        return grids


def _template(engine: str = "mujoco") -> RunParams:
    """The paper's runs; ``engine="quasistatic"``: the theory's path in each point's place (``engines.quasistatic``)."""
    return RunParams.of(Opening.from_over_pi(0.75, 0.15), friction=Friction(BASE_MU, BASE_MU)).with_changes(engine=engine)


# ----------------------------------------------------------------------------- figures

def _by_friction(runs: list[RunResult]) -> dict[tuple[float, float], list[RunResult]]:
    grouped: dict[tuple[float, float], list[RunResult]] = {}
    for run in runs:
        grouped.setdefault((run.params.friction.mu_i, run.params.friction.mu_e), []).append(run)
    return grouped


def _find(runs: list[RunResult], phi: float, psi: float, mu_i: float, mu_e: float) -> RunResult | None:
    for run in runs:
        op, fr = run.params.opening, run.params.friction
        coordinates = (op.phi_over_pi, op.psi_over_pi, fr.mu_i, fr.mu_e)
        if all(math.isclose(a, b, abs_tol=1e-9) for a, b in zip(coordinates, (phi, psi, mu_i, mu_e))):
            return run
    return None


def fig2_panels(runs: list[RunResult], points=tuple(zip(CANONICAL, ("folding", "pinning", "unfolding"), (BASE_MU,) * 3))
                ) -> tuple[list[dict], list[dict]]:
    """The Fig. 2 panels, and one table row per (point, μ_i); ``points``: ((Ψ̃, Φ̃), paper's mode, μ_e)."""
    panels, table = [], []
    for (psi, phi), name, mu_e in points:
        path = follow_path(Opening.from_over_pi(phi, psi), 0.3)
        curves, slope = [], None
        for mu_i in FIG2_MU_I:
            run = _find(runs, phi, psi, mu_i, mu_e)
            if run is None:
                continue
            eps, force = run.curve.eps, run.curve.force
            events = [(e.eps, e.contact, e.direction) for e in run.events]
            sliding = run.theory.quasistatic
            quasistatic = None if sliding is None else (np.array(sliding["eps"]), np.array(sliding["force"]))
            curves.append((mu_i, eps, force, events, quasistatic))
            slope = run.theory.force_slope
            first = run.first_event
            table.append({"psi": psi, "phi": phi, "paper_mode": name, "mu_i": mu_i, "mu_e": mu_e, "slope": slope,
                          "sim_mode": run.mode.value if run.mode else "diverged",
                          "eps_first_slip": run.eps_first_slip, "first_slip": first.contact if first else None,
                          "first_slip_censored": run.classification.first_slip_censored,
                          "censored": {(e.eps, e.contact) for e in run.events if e.censored},
                          "direction": first.direction if first else None, "peak_force": run.peak_force,
                          "linear_mode": run.theory.linear_mode, "elastica_onset": run.theory.elastica_eps_first_slip,
                          "elastica_slip": run.theory.elastica_slip, "events": events, "eps": eps, "force": force,
                          "quasistatic": quasistatic, "quasistatic_mode": _mode_text(run.theory.quasistatic_mode),
                          "quasistatic_events": [] if sliding is None else [
                              (e["eps"], e["contact"], e["direction"]) for e in sliding["events"] if e["kind"] == "slip"]})
        if curves:
            panels.append({"title": rf"{name}: $\Psi/\pi={psi:g}$, $\Phi/\pi={phi:g}$, $\mu_e={mu_e:g}$",
                           "slope": slope, "elastica": (path.eps, path.force), "curves": curves})
    return panels, table


CAPTION_POINTS = ((CAPTION_FOLDING, "folding (caption)", BASE_MU),
                  (CAPTION_FOLDING, "folding (caption), corners held", HELD_MU_E))


def _sim_panels(comparisons: dict[tuple[float, float], Comparison], frictions) -> list:
    return phase_panels(p for f in frictions if f in comparisons for p in comparisons[f].points)


# ----------------------------------------------------------------------------- claims

def _first(entry: dict, slip: str) -> float | None:
    """ε of the entry's first slip event of kind ``slip`` (e.g. "tip-inward"), or None."""
    where, direction = slip.split("-")
    found = [e for e, contact, d in entry["events"] if contact.startswith(where) and d == direction]
    return min(found) if found else None


def _censored(entry: dict, slip: str) -> bool:
    """Whether the entry's first event of kind ``slip`` began before slip detection did (its ε is an upper bound)."""
    where, direction = slip.split("-")
    found = sorted((e, contact) for e, contact, d in entry["events"] if contact.startswith(where) and d == direction)
    return bool(found) and found[0] in entry["censored"]


def _onset_text(entry: dict, slip: str, onset: float) -> str:
    return f"≤ {onset:.2f}" if _censored(entry, slip) else f"{onset:.3f}"


def _mode_text(mode) -> str:
    return "unresolved" if mode is None else mode.value


def _quasistatic(entry: dict) -> dict:
    """The entry's quasi-static path as an entry of its own (its eps and force), for the same measures."""
    eps, force = entry["quasistatic"] if entry["quasistatic"] is not None else (np.zeros(0), np.zeros(0))
    return {"eps": eps, "force": force}


def _late_slope(entry: dict, slope: float) -> float | None:
    """dF/dε fitted over the last third of the run, relative to the pinned linear slope."""
    eps, force = entry["eps"], entry["force"]
    if not len(eps):
        return None
    late = eps >= eps[-1] * 2 / 3
    if late.sum() < 3 or not slope:
        return None
    return float(np.polyfit(eps[late], force[late], 1)[0] / slope)


def _largest_drop(entry: dict) -> float:
    """The largest fall of F between records, relative to the peak."""
    force = entry["force"]
    return float(max(0.0, -np.min(np.diff(force))) / np.max(force)) if len(force) > 1 else 0.0


def _verdict(holds: bool | None) -> str:
    return {True: "**agrees**", False: "**disagrees**", None: "**not tested**"}[holds]


def claims(table: list[dict], comparisons: dict, pinning: list[tuple]) -> list[tuple[str, str, str]]:
    """(the paper's claim, what the simulations show, verdict)."""
    found = []
    for mode, kind, what in (("folding", "edge-inward", "the shell first slides into the hole"),
                             ("folding (caption), corners held", "tip-inward", "the tip first slips inward")):
        entries = sorted((e for e in table if e["paper_mode"] == mode), key=lambda e: e["mu_i"])
        onsets = [_first(e, kind) for e in entries]
        if len(onsets) >= 2 and all(o is not None for o in onsets):
            where = f"(Ψ̃, Φ̃) = ({entries[0]['psi']:g}, {entries[0]['phi']:g}), μ_e = {entries[0]['mu_e']:g}"
            censored = any(_censored(e, kind) for e in entries)
            shown = f"{what} at ε " + ", ".join(f"{_onset_text(e, kind, o)} (μ_i {e['mu_i']:g})"
                                                 for o, e in zip(onsets, entries))
            holds = None if censored else all(b > a for a, b in zip(onsets, onsets[1:]))
            # a slip that began before detection cannot be ordered by the simulation; the quasi-static path
            # (the reference past a slip) can order it, and the simulation's bound must agree with it
            theory = [_first({"events": e["quasistatic_events"]}, kind) for e in entries]
            if censored and all(t is not None for t in theory):
                shown += ("; a slip that began before detection (≤ 0.01) cannot be ordered, and the quasi-static path "
                          "puts it at ε " + ", ".join(f"{t:.3f}" for t in theory))
                holds = all(b > a for a, b in zip(theory, theory[1:]))
            elif censored:
                shown += "; a slip that began before detection (≤ 0.01) cannot be ordered"
            found.append((f"Fig. 2a: a larger μ_i needs a larger ε to fold; at {where}.", shown, _verdict(holds)))
    pin = [e for e in table if e["paper_mode"] == "pinning"]
    if pin:
        modes = ", ".join(f"{e['sim_mode']} (μ_i {e['mu_i']:g})" for e in pin)
        drops = max(_largest_drop(e) for e in pin)
        path_drops = max(_largest_drop(_quasistatic(e)) for e in pin)
        path_modes = ", ".join(e["quasistatic_mode"] for e in pin)
        found.append(("Fig. 2b: at (0.15, 0.75) nothing slips; F rises without abrupt drops.",
                      f"modes {modes}; largest drop between records {100 * drops:.1f} % of the peak; the quasi-static "
                      f"path with sliding contacts: {path_modes}, largest drop {100 * path_drops:.1f} %",
                      _verdict(all(e["sim_mode"] == "pinning" for e in pin))))
        found.append(("Fig. 2b: F rises without drops at (0.15, 0.75) (the force curve, whatever slides).",
                      f"simulation: largest drop {100 * drops:.1f} % of the peak; quasi-static path "
                      f"{100 * path_drops:.1f} %",
                      _verdict(drops < 0.02 and path_drops < 0.02)))
    unfold = [e for e in table if e["paper_mode"] == "unfolding"]
    if unfold:
        firsts = [_first(e, "tip-outward") for e in unfold]   # 0.0 is an onset (the slip from the start), not none
        both = [math.nan if f is None else max(f, 0.0) for f in firsts]
        both_text = ", ".join(_onset_text(e, "tip-outward", b) for e, b in zip(unfold, both))
        late = [_late_slope(e, e["slope"]) for e in unfold]
        path_late = [_late_slope(_quasistatic(e), e["slope"]) for e in unfold]
        text = ", ".join("–" if v is None else f"{100 * v:.1f} %" for v in late)
        path_text = ", ".join("–" if v is None else f"{100 * v:.1f} %" for v in path_late)
        found.append(("Fig. 2c: once both tips slip (unfolding), F stays almost constant.",
                      f"modes {', '.join(e['sim_mode'] for e in unfold)}; tips slip outward from ε "
                      f"{both_text}, yet F keeps rising to ε ≈ 0.15; over the last third "
                      f"dF/dε is {text} of the pinned linear slope (quasi-static path with sliding contacts: "
                      f"{path_text})",
                      _verdict(all(e["sim_mode"] == "unfolding" for e in unfold)
                               and all(v is not None and abs(v) < 0.05 for v in late))))
    base = comparisons.get((BASE_MU, BASE_MU))
    if base is not None:
        far = base.agreement["linear"]["away_from_boundaries"]
        every = base.agreement["linear"]["all"]
        found.append(("Fig. 3a: simulations agree with the linear theory except near the phase boundaries.",
                      f"agreement {every.text()} overall, {far.text()} farther than {base.near:g} from a boundary; "
                      f"extended rule (corner slip out of the hole as its own outcome): "
                      f"{base.agreement['linear_extended']['away_from_boundaries'].text()} away from boundaries; "
                      f"under the paper's observable (the simulation classified by its tips, corner slides out of "
                      f"the hole set aside): {base.agreement['observable']['all'].text()} overall, "
                      f"{base.agreement['observable']['away_from_boundaries'].text()} away from boundaries",
                      _verdict(far.fraction is not None and far.fraction >= 0.9)))
        large_psi = [p for p in base.points if p.psi >= 0.3]
        if large_psi:
            folds = sum(p.sim == "folding" for p in large_psi)
            found.append(("Fig. 3a: for large Ψ̃ the shell always folds.",
                          f"{folds} of {len(large_psi)} simulated points with Ψ/π ≥ 0.3 fold",
                          _verdict(folds == len(large_psi))))
    if len(pinning) >= 2:
        held = [h for _, _, _, h in pinning]
        text = "; ".join(f"μ_i {mu:g}: tips held {100 * h:.0f} % (pinned outright {100 * s:.0f} %), "
                         f"theory pins {100 * t:.0f} %" for mu, s, t, h in pinning)
        found.append(("Fig. 4c-e: pinning (tips held on the indenter) grows with μ_i.", f"share of points: {text}",
                      _verdict(all(b >= a for a, b in zip(held, held[1:])) and held[-1] > held[0])))
    return found


def _tips_held(point) -> bool:
    """No tip slip event in the whole run: the paper's "tips pinned to the indenter", corners aside."""
    return point.sim != "diverged" and not any(e["contact"].startswith("tip") for e in point.evidence["slip_events"])


def sensitivity() -> tuple[float, float]:
    """Share of the paper's (Ψ̃, Φ̃) range whose linear mode changes when μ_e, or μ_i, goes from 0.1 to 0.5."""
    psi, phi = np.linspace(*PAPER_PSI_RANGE, 101), np.linspace(*PAPER_PHI_RANGE, 101)

    def changed(a: tuple, b: tuple) -> float:
        return float(np.mean(linear_phase_map(psi, phi, *a).mode != linear_phase_map(psi, phi, *b).mode))

    return changed((0.2, 0.1), (0.2, 0.5)), changed((0.1, 0.2), (0.5, 0.2))


# ----------------------------------------------------------------------------- report

def _table(header: list[str], rows: list[list[str]]) -> list[str]:
    return ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)] + ["| " + " | ".join(r) + " |" for r in rows]


def _fmt(x, digits: str = ".3f") -> str:
    return "–" if x is None else format(x, digits)


def report_text(plan: PaperPlan, table: list[dict], comparisons: dict, found: list, pinning: list,
                sens: tuple[float, float], option: str, files: list[str]) -> str:
    n, load = plan.template.numerics, plan.template.loading
    engine = ("MuJoCo simulations" if plan.template.engine == "mujoco" else
              "The quasi-static path in each simulation's place (--engine quasistatic: inertia-free, with the strip's "
              "thickness; the numerics below are not used)")
    lines = ["# mjsnap paper: simulations against the paper's claims", "",
             f"{engine} (mjsnap {versions()['mjsnap']}, MuJoCo {versions()['mujoco']}), PETG strip "
             f"t/R = {plan.template.material.thickness / plan.template.material.radius:.4f}, N = {n.segments}, "
             f"dt = {n.timestep:g}, speed {load.speed:g} R/time unit, ε up to {load.eps_max:g}; kinetic friction "
             f"{plan.template.friction.kinetic_ratio:g} × static while sliding. Option set `{option}` of paper.db.",
             "", thickness_text(plan.template), "", "## The paper's claims", ""]
    lines += _table(["claim", "simulations", "verdict"], [[c, s, v] for c, s, v in found])
    lines += ["", f"Theory only (Fig. 4a, b): moving μ_e from 0.1 to 0.5 changes the linear mode on "
                  f"{100 * sens[0]:.0f} % of the paper's (Ψ̃, Φ̃) range; moving μ_i the same changes it on "
                  f"{100 * sens[1]:.0f} %. The paper says μ_e hardly matters and μ_i matters a lot: "
                  f"{_verdict(sens[0] < sens[1])}.", "",
              "## Fig. 2: force against indentation at the canonical points", ""]
    lines += _table(["Ψ/π", "Φ/π", "paper", "μ_i", "μ_e", "simulated mode", "first slip ε", "first slip",
                     "peak F R²/B", "linear rule", "elastica onset ε"],
                    [[f"{e['psi']:g}", f"{e['phi']:g}", e["paper_mode"], f"{e['mu_i']:g}", f"{e['mu_e']:g}", e["sim_mode"],
                      "≤ 0.01" if e["first_slip_censored"] else _fmt(e["eps_first_slip"]),
                      f"{e['first_slip'] or '–'} {e['direction'] or ''}".strip(),
                      _fmt(e["peak_force"]), e["linear_mode"],
                      _fmt(e["elastica_onset"]) + (f" ({e['elastica_slip']})" if e["elastica_slip"] else "")]
                     for e in table])
    for (mu_i, mu_e), comparison in sorted(comparisons.items()):
        lines += ["", f"## Phase diagram, μ_i = {mu_i:g}, μ_e = {mu_e:g} ({len(comparison.points)} points)", ""]
        for name, heading in (("linear", "paper's rule"), ("linear_extended", "extended rule"),
                              ("quasistatic", "quasi-static path"), ("observable", "paper's rule, seen by the tips"),
                              ("elastica", "elastica")):
            a = comparison.agreement[name]
            lines.append(f"- simulation vs {heading}: {a['all'].text()} agree; {a['away_from_boundaries'].text()} "
                         f"farther than {comparison.near:g} from a linear boundary")
        lines += ["", "Simulation (rows) against the paper's rule (columns):", "", "```"]
        lines += format_confusion_rows(comparison.linear)
        lines += ["```"]
        wrong = comparison.disagreements
        if wrong:
            lines += ["", f"Points that differ from the paper's rule ({len(wrong)}):", ""]
            lines += _table(["Ψ/π", "Φ/π", "sim", "rule", "elastica", "evidence", "distance to boundary"],
                            [[f"{p.psi:.4g}", f"{p.phi:.4g}", p.sim, p.linear, p.elastica,
                              (p.evidence["first_slip"] or p.evidence["reason"])
                              + ("; corner slid out of the hole" if p.evidence["reverse_corner_slip"] else ""),
                              f"{p.boundary_distance:.3f} ({p.nearest_boundary})"] for p in wrong])
    if pinning:
        lines += ["", "## Pinning against μ_i (Fig. 4c-e)", ""]
        lines += ["Tips held: no tip slips in the whole run (the corners may slide); pinned: nothing slips.", ""]
        lines += _table(["μ_i", "simulated, tips held", "simulated, pinned", "linear theory, pinned"],
                        [[f"{mu:g}", f"{100 * h:.0f} %", f"{100 * s:.0f} %", f"{100 * t:.0f} %"]
                         for mu, s, t, h in pinning])
    lines += ["", "## Files", ""] + [f"- `{f}`" for f in files] + [""]
    return "\n".join(lines)


def _save(folder: Path, stem: str, fig) -> list[Path]:
    """PNG to look at, PDF (vector) for a paper."""
    return [save_figure(folder / f"{stem}.{ext}", fig) for ext in ("png", "pdf")]


def write_paper(plan: PaperPlan, folder: Path, run: Callable[[SweepGrid, str], None]) -> list[Path]:
    """Run every grid (``run`` does it, e.g. a sweep into folder/paper.db), then write figures and report."""
    for label, grid in plan.grids():
        run(grid, label)
    connection = open_existing(folder / "paper.db")
    option = options_id(plan.template, versions())
    runs = results(connection, option)
    connection.close()
    grouped = _by_friction(runs)
    comparisons = {f: compare(grouped[f]) for f in ((BASE_MU, BASE_MU), *FIG4_FRICTIONS) if f in grouped}
    panels, table = fig2_panels(runs)
    caption_panels, caption_table = fig2_panels(runs, CAPTION_POINTS)
    table += caption_table
    written = [*_save(folder, "fig2_force_curves", plots.friction_force_figure(panels)),
               *_save(folder, "fig2_caption_point", plots.friction_force_figure(caption_panels))]
    if (BASE_MU, BASE_MU) in comparisons:
        written += _save(folder, "fig3a_phase_sim", plots.sim_phase_figure(
            _sim_panels(comparisons, [(BASE_MU, BASE_MU)]), title="Fig. 3a: simulations (symbols) over the linear theory"))
    fine_psi, fine_phi = np.linspace(*PAPER_PSI_RANGE, 60), np.linspace(*PAPER_PHI_RANGE, 60)
    written += _save(folder, "fig4ab_ratio_surfaces",
                     plots.ratio_surfaces_figure(linear_phase_map(fine_psi, fine_phi, BASE_MU, BASE_MU)))
    written += _save(folder, "fig4cde_friction_sim", plots.sim_phase_figure(
        _sim_panels(comparisons, FIG4_FRICTIONS), title="Fig. 4c-e: simulations over the linear theory"))
    pinning = []
    for mu_i, mu_e in FIG4_FRICTIONS:
        if (mu_i, mu_e) in comparisons:
            c = comparisons[(mu_i, mu_e)]
            pinning.append((mu_i, np.mean([p.sim == "pinning" for p in c.points]),
                            np.mean([p.linear == "pinning" for p in c.points]),
                            np.mean([_tips_held(p) for p in c.points])))
    found = claims(table, comparisons, pinning)
    written.append(write_json(folder / "comparison.json",
                              {f"mu_i={k[0]:g},mu_e={k[1]:g}": c.to_dict() for k, c in sorted(comparisons.items())}))
    names = [p.name for p in written] + ["paper.db", "report.md"]
    written.append(write_text(folder / "report.md",
                              report_text(plan, table, comparisons, found, pinning, sensitivity(), option, names)))
    return written
