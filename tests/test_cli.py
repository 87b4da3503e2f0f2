"""The command line as a user meets it: one line on a bad argument, exit 2, never a traceback."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from truckloc_gui.cli import main


def _run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "truckloc_gui.cli", *args],
        capture_output=True,
        text=True,
        timeout=120,
    )


def test_version_prints_the_installed_version() -> None:
    proc = _run("--version")
    assert proc.returncode == 0
    assert proc.stdout.startswith("truckloc ")


@pytest.mark.parametrize("argv", [[], ["no-such-command"], ["demo", "--density", "abc"]])
def test_bad_arguments_exit_2_with_one_line(argv: list[str]) -> None:
    proc = _run(*argv)
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr
    assert proc.stderr.strip().splitlines()[-1].startswith("truckloc")


def test_demo_rejects_a_density_out_of_range(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["demo", "--headless", "--density", "1.5"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "--density" in err


def test_a_defect_is_one_line_exit_1_with_the_traceback_in_a_file(
    monkeypatch: pytest.MonkeyPatch, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    import truckloc_gui.commands.ports as ports

    def broken(_: object) -> int:
        raise AttributeError("'MethodConfig' object has no attribute 'x'")

    monkeypatch.setattr(ports, "run", broken)
    monkeypatch.setenv("XDG_STATE_HOME", str(tmp_path))
    monkeypatch.setenv("HOME", str(tmp_path))
    assert main(["ports"]) == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "internal error (AttributeError" in err
    report = Path(err.rsplit("with ", 1)[1].strip())
    assert report.is_file() and "Traceback" in report.read_text()
