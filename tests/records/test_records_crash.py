"""A process killed with SIGKILL in the middle of recording a run leaves the SQLite history
consistent: every committed run is whole, the run in progress is gone, nothing else is lost."""

from __future__ import annotations

import os
import signal
import sqlite3
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from records import count_runs, get_run, list_runs
from records.database import HistoryDatabase

CHILD = textwrap.dedent(
    """
    import sys, time
    from datetime import UTC, datetime
    import sqlalchemy as sa
    sys.path.insert(0, sys.argv[3])
    from recordsdata import make_result
    from records import ArmPointReport, record_run
    from records.database import HistoryDatabase

    db = HistoryDatabase(sys.argv[1], scan_dir=sys.argv[2])
    pause_after = int(sys.argv[4])
    done = 0

    @sa.event.listens_for(db.engine, "after_cursor_execute")
    def _pause(conn, cursor, statement, params, context, executemany):
        # Once enough runs are in, stop inside the next run's transaction: the run row is
        # written, its arm points are not, nothing is committed.
        if done >= pause_after and statement.startswith("INSERT INTO runs"):
            print("IN-TRANSACTION", flush=True)
            time.sleep(60)

    points = [ArmPointReport(k=k, xyz=(k, 2.0 * k, -1.0), status="sampled") for k in range(32)]
    while True:
        record_run(db, make_result(10.0 + done * 0.01, 2.5, seed=done), station="lane",
                   site_text="schema_version = 1\\n", decision="sent", operator=f"op{done}",
                   arm_points=points, started_at=datetime.now(UTC))
        done += 1
        print(f"COMMITTED {done}", flush=True)
    """
)


def _run_and_kill(tmp_path: Path, db_path: Path, pause_after: int) -> int:
    """Run the writer until it is inside a transaction, SIGKILL it; return runs it committed."""
    script = tmp_path / "writer.py"
    script.write_text(CHILD)
    here = str(Path(__file__).parent)
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([os.getcwd(), here])}
    proc = subprocess.Popen(
        [
            sys.executable,
            str(script),
            str(db_path),
            str(tmp_path / "scans"),
            here,
            str(pause_after),
        ],
        stdout=subprocess.PIPE,
        text=True,
        env=env,
    )
    committed = 0
    assert proc.stdout is not None
    for line in proc.stdout:
        if line.startswith("COMMITTED"):
            committed = int(line.split()[1])
        if line.startswith("IN-TRANSACTION"):
            break
    else:
        pytest.fail(f"writer ended before the kill, exit {proc.wait()}")
    proc.send_signal(signal.SIGKILL)
    assert proc.wait(timeout=10) == -signal.SIGKILL
    return committed


def test_sigkill_mid_write_loses_only_the_run_in_progress(tmp_path: Path) -> None:
    db_path = tmp_path / "history.sqlite3"
    total = 0
    for _ in range(2):
        committed = _run_and_kill(tmp_path, db_path, pause_after=4)
        assert committed == 4
        total += committed
        assert (tmp_path / "history.sqlite3-wal").exists()  # killed before any checkpoint

        raw = sqlite3.connect(db_path)
        assert raw.execute("PRAGMA integrity_check").fetchone() == ("ok",)
        assert raw.execute("PRAGMA journal_mode").fetchone() == ("wal",)
        raw.close()

        db = HistoryDatabase(db_path, scan_dir=tmp_path / "scans")
        assert count_runs(db) == total
        for summary in list_runs(db):
            run = get_run(db, summary.id)
            assert len(run.arm_points) == 32
            assert [p.k for p in run.arm_points] == list(range(32))
        db.close()
