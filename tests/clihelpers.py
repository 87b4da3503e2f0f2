"""What the command line's hostile-input tests share: the ``truckloc`` CLI run as a subprocess,
one small simulated scene, and the check that a failure is one line on stderr."""

from __future__ import annotations

import re
import subprocess
import sys
from collections.abc import Callable
from pathlib import Path

import pytest

CLI = [sys.executable, "-m", "truckloc_gui.cli"]
Case = Callable[[Path, "Scene"], list[str]]
CORNERS = r"corners = \[.*?\n\]\n"


class Scene:
    """One small simulated scan, its site text and truth, shared by every case of the module."""

    def __init__(self, folder: Path) -> None:
        self.folder = folder
        self.scan = folder / "scan.pcd"
        self.site = folder / "site.toml"
        self.raw = self.scan.read_bytes()
        self.site_text = self.site.read_text()
        self.data_offset = self.raw.index(b"DATA binary\n") + len(b"DATA binary\n")
        self.header = self.raw[: self.data_offset].decode()


def cli(*argv: str, timeout: float = 120) -> subprocess.CompletedProcess[str]:
    return subprocess.run([*CLI, *argv], capture_output=True, text=True, timeout=timeout)


def make_scene(tmp_path_factory: pytest.TempPathFactory) -> Scene:
    """Simulate the small scene once per module (its ``scene`` fixture calls this)."""
    folder = tmp_path_factory.mktemp("scene")
    proc = cli(
        "simulate", "--truck", "table1-8", "--seed", "5", "--density", "0.05", "--out", str(folder)
    )
    assert proc.returncode == 0, proc.stderr
    return Scene(folder)


def write_file(path: Path, data: bytes | str) -> Path:
    if isinstance(data, str):
        path.write_text(data)
    else:
        path.write_bytes(data)
    return path


def site_regex(pattern: str, new: str) -> Callable[[str], str]:
    return lambda text: re.sub(pattern, new, text, count=1, flags=re.S)


def one_line(proc: subprocess.CompletedProcess[str], codes: tuple[int, ...]) -> None:
    lines = proc.stderr.strip().splitlines()
    assert "Traceback" not in proc.stderr, proc.stderr[-2000:]
    assert proc.returncode in codes, (proc.returncode, proc.stderr[-2000:])
    assert len(lines) == 1, proc.stderr[-2000:]
    assert lines[0].startswith("truckloc: ")
