"""``truckloc history`` and ``truckloc report`` as a user runs them."""

from __future__ import annotations

import json
import subprocess
import sys
from datetime import timedelta
from pathlib import Path

import pytest
from pypdf import PdfReader
from recordsdata import T0, make_result

from records import record_run, record_verification
from records.database import HistoryDatabase
from truckloc_gui.cli import main


@pytest.fixture
def filled(tmp_path: Path) -> str:
    path = tmp_path / "h.sqlite3"
    with HistoryDatabase(path, scan_dir=tmp_path / "scans") as db:
        for i in range(6):
            record_run(
                db,
                make_result(11.0 + i, 2.5, seed=i),
                station="lane-1",
                site_text="s",
                decision=("sent", "refused")[i % 2],
                operator=f"op{i}",
                started_at=T0 + timedelta(days=i),
            )
    return str(path)


def test_history_table_json_and_filters(
    filled: str, capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    assert main(["history", "--db", filled]) == 0
    out = capsys.readouterr()
    assert "6 of 6 runs" in out.out and "op5" in out.out and "16.00" in out.out
    assert "verification is due" in out.err
    assert main(["history", "--db", filled, "--json", "--since", "2026-06-04"]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert [r["operator"] for r in rows] == ["op5", "op4", "op3"]
    assert rows[0]["length"] == 16.0 and rows[0]["seed"] == 5
    csv_out = tmp_path / "sel.csv"
    assert (
        main(
            [
                "history",
                "--db",
                filled,
                "--json",
                "--outcome",
                "refused",
                "--min-length",
                "13.5",
                "--csv",
                str(csv_out),
            ]
        )
        == 0
    )
    rows = json.loads(capsys.readouterr().out)
    assert [r["operator"] for r in rows] == ["op5", "op3"]
    assert len(csv_out.read_text().splitlines()) == 3
    assert main(["history", "--db", filled, "--limit", "2"]) == 0
    assert "2 of 6 runs" in capsys.readouterr().out


def test_report_command_writes_a_pdf(
    filled: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "r.pdf"
    assert main(["report", "3", "--out", str(out), "--db", filled]) == 0
    assert "written" in capsys.readouterr().out
    assert "Length 13.00 m" in PdfReader(out).pages[0].extract_text()


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["history", "--since", "last tuesday"], "not a date"),
        (["report", "99", "--out", "x.pdf"], "no run 99"),
        (["report", "1", "--out", "x.txt"], "must end in .pdf"),
        (["history", "--db", "typo.sqlite3"], "no history database at"),
    ],
)
def test_bad_input_is_one_line_exit_2(
    filled: str, tmp_path: Path, argv: list[str], message: str
) -> None:
    db_args = [] if "--db" in argv else ["--db", filled]
    proc = subprocess.run(
        [sys.executable, "-m", "truckloc_gui.cli", *argv, *db_args],
        capture_output=True,
        text=True,
        timeout=60,
        cwd=tmp_path,
    )
    assert proc.returncode == 2
    assert message in proc.stderr and len(proc.stderr.strip().splitlines()) == 1
    assert "Traceback" not in proc.stderr
    assert not (tmp_path / "typo.sqlite3").exists()


def test_unreachable_server_is_one_line(capsys: pytest.CaptureFixture[str]) -> None:
    url = "postgresql://nobody@127.0.0.1:1/none?connect_timeout=2"
    assert main(["history", "--db", url]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("truckloc: cannot open the history database postgresql+psycopg://")
    assert len(err.splitlines()) == 1


def test_history_lists_verifications_and_audit(
    filled: str, capsys: pytest.CaptureFixture[str]
) -> None:
    with HistoryDatabase(filled) as db:
        db.set_technician_pin("Tech", "2468")
        tech = db.authenticate("Tech", "2468")
        record_verification(
            db,
            tech,
            reference="TR-1",
            tape_length=12.0,
            tape_width=2.5,
            measured_length=12.03,
            measured_width=2.52,
        )
        db.update_settings(tech, retention_days=30)
    assert main(["history", "--db", filled, "--verifications"]) == 0
    out = capsys.readouterr()
    assert "TR-1" in out.out and "3.0 cm / 9.8 cm  PASS" in out.out
    assert main(["history", "--db", filled, "--audit", "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert {(r["action"], r["key"]) for r in rows} == {
        ("pin", "pin"),
        ("setting", "retention_days"),
    }
    setting = next(r for r in rows if r["action"] == "setting")
    assert (setting["old"], setting["new"], setting["who"]) == (90, 30, "Tech")


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["history", "--min-length", "nan"], "--min-length must be a number"),
        (["history", "--max-width", "inf"], "--max-width must be a number"),
        (["report", "99999999999999999999999", "--out", "{tmp}/r.pdf"], "no run 9999"),
        (["history", "--csv", "{blocker}/sel.csv"], "cannot write {blocker}/sel.csv"),
        (["report", "1", "--out", "{blocker}/r.pdf"], "cannot write the report {blocker}/r.pdf"),
    ],
)
def test_odd_arguments_are_one_line_not_a_traceback(
    filled: str, tmp_path: Path, argv: list[str], message: str
) -> None:
    blocker = tmp_path / "a-file"
    blocker.write_text("not a folder")
    fill = {"tmp": str(tmp_path), "blocker": str(blocker)}
    argv = [a.format(**fill) for a in argv]
    proc = subprocess.run(
        [sys.executable, "-m", "truckloc_gui.cli", *argv, "--db", filled],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 2 and "Traceback" not in proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and message.format(**fill) in lines[0], proc.stderr


def test_a_huge_limit_means_all(filled: str, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["history", "--db", filled, "--limit", str(10**30)]) == 0
    assert "6 of 6 runs" in capsys.readouterr().out


NO_QT = r"""
import sys
from truckloc_gui.cli import main
code = main(sys.argv[1:])
GUI = ("PySide6", "shiboken6", "pyvista", "vtk")
gui = sorted(m for m in sys.modules if m.split(".")[0] in GUI)
print("GUI:" + ",".join(gui))
sys.exit(code)
"""


@pytest.mark.parametrize("command", ["history", "report"])
def test_history_and_report_import_no_qt(filled: str, tmp_path: Path, command: str) -> None:
    """The command line's records commands run on a headless server without the GUI libraries."""
    argv = ["history", "--db", filled]
    if command == "report":
        argv = ["report", "3", "--out", str(tmp_path / "r.pdf"), "--db", filled]
    proc = subprocess.run(
        [sys.executable, "-c", NO_QT, *argv],
        cwd=Path(__file__).resolve().parents[2],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert proc.stdout.strip().splitlines()[-1] == "GUI:", proc.stdout[-500:]
