"""The floors stand alone: core, hardware and records import without Qt or VTK; the layer
contracts hold."""

from __future__ import annotations

import pkgutil
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

BLOCKER = r"""
import importlib.abc, sys
BLOCKED = ("PySide6", "shiboken6", "pyvista", "pyvistaqt", "vtk", "vtkmodules", "superqt",
           "truckloc_gui")
class Block(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path=None, target=None):
        if name.split(".")[0] in BLOCKED:
            raise ImportError(f"{name} is blocked: core, hardware and records must not need it")
        return None
sys.meta_path.insert(0, Block())
import importlib, pkgutil
names = []
for pkg in ("core", "hardware", "records"):
    mod = importlib.import_module(pkg)
    names.append(pkg)
    for info in pkgutil.walk_packages(mod.__path__, pkg + "."):
        importlib.import_module(info.name)
        names.append(info.name)
print(len(names))
"""


def _modules(pkg: str) -> list[str]:
    return [m.name for m in pkgutil.walk_packages([str(ROOT / pkg)], pkg + ".")]


def test_core_hardware_and_records_import_without_qt_or_vtk() -> None:
    proc = subprocess.run(
        [sys.executable, "-c", BLOCKER], cwd=ROOT, capture_output=True, text=True, timeout=120
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert int(proc.stdout.strip()) >= 1 + len(_modules("core"))


def test_import_linter_contracts_hold() -> None:
    exe = shutil.which("lint-imports") or str(Path(sys.executable).parent / "lint-imports")
    proc = subprocess.run([exe], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-2000:]
    assert "0 broken" in proc.stdout


def _import_cycles(graph: object, modules: set[str]) -> list[list[str]]:
    """The strongly connected groups of more than one module (Tarjan, iterative)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    cycles: list[list[str]] = []
    for root in sorted(modules):
        if root in index:
            continue
        work = [(root, iter(sorted(graph.find_modules_directly_imported_by(root))))]
        index[root] = low[root] = len(index)
        stack.append(root)
        on_stack.add(root)
        while work:
            node, children = work[-1]
            child = next(children, None)
            if child is not None:
                if child not in index:
                    index[child] = low[child] = len(index)
                    stack.append(child)
                    on_stack.add(child)
                    imported = graph.find_modules_directly_imported_by(child)
                    work.append((child, iter(sorted(imported))))
                elif child in on_stack:
                    low[node] = min(low[node], index[child])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[node])
            if low[node] == index[node]:
                group = []
                while True:
                    member = stack.pop()
                    on_stack.discard(member)
                    group.append(member)
                    if member == node:
                        break
                if len(group) > 1:
                    cycles.append(sorted(group))
    return cycles


def test_no_import_cycle() -> None:
    """No module imports itself round a circle (function-level imports count too)."""
    import grimp

    graph = grimp.build_graph("core", "hardware", "records", "truckloc_gui")
    assert _import_cycles(graph, set(graph.modules)) == []


def test_cycle_finder_sees_a_cycle(tmp_path: Path, monkeypatch: object) -> None:
    """The finder itself: a two-module circle in a scratch package is reported."""
    import grimp

    pkg = tmp_path / "circle_pkg"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("")
    (pkg / "a.py").write_text("from circle_pkg import b\n")
    (pkg / "b.py").write_text("def f():\n    from circle_pkg import a\n")
    (pkg / "c.py").write_text("from circle_pkg import a\n")
    monkeypatch.syspath_prepend(str(tmp_path))  # type: ignore[attr-defined]
    graph = grimp.build_graph("circle_pkg", cache_dir=None)
    assert _import_cycles(graph, set(graph.modules)) == [["circle_pkg.a", "circle_pkg.b"]]
