"""The sampling settings and the simulated arm's truck check from the command line, as a user
runs them: a bad [sampling] setting is one line naming key and line, exit 2, and no result file;
a simulated site is stratified and its result carries the plan's heights; `arm simulate --truth`
refuses a truth file it cannot use."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

CLI = [sys.executable, "-m", "truckloc_gui.cli"]


def cli(*argv: str, timeout: float = 120) -> subprocess.CompletedProcess[str]:
    return subprocess.run([*CLI, *argv], capture_output=True, text=True, timeout=timeout)


@pytest.fixture(scope="module")
def folder(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("sim")
    proc = cli("simulate", "--truck", "table1-8", "--seed", "5", "--density", "0.3",
               "--out", str(out))  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    return out


def test_a_simulated_site_is_stratified_and_its_result_has_heights(folder: Path) -> None:
    site = (folder / "site.toml").read_text()
    assert 'pattern = "stratified"' in site
    out = folder / "result.json"
    proc = cli("locate", str(folder / "scan.pcd"), "--site", str(folder / "site.toml"),
               "--json", str(out))  # fmt: skip
    assert proc.returncode == 0, proc.stderr
    data = json.loads(out.read_text())
    assert len(data["sampling"]) == len(data["sampling_points"])
    for entry, surface, limit in zip(
        data["sampling"], data["sampling_surface_arm"], data["sampling_depth_limit_arm"],
        strict=True,
    ):  # fmt: skip
        assert entry["depth_limit_z"] < entry["surface_z"]
        assert abs(surface[2] - entry["surface_z"]) < 1e-3
        assert abs(limit[2] - entry["depth_limit_z"]) < 1e-3
    assert isinstance(data["obstacles"], list)
    truth = json.loads((folder / "truth.json").read_text())
    assert truth["floor_height"] > 0.5 and truth["solids"]
    for entry in data["sampling"]:
        assert entry["depth_limit_z"] >= truth["floor_height"]


@pytest.mark.parametrize(
    ("setting", "words"),
    [
        ('pattern = "custom"\npositions = [[0.2, 1.5]]', "sampling.positions: fractions"),
        (
            'pattern = "stratified"\n[[sampling.count_by_length]]\nup_to = 9.0\ncount = 5\n'
            "[[sampling.count_by_length]]\nup_to = 4.0\ncount = 6",
            "rows must go up in length",
        ),
        ("probe_radius = 0.3", "leaves no room"),
        ("probe_radus = 0.05", "unknown key"),
    ],
)
def test_a_bad_sampling_setting_is_one_line_and_exit_2(
    folder: Path, tmp_path: Path, setting: str, words: str
) -> None:
    text = (folder / "site.toml").read_text()
    head, _, tail = text.partition("[sampling]")
    kept = [ln for ln in tail.splitlines() if ln.startswith(("margin", "count", "seed"))]
    rest = tail[tail.find("\n[") :] if "\n[" in tail else ""
    bad = tmp_path / "site.toml"
    bad.write_text(head + "[sampling]\n" + "\n".join(kept) + "\n" + setting + "\n" + rest)
    out = tmp_path / "result.json"
    proc = cli("locate", str(folder / "scan.pcd"), "--site", str(bad), "--json", str(out))
    assert proc.returncode == 2, proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == 1 and words in lines[0] and ", line " in lines[0], proc.stderr
    assert "Traceback" not in proc.stderr and not out.exists()


def test_arm_simulate_refuses_a_truth_file_it_cannot_use(folder: Path, tmp_path: Path) -> None:
    proc = cli("arm", "simulate", "--truth", str(tmp_path / "missing.json"))
    assert proc.returncode == 2 and "does not exist" in proc.stderr
    old = tmp_path / "truth.json"
    truth = json.loads((folder / "truth.json").read_text())
    del truth["solids"]
    old.write_text(json.dumps(truth))
    proc = cli("arm", "simulate", "--truth", str(old), "--site", str(folder / "site.toml"))
    assert proc.returncode == 2 and "simulate again" in proc.stderr, proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1
