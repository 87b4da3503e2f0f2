"""The command line keeps what a user would lose and records what a station did: a scan whose
site does not fit is kept, `simulate --out` never mixes two trucks in one folder, a station scan
goes to the station's history and a re-run of a scan only with --record."""

from __future__ import annotations

import dataclasses
import json
import re
from pathlib import Path

import pytest
from clihelpers import cli, one_line

from hardware.station import save_station
from hardware.station_settings import Station
from records import HistoryDatabase, list_runs


@pytest.fixture
def history(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    path = tmp_path / "history.sqlite3"
    monkeypatch.setenv("TRUCKLOC_DB", str(path))
    return path


@pytest.fixture(scope="module")
def sim(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("sim") / "sim"
    proc = cli("simulate", "--truck", "table1-1", "--seed", "0", "--density", "0.1", "--out",
               str(out))  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    return out


def _station(tmp_path: Path) -> Path:
    st = Station()
    st.sim = dataclasses.replace(st.sim, truck="table1-1", seed=0, density=0.1, realtime=0.0)
    save_station(st, tmp_path / "lane-3.toml")
    return tmp_path / "lane-3.toml"


def _runs(path: Path) -> list:  # type: ignore[type-arg]
    with HistoryDatabase(path, must_exist=True) as db:
        return list_runs(db)


def test_a_scan_whose_site_does_not_fit_is_kept(tmp_path: Path, sim: Path, history: Path) -> None:
    text = (sim / "site.toml").read_text()
    far = re.sub(r"patch = \[.*?\n\]", "patch = [[500, 500, 0], [501, 500, 0], [501, 501, 0]]",
                 text, count=1, flags=re.S)  # fmt: skip
    site = tmp_path / "far.toml"
    site.write_text(far)
    out = tmp_path / "s1"
    proc = cli("scan", "--station", str(_station(tmp_path)), "--out", str(out), "--site",
               str(site), "--quiet")  # fmt: skip
    one_line(proc, (2,))
    assert f"the scan was kept at {out / 'scan.pcd'}" in proc.stderr
    assert f"truckloc locate {out / 'scan.pcd'} --site {site}" in proc.stderr
    assert (out / "scan.pcd").is_file() and not (out / "result.json").exists()
    again = cli("locate", str(out / "scan.pcd"), "--site", str(sim / "site.toml"), "--quiet")
    assert again.returncode in (0, 3), again.stderr


def test_a_station_scan_is_recorded_and_a_rerun_only_when_asked(
    tmp_path: Path, sim: Path, history: Path
) -> None:
    out = tmp_path / "s2"
    proc = cli("scan", "--station", str(_station(tmp_path)), "--out", str(out), "--site",
               str(sim / "site.toml"), "--truck-id", "AB-123")  # fmt: skip
    assert proc.returncode in (0, 3), proc.stderr
    ok = json.loads((out / "result.json").read_text())["ok"]
    assert "recorded as run 1 of station lane-3" in proc.stdout
    (run,) = _runs(history)
    assert (run.station, run.truck_id) == ("lane-3", "AB-123")
    assert run.decision == ("located" if ok else "refused") and run.scan_kept
    rerun = cli("locate", str(out / "scan.pcd"), "--site", str(sim / "site.toml"), "--quiet")
    assert rerun.returncode in (0, 3) and len(_runs(history)) == 1
    rec = cli("locate", str(out / "scan.pcd"), "--site", str(sim / "site.toml"), "--record",
              "--truck-id", "CD-9")  # fmt: skip
    assert rec.returncode in (0, 3), rec.stderr
    assert "recorded as run 2" in rec.stdout
    assert [r.truck_id for r in _runs(history)] == ["CD-9", "AB-123"]
    stray = cli("locate", str(out / "scan.pcd"), "--site", str(sim / "site.toml"), "--sim")
    one_line(stray, (2,))
    assert "add --record" in stray.stderr and len(_runs(history)) == 2
    listed = cli("history", "--truck-id", "AB-123")
    assert "AB-123" in listed.stdout and "1 of 1 runs" in listed.stdout


def test_simulate_refuses_a_folder_with_files_unless_forced(tmp_path: Path) -> None:
    out = tmp_path / "o"
    out.mkdir()
    (out / "result.json").write_text('{"ok": true, "length": 99}')
    args = ["simulate", "--truck", "table1-8", "--seed", "5", "--density", "0.02", "--out"]
    args.append(str(out))
    proc = cli(*args)
    one_line(proc, (2,))
    assert "already exists and is not an empty folder" in proc.stderr and "--force" in proc.stderr
    assert sorted(p.name for p in out.iterdir()) == ["result.json"]
    forced = cli(*args, "--force")
    assert forced.returncode == 0, forced.stderr
    assert sorted(p.name for p in out.iterdir()) == ["scan.pcd", "site.toml", "truth.json"]
