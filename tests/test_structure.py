"""The package's shape: one-way layers, no import cycles, small modules, and seams that take a new obstacle."""

import ast
import json
from dataclasses import dataclass
from pathlib import Path

import pytest

import mjsnap
from mjsnap.params import RunParams
from mjsnap.pipeline import run
from mjsnap.scenario import Circle, ContactKind, ContactRole, Obstacle, Opening, Scenario, Side, Tangent

PACKAGE = Path(mjsnap.__file__).parent
MODULES = sorted(PACKAGE.rglob("*.py"))


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _top_level_imports(path: Path) -> set[str]:
    """mjsnap modules imported at module level (imports inside functions run later and make no cycle)."""
    name = _module_name(path)
    package = name if path.name == "__init__.py" else name.rsplit(".", 1)[0]
    found = set()
    for node in ast.parse(path.read_text()).body:
        if isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                parent = package.split(".")
                parent = parent[: len(parent) - node.level + 1]
                base = ".".join(parent + ([base] if base else []))
            if base.startswith("mjsnap"):
                found.add(base)
                found.update(f"{base}.{a.name}" for a in node.names)
        elif isinstance(node, ast.Import):
            found.update(a.name for a in node.names if a.name.startswith("mjsnap"))
    known = {_module_name(p) for p in MODULES}
    return {m for m in found if m in known and m != name}


def test_no_import_cycle():
    graph = {_module_name(p): _top_level_imports(p) for p in MODULES}
    state: dict[str, int] = {}

    def visit(node, trail):
        state[node] = 1
        for nxt in graph.get(node, ()):
            if state.get(nxt) == 1:
                cycle = trail[trail.index(nxt):] + [nxt] if nxt in trail else [node, nxt]
                # a package's __init__ importing its own submodules is not a cycle back to the caller
                if not all(a.startswith(b + ".") or b.startswith(a + ".") for a, b in zip(cycle, cycle[1:])):
                    pytest.fail("import cycle: " + " -> ".join(cycle))
            elif state.get(nxt) is None:
                visit(nxt, trail + [nxt])
        state[node] = 2

    for module in graph:
        if module not in state:
            visit(module, [module])


@pytest.mark.parametrize("path", MODULES, ids=lambda p: str(p.relative_to(PACKAGE)))
def test_no_module_is_over_400_lines(path):
    assert len(path.read_text().splitlines()) <= 400


@pytest.mark.parametrize("layer", ["theory", "scenario"])
def test_theory_and_scenario_never_import_mujoco_or_matplotlib(layer):
    for path in (PACKAGE / layer).rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            names = ([a.name for a in node.names] if isinstance(node, ast.Import)
                     else [node.module or ""] if isinstance(node, ast.ImportFrom) else [])
            assert not any(n.split(".")[0] in ("mujoco", "matplotlib", "foxglove") for n in names), path


def test_public_api_is_declared():
    for name in mjsnap.__all__:
        assert hasattr(mjsnap, name), name
    assert callable(mjsnap.theory) and mjsnap.theory.__name__ == "mjsnap.theory"   # the layer and the function


# ----------------------------------------------------------------------------- a new obstacle, in the test alone

MIDDLE = ContactRole("support", ContactKind.EDGE, Side.RIGHT, Tangent.TOWARD_TIP)


@dataclass(frozen=True)
class MiddleSupport(Obstacle):
    """A pin touching the shell's outer surface at its middle (s = 0): one class, nothing else in mjsnap edited."""

    radius: float = 0.01

    @property
    def roles(self):
        return (MIDDLE,)

    def primitives(self, surface):
        x, y = surface.arc_centre
        return (Circle("support", MIDDLE, (x, y - surface.outer_reach(0.0) - self.radius), self.radius),)

    def to_dict(self):
        return {"kind": "middle-support", "radius": self.radius}


@dataclass(frozen=True)
class SupportedScenario(Scenario):
    @property
    def obstacles(self):
        return super().obstacles + (MiddleSupport(),)


def test_a_new_obstacle_needs_only_its_class(tmp_path):
    """The engine builds it, the contacts measure it, the curve, summary and MCAP carry its role."""
    from mjsnap.io.mcap_reader import read_run
    from mjsnap.io.mcap_writer import McapSink
    from mjsnap.io.runfolder import RunFolder

    opening = Opening.from_over_pi(0.9, 0.35)   # folds: the shell slides into the hole, its middle comes down
    plain = run(RunParams.of(opening))
    params = RunParams(SupportedScenario(opening))
    supported = run(params, sinks=[RunFolder(tmp_path), McapSink(tmp_path / "run.mcap")])
    assert [r.name for r in supported.curve.roles][-1] == "support"
    touching = supported.curve.normal_force[:, -1]
    assert touching[-1] > 0, "the shell's middle comes down onto the support"
    assert supported.curve.force[-1] > plain.curve.force[-1]   # a third support stiffens the shell
    header = (tmp_path / "curve.csv").read_text().splitlines()[0]
    assert "normal_support" in header
    with open(tmp_path / "run.mcap", "rb"):
        back = read_run(tmp_path / "run.mcap")
    assert back.topics["/contacts"]["messages"] == len(supported.curve)
    assert json.loads(json.dumps(supported.to_dict()))["status"] == "completed"


@pytest.mark.parametrize("argv, allowed", [
    (["--help"], ()),
    (["theory", "--phi", "0.75", "--psi", "0.15", "--json"], ()),
    (["theory", "--scenario", "arch", "--phi", "0.9", "--json"], ("scipy",)),
    (["elastica", "--phi", "0.75", "--psi", "0.15", "--points", "3", "--eps-max", "0.02", "--json"], ("scipy",)),
])
def test_the_theory_commands_load_neither_matplotlib_nor_mujoco(argv, allowed):
    """What a command imports is what it costs at start (issue 17): checked in a fresh interpreter."""
    import subprocess
    import sys

    probe = ("import sys\nfrom mjsnap.cli import main\ntry:\n    main(sys.argv[1:])\nexcept SystemExit:\n    pass\n"
             "print('LOADED', *[m for m in ('matplotlib', 'mujoco', 'scipy') if m in sys.modules])")
    done = subprocess.run([sys.executable, "-c", probe, *argv], capture_output=True, text=True, timeout=120)
    loaded = done.stdout.strip().splitlines()[-1].split()[1:]
    assert set(loaded) <= set(allowed), loaded
