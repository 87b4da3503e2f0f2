"""``truckloc --help`` and ``--version`` import no command module (the records, SQLAlchemy,
matplotlib, Qt): they took about 2 s; bench/startup.py prints the times."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
HEAVY = {"sqlalchemy", "matplotlib", "PySide6", "numpy", "pymodbus", "records"}
PROBE = """
import contextlib, io, json, sys
from truckloc_gui.cli import main
with contextlib.redirect_stdout(io.StringIO()):
    try:
        main(sys.argv[1:])
    except SystemExit:
        pass
print(json.dumps(sorted(sys.modules)))
"""


@pytest.mark.parametrize("flag", ["--help", "--version"])
def test_help_and_version_import_no_command(flag: str) -> None:
    proc = subprocess.run(
        [sys.executable, "-c", PROBE, flag],
        env=dict(os.environ, PYTHONPATH=str(ROOT)),
        capture_output=True,
        text=True,
        check=True,
    )
    modules = json.loads(proc.stdout.splitlines()[-1])
    loaded = [
        m for m in modules if m.split(".")[0] in HEAVY or m.startswith("truckloc_gui.records_view")
    ]
    assert loaded == [], f"truckloc {flag} imported {loaded[:5]}"


def test_top_level_help_lists_every_command(capsys) -> None:  # type: ignore[no-untyped-def]
    from truckloc_gui.cli import COMMANDS, main

    with pytest.raises(SystemExit):
        main(["--help"])
    out = capsys.readouterr().out
    for name in ("scan", "replay", "station", *COMMANDS):
        assert name in out


LOCATE_HEAVY = {*HEAVY - {"numpy"}, "scipy", "serial", "laspy", "pyvista", "reportlab", "psycopg"}


def test_locate_of_a_pcd_imports_only_what_it_uses(tmp_path: Path) -> None:
    """The whole locate path (sampling included) runs on numpy alone: scipy.ndimage's import
    was 0.2 s of every run."""
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    cli = [sys.executable, "-m", "truckloc_gui.cli", "simulate", "--truck", "table1-8"]
    args = ["--seed", "5", "--density", "0.4", "--out", str(tmp_path)]
    subprocess.run([*cli, *args], env=env, capture_output=True, check=True)
    out = tmp_path / "r.json"
    argv = ["locate", str(tmp_path / "scan.pcd"), "--site", str(tmp_path / "site.toml")]
    proc = subprocess.run(
        [sys.executable, "-c", PROBE, *argv, "--json", str(out), "--quiet"],
        env=env,
        capture_output=True,
        text=True,
        check=True,
    )
    result = json.loads(out.read_text())
    assert result["ok"] and result["sampling_points"], "the sampling path did not run"
    modules = json.loads(proc.stdout.splitlines()[-1])
    loaded = [m for m in modules if m.split(".")[0] in LOCATE_HEAVY]
    assert loaded == [], f"truckloc locate imported {loaded[:5]}"
