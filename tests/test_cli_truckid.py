"""``--truck-id`` on the command line: ``truckloc locate`` and ``truckloc scan`` carry it into
the result JSON (additively), a bad one is one line and exit 2 before any work; and
``truckloc report --lang zh_CN`` writes the report in Chinese."""

from __future__ import annotations

import dataclasses
import json
import subprocess
import sys
from pathlib import Path

import pytest
from pypdf import PdfReader

from hardware.station import save_station
from hardware.station_settings import Station
from truckloc_gui.cli import main

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def sim(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("sim")
    argv = ["simulate", "--truck", "table1-1", "--seed", "1", "--density", "0.5", "--out", str(out)]
    assert main(argv) == 0
    return out


def test_locate_keeps_the_truck_id_in_the_result(
    sim: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    scan, site = str(sim / "scan.pcd"), str(sim / "site.toml")
    with_id, without = tmp_path / "with.json", tmp_path / "without.json"
    assert (
        main(["locate", scan, "--site", site, "--json", str(with_id), "--truck-id", " tk 7 "]) == 0
    )
    assert capsys.readouterr().out.splitlines()[0] == "truck TK 7"
    assert main(["locate", scan, "--site", site, "--json", str(without)]) == 0
    a, b = json.loads(with_id.read_text()), json.loads(without.read_text())
    assert a.pop("truck_id") == "TK 7" and "truck_id" not in b
    a.pop("timings"), b.pop("timings")
    assert a == b  # the id is added; nothing else changes


@pytest.mark.parametrize(
    ("truck", "message"),
    [("AB;1", "holds ';'"), ("X" * 40, "is 40 characters long; at most 32")],
)
def test_a_bad_truck_id_is_one_line_exit_2(
    sim: Path, tmp_path: Path, truck: str, message: str
) -> None:
    previous = tmp_path / "r.json"
    previous.write_text('{"ok": true}')
    argv = ["locate", str(sim / "scan.pcd"), "--site", str(sim / "site.toml")]
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "truckloc_gui.cli",
            *argv,
            "--json",
            str(previous),
            "--truck-id",
            truck,
        ],
        capture_output=True,
        text=True,
        timeout=120,
        cwd=ROOT,
    )
    assert proc.returncode == 2 and proc.stdout == ""
    assert message in proc.stderr and len(proc.stderr.strip().splitlines()) == 1
    assert previous.read_text() == '{"ok": true}'  # refused before anything was touched


def test_scan_keeps_the_truck_id(sim: Path, tmp_path: Path) -> None:
    st = Station()
    st.sim = dataclasses.replace(st.sim, truck="table1-1", seed=1, density=0.5, realtime=0.0)
    station = tmp_path / "station.toml"
    save_station(st, station)
    out = tmp_path / "out"
    argv = ["scan", "--station", str(station), "--out", str(out), "--site", str(sim / "site.toml")]
    assert main([*argv, "--quiet", "--truck-id", "京a 12345"]) == 0
    assert json.loads((out / "result.json").read_text())["truck_id"] == "京A 12345"
    assert main([*argv[:-2], "--out", str(tmp_path / "bad"), "--truck-id", "a!"]) == 2
    assert not (tmp_path / "bad").exists()


def test_report_in_chinese(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    sys.path.insert(0, str(ROOT / "tests" / "records"))
    from recordsdata import make_result

    from records import record_run
    from records.database import HistoryDatabase

    db_path = tmp_path / "h.sqlite3"
    with HistoryDatabase(db_path, scan_dir=tmp_path / "scans") as db:
        run = record_run(
            db, make_result(), station="lane-1", site_text="s", decision="sent", operator="op",
            truck_id="京A 12345",
        )  # fmt: skip
    en, zh = tmp_path / "en.pdf", tmp_path / "zh.pdf"
    assert main(["report", str(run), "--out", str(en), "--db", str(db_path)]) == 0
    assert (
        main(["report", str(run), "--out", str(zh), "--db", str(db_path), "--lang", "zh_CN"]) == 0
    )
    en_text, zh_text = (PdfReader(p).pages[0].extract_text() for p in (en, zh))
    assert "Grain truck sampling record" in en_text and "Truck id" in en_text
    assert "粮食车辆扦样记录" in zh_text and "车牌号/票号" in zh_text and "京A 12345" in zh_text
    assert "长度 12.96 m" in zh_text and "Grain truck" not in zh_text
    with pytest.raises(SystemExit) as bad:  # argparse's one line
        main(["report", str(run), "--out", str(zh), "--db", str(db_path), "--lang", "fr"])
    assert bad.value.code == 2
