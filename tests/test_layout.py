"""The package layout the architecture promises: no import circles, layers that import only the
layers below them, and a planning core that needs neither SUMO nor (but for SAP-LIAP) torch."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
NAMESPACE = "sapcosim"
PACKAGES = ["sap", "networks", "osm_import", "cosim"]  # each may import only those before it


def _module(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _imports() -> dict[str, set[str]]:
    """Project module -> the project modules it imports at run time (``TYPE_CHECKING`` blocks and
    imports inside functions excluded: those are the lazy ones)."""
    mods = {_module(p): p for pkg in PACKAGES for p in (ROOT / NAMESPACE / pkg).rglob("*.py")}
    out: dict[str, set[str]] = {}
    for name, path in mods.items():
        deps: set[str] = set()
        for node in ast.parse(path.read_text()).body:
            if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
                continue
            targets: list[str] = []
            if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
                targets = [node.module] + [f"{node.module}.{a.name}" for a in node.names]
            elif isinstance(node, ast.Import):
                targets = [a.name for a in node.names]
            deps |= {t for t in targets if t in mods and t != name}
        out[name] = deps
    return out


def test_no_import_circles() -> None:
    graph = _imports()
    state: dict[str, int] = {}

    def visit(m: str, trail: list[str]) -> None:
        state[m] = 1
        for d in sorted(graph[m]):
            if state.get(d) == 1:
                raise AssertionError("import circle: " + " -> ".join([*trail, m, d]))
            if d not in state:
                visit(d, [*trail, m])
        state[m] = 2

    for m in sorted(graph):
        if m not in state:
            visit(m, [])


def test_layers_import_only_the_layers_below() -> None:
    for mod, deps in _imports().items():
        rank = PACKAGES.index(mod.split(".")[1])
        above = sorted(d for d in deps if PACKAGES.index(d.split(".")[1]) > rank)
        assert not above, f"{mod} imports {above}"


def test_planning_core_needs_neither_sumo_nor_torch() -> None:
    code = ("import sys, sapcosim.sap, sapcosim.sap.registry, sapcosim.sap.simulator, "
            "sapcosim.sap.exact, sapcosim.sap.api; "
            "print(sorted(m for m in ('torch', 'libsumo', 'sumolib', 'traci', 'sapcosim.networks', "
            "'sapcosim.cosim') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True,
                         check=True).stdout.strip()
    assert out == "[]"
