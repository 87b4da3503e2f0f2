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
