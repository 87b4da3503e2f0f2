"""Messages a new user met that said the wrong thing, one test each: what the file is, where the
mistake is and what to do next, in one line."""

from __future__ import annotations

import subprocess
from pathlib import Path

import pytest
from clihelpers import CLI, Scene, cli, make_scene, one_line

from records import HistoryDatabase
from records.truck_id import normalize_truck_id

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def scene(tmp_path_factory: pytest.TempPathFactory) -> Scene:
    return make_scene(tmp_path_factory)


@pytest.mark.parametrize(
    ("data", "said"),
    [
        (b"# truckloc\n\nA desktop program that runs a sampling station.\n", "'# truckloc'"),
        (b"", "it is empty"),
    ],
)
def test_a_file_that_is_not_a_pcd_says_so(
    scene: Scene, tmp_path: Path, data: bytes, said: str
) -> None:
    fake = tmp_path / "README.pcd"
    fake.write_bytes(data)
    proc = cli("locate", str(fake), "--site", str(scene.site))
    one_line(proc, (2,))
    assert f"{fake} is not a PCD file (" in proc.stderr and said in proc.stderr


def test_a_folder_given_as_the_scan(scene: Scene) -> None:
    proc = cli("locate", str(scene.folder), "--site", str(scene.site))
    one_line(proc, (2,))
    assert "is a folder, not a scan file; did you mean" in proc.stderr
    assert str(scene.scan) in proc.stderr


def test_a_truth_file_sent_as_a_result(scene: Scene) -> None:
    proc = cli("arm", "send", str(scene.folder / "truth.json"), "--port", "/dev/null")
    one_line(proc, (2,))
    assert "is not a truckloc result file" in proc.stderr and "no reason given" not in proc.stderr


def test_too_sparse_figures_read_right() -> None:
    from core.checks import sampling_density
    from core.method_config import MethodConfig

    m = MethodConfig(min_returns_per_deg2=40.0)
    _, why = sampling_density(39.96, m)
    assert why is not None
    text = why.text
    assert "39.9 returns per square degree" in text and "validated from 40" in text
    _, why = sampling_density(39.6, MethodConfig(min_returns_per_deg2=48.0))
    assert why is not None and "39.6 returns" in why.text


def _station(tmp_path: Path, old: str, new: str) -> Path:
    text = (ROOT / "resources" / "station_sim.toml").read_text()
    assert old in text
    path = tmp_path / "st.toml"
    path.write_text(text.replace(old, new))
    return path


def test_station_file_mistakes_name_the_line_and_a_near_miss(tmp_path: Path) -> None:
    st = _station(tmp_path, 'truck = "table1-1"', 'truck = "table1-99"')
    proc = cli("scan", "--station", str(st), "--out", str(tmp_path / "o"))
    one_line(proc, (2,))
    line = next(i for i, t in enumerate(st.read_text().splitlines(), 1) if "table1-99" in t)
    assert f"station file {st}, line {line}: [sim] truck: unknown truck 'table1-99'" in proc.stderr
    assert "did you mean 'table1-9'" in proc.stderr
    st = _station(tmp_path, "\nseed = 0", "\nsed = 0")
    proc = cli("scan", "--station", str(st), "--out", str(tmp_path / "o"))
    one_line(proc, (2,))
    assert "[sim] sed: unknown key; did you mean" in proc.stderr and "'seed'" in proc.stderr
    st = _station(tmp_path, "[records]", "[record]")
    proc = cli("scan", "--station", str(st), "--out", str(tmp_path / "o"))
    assert "did you mean 'records'?" in proc.stderr
    assert not (tmp_path / "o").exists()


def test_an_unknown_run_says_where_runs_are_listed(tmp_path: Path) -> None:
    HistoryDatabase(tmp_path / "h.sqlite3").close()
    proc = cli(
        "report", "999", "--out", str(tmp_path / "r.pdf"), "--db", str(tmp_path / "h.sqlite3")
    )
    one_line(proc, (2,))
    assert "no run 999" in proc.stderr and "truckloc history" in proc.stderr


def test_a_full_width_truck_id_is_the_plain_one() -> None:
    assert normalize_truck_id("ＡＢ１２３") == "AB123"
    assert normalize_truck_id("京Ａ　１２３４５") == "京A 12345"


def test_a_closed_pipe_exits_quietly() -> None:
    proc = subprocess.Popen(
        [*CLI, "ports", "--all"], stdout=subprocess.PIPE, stderr=subprocess.PIPE
    )
    assert proc.stdout is not None and proc.stderr is not None
    proc.stdout.close()  # `| head` that has read all it wanted
    err = proc.stderr.read().decode()
    assert proc.wait(timeout=60) == 0 and err == ""
