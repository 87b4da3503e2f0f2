"""A new user's first commands: ``truckloc history`` before any run is an empty history (not "no
history database"), and ``truckloc demo`` says where its run went, which ``history --sim`` and
``report --sim`` read (the simulated station keeps a history of its own)."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _run(tmp_path: Path, *args: str, timeout: float = 60) -> subprocess.CompletedProcess[str]:
    env = dict(os.environ, PYTHONPATH=str(ROOT), XDG_DATA_HOME=str(tmp_path / "data"),
               XDG_CONFIG_HOME=str(tmp_path / "config"))  # fmt: skip
    env.pop("TRUCKLOC_DB", None)
    return subprocess.run(
        [sys.executable, "-m", "truckloc_gui.cli", *args],
        env=env,
        capture_output=True,
        text=True,
        timeout=timeout,
        check=False,
    )


def test_no_runs_yet_is_an_empty_history(tmp_path: Path) -> None:
    p = _run(tmp_path, "history", "--json")
    assert p.returncode == 0 and json.loads(p.stdout) == [], p.stderr
    p = _run(tmp_path, "history")
    assert p.returncode == 0 and p.stdout.strip() == "no runs recorded yet", p.stdout + p.stderr
    p = _run(tmp_path, "history", "--audit", "--json")
    assert p.returncode == 0 and json.loads(p.stdout) == []
    p = _run(tmp_path, "report", "1", "--out", str(tmp_path / "r.pdf"))
    assert p.returncode == 2 and "no runs recorded yet" in p.stderr
    assert not (tmp_path / "data" / "truckloc").exists()  # looking made no database
    # a history named on purpose that is not there is still an error
    p = _run(tmp_path, "history", "--db", str(tmp_path / "typo.sqlite3"))
    assert p.returncode == 2 and "no history database" in p.stderr


def test_the_demo_says_where_its_run_went_and_history_sim_reads_it(tmp_path: Path) -> None:
    demo = _run(tmp_path, "demo", "--headless", "--density", "0.3", "--out",
                str(tmp_path / "demo"), timeout=400)  # fmt: skip
    assert demo.returncode == 0, demo.stdout + demo.stderr
    sim_db = tmp_path / "data" / "truckloc" / "history-sim.sqlite3"
    assert f"recorded in {sim_db}" in demo.stdout and "truckloc history --sim" in demo.stdout
    runs = json.loads(_run(tmp_path, "history", "--sim", "--json").stdout)
    assert len(runs) == 1 and runs[0]["decision"]
    table = _run(tmp_path, "history").stdout  # the real station's history: still empty
    assert "no runs recorded yet" in table and "truckloc history --sim" in table
    p = _run(tmp_path, "report", str(runs[0]["id"]), "--sim", "--out", str(tmp_path / "r.pdf"))
    assert p.returncode == 0 and (tmp_path / "r.pdf").stat().st_size > 1000, p.stderr
