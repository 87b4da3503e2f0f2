"""The README's main job: `truckloc demo` on the simulated station writes what it says it writes."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from core.formats import load_cloud
from core.site import load_site
from truckloc_gui.cli import main


def test_headless_demo_writes_scan_site_truth_and_a_located_result(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "demo"
    code = main(["demo", "--headless", "--no-station", "--density", "0.3", "--out", str(out)])
    printed = capsys.readouterr().out
    assert code == 0, printed
    cloud = load_cloud(out / "scan.pcd")
    assert len(cloud) > 100_000
    assert load_site(out / "site.toml").roi.corners.shape == (4, 3)
    truth = json.loads((out / "truth.json").read_text())
    result = json.loads((out / "result.json").read_text())
    assert result["ok"] is True
    err = np.linalg.norm(np.array(result["corners"]) - np.array(truth["corners"]), axis=1)
    assert err.max() < 0.10, err
    assert "corner errors vs truth" in printed


def test_demo_into_an_unwritable_place_is_one_line_exit_2(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    code = main(["demo", "--headless", "--no-station", "--out", str(blocker / "demo")])
    err = capsys.readouterr().err
    assert code == 2
    assert err.count("\n") == 1 and "output folder" in err
